// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Closed-loop inverse kinematics (paper Eqs. 1–2) on the 6-D hand task:
//
//   q̇ = J⁺(q) · (v_d + K · e),   q(t_{k+1}) = q(t_k) + q̇ · Δt
//
// J is the 6×5 geometric Jacobian of the wrist in s0, v_d the desired wrist
// twist (linear, angular) in s0, e the pose error (position; orientation as
// axis·angle). The paper's K is a 7×7 matrix because its predecessor had a
// 7-DoF arm; here K = gain · I₆ on the 6-D task. Five joints cannot follow an
// arbitrary 6-D task, so J⁺ is a weighted, damped least-squares inverse:
//
//   J⁺ = (Jᵀ W J + λ² I)⁻¹ Jᵀ W,  W = diag(1,1,1, w²,w²,w²)
//
// with w (metres per radian) making orientation errors commensurate with
// position errors, and λ raised smoothly only when the smallest singular
// value of W^½ J drops below a threshold (Nakamura–Chiaverini), which keeps
// the integration stable near singularities (stretched elbow, cos q2 = 0).

#include "core/kinematics/arm_model.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>

namespace armrehab::core {

using Twist = Eigen::Matrix<double, 6, 1>;  ///< (v [m/s], ω [rad/s])

using IkFlags = std::uint32_t;
enum IkFlag : IkFlags {
    kIkOk = 0,
    kIkDamped = 1U << 0,        ///< near a singularity: damping was active
    kIkRateLimited = 1U << 1,   ///< the joint rate hit Params::maxJointRateRadPerS
    kIkInvalidInput = 1U << 2,  ///< dt ≤ 0 or non-finite input: step skipped
    kIkJointLimit = 1U << 3,    ///< a joint was held at its limit
};

class ArmIkIntegrator {
public:
    struct Params {
        /// K = gain·I₆, 1/s, > 0. The paper used 1.5 with a 7-DoF predecessor's
        /// gain matrix; with the feed-forward twist the error decays as e^(−K t),
        /// and K·Δt must stay below 2 for the explicit step to be stable.
        double gainPerS = 20.0;
        /// w: metres of position error equivalent to one radian of orientation
        /// error in the least-squares solve, ≥ 0 (about a forearm length).
        double orientationWeightM = 0.25;
        /// Maximum damping λ_max (m), ≥ 0.
        double dampingMaxM = 0.03;
        /// Damping starts when σ_min of W^½ J falls below this (m), > 0.
        double singularValueThresholdM = 0.03;
        /// Joint rate limit, rad/s, > 0.
        double maxJointRateRadPerS = 8.0;
        /// Hold joints inside the model's limits.
        bool enforceLimits = true;
    };

    struct Diagnostics {
        double positionErrorM = 0.0;       ///< |e_p| before the step
        double orientationErrorRad = 0.0;  ///< |e_o| before the step
        /// Smallest singular value of W^½ J when near the threshold (exact), else
        /// a lower bound of it (1/√trace((JᵀJ)⁻¹), within a factor √5).
        double sigmaMinM = 0.0;
        double dampingM = 0.0;             ///< λ used
    };

    ArmIkIntegrator(ArmModel model, Params params);
    explicit ArmIkIntegrator(ArmModel model) : ArmIkIntegrator(std::move(model), Params()) {}

    /// Sets the joints (e.g. to the closed-form initial conditions, Section 2.6).
    void reset(const JointVector& qRad);

    /// One integration step (Eq. 2): the desired wrist pose in s0 and the
    /// desired twist (feed-forward), both at t_k, advance the joints from t_k
    /// to t_k + dtS. Returns flags; never throws.
    IkFlags step(const Eigen::Isometry3d& T_s0_w_desired, const Twist& twistDesired, double dtS);

    const JointVector& joints() const { return m_q; }
    /// Forward kinematics at joints() (computed once per change of the joints:
    /// step() uses the same, so a caller's FK of the current joints is free).
    const ArmKinematics& kinematics() const {
        if (!m_kinValid) {
            forwardKinematics(m_model, m_q, m_kin);
            m_kinValid = true;
        }
        return m_kin;
    }
    const Diagnostics& diagnostics() const { return m_diag; }
    const Params& params() const { return m_params; }

    /// Pose error (position, axis·angle orientation) of FK(q) against the desired pose, in s0.
    static Twist poseError(const Eigen::Isometry3d& T_desired, const Eigen::Isometry3d& T_actual);

private:
    ArmModel m_model;
    Params m_params;
    JointVector m_q = JointVector::Zero();
    mutable ArmKinematics m_kin;  ///< FK at m_q when m_kinValid
    mutable bool m_kinValid = false;
    Diagnostics m_diag;
};

}  // namespace armrehab::core
