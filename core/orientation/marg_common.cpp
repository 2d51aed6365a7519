// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/orientation/marg_common.h"

#include <cmath>
#include <numbers>

namespace armrehab::core {

Eigen::Quaterniond q_ENU_NWU() {
    const double half = std::numbers::pi / 4.0;
    return {std::cos(half), 0.0, 0.0, std::sin(half)};
}

std::optional<Eigen::Quaterniond> alignFromAccMag_NWU(const Eigen::Vector3d& accMPerS2,
                                                       const Eigen::Vector3d& magUT) {
    if (!accMPerS2.allFinite() || !magUT.allFinite()) return std::nullopt;
    const double accNorm = accMPerS2.norm();
    const double magNorm = magUT.norm();
    if (accNorm <= 0.0 || magNorm <= 0.0) return std::nullopt;
    // Rows of R_NWU_s are the Earth axes expressed in the sensor frame.
    const Eigen::Vector3d up = accMPerS2 / accNorm;
    const Eigen::Vector3d horizontal = magUT - magUT.dot(up) * up;
    // Degenerate when the field is (almost) vertical: no heading information.
    if (horizontal.norm() <= 1e-9 * magNorm) return std::nullopt;
    const Eigen::Vector3d north = horizontal.normalized();
    const Eigen::Vector3d west = up.cross(north);
    Eigen::Matrix3d R_NWU_s;
    R_NWU_s.row(0) = north;
    R_NWU_s.row(1) = west;
    R_NWU_s.row(2) = up;
    Eigen::Quaterniond q(R_NWU_s);
    q.normalize();
    if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // canonical sign, harmless
    return q;
}

MargFlags checkMargStep(const Eigen::Vector3d& gyrRadPerS, double dtS) {
    if (!std::isfinite(dtS) || dtS <= 0.0) return kMargInvalidDt;
    if (!gyrRadPerS.allFinite()) return kMargInvalidGyr;
    return kMargOk;
}

}  // namespace armrehab::core
