// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/orientation/shoulder_marg_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace armrehab::core {
namespace {

void requirePositive(double value, const char* name) {
    if (!std::isfinite(value) || value <= 0.0) {
        throw std::invalid_argument(std::string("ShoulderMargFilter: expected ") + name +
                                    " finite and > 0, got " + std::to_string(value));
    }
}

void requireNonNegative(double value, const char* name) {
    if (!std::isfinite(value) || value < 0.0) {
        throw std::invalid_argument(std::string("ShoulderMargFilter: expected ") + name +
                                    " finite and >= 0, got " + std::to_string(value));
    }
}

void checkParams(const ShoulderMargFilter::Params& p) {
    requirePositive(p.tauAccS, "tauAccS");
    requirePositive(p.tauMagS, "tauMagS");
    requirePositive(p.restFilterTauS, "restFilterTauS");
    requirePositive(p.restThGyrRadPerS, "restThGyrRadPerS");
    requirePositive(p.restThAccMPerS2, "restThAccMPerS2");
    requireNonNegative(p.restMinS, "restMinS");
    requirePositive(p.restBiasTauS, "restBiasTauS");
    requirePositive(p.motionBiasTauS, "motionBiasTauS");
    requirePositive(p.biasClipRadPerS, "biasClipRadPerS");
    requirePositive(p.magNormTh, "magNormTh");
    requirePositive(p.magDipThRad, "magDipThRad");
    requirePositive(p.magRefTauS, "magRefTauS");
    requirePositive(p.magNewFieldS, "magNewFieldS");
    requireNonNegative(p.magNewMinGyrRadPerS, "magNewMinGyrRadPerS");
    requirePositive(p.magMaxRejectionS, "magMaxRejectionS");
    requireNonNegative(p.magMinCleanS, "magMinCleanS");
    if (!std::isfinite(p.magRecoveryFactor) || p.magRecoveryFactor < 1.0) {
        throw std::invalid_argument("ShoulderMargFilter: expected magRecoveryFactor finite and >= 1, got " +
                                    std::to_string(p.magRecoveryFactor));
    }
}

/// Gain of a first-order low-pass with time constant tau at sampling period dt.
double expGain(double tauS, double dtS) { return 1.0 - std::exp(-dtS / tauS); }

/// Number of samples spanned by a time constant (≥ 1): length of the initial running mean.
std::size_t samplesOf(double tauS, double dtS) {
    return static_cast<std::size_t>(std::max(1.0, std::round(tauS / dtS)));
}

double wrapPi(double a) {
    constexpr double kTwoPi = 2.0 * std::numbers::pi;
    // Per-sample inputs are differences of two wrapped angles: one step suffices
    // (and is much cheaper than fmod).
    if (a > std::numbers::pi && a <= 3.0 * std::numbers::pi) return a - kTwoPi;
    if (a < -std::numbers::pi && a >= -3.0 * std::numbers::pi) return a + kTwoPi;
    if (std::abs(a) <= std::numbers::pi) return a;
    a = std::fmod(a + std::numbers::pi, kTwoPi);
    if (a < 0.0) a += kTwoPi;
    return a - std::numbers::pi;
}

bool usable(const Eigen::Vector3d& v) { return v.allFinite() && v.squaredNorm() > 0.0; }

}  // namespace

ShoulderMargFilter::ShoulderMargFilter() : ShoulderMargFilter(Params{}) {}

ShoulderMargFilter::ShoulderMargFilter(const Params& params) : m_params(params) { checkParams(m_params); }

void ShoulderMargFilter::reset() {
    m_state = State{};
    m_diag = Diagnostics{};
}

void ShoulderMargFilter::startSettled(const Eigen::Quaterniond& q_ENU_s, const Eigen::Vector3d& accMean,
                                      const Eigen::Vector3d& magMean, double dtS, const Eigen::Vector3d& bias) {
    reset();
    updateCoefficients(dtS);
    State& s = m_state;
    constexpr std::size_t kSettled = std::size_t{1} << 40;  // past every initial window
    s.q_I_s = q_ENU_s.normalized();
    s.biasRadPerS = bias;
    // Low-pass of the specific force at steady state on the current reading.
    s.accLp_I = s.q_I_s * accMean;
    s.accSamples = kSettled;
    const Coefficients& c = m_coeff;
    s.accLpMem[1] = (c.accB2 - c.accA2) * s.accLp_I;
    s.accLpMem[0] = (c.accB1 - c.accA1) * s.accLp_I + s.accLpMem[1];
    s.gyrMean = bias;
    s.accMean = accMean;
    s.restSamples = kSettled;
    s.restTimeS = m_params.restMinS;
    const Eigen::Vector3d m_A = s.q_I_s * magMean;
    s.magRefNormUT = magMean.norm();
    s.magRefDipRad = std::atan2(m_A.z(), std::sqrt(m_A.x() * m_A.x() + m_A.y() * m_A.y()));
    s.magRefValid = magMean.allFinite() && s.magRefNormUT > 0.0;
    s.magSamples = kSettled;
}

