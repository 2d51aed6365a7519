// SPDX-License-Identifier: GPL-3.0-or-later
// ClockAligner with emulated skew of ±100 ppm and realistic one-way delays.
//
// Model: a packet sampled at true time t carries device time d = (1 + s)·t + d0
// and arrives at a = t + δmin + j with j ≥ 0 random (exponential, mean 4 ms,
// plus 2 % late bursts of 30–80 ms as after a Bluetooth retransmission). The
// aligner should return t + δmin (δmin, the constant link latency, is not
// observable one-way). Residual bound: the minimum of n ≈ 100 exponential
// delays per 1 s window has mean 4 ms / 100 = 40 µs; the least-squares line
// over ≥ 4 windows averages that down, so after the first fit the mapping is
// within 0.25 ms of truth, and the drift within 5 ppm after 30 s.
#include "devices/clock/clock_aligner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace armrehab::devices {
namespace {

struct Result {
    double maxErrAfterFitS = 0;
    std::size_t checked = 0;  // samples compared with truth (after the first fit)
    double driftPpm = 0;
};

Result run(double skewPpm, double rateHz, double durationS, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::exponential_distribution<double> jitter(1.0 / 0.004);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    const double s = skewPpm * 1e-6, d0 = 1234.5, dMin = 0.012;
    ClockAligner aligner;
    Result r;
    for (int k = 0; k < static_cast<int>(durationS * rateHz); ++k) {
        const double t = k / rateHz;
        const double d = (1 + s) * t + d0;
        double delay = dMin + jitter(rng);
        if (u01(rng) < 0.02) delay += 0.03 + 0.05 * u01(rng);
        aligner.observe(d, t + delay);
        if (t > 10.0) {
            // From 10 s on the fit must exist (minFitSpanS = 4 s): a sample without one fails.
            if (!aligner.hasDriftFit()) r.maxErrAfterFitS = 1e9;
            r.maxErrAfterFitS = std::max(r.maxErrAfterFitS, std::abs(aligner.toSession(d) - (t + dMin)));
            ++r.checked;
        }
    }
    r.driftPpm = aligner.driftPpm();
    return r;
}

TEST(ClockAligner, CorrectsPlusAndMinus100PpmSkew) {
    for (double skew : {100.0, -100.0, 0.0}) {
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            const Result r = run(skew, 102.4, 120.0, seed);
            EXPECT_EQ(r.checked, static_cast<std::size_t>(std::ceil(120.0 * 102.4)) - static_cast<std::size_t>(10.0 * 102.4) - 1)
                << "every sample after 10 s is compared";
            EXPECT_LT(r.maxErrAfterFitS, 0.25e-3) << "skew " << skew << " seed " << seed;
            EXPECT_NEAR(r.driftPpm, skew, 5.0) << "skew " << skew << " seed " << seed;
        }
    }
}

TEST(ClockAligner, SensorAndRobotStayAlignedWithOppositeSkews) {
    // A sensor at +100 ppm and the robot at −100 ppm drift apart by 12 ms in a minute;
    // mapped onto the session clock the same true instant agrees to < 0.5 ms.
    ClockAligner sensor, robotClock;
    std::mt19937_64 rng(9);
    std::exponential_distribution<double> jitter(1.0 / 0.004);
    double worst = 0, worstFixed = 0;
    double fixedSensor = 0, fixedRobot = 0;  // control: each offset frozen after the first second
    for (int k = 0; k < 60 * 100; ++k) {
        const double t = k / 100.0;
        const double ds = (1 + 100e-6) * t + 50.0, dr = (1 - 100e-6) * t + 900.0;
        sensor.observe(ds, t + 0.010 + jitter(rng));
        robotClock.observe(dr, t + 0.010 + jitter(rng));
        if (k == 100) fixedSensor = sensor.toSession(ds) - ds, fixedRobot = robotClock.toSession(dr) - dr;
        if (t > 10.0) {
            worst = std::max(worst, std::abs(sensor.toSession(ds) - robotClock.toSession(dr)));
            worstFixed = std::max(worstFixed, std::abs((ds + fixedSensor) - (dr + fixedRobot)));
        }
    }
    EXPECT_LT(worst, 0.5e-3);
    // The same streams mapped without drift correction end up 11.8 ms apart (200 ppm
    // × 59 s): the scenario does exercise the drift.
    EXPECT_GT(worstFixed, 0.011);
}

TEST(ClockAligner, BeforeAnyFitUsesTheLowestOffsetSeen) {
    ClockAligner a;
    EXPECT_DOUBLE_EQ(a.toSession(5.0), 5.0);
    a.observe(10.0, 3.020);
    a.observe(10.01, 3.035);  // 5 ms later than the first packet would predict
    EXPECT_NEAR(a.toSession(10.01), 3.030, 1e-12);  // offset −6.98 from the first packet
    EXPECT_FALSE(a.hasDriftFit());
    EXPECT_EQ(a.driftPpm(), 0.0);
}

