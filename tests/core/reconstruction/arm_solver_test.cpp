// SPDX-License-Identifier: GPL-3.0-or-later
// The closed-form step (sections 2.3–2.6) on exact poses from forward kinematics.
#include "core/reconstruction/arm_solver.h"

#include "synthetic_arm.h"

#include <gtest/gtest.h>

using namespace armrehab;
using namespace armrehab::core;

namespace {
ArmGeometry randomGeometry(std::mt19937& rng) {
    ArmGeometry g;
    g.model.upperArmLengthM = 0.30;
    g.model.forearmLengthM = 0.26;
    g.T_ee_w.linear() = test::randomRotation(rng, 0.4);
    g.T_ee_w.translation() = Eigen::Vector3d(0.01, -0.02, 0.03);
    g.R_e_acc = test::randomRotation(rng, EIGEN_PI);
    return g;
}
}  // namespace

TEST(MinimalRotation, is_equation_5_and_maps_one_vector_onto_the_other) {
    std::mt19937 rng(11);
    for (int n = 0; n < 100; ++n) {
        const Eigen::Vector3d a = Eigen::Vector3d::Random().normalized();
        const Eigen::Vector3d b = Eigen::Vector3d::Random().normalized();
        const Eigen::Matrix3d R = minimalRotation(a, b);
        EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
        EXPECT_TRUE((R * a).isApprox(b, 1e-12));
        // Minimal: the axis is perpendicular to both vectors.
        const Eigen::AngleAxisd aa(R);
        EXPECT_NEAR(aa.axis().dot(a), 0.0, 1e-9);
        EXPECT_NEAR(aa.angle(), std::acos(a.dot(b)), 1e-9);
    }
    const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
    EXPECT_TRUE((minimalRotation(z, -z) * z).isApprox(-z, 1e-12));
    EXPECT_TRUE(minimalRotation(z, z).isIdentity(1e-15));
}

TEST(ArmSolver, both_elbow_candidates_agree_with_gravity_and_put_the_wrist_in_the_arm_plane) {
    std::mt19937 rng(12);
    const ArmGeometry g = randomGeometry(rng);
    for (int n = 0; n < 100; ++n) {
        const auto arm = test::makeArm(g, test::randomWorkingJoints(rng), test::seatedShoulder(rng, 0.2));
        Eigen::Matrix3d A, B;
        const ArmSolveFlags flags =
            elbowOrientationCandidates(g.R_e_acc * arm.specAcc, arm.T_r_e.translation(), arm.T_r_w.translation(), A, B);
        EXPECT_EQ(flags & (kArmSolveNoGravity | kArmSolveNoExactPlaneSolution), 0U);
        const Eigen::Vector3d up_e = (g.R_e_acc * arm.specAcc).normalized();
        const Eigen::Vector3d d = arm.T_r_w.translation() - arm.T_r_e.translation();
        for (const Eigen::Matrix3d* R : {&A, &B}) {
            EXPECT_TRUE((*R * up_e).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
            EXPECT_NEAR(R->col(2).dot(d), 0.0, 1e-12);
        }
        // One of them is the truth.
        EXPECT_TRUE(A.isApprox(arm.T_r_e.linear(), 1e-9) || B.isApprox(arm.T_r_e.linear(), 1e-9));
    }
}

TEST(ArmSolver, recovers_shoulder_position_and_joints_exactly_from_consistent_data) {
    std::mt19937 rng(13);
    const ArmGeometry g = randomGeometry(rng);
    std::normal_distribution<double> noise(0.0, 0.03);
    for (int n = 0; n < 300; ++n) {
        const auto arm = test::makeArm(g, test::randomWorkingJoints(rng), test::seatedShoulder(rng, 0.25));
        // The prediction may be several centimetres off (trunk motion since the last sample).
        const Eigen::Vector3d predicted = arm.T_r_s0.translation() + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
        const ArmPoseEstimate est = solveArmClosedForm(g, arm.T_r_ee, arm.specAcc, arm.T_r_s0.linear(), predicted);
        EXPECT_LT((est.p_s_r - arm.T_r_s0.translation()).norm(), 1e-9);
        EXPECT_LT((est.p_e_r - arm.T_r_e.translation()).norm(), 1e-12);
        EXPECT_TRUE(est.qRad.isApprox(arm.q, 1e-8)) << arm.q.transpose() << " vs " << est.qRad.transpose();
        EXPECT_EQ(est.flags & ~kArmSolveIllConditioned, 0U);
    }
}

TEST(ArmSolver, a_zero_accelerometer_reading_is_flagged_not_thrown) {
    std::mt19937 rng(14);
    const ArmGeometry g = randomGeometry(rng);
    const auto arm = test::makeArm(g, test::randomWorkingJoints(rng), test::seatedShoulder(rng, 0.1));
    const ArmPoseEstimate est =
        solveArmClosedForm(g, arm.T_r_ee, Eigen::Vector3d::Zero(), arm.T_r_s0.linear(), arm.T_r_s0.translation());
    EXPECT_NE(est.flags & kArmSolveNoGravity, 0U);
}
