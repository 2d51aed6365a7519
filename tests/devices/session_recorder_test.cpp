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
#include <cstring>
#include <fstream>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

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

TEST(SessionRecorder, FullDiskAtCreationNamesTheFileAndTheCause) {
    QTemporaryDir tmp;
    const std::filesystem::path d = tmp.filePath(QStringLiteral("s")).toStdString();
    std::filesystem::create_directories(d);
    // /dev/full accepts open() and fails every write with ENOSPC, like a full disk.
    std::filesystem::create_symlink("/dev/full", d / "arm_acc.csv");
    try {
        SessionRecorder rec(d, kMeta);
        FAIL() << "expected an error";
    } catch (const std::runtime_error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("arm_acc.csv"), std::string::npos) << m;
        EXPECT_NE(m.find(std::strerror(ENOSPC)), std::string::npos) << m;
    }
}

// A child process records under a 64 KiB file-size limit (RLIMIT_FSIZE: every
// write beyond it fails with EFBIG, like a disk that fills up mid-session) and
// reports how many rows of each stream were appended before the error.
TEST(SessionRecorder, WriteFailureMidSessionKeepsEveryRowWrittenBefore) {
    QTemporaryDir tmp;
    const std::filesystem::path d = tmp.filePath(QStringLiteral("s")).toStdString();
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
        ::close(fds[0]);
        rlimit lim{64 * 1024, 64 * 1024};
        ::setrlimit(RLIMIT_FSIZE, &lim);
        std::string report;
        long rows[3] = {0, 0, 0};
        try {
            SessionRecorder rec(d, kMeta);
            const double p[3] = {0.012345678, 0.45, 0.1}, q[4] = {1, 0, 0, 0}, a[3] = {0.1, 0.2, 9.81};
            const double g[3] = {0.001, 0.002, 0.003}, m[3] = {0.5, 20.25, -40.125};
            for (int i = 0; i < 1000000; ++i) {
                const double t = i * 0.01;
                rec.appendRobot(t, p, q);
                ++rows[0];
                rec.appendArmAcc(t + 0.001, a);
                ++rows[1];
                rec.appendShoulderMarg(t + 0.002, a, g, m);
                ++rows[2];
            }
            report = "no error";
        } catch (const std::exception& e) {
            report = e.what();
        }
        report = std::to_string(rows[0]) + " " + std::to_string(rows[1]) + " " + std::to_string(rows[2]) + " " + report;
        (void)!::write(fds[1], report.data(), report.size());
        ::_exit(0);
    }
    ::close(fds[1]);
    std::string report;
    char buf[1024];
    ssize_t n = 0;
    while ((n = ::read(fds[0], buf, sizeof buf)) > 0) report.append(buf, static_cast<std::size_t>(n));
    ::close(fds[0]);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "the child died instead of reporting the error";
    long robot = 0, arm = 0, marg = 0;
    char message[512] = {0};
    ASSERT_EQ(std::sscanf(report.c_str(), "%ld %ld %ld %511[^\n]", &robot, &arm, &marg, message), 4) << report;
    const std::string m = message;
    EXPECT_NE(m.find("shoulder_marg.csv"), std::string::npos) << m;  // its rows are the longest: it fills first
    EXPECT_NE(m.find(std::strerror(EFBIG)), std::string::npos) << m;
    EXPECT_GT(marg, 100);
    // Every row appended before the failure is there, the folder parses (no torn
    // row) and is marked interrupted; recovery has nothing left to do.
    const core::SessionData s = core::readSession(d);
    EXPECT_EQ(static_cast<long>(s.robot.size()), robot);
    EXPECT_EQ(static_cast<long>(s.armAcc.size()), arm);
    EXPECT_EQ(static_cast<long>(s.shoulderMarg.size()), marg);
    EXPECT_NE(readText(d / "meta.json").find("\"state\": \"interrupted\""), std::string::npos);
    EXPECT_EQ(recoverSession(d), RecoveryResult::Complete);
    ASSERT_FALSE(s.shoulderMarg.empty());
    EXPECT_DOUBLE_EQ(s.shoulderMarg.back().magUT.z(), -40.125);
}

TEST(SessionRecorder, UpdateMetaReplacesTheFactsAndKeepsTheSessionRunning) {
    QTemporaryDir tmp;
    const std::filesystem::path d = tmp.filePath(QStringLiteral("s")).toStdString();
    SessionRecorder rec(d, kMeta);
    std::string updated = kMeta;
    updated.replace(updated.find("\"t_end\": 5.0"), 12, "\"t_end\": 4.5");
    rec.updateMeta(updated);
    const std::string text = readText(d / "meta.json");
    EXPECT_NE(text.find("\"t_end\": 4.5"), std::string::npos);
    EXPECT_NE(text.find("\"state\": \"running\""), std::string::npos);
    rec.finish();
    EXPECT_NEAR(core::readSessionMeta(d / "meta.json").margDock.tEndS, 4.5, 1e-12);
    EXPECT_THROW(rec.updateMeta(kMeta), std::logic_error);
}

}  // namespace
}  // namespace armrehab::devices
