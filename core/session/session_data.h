// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// In-memory form of a recorded session (../shared/spec/session-format.md):
// the facts of meta.json and the three sample streams. Frames and units as in
// docs/conventions.md; times in seconds on the session clock.

#include "core/kinematics/arm_side.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string>
#include <vector>

namespace armrehab::core {

/// One sample of robot.csv: pose T_r_ee of the end effector in the robot frame.
struct RobotSample {
    double t = 0.0;                                             ///< s
    Eigen::Vector3d p_r_ee = Eigen::Vector3d::Zero();           ///< m, in r
    Eigen::Quaterniond q_r_ee = Eigen::Quaterniond::Identity(); ///< unit, ee → r

    [[nodiscard]] Eigen::Isometry3d T_r_ee() const {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = q_r_ee.toRotationMatrix();
        T.translation() = p_r_ee;
        return T;
    }
};

/// One sample of arm_acc.csv: specific force in the accelerometer frame acc.
struct AccSample {
    double t = 0.0;                                     ///< s
    Eigen::Vector3d accMPerS2 = Eigen::Vector3d::Zero();  ///< m/s², in acc
};

/// One sample of shoulder_marg.csv, all in the MARG frame m.
struct MargSample {
    double t = 0.0;                                       ///< s
    Eigen::Vector3d accMPerS2 = Eigen::Vector3d::Zero();  ///< specific force, m/s²
    Eigen::Vector3d gyrRadPerS = Eigen::Vector3d::Zero(); ///< angular rate, rad/s
    Eigen::Vector3d magUT = Eigen::Vector3d::Zero();      ///< magnetic field, µT
};

/// A closed time interval on the session clock, tStartS < tEndS.
struct TimeInterval {
    double tStartS = 0.0;
    double tEndS = 0.0;
    [[nodiscard]] bool contains(double t) const noexcept { return t >= tStartS && t <= tEndS; }
    [[nodiscard]] double durationS() const noexcept { return tEndS - tStartS; }
};

/// meta.json `exercise` (optional in the contract).
struct ExerciseInfo {
    std::string kind = "roulette";                     ///< activity; "roulette" is the paper's
    Eigen::Vector3d center_r = Eigen::Vector3d::Zero();  ///< roulette centre in r, m
    double radiusM = 0.0;                              ///< circle radius, m (> 0 for roulette)
    int targets = 0;                                   ///< points on the circle
    int movements = 0;                                 ///< centre→target→centre movements
    double startS = 0.0;                               ///< when the activity starts, s
};

/// meta.json `marg_calibration` (optional): the sensor calibration the session
/// was taken with. Calibrated values: m = magSoftIron · (m_raw − magHardIronUT),
/// ω = ω_raw − gyroBiasRadPerS (all in the MARG frame m). Each part optional.
struct MargCalibrationInfo {
    std::optional<Eigen::Vector3d> magHardIronUT;   ///< µT, in m
    std::optional<Eigen::Matrix3d> magSoftIron;     ///< dimensionless, invertible
    std::optional<Eigen::Vector3d> gyroBiasRadPerS; ///< rad/s, in m
};

/// meta.json. Rotations are exact rotations (the reader re-orthonormalises
/// them after checking), T_ee_w is rigid.
struct SessionMeta {
    double upperArmLengthM = 0.32;  ///< l_u, m
    double forearmLengthM = 0.25;   ///< l_f, m
    ArmSide side = ArmSide::Right;
    Eigen::Isometry3d T_ee_w = Eigen::Isometry3d::Identity();  ///< wrist pose in ee
    Eigen::Matrix3d R_e_acc = Eigen::Matrix3d::Identity();     ///< accelerometer mounting in e
    TimeInterval margDock;                                     ///< MARG still on the dock
    Eigen::Matrix3d R_r_m_dock = Eigen::Matrix3d::Identity();  ///< MARG orientation while docked
    TimeInterval referencePose;                                ///< patient holds q = 0
    Eigen::Matrix3d R_r_s0_ref = Eigen::Matrix3d::Identity();  ///< shoulder frame during it
    /// reference_pose.q_rad: the posture actually held (rad); absent means q = 0.
    std::optional<Eigen::Matrix<double, 5, 1>> referenceQRad;
    /// mag_rotation: the MARG turned by hand through many orientations (before the dock).
    std::optional<TimeInterval> magRotation;
    std::optional<MargCalibrationInfo> margCalibration;
    std::optional<ExerciseInfo> exercise;
};

/// A whole session: meta plus the three streams, each strictly increasing in t.
struct SessionData {
    SessionMeta meta;
    std::vector<RobotSample> robot;
    std::vector<AccSample> armAcc;
    std::vector<MargSample> shoulderMarg;
};

}  // namespace armrehab::core
