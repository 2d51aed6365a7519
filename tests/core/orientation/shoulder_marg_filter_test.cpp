// SPDX-License-Identifier: GPL-3.0-or-later
// The default shoulder MARG filter: synthetic truth (rotation rates, bias at
// rest, magnetic disturbance, initialisation) and the BROAD accuracy target of
// issue 3, item 3.

#include "core/orientation/madgwick_filter.h"
#include "core/orientation/shoulder_marg_filter.h"
#include "tests/core/orientation/broad_data.h"
#include "tests/core/orientation/synthetic_marg.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <vector>
#include <stdexcept>

namespace armrehab::core {
namespace {

using test::angleBetweenRad;
using test::headingErrorRad;
using test::makeSynthetic;
using test::SyntheticMarg;
using test::SyntheticOptions;

constexpr double kDeg = std::numbers::pi / 180.0;

const Eigen::Quaterniond kStart(Eigen::AngleAxisd(2.0, Eigen::Vector3d(0.2, 0.9, -0.4).normalized()));

/// Realistic MEMS noise (per sample at 100 Hz): BROAD's sensor is of this order.
void addTypicalNoise(SyntheticOptions& o) {
    o.gyrNoiseRadPerS = 0.004;
    o.accNoiseMPerS2 = 0.03;
    o.magNoiseUT = 0.4;
}

/// Runs the filter over a recording, calling `each(k, filter)` after each update.
template <typename Each>
void run(ShoulderMargFilter& f, const SyntheticMarg& rec, Each each) {
    for (std::size_t k = 0; k < rec.q_ENU_s.size(); ++k) {
        f.update(rec.gyrRadPerS[k], rec.accMPerS2[k], rec.magUT[k], rec.dtS);
        each(k, f);
    }
}

TEST(ShoulderMargFilter, is_aligned_from_the_first_sample_in_any_orientation) {
    for (const auto& axis : {Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(0.3, -0.7, 0.2), Eigen::Vector3d(0, 0, 1)}) {
        for (const double angle : {0.0, 1.0, 3.1}) {
            SyntheticOptions o;
            o.q0_ENU_s = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
            o.durationS = 0.0;
            const auto rec = makeSynthetic(o);
            ShoulderMargFilter f;
            f.update(rec.gyrRadPerS[0], rec.accMPerS2[0], rec.magUT[0], o.dtS);
            EXPECT_LT(angleBetweenRad(f.quaternion(), o.q0_ENU_s), 1e-6) << "angle " << angle;
        }
    }
}

TEST(ShoulderMargFilter, initialisation_averages_a_window_instead_of_trusting_one_sample) {
    // The first 0.2 s are corrupted (a knock sideways, a nearby magnet); a filter
    // aligned on the first sample alone starts about 10° off.
    SyntheticOptions o;
    o.q0_ENU_s = kStart;
    o.durationS = 20.0;
    addTypicalNoise(o);
    auto rec = makeSynthetic(o);
    for (std::size_t k = 0; k < 20; ++k) {
        rec.accMPerS2[k] += Eigen::Vector3d(3.0, 0.0, 0.0);
        rec.magUT[k] += Eigen::Vector3d(0.0, 15.0, 0.0);
    }
    const auto single = alignFromAccMag_NWU(rec.accMPerS2[0], rec.magUT[0]);
    ASSERT_TRUE(single.has_value());
    EXPECT_GT(angleBetweenRad(q_ENU_NWU() * *single, rec.q_ENU_s[0]), 5.0 * kDeg);
    ShoulderMargFilter f;
    double at3s = 0.0;
    run(f, rec, [&](std::size_t k, const ShoulderMargFilter& filt) {
        if (k == 300) at3s = angleBetweenRad(filt.quaternion(), rec.q_ENU_s[k]);
    });
    // 20 bad samples in a 3 s (acc) / 9 s (mag) running mean: about 1–2° at 3 s,
    // decaying with the filters' time constants afterwards.
    EXPECT_LT(at3s, 3.0 * kDeg);
    EXPECT_LT(angleBetweenRad(f.quaternion(), rec.q_ENU_s.back()), 0.5 * kDeg);
}

TEST(ShoulderMargFilter, tracks_known_rotation_rates) {
    SyntheticOptions o;
    o.q0_ENU_s = kStart;
    o.durationS = 60.0;
    o.rateRadPerS = [](double t) {
        return Eigen::Vector3d(2.0 * std::sin(0.9 * t), 1.2 * std::cos(0.5 * t), 0.8 * std::sin(0.25 * t + 1.0));
    };
    const auto rec = makeSynthetic(o);
    ShoulderMargFilter f;
    double worst = 0.0;
    run(f, rec, [&](std::size_t k, const ShoulderMargFilter& filt) {
        worst = std::max(worst, angleBetweenRad(filt.quaternion(), rec.q_ENU_s[k]));
    });
    // Exact strapdown integration of exact rates: only rounding remains.
    EXPECT_LT(worst, 1e-6);

    addTypicalNoise(o);
    const auto noisy = makeSynthetic(o);
    ShoulderMargFilter g;
    double sum2 = 0.0;
    run(g, noisy, [&](std::size_t k, const ShoulderMargFilter& filt) {
        const double e = angleBetweenRad(filt.quaternion(), noisy.q_ENU_s[k]);
        sum2 += e * e;
    });
    EXPECT_LT(std::sqrt(sum2 / static_cast<double>(noisy.q_ENU_s.size())), 0.5 * kDeg);
}

TEST(ShoulderMargFilter, works_at_51_2_hz_with_jittered_time_stamps) {
    // A Shimmer3 at 51.2 Hz over Bluetooth: time stamps jitter by ±15 %, with a
    // 0.2 s gap. Truth is generated on the jittered clock.
    const double dtNominalS = 1.0 / 51.2;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> jitter(0.85, 1.15);
    std::vector<double> dts;
    double t = 0.0;
    while (t < 60.0) {
        const double dt = (dts.size() == 1000) ? 0.2 : dtNominalS * jitter(rng);
        dts.push_back(dt);
        t += dt;
    }
    const auto rate = [](double tt) {
        return Eigen::Vector3d(1.0 * std::sin(0.9 * tt), 0.6 * std::cos(0.5 * tt), 0.4 * std::sin(0.25 * tt + 1.0));
    };
    const Eigen::Vector3d up(0.0, 0.0, test::kGravityMPerS2);
    Eigen::Quaterniond q = kStart;
    ShoulderMargFilter f;
    double sum2 = 0.0;
    t = 0.0;
    std::normal_distribution<double> normal(0.0, 1.0);
    const auto noise = [&](double sigma) { return Eigen::Vector3d(sigma * normal(rng), sigma * normal(rng), sigma * normal(rng)); };
    for (std::size_t k = 0; k < dts.size(); ++k) {
        const double dt = dts[k];
        const Eigen::Vector3d w = rate(t + 0.5 * dt);  // held over the step: exact rotation
        q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * dt, w.normalized()))).normalized();
        t += dt;
        f.update(w + noise(0.004), q.conjugate() * up + noise(0.03), q.conjugate() * test::earthFieldEnuUT() + noise(0.4), dt);
        const double e = angleBetweenRad(f.quaternion(), q);
        sum2 += e * e;
    }
    EXPECT_LT(std::sqrt(sum2 / static_cast<double>(dts.size())), 0.5 * kDeg);
}

