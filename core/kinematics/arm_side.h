// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Left arms as mirror images of right arms (docs/conventions.md, "Left arms").
//
// The paper models a right arm. A left arm is processed as its mirror image
// through the robot's y–z plane, M = diag(-1, 1, 1) in frame r. Every frame
// attached to a left arm or its sensors is the mirror conjugate of its
// right-arm twin (R ↦ M R M keeps it right-handed). Mirroring is an
// involution: applying it twice gives back the input exactly.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <string_view>

namespace armrehab::core {

enum class ArmSide { Right, Left };

/// "right" / "left" (the meta.json spelling).
std::string_view toString(ArmSide side) noexcept;
/// Parses "right" / "left"; std::nullopt for anything else.
std::optional<ArmSide> armSideFromString(std::string_view text) noexcept;

/// The mirror matrix M = diag(-1, 1, 1).
inline Eigen::Matrix3d mirrorMatrix() { return Eigen::Vector3d(-1.0, 1.0, 1.0).asDiagonal(); }

/// A position (or any polar vector: accelerometer, magnetometer reading): M p.
inline Eigen::Vector3d mirrorVector(const Eigen::Vector3d& p) { return {-p.x(), p.y(), p.z()}; }

/// An axial vector (gyroscope reading, angular velocity): −M ω.
inline Eigen::Vector3d mirrorAxialVector(const Eigen::Vector3d& w) { return {w.x(), -w.y(), -w.z()}; }

/// A rotation between two mirrored frames: M R M.
inline Eigen::Matrix3d mirrorRotation(const Eigen::Matrix3d& R) {
    const Eigen::Matrix3d M = mirrorMatrix();
    return M * R * M;
}

/// A quaternion between two mirrored frames: the quaternion of M R M,
/// which is (w, x, −y, −z).
inline Eigen::Quaterniond mirrorQuaternion(const Eigen::Quaterniond& q) {
    return Eigen::Quaterniond(q.w(), q.x(), -q.y(), -q.z());
}

/// A rigid transform between two mirrored frames: (M R M, M p).
inline Eigen::Isometry3d mirrorTransform(const Eigen::Isometry3d& T) {
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.linear() = mirrorRotation(T.linear());
    out.translation() = mirrorVector(T.translation());
    return out;
}

}  // namespace armrehab::core
