// SPDX-License-Identifier: GPL-3.0-or-later
// SessionRecorder: kill -9 of a recording process mid-session, then recovery:
// the files parse with core's strict session reader and at most 1 s is missing.
#include "core/session/session_io.h"
#include "devices/recording/session_recorder.h"

#include <QCoreApplication>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>

namespace armrehab::devices {
namespace {

const char* kMeta = R"({
  "format": "armrehab-session",
  "version": 1,
  "subject": { "upper_arm_length_m": 0.32, "forearm_length_m": 0.25, "side": "right" },
  "T_ee_w": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]],
  "R_e_acc": [[1,0,0],[0,1,0],[0,0,1]],
  "marg_dock": { "t_start": 0.0, "t_end": 5.0, "R_r_m": [[1,0,0],[0,1,0],[0,0,1]] },
  "reference_pose": { "t_start": 12.0, "t_end": 17.0, "R_r_s0": [[1,0,0],[0,1,0],[0,0,1]] }
})";

std::string readText(const std::filesystem::path& file) {
    std::string text;
    std::FILE* f = std::fopen(file.c_str(), "rb");
    if (!f) return text;
    char buf[4096];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
    std::fclose(f);
    return text;
}

double wallS() {
    return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Runs only as the child process of KillDashNineThenRecover.
TEST(SessionRecorderChild, RecordsUntilKilled) {
    const QByteArray dir = qgetenv("ARMREHAB_RECORDER_CHILD");
    if (dir.isEmpty()) GTEST_SKIP() << "child of SessionRecorder.KillDashNineThenRecover only";
    const double base = qgetenv("ARMREHAB_RECORDER_BASE").toDouble();
    SessionRecorder rec(dir.toStdString(), kMeta);
    const double p[3] = {0.0, 0.45, 0.1}, q[4] = {1, 0, 0, 0}, a[3] = {0, 0, 9.81}, g[3] = {0, 0, 0}, m[3] = {0, 20, -40};
    double next = 0.0;
    for (;;) {  // until SIGKILL
        const double t = wallS() - base;
        while (next <= t) {
            rec.appendRobot(next, p, q);
            rec.appendArmAcc(next + 0.001, a);
            rec.appendShoulderMarg(next + 0.002, a, g, m);
            next += 0.01;
        }
        QThread::usleep(1000);
    }
}

TEST(SessionRecorder, KillDashNineThenRecover) {
    QTemporaryDir tmp;
    const QString dir = tmp.filePath(QStringLiteral("session"));
    const double base = wallS();
    QProcess child;
    auto env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("ARMREHAB_RECORDER_CHILD"), dir);
    env.insert(QStringLiteral("ARMREHAB_RECORDER_BASE"), QString::number(base, 'f', 6));
    child.setProcessEnvironment(env);
    child.start(QCoreApplication::applicationFilePath(), {QStringLiteral("--gtest_filter=SessionRecorderChild.*")});
    ASSERT_TRUE(child.waitForStarted(5000));
    QThread::msleep(2500);
    const double killedAt = wallS() - base;
    child.kill();  // SIGKILL: no destructor, no flush
    ASSERT_TRUE(child.waitForFinished(5000));
    EXPECT_EQ(child.exitStatus(), QProcess::CrashExit);

    const std::filesystem::path d = dir.toStdString();
    ASSERT_EQ(recoverSession(d), RecoveryResult::Recovered);
    const std::string text = readText(d / "meta.json");
    EXPECT_NE(text.find("\"interrupted\""), std::string::npos);
    const core::SessionData s = core::readSession(d);  // strict: throws on any malformed row
    ASSERT_FALSE(s.robot.empty());
    ASSERT_FALSE(s.armAcc.empty());
    ASSERT_FALSE(s.shoulderMarg.empty());
    EXPECT_GT(s.robot.back().t, killedAt - 1.0);
    EXPECT_GT(s.armAcc.back().t, killedAt - 1.0);
    EXPECT_GT(s.shoulderMarg.back().t, killedAt - 1.0);
    EXPECT_LT(s.robot.back().t, killedAt + 0.1);
    EXPECT_EQ(recoverSession(d), RecoveryResult::Complete);  // idempotent: already marked
}

TEST(SessionRecorder, RecoveryDropsATornLastRowAndFinishMarksComplete) {
    QTemporaryDir tmp;
    const std::filesystem::path d = tmp.filePath(QStringLiteral("s")).toStdString();
    {
        SessionRecorder rec(d, kMeta);
        const double p[3] = {0, 0.45, 0.1}, q[4] = {1, 0, 0, 0}, a[3] = {0, 0, 9.81}, g[3] = {0, 0, 0}, m[3] = {0, 20, -40};
        for (int i = 0; i < 10; ++i) {
            rec.appendRobot(i * 0.01, p, q);
            rec.appendArmAcc(i * 0.01, a);
            rec.appendShoulderMarg(i * 0.01, a, g, m);
        }
        rec.finish();
    }
    EXPECT_EQ(recoverSession(d), RecoveryResult::Complete);
    EXPECT_EQ(core::readSession(d).robot.size(), 10u);
    // Simulate a crash mid-row: state back to running, half a row appended.
    {
        std::string meta = readText(d / "meta.json");
        meta.replace(meta.find("complete"), 8, "running");
        std::ofstream(d / "meta.json") << meta;
        std::ofstream(d / "arm_acc.csv", std::ios::app) << "0.1,0.0,0";
    }
    EXPECT_THROW(core::readSession(d), std::exception);
    EXPECT_EQ(recoverSession(d), RecoveryResult::Recovered);
    EXPECT_EQ(core::readSession(d).armAcc.size(), 10u);
    EXPECT_THROW(SessionRecorder(d, kMeta), std::runtime_error);  // never overwrites a session
}

}  // namespace
}  // namespace armrehab::devices
