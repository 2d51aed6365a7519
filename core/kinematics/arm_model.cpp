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
    const auto table = model.dhTable();
    JointVector& q = result.qRad;
    q.head<3>() = shoulderAnglesFromElbowRotation(R_s0_e);

    // Frame 3 (elbow) from q1..q3; the wrist lies at l_f (cos q4, sin q4, 0) in
    // it (A4·A5 of Table 1): the signed form of the cosine law of Eq. 23.
    const Eigen::Isometry3d T_s0_3 = dhTransform(table[0], q[0]) * dhTransform(table[1], q[1]) * dhTransform(table[2], q[2]);
    const Eigen::Vector3d w_3 = T_s0_3.inverse() * T_s0_w.translation();
    q[kElbowFlexion] = std::atan2(w_3.y(), w_3.x());

    // Forearm: R_4_5 = Rot_z(q5) by Table 1 (row 5 has α = 0).
    const Eigen::Isometry3d T_s0_4 = T_s0_3 * dhTransform(table[3], q[kElbowFlexion]);
    const Eigen::Matrix3d R_4_5 = T_s0_4.linear().transpose() * T_s0_w.linear();
    q[kForearmPronation] = std::atan2(R_4_5(1, 0), R_4_5(0, 0));

    for (int i = 0; i < kArmDof; ++i) q[i] = wrapToPi(q[i]);
    const Eigen::Isometry3d T_fk = T_s0_4 * dhTransform(table[4], q[kForearmPronation]);
    // Rotation angle of the residual without its axis: atan2 of the sine (from
    // the skew part) and the cosine (from the trace) stays exact near zero.
    const Eigen::Matrix3d D = T_s0_w.linear().transpose() * T_fk.linear();
    const double sinA = 0.5 * Eigen::Vector3d(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1)).norm();
    const double cosA = 0.5 * (D.trace() - 1.0);
    result.wristOrientationResidualRad = std::atan2(sinA, cosA);
    result.wristPositionResidualM = (T_s0_w.translation() - T_fk.translation()).norm();
    result.withinLimits = model.limits.contains(q);
    return result;
}

}  // namespace armrehab::core
