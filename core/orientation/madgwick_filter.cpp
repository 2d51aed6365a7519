// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/orientation/madgwick_filter.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace armrehab::core {
namespace {

void checkParams(const MadgwickFilter::Params& p) {
    if (!std::isfinite(p.beta) || p.beta < 0.0) {
        throw std::invalid_argument("MadgwickFilter: expected beta finite and >= 0 rad/s, got " +
                                    std::to_string(p.beta));
    }
}

bool usable(const Eigen::Vector3d& v) { return v.allFinite() && v.squaredNorm() > 0.0; }

}  // namespace

MadgwickFilter::MadgwickFilter() : MadgwickFilter(Params{}) {}

MadgwickFilter::MadgwickFilter(const Params& params) : m_params(params) { checkParams(m_params); }

void MadgwickFilter::setParams(const Params& params) {
    checkParams(params);
    m_params = params;
}

void MadgwickFilter::setState(const State& state) {
    m_state = state;
    m_state.q_NWU_s.normalize();
}

void MadgwickFilter::reset() {
    m_state = State{};
    m_diag = Diagnostics{};
}

bool MadgwickFilter::initFromSample(const Eigen::Vector3d& accMPerS2, const Eigen::Vector3d& magUT) {
    const auto q = alignFromAccMag_NWU(accMPerS2, magUT);
    if (!q) return false;
    m_state.q_NWU_s = *q;
    m_state.initialised = true;
    return true;
}

Eigen::Quaterniond MadgwickFilter::quaternion() const { return q_ENU_NWU() * m_state.q_NWU_s; }

MargFlags MadgwickFilter::update(const Eigen::Vector3d& gyrRadPerS, const Eigen::Vector3d& accMPerS2,
                                 const Eigen::Vector3d& magUT, double dtS) {
    m_diag = Diagnostics{};
    m_diag.flags = checkMargStep(gyrRadPerS, dtS);
    if (m_diag.flags != kMargOk) return m_diag.flags;
    const double q0 = m_state.q_NWU_s.w();
    const double q1 = m_state.q_NWU_s.x();
    const double q2 = m_state.q_NWU_s.y();
    const double q3 = m_state.q_NWU_s.z();
    const double gx = gyrRadPerS.x();
    const double gy = gyrRadPerS.y();
    const double gz = gyrRadPerS.z();

    // Rate of change from the gyroscope: ½ q ⊗ (0, ω).
    double d0 = 0.5 * (-q1 * gx - q2 * gy - q3 * gz);
    double d1 = 0.5 * (q0 * gx + q2 * gz - q3 * gy);
    double d2 = 0.5 * (q0 * gy - q1 * gz + q3 * gx);
    double d3 = 0.5 * (q0 * gz + q1 * gy - q2 * gx);

    MargFlags flags = kMargOk;
    if (!usable(accMPerS2)) {
        flags |= kMargAccUnused | kMargMagUnused;
    } else {
        const Eigen::Vector3d a = accMPerS2.normalized();
        const double ax = a.x();
        const double ay = a.y();
        const double az = a.z();
        // Gravity part: f_g = R(q)ᵀ·(0,0,1) − â and its Jacobian J_g.
        const double fg0 = 2.0 * (q1 * q3 - q0 * q2) - ax;
        const double fg1 = 2.0 * (q0 * q1 + q2 * q3) - ay;
        const double fg2 = 2.0 * (0.5 - q1 * q1 - q2 * q2) - az;
        double s0 = -2.0 * q2 * fg0 + 2.0 * q1 * fg1;
        double s1 = 2.0 * q3 * fg0 + 2.0 * q0 * fg1 - 4.0 * q1 * fg2;
        double s2 = -2.0 * q0 * fg0 + 2.0 * q3 * fg1 - 4.0 * q2 * fg2;
        double s3 = 2.0 * q1 * fg0 + 2.0 * q2 * fg1;
        bool magOk = usable(magUT);
        if (magOk) {
            const Eigen::Vector3d m = magUT.normalized();
            // Distortion compensation: the measured field in the
            // Earth frame, h = q ⊗ m̂ ⊗ q*, reduced to the x–z plane with its full
            // horizontal magnitude.
            const Eigen::Vector3d h = m_state.q_NWU_s * m;
            const double bx = std::sqrt(h.x() * h.x() + h.y() * h.y());
            const double bz = h.z();
            if (bx > 0.0) {
                const double mx = m.x();
                const double my = m.y();
                const double mz = m.z();
                // Field part: f_b = R(q)ᵀ·b − m̂ and J_b.
                const double fb0 = 2.0 * bx * (0.5 - q2 * q2 - q3 * q3) + 2.0 * bz * (q1 * q3 - q0 * q2) - mx;
                const double fb1 = 2.0 * bx * (q1 * q2 - q0 * q3) + 2.0 * bz * (q0 * q1 + q2 * q3) - my;
                const double fb2 = 2.0 * bx * (q0 * q2 + q1 * q3) + 2.0 * bz * (0.5 - q1 * q1 - q2 * q2) - mz;
                s0 += -2.0 * bz * q2 * fb0 + (-2.0 * bx * q3 + 2.0 * bz * q1) * fb1 + 2.0 * bx * q2 * fb2;
                s1 += 2.0 * bz * q3 * fb0 + (2.0 * bx * q2 + 2.0 * bz * q0) * fb1 +
                      (2.0 * bx * q3 - 4.0 * bz * q1) * fb2;
                s2 += (-4.0 * bx * q2 - 2.0 * bz * q0) * fb0 + (2.0 * bx * q1 + 2.0 * bz * q3) * fb1 +
                      (2.0 * bx * q0 - 4.0 * bz * q2) * fb2;
                s3 += (-4.0 * bx * q3 + 2.0 * bz * q1) * fb0 + (-2.0 * bx * q0 + 2.0 * bz * q2) * fb1 +
                      2.0 * bx * q1 * fb2;
            } else {
                magOk = false;  // field along the vertical: no heading information
            }
        }
        if (!magOk) flags |= kMargMagUnused;
        const double norm = std::sqrt(s0 * s0 + s1 * s1 + s2 * s2 + s3 * s3);
        m_diag.gradientNorm = norm;
        if (norm > 0.0) {
            // Normalised gradient step, weighted by β.
            const double k = m_params.beta / norm;
            d0 -= k * s0;
            d1 -= k * s1;
            d2 -= k * s2;
            d3 -= k * s3;
        }
    }

    Eigen::Quaterniond q(q0 + d0 * dtS, q1 + d1 * dtS, q2 + d2 * dtS, q3 + d3 * dtS);
    q.normalize();
    m_state.q_NWU_s = q;
    m_diag.flags = flags;
    return flags;
}

}  // namespace armrehab::core
