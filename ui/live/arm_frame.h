// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What every live screen shows of one reconstructed instant: produced by
// LiveFeed, consumed by the 3D view, the live plots and the compensation
// alerts (header only, so a feature library needs no more than core).

#include "core/kinematics/arm_model.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace armrehab::ui {

/// One reconstructed instant, in the robot frame (m, rad).
struct ArmFrame {
    double tS = 0.0;
    Eigen::Vector3d shoulder_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d elbow_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d wrist_r = Eigen::Vector3d::Zero();
    /// Robot handle (end effector) position: the hand, m.
    Eigen::Vector3d handle_r = Eigen::Vector3d::Zero();
    /// Shoulder (frame s0) orientation in r.
    Eigen::Quaterniond q_r_s0 = Eigen::Quaterniond::Identity();
    /// The shoulder's calibrated reference position (end of the reference pose), m.
    Eigen::Vector3d referenceShoulder_r = Eigen::Vector3d::Zero();
    core::JointVector qRad = core::JointVector::Zero();
    double shoulderDisplacementM = 0.0;  ///< |shoulder_r - referenceShoulder_r|, m
    bool valid = false;
};

}  // namespace armrehab::ui
