// SPDX-License-Identifier: GPL-3.0-or-later
// Closed-loop IK (Eqs. 1–2): convergence, tracking with feed-forward, and
// stability at a singularity.
#include "core/reconstruction/ik_integrator.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace armrehab::core;

namespace {

ArmModel model() {
    ArmModel m;
    m.upperArmLengthM = 0.32;
    m.forearmLengthM = 0.25;
    return m;
}

JointVector trajectory(double t) {
    JointVector q;
    q << 0.2 + 0.3 * std::sin(0.9 * t), 0.5 + 0.3 * std::sin(1.3 * t + 0.4), 0.1 * std::cos(0.7 * t),
        -0.3 + 0.4 * std::sin(1.1 * t), 0.3 * std::sin(0.5 * t);
    return q;
}

JointVector trajectoryRate(double t) {
    JointVector v;
    v << 0.27 * std::cos(0.9 * t), 0.39 * std::cos(1.3 * t + 0.4), -0.07 * std::sin(0.7 * t), 0.44 * std::cos(1.1 * t),
        0.15 * std::cos(0.5 * t);
    return v;
}

}  // namespace

TEST(ArmIkIntegrator, converges_from_an_offset_start_to_a_still_pose) {
    const ArmModel m = model();
    JointVector target;
    target << 0.3, 0.6, -0.2, -0.2, 0.4;
    const Eigen::Isometry3d T = forwardKinematics(m, target).T_s0_w();
    ArmIkIntegrator ik(m);
    ik.reset(target + JointVector::Constant(0.05));
    for (int k = 0; k < 300; ++k) ik.step(T, Twist::Zero(), 0.01);
    EXPECT_LT(ik.diagnostics().positionErrorM, 1e-6);
    EXPECT_LT(ik.diagnostics().orientationErrorRad, 1e-6);
    EXPECT_TRUE(ik.joints().isApprox(target, 1e-5)) << ik.joints().transpose();
}

TEST(ArmIkIntegrator, tracks_a_moving_hand_with_the_feed_forward_twist) {
    const ArmModel m = model();
    ArmIkIntegrator ik(m);
    ik.reset(trajectory(0.0));
    const double dt = 0.01;
    double worst = 0.0;
    for (int k = 0; k < 1000; ++k) {
        // Desired pose and twist at t_k advance the joints to t_{k+1} (Eq. 2).
        const double t = k * dt;
        const ArmKinematics kin = forwardKinematics(m, trajectory(t));
        const Twist twist = geometricJacobian(kin) * trajectoryRate(t);
        ik.step(kin.T_s0_w(), twist, dt);
        worst = std::max(worst, (ik.joints() - trajectory(t + dt)).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 2e-4);  // rad, far below the 0.01 rad accuracy target
}

TEST(ArmIkIntegrator, stays_finite_and_damped_through_a_stretched_elbow) {
    // q4 = −π/2 is full extension: the wrist's reach direction is singular.
    const ArmModel m = model();
    ArmIkIntegrator ik(m);
    JointVector q;
    q << 0.1, 0.5, 0.0, -1.2, 0.0;
    ik.reset(q);
    bool damped = false;
    for (int k = 0; k < 400; ++k) {
        JointVector target = q;
        target[kElbowFlexion] = -1.2 - 0.5 * std::min(1.0, k / 200.0);  // drive to −1.7 (beyond the limit)
        const IkFlags f = ik.step(forwardKinematics(m, target).T_s0_w(), Twist::Zero(), 0.01);
        damped = damped || (f & kIkDamped) != 0;
        ASSERT_TRUE(ik.joints().allFinite());
        ASSERT_LT(ik.joints().cwiseAbs().maxCoeff(), EIGEN_PI / 2 + 1e-9);
    }
    EXPECT_TRUE(damped);
    EXPECT_NEAR(ik.joints()[kElbowFlexion], -EIGEN_PI / 2, 0.05);
}

TEST(ArmIkIntegrator, rejects_invalid_steps_with_a_flag) {
    ArmIkIntegrator ik(model());
    EXPECT_EQ(ik.step(Eigen::Isometry3d::Identity(), Twist::Zero(), 0.0), kIkInvalidInput);
    Twist bad = Twist::Zero();
    bad[0] = std::nan("");
    EXPECT_EQ(ik.step(Eigen::Isometry3d::Identity(), bad, 0.01), kIkInvalidInput);
    EXPECT_TRUE(ik.joints().isZero());
}
