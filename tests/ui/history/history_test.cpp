// SPDX-License-Identifier: GPL-3.0-or-later
// The history view (issue 14): its data and logic alone against the seeded
// patient's formulas, the Fugl-Meyer editor through the audited repository
// with undo/redo, the view's series, hover and click, screenshots EN/ES.
#include "report_seed.h"
#include "widget_test_support.h"

#include "db/audit.h"
#include "db/database.h"
#include "ui/alerts/compensation_map.h"
#include "ui/history/history_logic.h"
#include "ui/history/history_view.h"

#include <QBarCategoryAxis>
#include <QChart>
#include <QFontMetricsF>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QComboBox>
#include <QDateEdit>
#include <QLabel>
#include <QLineSeries>
#include <QScrollArea>
#include <QSet>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <optional>

using namespace armrehab;
using test::ReportSeed;
using test::toDeg;

namespace {

/// The texts Qt Charts draws in a chart (axis labels and titles), as the
/// scene holds them: what the user reads, visible items only.
QStringList drawnTexts(QChart* chart) {
    QStringList texts;
    for (QGraphicsItem* item : chart->scene()->items()) {
        if (auto* text = dynamic_cast<QGraphicsTextItem*>(item); text != nullptr && text->isVisible())
            texts << text->toPlainText();
    }
    return texts;
}

/// Whether the widget shows `text` whole: its width holds the text and the
/// `chrome` (frame, drop-down arrow, calendar button).
bool holdsWhole(const QWidget* widget, const QString& text, int chrome) {
    return widget->width() >= widget->fontMetrics().horizontalAdvance(text) + chrome;
}

}  // namespace

class HistoryTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    std::optional<db::Database> m_db;
    std::optional<db::Repository> m_repo;
    qint64 m_patient = 0;

    /// The seeded patient's history on 6 April 2026, shown at 1400 × 1000.
    bool showSeededPatient(ui::HistoryLogic& logic, ui::HistoryView& view) {
        logic.setToday([] { return QDate(2026, 4, 6); });
        logic.setPatient(m_patient);
        view.resize(1400, 1000);
        view.show();
        return QTest::qWaitForWindowExposed(&view);
    }

    int auditCount(const QString& action, const QString& entity) {
        int n = 0;
        for (const db::AuditEntry& e : db::readAudit(*m_db, m_patient))
            if (e.action == action && e.entity == entity) ++n;
        return n;
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        m_db.emplace(db::openClinicDatabase(db::ConnectionSpec::sqlite(m_dir.filePath(QStringLiteral("clinic.sqlite")))));
        m_repo.emplace(*m_db, db::Actor::tool(QStringLiteral("history-test")));
        m_patient = test::seedReportPatient(*m_repo);
    }

    void progress_data_follows_the_seeded_sessions() {
        const ui::ProgressData d = ui::loadProgressData(*m_repo, m_patient, {}, {});
        QCOMPARE(static_cast<int>(d.sessions.size()), ReportSeed::kAffectedSessions + 1);
        QCOMPARE(d.from, ReportSeed::sessionDay(0));
        QCOMPARE(d.to, ReportSeed::sessionDay(ReportSeed::kAffectedSessions - 1));
        QCOMPARE(d.ageYears.value_or(-1), 68);  // born 14 Mar 1958, period ends 6 Apr 2026
        QCOMPARE(d.ageGroup, ui::AgeGroup::Older);
        for (int j = 0; j < ui::kJointCount; ++j) {
            const ui::JointProgress& jp = d.joints[static_cast<std::size_t>(j)];
            QCOMPARE(static_cast<int>(jp.free.size()), ReportSeed::kAffectedSessions);
            QCOMPARE(static_cast<int>(jp.restrained.size()), ReportSeed::kAffectedSessions);
            QCOMPARE(static_cast<int>(jp.unaffected.size()), 1);
            for (int i = 0; i < ReportSeed::kAffectedSessions; ++i) {
                QVERIFY(std::abs(jp.free[static_cast<std::size_t>(i)].rangeDeg - toDeg(ReportSeed::rangeRad(i, j, false))) < 1e-9);
                QVERIFY(std::abs(jp.restrained[static_cast<std::size_t>(i)].rangeDeg - toDeg(ReportSeed::rangeRad(i, j, true))) < 1e-9);
            }
            QVERIFY(std::abs(jp.unaffected[0].rangeDeg - toDeg(ReportSeed::unaffectedRangeRad(j))) < 1e-9);
            // One trial per kind and session: no repeated pairs, the default MDC.
            QVERIFY(!jp.mdcMeasured);
            QCOMPARE(jp.mdcDeg, 10.0);
            QVERIFY(jp.freeChange && jp.restrainedChange);
            QVERIFY(std::abs(jp.freeChange->changeDeg - toDeg(5 * 0.035)) < 1e-9);
            QVERIFY(std::abs(jp.restrainedChange->changeDeg - toDeg(5 * 0.06)) < 1e-9);
            QCOMPARE(jp.freeChange->beyondMdc, toDeg(5 * 0.035) >= 10.0);
            QVERIFY(jp.restrainedChange->beyondMdc);
        }
        // Older adults' band (Walker; Gill): shoulder flexion 158.5–165°.
        QCOMPARE(d.joints[1].band.lowDeg, 158.5);
        QCOMPARE(d.joints[1].band.highDeg, 165.0);
        // Compensation per direction, from the seed's formulas: movement m → target m % 8.
        std::vector<int> caution(8, 0), alert(8, 0);
        for (int i = 0; i < ReportSeed::kAffectedSessions; ++i) {
            for (bool restrained : {false, true}) {
                for (int e = 0; e < ReportSeed::eventsIn(i, restrained); ++e) {
                    const int target = ReportSeed::eventMovement(e) % 8;
                    (ReportSeed::peakM(e) >= 0.10 ? alert : caution)[static_cast<std::size_t>(target)]++;
                }
            }
        }
        QCOMPARE(d.directions.caution, caution);
        QCOMPARE(d.directions.alert, alert);
        QCOMPARE(d.directions.unassigned, 0);
        // The unaffected-arm session is marked and carries its own ROM.
        const auto other = std::find_if(d.sessions.begin(), d.sessions.end(), [](const auto& s) { return !s.affectedSide; });
        QVERIFY(other != d.sessions.end());
        QCOMPARE(other->startedAt.date(), ReportSeed::unaffectedDay());
        QCOMPARE(static_cast<int>(d.fuglMeyer.size()), 3);
        QCOMPARE(d.fuglMeyerChange.value_or(0), ReportSeed::fmaScore(2) - ReportSeed::fmaScore(0));
    }

    void the_period_filters_sessions_and_a_reversed_period_is_refused() {
        const ui::ProgressData d = ui::loadProgressData(*m_repo, m_patient, ReportSeed::sessionDay(2), ReportSeed::sessionDay(3));
        // Sessions 2 and 3 and the unaffected one on day 17 (between them).
        QCOMPARE(static_cast<int>(d.sessions.size()), 3);
        QCOMPARE(static_cast<int>(d.joints[0].free.size()), 2);
        QVERIFY(std::abs(d.joints[0].freeChange->baselineDeg - toDeg(ReportSeed::rangeRad(2, 0, false))) < 1e-9);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 ui::loadProgressData(*m_repo, m_patient, ReportSeed::sessionDay(3), ReportSeed::sessionDay(2)));
    }

    void the_mdc_is_measured_from_repeated_trials_of_one_kind() {
        db::Patient p;
        p.id = 1;
        p.affectedSide = QStringLiteral("left");
        std::vector<db::SessionSummary> sessions;
        std::array<std::vector<db::RomPoint>, ui::kJointCount> rom;
        // Four sessions with two free trials each; differences 2, −2, 4, −4 degrees.
        const double diffs[] = {2.0, -2.0, 4.0, -4.0};
        for (int i = 0; i < 4; ++i) {
            db::SessionSummary s;
            s.id = 10 + i;
            s.startedAt = QDateTime(QDate(2026, 5, 1 + i), QTime(9, 0), Qt::UTC);
            s.armSide = QStringLiteral("left");
            sessions.push_back(s);
            const double a = 1.0 + 0.01 * i;
            rom[3].push_back({s.id, 100 + 2 * i, s.startedAt, false, 0.0, a, a});
            const double b = a + diffs[i] * std::numbers::pi / 180.0;
            rom[3].push_back({s.id, 101 + 2 * i, s.startedAt, false, 0.0, b, b});
        }
        const ui::ProgressData d = ui::buildProgressData(p, {}, {}, sessions, rom, {}, {}, {}, ui::ProgressParams{});
        const ui::JointProgress& elbow = d.joints[3];
        QVERIFY(elbow.mdcMeasured);
        QCOMPARE(elbow.mdcPairs, 4);
        QVERIFY2(std::abs(elbow.mdcDeg - 1.96 * std::sqrt(10.0)) < 1e-9, qPrintable(QString::number(elbow.mdcDeg)));
        // Fewer pairs than required: the default; a clinic value wins over both.
        ui::ProgressParams fixed;
        fixed.romMdcDeg = 4.5;
        QCOMPARE(ui::buildProgressData(p, {}, {}, sessions, rom, {}, {}, {}, fixed).joints[3].mdcDeg, 4.5);
        ui::ProgressParams strict;
        strict.minRepeatPairs = 5;
        QCOMPARE(ui::buildProgressData(p, {}, {}, sessions, rom, {}, {}, {}, strict).joints[3].mdcDeg, 10.0);
    }

    void fugl_meyer_edits_are_audited_and_undone() {
        ui::HistoryLogic logic(*m_repo);
        logic.setPatient(m_patient);
        QSignalSpy errors(&logic, &ui::HistoryLogic::errorOccurred);
        const int creates = auditCount(QStringLiteral("create"), QStringLiteral("fugl_meyer"));
        const QDate day(2026, 4, 20);
        QVERIFY(logic.addFuglMeyer(day, 45, QStringLiteral("after botox")));
        QCOMPARE(static_cast<int>(logic.data().fuglMeyer.size()), 4);
        QCOMPARE(auditCount(QStringLiteral("create"), QStringLiteral("fugl_meyer")), creates + 1);
        // A second score on the same day and an out-of-range score are refused, nothing stored.
        QVERIFY(!logic.addFuglMeyer(day, 40));
        QVERIFY(!logic.addFuglMeyer(QDate(2026, 4, 21), 67));
        QCOMPARE(errors.count(), 2);
        QCOMPARE(logic.undoStack()->count(), 1);
        // Edit through the model (the table's editor), then undo it.
        ui::FuglMeyerModel* model = logic.fuglMeyerModel();
        QCOMPARE(model->rowCount(), 4);
        QVERIFY(model->setData(model->index(3, ui::FuglMeyerModel::Score), 47));
        QCOMPARE(m_repo->fuglMeyerHistory(m_patient).back().motorScore, 47);
        QCOMPARE(auditCount(QStringLiteral("update"), QStringLiteral("fugl_meyer")), 1);
        logic.undoStack()->undo();
        QCOMPARE(m_repo->fuglMeyerHistory(m_patient).back().motorScore, 45);
        logic.undoStack()->undo();  // the add
        QCOMPARE(static_cast<int>(m_repo->fuglMeyerHistory(m_patient).size()), 3);
        QCOMPARE(auditCount(QStringLiteral("delete"), QStringLiteral("fugl_meyer")), 1);
        logic.undoStack()->redo();
        logic.undoStack()->redo();
        QCOMPARE(m_repo->fuglMeyerHistory(m_patient).back().motorScore, 47);
        // Delete, undo: the score is back with its notes.
        QVERIFY(logic.removeFuglMeyer(day));
        QCOMPARE(static_cast<int>(m_repo->fuglMeyerHistory(m_patient).size()), 3);
        logic.undoStack()->undo();
        QCOMPARE(m_repo->fuglMeyerHistory(m_patient).back().notes, QStringLiteral("after botox"));
        QCOMPARE(errors.count(), 2);
        // Leave the seed as it was for the other tests.
        QVERIFY(logic.removeFuglMeyer(day));
    }

    void the_view_shows_the_logic_and_hover_and_click_reach_it() {
        ui::HistoryLogic logic(*m_repo);
        ui::HistoryView view(logic);
        logic.setPatient(m_patient);
        view.setJoint(3);
        QCOMPARE(view.romLine(ui::RomSeries::Free)->count(), ReportSeed::kAffectedSessions);
        QCOMPARE(view.romLine(ui::RomSeries::Restrained)->count(), ReportSeed::kAffectedSessions);
        QCOMPARE(view.romLine(ui::RomSeries::Unaffected)->count(), 1);
        QCOMPARE(view.fuglMeyerLine()->count(), 3);
        QCOMPARE(view.compensationMap()->map().grandTotal(), logic.data().directions.grandTotal());
        QLineSeries* free = view.romLine(ui::RomSeries::Free);
        const QPointF p = free->at(2);
        QVERIFY(std::abs(p.y() - toDeg(ReportSeed::rangeRad(2, 3, false))) < 1e-9);
        emit free->hovered(p, true);
        QCOMPARE(view.hoverText(), logic.romPointText(3, ui::RomSeries::Free, 2));
        QVERIFY2(view.hoverText().contains(QLocale().toString(toDeg(ReportSeed::rangeRad(2, 3, false)), 'f', 1)),
                 qPrintable(view.hoverText()));
        emit free->hovered(p, false);
        QVERIFY(view.hoverText().isEmpty());
        QSignalSpy opened(&logic, &ui::HistoryLogic::sessionActivated);
        emit free->clicked(p);
        QCOMPARE(opened.count(), 1);
        QCOMPARE(opened.at(0).at(0).toLongLong(), logic.data().joints[3].free[2].sessionId);
    }

    // Issue 10 follow-up: the period picker's presets count back from today
    // (fixed here) and select the seeded sessions by their dates; the date
    // fields set a custom period; a reversed one is refused next to them.
    void the_period_picker_selects_sessions_by_preset_and_by_dates() {
        ui::HistoryLogic logic(*m_repo);
        logic.setToday([] { return QDate(2026, 4, 6); });  // the day of the last seeded session
        ui::HistoryView view(logic);
        logic.setPatient(m_patient);
        QCOMPARE(logic.periodPreset(), ui::HistoryPeriod::All);
        QCOMPARE(static_cast<int>(logic.data().sessions.size()), ReportSeed::kAffectedSessions + 1);
        auto choose = [&view](ui::HistoryPeriod p) {
            QComboBox* box = view.periodBox();
            box->setCurrentIndex(box->findData(static_cast<int>(p)));
            emit box->activated(box->currentIndex());
        };
        // Last 30 days of 6 Apr: from 7 Mar — sessions of 9, 16, 23, 30 Mar and 6 Apr, and the unaffected arm's of 19 Mar.
        choose(ui::HistoryPeriod::Last30Days);
        QCOMPARE(logic.periodFrom(), QDate(2026, 3, 7));
        QCOMPARE(logic.periodTo(), QDate(2026, 4, 6));
        int expected = 0;
        for (int i = 0; i < ReportSeed::kAffectedSessions; ++i) expected += ReportSeed::sessionDay(i) >= QDate(2026, 3, 7);
        expected += ReportSeed::unaffectedDay() >= QDate(2026, 3, 7);
        QCOMPARE(expected, 6);
        QCOMPARE(static_cast<int>(logic.data().sessions.size()), expected);
        QCOMPARE(view.romLine(ui::RomSeries::Free)->count(), ReportSeed::kAffectedSessions - 1);
        QCOMPARE(view.periodFrom()->date(), QDate(2026, 3, 7));
        QCOMPARE(view.periodTo()->date(), QDate(2026, 4, 6));
        // Fugl-Meyer scores of 3 Mar, 21 Mar and 8 Apr: only 21 Mar is in the period.
        QCOMPARE(static_cast<int>(logic.data().fuglMeyer.size()), 1);
        choose(ui::HistoryPeriod::Last3Months);
        QCOMPARE(logic.periodFrom(), QDate(2026, 1, 6));
        QCOMPARE(static_cast<int>(logic.data().sessions.size()), ReportSeed::kAffectedSessions + 1);
        choose(ui::HistoryPeriod::All);
        QVERIFY(!logic.periodFrom().isValid() && !logic.periodTo().isValid());
        QCOMPARE(view.periodFrom()->date(), view.periodFrom()->minimumDate());  // shown as "first session"
        QCOMPARE(static_cast<int>(logic.data().fuglMeyer.size()), 3);

        // Dates typed in the fields: 16–23 Mar holds the sessions of 16 and 23 Mar and the unaffected one of 19 Mar.
        view.periodFrom()->setDate(ReportSeed::sessionDay(2));
        QTest::keyClick(view.periodFrom(), Qt::Key_Return);
        view.periodTo()->setDate(ReportSeed::sessionDay(3));
        QTest::keyClick(view.periodTo(), Qt::Key_Return);
        QCOMPARE(logic.periodPreset(), ui::HistoryPeriod::Custom);
        QCOMPARE(static_cast<ui::HistoryPeriod>(view.periodBox()->currentData().toInt()), ui::HistoryPeriod::Custom);
        QCOMPARE(logic.periodFrom(), ReportSeed::sessionDay(2));
        QCOMPARE(logic.periodTo(), ReportSeed::sessionDay(3));
        QCOMPARE(static_cast<int>(logic.data().sessions.size()), 3);
        QVERIFY(view.periodProblem()->isHidden());
        // A start after the end: said next to the dates; the period shown stays.
        view.periodFrom()->setDate(ReportSeed::sessionDay(4));
        QTest::keyClick(view.periodFrom(), Qt::Key_Return);
        QVERIFY(!view.periodProblem()->isHidden());
        QVERIFY(view.periodProblem()->text().contains(QStringLiteral("after the end")));
        QCOMPARE(logic.periodFrom(), ReportSeed::sessionDay(2));
        QCOMPARE(static_cast<int>(logic.data().sessions.size()), 3);
        // The logic refuses it too, without a reload.
        QSignalSpy errors(&logic, &ui::HistoryLogic::errorOccurred);
        logic.setPeriod(QDate(2026, 4, 1), QDate(2026, 3, 1));
        QCOMPARE(errors.count(), 1);
        QCOMPARE(logic.periodFrom(), ReportSeed::sessionDay(2));

        // A preset follows the calendar: chosen, then the patient shown on a later day.
        choose(ui::HistoryPeriod::Last30Days);
        logic.setToday([] { return QDate(2026, 6, 20); });
        logic.setPatient(m_patient);
        QCOMPARE(logic.periodFrom(), QDate(2026, 5, 21));
        QVERIFY(logic.data().sessions.empty());
    }

    // At 1366×768 the patient page gives the Progress tab about 3/5 of the
    // width (the list takes the rest) and what is left of the height under
    // the menu, tabs and status bar: every chart's title and legend are shown
    // in full there (wrapped, not elided or clipped), in English and Spanish.
    void titles_and_legends_are_whole_in_the_patient_page_of_a_1366x768_screen() {
        for (const QString& language : {QStringLiteral("en"), QStringLiteral("es")}) {
            const QLocale before;
            test::ScopedLanguage scoped(language);
            if (language == QLatin1String("es")) QLocale::setDefault(QLocale(QStringLiteral("es")));
            ui::HistoryLogic logic(*m_repo);
            ui::HistoryView view(logic);
            logic.setPatient(m_patient);
            const QSize page(1366 * 3 / 5 - 20, 768 - 150);
            view.resize(page);
            view.show();
            QVERIFY(QTest::qWaitForWindowExposed(&view));
            QVERIFY2(view.width() <= page.width() && view.height() <= page.height(),
                     qPrintable(QStringLiteral("%1: the view needs %2×%3 px, the page has %4×%5")
                                    .arg(language)
                                    .arg(view.width())
                                    .arg(view.height())
                                    .arg(page.width())
                                    .arg(page.height())));
            // The charts scroll up and down, never sideways.
            QScrollArea* scroll = view.chartsScrollArea();
            QVERIFY(scroll->widget()->width() <= scroll->viewport()->width());
            using C = ui::HistoryView::Chart;
            for (const C chart : {C::Rom, C::Compensation, C::FuglMeyer}) {
                const QString name = QStringLiteral("%1 chart %2").arg(language).arg(static_cast<int>(chart));
                QChart* qchart = chart == C::Rom ? view.romChart() : chart == C::Compensation ? view.compensationChart()
                                                                                             : view.fuglMeyerChart();
                QVERIFY2(!qchart->legend()->isVisible(), qPrintable(name + ": Qt Charts' own legend elides; it must be hidden"));
                QVERIFY2(qchart->title().isEmpty(), qPrintable(name + ": Qt Charts' own title elides"));
                for (QLabel* label : {view.chartTitle(chart), view.chartLegend(chart)}) {
                    QVERIFY(label->wordWrap());
                    QVERIFY2(label->isVisible() && label->width() > 0, qPrintable(name));
                    QVERIFY2(label->heightForWidth(label->width()) <= label->height(),
                             qPrintable(QStringLiteral("%1: %2 needs %3 px of height at %4 px, has %5")
                                            .arg(name, label->objectName())
                                            .arg(label->heightForWidth(label->width()))
                                            .arg(label->width())
                                            .arg(label->height())));
                    QVERIFY2(label->geometry().right() <= label->parentWidget()->width(), qPrintable(name));
                }
                // Every series in the chart has its entry, spelled out.
                const QStringList entries = view.legendEntries(chart);
                QVERIFY(!entries.isEmpty());
                for (QAbstractSeries* series : qchart->series()) {
                    if (series->name().isEmpty()) continue;
                    QVERIFY2(entries.contains(series->name()), qPrintable(name + ": no entry for " + series->name()));
                }
                const QString shown = view.chartLegend(chart)->text();
                for (const QString& e : entries) QVERIFY2(shown.contains(e.toHtmlEscaped()), qPrintable(name + ": " + e));
            }
            // The session dates under the compensation bars fit their bars (Qt Charts elides wider ones).
            auto* categories = qobject_cast<QBarCategoryAxis*>(view.compensationChart()->axes(Qt::Horizontal).value(0));
            QVERIFY(categories != nullptr && categories->count() == ReportSeed::kAffectedSessions + 1);
            const QFontMetricsF metrics(categories->labelsFont());
            const double perBar = view.compensationChart()->plotArea().width() / categories->count();
            for (const QString& c : categories->categories()) {
                QVERIFY2(metrics.horizontalAdvance(c) < perBar,
                         qPrintable(QStringLiteral("%1: '%2' needs %3 px, a bar has %4").arg(language, c).arg(metrics.horizontalAdvance(c)).arg(perBar)));
            }
            QVERIFY(!test::saveScreenshot(&view, QStringLiteral("history-patient-page-") + language).isEmpty());
            // Scrolled down to the Fugl-Meyer row: its legend is there in full as well.
            scroll->ensureWidgetVisible(view.chartLegend(C::FuglMeyer));
            QVERIFY(!test::saveScreenshot(&view, QStringLiteral("history-patient-page-scrolled-") + language).isEmpty());
            QLocale::setDefault(before);
        }
    }

    // The therapist switches to Spanish with the history open (the settings
    // change the language at once): the dates, the month names on the charts'
    // axes and the widths of the period's controls follow, and every axis
    // still has its numbers (Qt Charts prints nothing for "%d" once numbers
    // are localised).
    void a_language_change_with_the_history_open_relocalises_dates_axes_and_widths() {
        ui::HistoryLogic logic(*m_repo);
        ui::HistoryView view(logic);
        QVERIFY(showSeededPatient(logic, view));
        const auto settle = [] {
            QCoreApplication::processEvents();
            QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
            QCoreApplication::processEvents();
        };
        const QLocale before;
        QEvent change(QEvent::LanguageChange);
        {
            test::ScopedLanguage es(QStringLiteral("es"));
            QVERIFY(es.loaded());
            QLocale::setDefault(QLocale(QLocale::Spanish, QLocale::Spain));
            QCoreApplication::sendEvent(&view, &change);
            settle();
            // Day before month, four-digit year; the open start in words.
            QCOMPARE(view.periodTo()->text(), QStringLiteral("6/4/2026"));
            QCOMPARE(view.periodFrom()->text(), QStringLiteral("primera sesión"));
            QVERIFY2(holdsWhole(view.periodFrom(), view.periodFrom()->text(), 16),
                     qPrintable(QStringLiteral("%1 px for '%2'").arg(view.periodFrom()->width()).arg(view.periodFrom()->text())));
            QCOMPARE(view.periodBox()->currentText(), QStringLiteral("Todas las sesiones"));
            QVERIFY2(holdsWhole(view.periodBox(), view.periodBox()->currentText(), 16),
                     qPrintable(QStringLiteral("%1 px for '%2'").arg(view.periodBox()->width()).arg(view.periodBox()->currentText())));
            // Spanish month names on the date axes ("7 abr", not "7 Apr"),
            // and the Fugl-Meyer axis' 0…66 still drawn.
            const QStringList rom = drawnTexts(view.romChart());
            const QStringList fma = drawnTexts(view.fuglMeyerChart());
            const QString april = QLocale().toString(QDate(2026, 4, 7), QStringLiteral("MMM"));
            QVERIFY2(!rom.filter(april).isEmpty() && rom.filter(QStringLiteral("Apr")).isEmpty(),
                     qPrintable(april + QStringLiteral(": ") + rom.join(QStringLiteral(" | "))));
            QVERIFY2(fma.contains(QStringLiteral("0")) && fma.contains(QStringLiteral("66")),
                     qPrintable(fma.join(QStringLiteral(" | "))));
            QLocale::setDefault(before);
        }
        // And back: the first language's dates, month names and numbers.
        QCoreApplication::sendEvent(&view, &change);
        settle();
        QCOMPARE(view.periodTo()->text(), QLocale().toString(QDate(2026, 4, 6), view.periodTo()->displayFormat()));
        const QStringList rom = drawnTexts(view.romChart());
        QVERIFY2(!rom.filter(QLocale().toString(QDate(2026, 4, 7), QStringLiteral("MMM"))).isEmpty(),
                 qPrintable(rom.join(QStringLiteral(" | "))));
        QVERIFY(drawnTexts(view.fuglMeyerChart()).contains(QStringLiteral("66")));
    }

    // A new period rebuilds the charts: after one turn of the event loop the
    // axes show the new range's labels only (Qt Charts deleted a replaced
    // axis' labels later, so the old and the new were drawn on top of each
    // other: "150" twice, "14 Mar" over "11 Mar").
    void a_new_period_redraws_the_axes_without_the_old_labels() {
        ui::HistoryLogic logic(*m_repo);
        ui::HistoryView view(logic);
        QVERIFY(showSeededPatient(logic, view));
        for (const ui::HistoryPeriod period : {ui::HistoryPeriod::Last30Days, ui::HistoryPeriod::All,
                                                ui::HistoryPeriod::Last3Months}) {
            logic.setPeriodPreset(period);
            QCoreApplication::processEvents();
            for (QChart* chart : {view.romChart(), view.compensationChart(), view.fuglMeyerChart()}) {
                QStringList texts = drawnTexts(chart);
                texts.removeAll(QString());
                const QSet<QString> distinct(texts.begin(), texts.end());
                QVERIFY2(distinct.size() == texts.size(), qPrintable(texts.join(QStringLiteral(" | "))));
            }
        }
        // The last 3 months start on 6 Jan: the date axes begin there.
        const QString start = QLocale().toString(QDate(2026, 1, 6), QStringLiteral("d MMM"));
        QVERIFY2(drawnTexts(view.romChart()).contains(start), qPrintable(drawnTexts(view.romChart()).join(QStringLiteral(" | "))));
    }

    void screenshots_in_english_and_spanish() {
        ui::HistoryLogic logic(*m_repo);
        ui::HistoryView view(logic);
        logic.setPatient(m_patient);
        view.resize(1400, 1000);
        view.show();
        QVERIFY(!test::saveScreenshot(&view, QStringLiteral("history-en")).isEmpty());
        logic.setToday([] { return QDate(2026, 4, 6); });
        logic.setPeriodPreset(ui::HistoryPeriod::Last30Days);
        QVERIFY(!test::saveScreenshot(&view, QStringLiteral("history-last-30-days-en")).isEmpty());
        {
            const QLocale before;
            test::ScopedLanguage es(QStringLiteral("es"));
            QLocale::setDefault(QLocale(QStringLiteral("es")));
            logic.reload();
            QVERIFY(!test::saveScreenshot(&view, QStringLiteral("history-last-30-days-es")).isEmpty());
            logic.setPeriodPreset(ui::HistoryPeriod::All);
            QVERIFY(!test::saveScreenshot(&view, QStringLiteral("history-es")).isEmpty());
            QLocale::setDefault(before);
        }
        ui::HistoryLogic empty(*m_repo);
        ui::HistoryView none(empty);
        none.resize(1200, 900);
        none.show();
        QVERIFY(!test::saveScreenshot(&none, QStringLiteral("history-empty-en")).isEmpty());
    }
};

ARMREHAB_WIDGET_QTEST_MAIN(HistoryTest)
#include "history_test.moc"
