// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-cli db ... as a process: init, migrate, backup, check, add-patient,
// import-session, export-patient, and their errors and exit codes.
#include "cli_runner.h"
#include "../common/process_runner.h"

#include "../db/session_fixture.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

using armrehab::test::CliResult;
using armrehab::test::runCli;

namespace {

QStringList withDb(const QString& file, QStringList args) {
    args << QStringLiteral("--database") << file;
    return args;
}

CliResult runWithPassword(const QStringList& args, const QString& password) {
    QTemporaryDir home;
    QProcessEnvironment env = armrehab::test::isolatedEnvironment(home.path());
    env.insert(QStringLiteral("ARMREHAB_PASSWORD"), password);
    return runCli(args, env);
}

std::string show(const CliResult& r) { return (r.out + QStringLiteral("\n--- stderr:\n") + r.err).toStdString(); }

}  // namespace

TEST(DbCli, init_creates_the_schema_and_check_passes_and_a_second_init_is_a_no_op) {
    QTemporaryDir dir;
    const QString file = dir.filePath("clinic.sqlite");
    const CliResult init = runCli(withDb(file, {"db", "init"}));
    ASSERT_EQ(init.exitCode, 0) << show(init);
    EXPECT_TRUE(init.out.contains(QRegularExpression("schema version 0 -> \\d+"))) << show(init);
    EXPECT_TRUE(QFileInfo::exists(file));
    const CliResult check = runCli(withDb(file, {"db", "check"}));
    ASSERT_EQ(check.exitCode, 0) << show(check);
    EXPECT_TRUE(check.out.contains("integrity: ok"));
    const CliResult again = runCli(withDb(file, {"db", "init"}));
    ASSERT_EQ(again.exitCode, 0) << show(again);
    EXPECT_TRUE(again.out.contains("up to date")) << show(again);
    const CliResult migrate = runCli(withDb(file, {"db", "migrate"}));
    ASSERT_EQ(migrate.exitCode, 0) << show(migrate);
    EXPECT_TRUE(migrate.out.contains("up to date")) << show(migrate);
}

TEST(DbCli, migrate_creates_a_new_database_and_check_reports_an_unmigrated_one) {
    QTemporaryDir dir;
    const QString file = dir.filePath("fresh.sqlite");
    QFile empty(file);
    ASSERT_TRUE(empty.open(QIODevice::WriteOnly));
    empty.close();
    const CliResult check = runCli(withDb(file, {"db", "check"}));
    EXPECT_EQ(check.exitCode, 1) << show(check);
    EXPECT_TRUE(check.err.contains("db migrate")) << show(check);
    const CliResult migrate = runCli(withDb(file, {"db", "migrate"}));
    ASSERT_EQ(migrate.exitCode, 0) << show(migrate);
    EXPECT_TRUE(migrate.out.contains("0 -> ")) << show(migrate);
    EXPECT_EQ(runCli(withDb(file, {"db", "check"})).exitCode, 0);
}

TEST(DbCli, backup_writes_a_checkable_copy) {
    QTemporaryDir dir;
    const QString file = dir.filePath("clinic.sqlite");
    ASSERT_EQ(runCli(withDb(file, {"db", "init"})).exitCode, 0);
    ASSERT_EQ(runCli(withDb(file, {"db", "add-patient", "MRN-9", "--family-name", "Backed Up"})).exitCode, 0);
    const CliResult backup = runCli(withDb(file, {"db", "backup", "--backup-dir", dir.filePath("bk")}));
    ASSERT_EQ(backup.exitCode, 0) << show(backup);
    const QString copy = backup.out.section("backup written: ", 1).trimmed();
    ASSERT_TRUE(QFileInfo::exists(copy)) << show(backup);
    EXPECT_TRUE(copy.startsWith(dir.filePath("bk")));
    EXPECT_EQ(runCli(withDb(copy, {"db", "check"})).exitCode, 0);
    const QString named = dir.filePath("named.sqlite");
    EXPECT_EQ(runCli(withDb(file, {"db", "backup", "--out", named})).exitCode, 0);
    const CliResult twice = runCli(withDb(file, {"db", "backup", "--out", named}));
    EXPECT_EQ(twice.exitCode, 1) << "an existing backup is never overwritten";
    EXPECT_TRUE(twice.err.contains("named.sqlite")) << show(twice);
}