void ShoulderMargFilter::updateCoefficients(double dtS) {
    Coefficients& c = m_coeff;
    c.dtS = dtS;
    // 2nd-order Butterworth low-pass by the bilinear transform (prewarped), cut-off
    // chosen so that its time constant matches tauAccS: fc = √2 / (2π τ).
    const double fcHz = std::numbers::sqrt2 / (2.0 * std::numbers::pi * m_params.tauAccS);
    const double k = std::tan(std::numbers::pi * std::min(fcHz * dtS, 0.45));
    const double norm = 1.0 / (1.0 + std::numbers::sqrt2 * k + k * k);
    c.accB0 = k * k * norm;
    c.accB1 = 2.0 * c.accB0;
    c.accB2 = c.accB0;
    c.accA1 = 2.0 * (k * k - 1.0) * norm;
    c.accA2 = (1.0 - std::numbers::sqrt2 * k + k * k) * norm;
    c.accInitSamples = samplesOf(m_params.tauAccS, dtS);
    c.kMag = expGain(m_params.tauMagS, dtS);
    c.magInitSamples = samplesOf(m_params.tauMagS, dtS);
    c.kRestMean = expGain(m_params.restFilterTauS, dtS);
    c.kRestBias = expGain(m_params.restBiasTauS, dtS);
    c.kMagRef = expGain(m_params.magRefTauS, dtS);
    c.kMotionBias = 1.0 / m_params.motionBiasTauS;
}

Eigen::Quaterniond ShoulderMargFilter::quaternion() const {
    const double half = 0.5 * m_state.headingRad;
    const Eigen::Quaterniond q_E_A(std::cos(half), 0.0, 0.0, std::sin(half));
    return q_E_A * m_state.q_A_I * m_state.q_I_s;
}

void ShoulderMargFilter::integrateGyr(const Eigen::Vector3d& gyrRadPerS, double dtS) {
    const Eigen::Vector3d w = gyrRadPerS - m_state.biasRadPerS;
    const double rate = w.norm();
    const double angle = rate * dtS;
    if (angle > 1e-12) {
        const double half = 0.5 * angle;
        const Eigen::Vector3d axis = w / rate;
        const Eigen::Quaterniond dq(std::cos(half), std::sin(half) * axis.x(), std::sin(half) * axis.y(),
                                    std::sin(half) * axis.z());
        m_state.q_I_s = m_state.q_I_s * dq;
        m_state.q_I_s.normalize();
    }
}

void ShoulderMargFilter::updateRest(const Eigen::Vector3d& gyrRadPerS, const Eigen::Vector3d& accMPerS2,
                                    double dtS) {
    State& s = m_state;
    ++s.restSamples;
    const double k = std::max(m_coeff.kRestMean, 1.0 / static_cast<double>(s.restSamples));
    s.gyrMean += k * (gyrRadPerS - s.gyrMean);
    const bool accOk = usable(accMPerS2);
    if (accOk) s.accMean += k * (accMPerS2 - s.accMean);
    // Rest: both signals stay close to their short-term means, and the mean rate is
    // small enough to be a bias (a slow steady turn is not rest).
    const bool still = accOk && (gyrRadPerS - s.gyrMean).norm() < m_params.restThGyrRadPerS &&
                       (accMPerS2 - s.accMean).norm() < m_params.restThAccMPerS2 &&
                       s.gyrMean.norm() < m_params.biasClipRadPerS;
    s.restTimeS = still ? s.restTimeS + dtS : 0.0;
    if (m_params.restBiasEstimation && s.restTimeS >= m_params.restMinS) {
        s.biasRadPerS += m_coeff.kRestBias * (s.gyrMean - s.biasRadPerS);
        m_diag.flags |= kMargRest;
    }
}

