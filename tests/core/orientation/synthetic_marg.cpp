// SPDX-License-Identifier: GPL-3.0-or-later
#include "tests/core/orientation/synthetic_marg.h"

#include "core/orientation/orientation_error.h"

#include <cmath>

namespace armrehab::test {

Eigen::Vector3d earthFieldEnuUT() { return {0.0, 20.0, -40.0}; }

namespace {

Eigen::Quaterniond expRotation(const Eigen::Vector3d& rotationVector) {
    const double angle = rotationVector.norm();
    if (angle < 1e-15) return Eigen::Quaterniond::Identity();
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotationVector / angle));
}

}  // namespace

SyntheticMarg makeSynthetic(const SyntheticOptions& o) {
    SyntheticMarg out;
    out.dtS = o.dtS;
    const auto n = static_cast<std::size_t>(std::llround(o.durationS / o.dtS)) + 1;
    std::mt19937 rng(o.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    const auto noise = [&](double sigma) {
        return Eigen::Vector3d(sigma * normal(rng), sigma * normal(rng), sigma * normal(rng));
    };
    Eigen::Quaterniond q = o.q0_ENU_s.normalized();
    const Eigen::Vector3d gravityUp(0.0, 0.0, kGravityMPerS2);
    for (std::size_t k = 0; k < n; ++k) {
        const double t = static_cast<double>(k) * o.dtS;
        Eigen::Vector3d rate = Eigen::Vector3d::Zero();
        if (k > 0) {
            // Midpoint rate held constant over the step: the exact rotation of the step.
            rate = o.rateRadPerS(t - 0.5 * o.dtS);
            q = (q * expRotation(rate * o.dtS)).normalized();
        }
        out.q_ENU_s.push_back(q);
        const Eigen::Quaterniond qc = q.conjugate();
        out.gyrRadPerS.push_back(rate + o.gyrBiasRadPerS + noise(o.gyrNoiseRadPerS));
        out.accMPerS2.push_back(qc * gravityUp + noise(o.accNoiseMPerS2));
        out.magUT.push_back(qc * (earthFieldEnuUT() + o.magDisturbanceEnuUT(t)) + noise(o.magNoiseUT));
    }
    return out;
}

double headingErrorRad(const Eigen::Quaterniond& q_est, const Eigen::Quaterniond& q_ref) {
    return core::orientationError(q_est, q_ref).headingRad;
}

double angleBetweenRad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    return core::orientationError(a, b).totalRad;
}

}  // namespace armrehab::test
