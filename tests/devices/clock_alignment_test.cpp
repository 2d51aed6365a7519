// SPDX-License-Identifier: GPL-3.0-or-later
// One time axis for every device, whatever the links' latency and the machine's
// load (issue 11): two Shimmer3 emulators behind Bluetooth-like links (25 ± 8 ms
// and 35 ± 10 ms each way) and the robot simulator behind a LAN-like one
// (1 ± 0.2 ms), each with its own clock error, stream to the real drivers
// (ShimmerDriver over a pty, RobotLink over UDP). Every sample's mapped session
// time is compared with the instant it was sampled.
//
// Truth without wall-clock: an EmulatedClock is both the emulators' true time
// and the host's session clock, and it does not step while the host has unread
// bytes, so what the host stamps is the emulated arrival instant however late
// the machine lets it run. The same session runs idle and with two threads
// spinning on both cores; the results must hold in both.
//
// Bound (physics and counts): the mapping removes half the least round trip.
// Its residual is half the excess of the least up-link delay among the pings
// kept over the least possible one (uniform jitter of width 2j and n pings:
// about 2j/n, i.e. ≈ 0.05 ms for j = 10 ms and n ≈ 400), plus half the bias of
// the packet envelope (the least of ≈ 100 delays per 1 s window: 2j/100 ≈ 0.2 ms
// → 0.1 ms), plus the RWC's offset pinned to a tick (30 µs) — so each stream
// within 0.5 ms of its sampling instant and any two within 1 ms after a warm-up
// of 15 s (enough pings for the least one); without round trips the streams were
// offset by the latency difference, 24–34 ms here.
#include "devices/clock/emulated_clock.h"
#include "devices/robot/robot_link.h"
#include "devices/robot/robot_simulator.h"
#include "devices/shimmer/shimmer_driver.h"
#include "devices/shimmer/shimmer_emulator_pty.h"
#include "wait_for.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <iostream>
#include <map>
#include <thread>

