// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The 5-DoF human arm of the paper (Bertomeu-Motos et al. 2015, Table 1):
// a constant model (segment lengths, joint limits) plus free functions for
// forward kinematics, the geometric Jacobian and the closed-form inverse
// kinematics of the spherical-joint method (Eqs. 19–26).
//
// Frames (docs/conventions.md): s0 is the shoulder/DH base frame, frame i is
// DH frame i; the elbow frame e is frame 3 and the wrist frame w is frame 5.
// At q = 0 the upper arm points along −y of s0 and the forearm along −z.
// Standard DH: T_{i−1,i} = Rot_z(θ_i) Trans_z(d_i) Trans_x(a_i) Rot_x(α_i).
// All angles in radians, lengths in metres. The model is the right arm; left
// arms are mirrored into it first (core/kinematics/arm_side.h).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace armrehab::core {

inline constexpr int kArmDof = 5;
using JointVector = Eigen::Matrix<double, kArmDof, 1>;
/// Rows 0–2: linear velocity of the wrist origin; rows 3–5: angular velocity
/// of the wrist frame; both expressed in s0. Columns: joints q1..q5.
using ArmJacobian = Eigen::Matrix<double, 6, kArmDof>;

/// Joint index, for readable code: q[kElbowFlexion].
enum JointIndex : int {
    kShoulderAbduction = 0,  ///< q1
    kShoulderFlexion = 1,    ///< q2
    kShoulderRotation = 2,   ///< q3
    kElbowFlexion = 3,       ///< q4 (0 = 90° between upper arm and forearm)
    kForearmPronation = 4,   ///< q5
};

/// Box limits on the joints, radians.
struct JointLimits {
    JointVector lowerRad = JointVector::Constant(-EIGEN_PI / 2.0);
    JointVector upperRad = JointVector::Constant(EIGEN_PI / 2.0);

    /// The paper's validity domain [−π/2, π/2] for every joint, which also
    /// selects the one anatomical solution of the closed-form IK.
    static JointLimits paper() { return {}; }
    bool contains(const JointVector& q, double toleranceRad = 1e-9) const;
    JointVector clamp(const JointVector& q) const;
};

/// One row of the DH table.
struct DhRow {
    double thetaOffsetRad;  ///< θ_i = thetaOffsetRad + q_i
    double dM;
    double aM;
    double alphaRad;
};

/// The constant arm model.
struct ArmModel {
    double upperArmLengthM = 0.32;  ///< l_u: acromion to radial head, (0.15, 0.60) m
    double forearmLengthM = 0.25;   ///< l_f: radial head to radial styloid, (0.12, 0.50) m
    JointLimits limits = JointLimits::paper();

    /// @throws std::invalid_argument "expected upper-arm length in (0.15, 0.60) m, got …"
    void validate() const;
    /// Table 1 with this model's lengths.
    std::array<DhRow, kArmDof> dhTable() const;
};

/// T_{i−1,i} for one DH row at joint value q (radians).
Eigen::Isometry3d dhTransform(const DhRow& row, double qRad);

/// Workspace of forward kinematics: poses of all DH frames in s0.
struct ArmKinematics {
    /// T_s0_i for i = 0..5 (index 0 is the identity).
    std::array<Eigen::Isometry3d, kArmDof + 1> T_s0_i;

    const Eigen::Isometry3d& T_s0_e() const { return T_s0_i[3]; }  ///< elbow = DH frame 3
    const Eigen::Isometry3d& T_s0_w() const { return T_s0_i[5]; }  ///< wrist = DH frame 5
};

/// Forward kinematics into a caller-owned workspace (no allocation).
void forwardKinematics(const ArmModel& model, const JointVector& q, ArmKinematics& out);
ArmKinematics forwardKinematics(const ArmModel& model, const JointVector& q);

/// Geometric Jacobian of the wrist frame, from a workspace filled by
/// forwardKinematics() for the same q.
ArmJacobian geometricJacobian(const ArmKinematics& kinematics);

/// Result of the closed-form inverse kinematics.
struct ArmIkResult {
    JointVector qRad = JointVector::Zero();
    bool withinLimits = false;  ///< the chosen branch satisfies model.limits
    /// Orientation the 5-DoF chain could not reproduce: angle (rad) of
    /// R_s0_w(q)ᵀ · R_s0_w(measured). Zero for consistent inputs.
    double wristOrientationResidualRad = 0.0;
    /// |measured wrist position − FK(q) wrist position| in metres.
    double wristPositionResidualM = 0.0;
};

/// Shoulder angles q1..q3 from the rotation of the elbow frame in s0 by the
/// spherical-joint method (Eqs. 20–22). Returns the branch with cos q2 ≥ 0
/// (Eq. 21), which is the one inside the paper's limits.
Eigen::Vector3d shoulderAnglesFromElbowRotation(const Eigen::Matrix3d& R_s0_e);

/// Closed-form IK (Eqs. 19–26, with q4 signed from the wrist position in the
/// elbow frame and q5 derived from Table 1 — Eq. 25 of the paper is not a
/// rotation): q1..q3 from R_s0_e, q4 from the wrist position in e, q5 from the
/// wrist orientation relative to DH frame 4.
/// @param R_s0_e  elbow orientation in s0 (e.g. from the upper-arm accelerometer)
/// @param T_s0_w  wrist pose in s0 (from the robot and the shoulder pose)
ArmIkResult inverseKinematics(const ArmModel& model, const Eigen::Matrix3d& R_s0_e,
                              const Eigen::Isometry3d& T_s0_w);

/// Orientation error vector between two rotations, as the axis·angle of
/// R_desired · R_actualᵀ expressed in the common (left) frame (rad).
Eigen::Vector3d orientationError(const Eigen::Matrix3d& R_desired, const Eigen::Matrix3d& R_actual);

}  // namespace armrehab::core
