// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// OpenSim files of a reconstructed session (docs/exports.md states the
// mapping and the frames):
//  - .mot  joint angles in degrees under the Rajagopal et al. 2015 full-body
//          model's upper-limb coordinate names (arm_flex_r, arm_add_r,
//          arm_rot_r, elbow_flex_r, pro_sup_r; _l for a left arm);
//  - .sto  OpenSense orientations (DataType=Quaternion, w,x,y,z per cell) of
//          the shoulder MARG (torso_imu) and the upper-arm sensor
//          (humerus_r_imu / humerus_l_imu), plus the one-row calibration file
//          at the reference pose;
//  - .trc  shoulder, elbow and wrist centres in millimetres.
// Positions and orientations are in OpenSim's ground convention (X forward,
// Y up, Z to the patient's right; openSimGroundFromRobot), origin at the
// robot base, so OpenSense needs no sensor_to_opensim_rotations.
// Missing samples (ExportSeries::Row::valid == false) stay as rows: "NaN" in
// .mot, "NaN,NaN,NaN,NaN" in .sto, empty fields in .trc (OpenSim's marker
// reader takes blanks as missing markers).
#include "core/export/export_data.h"

#include <filesystem>
#include <string>

namespace armrehab::core {

/// One OpenSim coordinate written from a joint of Table 1:
/// value_deg = sign · q_deg + offset_deg.
struct OpenSimCoordinateMap {
    const char* stem;  ///< name without the side suffix, e.g. "arm_flex"
    int joint;         ///< 0..4 = q1..q5
    double sign;
    double offsetDeg;
};

/// The five coordinates in file column order.
const std::array<OpenSimCoordinateMap, kArmDof>& openSimCoordinateMap();
/// e.g. "elbow_flex_r".
std::string openSimCoordinateName(const OpenSimCoordinateMap& c, ArmSide side);
/// Table 1 joints → the coordinates of openSimCoordinateMap(), degrees.
std::array<double, kArmDof> openSimCoordinatesDeg(const JointVector& qRad);

/// R_G_r: rotation from the robot frame into OpenSim's ground frame G —
/// Y up (the robot's z), X forward (the forearm's direction in the reference
/// pose, −z of s0, made horizontal), Z = X × Y to the patient's right.
Eigen::Matrix3d openSimGroundFromRobot(const ExportSeries& series);

/// Each writer needs session.series and throws std::invalid_argument
/// ("<file>: expected a reconstructed time series, got none") without it,
/// std::runtime_error naming the file when it cannot be written.
/// @return the number of data rows written.
std::size_t writeOpenSimMot(const std::filesystem::path& file, const ExportSession& session);
/// Writes `file` and, when `calibrationFile` is not empty, the one-row file
/// of the reference pose for OpenSense's IMU placer.
std::size_t writeOpenSimSto(const std::filesystem::path& file, const ExportSession& session,
                            const std::filesystem::path& calibrationFile = {});
std::size_t writeOpenSimTrc(const std::filesystem::path& file, const ExportSession& session);

/// OpenSense's sensor column names for a side: {"torso_imu", "humerus_r_imu"}.
std::array<std::string, 2> openSenseSensorNames(ArmSide side);
/// The .trc marker names for a side: {"r_shoulder_jc", "r_elbow_jc", "r_wrist_jc"}.
std::array<std::string, 3> trcMarkerNames(ArmSide side);

}  // namespace armrehab::core
