// SPDX-License-Identifier: GPL-3.0-or-later
// The magnetometer ellipsoid fit and the gyroscope bias at rest, against the
// distortion that generated the readings (raw = A·m + h, A symmetric).
#include "core/orientation/marg_calibration.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>

namespace armrehab::core {
namespace {

const Eigen::Vector3d kHardIron(3.5, -2.0, 4.2);

Eigen::Matrix3d softDistortion() {
    Eigen::Matrix3d A;
    A << 1.06, 0.03, -0.02, 0.03, 0.95, 0.04, -0.02, 0.04, 1.01;
    return A;
}

/// Field of 48 µT seen from directions spread over the sphere (a spiral).
std::vector<Eigen::Vector3d> sphereReadings(int n, double noiseUT, std::mt19937& rng) {
    std::normal_distribution<double> noise(0.0, noiseUT);
    std::vector<Eigen::Vector3d> out;
    for (int i = 0; i < n; ++i) {
        const double z = -1.0 + (2.0 * i + 1.0) / n;
        const double phi = i * 2.399963229728653;  // golden angle
        const double r = std::sqrt(1.0 - z * z);
        const Eigen::Vector3d m = 48.0 * Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z);
        out.push_back(softDistortion() * m + kHardIron + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    }
    return out;
}

TEST(MagEllipsoidFit, is_exact_on_noiseless_points) {
    std::mt19937 rng(1);
    const auto pts = sphereReadings(400, 0.0, rng);
    const MagCalibrationResult r = fitMagnetometer(pts);
    ASSERT_TRUE(r.accepted()) << r.message;
    const Eigen::Matrix3d A = softDistortion();
    const double scale = std::cbrt(A.determinant());
    EXPECT_LT((r.hardIronUT - kHardIron).norm(), 1e-8);
    EXPECT_LT((r.softIron - scale * A.inverse()).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_NEAR(r.fieldStrengthUT, 48.0 * scale, 1e-8);
    EXPECT_NEAR(r.softIron.determinant(), 1.0, 1e-12);
    EXPECT_LT(r.relativeResidual, 1e-6);  // from the normal equations: cancellation limits it to ~1e-8
    EXPECT_GT(r.coverage, 0.95);
    EXPECT_TRUE(r.message.empty());
    // Every calibrated reading has the same strength.
    for (const auto& p : pts) EXPECT_NEAR(r.apply(p).norm(), r.fieldStrengthUT, 1e-8);
}

TEST(MagEllipsoidFit, is_unbiased_under_noise) {
    // 40 independent fits with 0.6 µT of noise: the mean error of the hard
    // iron is far below the spread of a single fit (no systematic offset).
    std::mt19937 rng(7);
    Eigen::Vector3d meanError = Eigen::Vector3d::Zero();
    double meanStrengthError = 0.0;
    double spread = 0.0;
    const int trials = 40;
    const double scale = std::cbrt(softDistortion().determinant());
    for (int k = 0; k < trials; ++k) {
        const MagCalibrationResult r = fitMagnetometer(sphereReadings(300, 0.6, rng));
        ASSERT_TRUE(r.accepted()) << r.message;
        const Eigen::Vector3d e = r.hardIronUT - kHardIron;
        meanError += e / trials;
        spread += e.squaredNorm() / trials;
        meanStrengthError += (r.fieldStrengthUT - 48.0 * scale) / trials;
        EXPECT_LT(r.relativeResidual, 0.02);
    }
    spread = std::sqrt(spread);
    EXPECT_LT(spread, 0.3);                       // one fit: a few tenths of a µT
    EXPECT_LT(meanError.norm(), 0.4 * spread);    // the mean: ~1/√40 of it
    EXPECT_LT(std::abs(meanStrengthError), 0.05); // µT, of 48
}

TEST(MagEllipsoidFit, refuses_a_planar_rotation_and_says_why) {
    // Turned about the sensor's z axis only: the readings lie on a circle.
    MagEllipsoidFit fit;
    for (int i = 0; i < 500; ++i) {
        const double a = 2.0 * M_PI * i / 500.0;
        const Eigen::Vector3d m = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(22.0, 0.0, -39.0);
        fit.add(softDistortion() * m + kHardIron);
    }
    const MagCalibrationResult r = fit.result();
    EXPECT_EQ(r.refusal, MagFitRefusal::PlanarRotation);
    EXPECT_NE(r.message.find("plane"), std::string::npos) << r.message;
    EXPECT_STREQ(toString(r.refusal), "planar rotation");
    EXPECT_LT(fit.coverage(), 0.5);
}

TEST(MagEllipsoidFit, coverage_grows_as_points_arrive_and_names_missing_directions) {
    // Only the upper hemisphere of directions (z > 0.2) first.
    MagEllipsoidFit fit;
    std::mt19937 rng(3);
    const auto pts = sphereReadings(600, 0.0, rng);
    for (const auto& p : pts) {
        if ((softDistortion().inverse() * (p - kHardIron)).z() > 0.2 * 48.0) fit.add(p);
    }
    const double partial = fit.coverage();
    const auto missing = fit.missingDirections();
    EXPECT_LT(partial, 0.6);
    ASSERT_FALSE(missing.empty());
    int downward = 0;
    for (const auto& d : missing) {
        EXPECT_NEAR(d.norm(), 1.0, 1e-12);
        if (d.z() < 0.0) ++downward;
    }
    EXPECT_GT(downward, static_cast<int>(missing.size()) / 2);  // the missing side is the bottom
    EXPECT_EQ(fit.result().refusal, MagFitRefusal::LowCoverage);
    for (const auto& p : pts) fit.add(p);
    EXPECT_GT(fit.coverage(), 0.95);
    EXPECT_TRUE(fit.result().accepted()) << fit.result().message;
}

TEST(MagEllipsoidFit, refuses_a_field_in_another_unit_and_too_few_points) {
    std::mt19937 rng(5);
    auto pts = sphereReadings(300, 0.0, rng);
    for (auto& p : pts) p *= 0.01;  // gauss
    const MagCalibrationResult r = fitMagnetometer(pts);
    EXPECT_EQ(r.refusal, MagFitRefusal::FieldImplausible);
    EXPECT_NE(r.message.find("expected an Earth field of 20"), std::string::npos) << r.message;
    const std::vector<Eigen::Vector3d> few(pts.begin(), pts.begin() + 10);
    EXPECT_EQ(fitMagnetometer(few).refusal, MagFitRefusal::TooFewPoints);
}

TEST(GyroBias, is_the_mean_rate_at_rest) {
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 0.01);
    const Eigen::Vector3d bias(0.012, -0.007, 0.02);
    std::vector<Eigen::Vector3d> w;
    for (int i = 0; i < 2000; ++i) w.push_back(bias + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    EXPECT_LT((gyroBiasAtRest(w) - bias).norm(), 0.01 * 4.0 / std::sqrt(2000.0));
    EXPECT_EQ(gyroBiasAtRest({}), Eigen::Vector3d::Zero());
}

}  // namespace
}  // namespace armrehab::core
