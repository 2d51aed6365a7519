// SPDX-License-Identifier: GPL-3.0-or-later
// The frame conventions of meta.json and the streams (R_e_acc, T_ee_w, q_r_ee,
// gravity along +z, row-major matrices, scalar-first quaternions) anchored by
// a pose worked out by hand below — neither the simulator nor the session
// reconstructor produced any number here. The simulator and the reconstructor
// share these conventions, so a mistake made in both (a transposed mounting,
// x-y-z-w quaternions, gravity read as −9.81 on the up axis) passes every
// simulated accuracy test; it cannot pass this one.
//
// The pose, on paper (session-format.md, docs/conventions.md, Table 1):
//
//  * Arm: l_u = 0.30 m, l_f = 0.25 m, q = 0. DH frames at q = 0 (standard DH,
//    T = Rz(θ)·Tz(d)·Tx(a)·Rx(α)):
//      row 1 (θ = 90°, α = 90°):  x1 = y0, y1 = z0, z1 = x0
//      row 2 (θ = 270°, α = 90°): x2 = −z0, y2 = x0, z2 = −y0
//      row 3 (d = l_u along z2 = −y0, α = −90°): elbow at (0, −l_u, 0),
//            x3 = −z0, y3 = y0, z3 = x0      → R_s0_e = [[0,0,1],[0,1,0],[−1,0,0]]
//      row 4 (θ = 90°, α = 90°):  x4 = y3 = y0, y4 = z3 = x0, z4 = x3 = −z0
//      row 5 (d = l_f along z4 = −z0): wrist at (0, −l_u, −l_f),
//            x5 = y0, y5 = x0, z5 = −z0     → R_s0_w = [[0,1,0],[1,0,0],[0,0,−1]]
//    (upper arm along −y of s0, forearm along −z: the contract's statement.)
//  * Shoulder frame: R_r_s0 = Rx(+90°) = [[1,0,0],[0,0,−1],[0,1,0]] (y_s0 = z_r,
//    z_s0 = −y_r): the upper arm hangs down (−y_s0 = −z_r) and the forearm
//    points forward (−z_s0 = +y_r). Shoulder at p_s = (0.20, 0.10, 0.45) m, so
//    elbow p_e = (0.20, 0.10, 0.15), wrist p_w = (0.20, 0.35, 0.15).
//    R_r_e = R_r_s0·R_s0_e: columns x_e = (0,1,0), y_e = (0,0,1), z_e = (1,0,0).
//    R_r_w = R_r_s0·R_s0_w: columns x_w = (0,0,1), y_w = (1,0,0), z_w = (0,1,0).
//  * Gravity: "up" in r is +z; in e it is R_e_r·z = (x_e·z, y_e·z, z_e·z) = (0,1,0).
//    An accelerometer at rest reads +9.81 on the axis pointing up.
//    Mounting R_e_acc = Rz(+90°) = [[0,−1,0],[1,0,0],[0,0,1]] (row-major in
//    JSON): the reading is R_acc_e·(0, 9.81, 0) = Rz(−90°)·(0, 9.81, 0) = (9.81, 0, 0).
//  * Handle: R_r_ee = Rz(180°), q_r_ee = (w, x, y, z) = (0, 0, 0, 1).
//    R_ee_w = R_r_eeᵀ·R_r_w = Rz(180°)·R_r_w: columns (0,0,1), (−1,0,0), (0,−1,0),
//    i.e. rows [[0,−1,0],[0,0,−1],[1,0,0]]. With p_ee_w = (0.03, 0, −0.06) m,
//    T_r_w = T_r_ee·T_ee_w puts the wrist at p_r_ee + Rz(180°)·p_ee_w =
//    p_r_ee + (−0.03, 0, −0.06), so p_r_ee = p_w − that = (0.23, 0.35, 0.21).
//  None of the matrices above is symmetric, and q = (0,0,0,1) read as x-y-z-w
//  would be the identity: every transposition or order mistake changes a number.
#include "core/kinematics/arm_model.h"
#include "core/reconstruction/arm_solver.h"
#include "core/session/session_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace armrehab::core {
namespace {

namespace fs = std::filesystem;

const Eigen::Vector3d kShoulder(0.20, 0.10, 0.45);
const Eigen::Vector3d kElbow(0.20, 0.10, 0.15);
const Eigen::Vector3d kWrist(0.20, 0.35, 0.15);
const Eigen::Vector3d kHandle(0.23, 0.35, 0.21);

Eigen::Matrix3d rows(std::initializer_list<std::initializer_list<double>> r) {
    Eigen::Matrix3d m;
    int i = 0;
    for (const auto& row : r) {
        int j = 0;
        for (double v : row) m(i, j++) = v;
        ++i;
    }
    return m;
}

class MetaConventions : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() / ("armrehab_conventions_" + std::to_string(::getpid()) + "_" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
        write("meta.json", R"({
  "format": "armrehab-session",
  "version": 1,
  "subject": { "upper_arm_length_m": 0.30, "forearm_length_m": 0.25, "side": "right" },
  "T_ee_w": [[0,-1,0,0.03],[0,0,-1,0],[1,0,0,-0.06],[0,0,0,1]],
  "R_e_acc": [[0,-1,0],[1,0,0],[0,0,1]],
  "marg_dock": { "t_start": 0.0, "t_end": 1.0, "R_r_m": [[1,0,0],[0,1,0],[0,0,1]] },
  "reference_pose": { "t_start": 2.0, "t_end": 3.0, "R_r_s0": [[1,0,0],[0,0,-1],[0,1,0]] }
}
)");
        write("robot.csv", "t,px,py,pz,qw,qx,qy,qz\n0.00,0.23,0.35,0.21,0,0,0,1\n0.01,0.23,0.35,0.21,0,0,0,1\n");
        write("arm_acc.csv", "t,ax,ay,az\n0.000,9.81,0,0\n0.010,9.81,0,0\n");
        write("shoulder_marg.csv",
              "t,ax,ay,az,gx,gy,gz,mx,my,mz\n0.000,0,0,9.81,0,0,0,0,20,-40\n0.010,0,0,9.81,0,0,0,0,20,-40\n");
    }
    void TearDown() override { fs::remove_all(m_dir); }
    void write(const char* name, const std::string& text) {
        std::ofstream out(m_dir / name, std::ios::binary | std::ios::trunc);
        out << text;
    }
    fs::path m_dir;
};