TEST(DbCli, check_names_a_damaged_file) {
    QTemporaryDir dir;
    const QString file = dir.filePath("broken.sqlite");
    QFile f(file);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(QByteArray(4096, 'z'));
    f.close();
    const CliResult r = runCli(withDb(file, {"db", "check"}));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains("broken.sqlite")) << show(r);
    const CliResult missing = runCli(withDb(dir.filePath("missing.sqlite"), {"db", "check"}));
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(missing.err.contains("missing.sqlite"));
}

TEST(DbCli, import_session_registers_a_folder_with_results_and_refuses_bad_input) {
    QTemporaryDir dir;
    const QString file = dir.filePath("clinic.sqlite");
    const QString session = dir.filePath("sessions/2026-02-03");
    ASSERT_TRUE(armrehab::test::makeSessionFolder(session));
    ASSERT_EQ(runCli(withDb(file, {"db", "add-patient", "MRN-1", "--family-name", "O'Brien", "--given-name", "李",
                                   "--dob", "1950-05-01", "--affected-side", "left", "--upper-arm-m", "0.31"}))
                  .exitCode,
              0);
    const CliResult r = runCli(withDb(file, {"db", "import-session", session, "--patient", "MRN-1"}));
    ASSERT_EQ(r.exitCode, 0) << show(r);
    EXPECT_TRUE(r.out.contains("results imported")) << show(r);
    const CliResult again = runCli(withDb(file, {"db", "import-session", session, "--patient", "MRN-1"}));
    EXPECT_EQ(again.exitCode, 1);
    EXPECT_TRUE(again.err.contains("already registered")) << show(again);

    const QString bad = dir.filePath("sessions/bad");
    QByteArray meta(armrehab::test::kContractMeta);
    meta.replace("\"side\": \"left\"", "\"side\": \"up\"");
    ASSERT_TRUE(armrehab::test::makeSessionFolder(bad, meta));
    const CliResult badMeta = runCli(withDb(file, {"db", "import-session", bad, "--patient", "MRN-1"}));
    EXPECT_EQ(badMeta.exitCode, 1);
    EXPECT_TRUE(badMeta.err.contains("meta.json")) << show(badMeta);
    EXPECT_TRUE(badMeta.err.contains("subject.side")) << show(badMeta);

    const CliResult noPatient = runCli(withDb(file, {"db", "import-session", session}));
    EXPECT_EQ(noPatient.exitCode, 2) << show(noPatient);
    const CliResult unknown = runCli(withDb(file, {"db", "import-session", bad, "--patient", "NOPE"}));
    EXPECT_EQ(unknown.exitCode, 1);
    const CliResult badDate = runCli(withDb(file, {"db", "add-patient", "X", "--family-name", "Y", "--dob", "5/1/50"}));
    EXPECT_EQ(badDate.exitCode, 2) << show(badDate);
    const CliResult dup = runCli(withDb(file, {"db", "add-patient", "MRN-1", "--family-name", "Again"}));
    EXPECT_EQ(dup.exitCode, 1) << show(dup);
}

