// SPDX-License-Identifier: GPL-3.0-or-later
// The BROAD error metric on rotations whose errors are known by construction.

#include "core/orientation/orientation_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace armrehab::core {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Quaterniond axisAngle(double angleRad, const Eigen::Vector3d& axis) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(angleRad, axis.normalized()));
}

const Eigen::Quaterniond kRef = axisAngle(1.1, Eigen::Vector3d(0.3, -0.5, 0.8));

TEST(OrientationError, a_pure_heading_error_is_all_heading) {
    const auto est = axisAngle(10.0 * kDeg, Eigen::Vector3d::UnitZ()) * kRef;
    const auto e = orientationError(est, kRef);
    EXPECT_NEAR(e.totalRad, 10.0 * kDeg, 1e-12);
    EXPECT_NEAR(e.headingRad, 10.0 * kDeg, 1e-12);
    EXPECT_NEAR(e.inclinationRad, 0.0, 1e-7);
}

TEST(OrientationError, a_tilt_about_a_horizontal_earth_axis_is_all_inclination) {
    const auto est = axisAngle(7.0 * kDeg, Eigen::Vector3d(1.0, 2.0, 0.0)) * kRef;
    const auto e = orientationError(est, kRef);
    EXPECT_NEAR(e.totalRad, 7.0 * kDeg, 1e-12);
    EXPECT_NEAR(e.headingRad, 0.0, 1e-12);
    EXPECT_NEAR(e.inclinationRad, 7.0 * kDeg, 1e-12);
}

TEST(OrientationError, heading_and_inclination_split_a_combined_error) {
    // Error = Rz(h) ⊗ Rx(i) (left-multiplied, Earth frame): the metric's swing–twist split.
    const double h = 12.0 * kDeg;
    const double i = 5.0 * kDeg;
    const auto est = axisAngle(h, Eigen::Vector3d::UnitZ()) * axisAngle(i, Eigen::Vector3d::UnitX()) * kRef;
    const auto e = orientationError(est, kRef);
    EXPECT_NEAR(e.headingRad, h, 1e-12);
    EXPECT_NEAR(e.inclinationRad, i, 1e-12);
    // cos(total/2) = cos(h/2)·cos(i/2) for this composition.
    EXPECT_NEAR(std::cos(e.totalRad / 2.0), std::cos(h / 2.0) * std::cos(i / 2.0), 1e-12);
}

TEST(OrientationError, the_sign_of_either_quaternion_does_not_matter) {
    const auto est = axisAngle(0.2, Eigen::Vector3d(1.0, 1.0, 1.0)) * kRef;
    Eigen::Quaterniond negated = est;
    negated.coeffs() = -negated.coeffs();
    const auto a = orientationError(est, kRef);
    const auto b = orientationError(negated, kRef);
    EXPECT_NEAR(a.totalRad, b.totalRad, 1e-12);
    EXPECT_NEAR(a.headingRad, b.headingRad, 1e-12);
    EXPECT_NEAR(a.inclinationRad, b.inclinationRad, 1e-12);
}

TEST(OrientationRmse, is_the_root_mean_square_in_degrees_and_skips_lost_references) {
    OrientationRmse rmse;
    EXPECT_TRUE(rmse.add(axisAngle(3.0 * kDeg, Eigen::Vector3d::UnitZ()) * kRef, kRef));
    EXPECT_TRUE(rmse.add(axisAngle(4.0 * kDeg, Eigen::Vector3d::UnitZ()) * kRef, kRef));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(rmse.add(kRef, Eigen::Quaterniond(nan, nan, nan, nan)));
    EXPECT_EQ(rmse.count(), 2U);
    EXPECT_NEAR(rmse.headingDeg(), std::sqrt((9.0 + 16.0) / 2.0), 1e-9);
    EXPECT_NEAR(rmse.totalDeg(), std::sqrt((9.0 + 16.0) / 2.0), 1e-9);
    EXPECT_NEAR(rmse.inclinationDeg(), 0.0, 1e-5);
}

TEST(OrientationRmse, a_non_finite_estimate_counts_as_the_worst_error) {
    OrientationRmse rmse;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(rmse.add(Eigen::Quaterniond(nan, 0.0, 0.0, 0.0), kRef));
    EXPECT_NEAR(rmse.totalDeg(), 180.0, 1e-9);
    EXPECT_TRUE(std::isnan(OrientationRmse{}.totalDeg()));
}

}  // namespace
}  // namespace armrehab::core
