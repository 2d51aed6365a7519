// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The product's default MARG orientation filter for the shoulder sensor.
//
// Design (docs/orientation.md has the derivation and the BROAD figures): the
// orientation is the product of three parts,
//
//   q_ENU_s = Rz(δ) ⊗ q_A_I ⊗ q_I_s
//
// * q_I_s — strapdown integration of the bias-corrected gyroscope into an
//   inertial frame I (exact exponential map per sample).
// * q_A_I — inclination correction: the specific force, expressed in I and
//   low-pass filtered there (2nd-order Butterworth, time constant tauAccS), is
//   rotated onto the vertical. Filtering in the inertial frame removes the
//   zero-mean linear accelerations of arm motion without lagging the rotation.
// * δ — heading about the vertical: the horizontal magnetometer direction in the
//   inclination-corrected frame A is pulled towards north with time constant
//   tauMagS. Samples whose field norm or dip angle disagree with a learned
//   reference are rejected (a disturbance); a disturbance that stays put while
//   the sensor turns becomes the new reference (the previous one is kept and
//   restored as soon as the field matches it again); after a rejection the gain
//   is raised for a while to recover the heading drift.
// * Gyroscope bias: learned at rest (rest detection on the deviation of gyro
//   and acc from their short-term means) and, slowly, in motion from the
//   corrections the accelerometer and magnetometer apply.
// * Initialisation: every average starts as a running mean (gain 1/n until it
//   reaches its nominal value), so the first seconds average the initial samples
//   instead of trusting the first one.
//
// Written for ArmRehab from the published ideas of complementary filtering in
// an inclination frame with separate heading correction (Laidig & Seel, "VQF",
// Information Fusion 2023) and of rest-based bias estimation; not a port.

#include "core/orientation/marg_common.h"

#include <Eigen/Geometry>

#include <array>
#include <cstddef>
#include <numbers>

namespace armrehab::core {

class ShoulderMargFilter {
public:
    struct Params {
        /// Time constant of the accelerometer low-pass filter in the inertial frame,
        /// s, > 0 (the inclination correction's time constant).
        double tauAccS = 3.0;
        /// Time constant of the magnetometer heading correction, s, > 0.
        double tauMagS = 9.0;

        /// Learn the gyroscope bias while the sensor is at rest.
        bool restBiasEstimation = true;
        /// Time constant of the short-term means used by the rest detector, s, > 0.
        double restFilterTauS = 0.5;
        /// Rest: ‖gyr − mean(gyr)‖ below this, rad/s, > 0.
        double restThGyrRadPerS = 2.0 * std::numbers::pi / 180.0;
        /// Rest: ‖acc − mean(acc)‖ below this, m/s², > 0.
        double restThAccMPerS2 = 0.5;
        /// Rest is declared after the thresholds held this long, s, ≥ 0.
        double restMinS = 1.5;
        /// Time constant of the bias estimate at rest, s, > 0.
        double restBiasTauS = 1.0;

        /// Learn the gyroscope bias in motion from the corrections (slow integral action).
        bool motionBiasEstimation = true;
        /// Time constant of the bias estimate in motion, s, > 0.
        double motionBiasTauS = 100.0;
        /// Largest bias magnitude the filter will estimate, rad/s, > 0. Also the largest
        /// mean rate that can still count as rest.
        double biasClipRadPerS = 2.0 * std::numbers::pi / 180.0;

        /// Reject magnetometer samples that disagree with the learned field.
        bool magDisturbanceRejection = true;
        /// Disturbed when |‖m‖ − ‖m_ref‖| exceeds this fraction of ‖m_ref‖, > 0.
        double magNormTh = 0.1;
        /// Disturbed when the dip angle differs from the reference by more than this, rad, > 0.
        double magDipThRad = 10.0 * std::numbers::pi / 180.0;
        /// Time constant with which the reference norm and dip follow undisturbed samples, s, > 0.
        double magRefTauS = 20.0;
        /// A steady disturbed field is accepted as the new reference after this much
        /// rotation time (with ‖gyr‖ ≥ magNewMinGyrRadPerS), s, > 0.
        double magNewFieldS = 20.0;
        /// Minimum rate for the new-field timer to run, rad/s, ≥ 0 (a field that stays
        /// steady while the sensor turns is not attached to the sensor).
        double magNewMinGyrRadPerS = 20.0 * std::numbers::pi / 180.0;
        /// After this long in rejection the magnetometer is used again with the gain
        /// divided by magRecoveryFactor, s, > 0.
        double magMaxRejectionS = 60.0;
        /// Gain factor during recovery after a rejection, ≥ 1.
        double magRecoveryFactor = 2.0;
        /// After a disturbance, the field must agree with the reference this long before
        /// it is used again, s, ≥ 0 (single samples of a moving disturbance pass the
        /// checks by chance).
        double magMinCleanS = 1.0;
    };