Eigen::Vector3d ShoulderMargFilter::updateAcc(const Eigen::Vector3d& accMPerS2) {
    State& s = m_state;
    const Coefficients& c = m_coeff;
    const Eigen::Vector3d a_I = s.q_I_s * accMPerS2;
    if (s.accSamples < c.accInitSamples) {
        // Initial averaging window: running mean, then start the filter at steady state.
        ++s.accSamples;
        s.accLp_I += (a_I - s.accLp_I) / static_cast<double>(s.accSamples);
        if (s.accSamples == c.accInitSamples) {
            s.accLpMem[1] = (c.accB2 - c.accA2) * s.accLp_I;
            s.accLpMem[0] = (c.accB1 - c.accA1) * s.accLp_I + s.accLpMem[1];
        }
    } else {
        const Eigen::Vector3d y = c.accB0 * a_I + s.accLpMem[0];
        s.accLpMem[0] = c.accB1 * a_I - c.accA1 * y + s.accLpMem[1];
        s.accLpMem[1] = c.accB2 * a_I - c.accA2 * y;
        s.accLp_I = y;
    }
    const double n = s.accLp_I.norm();
    if (!(n > 0.0)) return Eigen::Vector3d::Zero();
    // Rotation that takes the filtered specific force (in A) onto +z.
    const Eigen::Vector3d u = (s.q_A_I * s.accLp_I) / n;
    Eigen::Quaterniond corr(1.0 + u.z(), u.y(), -u.x(), 0.0);
    const double cn = corr.norm();
    if (cn < 1e-9) {
        corr = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);  // upside down: any horizontal axis
    } else {
        corr.coeffs() /= cn;
    }
    s.q_A_I = corr * s.q_A_I;
    s.q_A_I.normalize();
    // Rotation vector of the correction (A frame), for the bias estimate in motion.
    const double sinHalf = std::sqrt(corr.x() * corr.x() + corr.y() * corr.y());
    // angle / sin(angle/2); per-sample corrections are tiny, where the series
    // 2·asin(s)/s = 2 + s²/3 + 3s⁴/20 is exact to 1e-12 and avoids an atan2.
    const double s2 = sinHalf * sinHalf;
    const double anglePerSin =
        sinHalf < 1e-2 ? 2.0 + s2 / 3.0 + 0.15 * s2 * s2 : 2.0 * std::atan2(sinHalf, corr.w()) / sinHalf;
    m_diag.accCorrectionRad = anglePerSin * sinHalf;
    return Eigen::Vector3d(corr.x(), corr.y(), 0.0) * anglePerSin;
}

double ShoulderMargFilter::updateMag(const Eigen::Vector3d& magUT, double gyrNormRadPerS, double dtS) {
    State& s = m_state;
    const Params& p = m_params;
    const Coefficients& c = m_coeff;
    const double normUT = magUT.norm();
    const Eigen::Vector3d m_A = s.q_A_I * (s.q_I_s * magUT);
    const double horizontal = std::sqrt(m_A.x() * m_A.x() + m_A.y() * m_A.y());  // not std::hypot: slow, and no overflow risk here
    if (horizontal <= 1e-9 * normUT) {
        m_diag.flags |= kMargMagUnused;
        return 0.0;
    }
    const double dipRad = std::atan2(m_A.z(), horizontal);
    m_diag.magNormUT = normUT;
    m_diag.magDipRad = dipRad;

    const bool initialising = s.magSamples < c.magInitSamples;
    bool recovering = false;
    double gain = 0.0;
    if (!s.magRefValid || initialising) {
        // Initial window: the reference field is the running mean of what is seen.
        const double n = static_cast<double>(s.magSamples + 1);
        s.magRefNormUT += (normUT - s.magRefNormUT) / n;
        s.magRefDipRad += (dipRad - s.magRefDipRad) / n;
        s.magRefValid = true;
        s.magDisturbed = false;
        gain = 1.0 / n;
    } else {
        const auto agrees = [&](double refNorm, double refDip) {
            return std::abs(normUT - refNorm) <= p.magNormTh * refNorm && std::abs(dipRad - refDip) <= p.magDipThRad;
        };
        if (p.magDisturbanceRejection && s.magPrevValid && !agrees(s.magRefNormUT, s.magRefDipRad) &&
            agrees(s.magPrevNormUT, s.magPrevDipRad)) {
            // The field we replaced is back (the magnet was taken away): restore it at once
            // instead of rejecting it as a disturbance until it is re-learned.
            std::swap(s.magRefNormUT, s.magPrevNormUT);
            std::swap(s.magRefDipRad, s.magPrevDipRad);
            s.magCandTimeS = -1.0;
            m_diag.flags |= kMargMagNewReference;
        }
        const bool agreesNow = !p.magDisturbanceRejection || agrees(s.magRefNormUT, s.magRefDipRad);
        s.magCleanS = agreesNow ? s.magCleanS + dtS : 0.0;
        // Hysteresis: once disturbed, stay so until the field has been clean for a while.
        s.magDisturbed = !agreesNow || (s.magDisturbed && s.magCleanS < p.magMinCleanS);
        if (!agreesNow) {
            // Track a candidate for a new reference: a field that stays the same while
            // the sensor turns belongs to the place, not to the sensor.
            if (s.magCandTimeS >= 0.0 && agrees(s.magCandNormUT, s.magCandDipRad)) {
                s.magCandNormUT += c.kMagRef * (normUT - s.magCandNormUT);
                s.magCandDipRad += c.kMagRef * (dipRad - s.magCandDipRad);
                if (gyrNormRadPerS >= p.magNewMinGyrRadPerS) s.magCandTimeS += dtS;
            } else {
                s.magCandNormUT = normUT;
                s.magCandDipRad = dipRad;
                s.magCandTimeS = 0.0;
            }
            if (s.magCandTimeS >= p.magNewFieldS) {
                s.magPrevNormUT = s.magRefNormUT;
                s.magPrevDipRad = s.magRefDipRad;
                s.magPrevValid = true;
                s.magRefNormUT = s.magCandNormUT;
                s.magRefDipRad = s.magCandDipRad;
                s.magCandTimeS = -1.0;
                s.magDisturbed = false;
                // magRejectS is kept: moving onto the new field is a recovery (raised
                // gain, no bias learning from it).
                s.magCleanS = p.magMinCleanS;
                m_diag.flags |= kMargMagNewReference;
            }
        }
        recovering = !s.magDisturbed && s.magRejectS > 0.0;
        if (s.magDisturbed) {
            m_diag.flags |= kMargMagDisturbed;
            s.magRejectS += dtS;
            if (s.magRejectS < p.magMaxRejectionS) {
                m_diag.flags |= kMargMagRejected;
                gain = 0.0;
            } else {
                gain = c.kMag / p.magRecoveryFactor;  // long disturbance: trust it a little
            }
        } else {
            s.magRefNormUT += c.kMagRef * (normUT - s.magRefNormUT);
            s.magRefDipRad += c.kMagRef * (dipRad - s.magRefDipRad);
            s.magCandTimeS = -1.0;
            gain = c.kMag;
            if (s.magRejectS > 0.0) {
                // Recovery: catch up with the heading drift accumulated during rejection.
                gain *= p.magRecoveryFactor;
                s.magRejectS = std::max(0.0, s.magRejectS - p.magRecoveryFactor * dtS);
            }
        }
    }
    ++s.magSamples;
    // δ that turns the horizontal field of A towards north (+y of ENU).
    const double headingMeasRad = std::atan2(m_A.x(), m_A.y());
    const double innovationRad = wrapPi(headingMeasRad - s.headingRad);
    const double corr = gain * innovationRad;
    s.headingRad = wrapPi(s.headingRad + corr);
    m_diag.headingCorrectionRad = corr;
    // Corrections while initialising or recovering repay an accumulated error, not a
    // bias: they must not feed the bias estimate. Nor can a heading error larger than
    // the steady-state lag of the largest admissible bias (biasClip · tauMag).
    if (initialising || recovering) return 0.0;
    const double maxLagRad = p.biasClipRadPerS * p.tauMagS;
    return gain * std::clamp(innovationRad, -maxLagRad, maxLagRad);
}

