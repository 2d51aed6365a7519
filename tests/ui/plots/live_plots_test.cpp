// SPDX-License-Identifier: GPL-3.0-or-later
// Live plots: the model's bounded history and robust ROM against analytic
// trajectories, the charts' series against the frames fed, the previous
// session read from a real SQLite clinic database, screenshots (EN/ES).

#include "widget_test_support.h"

#include "ui/plots/joint_labels.h"
#include "ui/plots/live_plot_model.h"
#include "ui/plots/live_plots_widget.h"
#include "ui/plots/previous_rom.h"
#include "ui/plots/ring_buffer.h"

#include "db/repository.h"
#include "db/results.h"
#include "db/schema.h"

#include <QBarSet>
#include <QChart>
#include <QGraphicsScene>
#include <QChartView>
#include <QGraphicsTextItem>
#include <QHorizontalBarSeries>
#include <QLabel>
#include <QLineSeries>
#include <QSplitter>
#include <QTemporaryDir>
#include <QTextDocument>
#include <QVBoxLayout>
#include <QTest>

#include <cmath>
#include <limits>
#include <numbers>

using namespace armrehab;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kRateHz = 50.0;

// A reach-like trajectory with known extremes: q_j(t) = c_j + a_j·sin(2π f t + φ_j).
struct Trajectory {
    std::array<double, 5> centreRad{0.3, 0.5, -0.1, 0.9, 0.2};
    std::array<double, 5> amplitudeRad{0.4, 0.6, 0.3, 0.5, 0.35};
    std::array<double, 5> phaseRad{0.0, 0.7, 1.4, 2.1, 2.8};
    double frequencyHz = 0.25;
    double q(int j, double tS) const {
        const auto i = static_cast<std::size_t>(j);
        return centreRad[i] + amplitudeRad[i] * std::sin(2.0 * std::numbers::pi * frequencyHz * tS + phaseRad[i]);
    }
    double displacementM(double tS) const { return 0.06 + 0.05 * std::sin(2.0 * std::numbers::pi * 0.2 * tS); }
    ui::ArmFrame frame(double tS) const {
        ui::ArmFrame f;
        f.tS = tS;
        f.valid = true;
        for (int j = 0; j < 5; ++j) f.qRad[j] = q(j, tS);
        f.shoulderDisplacementM = displacementM(tS);
        return f;
    }
};

double frameTime(int k) { return 100.0 + k / kRateHz; }  // a session clock that does not start at 0

}  // namespace

