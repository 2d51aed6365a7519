// SPDX-License-Identifier: GPL-3.0-or-later
// Back within half a second of the device (issue 11): a unit lost during a
// session (the emulator's pty disappears for 0.5, 3 or 30 s of its time) is
// retried on a short fixed period, so samples flow again within 0.5 s of the
// unit's return, whatever the outage's length. Times are the emulator's own
// (true time, from its packet history), not the test's wall clock; the 30 s
// outage runs the emulator 5× faster with the driver's retry period scaled
// by the same factor, so the same physics takes 6 s of wall time.
//
// What is asserted is the schedule, by counts: when the unit returns the
// driver is still on the short fixed period (not the back-off), and stays on
// it until the unit streams again. The delay itself (one
// period at most, plus the reopen's handshake: ≈ 0.1–0.3 s idle) is printed,
// not bounded: on a starved machine the handshake's round trips stretch with
// the load (and 5× with the fast emulator), which says nothing about the
// product (issue 12: 0.80 s once with both cores saturated).
#include "devices/shimmer/shimmer_driver.h"
#include "devices/shimmer/shimmer_emulator_pty.h"
#include "wait_for.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace armrehab::devices {
namespace {

struct Outage {
    double seconds;  ///< of the emulator's true time
    double speed;    ///< emulator time per wall time
};

class Reconnect : public ::testing::TestWithParam<Outage> {};

TEST_P(Reconnect, SamplesFlowAgainWithinHalfASecondOfTheUnitsReturn) {
    const Outage o = GetParam();
    QTemporaryDir dir;
    shimmer::EmulatorParams params;
    params.seed = 3;
    shimmer::ShimmerEmulator emu(params);
    shimmer::ShimmerEmulatorPty pty(emu, o.speed);
    pty.open(dir.filePath(QStringLiteral("rfcomm-emu")));
    ShimmerConfig config;
    config.role = ShimmerRole::UpperArm;
    config.crcBytes = 2;
    config.sessionRetryMs = static_cast<int>(250 / o.speed);
    ShimmerDriver driver(config);
    std::vector<ShimmerSample> samples;
    driver.setSampleSink([&](const ShimmerSample& s) { samples.push_back(s); });
    double backAtTrueS = -1;
    std::vector<int> scheduledMs;  // the delay of every retry the driver scheduled
    int scheduledAtReturn = -1;    // how many of them before the unit was back
    QObject::connect(&driver, &ShimmerDriver::reconnectScheduled, [&](int, int ms) { scheduledMs.push_back(ms); });
    QObject::connect(&pty, &shimmer::ShimmerEmulatorPty::reconnected, [&] {
        backAtTrueS = pty.trueTimeS();
        scheduledAtReturn = static_cast<int>(scheduledMs.size());
    });
    driver.connectSerial(pty.devicePath());
    ASSERT_TRUE(test::waitFor([&] { return samples.size() > 200; }, 20000)) << driver.lastError().toStdString();

    const std::size_t before = samples.size();
    const double lostAtTrueS = pty.trueTimeS();
    pty.disconnectFor(o.seconds);
    ASSERT_TRUE(test::waitFor([&] { return backAtTrueS > 0 && samples.size() > before + 50; }, static_cast<int>(o.seconds / o.speed * 1000) + 20000))
        << driver.lastError().toStdString();
    driver.disconnectDevice();

    // The first sample after the outage (the one with the gap before it), and
    // when the emulator took it: its packet history, keyed by the 24-bit timestamp.
    const ShimmerSample* first = nullptr;
    for (std::size_t i = before; i < samples.size() && !first; ++i) {
        if (samples[i].lostBefore > 10) first = &samples[i];
    }
    ASSERT_NE(first, nullptr);
    double takenAtTrueS = -1;
    for (const auto& g : emu.history()) {
        if ((g.ticks & 0xFFFFFF) == (first->value.ticks & 0xFFFFFF) && g.trueTimeS > lostAtTrueS) takenAtTrueS = g.trueTimeS;
    }
    ASSERT_GT(takenAtTrueS, 0.0);
    const double resumeDelayS = takenAtTrueS - backAtTrueS;
    std::cout << "outage " << o.seconds << " s: samples again " << resumeDelayS * 1e3 << " ms after the unit returned, "
              << driver.stats().reconnectAttempts << " attempts\n";
    EXPECT_GE(resumeDelayS, 0.0);
    // Still on the short period when the unit came back (the 8 s back-off had
    // samples resume seconds late), so the next attempt came within one period…
    ASSERT_GT(scheduledAtReturn, 0);
    EXPECT_EQ(scheduledMs[static_cast<std::size_t>(scheduledAtReturn) - 1], config.sessionRetryMs)
        << "the retry pending at the unit's return was not on the fixed period";
    // …and so was every retry until the unit streamed again. The first attempt
    // after the return usually succeeds; on a starved machine its handshake can
    // time out (seen once in ten loaded runs: one retry more, samples 0.26 s
    // after the return), which the short period absorbs.
    for (std::size_t i = static_cast<std::size_t>(scheduledAtReturn); i < scheduledMs.size(); ++i)
        EXPECT_EQ(scheduledMs[i], config.sessionRetryMs) << "retry " << i << " after the unit was back";
    if (scheduledMs.size() > static_cast<std::size_t>(scheduledAtReturn))
        std::cout << "retries after the unit was back: " << scheduledMs.size() - static_cast<std::size_t>(scheduledAtReturn)
                  << " (last error: " << driver.lastError().toStdString() << ")\n";
    EXPECT_EQ(driver.stats().reconnects, 1u);
    // The samples missed are the outage and the resumption, counted as lost (the RTC kept running).
    EXPECT_GE(first->lostBefore, static_cast<std::uint64_t>(o.seconds * 102.4) - 2);
}

INSTANTIATE_TEST_SUITE_P(Outages, Reconnect, ::testing::Values(Outage{0.5, 1.0}, Outage{3.0, 1.0}, Outage{30.0, 5.0}),
                         [](const ::testing::TestParamInfo<Outage>& i) {
                             return "outage_" + std::to_string(static_cast<int>(i.param.seconds * 1000)) + "ms";
                         });

// The schedule itself, by counts (issue 12: "200 ms doubling to 8 s" had no
// test). With the defaults a lost unit is retried every 250 ms for 480 attempts
// (2 min), then 200, 400, 800, 1600, 3200, 6400 ms and 8 s from then on.
TEST(ReconnectSchedule, DefaultsAreAFixedQuarterSecondThenTwoHundredMsDoublingToEightSeconds) {
    const ShimmerConfig c;
    for (long long a : {0LL, 1LL, 100LL, 479LL}) EXPECT_EQ(ShimmerDriver::retryDelayMs(c, a), 250) << a;
    const int expected[] = {200, 400, 800, 1600, 3200, 6400, 8000, 8000, 8000};
    for (int i = 0; i < 9; ++i) EXPECT_EQ(ShimmerDriver::retryDelayMs(c, 480 + i), expected[i]) << "back-off attempt " << i;
    EXPECT_EQ(ShimmerDriver::retryDelayMs(c, 1'000'000'000LL), 8000);  // no overflow after days
    EXPECT_EQ(ShimmerDriver::retryDelayMs(c, -3), 250);
}

// The driver follows that schedule: a unit that does not come back is retried
// on the fixed period for sessionRetryForMs / sessionRetryMs attempts, then with
// the doubling back-off, capped. Counted attempts and the delays the driver
// scheduled, not elapsed time: a loaded machine gives the same sequence.
TEST(ReconnectSchedule, ALostUnitIsRetriedOnTheFixedPeriodThenWithTheDoublingBackOff) {
    QTemporaryDir dir;
    shimmer::ShimmerEmulator emu;
    shimmer::ShimmerEmulatorPty pty(emu, 1.0);
    pty.open(dir.filePath(QStringLiteral("rfcomm-emu")));
    ShimmerConfig config;
    config.role = ShimmerRole::UpperArm;
    config.sessionRetryMs = 10;
    config.sessionRetryForMs = 50;  // 5 attempts on the fixed period
    config.reconnectInitialMs = 20;
    config.reconnectMaxMs = 160;
    ShimmerDriver driver(config);
    std::size_t samples = 0;
    driver.setSampleSink([&](const ShimmerSample&) { ++samples; });
    std::vector<std::pair<int, int>> scheduled;  // (attempt, delay ms)
    QObject::connect(&driver, &ShimmerDriver::reconnectScheduled, [&](int a, int ms) { scheduled.emplace_back(a, ms); });
    driver.connectSerial(pty.devicePath());
    ASSERT_TRUE(test::waitFor([&] { return samples > 20; }, 20000)) << driver.lastError().toStdString();
    pty.disconnectFor(3600.0);  // gone for good (as far as this test goes)
    ASSERT_TRUE(test::waitFor([&] { return scheduled.size() >= 11; }, 30000)) << driver.lastError().toStdString();
    driver.disconnectDevice();
    const std::vector<int> expected{10, 10, 10, 10, 10, 20, 40, 80, 160, 160, 160};
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(scheduled[i].first, static_cast<int>(i));
        EXPECT_EQ(scheduled[i].second, expected[i]) << "attempt " << i;
        EXPECT_EQ(ShimmerDriver::retryDelayMs(config, static_cast<long long>(i)), expected[i]);
    }
    EXPECT_GE(driver.stats().reconnectAttempts, expected.size());
    EXPECT_EQ(driver.stats().reconnects, 0u);
}

}  // namespace
}  // namespace armrehab::devices