MargFlags ShoulderMargFilter::update(const Eigen::Vector3d& gyrRadPerS, const Eigen::Vector3d& accMPerS2,
                                     const Eigen::Vector3d& magUT, double dtS) {
    m_diag = Diagnostics{};
    m_diag.flags = checkMargStep(gyrRadPerS, dtS);
    if (m_diag.flags != kMargOk) return m_diag.flags;
    // Coefficients (gains of the time constants) depend on dt. Time-stamp jitter of a
    // few percent changes them by as little, so they are recomputed only when dt moves
    // by more than 5 % (the integration always uses the actual dt).
    if (std::abs(dtS - m_coeff.dtS) > 0.05 * m_coeff.dtS) updateCoefficients(dtS);

    updateRest(gyrRadPerS, accMPerS2, dtS);
    integrateGyr(gyrRadPerS, dtS);

    Eigen::Vector3d corr_A = Eigen::Vector3d::Zero();
    const bool accOk = usable(accMPerS2);
    if (accOk) {
        corr_A = updateAcc(accMPerS2);
    } else {
        m_diag.flags |= kMargAccUnused;
    }
    if (accOk && usable(magUT)) {
        corr_A.z() = updateMag(magUT, gyrRadPerS.norm(), dtS);
    } else {
        m_diag.flags |= kMargMagUnused;
    }

    // Bias in motion: a constant bias error Δb makes the estimate drift at R_A_s·Δb;
    // the corrections cancel that drift, so their mean rate is −R_A_s·Δb. Integral
    // action with a long time constant turns it into a bias estimate.
    if (m_params.motionBiasEstimation && !restDetected() && m_state.accSamples >= m_coeff.accInitSamples) {
        const Eigen::Quaterniond q_A_s = m_state.q_A_I * m_state.q_I_s;
        m_state.biasRadPerS -= m_coeff.kMotionBias * (q_A_s.conjugate() * corr_A);
    }
    const double b = m_state.biasRadPerS.norm();
    if (b > m_params.biasClipRadPerS) m_state.biasRadPerS *= m_params.biasClipRadPerS / b;
    return m_diag.flags;
}

}  // namespace armrehab::core