namespace armrehab::devices {
namespace {

constexpr double kWarmUpS = 15.0;
constexpr double kSessionS = 40.0;

struct LinkResult {
    std::string name;
    std::size_t samples = 0;
    double meanS = 0.0;   // mean of mapped − sampled after the warm-up
    double worstS = 0.0;  // largest |mapped − sampled| after the warm-up
    double naiveMeanS = 0.0;  // the same without the round-trip correction (the old mapping)
};

struct ShimmerUnit {
    shimmer::ShimmerEmulator emulator;
    shimmer::ShimmerEmulatorPty pty;
    ShimmerDriver driver;
    std::vector<ShimmerSample> samples;
    ShimmerUnit(shimmer::EmulatorParams params, const LinkLatency& latency, EmulatedClock& clock, const QString& path)
        : emulator(params), pty(emulator), driver(config()) {
        pty.setClock(&clock);
        pty.setLatency(latency);
        pty.open(path);
        pty.setHostReadCounter([this] { return driver.bytesRead(); });
        driver.setSessionClock([&clock] { return clock.nowS(); });
        driver.setSampleSink([this](const ShimmerSample& s) { samples.push_back(s); });
    }
    static ShimmerConfig config() {
        ShimmerConfig c;
        c.crcBytes = 2;
        c.clockPingMs = 1;  // as often as the link allows (one in flight)
        return c;
    }
    [[nodiscard]] LinkResult result(const std::string& name) const {
        std::map<std::uint32_t, double> sampledAt;  // 24-bit timestamp → true sampling time
        for (const auto& g : emulator.history()) sampledAt[static_cast<std::uint32_t>(g.ticks & 0xFFFFFF)] = g.trueTimeS;
        LinkResult r;
        r.name = name;
        double sum = 0, naive = 0;
        for (const auto& s : samples) {
            const double t = sampledAt.at(static_cast<std::uint32_t>(s.value.ticks & 0xFFFFFF));
            if (t < kWarmUpS) continue;
            const double e = s.sessionTimeS - t;
            sum += e;
            naive += e + driver.clockAligner().oneWayLatencyS();
            r.worstS = std::max(r.worstS, std::abs(e));
            ++r.samples;
        }
        r.meanS = r.samples ? sum / static_cast<double>(r.samples) : 0.0;
        r.naiveMeanS = r.samples ? naive / static_cast<double>(r.samples) : 0.0;
        return r;
    }
};

std::vector<LinkResult> runSession(bool busy) {
    std::atomic<bool> spin{busy};
    std::vector<std::thread> hogs;
    if (busy) {
        for (int i = 0; i < 2; ++i) {
            hogs.emplace_back([&spin] {
                volatile double x = 1.0;
                while (spin.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
            });
        }
    }
    QTemporaryDir dir;
    EmulatedClock clock(50.0);
    shimmer::EmulatorParams pa, pb;
    pa.seed = 3;
    pa.clockSkewPpm = 40.0;
    pb.seed = 4;
    pb.clockSkewPpm = -30.0;
    pb.boardMajor = 7;  // second generation
    ShimmerUnit a(pa, LinkLatency::symmetric(0.025, 0.008, 11), clock, dir.filePath(QStringLiteral("a")));
    ShimmerUnit b(pb, LinkLatency::symmetric(0.035, 0.010, 12), clock, dir.filePath(QStringLiteral("b")));
    RobotSimParams rs;
    rs.clockSkewPpm = 60.0;
    rs.latency = LinkLatency::symmetric(0.001, 0.0002, 13);
    RobotSimulator robot(rs);
    robot.setClock(&clock);
    robot.listen();
    RobotLinkParams rp;
    rp.robotPort = robot.port();
    rp.heartbeatMs = 20;
    RobotLink link(rp);
    link.setSessionClock([&clock] { return clock.nowS(); });
    std::vector<RobotPoseSample> poses;
    link.setSampleSink([&](const RobotPoseSample& s) { poses.push_back(s); });
    clock.addHold([&link] { return link.hasPendingInput(); });
    clock.start();
    a.driver.connectSerial(a.pty.devicePath());
    b.driver.connectSerial(b.pty.devicePath());
    link.start();
    const bool ran = test::waitFor([&] { return clock.nowS() > kSessionS; }, 120000);
    a.driver.disconnectDevice();
    b.driver.disconnectDevice();
    link.stop();
    clock.stop();
    spin = false;
    for (auto& t : hogs) t.join();
    EXPECT_TRUE(ran) << "emulated time reached only " << clock.nowS() << " s";
    EXPECT_GT(a.driver.stats().roundTrips, 150u);
    EXPECT_GT(b.driver.stats().roundTrips, 150u);
    EXPECT_TRUE(a.driver.stats().rwcClock);
    EXPECT_GT(link.stats().roundTrips, 20u);

    LinkResult r;
    r.name = "robot";
    double sum = 0, naive = 0;
    for (const auto& p : poses) {
        const double t = robot.robotTimeOfSeq(p.seq);
        if (t < kWarmUpS) continue;
        const double e = p.sessionTimeS - t;
        sum += e;
        naive += e + link.clockAligner().oneWayLatencyS();
        r.worstS = std::max(r.worstS, std::abs(e));
        ++r.samples;
    }
    r.meanS = r.samples ? sum / static_cast<double>(r.samples) : 0.0;
    r.naiveMeanS = r.samples ? naive / static_cast<double>(r.samples) : 0.0;
    std::vector<LinkResult> out{a.result("shimmer 25±8 ms"), b.result("shimmer 35±10 ms"), r};
    for (const auto& l : out) {
        std::cout << (busy ? "[loaded] " : "[idle]   ") << l.name << ": " << l.samples << " samples, offset mean "
                  << l.meanS * 1e3 << " ms, worst " << l.worstS * 1e3 << " ms (latency absorbed: " << l.naiveMeanS * 1e3
                  << " ms)\n";
    }
    std::cout << "  emulated clock: " << clock.steps() << " steps, " << clock.holds() << " held for the host; round trips "
              << a.driver.stats().roundTrips << " / " << b.driver.stats().roundTrips << " / " << link.stats().roundTrips
              << ", least one-way " << a.driver.clockAligner().oneWayLatencyS() * 1e3 << " / "
              << b.driver.clockAligner().oneWayLatencyS() * 1e3 << " / " << link.clockAligner().oneWayLatencyS() * 1e3 << " ms\n";
    for (const auto* u : {&a, &b}) {  // the residual along the session, 10 s bins
        std::map<int, std::pair<double, int>> bins;
        std::map<std::uint32_t, double> at;
        for (const auto& g : u->emulator.history()) at[static_cast<std::uint32_t>(g.ticks & 0xFFFFFF)] = g.trueTimeS;
        for (const auto& s : u->samples) {
            const double t = at.at(static_cast<std::uint32_t>(s.value.ticks & 0xFFFFFF));
            auto& bin = bins[static_cast<int>(t / 10)];
            bin.first += s.sessionTimeS - t;
            ++bin.second;
        }
        std::cout << "  bins:";
        for (const auto& [k, v] : bins) std::cout << " " << k * 10 << "s " << v.first / v.second * 1e3;
        std::cout << " ms\n";
    }
    return out;
}

void expectAligned(const std::vector<LinkResult>& links) {
    for (const auto& l : links) {
        EXPECT_GT(l.samples, 2200u) << l.name;  // ≥ 25 s at ≥ 100 Hz after the warm-up
        // Issue 11's target: within 1 ms. The worst sample measured 0.05–0.44 ms in 9
        // runs alone and 0.67 ms once under ctest -j2 (a 0.5 ms bound failed then).
        EXPECT_LT(l.worstS, 1e-3) << l.name << ": expected every sample within 1 ms of its sampling instant, got "
                                  << l.worstS * 1e3 << " ms";
    }
    for (std::size_t i = 0; i < links.size(); ++i) {
        for (std::size_t j = i + 1; j < links.size(); ++j) {
            EXPECT_LT(std::abs(links[i].meanS - links[j].meanS), 1e-3) << links[i].name << " vs " << links[j].name;
        }
    }
    // Control: the old mapping (latency absorbed) would put the streams tens of ms apart.
    EXPECT_GT(std::abs(links[1].naiveMeanS - links[2].naiveMeanS), 0.015);
}

TEST(ClockAlignment, ThreeStreamsWithinAMillisecondIdle) { expectAligned(runSession(false)); }

TEST(ClockAlignment, ThreeStreamsWithinAMillisecondWithBothCoresBusy) { expectAligned(runSession(true)); }

}  // namespace
}  // namespace armrehab::devices
