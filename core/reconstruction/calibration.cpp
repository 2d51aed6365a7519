// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/reconstruction/calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace armrehab::core {

Eigen::Quaterniond meanQuaternion(std::span<const Eigen::Quaterniond> qs) {
    if (qs.empty()) return Eigen::Quaterniond::Identity();
    Eigen::Vector4d sum = Eigen::Vector4d::Zero();
    const Eigen::Vector4d first = qs.front().coeffs();
    for (const Eigen::Quaterniond& q : qs) {
        const Eigen::Vector4d c = q.coeffs();
        sum += (c.dot(first) < 0.0) ? Eigen::Vector4d(-c) : c;
    }
    Eigen::Quaterniond mean;
    mean.coeffs() = sum.normalized();
    return mean;
}

Calibration calibrate(const ArmGeometry& nominal, const CalibrationInputs& in) {
    if (!in.accMeanRef.allFinite() || !(in.accMeanRef.norm() > 1e-6)) {
        throw std::invalid_argument(
            "calibration: expected a non-zero mean upper-arm specific force during the reference pose, got none");
    }
    if (!in.T_r_ee_ref.matrix().allFinite() || !in.q_E_m_dock.coeffs().allFinite() ||
        !in.q_E_m_ref.coeffs().allFinite()) {
        throw std::invalid_argument("calibration: expected finite dock and reference-pose data, got NaN");
    }
    Calibration cal;
    cal.R_r_E = in.R_r_m_dock * in.q_E_m_dock.toRotationMatrix().transpose();
    const Eigen::Matrix3d R_r_m_ref = cal.R_r_E * in.q_E_m_ref.toRotationMatrix();
    cal.R_m_s0 = R_r_m_ref.transpose() * in.R_r_s0_ref;

    if (!in.qRef.allFinite()) throw std::invalid_argument("calibration: expected a finite reference posture q_rad, got NaN");
    const ArmKinematics k0 = forwardKinematics(nominal.model, in.qRef);
    const Eigen::Isometry3d T_r_w = in.T_r_ee_ref * nominal.T_ee_w;
    cal.p_s_ref_r = T_r_w.translation() - in.R_r_s0_ref * k0.T_s0_w().translation();

    // Up direction expected in e at q = 0, and the one the mounted sensor reports.
    const Eigen::Matrix3d R_r_e_ref = in.R_r_s0_ref * k0.T_s0_e().linear();
    const Eigen::Vector3d upExpected_e = R_r_e_ref.transpose() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d upMeasured_e = (nominal.R_e_acc * in.accMeanRef).normalized();
    cal.referenceGravityMismatchRad = std::acos(std::clamp(upExpected_e.dot(upMeasured_e), -1.0, 1.0));
    cal.R_e_acc = nominal.R_e_acc;
    if (in.refineAccMounting) {
        const Eigen::Matrix3d correction = minimalRotation(upMeasured_e, upExpected_e);
        cal.R_e_acc = correction * nominal.R_e_acc;
        cal.accMountingCorrectionRad = cal.referenceGravityMismatchRad;
    }
    return cal;
}

}  // namespace armrehab::core