TEST(ShoulderMargFilter, learns_a_constant_gyroscope_bias_at_rest) {
    SyntheticOptions o;
    o.q0_ENU_s = kStart;
    o.durationS = 10.0;
    o.gyrBiasRadPerS = Eigen::Vector3d(0.6, -0.4, 0.9) * kDeg;
    addTypicalNoise(o);
    const auto rec = makeSynthetic(o);
    ShoulderMargFilter f;
    bool sawRestFlag = false;
    run(f, rec, [&](std::size_t, const ShoulderMargFilter& filt) {
        sawRestFlag = sawRestFlag || (filt.diagnostics().flags & kMargRest) != 0;
    });
    EXPECT_TRUE(sawRestFlag);
    EXPECT_TRUE(f.restDetected());
    // X = 0.03 °/s: the noise of a 1 s mean of 100 samples is 0.013 °/s per axis.
    EXPECT_LT((f.biasRadPerS() - o.gyrBiasRadPerS).norm(), 0.03 * kDeg);
}

TEST(ShoulderMargFilter, does_not_call_a_slow_steady_turn_rest) {
    SyntheticOptions o;
    o.durationS = 10.0;
    o.rateRadPerS = [](double) { return Eigen::Vector3d(0.0, 0.0, 5.0 * kDeg); };
    addTypicalNoise(o);
    const auto rec = makeSynthetic(o);
    ShoulderMargFilter f;
    run(f, rec, [](std::size_t, const ShoulderMargFilter&) {});
    EXPECT_FALSE(f.restDetected());
    EXPECT_LT(f.biasRadPerS().norm(), 0.2 * kDeg);
}

