// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Closed-form reconstruction of one instant (paper sections 2.3–2.6):
//
//  1. wrist pose from the robot:     T_r_w = T_r_ee · T_ee_w
//  2. elbow position (Eq. 13):       p_e = T_r_w · (0, 0, −l_f)
//  3. elbow orientation (Eqs. 3–10): the accelerometer gives the up direction
//     in the elbow frame; the rotation about the vertical is the one that puts
//     the wrist in the elbow frame's x–y plane (the arm plane). Of the two
//     solutions, the one with which the 5-joint chain reproduces the wrist
//     orientation is kept (the paper's cross-product rule needs the unknown
//     shoulder; this one uses the MARG instead), with the distance to a
//     predicted shoulder position as tie-breaker near the double root.
//  4. shoulder position (Eq. 16):    p_s = T_r_e · (0, l_u, 0)
//  5. joints (Eqs. 19–26):           from R_s0_e = R_r_s0ᵀ R_r_e (R_r_s0 from
//     the MARG, Eq. 17) and T_s0_w = T_r_s0⁻¹ T_r_w.
//
// Frames and units: docs/conventions.md. Per-sample function: never throws,
// reports problems in ArmSolveFlags.

#include "core/kinematics/arm_model.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>

namespace armrehab::core {

using ArmSolveFlags = std::uint32_t;
enum ArmSolveFlag : ArmSolveFlags {
    kArmSolveOk = 0,
    /// The accelerometer reading was zero or not finite: no elbow orientation.
    kArmSolveNoGravity = 1U << 0,
    /// The arm plane constraint barely depends on the rotation about the
    /// vertical (forearm near vertical, or arm plane near horizontal): the
    /// elbow orientation is poorly determined.
    kArmSolveIllConditioned = 1U << 1,
    /// No exact solution (noise): the nearest rotation about the vertical was used.
    kArmSolveNoExactPlaneSolution = 1U << 2,
    /// The joints fall outside the model's limits (reported, not clamped).
    kArmSolveOutsideLimits = 1U << 3,
};

/// The fixed geometry of one patient's set-up.
struct ArmGeometry {
    ArmModel model;
    Eigen::Isometry3d T_ee_w = Eigen::Isometry3d::Identity();  ///< wrist in the handle frame
    Eigen::Matrix3d R_e_acc = Eigen::Matrix3d::Identity();     ///< accelerometer mounting in e
};

/// Everything known about the arm at one instant, in the robot frame r.
struct ArmPoseEstimate {
    Eigen::Vector3d p_s_r = Eigen::Vector3d::Zero();  ///< shoulder position, m
    Eigen::Vector3d p_e_r = Eigen::Vector3d::Zero();  ///< elbow position, m
    Eigen::Isometry3d T_r_w = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d R_r_e = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d R_r_s0 = Eigen::Matrix3d::Identity();
    JointVector qRad = JointVector::Zero();
    /// Wrist orientation the chain could not reproduce with these joints (rad):
    /// MARG, accelerometer and robot disagreeing (noise, drift, a bad sample).
    double wristOrientationResidualRad = 0.0;
    ArmSolveFlags flags = kArmSolveOk;
};

/// Elbow orientation in r from the up direction measured in e (`up_e`, any
/// length > 0: the accelerometer's specific force rotated by R_e_acc, less
/// the sensor's own linear acceleration) and the elbow and wrist positions.
/// Writes the two candidates (equal when the solution is a double root) and
/// returns the flags.
ArmSolveFlags elbowOrientationCandidates(const Eigen::Vector3d& up_e, const Eigen::Vector3d& p_e_r,
                                         const Eigen::Vector3d& p_w_r, Eigen::Matrix3d& candidateA,
                                         Eigen::Matrix3d& candidateB);

/// Full closed-form step. `spec_acc` is the accelerometer reading (m/s², sensor
/// frame) with the sensor's linear acceleration already removed if known;
/// `p_s_predicted_r` selects between the two elbow solutions.
ArmPoseEstimate solveArmClosedForm(const ArmGeometry& geometry, const Eigen::Isometry3d& T_r_ee,
                                   const Eigen::Vector3d& spec_acc, const Eigen::Matrix3d& R_r_s0,
                                   const Eigen::Vector3d& p_s_predicted_r);

/// The minimal rotation that maps unit vector `from` onto unit vector `to`
/// (Eq. 5 of the paper, Rodrigues' formula; the antiparallel case picks any
/// perpendicular axis).
Eigen::Matrix3d minimalRotation(const Eigen::Vector3d& from, const Eigen::Vector3d& to);

}  // namespace armrehab::core
