// SPDX-License-Identifier: GPL-3.0-or-later
// Madgwick's 2011 MARG filter: synthetic truth, the paper's properties, and the
// BROAD acceptance figures of issue 3 (β = 0.12, first-sample initialisation).

#include "core/orientation/madgwick_filter.h"
#include "tests/core/orientation/broad_data.h"
#include "tests/core/orientation/synthetic_marg.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace armrehab::core {
namespace {

using test::angleBetweenRad;
using test::makeSynthetic;
using test::SyntheticOptions;

constexpr double kDeg = std::numbers::pi / 180.0;

const Eigen::Quaterniond kStart(Eigen::AngleAxisd(2.0, Eigen::Vector3d(0.2, 0.9, -0.4).normalized()));

TEST(MadgwickFilter, initialisation_maps_gravity_up_and_the_horizontal_field_north) {
    SyntheticOptions o;
    o.q0_ENU_s = kStart;
    o.durationS = 0.0;
    const auto rec = makeSynthetic(o);
    MadgwickFilter f;
    ASSERT_TRUE(f.initFromSample(rec.accMPerS2[0], rec.magUT[0]));
    EXPECT_LT(angleBetweenRad(f.quaternion(), kStart), 1e-9);
    // In the filter's own frame north is +x and up is +z.
    const Eigen::Vector3d up = f.quaternionNwu() * rec.accMPerS2[0].normalized();
    const Eigen::Vector3d field = f.quaternionNwu() * rec.magUT[0];
    EXPECT_NEAR(up.z(), 1.0, 1e-12);
    EXPECT_NEAR(field.y(), 0.0, 1e-9);
    EXPECT_GT(field.x(), 0.0);
}

TEST(MadgwickFilter, initialisation_refuses_degenerate_samples) {
    MadgwickFilter f;
    EXPECT_FALSE(f.initFromSample(Eigen::Vector3d::Zero(), Eigen::Vector3d(1.0, 0.0, 0.0)));
    EXPECT_FALSE(f.initFromSample(Eigen::Vector3d(0.0, 0.0, 9.81), Eigen::Vector3d(0.0, 0.0, -40.0)));
    EXPECT_FALSE(f.state().initialised);
}

TEST(MadgwickFilter, with_zero_beta_it_integrates_known_rotation_rates) {
    SyntheticOptions o;
    o.q0_ENU_s = kStart;
    o.durationS = 10.0;
    o.dtS = 0.005;
    o.rateRadPerS = [](double t) { return Eigen::Vector3d(0.8 * std::sin(0.7 * t), -0.5, 1.2 * std::cos(0.3 * t)); };
    const auto rec = makeSynthetic(o);
    MadgwickFilter f(MadgwickFilter::Params{0.0});
    ASSERT_TRUE(f.initFromSample(rec.accMPerS2[0], rec.magUT[0]));
    double worst = 0.0;
    for (std::size_t k = 1; k < rec.q_ENU_s.size(); ++k) {
        f.update(rec.gyrRadPerS[k], rec.accMPerS2[k], rec.magUT[k], o.dtS);
        worst = std::max(worst, angleBetweenRad(f.quaternion(), rec.q_ENU_s[k]));
    }
    // First-order quaternion integration: O(dt²) per step on rates of ~1.5 rad/s.
    EXPECT_LT(worst, 1e-3);
}

TEST(MadgwickFilter, converges_from_a_wrong_start_to_the_true_orientation) {
    SyntheticOptions o;
    o.q0_ENU_s = kStart;
    o.durationS = 20.0;
    const auto rec = makeSynthetic(o);
    const double beta = 0.1;
    MadgwickFilter f(MadgwickFilter::Params{beta});
    f.setState({Eigen::Quaterniond(Eigen::AngleAxisd(1.0, Eigen::Vector3d(1.0, -1.0, 0.5).normalized())), true});
    for (std::size_t k = 0; k < rec.q_ENU_s.size(); ++k) {
        f.update(rec.gyrRadPerS[k], rec.accMPerS2[k], rec.magUT[k], o.dtS);
    }
    // The normalised step never vanishes: at the optimum the estimate chatters
    // within about 2·β·dt rad (0.11° here).
    EXPECT_LT(angleBetweenRad(f.quaternion(), rec.q_ENU_s.back()), 2.0 * beta * o.dtS * 1.3);
}

TEST(MadgwickFilter, distortion_compensation_makes_the_dip_angle_irrelevant_to_inclination) {
    // The reference b = (√(h_x²+h_y²), 0, h_z) is rebuilt from each sample, so a field
    // of any dip is consistent with the true orientation: the estimate must converge
    // to it. (x-io's halved reference converges 2–3° off in heading for the two
    // steeper fields: checked while writing this test.)
    for (const double extraDownUT : {-35.0, 30.0, 80.0}) {
        SyntheticOptions o;
        o.q0_ENU_s = kStart;
        o.durationS = 30.0;
        o.magDisturbanceEnuUT = [extraDownUT](double) { return Eigen::Vector3d(0.0, 0.0, -extraDownUT); };
        const auto rec = makeSynthetic(o);
        const double beta = 0.05;
        MadgwickFilter f(MadgwickFilter::Params{beta});
        f.setState({Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.0, 1.0, 0.2).normalized())) *
                        q_ENU_NWU().conjugate() * kStart,
                    true});
        for (std::size_t k = 0; k < rec.q_ENU_s.size(); ++k) {
            f.update(rec.gyrRadPerS[k], rec.accMPerS2[k], rec.magUT[k], o.dtS);
        }
        const auto e = orientationError(f.quaternion(), rec.q_ENU_s.back());
        // Converged up to the chatter of the normalised step (2·β·dt = 0.06°).
        EXPECT_LT(e.inclinationRad, 2.0 * beta * o.dtS * 1.3) << "extra vertical field " << extraDownUT;
        EXPECT_LT(e.headingRad, 2.0 * beta * o.dtS * 1.3) << "extra vertical field " << extraDownUT;
    }
}

