// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/reconstruction/arm_solver.h"

#include <algorithm>
#include <cmath>

namespace armrehab::core {
namespace {

/// Below this (relative) sensitivity of the plane constraint to the rotation
/// about the vertical, the elbow orientation is reported ill-conditioned:
/// sin of ~3° between the forearm and the vertical / the arm plane normal.
constexpr double kConditionThreshold = 0.05;

/// Metres of shoulder-prediction distance one radian of wrist-orientation
/// residual is worth when choosing between the elbow solutions: about the
/// lever arm of the upper arm, so both terms measure centimetres at the shoulder.
constexpr double kResidualWeightM = 0.3;
/// Metres of cost per radian outside the joint limits: decisive.
constexpr double kLimitWeightMPerRad = 1.0;

Eigen::Matrix3d rotZ(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

}  // namespace

Eigen::Matrix3d minimalRotation(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    const Eigen::Vector3d a = from.normalized(), b = to.normalized();
    const Eigen::Vector3d v = a.cross(b);
    const double c = a.dot(b);
    const double s2 = v.squaredNorm();
    if (s2 < 1e-24) {
        if (c > 0) return Eigen::Matrix3d::Identity();
        // Antiparallel: half turn about any axis perpendicular to `a`.
        Eigen::Vector3d axis = a.cross(Eigen::Vector3d::UnitX());
        if (axis.squaredNorm() < 1e-6) axis = a.cross(Eigen::Vector3d::UnitY());
        return Eigen::AngleAxisd(EIGEN_PI, axis.normalized()).toRotationMatrix();
    }
    Eigen::Matrix3d M;
    M << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    // Eq. 5: I + M + M² (1 − cos θ) / sin² θ.
    return Eigen::Matrix3d::Identity() + M + M * M * ((1.0 - c) / s2);
}

ArmSolveFlags elbowOrientationCandidates(const Eigen::Vector3d& up_e, const Eigen::Vector3d& p_e_r,
                                         const Eigen::Vector3d& p_w_r, Eigen::Matrix3d& candidateA,
                                         Eigen::Matrix3d& candidateB) {
    ArmSolveFlags flags = kArmSolveOk;
    const double n = up_e.norm();
    if (!(n > 1e-9) || !up_e.allFinite()) {
        candidateA = candidateB = Eigen::Matrix3d::Identity();
        return kArmSolveNoGravity;
    }
    // R0 maps the measured up direction onto z of r; any R_r_e = Rz(ψ)·R0 agrees
    // with the accelerometer. ψ is fixed by z_e ⊥ (p_w − p_e): the wrist lies in
    // the elbow frame's x–y plane (Table 1: p_w_e = l_f (cos q4, sin q4, 0)).
    const Eigen::Matrix3d R0 = minimalRotation(up_e / n, Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d v = R0.col(2);  // z_e before the rotation about the vertical
    const Eigen::Vector3d d = (p_w_r - p_e_r).normalized();
    // (Rz(ψ) v) · d = A cos ψ + B sin ψ + C = 0
    const double A = v.x() * d.x() + v.y() * d.y();
    const double B = v.x() * d.y() - v.y() * d.x();
    const double C = v.z() * d.z();
    const double R = std::hypot(A, B);
    if (R < kConditionThreshold) flags |= kArmSolveIllConditioned;
    if (R < 1e-12) {
        candidateA = candidateB = R0;
        return flags;
    }
    const double phi = std::atan2(B, A);
    double cosArg = -C / R;
    if (std::abs(cosArg) > 1.0) {
        flags |= kArmSolveNoExactPlaneSolution;
        cosArg = std::clamp(cosArg, -1.0, 1.0);
    }
    const double delta = std::acos(cosArg);
    candidateA = rotZ(phi + delta) * R0;
    candidateB = rotZ(phi - delta) * R0;
    return flags;
}

ArmPoseEstimate solveArmClosedForm(const ArmGeometry& geometry, const Eigen::Isometry3d& T_r_ee,
                                   const Eigen::Vector3d& spec_acc, const Eigen::Matrix3d& R_r_s0,
                                   const Eigen::Vector3d& p_s_predicted_r) {
    ArmPoseEstimate est;
    const double lu = geometry.model.upperArmLengthM;
    const double lf = geometry.model.forearmLengthM;
    est.T_r_w = T_r_ee * geometry.T_ee_w;
    est.p_e_r = est.T_r_w * Eigen::Vector3d(0.0, 0.0, -lf);
    est.R_r_s0 = R_r_s0;

    Eigen::Matrix3d candA, candB;
    est.flags = elbowOrientationCandidates(geometry.R_e_acc * spec_acc, est.p_e_r, est.T_r_w.translation(), candA,
                                           candB);
    const Eigen::Vector3d shoulder_e(0.0, lu, 0.0);
    // Choose between the two elbow orientations. Both agree with gravity and
    // the arm plane, but only the true one lets the 5-joint chain reproduce
    // the wrist orientation that the robot and the MARG report: the other one
    // turns the upper arm, and q5 alone cannot undo that. The residual decides;
    // near the double root (where the residuals meet) the shoulder nearer the
    // prediction does. Choosing by the prediction alone would let one wrong
    // choice at a branch crossing persist.
    const auto evaluate = [&](const Eigen::Matrix3d& R_r_e, Eigen::Vector3d& p_s, ArmIkResult& ik) {
        p_s = est.p_e_r + R_r_e * shoulder_e;
        Eigen::Isometry3d T_r_s0 = Eigen::Isometry3d::Identity();
        T_r_s0.linear() = R_r_s0;
        T_r_s0.translation() = p_s;
        ik = inverseKinematics(geometry.model, R_r_s0.transpose() * R_r_e, T_r_s0.inverse() * est.T_r_w);
        // Near the reference posture the other solution is the arm turned half
        // a turn about its own axis with the elbow bent backwards: the same
        // shoulder and wrist, told apart only by the anatomical limits.
        const JointVector outside = (ik.qRad - geometry.model.limits.clamp(ik.qRad)).cwiseAbs();
        return ik.wristOrientationResidualRad * kResidualWeightM + (p_s - p_s_predicted_r).norm() +
               kLimitWeightMPerRad * outside.sum();
    };
    Eigen::Vector3d sA, sB;
    ArmIkResult ikA, ikB;
    const double costA = evaluate(candA, sA, ikA);
    const double costB = evaluate(candB, sB, ikB);
    const bool pickA = costA <= costB;
    est.R_r_e = pickA ? candA : candB;
    est.p_s_r = pickA ? sA : sB;
    const ArmIkResult& ik = pickA ? ikA : ikB;
    est.qRad = ik.qRad;
    est.wristOrientationResidualRad = ik.wristOrientationResidualRad;
    if (!ik.withinLimits) est.flags |= kArmSolveOutsideLimits;
    return est;
}

}  // namespace armrehab::core
