// SPDX-License-Identifier: GPL-3.0-or-later
// The live path of a session, as the application runs it: emulated Shimmer3 units
// (byte-level, on pseudo-terminals) and the robot simulator (UDP) replay the
// virtual patient; DeviceManager + LiveDeviceSource put their samples on one
// session clock; SessionRecording writes the contract folder while it runs. The
// recording is then checked against the simulation's own truth.
#include "core/analysis/movement_analysis.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/session/session_io.h"
#include "core/simulation/virtual_patient.h"
#include "devices/clock/clock_aligner.h"
#include "devices/device_manager.h"
#include "devices/recording/session_recording.h"
#include "devices/robot/replay_path.h"
#include "devices/robot/robot_simulator.h"
#include "devices/shimmer/session_motion.h"
#include "devices/shimmer/shimmer_emulator_pty.h"
#include "devices/sources/live_device_source.h"
#include "../common/emulated_devices.h"
#include "../common/joint_rmse.h"
#include "wait_for.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace armrehab::devices {
namespace {

/// A short session: calibration phases of 9.5 s and four roulette movements (≈ 23 s).
core::sim::Scenario shortScenario() {
    core::sim::Scenario sc;
    sc.name = "live_short";
    sc.seed = 5;
    sc.timeline.dockS = 3.0;
    sc.timeline.carryS = 2.0;
    sc.timeline.settleS = 1.5;
    sc.timeline.referenceS = 3.0;
    sc.exercise.movements = 4;
    sc.exercise.outS = 1.0;
    sc.exercise.backS = 1.0;
    sc.exercise.holdTargetS = 0.3;
    sc.exercise.holdCenterS = 0.5;
    sc.exercise.tailS = 1.0;
    return sc;
}

template <typename Sample, typename Get>
Eigen::VectorXd interpolate(const std::vector<Sample>& v, double t, Get get) {
    auto it = std::lower_bound(v.begin(), v.end(), t, [](const Sample& s, double x) { return s.t < x; });
    if (it == v.begin()) return get(v.front());
    if (it == v.end()) return get(v.back());
    const Sample& b = *it;
    const Sample& a = *(it - 1);
    const double w = (t - a.t) / (b.t - a.t);
    return (1 - w) * get(a) + w * get(b);
}

core::SessionMeta shifted(core::SessionMeta m, double dt) {
    m.margDock.tStartS -= dt;
    m.margDock.tEndS -= dt;
    m.referencePose.tStartS -= dt;
    m.referencePose.tEndS -= dt;
    if (m.exercise) m.exercise->startS -= dt;
    return m;
}

TEST(LiveSession, EmulatedDevicesRecordTheVirtualPatientThatThenReconstructs) {
    const core::sim::SimulationOutput sim = core::sim::simulate(shortScenario());
    const core::SessionData& original = sim.session;
    QTemporaryDir dir;

    // One epoch for every device (tests/common/emulated_devices.h): at rig time r
    // they play the original's time r + t0.
    test::EmulatedDevices rig(original, dir.path());

    DeviceManager manager;
    manager.assign(ShimmerRole::UpperArm, rig.armPath());
    manager.assign(ShimmerRole::Shoulder, rig.shoulderPath());
    RobotLinkParams rp;
    rp.robotPort = rig.robotPort();
    manager.assignRobot(rp);
    LiveDeviceSource source(manager);
    QStringList errors;
    QObject::connect(&source, &SampleSource::error, [&](const QString& e) { errors << e; });

    // The recording starts with the patient's facts; the calibration intervals
    // become known during the session (here: the simulation's, on this clock).
    const std::filesystem::path out = dir.filePath(QStringLiteral("session")).toStdString();
    source.start();
    // original time = recorded time + shift: the session clock read between two
    // readings of the rig's less than 50 µs apart (a thread preempted between
    // them, as on a busy machine, reads again), so the shift is not scheduling.
    const double shift = [&] {
        double best = 0, width = 1e300;
        for (int i = 0; i < 100 && width > 50e-6; ++i) {
            const double a = rig.nowS();
            const double session = source.sessionTimeS();
            const double b = rig.nowS();
            if (b - a < width) width = b - a, best = rig.originalTimeS(0.5 * (a + b)) - session;
        }
        return best;
    }();
    SessionRecording recording(source, out, original.meta);
    recording.updateMeta(shifted(original.meta, shift));
    const double endOriginalS = original.robot.back().t;
    ASSERT_TRUE(test::waitFor([&] { return rig.originalTimeS(rig.nowS()) > endOriginalS + 0.3; }, 60000));
    recording.finish();
    source.stop();
    EXPECT_TRUE(errors.isEmpty()) << errors.join(QStringLiteral("; ")).toStdString();
    EXPECT_FALSE(recording.hasFailed()) << recording.errorString().toStdString();

    // The folder is a complete contract session.
    const core::SessionData rec = core::readSession(out);
    std::ostringstream metaText;
    metaText << std::ifstream(out / "meta.json").rdbuf();
    EXPECT_NE(metaText.str().find("\"state\": \"complete\""), std::string::npos);
    EXPECT_EQ(rec.robot.size(), recording.stats().robot);
    EXPECT_EQ(rec.armAcc.size(), source.stats().armAcc);
    EXPECT_EQ(rec.shoulderMarg.size(), source.stats().shoulderMarg);

    // Every stream covers the session at its rate, nothing lost on a clean link.
    // Counts, not latencies: until the clock aligner has its first drift fit
    // (ClockAlignerParams::minFitSpanS of device time) a stream is mapped with the
    // least delay seen so far, so the first samples of a busy start can be stamped
    // up to that start-up delay late. Nothing lost means at least rate × span + 1
    // samples over the whole stream; the rate itself is checked from the fit on.
    auto expectCovers = [&](const char* name, const std::vector<double>& t, double rateHz) {
        ASSERT_GT(t.size(), 100u) << name;
        // (When the links come up is wall time — a busy machine delays it — so it is
        // not checked; the counts below are.)
        EXPECT_GT(t.back(), endOriginalS - shift) << name;
        EXPECT_GE(static_cast<double>(t.size()), rateHz * (t.back() - t.front()) + 1 - 2.0) << name;
        const double fitFromS = t.front() + ClockAlignerParams{}.minFitSpanS + 1.0;
        const auto from = std::lower_bound(t.begin(), t.end(), fitFromS);
        ASSERT_GT(std::distance(from, t.end()), 100) << name;
        EXPECT_NEAR(static_cast<double>(std::distance(from, t.end())), rateHz * (t.back() - *from) + 1, 2.0) << name;
    };
    auto times = [](const auto& v) {
        std::vector<double> t;
        for (const auto& s : v) t.push_back(s.t);
        return t;
    };
    expectCovers("robot", times(rec.robot), 100.0);
    expectCovers("arm", times(rec.armAcc), 102.4);
    expectCovers("shoulder", times(rec.shoulderMarg), 102.4);
    EXPECT_EQ(manager.quality(ShimmerRole::UpperArm).packetLossPercent, 0.0);
    EXPECT_EQ(manager.quality(ShimmerRole::Shoulder).packetLossPercent, 0.0);
    EXPECT_TRUE(manager.robotQuality().assigned);
    EXPECT_LT(manager.robotQuality().packetLossPercent, 0.5);

    // Values: what the original session holds at the same instant, within the
    // sensors' quantisation and the clock alignment (δmin of a local link ≲ 1 ms).
    auto worst = [](auto&& f, const auto& v) {
        double w = 0, wt = 0, sum = 0;
        for (const auto& s : v) {
            const double e = f(s);
            sum += e * e;
            if (e > w) {
                w = e;
                wt = s.t;
            }
        }
        std::cout << "  worst " << w << " at " << wt << " s, rms " << std::sqrt(sum / static_cast<double>(v.size())) << "\n";
        return w;
    };
    // The robot's heartbeat echoes measure its link's latency (ClockAligner round
    // trips), so its mapped time is the sampling instant, not "+ least latency"
    // (which was 7.5 ms with both cores busy before): estimate what constant lag is
    // left (least squares over a grid), bound it, and compare the values without it.
    auto robotRms = [&](double lagS) {
        double sum = 0;
        for (const auto& s : rec.robot) {
            const auto p = interpolate(original.robot, s.t + shift - lagS, [](const core::RobotSample& o) -> Eigen::VectorXd { return o.p_r_ee; });
            sum += (s.p_r_ee - p.head<3>()).squaredNorm();
        }
        return sum;
    };
    double robotLagS = 0, bestSum = robotRms(0);
    for (double lag = -0.05; lag <= 0.05; lag += 0.0001) {
        const double sum = robotRms(lag);
        if (sum < bestSum) bestSum = sum, robotLagS = lag;
    }
    std::cout << "robot link lag " << robotLagS * 1e3 << " ms\n";
    // Left: half the asymmetry of the least delays of the loopback link (the
    // simulator's 2 ms tick is not in it: a pose carries its sampling instant).
    // Before, 5-7.5 ms under load came from the rig: the robot's clock starts after
    // its UDP bind, which a busy machine holds up, and the rig took its offset
    // before (issue 11; it now reads it off the running clock). Measured 0.0-0.1
    // ms at load 12-14; issue 11's bound: 1 ms.
    EXPECT_LT(std::abs(robotLagS), 0.001);
    const double robotErrM = worst(
        [&](const core::RobotSample& s) {
            const auto p = interpolate(original.robot, s.t + shift - robotLagS,
                                       [](const core::RobotSample& o) -> Eigen::VectorXd { return o.p_r_ee; });
            return (s.p_r_ee - p.head<3>()).norm();
        },
        rec.robot);
    const double accErr = worst(
        [&](const core::AccSample& s) {
            const auto a = interpolate(original.armAcc, s.t + shift, [](const core::AccSample& o) -> Eigen::VectorXd { return o.accMPerS2; });
            return (s.accMPerS2 - a.head<3>()).norm();
        },
        rec.armAcc);
    const double gyrErr = worst(
        [&](const core::MargSample& s) {
            const auto g =
                interpolate(original.shoulderMarg, s.t + shift, [](const core::MargSample& o) -> Eigen::VectorXd { return o.gyrRadPerS; });
            return (s.gyrRadPerS - g.head<3>()).norm();
        },
        rec.shoulderMarg);
    std::cout << "live session: " << rec.robot.size() << " robot, " << rec.armAcc.size() << " arm, " << rec.shoulderMarg.size()
              << " shoulder samples; worst robot " << robotErrM * 1e3 << " mm, acc " << accErr << " m/s^2, gyro " << gyrErr
              << " rad/s\n";
    // Measured: 0.87 mm with the lag in; without it 0.008 mm (lag 7.5 ms, both cores
    // busy): what is left is the change of the mapping along the session.
    EXPECT_LT(robotErrM, 0.002);  // the handle moves ≤ 0.35 m/s: ≤ 6 ms of mapping drift
    EXPECT_LT(accErr, 0.05);       // 12-bit ±2 g quantisation ≈ 0.01 m/s² plus the noise between two sampling grids
    EXPECT_LT(gyrErr, 0.005);

    // The recording reconstructs like the original: joint angles against the truth.
    const core::ReconstructionResult result = core::reconstructSession(rec);
    ASSERT_GT(result.samples.size(), 500u);
    const test::JointRmse joint = test::jointRmse(result.samples, sim.truth, shift);
    ASSERT_GT(joint.compared, result.samples.size() * 9 / 10);
    const double rmse = joint.rmseRad;
    const std::size_t n = joint.compared;
    const auto track = core::toTrack(result);
    const core::ExerciseResult ex = core::analyseExercise(track, result.calibration.p_s_ref_r, core::rouletteLayout(rec.meta));
    std::cout << "live session: joint RMSE " << rmse << " rad over " << n << " samples, " << ex.movements.size() << " movements\n";
    EXPECT_LT(rmse, 0.01);  // the offline bound of the reconstruction tests; measured 0.0018 rad
    EXPECT_EQ(ex.movements.size(), 4u);
}

TEST(LiveSession, RecordingKeepsEveryGoodSampleThroughFaultsAndADisconnect) {
    QTemporaryDir dir;
    shimmer::EmulatorParams params;
    params.seed = 9;
    shimmer::ShimmerEmulator emu(params);
    shimmer::FaultPlan faults;
    faults.garbageProbability = 0.02;
    faults.truncateProbability = 0.01;
    faults.corruptProbability = 0.01;
    faults.dropProbability = 0.005;
    emu.setFaults(faults);
    shimmer::ShimmerEmulatorPty pty(emu, 10.0);
    pty.open(dir.filePath(QStringLiteral("shoulder")));

    DeviceManager manager;
    ShimmerConfig config;
    config.crcBytes = 2;
    config.reconnectInitialMs = 20;
    manager.assign(ShimmerRole::Shoulder, pty.devicePath(), config);
    std::vector<ShimmerSample> delivered;
    QObject::connect(&manager, &DeviceManager::sample, [&](ShimmerRole, const ShimmerSample& s) { delivered.push_back(s); });
    int linkLost = 0;
    QObject::connect(manager.driver(ShimmerRole::Shoulder), &ShimmerDriver::linkLost, [&] { ++linkLost; });
    LiveDeviceSource source(manager);
    const std::filesystem::path out = dir.filePath(QStringLiteral("session")).toStdString();
    source.start();
    SessionRecording recording(source, out, core::SessionMeta{});

    ASSERT_TRUE(test::waitFor([&] { return pty.trueTimeS() > 15.0; }, 20000));
    pty.disconnectFor(3.0);
    ASSERT_TRUE(test::waitFor([&] { return linkLost == 1 && manager.quality(ShimmerRole::Shoulder).state == ShimmerDriver::State::Streaming; },
                              20000));
    const double restartedAt = pty.trueTimeS();
    ASSERT_TRUE(test::waitFor([&] { return pty.trueTimeS() > restartedAt + 15.0; }, 20000));
    recording.finish();
    source.stop();

    // Every sample the driver delivered is a row, in order, with its values.
    const auto rows = core::readShoulderMargCsv(out / "shoulder_marg.csv");
    ASSERT_EQ(rows.size(), delivered.size());
    ASSERT_GT(rows.size(), 2000u);
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const auto& d = delivered[i];
        ASSERT_NEAR(rows[i].t, d.sessionTimeS, 1e-9 * std::max(1.0, d.sessionTimeS)) << i;
        for (int k = 0; k < 3; ++k) {
            const auto kk = static_cast<std::size_t>(k);
            ASSERT_NEAR(rows[i].accMPerS2[k], d.value.accMPerS2[kk], 1e-8) << i;
            ASSERT_NEAR(rows[i].gyrRadPerS[k], d.value.gyrRadPerS[kk], 1e-8) << i;
            ASSERT_NEAR(rows[i].magUT[k], d.value.magUT[kk], 1e-7) << i;
        }
    }
    // The loss was counted (faults and the outage) and reported.
    const auto q = manager.quality(ShimmerRole::Shoulder);
    EXPECT_GT(q.packetLossPercent, 1.0);
    EXPECT_GE(q.reconnects, 1u);
    EXPECT_EQ(source.stats().wrongSensors, 0u);
}