TEST(DbCli, export_patient_needs_an_administrator_password_and_writes_json_and_recordings) {
    QTemporaryDir dir;
    const QString file = dir.filePath("clinic.sqlite");
    const QString password = QStringLiteral("a long admin password");
    const CliResult init = runWithPassword(withDb(file, {"db", "init", "--admin", "boss"}), password);
    ASSERT_EQ(init.exitCode, 0) << show(init);
    EXPECT_TRUE(init.out.contains("administrator 'boss' created")) << show(init);
    const CliResult second = runWithPassword(withDb(file, {"db", "init", "--admin", "other"}), password);
    EXPECT_EQ(second.exitCode, 1) << "only the first account is created from the command line";

    const QString session = dir.filePath("rec/s1");
    ASSERT_TRUE(armrehab::test::makeSessionFolder(session));
    ASSERT_EQ(runCli(withDb(file, {"db", "add-patient", "P-7", "--family-name", "Exporté"})).exitCode, 0);
    ASSERT_EQ(runCli(withDb(file, {"db", "import-session", session, "--patient", "P-7"})).exitCode, 0);

    const QString out = dir.filePath("export");
    const CliResult wrong =
        runWithPassword(withDb(file, {"db", "export-patient", "P-7", "--out", out, "--user", "boss"}), "wrong one");
    EXPECT_EQ(wrong.exitCode, 1);
    EXPECT_FALSE(QFileInfo::exists(out + "/patient.json"));
    const CliResult noUser = runCli(withDb(file, {"db", "export-patient", "P-7", "--out", out}));
    EXPECT_EQ(noUser.exitCode, 2);
    const CliResult ok =
        runWithPassword(withDb(file, {"db", "export-patient", "P-7", "--out", out, "--user", "boss"}), password);
    ASSERT_EQ(ok.exitCode, 0) << show(ok);
    QFile json(out + "/patient.json");
    ASSERT_TRUE(json.open(QIODevice::ReadOnly));
    const QJsonObject doc = QJsonDocument::fromJson(json.readAll()).object();
    EXPECT_EQ(doc.value("patient").toObject().value("family_name").toString(), QStringLiteral("Exporté"));
    const QJsonArray sessions = doc.value("sessions").toArray();
    ASSERT_EQ(sessions.size(), 1);
    const QJsonObject results =
        sessions.at(0).toObject().value("trials").toArray().at(0).toObject().value("results").toObject();
    EXPECT_EQ(results.value("movements_detected").toInt(), 24);
    EXPECT_DOUBLE_EQ(results.value("max_shoulder_displacement_m").toDouble(), 0.123);
    const QString copied = out + QStringLiteral("/recordings/session-%1/meta.json")
                                     .arg(sessions.at(0).toObject().value("id").toInteger());
    EXPECT_TRUE(QFileInfo::exists(copied)) << copied.toStdString();
    bool audited = false;
    for (const QJsonValue& e : doc.value("audit_log").toArray()) {
        audited = audited || (e.toObject().value("action").toString() == "create" &&
                              e.toObject().value("actor").toString().startsWith("cli:"));
    }
    EXPECT_TRUE(audited) << "the CLI's writes are audited under the OS user";
    const CliResult missing =
        runWithPassword(withDb(file, {"db", "export-patient", "NOPE", "--out", dir.filePath("x"), "--user", "boss"}),
                        password);
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(missing.err.contains("NOPE"));
}

TEST(DbCli, database_selection_errors_are_usage_errors) {
    QTemporaryDir dir;
    const CliResult both = runCli({"db", "check", "--database", dir.filePath("a.sqlite"), "--pg", "dbname=x"});
    EXPECT_EQ(both.exitCode, 2) << show(both);
    const CliResult badPg = runCli({"db", "check", "--pg", "host"});
    EXPECT_EQ(badPg.exitCode, 1);
    EXPECT_TRUE(badPg.err.contains("expected key=value")) << show(badPg);
    const CliResult unknownOption = runCli({"db", "init", "--frobnicate"});
    EXPECT_EQ(unknownOption.exitCode, 2);
}

TEST(DbCli, the_default_database_lives_in_the_data_folder) {
    QTemporaryDir home;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("HOME", home.path());
    env.insert("XDG_DATA_HOME", home.filePath("data"));
    env.remove("ARMREHAB_DB_PG");
    const CliResult r = runCli({"db", "init"}, env);
    ASSERT_EQ(r.exitCode, 0) << show(r);
    const QString path = r.out.section("database: ", 1).section('\n', 0, 0).trimmed();
    EXPECT_TRUE(path.startsWith(home.filePath("data"))) << path.toStdString();
    EXPECT_TRUE(QFileInfo::exists(path));
}

TEST(DbCli, postgres_init_and_check_through_pg_connection_string) {
    const QProcessEnvironment sys = QProcessEnvironment::systemEnvironment();
    if (!sys.contains("ARMREHAB_TEST_PG_HOST")) {
        if (sys.value("ARMREHAB_TEST_PG_REQUIRED") == "1") FAIL() << "ARMREHAB_TEST_PG_REQUIRED=1 without a server";
        GTEST_SKIP() << "PostgreSQL CLI test skipped: set ARMREHAB_TEST_PG_* (scripts/test.sh does)";
    }
    const QString schema = QStringLiteral("cli_%1").arg(QCoreApplication::applicationPid());
    const QString conninfo = QStringLiteral("host=%1 port=%2 dbname=%3 user=%4 schema=%5")
                                 .arg(sys.value("ARMREHAB_TEST_PG_HOST"), sys.value("ARMREHAB_TEST_PG_PORT"),
                                      sys.value("ARMREHAB_TEST_PG_DB"), sys.value("ARMREHAB_TEST_PG_USER"), schema);
    QTemporaryDir home;
    QProcessEnvironment env = sys;
    env.insert("HOME", home.path());
    env.insert("XDG_DATA_HOME", home.filePath("data"));
    env.insert("PGPASSWORD", sys.value("ARMREHAB_TEST_PG_PASSWORD"));
    env.insert("ARMREHAB_DB_PG", conninfo);  // selection through the environment
    const CliResult init = runCli({"db", "init"}, env);
    ASSERT_EQ(init.exitCode, 0) << show(init);
    EXPECT_TRUE(init.out.contains("postgresql://")) << show(init);
    EXPECT_FALSE(init.out.contains(sys.value("ARMREHAB_TEST_PG_PASSWORD"))) << "never print the password";
    const CliResult check = runCli({"db", "check", "--pg", conninfo}, env);
    EXPECT_EQ(check.exitCode, 0) << show(check);
    const QString session = home.filePath("s");
    ASSERT_TRUE(armrehab::test::makeSessionFolder(session));
    ASSERT_EQ(runCli({"db", "add-patient", "PG-1", "--family-name", "Postgres"}, env).exitCode, 0);
    const CliResult imp = runCli({"db", "import-session", session, "--patient", "PG-1"}, env);
    EXPECT_EQ(imp.exitCode, 0) << show(imp);
    const CliResult backup = runCli({"db", "backup", "--backup-dir", home.filePath("bk")}, env);
    EXPECT_EQ(backup.exitCode, 0) << show(backup);
    EXPECT_TRUE(backup.out.contains(".pgdump")) << show(backup);
}

