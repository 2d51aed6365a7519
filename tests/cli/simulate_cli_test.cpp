// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-cli simulate, run as a process.
#include "cli_runner.h"

#include "core/io/csv_reader.h"
#include "core/session/session_io.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace armrehab::test {
namespace {

QString data(const char* name) { return QDir(cliTestDataDir()).filePath(QString::fromLatin1(name)); }

QByteArray fileBytes(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return f.readAll();
}

TEST(SimulateCli, writes_a_contract_session_and_one_truth_row_per_robot_sample) {
    QTemporaryDir tmp;
    const QString session = tmp.filePath(QStringLiteral("session"));
    const QString truth = tmp.filePath(QStringLiteral("truth.csv"));
    const CliResult r = runCli({QStringLiteral("simulate"), data("simulate_short.json"), QStringLiteral("--out"), session,
                                QStringLiteral("--truth"), truth});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("3 movements"))) << r.out.toStdString();
    const core::SessionData s = core::readSession(session.toStdString());
    EXPECT_EQ(s.meta.side, core::ArmSide::Left);
    EXPECT_EQ(s.meta.upperArmLengthM, 0.31);
    ASSERT_TRUE(s.meta.exercise.has_value());
    EXPECT_EQ(s.meta.exercise->movements, 3);
    EXPECT_GT(s.robot.size(), 1000u);
    // 51.2 Hz arm accelerometer: about half as many samples as the 100 Hz robot.
    EXPECT_NEAR(static_cast<double>(s.armAcc.size()) / static_cast<double>(s.robot.size()), 0.512, 0.01);
    core::io::CsvReadOptions o;
    o.strictlyIncreasing = "t";
    const core::io::CsvTable t = core::io::readCsv(truth.toStdString(), o);
    ASSERT_EQ(t.rows(), s.robot.size());
    EXPECT_EQ(t.columns.at(0), "t");
    EXPECT_EQ(t.columns.at(5), "q5");
    EXPECT_EQ(t.columns.at(8), "sz");
    for (std::size_t i = 0; i < t.rows(); i += 97) EXPECT_NEAR(t.at(i, 0), s.robot[i].t, 1e-9);
}

TEST(SimulateCli, output_is_deterministic_and_the_seed_option_changes_the_noise) {
    QTemporaryDir tmp;
    auto run = [&](const QString& name, const QStringList& extra) {
        QStringList args{QStringLiteral("simulate"), data("simulate_short.json"), QStringLiteral("--out"),
                         tmp.filePath(name), QStringLiteral("--truth"), tmp.filePath(name + QStringLiteral(".csv"))};
        args.append(extra);
        const CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    };
    run(QStringLiteral("a"), {});
    run(QStringLiteral("b"), {});
    run(QStringLiteral("c"), {QStringLiteral("--seed"), QStringLiteral("99")});
    for (const char* f : {"meta.json", "robot.csv", "arm_acc.csv", "shoulder_marg.csv"}) {
        const QByteArray a = fileBytes(tmp.filePath(QStringLiteral("a/") + QLatin1String(f)));
        EXPECT_FALSE(a.isEmpty()) << f;
        EXPECT_EQ(a, fileBytes(tmp.filePath(QStringLiteral("b/") + QLatin1String(f)))) << f;
    }
    EXPECT_EQ(fileBytes(tmp.filePath(QStringLiteral("a.csv"))), fileBytes(tmp.filePath(QStringLiteral("b.csv"))));
    EXPECT_NE(fileBytes(tmp.filePath(QStringLiteral("a/arm_acc.csv"))),
              fileBytes(tmp.filePath(QStringLiteral("c/arm_acc.csv"))));
}

TEST(SimulateCli, malformed_scenarios_exit_1_naming_file_and_line) {
    QTemporaryDir tmp;
    const QString out = tmp.filePath(QStringLiteral("s"));
    CliResult r = runCli({QStringLiteral("simulate"), data("simulate_bad_syntax.json"), QStringLiteral("--out"), out});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("simulate_bad_syntax.json:3:"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("expected ',' or '}'"))) << r.err.toStdString();

    r = runCli({QStringLiteral("simulate"), data("simulate_unknown_key.json"), QStringLiteral("--out"), out});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("simulate_unknown_key.json:3:"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("unknown key 'translation_peak_cm'"))) << r.err.toStdString();

    r = runCli({QStringLiteral("simulate"), data("no_such_scenario.json"), QStringLiteral("--out"), out});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("no_such_scenario.json"))) << r.err.toStdString();

    r = runCli({QStringLiteral("simulate"), data("simulate_unreachable.json"), QStringLiteral("--out"), out});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("simulate_unreachable.json"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("expected"))) << r.err.toStdString();
    EXPECT_FALSE(QDir(out).exists());
}

TEST(SimulateCli, usage_errors_exit_2) {
    EXPECT_EQ(runCli({QStringLiteral("simulate")}).exitCode, 2);
    EXPECT_EQ(runCli({QStringLiteral("simulate"), data("simulate_short.json")}).exitCode, 2);  // no --out
    EXPECT_EQ(runCli({QStringLiteral("simulate"), data("simulate_short.json"), QStringLiteral("--out")}).exitCode, 2);
    EXPECT_EQ(runCli({QStringLiteral("simulate"), data("simulate_short.json"), QStringLiteral("--out"),
                      QStringLiteral("x"), QStringLiteral("--bogus")})
                  .exitCode,
              2);
    EXPECT_EQ(runCli({QStringLiteral("simulate"), data("simulate_short.json"), QStringLiteral("extra"),
                      QStringLiteral("--out"), QStringLiteral("x")})
                  .exitCode,
              2);
    EXPECT_EQ(runCli({QStringLiteral("simulate"), data("simulate_short.json"), QStringLiteral("--out"),
                      QStringLiteral("x"), QStringLiteral("--seed"), QStringLiteral("-3")})
                  .exitCode,
              2);
}

TEST(SimulateCli, the_shipped_still_trunk_scenario_runs) {
    QTemporaryDir tmp;
    const QString scenario = QDir(cliTestDataDir()).filePath(QStringLiteral("../../core/data/scenarios/still_trunk.json"));
    const CliResult r = runCli({QStringLiteral("simulate"), scenario, QStringLiteral("--out"),
                                tmp.filePath(QStringLiteral("s")), QStringLiteral("--truth"),
                                tmp.filePath(QStringLiteral("t.csv"))});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const core::SessionData s = core::readSession(tmp.filePath(QStringLiteral("s")).toStdString());
    EXPECT_EQ(s.meta.exercise->movements, 24);
    EXPECT_GT(s.robot.back().t, 100.0);  // a two-minute-class session
}

}  // namespace
}  // namespace armrehab::test