/// A source the test drives by hand: it emits what it is told, when told.
class HandSource : public SampleSource {
public:
    [[nodiscard]] std::optional<core::SessionMeta> meta() const override { return std::nullopt; }
    void start() override {}
    void stop() override {}
};

// A pause leaves out the samples stamped between the pause and the resume,
// whenever they arrive: the robot's on time, the upper arm's half a second late
// (a slow link, or the device thread held up by the pause's own disk sync on a
// busy machine: LiveSessionObject.RunsInItsThread… failed 1 in 70 loaded runs
// with no gap in robot.csv, the pause having been applied by arrival). The arm's
// samples stamped before the pause and arriving during it are rows; those
// stamped inside it and arriving after the resume are not.
TEST(SessionRecordingPause, LeavesOutWhatIsStampedInsideThePauseWheneverItArrives) {
    QTemporaryDir dir;
    HandSource source;
    const std::filesystem::path out = dir.filePath(QStringLiteral("session")).toStdString();
    std::size_t robotRows = 0, armRows = 0, skipped = 0;
    {
        SessionRecording recording(source, out, core::SessionMeta{});
        for (int k = 0; k <= 200; ++k) {  // robot time 0 … 2 s, 100 Hz
            const double t = 0.01 * k;
            if (k == 100) recording.setPaused(true, 1.0);
            if (k == 150) recording.setPaused(false, 1.5);
            core::RobotSample robot;
            robot.t = t;
            emit source.robotSample(robot);
            robotRows += (t >= 1.0 - 1e-9 && t < 1.5 - 1e-9) ? 0 : 1;
            if (k >= 50) {
                core::AccSample arm;
                arm.t = 0.01 * (k - 50);
                emit source.armAccSample(arm);
                armRows += (arm.t >= 1.0 - 1e-9 && arm.t < 1.5 - 1e-9) ? 0 : 1;
            }
        }
        skipped = recording.stats().skippedWhilePaused;
        recording.finish();
    }
    const auto robot = core::readRobotCsv(out / "robot.csv");
    const auto arm = core::readArmAccCsv(out / "arm_acc.csv");
    EXPECT_EQ(robot.size(), robotRows);  // 151: 0 … 0.99 and 1.5 … 2
    EXPECT_EQ(arm.size(), armRows);      // 101: 0 … 0.99 (half of them during the pause) and 1.5
    EXPECT_EQ(skipped, 50u + 50u);
    for (const auto& r : robot) EXPECT_FALSE(r.t >= 1.0 - 1e-9 && r.t < 1.5 - 1e-9) << r.t;
    for (const auto& a : arm) EXPECT_FALSE(a.t >= 1.0 - 1e-9 && a.t < 1.5 - 1e-9) << a.t;
}