    struct State {
        Eigen::Quaterniond q_I_s = Eigen::Quaterniond::Identity();  ///< gyroscope strapdown
        Eigen::Quaterniond q_A_I = Eigen::Quaterniond::Identity();  ///< inclination correction
        double headingRad = 0.0;                                    ///< δ, rotation A → ENU about z
        Eigen::Vector3d biasRadPerS = Eigen::Vector3d::Zero();      ///< gyroscope bias, sensor frame

        // Accelerometer low-pass in I (2nd-order, direct form II transposed).
        std::array<Eigen::Vector3d, 2> accLpMem{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
        Eigen::Vector3d accLp_I = Eigen::Vector3d::Zero();
        std::size_t accSamples = 0;  ///< samples averaged so far (running mean until the filter starts)

        // Rest detector.
        Eigen::Vector3d gyrMean = Eigen::Vector3d::Zero();
        Eigen::Vector3d accMean = Eigen::Vector3d::Zero();
        std::size_t restSamples = 0;
        double restTimeS = 0.0;

        // Magnetometer.
        std::size_t magSamples = 0;  ///< heading updates so far (running mean at start)
        double magRefNormUT = 0.0;
        double magRefDipRad = 0.0;
        bool magRefValid = false;
        double magPrevNormUT = 0.0;  ///< reference replaced by the last accepted new field
        double magPrevDipRad = 0.0;
        bool magPrevValid = false;
        double magCandNormUT = 0.0;
        double magCandDipRad = 0.0;
        double magCandTimeS = -1.0;  ///< < 0: no candidate
        double magRejectS = 0.0;     ///< time in rejection; counts down during recovery
        double magCleanS = 0.0;      ///< time the field has agreed with the reference
        bool magDisturbed = false;
    };

    struct Diagnostics {
        MargFlags flags = kMargOk;
        double accCorrectionRad = 0.0;      ///< inclination correction applied at this sample
        double headingCorrectionRad = 0.0;  ///< heading correction applied at this sample
        double magNormUT = 0.0;             ///< ‖m‖ of this sample
        double magDipRad = 0.0;             ///< dip of this sample in frame A (negative: field points down)
    };

    /// @throws std::invalid_argument naming the first invalid field ("expected X, got Y").
    /// Default parameters.
    ShoulderMargFilter();
    explicit ShoulderMargFilter(const Params& params);

    /// One step: gyr in rad/s, acc in m/s² (specific force), mag in µT (any unit as
    /// long as it stays the same), all in the sensor frame; dtS > 0 the time since the
    /// previous sample. A zero or non-finite acc or mag skips that correction (flagged).
    /// Never throws.
    MargFlags update(const Eigen::Vector3d& gyrRadPerS, const Eigen::Vector3d& accMPerS2,
                     const Eigen::Vector3d& magUT, double dtS);

    /// q_ENU_s, sensor to East–North–Up.
    [[nodiscard]] Eigen::Quaterniond quaternion() const;
    /// Current gyroscope bias estimate, rad/s, sensor frame.
    [[nodiscard]] const Eigen::Vector3d& biasRadPerS() const { return m_state.biasRadPerS; }
    [[nodiscard]] bool restDetected() const { return m_state.restTimeS >= m_params.restMinS; }
    [[nodiscard]] bool magDisturbed() const { return m_state.magDisturbed; }

    [[nodiscard]] const Params& params() const { return m_params; }
    [[nodiscard]] const State& state() const { return m_state; }
    void setState(const State& state) { m_state = state; }
    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diag; }
    void reset();
    /// Starts the filter as if it had converged on a sensor at rest with the
    /// orientation q_ENU_s (e.g. from gravity and the field by TRIAD), seeing
    /// the mean specific force accMean (m/s²) and field magMean (µT, sensor
    /// frame) at sampling period dtS > 0: no initial averaging, no heading
    /// still settling, the field's norm and dip learned as the reference.
    /// The gyroscope bias estimate is set to biasRadPerS.
    void startSettled(const Eigen::Quaterniond& q_ENU_s, const Eigen::Vector3d& accMeanMPerS2,
                      const Eigen::Vector3d& magMeanUT, double dtS,
                      const Eigen::Vector3d& biasRadPerS = Eigen::Vector3d::Zero());

private:
    struct Coefficients {
        double dtS = 0.0;
        double accB0 = 0.0, accB1 = 0.0, accB2 = 0.0, accA1 = 0.0, accA2 = 0.0;
        std::size_t accInitSamples = 1;
        double kMag = 0.0;
        std::size_t magInitSamples = 1;
        double kRestMean = 0.0;
        double kRestBias = 0.0;
        double kMagRef = 0.0;
        double kMotionBias = 0.0;
    };

    void updateCoefficients(double dtS);
    void integrateGyr(const Eigen::Vector3d& gyrRadPerS, double dtS);
    void updateRest(const Eigen::Vector3d& gyrRadPerS, const Eigen::Vector3d& accMPerS2, double dtS);
    Eigen::Vector3d updateAcc(const Eigen::Vector3d& accMPerS2);
    double updateMag(const Eigen::Vector3d& magUT, double gyrNormRadPerS, double dtS);

    Params m_params;
    Coefficients m_coeff;
    State m_state;
    Diagnostics m_diag;
};

}  // namespace armrehab::core
