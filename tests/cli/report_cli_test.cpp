// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-cli report as a process: a PDF of the seeded patient (pages,
// text), Spanish, Letter, and the errors and exit codes of bad input.
#include "cli_runner.h"

#include "report_seed.h"

#include "db/database.h"
#include "db/schema.h"

#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using armrehab::test::CliResult;
using armrehab::test::ReportSeed;
using armrehab::test::runCli;

namespace {

std::string show(const CliResult& r) { return (r.out + QStringLiteral("\n--- stderr:\n") + r.err).toStdString(); }

QString tool(const QString& program, const QStringList& args) {
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(30000)) return {};
    return QString::fromUtf8(p.readAllStandardOutput());
}

class ReportCli : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_dir.isValid());
        m_file = m_dir.filePath(QStringLiteral("clinic.sqlite"));
        const armrehab::db::Database db =
            armrehab::db::openClinicDatabase(armrehab::db::ConnectionSpec::sqlite(m_file));
        armrehab::db::Repository repo(db, armrehab::db::Actor::tool(QStringLiteral("report-cli-test")));
        armrehab::test::seedReportPatient(repo);
    }
    QStringList args(QStringList extra) const {
        QStringList a = {QStringLiteral("report"), ReportSeed::recordNumber(), QStringLiteral("--database"), m_file};
        return a + extra;
    }
    QTemporaryDir m_dir;
    QString m_file;
};

}  // namespace

TEST_F(ReportCli, writes_the_pdf_of_a_seeded_patient_with_its_period_and_sessions) {
    const QString pdf = m_dir.filePath(QStringLiteral("report.pdf"));
    const CliResult r = runCli(args({"--from", "2026-03-01", "--to", "2026-03-31", "--out", pdf}));
    ASSERT_EQ(r.exitCode, 0) << show(r);
    EXPECT_TRUE(r.out.contains(pdf)) << show(r);
    ASSERT_TRUE(QFileInfo(pdf).size() > 0);
    const QString info = tool(QStringLiteral("pdfinfo"), {pdf});
    const auto pages = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(info);
    ASSERT_TRUE(pages.hasMatch()) << info.toStdString();
    EXPECT_GE(pages.captured(1).toInt(), 2);
    EXPECT_TRUE(r.out.contains(QStringLiteral("%1 pages").arg(pages.captured(1)))) << show(r);
    const QString text = tool(QStringLiteral("pdftotext"), {QStringLiteral("-enc"), QStringLiteral("UTF-8"), pdf, QStringLiteral("-")}).simplified();
    EXPECT_TRUE(text.contains(QStringLiteral("Pérez García, María José"))) << text.left(500).toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("1 Mar 2026 to 31 Mar 2026"))) << text.left(500).toStdString();
    // March holds sessions 0..4 (2, 9, 16, 23, 30 Mar) and the unaffected one (19 Mar); April's is out.
    EXPECT_TRUE(text.contains(QString::number(armrehab::test::toDeg(ReportSeed::rangeRad(4, 1, false)), 'f', 1)));
    EXPECT_FALSE(text.contains(QString::number(armrehab::test::toDeg(ReportSeed::rangeRad(5, 1, false)), 'f', 1)));
    EXPECT_TRUE(text.contains(QStringLiteral("minimal detectable change")));
}

TEST_F(ReportCli, spanish_letter_report_has_spanish_dates_and_letter_pages) {
    const QString pdf = m_dir.filePath(QStringLiteral("informe.pdf"));
    const CliResult r = runCli(args({"--out", pdf, "--language", "es", "--page", "letter"}));
    ASSERT_EQ(r.exitCode, 0) << show(r);
    EXPECT_TRUE(tool(QStringLiteral("pdfinfo"), {pdf}).contains(QStringLiteral("612 x 792 pts")));
    const QString text = tool(QStringLiteral("pdftotext"), {QStringLiteral("-enc"), QStringLiteral("UTF-8"), pdf, QStringLiteral("-")}).simplified();
    // Whole history: 2 Mar to 6 Apr; Spanish month abbreviations and decimal commas.
    EXPECT_TRUE(text.contains(QStringLiteral("2 mar 2026"))) << text.left(500).toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("6 abr 2026"))) << text.left(500).toStdString();
    EXPECT_TRUE(text.contains(QString::number(armrehab::test::toDeg(ReportSeed::rangeRad(0, 1, false)), 'f', 1)
                                  .replace(QLatin1Char('.'), QLatin1Char(','))));
}

TEST_F(ReportCli, bad_input_gets_a_specific_error_and_exit_code) {
    const QString pdf = m_dir.filePath(QStringLiteral("x.pdf"));
    CliResult r = runCli(args({"--from", "yesterday", "--out", pdf}));
    EXPECT_EQ(r.exitCode, 2) << show(r);
    EXPECT_TRUE(r.err.contains(QStringLiteral("expected a date YYYY-MM-DD, got 'yesterday'"))) << show(r);
    r = runCli(args({"--from", "2026-04-01", "--to", "2026-03-01", "--out", pdf}));
    EXPECT_EQ(r.exitCode, 2) << show(r);
    EXPECT_TRUE(r.err.contains(QStringLiteral("on or before"))) << show(r);
    r = runCli(args({"--language", "fr", "--out", pdf}));
    EXPECT_EQ(r.exitCode, 2) << show(r);
    EXPECT_TRUE(r.err.contains(QStringLiteral("expected en or es, got 'fr'"))) << show(r);
    r = runCli(args({}));
    EXPECT_EQ(r.exitCode, 2) << show(r);
    EXPECT_TRUE(r.err.contains(QStringLiteral("--out"))) << show(r);
    r = runCli({QStringLiteral("report"), QStringLiteral("NOPE-1"), QStringLiteral("--database"), m_file,
                QStringLiteral("--out"), pdf});
    EXPECT_EQ(r.exitCode, 1) << show(r);
    EXPECT_TRUE(r.err.contains(QStringLiteral("no patient with record number 'NOPE-1'"))) << show(r);
    r = runCli(args({"--out", m_dir.filePath(QStringLiteral("missing-folder/x.pdf"))}));
    EXPECT_EQ(r.exitCode, 1) << show(r);
    EXPECT_TRUE(r.err.contains(QStringLiteral("missing-folder/x.pdf"))) << show(r);
    r = runCli({QStringLiteral("report"), QStringLiteral("HR-0042"), QStringLiteral("--database"),
                m_dir.filePath(QStringLiteral("none.sqlite")), QStringLiteral("--out"), pdf});
    EXPECT_EQ(r.exitCode, 1) << show(r);
    EXPECT_TRUE(r.err.contains(QStringLiteral("no such database"))) << show(r);
    EXPECT_FALSE(QFileInfo::exists(pdf));
}