TEST(LiveSource, WithoutAnyAssignedDeviceReportsAnErrorAndDoesNotStart) {
    DeviceManager manager;
    LiveDeviceSource source(manager);
    QString error;
    bool started = false;
    QObject::connect(&source, &SampleSource::error, [&](const QString& e) { error = e; });
    QObject::connect(&source, &SampleSource::started, [&] { started = true; });
    source.start();
    EXPECT_FALSE(started);
    EXPECT_FALSE(source.running());
    EXPECT_TRUE(error.contains(QStringLiteral("No device is assigned"))) << error.toStdString();
}

TEST(LiveSource, ARobotThatStopsAnsweringIsReportedAndResubscribed) {
    RobotSimulator robot;
    robot.listen();
    const quint16 port = robot.port();
    DeviceManager manager;
    RobotLinkParams rp;
    rp.robotPort = port;
    rp.timeoutMs = 300;
    rp.heartbeatMs = 50;
    manager.assignRobot(rp);
    LiveDeviceSource source(manager);
    QStringList errors;
    std::size_t poses = 0;
    QObject::connect(&source, &SampleSource::error, [&](const QString& e) { errors << e; });
    QObject::connect(&source, &SampleSource::robotSample, [&](const core::RobotSample&) { ++poses; });
    source.start();
    ASSERT_TRUE(test::waitFor([&] { return poses > 50 && manager.robotQuality().connected; }, 5000));
    robot.pause();  // BYE, then silence; the port stays bound (no other test can take it)
    ASSERT_TRUE(test::waitFor([&] { return !errors.isEmpty(); }, 5000));
    EXPECT_TRUE(errors.front().startsWith(QStringLiteral("robot:"))) << errors.front().toStdString();
    EXPECT_FALSE(manager.robotQuality().connected);
    EXPECT_EQ(manager.robotQuality().linkLosses, 1u);
    // The robot comes back on the same port: the link resubscribes by itself.
    robot.resume();
    EXPECT_EQ(robot.port(), port);
    const std::size_t before = poses;
    ASSERT_TRUE(test::waitFor([&] { return poses > before + 50; }, 5000));
    EXPECT_TRUE(manager.robotQuality().connected);
    source.stop();
}

}  // namespace
}  // namespace armrehab::devices