/// Rest, then slow arm-like motion about all axes; a 29 µT room-fixed field (a magnet
/// nearby) during [30 s, 30 s + disturbanceS), shorter than magNewFieldS by default.
SyntheticOptions disturbedScenario(double disturbanceS = 15.0) {
    SyntheticOptions o;
    o.q0_ENU_s = kStart;
    o.durationS = 100.0;
    o.gyrBiasRadPerS = Eigen::Vector3d(0.3, -0.5, 0.7) * kDeg;
    o.rateRadPerS = [](double t) {
        if (t < 10.0) return Eigen::Vector3d::Zero().eval();
        return Eigen::Vector3d(0.6 * std::sin(0.8 * t), 0.4 * std::cos(0.6 * t), 0.5 * std::sin(0.3 * t)).eval();
    };
    o.magDisturbanceEnuUT = [disturbanceS](double t) {
        return (t >= 30.0 && t < 30.0 + disturbanceS) ? Eigen::Vector3d(25.0, 0.0, -15.0) : Eigen::Vector3d::Zero();
    };
    addTypicalNoise(o);
    return o;
}

TEST(ShoulderMargFilter, a_magnetic_disturbance_does_not_rotate_the_heading) {
    const auto rec = makeSynthetic(disturbedScenario());
    ShoulderMargFilter f;
    double worstHeading = 0.0;
    bool rejected = false;
    run(f, rec, [&](std::size_t k, const ShoulderMargFilter& filt) {
        // From 20 s on: the initial averaging window is over (the first heading carries
        // the first sample's noise, about 1–2°).
        if (static_cast<double>(k) * rec.dtS >= 20.0) {
            worstHeading = std::max(worstHeading, headingErrorRad(filt.quaternion(), rec.q_ENU_s[k]));
        }
        rejected = rejected || (filt.diagnostics().flags & kMargMagRejected) != 0;
    });
    EXPECT_TRUE(rejected);
    // Y = 1.5°: 15 s of gyro-only heading with the bias known from the rest phase.
    EXPECT_LT(worstHeading, 1.5 * kDeg);
    EXPECT_LT(headingErrorRad(f.quaternion(), rec.q_ENU_s.back()), 0.5 * kDeg);
}

TEST(ShoulderMargFilter, without_rejection_the_same_disturbance_would_rotate_the_heading) {
    // The control for the test above: the disturbance is large enough to matter.
    const auto rec = makeSynthetic(disturbedScenario());
    ShoulderMargFilter::Params p;
    p.magDisturbanceRejection = false;
    ShoulderMargFilter f(p);
    double worstHeading = 0.0;
    run(f, rec, [&](std::size_t k, const ShoulderMargFilter& filt) {
        worstHeading = std::max(worstHeading, headingErrorRad(filt.quaternion(), rec.q_ENU_s[k]));
    });
    EXPECT_GT(worstHeading, 10.0 * kDeg);
}

TEST(ShoulderMargFilter, a_long_disturbance_becomes_the_reference_and_the_old_field_is_restored_at_once) {
    const auto rec = makeSynthetic(disturbedScenario(40.0));
    ShoulderMargFilter f;
    int newReferences = 0;
    double lastRejectedS = 0.0;
    run(f, rec, [&](std::size_t k, const ShoulderMargFilter& filt) {
        if ((filt.diagnostics().flags & kMargMagNewReference) != 0) ++newReferences;
        if ((filt.diagnostics().flags & kMargMagRejected) != 0) lastRejectedS = static_cast<double>(k) * rec.dtS;
    });
    EXPECT_EQ(newReferences, 2);  // the magnet's field accepted, then the Earth's restored
    EXPECT_LT(lastRejectedS, 70.0 + 0.5);  // no rejection once the magnet is gone (at 70 s)
    EXPECT_LT(headingErrorRad(f.quaternion(), rec.q_ENU_s.back()), 2.0 * kDeg);
}

