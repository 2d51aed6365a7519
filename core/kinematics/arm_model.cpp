// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/kinematics/arm_model.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace armrehab::core {
namespace {

constexpr double kPi = EIGEN_PI;

void requireRange(const char* what, double value, double lo, double hi) {
    if (!(value > lo && value < hi) || !std::isfinite(value)) {
        std::ostringstream msg;
        msg << "expected " << what << " in (" << lo << ", " << hi << ") m, got " << value;
        throw std::invalid_argument(msg.str());
    }
}

double wrapToPi(double a) { return std::remainder(a, 2.0 * kPi); }

}  // namespace

bool JointLimits::contains(const JointVector& q, double toleranceRad) const {
    return ((q.array() >= lowerRad.array() - toleranceRad) && (q.array() <= upperRad.array() + toleranceRad)).all();
}

JointVector JointLimits::clamp(const JointVector& q) const { return q.cwiseMax(lowerRad).cwiseMin(upperRad); }

void ArmModel::validate() const {
    requireRange("upper-arm length", upperArmLengthM, 0.15, 0.60);
    requireRange("forearm length", forearmLengthM, 0.12, 0.50);
    if (!(limits.lowerRad.array() < limits.upperRad.array()).all()) {
        throw std::invalid_argument("expected every lower joint limit below its upper limit");
    }
}

std::array<DhRow, kArmDof> ArmModel::dhTable() const {
    // Table 1 of the paper: θ offset, d, a, α.
    return {{
        {kPi / 2.0, 0.0, 0.0, kPi / 2.0},
        {3.0 * kPi / 2.0, 0.0, 0.0, kPi / 2.0},
        {0.0, upperArmLengthM, 0.0, -kPi / 2.0},
        {kPi / 2.0, 0.0, 0.0, kPi / 2.0},
        {0.0, forearmLengthM, 0.0, 0.0},
    }};
}

Eigen::Isometry3d dhTransform(const DhRow& row, double qRad) {
    const double theta = row.thetaOffsetRad + qRad;
    const double ct = std::cos(theta), st = std::sin(theta);
    const double ca = std::cos(row.alphaRad), sa = std::sin(row.alphaRad);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() << ct, -st * ca, st * sa,  //
        st, ct * ca, -ct * sa,            //
        0.0, sa, ca;
    T.translation() << row.aM * ct, row.aM * st, row.dM;
    return T;
}

void forwardKinematics(const ArmModel& model, const JointVector& q, ArmKinematics& out) {
    const auto table = model.dhTable();
    out.T_s0_i[0] = Eigen::Isometry3d::Identity();
    for (int i = 0; i < kArmDof; ++i) {
        out.T_s0_i[static_cast<std::size_t>(i) + 1] =
            out.T_s0_i[static_cast<std::size_t>(i)] * dhTransform(table[static_cast<std::size_t>(i)], q[i]);
    }
}

ArmKinematics forwardKinematics(const ArmModel& model, const JointVector& q) {
    ArmKinematics k;
    forwardKinematics(model, q, k);
    return k;
}

ArmJacobian geometricJacobian(const ArmKinematics& kinematics) {
    // Revolute joint i turns about z of DH frame i−1 (standard DH).
    ArmJacobian J;
    const Eigen::Vector3d p_w = kinematics.T_s0_w().translation();
    for (int i = 0; i < kArmDof; ++i) {
        const Eigen::Isometry3d& T = kinematics.T_s0_i[static_cast<std::size_t>(i)];
        const Eigen::Vector3d z = T.linear().col(2);
        J.block<3, 1>(0, i) = z.cross(p_w - T.translation());
        J.block<3, 1>(3, i) = z;
    }
    return J;
}

Eigen::Vector3d shoulderAnglesFromElbowRotation(const Eigen::Matrix3d& R) {
    // Eq. 19 with the element names of Eq. 20 (n, o, a label the rows):
    //   n_y = R(0,1) = −c2 s1,  o_y = R(1,1) = c1 c2,  a_y = R(2,1) = s2,
    //   a_x = R(2,0) = −c2 c3,  a_z = R(2,2) = c2 s3.
    // Eq. 21 is the cos q2 ≥ 0 branch.
    const double ny = R(0, 1), oy = R(1, 1), ay = R(2, 1), ax = R(2, 0), az = R(2, 2);
    const double q1 = std::atan2(-ny, oy);
    const double q2 = std::atan2(ay, std::hypot(ny, oy));
    const double q3 = std::atan2(az, -ax);
    return {q1, q2, q3};
}

Eigen::Vector3d orientationError(const Eigen::Matrix3d& R_desired, const Eigen::Matrix3d& R_actual) {
    const Eigen::AngleAxisd aa(R_desired * R_actual.transpose());
    return aa.angle() * aa.axis();
}

ArmIkResult inverseKinematics(const ArmModel& model, const Eigen::Matrix3d& R_s0_e, const Eigen::Isometry3d& T_s0_w) {
    ArmIkResult result;
    const Eigen::Vector3d shoulder = shoulderAnglesFromElbowRotation(R_s0_e);
    result.qRad.head<3>() = shoulder;

    // Elbow: build frame 3 from q1..q3, then the wrist lies at
    // l_f (cos q4, sin q4, 0) in it (from A4·A5 of Table 1). This is the signed
    // form of the cosine law of Eq. 23.
    JointVector q = result.qRad;
    q[kElbowFlexion] = 0.0;
    q[kForearmPronation] = 0.0;
    ArmKinematics k;
    forwardKinematics(model, q, k);
    const Eigen::Vector3d w_e = k.T_s0_e().inverse() * T_s0_w.translation();
    result.qRad[kElbowFlexion] = std::atan2(w_e.y(), w_e.x());

    // Forearm: R_4_5 = Rot_z(q5) by Table 1 (row 5 has α = 0).
    q[kElbowFlexion] = result.qRad[kElbowFlexion];
    forwardKinematics(model, q, k);
    const Eigen::Matrix3d R_4_5 = k.T_s0_i[4].linear().transpose() * T_s0_w.linear();
    result.qRad[kForearmPronation] = std::atan2(R_4_5(1, 0), R_4_5(0, 0));

    for (int i = 0; i < kArmDof; ++i) result.qRad[i] = wrapToPi(result.qRad[i]);
    forwardKinematics(model, result.qRad, k);
    result.wristOrientationResidualRad = orientationError(T_s0_w.linear(), k.T_s0_w().linear()).norm();
    result.wristPositionResidualM = (T_s0_w.translation() - k.T_s0_w().translation()).norm();
    result.withinLimits = model.limits.contains(result.qRad);
    return result;
}

}  // namespace armrehab::core
