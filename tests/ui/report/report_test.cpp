// SPDX-License-Identifier: GPL-3.0-or-later
// The printed progress report of a seeded patient (issue 14): the PDF's pages
// rasterised with pdftoppm and checked in the chart boxes of the renderer's
// layout, its text (pdftotext) against the seeded values, the GUI's QPrinter
// path against the armrehab-cli process, A4 and Letter, English and Spanish
// (a page of each saved as a screenshot).
#include "report_seed.h"
#include "widget_test_support.h"

#include "db/database.h"
#include "ui/history/progress_data.h"
#include "ui/report/report_printing.h"
#include "ui/report/report_renderer.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <optional>

using namespace armrehab;
using test::ReportSeed;

namespace {

struct Run {
    int exitCode = -1;
    QString out;
    QString err;
};

Run run(const QString& program, const QStringList& args) {
    QProcess p;
    p.start(program, args);
    Run r;
    if (!p.waitForFinished(60000)) {
        p.kill();
        r.err = QStringLiteral("%1 did not finish").arg(program);
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

/// The PDF's text; `raw`: in drawing order (independent of where the words land).
QString pdfText(const QString& pdf, bool raw = false) {
    QStringList args = {QStringLiteral("-enc"), QStringLiteral("UTF-8"), pdf, QStringLiteral("-")};
    if (raw) args.prepend(QStringLiteral("-raw"));
    const Run r = run(QStringLiteral("pdftotext"), args);
    return r.exitCode == 0 ? r.out : QString();
}

int pdfPages(const QString& pdf) {
    const Run r = run(QStringLiteral("pdfinfo"), {pdf});
    const auto m = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(r.out);
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

QString pdfPageSize(const QString& pdf) {
    const Run r = run(QStringLiteral("pdfinfo"), {pdf});
    const auto m = QRegularExpression(QStringLiteral("Page size:\\s+([0-9.]+) x ([0-9.]+) pts")).match(r.out);
    return m.hasMatch() ? QStringLiteral("%1x%2").arg(qRound(m.captured(1).toDouble())).arg(qRound(m.captured(2).toDouble()))
                        : r.out;
}

/// Rasterises every page at 72 dpi (1 px = 1 pt) into `dir`; returns the images in page order.
std::vector<QImage> rasterise(const QString& pdf, const QString& dir) {
    run(QStringLiteral("pdftoppm"), {QStringLiteral("-r"), QStringLiteral("72"), QStringLiteral("-png"), pdf,
                                     QDir(dir).filePath(QStringLiteral("page"))});
    std::vector<QImage> pages;
    QStringList files = QDir(dir).entryList({QStringLiteral("page*.png")}, QDir::Files, QDir::Name);
    for (const QString& f : files) pages.emplace_back(QDir(dir).filePath(f));
    return pages;
}

int pixelsNear(const QImage& image, const QRectF& rectPt, const QColor& colour, int tolerance = 40) {
    const QRect r = rectPt.toAlignedRect().intersected(image.rect());
    int n = 0;
    for (int y = r.top(); y <= r.bottom(); ++y) {
        for (int x = r.left(); x <= r.right(); ++x) {
            const QColor c = image.pixelColor(x, y);
            if (std::abs(c.red() - colour.red()) + std::abs(c.green() - colour.green()) +
                    std::abs(c.blue() - colour.blue()) <= tolerance)
                ++n;
        }
    }
    return n;
}

int nonWhite(const QImage& image, const QRectF& rectPt) {
    const QRect r = rectPt.toAlignedRect().intersected(image.rect());
    int n = 0;
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x)
            if (image.pixelColor(x, y).lightness() < 245) ++n;
    return n;
}

QString squash(QString s) { return s.simplified(); }

}  // namespace

class ReportTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_dir;
    std::optional<db::Database> m_db;
    std::optional<db::Repository> m_repo;
    qint64 m_patient = 0;
    const QDate m_from{2026, 3, 1};
    const QDate m_to{2026, 4, 30};

    ui::ReportRenderer report(const QString& language = QStringLiteral("en"),
                              QPageSize page = QPageSize(QPageSize::A4)) {
        ui::ReportOptions o;
        o.locale = QLocale(language);
        o.pageSize = page;
        o.clinicName = QStringLiteral("Clínica Test");
        o.therapistNotes = QStringLiteral("Keeps the trunk still with the restraint.");
        return ui::ReportRenderer(ui::loadProgressData(*m_repo, m_patient, m_from, m_to), o);
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        m_db.emplace(db::openClinicDatabase(db::ConnectionSpec::sqlite(m_dir.filePath(QStringLiteral("clinic.sqlite")))));
        m_repo.emplace(*m_db, db::Actor::tool(QStringLiteral("report-test")));
        m_patient = test::seedReportPatient(*m_repo);
        for (const char* tool : {"pdftoppm", "pdftotext", "pdfinfo"}) {
            if (run(QString::fromLatin1(tool), {QStringLiteral("-v")}).exitCode < 0)
                QFAIL(qPrintable(QStringLiteral("%1 is missing: apt-get install poppler-utils").arg(QLatin1String(tool))));
        }
    }

    void pdf_pages_match_the_layout_and_every_chart_box_shows_its_series() {
        const ui::ReportRenderer r = report();
        const ui::ReportLayout layout = r.layout();
        const QString pdf = m_dir.filePath(QStringLiteral("charts.pdf"));
        r.writePdf(pdf);
        QCOMPARE(pdfPages(pdf), layout.pageCount);
        QVERIFY2(layout.pageCount >= 2, qPrintable(QStringLiteral("expected several pages, got %1").arg(layout.pageCount)));
        QCOMPARE(pdfPageSize(pdf), QStringLiteral("595x842"));
        QTemporaryDir png;
        const auto pages = rasterise(pdf, png.path());
        QCOMPARE(static_cast<int>(pages.size()), layout.pageCount);
        int romCharts = 0;
        bool map = false, bars = false, fma = false;
        for (const ui::ReportBox& b : layout.boxes) {
            const QImage& page = pages.at(static_cast<std::size_t>(b.page));
            const QString where = QStringLiteral("box kind %1 joint %2 on page %3")
                                      .arg(static_cast<int>(b.kind)).arg(b.joint).arg(b.page + 1);
            QVERIFY2(b.rectPt.right() <= page.width() && b.rectPt.bottom() <= page.height(), qPrintable(where));
            switch (b.kind) {
                case ui::ReportBoxKind::RomChart: {
                    ++romCharts;
                    // Both affected-side series (6 sessions each) and the normative band.
                    const int blue = pixelsNear(page, b.plotPt, ui::ReportColours::free());
                    const int orange = pixelsNear(page, b.plotPt, ui::ReportColours::restrained());
                    QVERIFY2(blue > 30, qPrintable(QStringLiteral("%1: expected the free series, got %2 blue pixels").arg(where).arg(blue)));
                    QVERIFY2(orange > 15, qPrintable(QStringLiteral("%1: expected the restrained series, got %2 orange pixels").arg(where).arg(orange)));
                    const int violet = pixelsNear(page, b.plotPt, ui::ReportColours::mdc(), 12);
                    QVERIFY2(violet > 100, qPrintable(QStringLiteral("%1: expected the MDC band, got %2 pixels").arg(where).arg(violet)));
                    break;
                }
                case ui::ReportBoxKind::CompensationMap: {
                    map = true;
                    // Sectors with events are coloured between light yellow and dark red.
                    const int coloured = pixelsNear(page, b.plotPt, QColor(0xD8, 0x70, 0x51), 120);
                    QVERIFY2(coloured > 200, qPrintable(QStringLiteral("%1: expected coloured sectors, got %2").arg(where).arg(coloured)));
                    break;
                }
                case ui::ReportBoxKind::CompensationChart: {
                    bars = true;
                    const int red = pixelsNear(page, b.plotPt, ui::ReportColours::bars());
                    QVERIFY2(red > 100, qPrintable(QStringLiteral("%1: expected alert bars, got %2").arg(where).arg(red)));
                    break;
                }
                case ui::ReportBoxKind::FuglMeyerChart: {
                    fma = true;
                    const int green = pixelsNear(page, b.plotPt, ui::ReportColours::fma());
                    QVERIFY2(green > 30, qPrintable(QStringLiteral("%1: expected the FMA line, got %2").arg(where).arg(green)));
                    break;
                }
                case ui::ReportBoxKind::SessionTable:
                case ui::ReportBoxKind::NotesBox:
                    QVERIFY2(nonWhite(page, b.rectPt) > 50, qPrintable(where));
                    break;
            }
        }
        QCOMPARE(romCharts, 5);
        QVERIFY(map && bars && fma);
        // Outside the boxes, the margins stay blank (nothing drawn off the layout).
        QCOMPARE(nonWhite(pages.front(), QRectF(0, 70, 40, 700)), 0);
    }

    void pdf_text_holds_patient_period_session_values_and_the_mdc_statement() {
        const QString pdf = m_dir.filePath(QStringLiteral("text.pdf"));
        report().writePdf(pdf);
        const QString text = pdfText(pdf);
        const QString flat = squash(text);
        QVERIFY2(flat.contains(QStringLiteral("Pérez García, María José")), qPrintable(text.left(600)));
        QVERIFY(flat.contains(ReportSeed::recordNumber()));
        QVERIFY2(flat.contains(QStringLiteral("1 Mar 2026 to 30 Apr 2026")), qPrintable(text.left(800)));
        QVERIFY(flat.contains(QStringLiteral("minimal detectable change (MDC)")));
        QVERIFY(flat.contains(QStringLiteral("Clínica Test")));
        QVERIFY(flat.contains(QStringLiteral("Keeps the trunk still with the restraint.")));
        // Session table: each affected session's free-trial ROM per joint, degrees with one decimal.
        for (int i = 0; i < ReportSeed::kAffectedSessions; ++i) {
            for (int j = 0; j < 5; ++j) {
                const QString v = QString::number(test::toDeg(ReportSeed::rangeRad(i, j, false)), 'f', 1);
                QVERIFY2(text.contains(v), qPrintable(QStringLiteral("session %1 joint %2: expected %3 in the text").arg(i).arg(j).arg(v)));
            }
            // Events (alerts): free + restrained trial, every second event an alert.
            const int events = ReportSeed::eventsIn(i, false) + ReportSeed::eventsIn(i, true);
            const int alerts = (ReportSeed::eventsIn(i, false) + 1) / 2 + 1;
            QVERIFY2(text.contains(QStringLiteral("%1 (%2)").arg(events).arg(alerts)),
                     qPrintable(QStringLiteral("session %1: expected events %2 (%3)").arg(i).arg(events).arg(alerts)));
        }
        // The unaffected arm's session is listed as the other arm.
        QVERIFY(flat.contains(QStringLiteral("right (other arm)")));
        // Change of shoulder flexion without restraint: 5 × 0.035 rad; no repeated trials of one kind → default MDC 10°.
        const QString change = QStringLiteral("+") + QString::number(test::toDeg(5 * 0.035), 'f', 1);
        QVERIFY2(flat.contains(change), qPrintable(change));
        QVERIFY(flat.contains(QStringLiteral("Page 1 of")));
        // FMA 28 → 41: +13 points, beyond the MDC of 6.82.
        QVERIFY(flat.contains(QStringLiteral("From 28 to 41 points (+13)")));
    }

    void the_gui_printer_and_the_cli_process_print_the_same_text() {
        const QString guiPdf = m_dir.filePath(QStringLiteral("gui.pdf"));
        const QString cliPdf = m_dir.filePath(QStringLiteral("cli.pdf"));
        ui::exportReportPdf(report(), guiPdf);
        const Run cli = run(QStringLiteral(ARMREHAB_CLI_PATH),
                            {QStringLiteral("report"), ReportSeed::recordNumber(), QStringLiteral("--from"),
                             QStringLiteral("2026-03-01"), QStringLiteral("--to"), QStringLiteral("2026-04-30"),
                             QStringLiteral("--out"), cliPdf, QStringLiteral("--clinic"), QStringLiteral("Clínica Test"),
                             QStringLiteral("--notes"), QStringLiteral("Keeps the trunk still with the restraint."),
                             QStringLiteral("--database"), m_dir.filePath(QStringLiteral("clinic.sqlite"))});
        QVERIFY2(cli.exitCode == 0, qPrintable(cli.out + cli.err));
        const QString a = pdfText(guiPdf, true);
        const QString b = pdfText(cliPdf, true);
        QVERIFY(!a.isEmpty());
        const QString sa = squash(a);
        const QString sb = squash(b);
        qsizetype at = 0;
        while (at < sa.size() && at < sb.size() && sa[at] == sb[at]) ++at;
        QVERIFY2(sa == sb, qPrintable(QStringLiteral("GUI and CLI texts differ at %1:\nGUI: ...%2\nCLI: ...%3")
                                           .arg(at).arg(sa.mid(std::max<qsizetype>(0, at - 40), 120), sb.mid(std::max<qsizetype>(0, at - 40), 120))));
        QCOMPARE(pdfPages(guiPdf), pdfPages(cliPdf));
    }

    void letter_and_spanish_reports_use_their_paper_dates_and_numbers() {
        const QString letter = m_dir.filePath(QStringLiteral("letter.pdf"));
        const ui::ReportRenderer r = report(QStringLiteral("en"), QPageSize(QPageSize::Letter));
        r.writePdf(letter);
        QCOMPARE(pdfPageSize(letter), QStringLiteral("612x792"));
        QCOMPARE(pdfPages(letter), r.layout().pageCount);

        const QString es = m_dir.filePath(QStringLiteral("es.pdf"));
        report(QStringLiteral("es")).writePdf(es);
        const QString text = squash(pdfText(es));
        // Spanish dates (month names) and decimal commas, whatever the translation state of the texts.
        QVERIFY2(text.contains(QStringLiteral("1 mar 2026")), qPrintable(text.left(600)));
        QVERIFY2(text.contains(QStringLiteral("30 abr 2026")), qPrintable(text.left(600)));
        const QString v = QString::number(test::toDeg(ReportSeed::rangeRad(0, 1, false)), 'f', 1).replace(QLatin1Char('.'), QLatin1Char(','));
        QVERIFY2(text.contains(v), qPrintable(v));

        // A page of each language for review.
        for (const auto& [file, name] : {std::pair{m_dir.filePath(QStringLiteral("text.pdf")), QStringLiteral("report-en")},
                                         std::pair{es, QStringLiteral("report-es")}}) {
            if (!QFile::exists(file)) report().writePdf(file);
            QTemporaryDir png;
            const auto pages = rasterise(file, png.path());
            QVERIFY(!pages.empty());
            for (std::size_t p = 0; p < pages.size() && (name == QStringLiteral("report-en") || p < 2); ++p) {
                run(QStringLiteral("pdftoppm"), {QStringLiteral("-r"), QStringLiteral("110"), QStringLiteral("-png"),
                                                 QStringLiteral("-f"), QString::number(p + 1), QStringLiteral("-l"),
                                                 QString::number(p + 1), QStringLiteral("-singlefile"), file,
                                                 QDir(test::screenshotDirectory()).filePath(QStringLiteral("%1-page%2").arg(name).arg(p + 1))});
                QVERIFY(QFile::exists(QDir(test::screenshotDirectory()).filePath(QStringLiteral("%1-page%2.png").arg(name).arg(p + 1))));
            }
        }
    }

    void a_bad_output_file_is_a_clear_error() {
        try {
            report().writePdf(QStringLiteral("/nonexistent-folder/report.pdf"));
            QFAIL("expected an error");
        } catch (const std::runtime_error& e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("/nonexistent-folder/report.pdf")), e.what());
        }
    }

    /// Measurement, run by hand: ARMREHAB_BENCH=1 ui_report_tests bench_report_of_100_sessions
    void bench_report_of_100_sessions() {
        if (qEnvironmentVariableIsEmpty("ARMREHAB_BENCH")) QSKIP("measurement: set ARMREHAB_BENCH=1");
        QTemporaryDir dir;
        db::Database database = db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath(QStringLiteral("big.sqlite"))));
        db::Repository repo(database, db::Actor::tool(QStringLiteral("bench")));
        db::Patient p;
        p.recordNumber = QStringLiteral("B-100");
        p.familyName = QStringLiteral("Bench");
        p.givenName = QStringLiteral("Hundred");
        p.affectedSide = QStringLiteral("left");
        const qint64 id = repo.addPatient(p);
        for (int i = 0; i < 100; ++i) {
            db::Session s;
            s.patientId = id;
            s.startedAt = QDateTime(QDate(2025, 1, 6).addDays(3 * i), QTime(9, 0), Qt::UTC);
            s.armSide = QStringLiteral("left");
            const qint64 sid = repo.addSession(s);
            for (int k = 0; k < 2; ++k) {
                db::Trial t;
                t.sessionId = sid;
                t.trialIndex = k;
                t.trunkRestraint = k == 1;
                const qint64 tid = repo.addTrial(t);
                std::array<double, 5> ranges{};
                for (int j = 0; j < 5; ++j) ranges[static_cast<std::size_t>(j)] = 1.0 + 0.003 * i + 0.1 * j - 0.1 * k;
                repo.storeTrialResults(tid, test::seedResults(ranges, i % 7, 0.08));
            }
        }
        QElapsedTimer load;
        load.start();
        ui::ProgressData data = ui::loadProgressData(repo, id, {}, {});
        const qint64 loadMs = load.elapsed();
        ui::ReportOptions o;
        const ui::ReportRenderer r(std::move(data), o);
        QElapsedTimer t;
        t.start();
        const int reps = 5;
        for (int k = 0; k < reps; ++k) r.writePdf(dir.filePath(QStringLiteral("big.pdf")));
        qInfo("report of 100 sessions: load %lld ms, render+write %.1f ms per PDF (%d pages, %lld bytes)", loadMs,
              static_cast<double>(t.elapsed()) / reps, r.layout().pageCount,
              static_cast<long long>(QFileInfo(dir.filePath(QStringLiteral("big.pdf"))).size()));
    }
};

ARMREHAB_WIDGET_QTEST_MAIN(ReportTest)
#include "report_test.moc"