TEST(ShoulderMargFilter, the_heading_does_not_drift_with_a_vertical_gyroscope_bias) {
    // 10 s of rest (the dock phase), then 5 min of motion with a 1.5 °/s bias about
    // the sensor's z axis (7.5° per 5 min if it were not corrected).
    SyntheticOptions o;
    o.q0_ENU_s = kStart;
    o.durationS = 310.0;
    o.gyrBiasRadPerS = Eigen::Vector3d(0.2, -0.1, 1.5) * kDeg;
    o.rateRadPerS = [](double t) {
        if (t < 10.0) return Eigen::Vector3d::Zero().eval();
        return Eigen::Vector3d(0.5 * std::sin(0.7 * t), 0.3 * std::cos(0.45 * t), 0.6 * std::sin(0.2 * t)).eval();
    };
    addTypicalNoise(o);
    const auto rec = makeSynthetic(o);
    ShoulderMargFilter f;
    double worst = 0.0;
    run(f, rec, [&](std::size_t k, const ShoulderMargFilter& filt) {
        worst = std::max(worst, headingErrorRad(filt.quaternion(), rec.q_ENU_s[k]));
    });
    EXPECT_LT(worst, 2.0 * kDeg);  // includes the noisy first seconds
    EXPECT_LT(headingErrorRad(f.quaternion(), rec.q_ENU_s.back()), 1.0 * kDeg);
}

TEST(ShoulderMargFilter, without_rest_the_heading_error_stays_bounded_and_the_bias_is_learned_in_motion) {
    SyntheticOptions o;
    o.q0_ENU_s = kStart;
    o.durationS = 300.0;
    o.gyrBiasRadPerS = Eigen::Vector3d(0.0, 0.0, 1.5) * kDeg;
    o.rateRadPerS = [](double t) {
        return Eigen::Vector3d(0.5 * std::sin(0.7 * t), 0.3 * std::cos(0.45 * t), 0.6 * std::sin(0.2 * t));
    };
    addTypicalNoise(o);
    const auto rec = makeSynthetic(o);
    ShoulderMargFilter f;
    double worstEarly = 0.0;
    double worstLate = 0.0;
    run(f, rec, [&](std::size_t k, const ShoulderMargFilter& filt) {
        const double t = static_cast<double>(k) * o.dtS;
        const double e = headingErrorRad(filt.quaternion(), rec.q_ENU_s[k]);
        if (t > 10.0 && t < 100.0) worstEarly = std::max(worstEarly, e);
        if (t > 200.0) worstLate = std::max(worstLate, e);
    });
    // A proportional heading loop lags by bias · tauMag (13.5° here) at most; the
    // bias learned in motion must shrink that, and the error must not grow.
    const double lagRad = o.gyrBiasRadPerS.z() * f.params().tauMagS;
    EXPECT_LT(worstLate, 0.5 * lagRad);
    EXPECT_LT(worstLate, worstEarly);
    EXPECT_NEAR(f.biasRadPerS().z(), o.gyrBiasRadPerS.z(), 0.5 * kDeg);
}

TEST(ShoulderMargFilter, accepts_a_new_field_that_stays_put_while_the_sensor_turns) {
    SyntheticOptions o;
    o.durationS = 80.0;
    o.rateRadPerS = [](double t) {
        return Eigen::Vector3d(0.3 * std::sin(0.5 * t), 0.3 * std::cos(0.4 * t), 0.8);
    };
    // From 10 s on the room's field is permanently different (a new place).
    o.magDisturbanceEnuUT = [](double t) { return t >= 10.0 ? Eigen::Vector3d(0.0, 10.0, 20.0) : Eigen::Vector3d::Zero(); };
    const auto rec = makeSynthetic(o);
    ShoulderMargFilter f;
    double acceptedAtS = -1.0;
    run(f, rec, [&](std::size_t k, const ShoulderMargFilter& filt) {
        if (acceptedAtS < 0.0 && (filt.diagnostics().flags & kMargMagNewReference) != 0) {
            acceptedAtS = static_cast<double>(k) * o.dtS;
        }
    });
    EXPECT_GT(acceptedAtS, 10.0 + f.params().magNewFieldS - 0.5);
    EXPECT_LT(acceptedAtS, 10.0 + f.params().magNewFieldS + 5.0);
    EXPECT_FALSE(f.magDisturbed());
}

