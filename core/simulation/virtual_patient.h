// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The virtual patient (issue 3, item 7): from a Scenario, a session in the
// contract format (../shared/spec/session-format.md) plus ground truth.
//
// Model (docs/simulation.md has the details and the truth CSV columns):
//  - timeline: MARG still on the dock [0, dock], hand carry to the shoulder,
//    settle, reference pose q = 0 (shoulder frame R_r_s0 = P · R_P_s0, with
//    the patient frame P = Rot_z(patient yaw)), then the roulette exercise;
//  - the hand follows minimum-jerk straight paths centre → target → centre
//    with holds; the handle height is constant and only its yaw changes
//    (planar robot): at each instant the five joints solve the 5 equations
//    "handle position = path point (3)" and "handle z axis vertical (2)" by
//    Newton's method on the Table 1 chain; the handle yaw follows from FK;
//  - trunk compensation moves and tilts the shoulder frame towards the
//    current target in proportion to the movement's progress;
//  - sensors are computed from the true kinematics: specific force
//    R_r_sᵀ (p̈ − g) from fourth-order central differences of the sensor
//    position, body angular rate from central differences of its
//    orientation, magnetic field R_r_mᵀ (B_earth + disturbance), then bias
//    and white noise;
//  - a left arm is simulated as its right-arm mirror twin (inputs in r
//    mirrored by M = diag(−1, 1, 1)) and every output is mirrored back with
//    the rules of docs/conventions.md, so it is the exact mirror image.
// Deterministic: the same scenario (seed included) gives identical output.

#include "core/kinematics/arm_model.h"
#include "core/session/session_data.h"
#include "core/simulation/scenario.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <filesystem>
#include <string>
#include <vector>

namespace armrehab::core::sim {

/// Phase of the session a sample belongs to (truth CSV column `phase`).
enum class Phase : int { Dock = 0, Carry = 1, Settle = 2, Reference = 3, Exercise = 4, Tail = 5, MagRotation = 6 };

/// Ground truth at one robot sample (all in the real robot frame r; for a
/// left arm joint angles are those of the mirrored right arm, per convention).
struct TruthSample {
    double t = 0.0;
    JointVector qRad = JointVector::Zero();
    Eigen::Isometry3d T_r_s0 = Eigen::Isometry3d::Identity();  ///< shoulder frame pose
    Eigen::Vector3d p_elbow_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d p_wrist_r = Eigen::Vector3d::Zero();
    Eigen::Isometry3d T_r_ee = Eigen::Isometry3d::Identity();  ///< noise-free handle pose
    Phase phase = Phase::Dock;
    int movement = 0;  ///< 1-based movement number during a movement (incl. its holds), else 0
    int target = -1;   ///< target index of that movement, else −1
};

/// One roulette movement as simulated.
struct MovementTruth {
    int index = 0;            ///< 1-based
    int target = 0;           ///< target index
    Eigen::Vector3d target_r = Eigen::Vector3d::Zero();  ///< target position of the handle in r
    double tStartS = 0.0;     ///< leaves the centre
    double tAtTargetS = 0.0;  ///< reaches the target
    double tLeaveTargetS = 0.0;
    double tAtCenterS = 0.0;  ///< back at the centre
    double tEndS = 0.0;       ///< end of the following centre hold
};

/// Facts of the simulation that are not in the session (true values).
struct SimulationFacts {
    Eigen::Matrix3d R_e_acc_true = Eigen::Matrix3d::Identity();  ///< true accelerometer mounting
    Eigen::Vector3d p_e_acc = Eigen::Vector3d::Zero();           ///< accelerometer position in e
    Eigen::Matrix3d R_s0_m = Eigen::Matrix3d::Identity();        ///< MARG mounting on the shoulder
    Eigen::Vector3d p_s0_m = Eigen::Vector3d::Zero();            ///< MARG position in s0
    Eigen::Vector3d earthField_r_UT = Eigen::Vector3d::Zero();   ///< undisturbed field in r
    Eigen::Vector3d p_shoulder_ref_r = Eigen::Vector3d::Zero();  ///< shoulder during the reference pose
    std::vector<TimeInterval> gapsRobot, gapsArmAcc, gapsMarg;    ///< gaps applied (explicit + random)
    double sessionEndS = 0.0;
};

struct SimulationOutput {
    SessionData session;               ///< what the sensors and the robot report
    std::vector<TruthSample> truth;    ///< one per robot sample, same times
    std::vector<MovementTruth> movements;
    SimulationFacts facts;
};

/// Runs the scenario.
/// @throws std::invalid_argument if the scenario is physically impossible
///         (e.g. a target the arm cannot reach within the joint limits).
SimulationOutput simulate(const Scenario& scenario);

/// Header of the truth CSV:
/// t,q1,q2,q3,q4,q5,sx,sy,sz,sqw,sqx,sqy,sqz,ex,ey,ez,wx,wy,wz,phase,movement,target
std::vector<std::string> truthCsvColumns();

/// Writes the truth CSV (docs/simulation.md).
/// @throws std::runtime_error naming the file on a write failure.
void writeTruthCsv(const std::filesystem::path& file, const std::vector<TruthSample>& truth,
                   int significantDigits = 10);

}  // namespace armrehab::core::sim
