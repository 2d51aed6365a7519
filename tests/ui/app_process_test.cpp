// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab and armrehab-cli run as a user runs them: real processes, real exit codes.
#include "../common/process_runner.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace {

using Result = armrehab::test::ProcessResult;

Result run(const QString& program, const QStringList& args,
           const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment()) {
    Result r = armrehab::test::runProcess(program, args, env, 60000);
    EXPECT_FALSE(r.crashed) << "crashed or hung: " << program.toStdString() << " " << args.join(' ').toStdString();
    return r;
}

const QString kCli = QStringLiteral(ARMREHAB_CLI_PATH);
const QString kGui = QStringLiteral(ARMREHAB_GUI_PATH);

/// An environment with a private HOME/XDG tree so runs never touch the user's data.
QProcessEnvironment isolatedEnv(const QTemporaryDir& home) { return armrehab::test::isolatedEnvironment(home.path()); }

}  // namespace

TEST(Cli, version_prints_the_version_and_exits_zero) {
    const Result r = run(kCli, {QStringLiteral("--version")});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_TRUE(r.out.startsWith(QStringLiteral("armrehab-cli "))) << r.out.toStdString();
}

TEST(Cli, help_lists_the_commands_and_exit_codes) {
    const Result r = run(kCli, {QStringLiteral("--help")});
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_TRUE(r.out.contains(QStringLiteral("Commands:")));
    EXPECT_TRUE(r.out.contains(QStringLiteral("info")));
    EXPECT_TRUE(r.out.contains(QStringLiteral("Exit codes")));
}

TEST(Cli, no_arguments_is_a_usage_error) {
    const Result r = run(kCli, {});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("Usage:")));
}

TEST(Cli, an_unknown_command_is_named_and_exits_two) {
    const Result r = run(kCli, {QStringLiteral("frobnicate"), QStringLiteral("x")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("unknown command 'frobnicate'"))) << r.err.toStdString();
}

TEST(Cli, an_unknown_option_is_named_and_exits_two) {
    const Result r = run(kCli, {QStringLiteral("info"), QStringLiteral("--bogus")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("bogus"))) << r.err.toStdString();
}

TEST(Cli, an_extra_argument_is_named_and_exits_two) {
    const Result r = run(kCli, {QStringLiteral("info"), QStringLiteral("surplus")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("surplus"))) << r.err.toStdString();
}

TEST(Cli, info_json_names_the_database_in_the_data_directory) {
    QTemporaryDir home;
    const Result r = run(kCli, {QStringLiteral("info"), QStringLiteral("--json")}, isolatedEnv(home));
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(home.filePath(QStringLiteral("data")))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("armrehab.sqlite")));
}

TEST(Cli, devices_answers_without_hanging_when_there_is_no_bluetooth_adapter) {
    const Result r = run(kCli, {QStringLiteral("devices")});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("Bluetooth:")));
}

TEST(GuiApp, version_and_help_work_without_any_display) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    const Result version = run(kGui, {QStringLiteral("--version")}, env);
    EXPECT_EQ(version.exitCode, 0) << version.err.toStdString();
    EXPECT_TRUE(version.out.contains(QStringLiteral("armrehab"))) << version.out.toStdString();
    const Result help = run(kGui, {QStringLiteral("--help")}, env);
    EXPECT_EQ(help.exitCode, 0);
    EXPECT_TRUE(help.out.contains(QStringLiteral("--platform")));
    EXPECT_TRUE(help.out.contains(QStringLiteral("--database")));
}

TEST(GuiApp, without_a_display_it_explains_how_to_run_headless) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    const Result r = run(kGui, {}, env);
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("--platform offscreen"))) << r.err.toStdString();
}

TEST(GuiApp, starts_headless_creates_its_database_and_log_and_quits) {
    QTemporaryDir home;
    const Result r = run(kGui, {QStringLiteral("--platform"), QStringLiteral("offscreen"),
                                QStringLiteral("--quit-after"), QStringLiteral("300")},
                         isolatedEnv(home));
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QString dataDir = home.filePath(QStringLiteral("data/ArmRehab/armrehab"));
    EXPECT_TRUE(QFile::exists(dataDir + QStringLiteral("/armrehab.sqlite"))) << dataDir.toStdString();
    QFile log(dataDir + QStringLiteral("/logs/armrehab.log"));
    ASSERT_TRUE(log.open(QIODevice::ReadOnly)) << log.fileName().toStdString();
    const QString text = QString::fromUtf8(log.readAll());
    EXPECT_TRUE(text.contains(QStringLiteral("starting on platform \"offscreen\""))) << text.toStdString();
}

