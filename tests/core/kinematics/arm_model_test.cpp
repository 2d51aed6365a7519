// SPDX-License-Identifier: GPL-3.0-or-later
// The arm model of Table 1 against hand-computed poses, the paper's own
// closed-form matrices (Eqs. 19, 23, 24), finite differences and IK∘FK.
#include "core/kinematics/arm_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace armrehab::core;

namespace {

constexpr double kPi = EIGEN_PI;

ArmModel model() {
    ArmModel m;
    m.upperArmLengthM = 0.31;
    m.forearmLengthM = 0.24;
    return m;
}

/// Random joints well inside the limits, away from the two singular sets of
/// the closed form (cos q2 = 0 and a stretched elbow q4 = −π/2).
JointVector randomJoints(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.3, 1.3);
    JointVector q;
    for (int i = 0; i < kArmDof; ++i) q[i] = u(rng);
    return q;
}

Eigen::Matrix3d rotZ(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

}  // namespace

TEST(ArmModel, reference_posture_has_upper_arm_down_minus_y_and_forearm_along_minus_z) {
    const ArmModel m = model();
    const ArmKinematics k = forwardKinematics(m, JointVector::Zero());
    EXPECT_TRUE(k.T_s0_e().translation().isApprox(Eigen::Vector3d(0, -0.31, 0), 1e-12));
    EXPECT_TRUE(k.T_s0_w().translation().isApprox(Eigen::Vector3d(0, -0.31, -0.24), 1e-12));
}

TEST(ArmModel, shoulder_is_at_0_lu_0_in_the_elbow_frame_and_elbow_at_0_0_minus_lf_in_the_wrist_frame) {
    const ArmModel m = model();
    std::mt19937 rng(1);
    for (int n = 0; n < 50; ++n) {
        const ArmKinematics k = forwardKinematics(m, randomJoints(rng));
        EXPECT_TRUE((k.T_s0_e().inverse() * Eigen::Vector3d::Zero()).isApprox(Eigen::Vector3d(0, 0.31, 0), 1e-12));
        EXPECT_TRUE((k.T_s0_w().inverse() * k.T_s0_e().translation()).isApprox(Eigen::Vector3d(0, 0, -0.24), 1e-12));
    }
}

TEST(ArmModel, positive_angles_are_abduction_forward_flexion_and_elbow_flexion) {
    const ArmModel m = model();
    JointVector q = JointVector::Zero();
    q[kShoulderAbduction] = 0.3;  // elbow moves laterally (+x for a right arm)
    EXPECT_GT(forwardKinematics(m, q).T_s0_e().translation().x(), 0.05);
    q.setZero();
    q[kShoulderFlexion] = 0.3;  // elbow moves forward, the forearm's direction (−z)
    EXPECT_LT(forwardKinematics(m, q).T_s0_e().translation().z(), -0.05);
    q.setZero();
    q[kElbowFlexion] = 0.5;  // hand rises towards the shoulder: wrist closer to it
    const double d0 = forwardKinematics(m, JointVector::Zero()).T_s0_w().translation().norm();
    EXPECT_LT(forwardKinematics(m, q).T_s0_w().translation().norm(), d0);
    EXPECT_GT(forwardKinematics(m, q).T_s0_w().translation().y(), -0.31);
}

TEST(ArmModel, elbow_pose_matches_equation_19_of_the_paper) {
    const ArmModel m = model();
    std::mt19937 rng(2);
    for (int n = 0; n < 100; ++n) {
        const JointVector q = randomJoints(rng);
        const double s1 = std::sin(q[0]), c1 = std::cos(q[0]), s2 = std::sin(q[1]), c2 = std::cos(q[1]);
        const double s3 = std::sin(q[2]), c3 = std::cos(q[2]), lu = m.upperArmLengthM;
        Eigen::Matrix4d eq19;
        eq19 << c1 * s3 - c3 * s1 * s2, -c2 * s1, c1 * c3 + s1 * s2 * s3, lu * c2 * s1,  //
            s1 * s3 + c1 * c3 * s2, c1 * c2, c3 * s1 - c1 * s2 * s3, -lu * c1 * c2,      //
            -c2 * c3, s2, c2 * s3, -lu * s2,                                             //
            0, 0, 0, 1;
        EXPECT_TRUE(forwardKinematics(m, q).T_s0_e().matrix().isApprox(eq19, 1e-12)) << q.transpose();
    }
}

TEST(ArmModel, elbow_to_frame_4_matches_equation_24) {
    const ArmModel m = model();
    for (double q4 : {-1.2, -0.3, 0.0, 0.7, 1.4}) {
        Eigen::Matrix4d eq24;
        eq24 << -std::sin(q4), 0, std::cos(q4), 0,  //
            std::cos(q4), 0, std::sin(q4), 0,       //
            0, 1, 0, 0,                             //
            0, 0, 0, 1;
        EXPECT_TRUE(dhTransform(m.dhTable()[3], q4).matrix().isApprox(eq24, 1e-12));
    }
}

