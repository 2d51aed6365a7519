// SPDX-License-Identifier: GPL-3.0-or-later
// Left arms as mirror images (docs/conventions.md).
#include "core/kinematics/arm_model.h"
#include "core/kinematics/arm_side.h"

#include <gtest/gtest.h>

#include <random>

using namespace armrehab::core;

namespace {
Eigen::Quaterniond randomRotation(std::mt19937& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized();
}
}  // namespace

TEST(ArmSide, parses_and_prints_the_meta_json_spelling) {
    EXPECT_EQ(armSideFromString("left"), ArmSide::Left);
    EXPECT_EQ(armSideFromString("right"), ArmSide::Right);
    EXPECT_FALSE(armSideFromString("Left").has_value());
    EXPECT_EQ(toString(ArmSide::Left), "left");
}

TEST(ArmSide, mirroring_is_an_involution_and_keeps_rotations_proper) {
    std::mt19937 rng(7);
    for (int n = 0; n < 50; ++n) {
        const Eigen::Matrix3d R = randomRotation(rng).toRotationMatrix();
        const Eigen::Matrix3d Rm = mirrorRotation(R);
        EXPECT_NEAR(Rm.determinant(), 1.0, 1e-12);
        EXPECT_TRUE((Rm.transpose() * Rm).isIdentity(1e-12));
        EXPECT_TRUE(mirrorRotation(Rm).isApprox(R, 1e-15));
        const Eigen::Vector3d v(0.1 * n, -0.2, 0.3);
        EXPECT_EQ(mirrorVector(mirrorVector(v)), v);
        EXPECT_EQ(mirrorAxialVector(mirrorAxialVector(v)), v);
    }
}

TEST(ArmSide, mirrored_quaternion_equals_the_mirrored_matrix) {
    std::mt19937 rng(8);
    for (int n = 0; n < 50; ++n) {
        const Eigen::Quaterniond q = randomRotation(rng);
        EXPECT_TRUE(mirrorQuaternion(q).toRotationMatrix().isApprox(mirrorRotation(q.toRotationMatrix()), 1e-12));
    }
}

TEST(ArmSide, mirroring_commutes_with_composition_and_with_acting_on_points) {
    std::mt19937 rng(9);
    for (int n = 0; n < 50; ++n) {
        Eigen::Isometry3d A = Eigen::Isometry3d::Identity(), B = Eigen::Isometry3d::Identity();
        A.linear() = randomRotation(rng).toRotationMatrix();
        B.linear() = randomRotation(rng).toRotationMatrix();
        A.translation() = Eigen::Vector3d(0.1, -0.3, 0.2) * n;
        B.translation() = Eigen::Vector3d(-0.2, 0.05, 0.4);
        EXPECT_TRUE(mirrorTransform(A * B).matrix().isApprox((mirrorTransform(A) * mirrorTransform(B)).matrix(), 1e-12));
        const Eigen::Vector3d p(0.3, 0.1, -0.2);
        EXPECT_TRUE(mirrorVector(A * p).isApprox(mirrorTransform(A) * mirrorVector(p), 1e-12));
    }
}

TEST(ArmSide, gyroscope_mapping_matches_the_derivative_of_a_mirrored_rotation) {
    // R'(t) = M R(t) M  ⇒  body rate ω' = −M ω.
    std::mt19937 rng(10);
    const Eigen::Matrix3d R0 = randomRotation(rng).toRotationMatrix();
    const Eigen::Vector3d omega(0.3, -0.7, 1.1);  // body frame rate, rad/s
    const double dt = 1e-6;
    const Eigen::Matrix3d R1 = R0 * Eigen::AngleAxisd(omega.norm() * dt, omega.normalized()).toRotationMatrix();
    const Eigen::Matrix3d dRm = (mirrorRotation(R1) - mirrorRotation(R0)) / dt;
    const Eigen::Matrix3d W = mirrorRotation(R0).transpose() * dRm;  // [ω']×
    const Eigen::Vector3d omegaMirrored(W(2, 1), W(0, 2), W(1, 0));
    EXPECT_TRUE(omegaMirrored.isApprox(mirrorAxialVector(omega), 1e-5)) << omegaMirrored.transpose();
}