TEST(GuiApp, a_bad_option_is_a_usage_error) {
    const Result r = run(kGui, {QStringLiteral("--platform"), QStringLiteral("offscreen"), QStringLiteral("--nope")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("nope"))) << r.err.toStdString();
}

TEST(GuiApp, an_unusable_database_path_fails_with_the_path_named) {
    QTemporaryDir home;
    QFile blocker(home.filePath(QStringLiteral("file")));
    ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    // A folder cannot be created below a regular file.
    const QString bad = home.filePath(QStringLiteral("file/sub/db.sqlite"));
    const Result r = run(kGui, {QStringLiteral("--platform"), QStringLiteral("offscreen"),
                                QStringLiteral("--database"), bad},
                         isolatedEnv(home));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(home.filePath(QStringLiteral("file")))) << r.err.toStdString();
}

// A session the application was recording when it was killed (or the power
// failed) is repaired at the next start: torn last row cut, marked interrupted.
TEST(GuiApp, a_session_interrupted_by_a_crash_is_recovered_at_the_next_start) {
    QTemporaryDir home;
    const QString session = home.filePath(QStringLiteral("data/ArmRehab/armrehab/sessions/20261215-101500"));
    ASSERT_TRUE(QDir().mkpath(session));
    auto write = [&](const char* name, const QByteArray& text) {
        QFile f(session + QLatin1Char('/') + QLatin1String(name));
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text);
    };
    write("meta.json", R"({"format": "armrehab-session", "version": 1,
  "subject": { "upper_arm_length_m": 0.32, "forearm_length_m": 0.25, "side": "right" },
  "T_ee_w": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]], "R_e_acc": [[1,0,0],[0,1,0],[0,0,1]],
  "marg_dock": { "t_start": 0.0, "t_end": 5.0, "R_r_m": [[1,0,0],[0,1,0],[0,0,1]] },
  "reference_pose": { "t_start": 12.0, "t_end": 17.0, "R_r_s0": [[1,0,0],[0,1,0],[0,0,1]] },
  "recording": { "state": "running" }
})");
    write("robot.csv", "t,px,py,pz,qw,qx,qy,qz\n0,0,0.45,0.1,1,0,0,0\n0.01,0,0.45,0.1,1,0,0,0\n0.02,0,0.4");
    write("arm_acc.csv", "t,ax,ay,az\n0,0,0,9.81\n");
    write("shoulder_marg.csv", "t,ax,ay,az,gx,gy,gz,mx,my,mz\n0,0,0,9.81,0,0,0,0,20,-40\n");
    const Result r = run(kGui, {QStringLiteral("--platform"), QStringLiteral("offscreen"), QStringLiteral("--quit-after"), QStringLiteral("300")},
                         isolatedEnv(home));
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    QFile meta(session + QStringLiteral("/meta.json"));
    ASSERT_TRUE(meta.open(QIODevice::ReadOnly));
    EXPECT_TRUE(meta.readAll().contains("\"state\": \"interrupted\""));
    QFile robot(session + QStringLiteral("/robot.csv"));
    ASSERT_TRUE(robot.open(QIODevice::ReadOnly));
    EXPECT_EQ(robot.readAll(), QByteArray("t,px,py,pz,qw,qx,qy,qz\n0,0,0.45,0.1,1,0,0,0\n0.01,0,0.45,0.1,1,0,0,0\n"));
}

TEST(GuiApp, a_live_session_without_meta_is_a_usage_error) {
    QTemporaryDir home;
    const Result r = run(kGui, {QStringLiteral("--platform"), QStringLiteral("offscreen"), QStringLiteral("--shoulder"),
                                QStringLiteral("/dev/rfcomm0")},
                         isolatedEnv(home));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("needs --meta"))) << r.err.toStdString();
}
