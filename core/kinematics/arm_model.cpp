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

namespace {

struct CosSin {
    double c = 1.0;
    double s = 0.0;
};

/// cos and sin of a constant of the DH table. The quarter turns of Table 1 are
/// exact (std::cos(π/2) is 6e-17, not 0): the transforms stay exact
/// permutations where they should, and no sin/cos is computed per sample for
/// a constant (issue 9: they were a fifth of the closed form's cost).
[[gnu::always_inline]] inline CosSin constantCosSin(double a) {
    if (a == 0.0) return {1.0, 0.0};
    if (a == kPi / 2.0) return {0.0, 1.0};
    if (a == -kPi / 2.0 || a == 3.0 * kPi / 2.0) return {0.0, -1.0};
    if (a == kPi || a == -kPi) return {-1.0, 0.0};
    return {std::cos(a), std::sin(a)};
}

/// cos and sin of θ = offset + q from those of q (angle addition).
[[gnu::always_inline]] inline CosSin thetaCosSin(const DhRow& row, const CosSin& q) {
    const CosSin o = constantCosSin(row.thetaOffsetRad);
    return {o.c * q.c - o.s * q.s, o.s * q.c + o.c * q.s};
}

CosSin cosSin(double a) { return {std::cos(a), std::sin(a)}; }

/// cos and sin of atan2(y, x) without a trigonometric call; the angle itself
/// where (x, y) = 0 (the value atan2 gave).
CosSin cosSinOfAtan2(double y, double x, double angle) {
    const double r = std::sqrt(x * x + y * y);
    if (!(r > 0.0) || !std::isfinite(r)) return cosSin(angle);
    return {x / r, y / r};
}

/// out = T · A(row, θ) with cos/sin of θ given: the product written out for
/// the DH structure (A's last row is (0, sin α, cos α), its translation
/// (a cos θ, a sin θ, d)). `out` may alias `T`.
[[gnu::always_inline]] inline void appendDh(const Eigen::Isometry3d& T, const DhRow& row, const CosSin& theta,
                                            Eigen::Isometry3d& out) {
    const CosSin al = constantCosSin(row.alphaRad);
    const Eigen::Vector3d r0 = T.linear().col(0), r1 = T.linear().col(1), r2 = T.linear().col(2);
    const Eigen::Vector3d p = T.translation();
    const Eigen::Vector3d c0 = theta.c * r0 + theta.s * r1;
    const Eigen::Vector3d u = theta.c * r1 - theta.s * r0;
    out.linear().col(0) = c0;
    out.linear().col(1) = al.c * u + al.s * r2;
    out.linear().col(2) = al.c * r2 - al.s * u;
    out.translation() = p + row.aM * c0 + row.dM * r2;
}

}  // namespace

Eigen::Isometry3d dhTransform(const DhRow& row, double qRad) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    appendDh(Eigen::Isometry3d::Identity(), row, thetaCosSin(row, cosSin(qRad)), T);
    return T;
}

void forwardKinematics(const ArmModel& model, const JointVector& q, ArmKinematics& out) {
    const auto table = model.dhTable();
    out.T_s0_i[0] = Eigen::Isometry3d::Identity();
    for (std::size_t i = 0; i < static_cast<std::size_t>(kArmDof); ++i) {
        out.T_s0_i[i + 1] = Eigen::Isometry3d::Identity();
        appendDh(out.T_s0_i[i], table[i], thetaCosSin(table[i], cosSin(q[static_cast<Eigen::Index>(i)])),
                 out.T_s0_i[i + 1]);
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
    const double q2 = std::atan2(ay, std::sqrt(ny * ny + oy * oy));
    const double q3 = std::atan2(az, -ax);
    return {q1, q2, q3};
}

Eigen::Vector3d orientationError(const Eigen::Matrix3d& R_desired, const Eigen::Matrix3d& R_actual) {
    const Eigen::AngleAxisd aa(R_desired * R_actual.transpose());
    return aa.angle() * aa.axis();
}

ArmIkResult inverseKinematics(const ArmModel& model, const Eigen::Matrix3d& R_s0_e, const Eigen::Isometry3d& T_s0_w) {
    // The closed form runs twice per candidate and pass for every robot
    // sample: every cos/sin below comes from the atan2 arguments instead of a
    // trigonometric call (identical to rounding), and the DH products are
    // written out (appendDh). Every angle is an atan2, already in (−π, π].
    ArmIkResult result;
    const auto table = model.dhTable();
    JointVector& q = result.qRad;
    const double ny = R_s0_e(0, 1), oy = R_s0_e(1, 1), ay = R_s0_e(2, 1), ax = R_s0_e(2, 0), az = R_s0_e(2, 2);
    const double h = std::sqrt(ny * ny + oy * oy);
    q[0] = std::atan2(-ny, oy);
    q[1] = std::atan2(ay, h);
    q[2] = std::atan2(az, -ax);
    const CosSin c1 = cosSinOfAtan2(-ny, oy, q[0]);
    const CosSin c2 = cosSinOfAtan2(ay, h, q[1]);
    const CosSin c3 = cosSinOfAtan2(az, -ax, q[2]);

    // Frame 3 (elbow) from q1..q3; the wrist lies at l_f (cos q4, sin q4, 0) in
    // it (A4·A5 of Table 1): the signed form of the cosine law of Eq. 23.
    Eigen::Isometry3d T_s0_3 = Eigen::Isometry3d::Identity();
    appendDh(T_s0_3, table[0], thetaCosSin(table[0], c1), T_s0_3);
    appendDh(T_s0_3, table[1], thetaCosSin(table[1], c2), T_s0_3);
    appendDh(T_s0_3, table[2], thetaCosSin(table[2], c3), T_s0_3);
    const Eigen::Vector3d w_3 = T_s0_3.linear().transpose() * (T_s0_w.translation() - T_s0_3.translation());
    q[kElbowFlexion] = std::atan2(w_3.y(), w_3.x());
    const CosSin c4 = cosSinOfAtan2(w_3.y(), w_3.x(), q[kElbowFlexion]);

    // Forearm: R_4_5 = Rot_z(q5) by Table 1 (row 5 has α = 0).
    Eigen::Isometry3d T_s0_4 = Eigen::Isometry3d::Identity();
    appendDh(T_s0_3, table[3], thetaCosSin(table[3], c4), T_s0_4);
    const Eigen::Vector3d x_w = T_s0_w.linear().col(0);
    const double r00 = T_s0_4.linear().col(0).dot(x_w), r10 = T_s0_4.linear().col(1).dot(x_w);
    q[kForearmPronation] = std::atan2(r10, r00);
    const CosSin c5 = cosSinOfAtan2(r10, r00, q[kForearmPronation]);

    Eigen::Isometry3d T_fk = Eigen::Isometry3d::Identity();
    appendDh(T_s0_4, table[4], thetaCosSin(table[4], c5), T_fk);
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