TEST_F(MetaConventions, matrices_are_row_major_and_quaternions_scalar_first) {
    const SessionData s = readSession(m_dir);
    // R_e_acc = Rz(+90°): maps the sensor's x onto e's y (v_e = R_e_acc · v_acc).
    EXPECT_TRUE((s.meta.R_e_acc * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-15))
        << "expected R_e_acc·x = y (row-major Rz(90°)), got\n" << s.meta.R_e_acc;
    EXPECT_TRUE(s.meta.R_r_s0_ref.isApprox(rows({{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}), 1e-12)) << s.meta.R_r_s0_ref;
    EXPECT_TRUE((s.meta.R_r_s0_ref * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-15));
    // T_ee_w: rotation rows as written, translation the last column.
    EXPECT_TRUE(s.meta.T_ee_w.linear().isApprox(rows({{0, -1, 0}, {0, 0, -1}, {1, 0, 0}}), 1e-12)) << s.meta.T_ee_w.matrix();
    EXPECT_TRUE(s.meta.T_ee_w.translation().isApprox(Eigen::Vector3d(0.03, 0.0, -0.06), 1e-15));
    // q_r_ee = (w, x, y, z) = (0, 0, 0, 1): 180° about z, maps x to −x.
    ASSERT_EQ(s.robot.size(), 2U);
    EXPECT_TRUE((s.robot[0].q_r_ee * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitX(), 1e-15))
        << "expected Rz(180°), got\n" << s.robot[0].q_r_ee.toRotationMatrix();
    EXPECT_TRUE(s.robot[0].p_r_ee.isApprox(kHandle, 1e-15));
    // The wrist by the contract's formula T_r_w = T_r_ee · T_ee_w.
    Eigen::Isometry3d T_r_ee = Eigen::Isometry3d::Identity();
    T_r_ee.linear() = s.robot[0].q_r_ee.toRotationMatrix();
    T_r_ee.translation() = s.robot[0].p_r_ee;
    const Eigen::Isometry3d T_r_w = T_r_ee * s.meta.T_ee_w;
    EXPECT_LT((T_r_w.translation() - kWrist).norm(), 1e-12) << "expected the wrist at " << kWrist.transpose() << ", got "
                                                            << T_r_w.translation().transpose();
    EXPECT_TRUE(T_r_w.linear().isApprox(rows({{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}), 1e-12)) << T_r_w.linear();
}

TEST_F(MetaConventions, table_1_at_q_zero_is_the_pose_worked_out_by_hand) {
    ArmModel model;
    model.upperArmLengthM = 0.30;
    model.forearmLengthM = 0.25;
    const ArmKinematics k = forwardKinematics(model, JointVector::Zero());
    EXPECT_TRUE(k.T_s0_e().translation().isApprox(Eigen::Vector3d(0, -0.30, 0), 1e-12)) << k.T_s0_e().translation().transpose();
    EXPECT_TRUE(k.T_s0_w().translation().isApprox(Eigen::Vector3d(0, -0.30, -0.25), 1e-12)) << k.T_s0_w().translation().transpose();
    EXPECT_TRUE(k.T_s0_e().linear().isApprox(rows({{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}), 1e-12)) << k.T_s0_e().linear();
    EXPECT_TRUE(k.T_s0_w().linear().isApprox(rows({{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}), 1e-12)) << k.T_s0_w().linear();
}

// The closed-form step on the hand-made streams: with the mounting, the handle
// pose, the wrist offset and the gravity reading exactly as worked out above,
// the arm is at q = 0 with the shoulder, elbow and wrist where they were put.
TEST_F(MetaConventions, the_closed_form_step_finds_the_hand_worked_pose_from_the_files) {
    const SessionData s = readSession(m_dir);
    ArmGeometry g;
    g.model.upperArmLengthM = s.meta.upperArmLengthM;
    g.model.forearmLengthM = s.meta.forearmLengthM;
    g.T_ee_w = s.meta.T_ee_w;
    g.R_e_acc = s.meta.R_e_acc;
    Eigen::Isometry3d T_r_ee = Eigen::Isometry3d::Identity();
    T_r_ee.linear() = s.robot[0].q_r_ee.toRotationMatrix();
    T_r_ee.translation() = s.robot[0].p_r_ee;
    const ArmPoseEstimate est = solveArmClosedForm(g, T_r_ee, s.armAcc[0].accMPerS2, s.meta.R_r_s0_ref, kShoulder);
    EXPECT_LT(est.qRad.cwiseAbs().maxCoeff(), 1e-9) << "expected q = 0, got " << est.qRad.transpose();
    EXPECT_LT((est.p_s_r - kShoulder).norm(), 1e-9) << "expected the shoulder at " << kShoulder.transpose() << ", got "
                                                   << est.p_s_r.transpose();
    EXPECT_LT((est.p_e_r - kElbow).norm(), 1e-9) << "expected the elbow at " << kElbow.transpose() << ", got "
                                                << est.p_e_r.transpose();
    EXPECT_TRUE(est.R_r_e.isApprox(rows({{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}), 1e-9)) << est.R_r_e;
    // Gravity the other way round (a sensor that read −9.81 up) is another arm.
    const ArmPoseEstimate flipped = solveArmClosedForm(g, T_r_ee, -s.armAcc[0].accMPerS2, s.meta.R_r_s0_ref, kShoulder);
    EXPECT_GT((flipped.qRad).cwiseAbs().maxCoeff(), 0.1) << "the sign of the specific force must matter";
}

}  // namespace
}  // namespace armrehab::core
