// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Madgwick's gradient-descent MARG orientation filter, as published in
// S. Madgwick, A. Harrison, R. Vaidyanathan, "Estimation of IMU and MARG
// orientation using a gradient descent algorithm", ICORR 2011 (and the 2010
// report it summarises), without the optional gyroscope drift term (ζ = 0):
//
//   q̇_ω  = ½ q ⊗ (0, ω)
//   h    = q ⊗ (0, m̂) ⊗ q*,  b = (√(h_x² + h_y²), 0, h_z)   magnetic distortion compensation
//   ∇f   = Jᵀ(q, b) f(q, â, m̂, b)                            gravity + field objective, â, m̂ normalised
//   q   ← normalise(q + (q̇_ω − β ∇f/‖∇f‖) Δt)
//
// h and b are recomputed from the current magnetometer sample and the previous
// estimate at every step, with the full field magnitude (x-io's C code halves it).
// The filter's Earth frame is North–West–Up (the reference field has no y part);
// quaternion() returns the estimate rotated into East–North–Up.
// Frames and quaternions: docs/conventions.md; details and BROAD figures: docs/orientation.md.

#include "core/orientation/marg_common.h"

#include <Eigen/Geometry>

namespace armrehab::core {

class MadgwickFilter {
public:
    struct Params {
        /// Gain β of the normalised gradient step, rad/s (the magnitude of the
        /// assumed gyroscope error as a quaternion rate), ≥ 0. 0.12 is the value of
        /// the BROAD benchmark's single parameter set; the ArmRehab paper uses 5.
        double beta = 0.12;
    };

    struct State {
        /// q_NWU_s, sensor to North–West–Up, Hamilton, unit norm.
        Eigen::Quaterniond q_NWU_s = Eigen::Quaterniond::Identity();
        /// Whether the orientation was initialised (initFromSample or setState).
        bool initialised = false;
    };

    /// What the last update() did.
    struct Diagnostics {
        MargFlags flags = kMargOk;
        /// ‖∇f‖ before normalisation (0 when no correction was applied).
        double gradientNorm = 0.0;
    };

    /// @throws std::invalid_argument when beta is negative or not finite.
    /// Default parameters.
    MadgwickFilter();
    explicit MadgwickFilter(const Params& params);

    /// Aligns the orientation with one sample (alignFromAccMag_NWU): the accelerometer
    /// reading maps to up, the horizontal part of the magnetometer reading to north.
    /// @returns false (state unchanged) when the sample cannot define an orientation.
    bool initFromSample(const Eigen::Vector3d& accMPerS2, const Eigen::Vector3d& magUT);

    /// One filter step. gyr in rad/s, acc in any unit (m/s²), mag in any unit (µT),
    /// all in the sensor frame; dtS > 0 the time since the previous sample.
    /// A zero or non-finite magnetometer gives the gravity-only (IMU) step of the
    /// paper; a zero or non-finite accelerometer gives gyroscope integration only.
    /// Never throws; the returned flags say what was used.
    MargFlags update(const Eigen::Vector3d& gyrRadPerS, const Eigen::Vector3d& accMPerS2,
                     const Eigen::Vector3d& magUT, double dtS);

    /// q_ENU_s, sensor to East–North–Up.
    [[nodiscard]] Eigen::Quaterniond quaternion() const;
    /// q_NWU_s, the filter's own Earth frame.
    [[nodiscard]] const Eigen::Quaterniond& quaternionNwu() const { return m_state.q_NWU_s; }

    [[nodiscard]] const Params& params() const { return m_params; }
    /// @throws std::invalid_argument like the constructor.
    void setParams(const Params& params);
    [[nodiscard]] const State& state() const { return m_state; }
    void setState(const State& state);
    [[nodiscard]] const Diagnostics& diagnostics() const { return m_diag; }
    /// Back to the identity orientation, not initialised.
    void reset();

private:
    Params m_params;
    State m_state;
    Diagnostics m_diag;
};

}  // namespace armrehab::core
