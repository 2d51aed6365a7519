// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/orientation/orientation_error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace armrehab::core {

OrientationErrorRad orientationError(const Eigen::Quaterniond& q_E_s_est, const Eigen::Quaterniond& q_E_s_ref) {
    const Eigen::Quaterniond e = q_E_s_est * q_E_s_ref.conjugate();
    const double w = std::abs(e.w());
    const double z = std::abs(e.z());
    OrientationErrorRad out;
    out.totalRad = 2.0 * std::acos(std::min(1.0, w));
    // atan2 instead of atan(z/w): well defined for w = 0 (a 180° heading error).
    out.headingRad = 2.0 * std::atan2(z, w);
    out.inclinationRad = 2.0 * std::acos(std::min(1.0, std::sqrt(w * w + z * z)));
    return out;
}

void OrientationRmse::add(const OrientationErrorRad& e) {
    m_sumTotal2 += e.totalRad * e.totalRad;
    m_sumHeading2 += e.headingRad * e.headingRad;
    m_sumInclination2 += e.inclinationRad * e.inclinationRad;
    ++m_count;
}

bool OrientationRmse::add(const Eigen::Quaterniond& q_E_s_est, const Eigen::Quaterniond& q_E_s_ref) {
    if (!q_E_s_ref.coeffs().allFinite()) return false;
    if (!q_E_s_est.coeffs().allFinite()) {
        // A failed estimate counts as the worst error rather than vanishing from the statistic.
        add(OrientationErrorRad{std::numbers::pi, std::numbers::pi, std::numbers::pi});
        return true;
    }
    add(orientationError(q_E_s_est, q_E_s_ref));
    return true;
}

namespace {
double rmsDeg(double sum2, std::size_t n) {
    if (n == 0) return std::numeric_limits<double>::quiet_NaN();
    return std::sqrt(sum2 / static_cast<double>(n)) * 180.0 / std::numbers::pi;
}
}  // namespace

double OrientationRmse::totalDeg() const { return rmsDeg(m_sumTotal2, m_count); }
double OrientationRmse::headingDeg() const { return rmsDeg(m_sumHeading2, m_count); }
double OrientationRmse::inclinationDeg() const { return rmsDeg(m_sumInclination2, m_count); }

}  // namespace armrehab::core
