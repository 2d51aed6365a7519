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
        if (aligner.hasDriftFit() && t > 10.0) {
            r.maxErrAfterFitS = std::max(r.maxErrAfterFitS, std::abs(aligner.toSession(d) - (t + dMin)));
        }
    }
    r.driftPpm = aligner.driftPpm();
    return r;
}

TEST(ClockAligner, CorrectsPlusAndMinus100PpmSkew) {
    for (double skew : {100.0, -100.0, 0.0}) {
        for (std::uint64_t seed : {1u, 2u, 3u}) {
            const Result r = run(skew, 102.4, 120.0, seed);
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
    double worst = 0;
    for (int k = 0; k < 60 * 100; ++k) {
        const double t = k / 100.0;
        const double ds = (1 + 100e-6) * t + 50.0, dr = (1 - 100e-6) * t + 900.0;
        sensor.observe(ds, t + 0.010 + jitter(rng));
        robotClock.observe(dr, t + 0.010 + jitter(rng));
        if (t > 10.0) worst = std::max(worst, std::abs(sensor.toSession(ds) - robotClock.toSession(dr)));
    }
    EXPECT_LT(worst, 0.5e-3);
    // Without correction (offset fixed at the start) they would be 12 ms apart at the end.
    EXPECT_GT(std::abs((1 + 100e-6) * 60.0 - (1 - 100e-6) * 60.0), 0.011);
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

}  // namespace
}  // namespace armrehab::devices
