// SPDX-License-Identifier: GPL-3.0-or-later
// devices::LiveSession, the one live-session object of the GUI and
// `armrehab-cli record`: emulated Shimmer3 unit (byte-level, on a pty) and
// the robot simulator (UDP); the session in its own thread (LiveSessionThread)
// as the GUI runs it. Checked against the contract (session-format.md,
// events.csv; docs/robot-protocol.md, EVENT) with a reader written here from
// the spec, and against what the emulators sent.
#include "core/session/session_io.h"
#include "devices/live_session.h"
#include "devices/recording/session_recorder.h"
#include "devices/robot/robot_simulator.h"
#include "devices/shimmer/shimmer_emulator_pty.h"
#include "wait_for.h"

#include <QTemporaryDir>
#include <QThread>

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace armrehab::devices {
namespace {

/// events.csv read as session-format.md states it: header `t,kind,target,trial`,
/// then one row per event with `t` non-decreasing.
struct EventRow {
    double t = 0;
    std::string kind;
    int target = 0;
    int trial = 0;
};
std::vector<EventRow> readEventsCsv(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::string line;
    EXPECT_TRUE(std::getline(in, line)) << file;
    EXPECT_EQ(line, "t,kind,target,trial");
    std::vector<EventRow> rows;
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        std::string t, kind, target, trial;
        std::getline(ss, t, ',');
        std::getline(ss, kind, ',');
        std::getline(ss, target, ',');
        std::getline(ss, trial, ',');
        EXPECT_FALSE(trial.empty()) << "torn row '" << line << "'";
        rows.push_back({std::stod(t), kind, std::stoi(target), std::stoi(trial)});
        if (rows.size() > 1) {
            EXPECT_GE(rows.back().t, rows[rows.size() - 2].t) << "t must be non-decreasing";
        }
    }
    return rows;
}

std::string readText(const std::filesystem::path& f) {
    std::ostringstream s;
    s << std::ifstream(f).rdbuf();
    return s.str();
}

TEST(LiveSessionObject, RunsInItsThreadRecordsEventsAndPausesWithoutLosingRows) {
    QTemporaryDir dir;
    shimmer::EmulatorParams ep;
    ep.batteryMilliVolt = 3810.0;
    shimmer::ShimmerEmulator emu(ep);
    shimmer::ShimmerEmulatorPty pty(emu, 1.0);
    pty.open(dir.filePath(QStringLiteral("arm")));
    RobotSimulator robot;
    robot.listen();

    LiveSessionSetup setup;
    setup.upperArm = pty.devicePath();
    setup.robot = QStringLiteral("127.0.0.1:%1").arg(robot.port());
    setup.recordingDir = dir.filePath(QStringLiteral("session")).toStdString();
    setup.snapshotPeriodMs = 100;
    LiveSessionThread live(setup);
    ASSERT_NE(live.session()->thread(), QThread::currentThread());

    // The GUI side: everything arrives queued in this thread.
    std::vector<LiveSessionSnapshot> snapshots;
    bool snapshotsInThisThread = true;
    std::uint64_t robotSeen = 0, armSeen = 0;
    QStringList problems;
    QObject receiver;
    QObject::connect(live.session(), &LiveSession::linkSnapshot, &receiver, [&](const LiveSessionSnapshot& s) {
        snapshotsInThisThread = snapshotsInThisThread && QThread::currentThread() == receiver.thread();
        snapshots.push_back(s);
    });
    QObject::connect(live.session(), &SampleSource::robotSample, &receiver, [&](const core::RobotSample&) { ++robotSeen; });
    QObject::connect(live.session(), &SampleSource::armAccSample, &receiver, [&](const core::AccSample&) { ++armSeen; });
    QObject::connect(live.session(), &LiveSession::problem, &receiver, [&](const QString& m) { problems << m; });
    QObject::connect(live.session(), &SampleSource::error, &receiver, [&](const QString& m) { problems << m; });
    live.start();

    auto streaming = [&](const LiveSessionSnapshot& s) {
        if (s.links.size() != 2) return false;
        for (const auto& l : s.links) {
            if (l.status != DeviceLinkSnapshot::Status::Streaming || l.samples < 50) return false;
        }
        return true;
    };
    ASSERT_TRUE(test::waitFor([&] { return !snapshots.empty() && streaming(snapshots.back()) && snapshots.back().links[0].batteryMilliVolt > 0; },
                              20000))
        << problems.join(QStringLiteral("; ")).toStdString();
    {
        const auto& s = snapshots.back();
        EXPECT_TRUE(snapshotsInThisThread);
        EXPECT_EQ(s.links[0].device, DeviceLinkSnapshot::Device::UpperArm);
        EXPECT_EQ(s.links[0].target, pty.devicePath());
        EXPECT_EQ(s.links[1].device, DeviceLinkSnapshot::Device::Robot);
        // The battery the emulator reports, within the 12-bit ADC step (2·3000/4095 mV).
        EXPECT_NEAR(s.links[0].batteryMilliVolt, 3810.0, 2.0);
        for (const auto& l : s.links) {
            EXPECT_EQ(l.packetLossPercent, 0.0) << deviceName(l.device);
            // A sample at 100 Hz arrives every 10 ms; the snapshot is taken at most a few periods later.
            EXPECT_GE(l.lastSampleAgeS, 0.0) << deviceName(l.device);
            EXPECT_LT(l.lastSampleAgeS, 1.0) << deviceName(l.device);
        }
        EXPECT_TRUE(s.recording);
        EXPECT_FALSE(s.recordingPaused);
    }

    // A trial with a pause in it, as the game reports it.
    struct Sent {
        double t;
        QString kind;
        int target;
    };
    std::vector<Sent> sent;
    auto event = [&](const char* kind, int target) {
        const double t = live.sessionTimeS();
        sent.push_back({t, QString::fromLatin1(kind), target});
        live.appendEvent(t, QString::fromLatin1(kind), target, 1);
    };
    event("trial_start", -1);
    event("target_shown", 3);
    event("target_reached", 3);
    QThread::msleep(300);
    event("trial_pause", -1);
    live.pauseRecording();
    const double pausedAt = live.sessionTimeS();
    ASSERT_TRUE(test::waitFor([&] { return live.sessionTimeS() > pausedAt + 1.0; }, 5000));
    live.resumeRecording();
    event("trial_resume", -1);
    event("target_picked", 3);
    event("target_delivered", 3);
    QThread::msleep(300);
    event("trial_end", -1);
    // The robot acknowledges every event (retransmitted until then).
    ASSERT_TRUE(test::waitFor([&] { return robot.events().size() == sent.size(); }, 5000));
    live.stop();
    // Queued samples still on their way to this thread are delivered now.
    QCoreApplication::processEvents();
    ASSERT_FALSE(snapshots.empty());
    const LiveSessionSnapshot last = snapshots.back();
    EXPECT_FALSE(last.running);
    EXPECT_TRUE(problems.isEmpty()) << problems.join(QStringLiteral("; ")).toStdString();

    // events.csv: the contract's rows, in order, as sent.
    const auto rows = readEventsCsv(setup.recordingDir / "events.csv");
    ASSERT_EQ(rows.size(), sent.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_NEAR(rows[i].t, sent[i].t, 1e-6) << i;
        EXPECT_EQ(rows[i].kind, sent[i].kind.toStdString()) << i;
        EXPECT_EQ(rows[i].target, sent[i].target) << i;
        EXPECT_EQ(rows[i].trial, 1) << i;
    }
    // The robot got each as an EVENT (docs/robot-protocol.md kinds), on the session clock, once.
    const robot::EventKind expectedKinds[] = {robot::EventKind::ExerciseStart,  robot::EventKind::TargetShown,
                                              robot::EventKind::TargetReached,  robot::EventKind::Pause,
                                              robot::EventKind::Resume,         robot::EventKind::TargetPicked,
                                              robot::EventKind::TargetDelivered, robot::EventKind::ExerciseEnd};
    ASSERT_EQ(robot.events().size(), std::size(expectedKinds));
    for (std::size_t i = 0; i < sent.size(); ++i) {
        const auto& e = robot.events()[i];
        EXPECT_EQ(e.kind, expectedKinds[i]) << i;
        EXPECT_EQ(e.target, sent[i].target) << i;
        EXPECT_NEAR(static_cast<double>(e.sessionTimeUs) * 1e-6, sent[i].t, 1e-6) << i;
        EXPECT_EQ(e.text, sent[i].kind.toStdString() + " trial=1") << i;
    }

    // Pause: every sample the session emitted is a row or was skipped while paused, none lost;
    // the recording shows the pause as a gap of about its length.
    // (the meta of this test is a default one, so the streams are read one by one with core's readers)
    core::SessionData rec;
    rec.robot = core::readRobotCsv(setup.recordingDir / "robot.csv");
    rec.armAcc = core::readArmAccCsv(setup.recordingDir / "arm_acc.csv");
    EXPECT_NE(readText(setup.recordingDir / "meta.json").find("\"state\": \"complete\""), std::string::npos);
    EXPECT_EQ(rec.robot.size() + rec.armAcc.size() + last.rows.skippedWhilePaused, robotSeen + armSeen);
    EXPECT_GT(last.rows.skippedWhilePaused, 100u);  // ≈ 1 s of 100 Hz + 102.4 Hz
    double widestGap = 0, gapStart = 0;
    for (std::size_t i = 1; i < rec.robot.size(); ++i) {
        if (rec.robot[i].t - rec.robot[i - 1].t > widestGap) {
            widestGap = rec.robot[i].t - rec.robot[i - 1].t;
            gapStart = rec.robot[i - 1].t;
        }
    }
    EXPECT_GT(widestGap, 0.9);
    // The gap lies between the pause and resume events.
    EXPECT_GE(gapStart, sent[3].t - 0.5);
    EXPECT_LE(gapStart + widestGap, sent[4].t + 0.5);
}

TEST(LiveSessionObject, AUnitThatCannotBeOpenedIsNamedWithTheSystemError) {
    QTemporaryDir dir;
    RobotSimulator robot;
    robot.listen();
    LiveSessionSetup setup;
    setup.upperArm = dir.filePath(QStringLiteral("no-such-rfcomm"));
    setup.robot = QStringLiteral("127.0.0.1:%1").arg(robot.port());
    LiveSession session(setup);
    QString failure;
    DeviceLinkSnapshot::Device which = DeviceLinkSnapshot::Device::Robot;
    std::uint64_t poses = 0;
    QObject::connect(&session, &LiveSession::deviceFailed, [&](DeviceLinkSnapshot::Device d, const QString& m) {
        which = d;
        failure = m;
    });
    QObject::connect(&session, &SampleSource::robotSample, [&](const core::RobotSample&) { ++poses; });
    ASSERT_TRUE(session.startSession());
    ASSERT_TRUE(test::waitFor([&] { return !failure.isEmpty() && poses > 20; }, 10000));
    EXPECT_EQ(which, DeviceLinkSnapshot::Device::UpperArm);
    EXPECT_TRUE(failure.startsWith(QStringLiteral("upper-arm sensor ") + setup.upperArm + QStringLiteral(": cannot open ")))
        << failure.toStdString();
    EXPECT_TRUE(failure.contains(QStringLiteral("No such file or directory"))) << failure.toStdString();
    const auto s = session.snapshot();
    ASSERT_EQ(s.links.size(), 2u);
    EXPECT_EQ(s.links[0].status, DeviceLinkSnapshot::Status::Failed);
    EXPECT_EQ(s.links[1].status, DeviceLinkSnapshot::Status::Streaming);  // the robot goes on
    session.stop();
}

TEST(LiveSessionObject, WithoutDevicesOrWithAnUnusableFolderItDoesNotStart) {
    LiveSession none(LiveSessionSetup{});
    QString error;
    QObject::connect(&none, &SampleSource::error, [&](const QString& m) { error = m; });
    EXPECT_FALSE(none.startSession());
    EXPECT_TRUE(error.startsWith(QStringLiteral("No device is assigned"))) << error.toStdString();

    QTemporaryDir dir;
    RobotSimulator robot;
    robot.listen();
    LiveSessionSetup setup;
    setup.robot = QStringLiteral("127.0.0.1:%1").arg(robot.port());
    setup.recordingDir = dir.filePath(QStringLiteral("s")).toStdString();
    { SessionRecorder(setup.recordingDir, "{}").finish(); }  // a session already recorded there
    LiveSession taken(setup);
    EXPECT_FALSE(taken.startSession());
    EXPECT_TRUE(taken.errorString().contains(QStringLiteral("a session is already recorded here"))) << taken.errorString().toStdString();
    EXPECT_FALSE(taken.running());
}

TEST(SessionEvents, RowsBreakingTheContractAreRefusedAndNothingIsWritten) {
    QTemporaryDir dir;
    const std::filesystem::path d = dir.filePath(QStringLiteral("s")).toStdString();
    SessionRecorder rec(d, "{}");
    rec.appendEvent(1.5, "trial_start", -1, 1);
    EXPECT_THROW(rec.appendEvent(1.4, "target_shown", 0, 1), std::invalid_argument);  // t goes back
    EXPECT_THROW(rec.appendEvent(2.0, "target_hit", 0, 1), std::invalid_argument);    // not a contract kind
    EXPECT_THROW(rec.appendEvent(2.0, "target_shown", -2, 1), std::invalid_argument);
    EXPECT_THROW(rec.appendEvent(2.0, "target_shown", 0, 0), std::invalid_argument);   // trials count from 1
    EXPECT_THROW(rec.appendEvent(std::nan(""), "target_shown", 0, 1), std::invalid_argument);
    try {
        rec.appendEvent(2.0, "target_hit", 0, 1);
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("got 'target_hit'"), std::string::npos) << e.what();
    }
    rec.appendEvent(1.5, "target_shown", 7, 1);  // equal times are allowed (non-decreasing)
    rec.finish();
    const auto rows = readEventsCsv(d / "events.csv");
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[1].kind, "target_shown");
    EXPECT_EQ(rows[1].target, 7);
}