// Round trips (issue 11): packets of a link with least latency 20 ms each way
// (+ exponential jitter), and pings whose receive time the device knows. The
// mapping without them is 20 ms late (the least down-link latency absorbed);
// with them it is the sampling instant, within the excess of the least ping.
TEST(ClockAligner, RoundTripsRemoveTheLeastLatencyOfTheLink) {
    std::mt19937_64 rng(4);
    std::exponential_distribution<double> jitter(1.0 / 0.005);
    const double skew = 50e-6, d0 = 77.0, upMin = 0.020, downMin = 0.020;
    ClockAligner withTrips, without;
    double worst = 0, worstWithout = 0;
    std::size_t checked = 0;
    for (int k = 0; k < 60 * 100; ++k) {
        const double t = k / 100.0;
        const double d = (1 + skew) * t + d0;
        const double a = t + downMin + jitter(rng);
        withTrips.observe(d, a);
        without.observe(d, a);
        if (k % 10 == 3) {  // a ping every 100 ms: sent at s, received at s + up on the device
            const double s = t + 0.001;
            const double r = s + upMin + jitter(rng);
            withTrips.observeRoundTrip(s, (1 + skew) * r + d0);
        }
        if (t > 10.0) {
            worst = std::max(worst, std::abs(withTrips.toSession(d) - t));
            worstWithout = std::max(worstWithout, std::abs(without.toSession(d) - t));
            ++checked;
        }
    }
    EXPECT_EQ(checked, 5000u - 1u);
    // Least of ~600 exponential excesses (mean 5 ms): ≈ 8 µs on each side.
    EXPECT_LT(worst, 0.3e-3) << "with round trips";
    EXPECT_NEAR(withTrips.oneWayLatencyS(), downMin, 0.3e-3);
    EXPECT_NEAR(withTrips.leastRoundTripS(), upMin + downMin, 0.6e-3);
    EXPECT_GT(worstWithout, 0.0195) << "control: without round trips the least latency stays in";
    EXPECT_EQ(withTrips.roundTrips(), 600u);
    EXPECT_EQ(without.oneWayLatencyS(), 0.0);
}

// A host preempted between writing a request and stamping it (the woken reader
// takes the core: the usual case on a busy machine) stamps it late; on a
// loopback link of 0.1 ms each way a stamp 5 ms late makes a "round trip" of
// −4.8 ms, which the least-round-trip filter would take and add instead of
// remove (issue 11: the upper arm 3.6 ms late). Such impossible trips are ignored.
TEST(ClockAligner, ARequestStampedAfterItLeftDoesNotMoveTheMapping) {
    std::mt19937_64 rng(11);
    std::exponential_distribution<double> jitter(1.0 / 0.002);
    std::uniform_real_distribution<double> late(0.001, 0.010);
    const double d0 = 40.0, upMin = 0.0001, downMin = 0.0001;
    ClockAligner a;
    double worst = 0;
    int stampedLate = 0;
    for (int k = 0; k < 30 * 100; ++k) {
        const double t = k / 100.0;
        a.observe(t + d0, t + downMin + jitter(rng));
        if (k % 2 == 1) {  // a ping every 20 ms, 1 in 25 stamped after a preemption
            const double s = t + 0.001;
            const double r = s + upMin + jitter(rng);
            const bool wrong = k % 50 == 1;
            stampedLate += wrong ? 1 : 0;
            a.observeRoundTrip(wrong ? s + late(rng) : s, r + d0);
        }
        if (t > 5.0) worst = std::max(worst, std::abs(a.toSession(t + d0) - t));
    }
    EXPECT_EQ(stampedLate, 60);
    EXPECT_LT(worst, 0.2e-3);
    EXPECT_GE(a.leastRoundTripS(), 0.0);
    EXPECT_NEAR(a.oneWayLatencyS(), downMin, 0.1e-3);
}

TEST(ClockAligner, AnAsymmetryOfTheLeastLatenciesMovesTheMappingByHalfOfIt) {
    // Up 10 ms, down 30 ms, no jitter: round trips see 40 ms and assume 20 each way,
    // so the mapping is 10 ms late (half of 30 − 10), the documented limit.
    ClockAligner a;
    for (int k = 0; k < 2000; ++k) {
        const double t = k / 100.0;
        a.observe(t + 5.0, t + 0.030);
        if (k % 10 == 0) a.observeRoundTrip(t, t + 0.010 + 5.0);
    }
    EXPECT_NEAR(a.toSession(15.0) - 10.0, 0.010, 1e-9);
    EXPECT_NEAR(a.leastRoundTripS(), 0.040, 1e-9);
}

TEST(ClockAligner, ABareRoundTripTimeBoundsTheLatencyToo) {
    ClockAligner a;
    a.observe(100.0, 2.030);           // one packet: 30 ms least latency absorbed
    EXPECT_NEAR(a.toSession(100.0), 2.030, 1e-12);
    a.observeRoundTripTime(0.080);     // a slow trip: at most 40 ms each way
    EXPECT_NEAR(a.toSession(100.0), 1.990, 1e-12);
    a.observeRoundTripTime(0.060);     // a faster one replaces it
    EXPECT_NEAR(a.toSession(100.0), 2.000, 1e-12);
    a.observeRoundTripTime(0.070);     // a slower one does not
    EXPECT_NEAR(a.oneWayLatencyS(), 0.030, 1e-12);
    a.observeRoundTripTime(-1.0);      // nonsense is ignored
    EXPECT_EQ(a.roundTrips(), 3u);
}

}  // namespace
}  // namespace armrehab::devices
