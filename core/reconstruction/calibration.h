// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Calibration of one session from its dock and reference-pose intervals
// (paper Eqs. 11–12 and 17, plus a refinement of the accelerometer mounting).
//
//  * Dock (meta.json `marg_dock`): the MARG lies still with the known
//    orientation R_r_m, so the filter's Earth frame E is tied to the robot:
//    R_r_E = R_r_m(dock) · R_E_m(dock)ᵀ                          (Eq. 11)
//  * Reference pose (meta.json `reference_pose`, q = 0, shoulder frame at
//    the known R_r_s0): the MARG-to-shoulder mounting follows,
//    R_m_s0 = (R_r_E · R_E_m(ref))ᵀ · R_r_s0                      (Eq. 17)
//    and the reference shoulder position from the wrist:
//    p_s = p_w − R_r_s0 · p_w_s0(q = 0).
//  * Accelerometer mounting: meta.json gives R_e_acc as mounted, which is
//    never exact (a 2–3° tilt costs over a centimetre at the shoulder). In
//    the reference pose the elbow frame is known, R_r_e = R_r_s0 · R_s0_e(0),
//    so the mean specific force must point along R_r_eᵀ·up in e. The smallest
//    rotation that makes the mounted R_e_acc agree is applied. (The rotation
//    about the vertical is not observable from one pose and stays as given.)
//  * A reference posture other than q = 0 (meta.json reference_pose.q_rad):
//    every "q = 0" above becomes q_ref (shoulder position and elbow frame from
//    FK at q_ref); R_r_s0 is the shoulder frame's orientation either way.

#include "core/reconstruction/arm_solver.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/session/session_data.h"

#include <limits>
#include <span>
#include <string>

namespace armrehab::core {

struct CalibrationInputs {
    Eigen::Quaterniond q_E_m_dock = Eigen::Quaterniond::Identity();  ///< filter output at the end of the dock interval
    Eigen::Matrix3d R_r_m_dock = Eigen::Matrix3d::Identity();         ///< meta.json marg_dock.R_r_m
    Eigen::Quaterniond q_E_m_ref = Eigen::Quaterniond::Identity();    ///< mean filter output over the reference pose
    Eigen::Matrix3d R_r_s0_ref = Eigen::Matrix3d::Identity();         ///< meta.json reference_pose.R_r_s0
    Eigen::Vector3d accMeanRef = Eigen::Vector3d::Zero();             ///< mean upper-arm specific force over the reference pose (acc frame)
    Eigen::Isometry3d T_r_ee_ref = Eigen::Isometry3d::Identity();     ///< mean handle pose over the reference pose
    /// Posture held during the reference pose (meta.json reference_pose.q_rad), rad.
    JointVector qRef = JointVector::Zero();
    bool refineAccMounting = true;
};

/// The sensor calibration applied to the shoulder MARG's raw samples, and
/// where it came from (reported in `rom` quality and the `reconstruct` summary).
struct MargSensorCalibration {
    Eigen::Vector3d magHardIronUT = Eigen::Vector3d::Zero();
    Eigen::Matrix3d magSoftIron = Eigen::Matrix3d::Identity();
    Eigen::Vector3d gyroBiasRadPerS = Eigen::Vector3d::Zero();
    /// "marg_calibration", "mag_rotation" (ellipsoid fit) or "none" (the filter's own).
    std::string magSource = "none";
    /// "marg_calibration", "dock" (mean rate at rest on the dock) or "none".
    std::string gyroSource = "none";
    /// Of the mag_rotation fit, when one was tried (else NaN / empty).
    double magFitResidual = std::numeric_limits<double>::quiet_NaN();
    double magFitCoverage = std::numeric_limits<double>::quiet_NaN();
    double magFieldStrengthUT = std::numeric_limits<double>::quiet_NaN();
    /// Why the mag_rotation fit was refused (then magSource is "none"); empty otherwise.
    std::string magFitRefusal;
    /// Field strength after calibration at the reference pose, µT.
    double referenceFieldUT = std::numeric_limits<double>::quiet_NaN();

    [[nodiscard]] MargSample apply(const MargSample& raw) const {
        MargSample s = raw;
        s.magUT = magSoftIron * (raw.magUT - magHardIronUT);
        s.gyrRadPerS = raw.gyrRadPerS - gyroBiasRadPerS;
        return s;
    }
};

struct Calibration {
    Eigen::Matrix3d R_r_E = Eigen::Matrix3d::Identity();   ///< robot ← filter Earth frame
    Eigen::Matrix3d R_m_s0 = Eigen::Matrix3d::Identity();  ///< shoulder frame in the MARG frame
    Eigen::Matrix3d R_e_acc = Eigen::Matrix3d::Identity(); ///< accelerometer mounting, refined
    Eigen::Vector3d p_s_ref_r = Eigen::Vector3d::Zero();   ///< shoulder position in the reference pose, m
    double accMountingCorrectionRad = 0.0;  ///< angle of the mounting refinement
    /// Angle between the measured gravity and the one q = 0 predicts, before
    /// refinement (rad): a large value means the reference posture was not held.
    double referenceGravityMismatchRad = 0.0;
    /// The MARG's sensor calibration used (default filter only).
    MargSensorCalibration sensor;

    /// R_r_s0 at any time from the filter's orientation (Eqs. 12 and 17).
    Eigen::Matrix3d shoulderOrientation(const Eigen::Quaterniond& q_E_m) const {
        return R_r_E * q_E_m.toRotationMatrix() * R_m_s0;
    }
};

/// @throws std::invalid_argument if an input is not finite or the mean
///         accelerometer reading is zero ("expected a non-zero mean specific force …").
Calibration calibrate(const ArmGeometry& nominal, const CalibrationInputs& inputs);

/// Chordal mean of unit quaternions (sign-aligned to the first). Empty → identity.
Eigen::Quaterniond meanQuaternion(std::span<const Eigen::Quaterniond> quaternions);

}  // namespace armrehab::core