TEST(MadgwickFilter, tracks_a_rotating_sensor_with_consistent_measurements) {
    SyntheticOptions o;
    o.q0_ENU_s = kStart;
    o.durationS = 30.0;
    o.rateRadPerS = [](double t) { return Eigen::Vector3d(1.5 * std::sin(0.9 * t), 0.7 * std::cos(0.4 * t), 0.9); };
    const auto rec = makeSynthetic(o);
    MadgwickFilter f;
    ASSERT_TRUE(f.initFromSample(rec.accMPerS2[0], rec.magUT[0]));
    double worst = 0.0;
    for (std::size_t k = 0; k < rec.q_ENU_s.size(); ++k) {
        f.update(rec.gyrRadPerS[k], rec.accMPerS2[k], rec.magUT[k], o.dtS);
        worst = std::max(worst, angleBetweenRad(f.quaternion(), rec.q_ENU_s[k]));
    }
    // β = 0.12 at up to 1.9 rad/s: the gradient step lags and chatters by about a degree.
    EXPECT_LT(worst, 1.5 * kDeg);
}

TEST(MadgwickFilter, reports_and_survives_bad_samples) {
    MadgwickFilter f;
    ASSERT_TRUE(f.initFromSample(Eigen::Vector3d(0.0, 0.0, 9.81), Eigen::Vector3d(20.0, 0.0, -40.0)));
    const Eigen::Quaterniond before = f.quaternionNwu();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Eigen::Vector3d acc(0.0, 0.0, 9.81);
    const Eigen::Vector3d mag(20.0, 0.0, -40.0);
    EXPECT_EQ(f.update(Eigen::Vector3d(nan, 0.0, 0.0), acc, mag, 0.01), kMargInvalidGyr);
    EXPECT_EQ(f.update(Eigen::Vector3d::Zero(), acc, mag, 0.0), kMargInvalidDt);
    EXPECT_EQ(f.update(Eigen::Vector3d::Zero(), acc, mag, nan), kMargInvalidDt);
    EXPECT_LT(angleBetweenRad(f.quaternionNwu(), before), 1e-15);
    EXPECT_EQ(f.update(Eigen::Vector3d::Zero(), acc, Eigen::Vector3d::Zero(), 0.01), kMargMagUnused);
    EXPECT_EQ(f.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(nan, 0, 0), mag, 0.01),
              kMargAccUnused | kMargMagUnused);
    EXPECT_TRUE(f.quaternion().coeffs().allFinite());
}

TEST(MadgwickFilter, rejects_invalid_parameters) {
    EXPECT_THROW(MadgwickFilter(MadgwickFilter::Params{-0.1}), std::invalid_argument);
    EXPECT_THROW(MadgwickFilter(MadgwickFilter::Params{std::numeric_limits<double>::infinity()}),
                 std::invalid_argument);
    MadgwickFilter f;
    EXPECT_THROW(f.setParams(MadgwickFilter::Params{std::nan("")}), std::invalid_argument);
}

// --- BROAD acceptance (issue 3, item 2) -------------------------------------

struct BroadExpectation {
    const char* trial;
    double totalDeg, headingDeg, inclinationDeg;
};

class MadgwickBroad : public ::testing::TestWithParam<BroadExpectation> {};

TEST_P(MadgwickBroad, matches_the_exact_paper_filter_figures) {
    const auto& exp = GetParam();
    const auto& trial = test::broadTrial(test::broadTrialName(exp.trial));
    ASSERT_GT(trial.tS.size(), 2U);
    MadgwickFilter f(MadgwickFilter::Params{0.12});
    ASSERT_TRUE(f.initFromSample(trial.accMPerS2[0], trial.magUT[0]));
    const auto rmse = test::scoreBroad(trial, [&](std::size_t k) {
        // Every sample is fed, the first one too; dt from the time stamps.
        const double dtS = k > 0 ? trial.tS[k] - trial.tS[k - 1] : trial.tS[1] - trial.tS[0];
        f.update(trial.gyrRadPerS[k], trial.accMPerS2[k], trial.magUT[k], dtS);
        return f.quaternion();
    });
    ASSERT_GT(rmse.count(), 10000U);
    EXPECT_NEAR(rmse.totalDeg(), exp.totalDeg, 0.02);
    EXPECT_NEAR(rmse.headingDeg(), exp.headingDeg, 0.02);
    EXPECT_NEAR(rmse.inclinationDeg(), exp.inclinationDeg, 0.02);
}

INSTANTIATE_TEST_SUITE_P(Issue3, MadgwickBroad,
                         ::testing::Values(BroadExpectation{"02", 1.670, 1.415, 0.888},
                                           BroadExpectation{"07", 4.507, 3.894, 2.270},
                                           BroadExpectation{"11", 3.913, 1.981, 3.374},
                                           BroadExpectation{"31", 4.496, 3.259, 3.099}),
                         [](const auto& p) { return std::string("trial_") + p.param.trial; });

}  // namespace
}  // namespace armrehab::core