TEST(SessionPrivacy, TheFolderAndEveryFileAreOwnerOnlyWhateverTheUmask) {
    QTemporaryDir dir;
    const mode_t old = ::umask(0);  // the most permissive umask: files would be 0666
    const std::filesystem::path d = dir.filePath(QStringLiteral("s")).toStdString();
    {
        SessionRecorder rec(d, "{}");
        const double p[3] = {0, 0, 0}, q[4] = {1, 0, 0, 0};
        rec.appendRobot(0.0, p, q);
        rec.appendEvent(0.0, "trial_start", -1, 1);
        rec.updateMeta("{}");
        rec.finish();
    }
    ::umask(old);
    using P = std::filesystem::perms;
    EXPECT_EQ(std::filesystem::status(d).permissions() & P::all, P::owner_all);
    int files = 0;
    for (const auto& e : std::filesystem::directory_iterator(d)) {
        ++files;
        EXPECT_EQ(e.status().permissions() & P::all, P::owner_read | P::owner_write) << e.path();
    }
    EXPECT_EQ(files, 5);  // meta.json and the four CSVs
}

TEST(SessionEvents, ATornEventRowIsCutByRecovery) {
    QTemporaryDir dir;
    const std::filesystem::path d = dir.filePath(QStringLiteral("s")).toStdString();
    {
        SessionRecorder rec(d, "{}");
        rec.appendEvent(0.5, "calibration_start", -1, 1);
        rec.syncIfDue(std::chrono::milliseconds(0));
        // A crash: the recorder never finishes (its destructor would); emulate with a torn append.
        std::ofstream(d / "events.csv", std::ios::app) << "0.7,calibration_e";
        std::filesystem::copy(d, dir.filePath(QStringLiteral("crashed")).toStdString());
    }
    const std::filesystem::path crashed = dir.filePath(QStringLiteral("crashed")).toStdString();
    EXPECT_EQ(recoverSession(crashed), RecoveryResult::Recovered);
    const auto rows = readEventsCsv(crashed / "events.csv");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows[0].kind, "calibration_start");
}

}  // namespace
}  // namespace armrehab::devices
