// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Exact synthetic arm poses from forward kinematics, for the reconstruction tests.
#include "core/kinematics/arm_model.h"
#include "core/reconstruction/arm_solver.h"

#include <random>

namespace armrehab::test {

inline Eigen::Matrix3d randomRotation(std::mt19937& rng, double maxAngleRad) {
    std::normal_distribution<double> n(0.0, 1.0);
    std::uniform_real_distribution<double> u(-maxAngleRad, maxAngleRad);
    return Eigen::AngleAxisd(u(rng), Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized()).toRotationMatrix();
}

/// A right arm in a plausible pose at the robot: joints, shoulder pose and the
/// sensor readings they imply.
struct SyntheticArm {
    core::ArmGeometry geometry;
    core::JointVector q;
    Eigen::Isometry3d T_r_s0 = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d T_r_e = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d T_r_w = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d T_r_ee = Eigen::Isometry3d::Identity();
    Eigen::Vector3d specAcc = Eigen::Vector3d::Zero();  ///< upper-arm accelerometer at rest
};

inline SyntheticArm makeArm(const core::ArmGeometry& geometry, const core::JointVector& q,
                            const Eigen::Isometry3d& T_r_s0) {
    SyntheticArm a;
    a.geometry = geometry;
    a.q = q;
    a.T_r_s0 = T_r_s0;
    const core::ArmKinematics k = core::forwardKinematics(geometry.model, q);
    a.T_r_e = T_r_s0 * k.T_s0_e();
    a.T_r_w = T_r_s0 * k.T_s0_w();
    a.T_r_ee = a.T_r_w * geometry.T_ee_w.inverse();
    const Eigen::Matrix3d R_r_acc = a.T_r_e.linear() * geometry.R_e_acc;
    a.specAcc = R_r_acc.transpose() * Eigen::Vector3d(0.0, 0.0, 9.81);
    return a;
}

/// Shoulder frame of a patient sitting at the robot: s0's y axis up, z axis
/// pointing back towards the patient (so the forearm at q = 0 points at the
/// robot, +y of r), plus a small random tilt.
inline Eigen::Isometry3d seatedShoulder(std::mt19937& rng, double tiltRad) {
    Eigen::Matrix3d R;
    // columns: x_s0 = +x_r (lateral, right), y_s0 = +z_r (up), z_s0 = −y_r (back)
    R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = randomRotation(rng, tiltRad) * R;
    T.translation() = Eigen::Vector3d(0.18, 0.05, 0.42);
    return T;
}

inline core::JointVector randomWorkingJoints(std::mt19937& rng) {
    // The roulette workspace: arm forward and down, elbow between 90° and 150°.
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    core::JointVector q;
    q << 0.4 * u(rng), 0.5 + 0.4 * u(rng), 0.5 * u(rng), -0.4 + 0.4 * u(rng), 0.6 * u(rng);
    return q;
}

}  // namespace armrehab::test
