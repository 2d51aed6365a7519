// SPDX-License-Identifier: GPL-3.0-or-later
// Soak (issue 11): a long session from the emulators at an accelerated clock
// through the live path (ShimmerDriver / RobotLink → DeviceManager →
// LiveDeviceSource) and the recorder (SessionRecording): resident memory flat
// after warm-up, no sample lost beyond those the emulators dropped, and the
// recording complete and reconstructable.
//
// The emulated clock (devices/clock/emulated_clock.h) runs as fast as the host
// keeps up and is the session clock too, so the figures do not depend on the
// machine's load. The virtual patient's short session repeats (every stream
// loops with the robot's period), so the joint angles of every loop have a truth.
//
// Soak.ShortRunsInCi: 40 emulated seconds (a few seconds of wall time). Soak.DISABLED_Long:
// ARMREHAB_SOAK_S emulated seconds (default 7200), run by scripts/soak.sh.
#include "core/reconstruction/session_reconstructor.h"
#include "core/session/session_io.h"
#include "core/simulation/virtual_patient.h"
#include "devices/clock/emulated_clock.h"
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

#include <QElapsedTimer>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

namespace armrehab::devices {
namespace {

core::sim::Scenario loopScenario() {
    core::sim::Scenario sc;
    sc.name = "soak_loop";
    sc.seed = 8;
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

/// Resident set size of this process, KiB (/proc/self/statm).
long rssKiB() {
    std::ifstream f("/proc/self/statm");
    long pages = 0, resident = 0;
    f >> pages >> resident;
    return resident * 4;  // 4 KiB pages on the targets we build for
}

struct Figures {
    double emulatedS = 0, wallS = 0;
    std::uint64_t armRows = 0, margRows = 0, robotRows = 0;
    std::uint64_t armDelivered = 0, margDelivered = 0, armDropped = 0, margDropped = 0;
    std::uint64_t robotSent = 0, robotDropped = 0, robotLost = 0;
    std::uint64_t armLost = 0, margLost = 0;
    long rssWarmKiB = 0, rssEndKiB = 0, rssMaxKiB = 0;
    std::vector<std::pair<double, long>> rssCurve;  ///< (emulated s, KiB) every 2.5 % of the run
    bool complete = false;
    std::size_t reconstructed = 0;
    double firstLoopRmseRad = -1, allLoopsRmseRad = -1;
};

Figures soak(double emulatedS) {
    const core::sim::SimulationOutput sim = core::sim::simulate(loopScenario());
    const core::SessionData& original = sim.session;
    const double period = shimmer::sessionMotionPeriodS(original);
    const double t0 = original.robot.front().t;
    QTemporaryDir dir;
    EmulatedClock clock(1000.0);  // as fast as the host keeps up

    test::EmulatedDevicesParams rigP;
    rigP.loop = true;
    rigP.clock = &clock;
    rigP.arm.seed = 31;
    rigP.arm.clockSkewPpm = 25;
    rigP.arm.historyLimit = 4096;
    rigP.shoulder.seed = 32;
    rigP.shoulder.clockSkewPpm = -35;
    rigP.shoulder.historyLimit = 4096;
    rigP.armLatency = LinkLatency::symmetric(0.020, 0.005, 1);
    rigP.shoulderLatency = LinkLatency::symmetric(0.020, 0.005, 2);
    rigP.robot.dropProbability = 0.001;
    rigP.robot.latency = LinkLatency::symmetric(0.001, 0.0002, 3);
    // The emulators' test-side bookkeeping is capped like their packet histories
    // (4096 ≈ 40 s): with the default 200000 poses the simulator's ring alone
    // grew 1.6 MB over the first 33 min, which is the test, not the live path.
    rigP.robot.seqHistoryLimit = 4096;
    test::EmulatedDevices rig(original, dir.path(), rigP);  // rig time e plays original time e + t0
    shimmer::ShimmerEmulator& armEmu = rig.armEmulator();
    shimmer::ShimmerEmulator& margEmu = rig.shoulderEmulator();
    RobotSimulator& robot = rig.robot();
    shimmer::FaultPlan faults;
    faults.dropProbability = 0.002;  // the radio loses a few: they must be the only ones missing
    armEmu.setFaults(faults);
    margEmu.setFaults(faults);

    DeviceManager manager;
    ShimmerConfig sc;
    sc.crcBytes = 2;
    manager.assign(ShimmerRole::UpperArm, rig.armPath(), sc);
    manager.assign(ShimmerRole::Shoulder, rig.shoulderPath(), sc);
    RobotLinkParams rp;
    rp.robotPort = robot.port();
    manager.assignRobot(rp);
    clock.addHold([&manager] { return manager.robotLink()->hasPendingInput(); });
    rig.armPty().setHostReadCounter([&manager] { return manager.driver(ShimmerRole::UpperArm)->bytesRead(); });
    rig.shoulderPty().setHostReadCounter([&manager] { return manager.driver(ShimmerRole::Shoulder)->bytesRead(); });
    LiveDeviceSource source(manager);
    source.setClock([&clock] { return clock.nowS(); });
    QStringList errors;
    QObject::connect(&source, &SampleSource::error, [&](const QString& e) { errors << e; });

    const std::filesystem::path out = dir.filePath(QStringLiteral("session")).toStdString();
    clock.start();
    source.start();  // session time = emulated time − its value now (≈ 0: the clock has not stepped)
    // Emulated time e plays original time e + t0; recorded time is e − e0.
    const double shift = clock.nowS() - source.sessionTimeS();  // e0
    core::SessionMeta meta = original.meta;
    for (auto* iv : {&meta.margDock, &meta.referencePose}) {
        iv->tStartS -= shift + t0;
        iv->tEndS -= shift + t0;
    }
    if (meta.exercise) meta.exercise->startS -= shift + t0;
    SessionRecording recording(source, out, meta);
    Figures f;
    QElapsedTimer wall;
    wall.start();
    // The curve from the start; warm-up is the first 20 % (the aligners' windows,
    // the emulators' capped histories and the recorder's buffers filling up).
    double nextRssAt = 0.0;
    const bool ran = test::waitFor(
        [&] {
            const double now = clock.nowS();
            if (now >= nextRssAt) {
                const long rss = rssKiB();
                f.rssCurve.emplace_back(now, rss);
                if (now >= 0.2 * emulatedS) {
                    if (f.rssWarmKiB == 0) f.rssWarmKiB = rss;
                    f.rssMaxKiB = std::max(f.rssMaxKiB, rss);
                }
                nextRssAt += 0.025 * emulatedS;
            }
            return now > emulatedS;
        },
        static_cast<int>(std::max(60.0, emulatedS) * 1000));
    recording.finish();
    source.stop();
    f.wallS = static_cast<double>(wall.elapsed()) * 1e-3;
    f.emulatedS = clock.nowS();
    f.rssEndKiB = rssKiB();
    f.rssMaxKiB = std::max(f.rssMaxKiB, f.rssEndKiB);
    EXPECT_TRUE(ran) << "emulated time reached " << clock.nowS() << " s of " << emulatedS;
    EXPECT_TRUE(errors.isEmpty()) << errors.join(QStringLiteral("; ")).toStdString();
    EXPECT_FALSE(recording.hasFailed()) << recording.errorString().toStdString();

    f.armDelivered = armEmu.fateCount(shimmer::ShimmerEmulator::Fate::Delivered);
    f.margDelivered = margEmu.fateCount(shimmer::ShimmerEmulator::Fate::Delivered);
    f.armDropped = armEmu.fateCount(shimmer::ShimmerEmulator::Fate::Dropped);
    f.margDropped = margEmu.fateCount(shimmer::ShimmerEmulator::Fate::Dropped);
    f.armLost = manager.driver(ShimmerRole::UpperArm)->stats().lostPackets;
    f.margLost = manager.driver(ShimmerRole::Shoulder)->stats().lostPackets;
    f.robotSent = robot.posesSent();
    f.robotDropped = robot.posesDropped();
    f.robotLost = manager.robotLink()->stats().lost;

    const core::SessionData rec = core::readSession(out);
    std::ostringstream metaText;
    metaText << std::ifstream(out / "meta.json").rdbuf();
    f.complete = metaText.str().find("\"state\": \"complete\"") != std::string::npos;
    f.armRows = rec.armAcc.size();
    f.margRows = rec.shoulderMarg.size();
    f.robotRows = rec.robot.size();
    EXPECT_EQ(f.armRows, source.stats().armAcc);
    EXPECT_EQ(f.margRows, source.stats().shoulderMarg);
    EXPECT_EQ(f.robotRows, source.stats().robot);

    const core::ReconstructionResult result = core::reconstructSession(rec);
    f.reconstructed = result.samples.size();
    // Recorded time t is rig time t + shift, which plays original time t + shift + t0;
    // folded into the first loop, without the loop's seams (the replay jumps there).
    // Later loops replay the dock and the carry too, with the reconstruction long
    // calibrated (the shoulder unit is on the dock then, not on the patient): the
    // loops after the first are compared over their exercise only.
    const double exerciseFromS = original.meta.exercise ? original.meta.exercise->startS : t0;
    auto inFirstLoop = [&](double t, bool firstOnly) -> std::optional<double> {
        const double sinceT0 = t + shift;
        if (firstOnly && sinceT0 >= period) return std::nullopt;
        const double inLoop = std::fmod(sinceT0, period);
        if (inLoop < 1.0 || period - inLoop < 1.0) return std::nullopt;
        if (!firstOnly && inLoop + t0 < exerciseFromS) return std::nullopt;
        return inLoop + t0;
    };
    f.firstLoopRmseRad = test::jointRmse(result.samples, sim.truth, [&](double t) { return inFirstLoop(t, true); }).rmseRad;
    f.allLoopsRmseRad = test::jointRmse(result.samples, sim.truth, [&](double t) { return inFirstLoop(t, false); }).rmseRad;

    std::cout << "soak: " << f.emulatedS << " s emulated in " << f.wallS << " s wall\n"
              << "  rows: arm " << f.armRows << " (emulator delivered " << f.armDelivered << ", dropped " << f.armDropped
              << ", driver lost " << f.armLost << "), shoulder " << f.margRows << " (delivered " << f.margDelivered << ", dropped "
              << f.margDropped << ", lost " << f.margLost << "), robot " << f.robotRows << " (sent " << f.robotSent << ", dropped "
              << f.robotDropped << ", lost " << f.robotLost << ")\n"
              << "  RSS after warm-up " << f.rssWarmKiB << " KiB, max " << f.rssMaxKiB << " KiB, end " << f.rssEndKiB << " KiB\n"
              << "  recording " << (f.complete ? "complete" : "NOT complete") << ", reconstructed " << f.reconstructed
              << " samples, joint RMSE first loop " << f.firstLoopRmseRad << " rad, all loops " << f.allLoopsRmseRad << " rad\n"
              << "  RSS curve (emulated s: KiB):";
    for (const auto& [t, kib] : f.rssCurve) std::cout << ' ' << static_cast<long>(t) << ':' << kib;
    std::cout << '\n';
    return f;
}

void expectSound(const Figures& f) {
    EXPECT_TRUE(f.complete);
    // Nothing lost beyond what the emulators dropped: every delivered packet is a row
    // except those still in flight when the session stopped (≤ 20 ms + 5 ms of link
    // at 102.4 Hz: ≤ 3), and the drivers' loss counts are the emulators' drops.
    EXPECT_LE(f.armRows, f.armDelivered);
    EXPECT_GE(f.armRows + 3, f.armDelivered);
    EXPECT_LE(f.margRows, f.margDelivered);
    EXPECT_GE(f.margRows + 3, f.margDelivered);
    EXPECT_GT(f.armDropped, 0u);
    EXPECT_EQ(f.armLost, f.armDropped);
    EXPECT_EQ(f.margLost, f.margDropped);
    EXPECT_LE(f.robotRows, f.robotSent);
    EXPECT_GE(f.robotRows + 2, f.robotSent);
    EXPECT_LE(f.robotLost, f.robotDropped);
    EXPECT_GE(f.robotLost + 2, f.robotDropped);
    // Memory flat after warm-up: what grows is bounded buffers only (aligner windows,
    // the emulators' capped histories, the robot simulator's last 200k sequence times).
    // Not under AddressSanitizer: its quarantine holds every freed block until
    // 256 MB are held (RSS rose 82 MB in 16 s, then stayed flat), which says
    // nothing about the program's own memory; the sanitizer checks the accesses.
#if defined(__SANITIZE_ADDRESS__)
    std::cout << "  (RSS bound not checked under AddressSanitizer)\n";
#else
    EXPECT_LT(f.rssMaxKiB - f.rssWarmKiB, 16 * 1024) << "resident memory grew after warm-up";
#endif
    EXPECT_GT(f.reconstructed, 1000u);
    EXPECT_GT(f.firstLoopRmseRad, 0.0);
    EXPECT_LT(f.firstLoopRmseRad, 0.01);  // the live session test's bound (measured 0.002)
    EXPECT_LT(f.allLoopsRmseRad, 0.01);   // and no worse at the end of a long session
}

TEST(Soak, ShortRunsInCi) { expectSound(soak(40.0)); }

TEST(Soak, DISABLED_Long) {
    const char* env = std::getenv("ARMREHAB_SOAK_S");
    const double s = env ? std::atof(env) : 7200.0;
    expectSound(soak(s > 0 ? s : 7200.0));
}

}  // namespace
}  // namespace armrehab::devices
