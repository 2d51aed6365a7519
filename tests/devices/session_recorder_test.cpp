// SPDX-License-Identifier: GPL-3.0-or-later
// SessionRecorder: kill -9 of a recording process mid-session, then recovery:
// the files parse with core's strict session reader and at most 1 s is missing.
#include "core/session/session_io.h"
#include "devices/recording/session_recorder.h"

#include <QCoreApplication>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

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

/// Runs tests/devices/session_recorder_helper.cpp with `args`; returns its
/// standard output once it has printed `untilLine` (then it keeps running) or
/// once it has exited.
QString runHelper(QProcess& helper, const QStringList& args, const QString& untilLine = {}) {
    helper.setProgram(QStringLiteral(ARMREHAB_RECORDER_HELPER));
    helper.setArguments(args);
    helper.start();
    if (!helper.waitForStarted(30000)) return QStringLiteral("did not start: ") + helper.errorString();
    QString out;
    for (;;) {
        // Blocking reads bounded by the helper's own progress, not by a time
        // budget: 60 s is a hang detector, far above the few ms the work takes.
        if (!helper.waitForReadyRead(60000)) break;
        out += QString::fromLocal8Bit(helper.readAllStandardOutput());
        if (!untilLine.isEmpty() && out.contains(untilLine)) return out;
    }
    helper.waitForFinished(60000);
    out += QString::fromLocal8Bit(helper.readAllStandardOutput());
    return out;
}

// kill -9 of a recording process, then recovery: every row appended before the
// kill is there (rows reach the OS as they are written), the torn last row is
// dropped, the folder parses with core's strict reader and is "interrupted".
// The helper writes a known number of rows, says so, and waits for the kill:
// the count is exact, no clock involved.
TEST(SessionRecorder, KillDashNineThenRecover) {
    QTemporaryDir tmp;
    const QString dir = tmp.filePath(QStringLiteral("session"));
    QProcess helper;
    const QString out = runHelper(helper, {QStringLiteral("record"), dir, QStringLiteral("250")}, QStringLiteral("ready 250\n"));
    ASSERT_TRUE(out.contains(QStringLiteral("ready 250"))) << "helper output: " << out.toStdString() << " "
                                                             << helper.readAllStandardError().toStdString();
    helper.kill();  // SIGKILL: no destructor, no flush
    ASSERT_TRUE(helper.waitForFinished(60000));
    EXPECT_EQ(helper.exitStatus(), QProcess::CrashExit);

    const std::filesystem::path d = dir.toStdString();
    EXPECT_THROW(core::readSession(d), std::exception) << "the torn row must make the strict reader fail before recovery";
    ASSERT_EQ(recoverSession(d), RecoveryResult::Recovered);
    const std::string text = readText(d / "meta.json");
    EXPECT_NE(text.find("\"state\": \"interrupted\""), std::string::npos) << text;
    const core::SessionData s = core::readSession(d);  // strict: throws on any malformed row
    EXPECT_EQ(s.robot.size(), 250U);
    EXPECT_EQ(s.armAcc.size(), 250U);
    EXPECT_EQ(s.shoulderMarg.size(), 250U);
    ASSERT_FALSE(s.robot.empty());
    EXPECT_DOUBLE_EQ(s.robot.back().t, 2.49);
    EXPECT_DOUBLE_EQ(s.armAcc.back().t, 2.491);
    EXPECT_EQ(recoverSession(d), RecoveryResult::Complete);  // idempotent: already marked
}

// "fdatasync'ed at least once a second (a power loss loses at most the last
// second)": the helper records 12 s of session time with the monotonic clock
// replaced by the session clock and notes the size each fdatasync made
// durable; at no instant may more than 1 s of rows of any file be unsynced.
TEST(SessionRecorder, PowerLossLosesAtMostTheLastSecond) {
    QTemporaryDir tmp;
    QProcess helper;
    const QString out = runHelper(helper, {QStringLiteral("sync"), tmp.filePath(QStringLiteral("s")), QStringLiteral("12")});
    ASSERT_EQ(helper.exitStatus(), QProcess::NormalExit);
    ASSERT_EQ(helper.exitCode(), 0) << out.toStdString() << helper.readAllStandardError().toStdString();
    double lost = -1.0;
    unsigned long syncs = 0;
    ASSERT_EQ(std::sscanf(out.toLocal8Bit().constData(), "lost %lf\nsyncs %lu", &lost, &syncs), 2) << out.toStdString();
    // 12 s at one sync a second of three files: about 36 syncs (plus the headers').
    EXPECT_GE(syncs, 33U) << "expected at least one fdatasync per file and second";
    EXPECT_LE(lost, 1.0 + 1e-9) << "expected at most 1 s of rows unsynced at any instant, got " << lost << " s";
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
