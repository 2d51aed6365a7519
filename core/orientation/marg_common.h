// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shared pieces of the MARG orientation filters: Earth frames, the
// single-sample initial alignment and per-update status flags.
// Frames and quaternion conventions: docs/conventions.md, docs/orientation.md.

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>

namespace armrehab::core {

/// Per-update status flags of the MARG filters (bitwise OR of MargFlag values).
/// Real-time paths report these instead of throwing.
using MargFlags = std::uint32_t;

/// Bits of MargFlags.
enum MargFlag : MargFlags {
    kMargOk = 0,
    kMargInvalidDt = 1U << 0,       ///< dt not finite or ≤ 0: the sample was ignored
    kMargInvalidGyr = 1U << 1,      ///< gyroscope not finite: the sample was ignored
    kMargAccUnused = 1U << 2,       ///< accelerometer zero or not finite: no inclination correction
    kMargMagUnused = 1U << 3,       ///< magnetometer zero, not finite or parallel to gravity: no heading correction
    kMargRest = 1U << 4,            ///< rest detected (default filter): gyroscope bias being learned
    kMargMagDisturbed = 1U << 5,    ///< magnetic disturbance detected (default filter)
    kMargMagRejected = 1U << 6,     ///< heading correction suppressed because of the disturbance
    kMargMagNewReference = 1U << 7, ///< a new magnetic reference field was accepted at this sample
};

/// Whether one filter step can run: kMargOk, or kMargInvalidDt (dt not finite
/// or ≤ 0) / kMargInvalidGyr (gyroscope not finite), in which case the sample
/// is ignored. Shared by every MARG filter so they treat bad input alike.
MargFlags checkMargStep(const Eigen::Vector3d& gyrRadPerS, double dtS);

/// Rotation of Madgwick's North–West–Up Earth frame into East–North–Up: +90° about z,
/// `v_ENU = q_ENU_NWU ⊗ v_NWU ⊗ q_ENU_NWU*` (North = x_NWU = y_ENU, West = y_NWU = −x_ENU).
Eigen::Quaterniond q_ENU_NWU();

/// Orientation q_NWU_s (sensor to North–West–Up) from one accelerometer and one
/// magnetometer sample: the specific force `accMPerS2` (sensor frame, any unit)
/// maps to +z (up) and the part of `magUT` orthogonal to it maps to +x (north).
/// @returns std::nullopt when either vector is zero or not finite, or when they are parallel.
std::optional<Eigen::Quaterniond> alignFromAccMag_NWU(const Eigen::Vector3d& accMPerS2,
                                                       const Eigen::Vector3d& magUT);

}  // namespace armrehab::core