TEST(DbCli, a_simulated_session_analysed_by_rom_imports_with_the_same_numbers) {
    // End to end through the contract: simulate writes a session folder, rom
    // analyses it, import-session stores rom's JSON; the export must give
    // back rom's numbers.
    QTemporaryDir dir;
    const QString session = dir.filePath("sim");
    const CliResult sim = runCli({"simulate", armrehab::test::cliTestDataDir() + "/simulate_short.json", "--out",
                                  session, "--truth", dir.filePath("truth.csv")});
    ASSERT_EQ(sim.exitCode, 0) << show(sim);
    const CliResult rom = runCli({"rom", session});
    ASSERT_EQ(rom.exitCode, 0) << show(rom);
    ASSERT_TRUE(armrehab::test::writeFile(session + "/rom.json", rom.out.toUtf8()));
    const QJsonObject romDoc = QJsonDocument::fromJson(rom.out.toUtf8()).object();

    const QString file = dir.filePath("clinic.sqlite");
    const QString password = QStringLiteral("a long admin password");
    ASSERT_EQ(runWithPassword(withDb(file, {"db", "init", "--admin", "boss"}), password).exitCode, 0);
    ASSERT_EQ(runCli(withDb(file, {"db", "add-patient", "SIM-1", "--family-name", "Simulated"})).exitCode, 0);
    const CliResult imp = runCli(withDb(file, {"db", "import-session", session, "--patient", "SIM-1"}));
    ASSERT_EQ(imp.exitCode, 0) << show(imp);
    EXPECT_TRUE(imp.out.contains("results imported")) << show(imp);
    const QString out = dir.filePath("export");
    ASSERT_EQ(runWithPassword(withDb(file, {"db", "export-patient", "SIM-1", "--out", out, "--user", "boss"}), password)
                  .exitCode,
              0);
    QFile json(out + "/patient.json");
    ASSERT_TRUE(json.open(QIODevice::ReadOnly));
    const QJsonObject results = QJsonDocument::fromJson(json.readAll())
                                    .object()
                                    .value("sessions")
                                    .toArray()
                                    .at(0)
                                    .toObject()
                                    .value("trials")
                                    .toArray()
                                    .at(0)
                                    .toObject()
                                    .value("results")
                                    .toObject();
    EXPECT_EQ(results.value("movements_detected").toInt(), romDoc.value("movements").toInt());
    EXPECT_EQ(results.value("compensation_events").toArray().size(),
              romDoc.value("compensation_events").toArray().size());
    const QStringList names = {"shoulder_abduction", "shoulder_flexion", "shoulder_rotation", "elbow_flexion",
                               "forearm_pronation"};
    int compared = 0;
    for (const QJsonValue& v : results.value("rom").toArray()) {
        const QJsonObject j = v.toObject();
        const qsizetype q = names.indexOf(j.value("joint").toString());
        ASSERT_GE(q, 0);
        const QJsonObject expected = romDoc.value("joints").toObject().value(QStringLiteral("q%1").arg(q + 1)).toObject();
        EXPECT_DOUBLE_EQ(j.value("min_rad").toDouble(), expected.value("min").toDouble());
        EXPECT_DOUBLE_EQ(j.value("max_rad").toDouble(), expected.value("max").toDouble());
        ++compared;
    }
    EXPECT_EQ(compared, 5);
    ASSERT_TRUE(romDoc.value("max_shoulder_displacement").isDouble()) << "rom must report max_shoulder_displacement: " << show(rom);
    ASSERT_TRUE(results.value("max_shoulder_displacement_m").isDouble()) << "the export must carry it";
    EXPECT_DOUBLE_EQ(results.value("max_shoulder_displacement_m").toDouble(),
                     romDoc.value("max_shoulder_displacement").toDouble());

    // And rom's numbers against the simulator's truth (truth.csv, docs/simulation.md):
    // the joint extremes over the exercise (phases 4 exercise and 5 tail), the
    // movements simulated, the shoulder's largest distance from where it was in
    // the reference pose (phase 3). Tolerances: the product's ROM target (1° per
    // joint) and shoulder RMSE target (0.35 cm) — a wrong analysis or a swapped
    // joint is off by far more.
    QFile truthFile(dir.filePath("truth.csv"));
    ASSERT_TRUE(truthFile.open(QIODevice::ReadOnly | QIODevice::Text));
    const QStringList header = QString::fromUtf8(truthFile.readLine()).trimmed().split(',');
    const qsizetype iPhase = header.indexOf("phase"), iMovement = header.indexOf("movement"), iSx = header.indexOf("sx");
    ASSERT_EQ(header.indexOf("q1"), 1) << header.join(',').toStdString();
    ASSERT_GE(iPhase, 0);
    ASSERT_GE(iMovement, 0);
    ASSERT_GE(iSx, 0);
    std::array<double, 5> qMin{}, qMax{};
    qMin.fill(1e9);
    qMax.fill(-1e9);
    std::vector<std::array<double, 3>> shoulderExercise;
    std::array<double, 3> refSum{0, 0, 0};
    int refCount = 0, lastMovement = 0;
    while (!truthFile.atEnd()) {
        const QStringList f = QString::fromUtf8(truthFile.readLine()).trimmed().split(',');
        if (f.size() != header.size()) continue;
        const int phase = f[iPhase].toInt();
        const std::array<double, 3> sh{f[iSx].toDouble(), f[iSx + 1].toDouble(), f[iSx + 2].toDouble()};
        if (phase == 3) {
            for (int k = 0; k < 3; ++k) refSum[static_cast<std::size_t>(k)] += sh[static_cast<std::size_t>(k)];
            ++refCount;
        }
        if (phase != 4 && phase != 5) continue;
        for (std::size_t j = 0; j < 5; ++j) {
            const double q = f[static_cast<qsizetype>(j) + 1].toDouble();
            qMin[j] = std::min(qMin[j], q);
            qMax[j] = std::max(qMax[j], q);
        }
        shoulderExercise.push_back(sh);
        lastMovement = std::max(lastMovement, f[iMovement].toInt());
    }
    ASSERT_GT(refCount, 10);
    ASSERT_GT(shoulderExercise.size(), 100U);
    EXPECT_EQ(romDoc.value("movements").toInt(), lastMovement) << "expected the simulated movements";
    EXPECT_EQ(lastMovement, 3) << "simulate_short.json simulates 3 movements";
    constexpr double kOneDeg = 3.14159265358979323846 / 180.0;
    for (std::size_t j = 0; j < 5; ++j) {
        const QJsonObject est = romDoc.value("joints").toObject().value(QStringLiteral("q%1").arg(j + 1)).toObject();
        EXPECT_NEAR(est.value("min").toDouble(), qMin[j], kOneDeg) << "q" << j + 1 << " min vs truth";
        EXPECT_NEAR(est.value("max").toDouble(), qMax[j], kOneDeg) << "q" << j + 1 << " max vs truth";
        EXPECT_NEAR(est.value("range").toDouble(), qMax[j] - qMin[j], kOneDeg) << "q" << j + 1 << " range vs truth";
    }
    double trueMaxDisplacement = 0.0;
    for (const auto& sh : shoulderExercise) {
        double d2 = 0.0;
        for (std::size_t k = 0; k < 3; ++k) d2 += std::pow(sh[k] - refSum[k] / refCount, 2);
        trueMaxDisplacement = std::max(trueMaxDisplacement, std::sqrt(d2));
    }
    EXPECT_GT(trueMaxDisplacement, 0.01) << "the scenario moves the trunk";
    EXPECT_NEAR(romDoc.value("max_shoulder_displacement").toDouble(), trueMaxDisplacement, 0.0035)
        << "max shoulder displacement vs truth";
}