class LivePlotsTest : public QObject {
    Q_OBJECT
private slots:
    void ringBufferOverwritesTheOldest() {
        ui::RingBuffer<int> ring(3);
        for (int i = 1; i <= 5; ++i) ring.push(i);
        QCOMPARE(ring.size(), std::size_t{3});
        QCOMPARE(ring.front(), 3);
        QCOMPARE(ring[1], 4);
        QCOMPARE(ring.back(), 5);
        ring.popFront();
        QCOMPARE(ring.front(), 4);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ui::RingBuffer<int>(0));
    }

    void historyKeepsExactlyTheLastTenSecondsWhateverTheSessionLength() {
        ui::LivePlotModel model;
        const Trajectory traj;
        const std::size_t capacity = model.historyCapacity();
        const int frames = static_cast<int>(3600 * kRateHz);  // one hour at 50 Hz
        for (int k = 0; k <= frames; ++k) model.addFrame(traj.frame(frameTime(k)));
        // Independent count: frames k/50 with t_last − 10 ≤ t ≤ t_last, i.e. 10·50 + 1.
        QCOMPARE(model.historySize(), std::size_t{501});
        QCOMPARE(model.historyCapacity(), capacity);  // never grew
        QVERIFY2(std::abs(model.latestS() - frameTime(frames)) < 1e-9, "newest frame is the last fed");
        QVERIFY2(std::abs(model.historyStartS() - (frameTime(frames) - 10.0)) < 1e-9,
                 qPrintable(QStringLiteral("expected the oldest at t_last − 10 s = %1, got %2")
                                .arg(frameTime(frames) - 10.0, 0, 'f', 6)
                                .arg(model.historyStartS(), 0, 'f', 6)));
    }

    void framesFasterThanTheMaxRateAreThinnedNotOverflowingTheWindow() {
        ui::LivePlotModel::Params params;
        params.maxRateHz = 100.0;
        ui::LivePlotModel model(params);
        const Trajectory traj;
        for (int k = 0; k <= 4000; ++k) model.addFrame(traj.frame(k / 200.0));  // 200 Hz for 20 s
        // Every other frame kept (100 Hz): t = 10.00, 10.01, …, 20.00.
        QCOMPARE(model.historySize(), std::size_t{1001});
        QVERIFY(std::abs(model.historyStartS() - 10.0) < 1e-9);
        QVERIFY(model.historySize() <= model.historyCapacity());
    }

    void romSoFarMatchesTheTrajectoryExtremes() {
        ui::LivePlotModel model;
        const Trajectory traj;
        for (int k = 0; k <= 12 * 50; ++k) model.addFrame(traj.frame(k / kRateHz));  // three cycles
        for (int j = 0; j < 5; ++j) {
            const auto rom = model.romSoFar(j);
            QVERIFY(rom.has_value());
            const auto i = static_cast<std::size_t>(j);
            const double minDeg = (traj.centreRad[i] - traj.amplitudeRad[i]) * kDeg;
            const double maxDeg = (traj.centreRad[i] + traj.amplitudeRad[i]) * kDeg;
            // Median of 5 at 50 Hz near a turning point of a 0.25 Hz sine: < 0.12° below the extreme.
            QVERIFY2(std::abs(rom->minRad * kDeg - minDeg) < 0.2 && std::abs(rom->maxRad * kDeg - maxDeg) < 0.2,
                     qPrintable(QStringLiteral("joint %1: expected %2…%3°, got %4…%5°")
                                    .arg(j + 1)
                                    .arg(minDeg)
                                    .arg(maxDeg)
                                    .arg(rom->minRad * kDeg)
                                    .arg(rom->maxRad * kDeg)));
        }
    }

    void oneBadFrameDoesNotMoveTheRom() {
        const Trajectory traj;
        ui::LivePlotModel clean;
        ui::LivePlotModel noisy;
        const int peakFrame = 50;  // q1 peaks at t = 1 s (φ = 0, f = 0.25 Hz)
        for (int k = 0; k <= 8 * 50; ++k) {
            const ui::ArmFrame f = traj.frame(k / kRateHz);
            clean.addFrame(f);
            noisy.addFrame(f);
            if (k == peakFrame) {
                ui::ArmFrame spike = traj.frame((k + 0.5) / kRateHz);  // a valid-flagged outlier at the peak
                for (int j = 0; j < 5; ++j) spike.qRad[j] = (j % 2 == 0) ? 3.0 : -3.0;
                noisy.addFrame(spike);
            }
            if (k == peakFrame + 20) {
                ui::ArmFrame nanFrame = traj.frame((k + 0.5) / kRateHz);
                nanFrame.qRad[0] = std::numeric_limits<double>::quiet_NaN();
                nanFrame.qRad[3] = 40.0;
                noisy.addFrame(nanFrame);
            }
            if (k == peakFrame + 40) {
                ui::ArmFrame flagged = traj.frame((k + 0.5) / kRateHz);
                flagged.valid = false;
                flagged.qRad.setConstant(-2.5);
                noisy.addFrame(flagged);
            }
        }
        QCOMPARE(noisy.invalidFrames(), std::uint64_t{2});  // NaN and flagged; the spike is plausible
        for (int j = 0; j < 5; ++j) {
            const auto a = clean.romSoFar(j);
            const auto b = noisy.romSoFar(j);
            QVERIFY(a && b);
            const auto i = static_cast<std::size_t>(j);
            const double trueMax = (traj.centreRad[i] + traj.amplitudeRad[i]) * kDeg;
            const double trueMin = (traj.centreRad[i] - traj.amplitudeRad[i]) * kDeg;
            QVERIFY2(b->maxRad * kDeg <= trueMax + 1e-9 && b->minRad * kDeg >= trueMin - 1e-9 &&
                         std::abs(b->maxRad - a->maxRad) * kDeg < 0.2 && std::abs(b->minRad - a->minRad) * kDeg < 0.2,
                     qPrintable(QStringLiteral("joint %1: expected about %2…%3° with one outlier, got %4…%5°")
                                    .arg(j + 1)
                                    .arg(a->minRad * kDeg)
                                    .arg(a->maxRad * kDeg)
                                    .arg(b->minRad * kDeg)
                                    .arg(b->maxRad * kDeg)));
        }
        noisy.resetTrial();
        QVERIFY(!noisy.romSoFar(0).has_value());
        QVERIFY(noisy.historySize() > 0);  // a new trial keeps the time history
    }

    void theClockGoingBackClearsTheHistory() {
        ui::LivePlotModel model;
        const Trajectory traj;
        for (int k = 0; k < 100; ++k) model.addFrame(traj.frame(50.0 + k / kRateHz));
        model.addFrame(traj.frame(1.0));
        QCOMPARE(model.historySize(), std::size_t{1});
        QCOMPARE(model.latestS(), 1.0);
    }

    void badParametersAreRejected() {
        ui::LivePlotModel::Params p;
        p.romMedianFrames = 4;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ui::LivePlotModel{p});
        p = {};
        p.windowS = 0.0;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ui::LivePlotModel{p});
    }

    void chartsShowTheModelsPoints() {
        ui::LivePlotsPanel panel;
        panel.resize(900, 1000);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const Trajectory traj;
        const int frames = 12 * 50;  // 12 s: the charts show the last 10 s
        for (int k = 0; k <= frames; ++k) panel.addFrame(traj.frame(frameTime(k)));
        panel.refreshNow();
        const double tLast = frameTime(frames);
        for (int j = 0; j < 5; ++j) {
            QLineSeries* s = panel.anglesChart()->series(j);
            QCOMPARE(s->count(), 501);
            QCOMPARE(s->name(), ui::jointDisplayName(j));
            const QPointF first = s->at(0);
            const QPointF last = s->at(s->count() - 1);
            QVERIFY2(std::abs(first.x() + 10.0) < 1e-9 && std::abs(last.x()) < 1e-12, "x runs from −10 s to 0 s");
            QVERIFY2(std::abs(first.y() - traj.q(j, tLast - 10.0) * kDeg) < 1e-9 &&
                         std::abs(last.y() - traj.q(j, tLast) * kDeg) < 1e-9,
                     qPrintable(QStringLiteral("joint %1: expected %2° … %3°, got %4° … %5°")
                                    .arg(j + 1)
                                    .arg(traj.q(j, tLast - 10.0) * kDeg)
                                    .arg(traj.q(j, tLast) * kDeg)
                                    .arg(first.y())
                                    .arg(last.y())));
        }
        QLineSeries* d = panel.displacementChart()->displacementSeries();
        QCOMPARE(d->count(), 501);
        QVERIFY(std::abs(d->at(250).y() - traj.displacementM(tLast - 5.0) * 100.0) < 1e-9);
        // The levels are horizontal lines across the window at 5 and 10 cm.
        const QLineSeries* caution = panel.displacementChart()->cautionLine();
        const QLineSeries* alert = panel.displacementChart()->alertLine();
        QCOMPARE(caution->count(), 2);
        QCOMPARE(caution->at(0).y(), 5.0);
        QCOMPARE(caution->at(1).y(), 5.0);
        QCOMPARE(alert->at(0).y(), 10.0);
        QCOMPARE(alert->at(1).x() - alert->at(0).x(), 10.0);
        panel.model().setDisplacementLevels(0.04, 0.08);
        panel.refreshNow();
        QCOMPARE(panel.displacementChart()->alertLine()->at(0).y(), 8.0);

        // ROM bars: this trial's range per joint = 2·amplitude (12 s = 3 cycles), in degrees.
        ui::RomChart* rom = panel.romChart();
        QCOMPARE(rom->currentSet()->count(), 5);
        for (int j = 0; j < 5; ++j) {
            const double expected = 2.0 * traj.amplitudeRad[static_cast<std::size_t>(j)] * kDeg;
            QVERIFY2(std::abs(rom->currentSet()->at(j) - expected) < 0.3,
                     qPrintable(QStringLiteral("joint %1 ROM bar: expected %2°, got %3°")
                                    .arg(j + 1)
                                    .arg(expected)
                                    .arg(rom->currentSet()->at(j))));
        }
        // No previous session: one bar set and the empty-state message.
        QVERIFY(rom->previousSet() == nullptr);
        QCOMPARE(rom->barSeries()->count(), 1);
        QVERIFY(rom->emptyMessage()->isVisibleTo(&panel));
        QVERIFY(!panel.anglesChart()->emptyMessage()->isVisibleTo(&panel));

        ui::PreviousSessionRom previous;
        previous.startedAt = QDateTime(QDate(2026, 12, 2), QTime(10, 0), Qt::UTC);
        for (std::size_t j = 0; j < 5; ++j) previous.joints[j] = ui::JointRangeRad{-0.2, 0.2 + 0.1 * double(j)};
        panel.model().setPreviousSession(previous);
        panel.refreshNow();
        QVERIFY(rom->previousSet() != nullptr);
        QCOMPARE(rom->barSeries()->count(), 2);
        QVERIFY(std::abs(rom->previousSet()->at(4) - 0.8 * kDeg) < 1e-9);
        QVERIFY(!rom->emptyMessage()->isVisibleTo(&panel));
        test::saveScreenshot(&panel, "plots-live-en");
        {
            test::ScopedLanguage es("es");
            QCoreApplication::processEvents();  // the language change reaches every chart
            panel.refreshNow();
            test::saveScreenshot(&panel, "plots-live-es");
        }
    }

    // #10: the ROM bars' numbers in the user's language, a decimal comma in
    // Spanish (Qt Charts writes a point unless told the locale).
    void romBarLabelsUseTheLanguagesDecimalSeparator_data() {
        QTest::addColumn<QString>("language");
        QTest::addColumn<QChar>("separator");
        QTest::newRow("en") << QStringLiteral("en") << QChar(u'.');
        QTest::newRow("es") << QStringLiteral("es") << QChar(u',');
    }
    void romBarLabelsUseTheLanguagesDecimalSeparator() {
        QFETCH(QString, language);
        QFETCH(QChar, separator);
        const test::ScopedLanguage scoped(language);
        ui::LivePlotsPanel panel;
        panel.resize(900, 1000);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        const Trajectory traj;
        for (int k = 0; k <= 12 * 50; ++k) panel.addFrame(traj.frame(frameTime(k)));
        panel.refreshNow();
        auto* view = panel.romChart()->findChild<QChartView*>();
        QVERIFY(view != nullptr);
        (void)view->grab();  // lays the bar labels out
        QStringList labels;
        for (QGraphicsItem* item : view->scene()->items()) {
            if (auto* text = dynamic_cast<QGraphicsTextItem*>(item); text && text->isVisible()) {
                const QString t = text->toPlainText();
                if (t.endsWith(QChar(u'°')) && t.size() > 1 && t[0].isDigit()) labels << t;
            }
        }
        // One label per joint: 2·amplitude in degrees, none of them whole.
        QCOMPARE(labels.size(), 5);
        const QChar other = separator == QChar(u',') ? QChar(u'.') : QChar(u',');
        for (const QString& t : labels) {
            QVERIFY2(t.contains(separator) && !t.contains(other),
                     qPrintable(QStringLiteral("ROM label \"%1\" in %2").arg(t, language)));
        }
    }

    // The three charts side by side as in the main window (splitter 3:2:2
    // under the 3D view and the game): at 1366 and 1920 px every legend entry
    // is shown in full, in English and Spanish.
    void legendsShowEveryNameInFullSideBySide_data() {
        QTest::addColumn<QSize>("window");
        QTest::addColumn<QString>("language");
        for (const QSize size : {QSize(1366, 768), QSize(1920, 1080)}) {
            for (const QString& language : {QStringLiteral("en"), QStringLiteral("es")}) {
                QTest::newRow(qPrintable(QStringLiteral("%1x%2-%3").arg(size.width()).arg(size.height()).arg(language)))
                    << size << language;
            }
        }
    }
    void legendsShowEveryNameInFullSideBySide() {
        QFETCH(QSize, window);
        QFETCH(QString, language);
        const test::ScopedLanguage scoped(language);
        ui::LivePlotsPanel panel;
        panel.hide();
        QWidget host;
        auto* layout = new QVBoxLayout(&host);
        auto* live = new QLabel(QStringLiteral("3D view | game"), &host);
        live->setAlignment(Qt::AlignCenter);
        layout->addWidget(live, 3);
        auto* charts = new QSplitter(Qt::Horizontal, &host);
        charts->addWidget(panel.anglesChart());
        charts->addWidget(panel.romChart());
        charts->addWidget(panel.displacementChart());
        charts->setStretchFactor(0, 3);
        charts->setStretchFactor(1, 2);
        charts->setStretchFactor(2, 2);
        layout->addWidget(charts, 2);
        host.resize(window);
        host.show();
        QVERIFY(QTest::qWaitForWindowExposed(&host));
        const Trajectory traj;
        for (int k = 0; k <= 200; ++k) panel.addFrame(traj.frame(frameTime(k)));
        ui::PreviousSessionRom previous;
        previous.startedAt = QDateTime(QDate(2026, 12, 2), QTime(10, 0), Qt::UTC);
        for (std::size_t j = 0; j < 5; ++j) previous.joints[j] = ui::JointRangeRad{-0.2, 0.2 + 0.1 * double(j)};
        panel.model().setPreviousSession(previous);
        panel.refreshNow();
        QCoreApplication::processEvents();

        QStringList angleNames;
        for (int j = 0; j < 5; ++j) angleNames << panel.anglesChart()->series(j)->name();
        const ui::DisplacementChart* d = panel.displacementChart();
        const QStringList displacementNames = {d->displacementSeries()->name(), d->cautionLine()->name(),
                                               d->alertLine()->name()};
        QVERIFY(panel.romChart()->previousSet() != nullptr);
        const QStringList romNames = {panel.romChart()->previousSet()->label(), panel.romChart()->currentSet()->label()};
        const auto check = [&](QLabel* legend, const QStringList& names, const char* chart) {
            QVERIFY(legend != nullptr && legend->isVisibleTo(&host));
            QTextDocument doc;
            doc.setHtml(legend->text());
            const QString shown = doc.toPlainText().replace(QChar(0x00A0), QLatin1Char(' '));
            for (const QString& name : names) {
                QVERIFY2(shown.contains(name), qPrintable(QStringLiteral("%1 legend: expected \"%2\" in \"%3\"")
                                                              .arg(QLatin1String(chart), name, shown)));
            }
            // Every wrapped line fits: the label is as tall as its text needs at its width.
            const int needed = legend->heightForWidth(legend->width());
            QVERIFY2(needed <= legend->height(),
                     qPrintable(QStringLiteral("%1 legend at %2 px wide: expected its %3 px of text to fit, got %4 px")
                                    .arg(QLatin1String(chart))
                                    .arg(legend->width())
                                    .arg(needed)
                                    .arg(legend->height())));
            // The longest entry fits on a line (entries never break inside).
            QVERIFY2(legend->minimumSizeHint().width() <= legend->width() + 1,
                     qPrintable(QStringLiteral("%1 legend: an entry needs %2 px, the label has %3 px")
                                    .arg(QLatin1String(chart))
                                    .arg(legend->minimumSizeHint().width())
                                    .arg(legend->width())));
        };
        // The titles wrap too: each is as tall as its text needs.
        for (QLabel* title : {panel.anglesChart()->title(), panel.romChart()->title(), panel.displacementChart()->title()}) {
            QVERIFY(title != nullptr && !title->text().isEmpty());
            QVERIFY2(title->heightForWidth(title->width()) <= title->height(),
                     qPrintable(QStringLiteral("title \"%1\" at %2 px wide: expected %3 px of text to fit, got %4 px")
                                    .arg(title->text())
                                    .arg(title->width())
                                    .arg(title->heightForWidth(title->width()))
                                    .arg(title->height())));
        }
        // The ROM chart's joint names, as drawn on its axis, are whole (Qt
        // Charts elides a label that does not fit: "Pronación de antebra…").
        {
            QStringList drawn;
            for (QGraphicsItem* item : panel.romChart()->chart()->scene()->items()) {
                if (auto* text = dynamic_cast<QGraphicsTextItem*>(item); text != nullptr && text->isVisible()) {
                    QString plain = text->toPlainText();
                    plain.replace(QChar::LineSeparator, QLatin1Char(' ')).replace(QLatin1Char('\n'), QLatin1Char(' '));
                    drawn << plain.simplified();
                }
            }
            for (int j = 0; j < 5; ++j) {
                const QString name = ui::jointDisplayName(j);
                QVERIFY2(drawn.contains(name), qPrintable(QStringLiteral("ROM axis: expected \"%1\" drawn in full, "
                                                                         "drawn labels: %2")
                                                              .arg(name, drawn.join(QStringLiteral(" | ")))));
            }
        }
        // ... in a font still readable: at least 75 % of the axis's own.
        const QFont base = panel.romChart()->jointLabelBaseFont();
        QVERIFY2(panel.romChart()->jointAxisFont().pointSizeF() >= 0.75 * base.pointSizeF() - 1e-9,
                 qPrintable(QStringLiteral("ROM axis font %1 pt, expected at least 75 %% of %2 pt")
                                .arg(panel.romChart()->jointAxisFont().pointSizeF())
                                .arg(base.pointSizeF())));
        check(panel.anglesChart()->legend(), angleNames, "joint angles");
        check(panel.romChart()->legend(), romNames, "ROM");
        check(panel.displacementChart()->legend(), displacementNames, "displacement");
        test::saveScreenshot(&host, QStringLiteral("plots-side-by-side-%1x%2-%3")
                                        .arg(window.width())
                                        .arg(window.height())
                                        .arg(language));
    }

    void manyFramesCostOneRedrawPerRefreshTick() {
        ui::LivePlotsPanel panel;
        const Trajectory traj;
        const std::uint64_t before = panel.redraws();
        for (int k = 0; k < 500; ++k) panel.addFrame(traj.frame(frameTime(k)));  // 10 s worth, at once
        // The timer redraws once for the batch, then stops with nothing new.
        QVERIFY(QTest::qWaitFor([&] { return panel.redraws() > before; }, 5000));
        QTest::qWait(3 * static_cast<int>(1000.0 / panel.refreshRateHz()));
        QCOMPARE(panel.redraws() - before, std::uint64_t{1});
        QCOMPARE(panel.anglesChart()->series(0)->count(), 500);
    }

    void emptyStatesBeforeAnyFrame() {
        ui::LivePlotsPanel panel;
        panel.resize(900, 1000);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        QCOMPARE(panel.anglesChart()->series(0)->count(), 0);
        QVERIFY(panel.anglesChart()->emptyMessage()->isVisibleTo(&panel));
        QVERIFY(panel.displacementChart()->emptyMessage()->isVisibleTo(&panel));
        QVERIFY(panel.romChart()->emptyMessage()->isVisibleTo(&panel));
        test::saveScreenshot(&panel, "plots-empty-en");
        test::ScopedLanguage es("es");
        test::saveScreenshot(&panel, "plots-empty-es");
    }

    void previousSessionComesFromTheLatestEarlierSessionInTheDatabase() {
        QTemporaryDir dir;
        db::Database database = db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath("clinic.sqlite")));
        db::Actor actor;
        actor.name = QStringLiteral("test-therapist");
        db::Repository repo(database, actor);
        db::Patient p;
        p.recordNumber = QStringLiteral("MRN-7");
        p.familyName = QStringLiteral("Ibáñez");
        p.givenName = QStringLiteral("Lucía");
        const qint64 patientId = repo.addPatient(p);
        QVERIFY(!ui::previousSessionRom(repo, patientId).has_value());  // a first session

        auto addSession = [&](QDateTime startedAt, std::vector<std::array<double, 2>> trialRangesRad) {
            db::Session s;
            s.patientId = patientId;
            s.startedAt = startedAt;
            const qint64 sessionId = repo.addSession(s);
            int index = 1;
            for (const auto& minMax : trialRangesRad) {
                db::Trial t;
                t.sessionId = sessionId;
                t.trialIndex = index++;
                const qint64 trialId = repo.addTrial(t);
                db::TrialResults r;
                for (db::Joint joint : db::kAllJoints) {
                    const double k = 1.0 + 0.1 * static_cast<int>(joint);  // joints differ
                    r.rom.push_back({joint, minMax[0] * k, minMax[1] * k, (minMax[1] - minMax[0]) * k});
                }
                repo.storeTrialResults(trialId, r);
            }
            return sessionId;
        };
        const QDateTime day1(QDate(2026, 11, 20), QTime(9, 0), Qt::UTC);
        const QDateTime day2(QDate(2026, 12, 2), QTime(9, 0), Qt::UTC);
        const QDateTime today(QDate(2026, 12, 16), QTime(9, 0), Qt::UTC);
        addSession(day1, {{-0.5, 1.5}});
        const qint64 s2 = addSession(day2, {{-0.1, 0.8}, {-0.3, 0.6}});  // two trials: union −0.3…0.8
        const qint64 current = addSession(today, {{-0.2, 0.4}});

        const auto previous = ui::previousSessionRom(repo, patientId, current);
        QVERIFY(previous.has_value());
        QCOMPARE(previous->startedAt, day2);
        for (std::size_t j = 0; j < 5; ++j) {
            const double k = 1.0 + 0.1 * static_cast<double>(j);
            QVERIFY(previous->joints[j].has_value());
            QVERIFY2(std::abs(previous->joints[j]->minRad - (-0.3 * k)) < 1e-12 &&
                         std::abs(previous->joints[j]->maxRad - 0.8 * k) < 1e-12,
                     qPrintable(QStringLiteral("joint %1: expected %2…%3 rad, got %4…%5 rad")
                                    .arg(j + 1)
                                    .arg(-0.3 * k)
                                    .arg(0.8 * k)
                                    .arg(previous->joints[j]->minRad)
                                    .arg(previous->joints[j]->maxRad)));
        }
        const auto older = ui::previousSessionRom(repo, patientId, s2);  // excluding day 2: today is newest
        QVERIFY(older.has_value());
        QCOMPARE(older->startedAt, today);
    }
};

ARMREHAB_WIDGET_QTEST_MAIN(LivePlotsTest)
#include "live_plots_test.moc"
