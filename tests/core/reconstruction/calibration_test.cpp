// SPDX-License-Identifier: GPL-3.0-or-later
// Calibration (Eqs. 11, 12, 17) and the accelerometer mounting refinement.
#include "core/reconstruction/calibration.h"

#include "synthetic_arm.h"

#include <gtest/gtest.h>

using namespace armrehab;
using namespace armrehab::core;

namespace {

struct Scene {
    ArmGeometry nominal;
    Eigen::Matrix3d R_e_acc_true;
    Eigen::Matrix3d R_r_E_true;  // robot ← Earth
    Eigen::Matrix3d R_m_s0_true; // MARG mounting on the shoulder
    Eigen::Isometry3d T_r_s0_ref;
    CalibrationInputs inputs;
};

/// `mountingError_e`: true mounting = mountingError_e · nominal (a rotation in e).
Scene makeScene(std::mt19937& rng, const Eigen::Matrix3d& mountingError_e) {
    Scene s;
    s.nominal.model.upperArmLengthM = 0.31;
    s.nominal.model.forearmLengthM = 0.24;
    s.nominal.T_ee_w.translation() = Eigen::Vector3d(0, 0, 0.02);
    s.nominal.R_e_acc = test::randomRotation(rng, EIGEN_PI);
    s.R_e_acc_true = mountingError_e * s.nominal.R_e_acc;
    s.R_r_E_true = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    s.R_m_s0_true = test::randomRotation(rng, EIGEN_PI);
    s.T_r_s0_ref = test::seatedShoulder(rng, 0.0);

    s.inputs.R_r_m_dock = test::randomRotation(rng, EIGEN_PI);
    s.inputs.q_E_m_dock = Eigen::Quaterniond(s.R_r_E_true.transpose() * s.inputs.R_r_m_dock);
    const Eigen::Matrix3d R_r_m_ref = s.T_r_s0_ref.linear() * s.R_m_s0_true.transpose();
    s.inputs.q_E_m_ref = Eigen::Quaterniond(s.R_r_E_true.transpose() * R_r_m_ref);
    s.inputs.R_r_s0_ref = s.T_r_s0_ref.linear();
    ArmGeometry truth = s.nominal;
    truth.R_e_acc = s.R_e_acc_true;
    const auto arm = test::makeArm(truth, JointVector::Zero(), s.T_r_s0_ref);
    s.inputs.accMeanRef = arm.specAcc;
    s.inputs.T_r_ee_ref = arm.T_r_ee;
    return s;
}

}  // namespace

TEST(Calibration, recovers_robot_earth_relation_marg_mounting_and_reference_shoulder) {
    std::mt19937 rng(21);
    const Scene s = makeScene(rng, Eigen::Matrix3d::Identity());
    const Calibration cal = calibrate(s.nominal, s.inputs);
    EXPECT_TRUE(cal.R_r_E.isApprox(s.R_r_E_true, 1e-12));
    EXPECT_TRUE(cal.R_m_s0.isApprox(s.R_m_s0_true, 1e-12));
    EXPECT_LT((cal.p_s_ref_r - s.T_r_s0_ref.translation()).norm(), 1e-12);
    EXPECT_NEAR(cal.accMountingCorrectionRad, 0.0, 1e-7);
    // Eq. 12 + 17 give back the shoulder orientation from any later filter output.
    const Eigen::Matrix3d R_r_s0_later = test::randomRotation(rng, 0.3) * s.T_r_s0_ref.linear();
    const Eigen::Quaterniond q_E_m_later(s.R_r_E_true.transpose() * R_r_s0_later * s.R_m_s0_true.transpose());
    EXPECT_TRUE(cal.shoulderOrientation(q_E_m_later).isApprox(R_r_s0_later, 1e-12));
}

TEST(Calibration, a_tilted_accelerometer_mounting_is_corrected_from_gravity_in_the_reference_pose) {
    std::mt19937 rng(22);
    // 3° about the elbow frame's x axis: horizontal in the reference pose, so observable.
    const Eigen::Matrix3d tilt = Eigen::AngleAxisd(3.0 * EIGEN_PI / 180.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Scene s = makeScene(rng, tilt);
    const Calibration cal = calibrate(s.nominal, s.inputs);
    EXPECT_NEAR(cal.accMountingCorrectionRad, 3.0 * EIGEN_PI / 180.0, 1e-9);
    EXPECT_TRUE(cal.R_e_acc.isApprox(s.R_e_acc_true, 1e-9));

    // In a working pose the refined mounting gives the true shoulder, the nominal one does not.
    ArmGeometry truth = s.nominal;
    truth.R_e_acc = s.R_e_acc_true;
    JointVector q;
    q << 0.2, 0.6, 0.1, -0.3, 0.2;
    const auto arm = test::makeArm(truth, q, s.T_r_s0_ref);
    ArmGeometry refined = s.nominal;
    refined.R_e_acc = cal.R_e_acc;
    const auto good = solveArmClosedForm(refined, arm.T_r_ee, arm.specAcc, arm.T_r_s0.linear(), cal.p_s_ref_r);
    const auto bad = solveArmClosedForm(s.nominal, arm.T_r_ee, arm.specAcc, arm.T_r_s0.linear(), cal.p_s_ref_r);
    EXPECT_LT((good.p_s_r - arm.T_r_s0.translation()).norm(), 1e-8);
    EXPECT_GT((bad.p_s_r - arm.T_r_s0.translation()).norm(), 0.01);  // > 1 cm without the refinement
}

TEST(Calibration, rejects_a_missing_accelerometer_reading_with_a_clear_message) {
    std::mt19937 rng(23);
    Scene s = makeScene(rng, Eigen::Matrix3d::Identity());
    s.inputs.accMeanRef.setZero();
    try {
        (void)calibrate(s.nominal, s.inputs);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("expected a non-zero mean"), std::string::npos);
    }
}

TEST(Calibration, mean_quaternion_handles_the_double_cover) {
    const Eigen::Quaterniond a(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()));
    const Eigen::Quaterniond b(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
    const Eigen::Quaterniond bNeg(-b.w(), -b.x(), -b.y(), -b.z());
    const std::vector<Eigen::Quaterniond> qs{a, bNeg};
    EXPECT_NEAR(Eigen::AngleAxisd(meanQuaternion(qs)).angle(), 0.2, 1e-9);
}