TEST(ArmModel, equation_25_is_a_reflection_so_q5_comes_from_table_1_instead) {
    // Eq. 25 as printed has determinant −1: it is not a rotation (a typo).
    for (double q5 : {-1.0, 0.0, 0.4}) {
        Eigen::Matrix3d eq25;
        eq25 << -std::sin(q5), std::cos(q5), 0, std::cos(q5), std::sin(q5), 0, 0, 0, 1;
        EXPECT_NEAR(eq25.determinant(), -1.0, 1e-12);
        // Table 1, row 5: Rot_z(q5) · Trans_z(l_f).
        const Eigen::Isometry3d T45 = dhTransform(model().dhTable()[4], q5);
        EXPECT_TRUE(T45.linear().isApprox(rotZ(q5), 1e-12));
        EXPECT_TRUE(T45.translation().isApprox(Eigen::Vector3d(0, 0, 0.24), 1e-12));
    }
}

TEST(ArmModel, cosine_law_of_equation_23_gives_q4) {
    const ArmModel m = model();
    std::mt19937 rng(3);
    for (int n = 0; n < 100; ++n) {
        const JointVector q = randomJoints(rng);
        const double d2 = forwardKinematics(m, q).T_s0_w().translation().squaredNorm();
        const double lu = m.upperArmLengthM, lf = m.forearmLengthM;
        EXPECT_NEAR(std::asin((lu * lu + lf * lf - d2) / (2 * lu * lf)), q[kElbowFlexion], 1e-9);
    }
}

TEST(ArmModel, geometric_jacobian_matches_finite_differences) {
    const ArmModel m = model();
    std::mt19937 rng(4);
    const double h = 1e-6;
    for (int n = 0; n < 30; ++n) {
        const JointVector q = randomJoints(rng);
        const ArmKinematics k = forwardKinematics(m, q);
        const ArmJacobian J = geometricJacobian(k);
        for (int i = 0; i < kArmDof; ++i) {
            JointVector qp = q, qm = q;
            qp[i] += h;
            qm[i] -= h;
            const ArmKinematics kp = forwardKinematics(m, qp), km = forwardKinematics(m, qm);
            const Eigen::Vector3d v = (kp.T_s0_w().translation() - km.T_s0_w().translation()) / (2 * h);
            // ω from dR·Rᵀ (skew-symmetric to first order).
            const Eigen::Matrix3d W = (kp.T_s0_w().linear() - km.T_s0_w().linear()) / (2 * h) * k.T_s0_w().linear().transpose();
            const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
            EXPECT_LT((J.block<3, 1>(0, i) - v).norm(), 1e-8) << "joint " << i << ": " << J.block<3, 1>(0, i).transpose() << " vs " << v.transpose();
            EXPECT_LT((J.block<3, 1>(3, i) - w).norm(), 1e-8) << "joint " << i;
        }
    }
}

TEST(ArmModel, closed_form_ik_inverts_forward_kinematics_on_random_valid_poses) {
    const ArmModel m = model();
    std::mt19937 rng(5);
    for (int n = 0; n < 500; ++n) {
        const JointVector q = randomJoints(rng);
        const ArmKinematics k = forwardKinematics(m, q);
        const ArmIkResult ik = inverseKinematics(m, k.T_s0_e().linear(), k.T_s0_w());
        EXPECT_TRUE(ik.qRad.isApprox(q, 1e-9)) << q.transpose() << " -> " << ik.qRad.transpose();
        EXPECT_TRUE(ik.withinLimits);
        EXPECT_LT(ik.wristOrientationResidualRad, 1e-9);
        EXPECT_LT(ik.wristPositionResidualM, 1e-12);
    }
}

TEST(ArmModel, shoulder_angles_of_equation_21_invert_equation_19) {
    const ArmModel m = model();
    std::mt19937 rng(6);
    for (int n = 0; n < 200; ++n) {
        const JointVector q = randomJoints(rng);
        const Eigen::Vector3d s = shoulderAnglesFromElbowRotation(forwardKinematics(m, q).T_s0_e().linear());
        EXPECT_TRUE(s.isApprox(q.head<3>(), 1e-10));
    }
}

TEST(ArmModel, ik_reports_an_inconsistent_wrist_orientation_as_a_residual) {
    const ArmModel m = model();
    JointVector q;
    q << 0.2, 0.3, -0.1, 0.4, 0.2;
    const ArmKinematics k = forwardKinematics(m, q);
    Eigen::Isometry3d T = k.T_s0_w();
    // A rotation about the forearm's x axis is outside the chain's reach.
    T.linear() = T.linear() * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const ArmIkResult ik = inverseKinematics(m, k.T_s0_e().linear(), T);
    EXPECT_NEAR(ik.wristOrientationResidualRad, 0.1, 1e-6);
    EXPECT_NEAR(ik.qRad[kForearmPronation], q[kForearmPronation], 1e-9);
}

TEST(ArmModel, limits_and_validation_reject_implausible_models_with_a_clear_message) {
    ArmModel m;
    EXPECT_NO_THROW(m.validate());
    m.upperArmLengthM = 0.02;
    try {
        m.validate();
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("expected upper-arm length"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("got 0.02"), std::string::npos);
    }
    JointVector q = JointVector::Constant(2.0);
    EXPECT_FALSE(JointLimits::paper().contains(q));
    EXPECT_TRUE(JointLimits::paper().contains(JointLimits::paper().clamp(q)));
    EXPECT_NEAR(JointLimits::paper().clamp(q)[0], kPi / 2, 1e-15);
}
