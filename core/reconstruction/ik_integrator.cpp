// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/reconstruction/ik_integrator.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace armrehab::core {

ArmIkIntegrator::ArmIkIntegrator(ArmModel model, Params params)
    : m_model(std::move(model)), m_params(params) {}

void ArmIkIntegrator::reset(const JointVector& qRad) {
    m_q = qRad;
    m_kinValid = false;
    m_diag = Diagnostics();
}

Twist ArmIkIntegrator::poseError(const Eigen::Isometry3d& T_desired, const Eigen::Isometry3d& T_actual) {
    Twist e;
    e.head<3>() = T_desired.translation() - T_actual.translation();
    e.tail<3>() = orientationError(T_desired.linear(), T_actual.linear());
    return e;
}

IkFlags ArmIkIntegrator::step(const Eigen::Isometry3d& T_s0_w_desired, const Twist& twistDesired, double dtS) {
    if (!(dtS > 0.0) || !std::isfinite(dtS) || !T_s0_w_desired.matrix().allFinite() || !twistDesired.allFinite()) {
        return kIkInvalidInput;
    }
    IkFlags flags = kIkOk;
    const ArmKinematics& kin = kinematics();
    const Twist e = poseError(T_s0_w_desired, kin.T_s0_w());
    m_diag.positionErrorM = e.head<3>().norm();
    m_diag.orientationErrorRad = e.tail<3>().norm();

    const double w = m_params.orientationWeightM;
    ArmJacobian Jw = geometricJacobian(kin);
    Jw.bottomRows<3>() *= w;
    Twist rhs = twistDesired + m_params.gainPerS * e;
    rhs.tail<3>() *= w;

    // σ_min of the weighted Jacobian decides the damping; σ_min² is the
    // smallest eigenvalue of JᵀJ. Fast path: 1/trace((JᵀJ)⁻¹) is a lower bound
    // of it, so when that bound is above the threshold no damping is needed and
    // the eigenvalue problem is skipped (almost every sample in practice).
    const Eigen::Matrix<double, kArmDof, kArmDof> JtJ = Jw.transpose() * Jw;
    const double eps = m_params.singularValueThresholdM;
    const Eigen::LLT<Eigen::Matrix<double, kArmDof, kArmDof>> llt(JtJ);
    double sigmaMin = 0.0;
    bool needExact = llt.info() != Eigen::Success;
    if (!needExact) {
        // trace((L Lᵀ)⁻¹) = ‖L⁻¹‖²_F: L⁻¹ by forward substitution, column by
        // column, in fixed-size loops (Eigen's solve with a matrix right-hand
        // side took the blocked general path: a third of the step, issue 9).
        const Eigen::Matrix<double, kArmDof, kArmDof> L = llt.matrixL();
        double traceInv = 0.0;
        for (int c = 0; c < kArmDof; ++c) {
            double x[kArmDof] = {};
            for (int r = c; r < kArmDof; ++r) {
                double v = r == c ? 1.0 : 0.0;
                for (int k = c; k < r; ++k) v -= L(r, k) * x[k];
                x[r] = v / L(r, r);
                traceInv += x[r] * x[r];
            }
        }
        const double lowerBound2 = 1.0 / traceInv;
        needExact = !(lowerBound2 >= eps * eps);
        sigmaMin = std::sqrt(lowerBound2);  // a lower bound; exact below
    }
    if (needExact) {
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, kArmDof, kArmDof>> eig(JtJ, Eigen::EigenvaluesOnly);
        sigmaMin = std::sqrt(std::max(eig.eigenvalues()(0), 0.0));
    }
    m_diag.sigmaMinM = sigmaMin;
    double lambda2 = 0.0;
    if (sigmaMin < eps) {
        const double r = sigmaMin / eps;
        lambda2 = m_params.dampingMaxM * m_params.dampingMaxM * (1.0 - r * r);
        flags |= kIkDamped;
    }
    m_diag.dampingM = std::sqrt(lambda2);
    const Eigen::Matrix<double, kArmDof, kArmDof> H =
        JtJ + lambda2 * Eigen::Matrix<double, kArmDof, kArmDof>::Identity();
    const bool undamped = lambda2 == 0.0 && llt.info() == Eigen::Success;
    JointVector qdot = undamped ? JointVector(llt.solve(Jw.transpose() * rhs)) : JointVector(H.ldlt().solve(Jw.transpose() * rhs));

    const double maxRate = qdot.cwiseAbs().maxCoeff();
    if (maxRate > m_params.maxJointRateRadPerS) {
        qdot *= m_params.maxJointRateRadPerS / maxRate;
        flags |= kIkRateLimited;
    }
    m_q += qdot * dtS;
    m_kinValid = false;
    if (m_params.enforceLimits && !m_model.limits.contains(m_q, 0.0)) {
        m_q = m_model.limits.clamp(m_q);
        flags |= kIkJointLimit;
    }
    return flags;
}

}  // namespace armrehab::core