TEST(ShoulderMargFilter, reports_and_survives_bad_samples) {
    ShoulderMargFilter f;
    const Eigen::Vector3d acc(0.0, 0.0, 9.81);
    const Eigen::Vector3d mag(0.0, 20.0, -40.0);
    f.update(Eigen::Vector3d::Zero(), acc, mag, 0.01);
    const Eigen::Quaterniond before = f.quaternion();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(f.update(Eigen::Vector3d(nan, 0.0, 0.0), acc, mag, 0.01), kMargInvalidGyr);
    EXPECT_EQ(f.update(Eigen::Vector3d::Zero(), acc, mag, -0.01), kMargInvalidDt);
    EXPECT_LT(angleBetweenRad(f.quaternion(), before), 1e-15);
    EXPECT_NE(f.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(nan, 0.0, 0.0), mag, 0.01) & kMargAccUnused, 0U);
    EXPECT_NE(f.update(Eigen::Vector3d::Zero(), acc, Eigen::Vector3d::Zero(), 0.01) & kMargMagUnused, 0U);
    EXPECT_TRUE(f.quaternion().coeffs().allFinite());
}

TEST(ShoulderMargFilter, rejects_invalid_parameters) {
    ShoulderMargFilter::Params p;
    p.tauAccS = 0.0;
    EXPECT_THROW(ShoulderMargFilter{p}, std::invalid_argument);
    p = {};
    p.magRecoveryFactor = 0.5;
    EXPECT_THROW(ShoulderMargFilter{p}, std::invalid_argument);
    p = {};
    p.magNormTh = std::nan("");
    EXPECT_THROW(ShoulderMargFilter{p}, std::invalid_argument);
}

// --- BROAD (issue 3, item 3) --------------------------------------------------

TEST(ShoulderMargFilterBroad, beats_the_target_on_all_eight_trials_with_the_defaults) {
    double sumTotal = 0.0;
    for (const auto& name : test::broadTrialNames()) {
        const auto& trial = test::broadTrial(name);
        ASSERT_GT(trial.tS.size(), 2U);
        const auto dtOf = [&](std::size_t k) { return k > 0 ? trial.tS[k] - trial.tS[k - 1] : trial.tS[1] - trial.tS[0]; };

        ShoulderMargFilter f;
        const auto rmse = test::scoreBroad(trial, [&](std::size_t k) {
            f.update(trial.gyrRadPerS[k], trial.accMPerS2[k], trial.magUT[k], dtOf(k));
            return f.quaternion();
        });
        // The exact-paper Madgwick filter (β = 0.12, BROAD's setting) as the baseline.
        MadgwickFilter m(MadgwickFilter::Params{0.12});
        ASSERT_TRUE(m.initFromSample(trial.accMPerS2[0], trial.magUT[0]));
        const auto baseline = test::scoreBroad(trial, [&](std::size_t k) {
            m.update(trial.gyrRadPerS[k], trial.accMPerS2[k], trial.magUT[k], dtOf(k));
            return m.quaternion();
        });
        std::printf("[ BROAD    ] %-45s default %.3f/%.3f/%.3f  madgwick %.3f/%.3f/%.3f deg\n", name.c_str(),
                    rmse.totalDeg(), rmse.headingDeg(), rmse.inclinationDeg(), baseline.totalDeg(),
                    baseline.headingDeg(), baseline.inclinationDeg());
        // Per trial: within 25 % of the mean target (2.5°), and better than Madgwick.
        EXPECT_LT(rmse.totalDeg(), 2.5) << name;
        EXPECT_LT(rmse.inclinationDeg(), 1.5) << name;
        EXPECT_LT(rmse.totalDeg(), baseline.totalDeg()) << name;
        sumTotal += rmse.totalDeg();
    }
    const double meanTotal = sumTotal / static_cast<double>(test::broadTrialNames().size());
    std::printf("[ BROAD    ] mean total RMSE %.3f deg\n", meanTotal);
    EXPECT_LE(meanTotal, 2.0);
}

}  // namespace
}  // namespace armrehab::core
