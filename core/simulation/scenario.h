// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Scenario of the virtual patient (issue 3, item 7): everything the simulator
// needs to write a session in the contract format plus its ground truth.
// The JSON form, every field with unit and default, is documented in
// docs/simulation.md; parseScenario() rejects unknown keys (typos) and
// out-of-range values with io::FileFormatError naming file, line and key.
//
// Angles are radians in this struct (degrees in the JSON, suffix _deg),
// lengths metres, times seconds, rates Hz, fields µT.

#include "core/io/json.h"
#include "core/kinematics/arm_model.h"
#include "core/kinematics/arm_side.h"
#include "core/session/session_data.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <limits>
#include <filesystem>
#include <string>
#include <vector>

namespace armrehab::core::sim {

/// Sampling of one stream: nominal rate, jitter of the sampling instants,
/// random drops and gaps. Samples are taken at the jittered instants and
/// stamped with them (the session clock is exact; the spacing is not).
struct StreamTiming {
    StreamTiming() = default;
    explicit StreamTiming(double rate) : rateHz(rate) {}
    double rateHz = 100.0;          ///< nominal rate, (1, 2000] Hz
    double jitterS = 0.0;           ///< std of the sampling instant, s (clipped at ±0.45/rate)
    double dropProbability = 0.0;   ///< each sample independently lost, [0, 0.5]
    std::vector<TimeInterval> gaps; ///< explicit gaps (no samples inside), s
    int randomGaps = 0;             ///< extra gaps placed at random during the exercise
    double randomGapDurationS = 0.5;  ///< duration of each random gap, s
};

struct RobotParams {
    StreamTiming timing = StreamTiming(100.0);
    double positionNoiseM = 0.0;  ///< white noise std per axis on p_r_ee, m
    double yawNoiseRad = 0.0;     ///< white noise std on the handle yaw, rad
};

struct ArmAccParams {
    StreamTiming timing = StreamTiming(102.4);
    double noiseMPerS2 = 0.0;                            ///< white noise std per axis
    Eigen::Vector3d biasMPerS2 = Eigen::Vector3d::Zero();  ///< constant bias, in acc
    /// R_e_acc written to meta.json (nominal mounting).
    Eigen::Matrix3d R_e_acc = Eigen::Matrix3d::Identity();
    /// Angle between the true and the nominal mounting, rad: true R_e_acc =
    /// nominal · AngleAxis(mountingErrorRad, mountingErrorAxis).
    double mountingErrorRad = 0.0;
    /// Axis (in acc) of the mounting error; zero vector: random (from the seed),
    /// perpendicular to acc's y axis so that it tilts the sensor.
    Eigen::Vector3d mountingErrorAxis = Eigen::Vector3d::Zero();
    /// Sensor position in e; NaN x: default (middle of the upper arm, 4 cm lateral).
    Eigen::Vector3d p_e_acc = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    /// Soft-tissue wobble: the sensor oscillates on the skin with amplitudes
    /// proportional to the hand speed relative to its peak (0 at rest).
    double wobbleAngleRad = 0.0;      ///< peak rotation amplitude
    double wobbleTranslationM = 0.0;  ///< peak translation amplitude
    double wobbleFrequencyHz = 5.0;
};

struct MargParams {
    StreamTiming timing = StreamTiming(102.4);
    double accNoiseMPerS2 = 0.0;
    Eigen::Vector3d accBiasMPerS2 = Eigen::Vector3d::Zero();
    double gyrNoiseRadPerS = 0.0;
    Eigen::Vector3d gyrBiasRadPerS = Eigen::Vector3d::Zero();  ///< initial gyroscope bias, in m
    double gyrBiasWalkRadPerSSqrtS = 0.0;  ///< bias random walk density, rad/s/√s
    double magNoiseUT = 0.0;
    Eigen::Vector3d magBiasUT = Eigen::Vector3d::Zero();  ///< hard-iron offset, in m
    /// Soft-iron distortion: raw = magSoftIronDistortion · m_true + magBiasUT
    /// (so the calibration that undoes it is soft = this⁻¹, hard = magBiasUT).
    Eigen::Matrix3d magSoftIronDistortion = Eigen::Matrix3d::Identity();
    /// Write the true sensor calibration into meta.json `marg_calibration`
    /// (hard iron, soft iron = distortion⁻¹, initial gyroscope bias), as a
    /// calibration wizard would.
    bool writeCalibration = false;
    /// MARG orientation on the shoulder relative to the patient frame P
    /// (x right, y forward, z up): R_P_m.
    Eigen::Matrix3d R_P_m = Eigen::Matrix3d::Identity();
    Eigen::Vector3d offsetP = Eigen::Vector3d(0.0, 0.0, 0.03);  ///< MARG position from the shoulder, in P
    Eigen::Vector3d dockPosition_r = Eigen::Vector3d(0.35, 0.25, 0.0);  ///< dock location, m
    Eigen::Matrix3d R_r_m_dock = Eigen::Matrix3d::Identity();          ///< written to meta.json
};

struct EarthField {
    double magnitudeUT = 45.0;
    double inclinationRad = 60.0 * EIGEN_PI / 180.0;  ///< dip below the horizon (north hemisphere > 0)
    double yawRobotToEnuRad = 30.0 * EIGEN_PI / 180.0; ///< R_ENU_r = Rot_z(yaw)
};

/// A ferrous robot base bends the field near the calibration dock: the field
/// added at distance d from the dock position is
/// magnitudeUT · direction_r / (1 + (d / extentM)³) (a dipole-like fall-off:
/// 1/2 at d = extent, ≈ 6 % at 2.5 · extent).
struct DockDistortion {
    double magnitudeUT = 0.0;                                   ///< at the dock, µT (0: none)
    Eigen::Vector3d direction_r = Eigen::Vector3d::UnitX();    ///< direction in r (normalised)
    double extentM = 0.1;                                      ///< fall-off distance, m
    [[nodiscard]] Eigen::Vector3d fieldAt(const Eigen::Vector3d& p_r, const Eigen::Vector3d& dock_r) const {
        if (magnitudeUT == 0.0) return Eigen::Vector3d::Zero();
        const double x = (p_r - dock_r).norm() / extentM;
        return magnitudeUT / (1.0 + x * x * x) * direction_r.normalized();
    }
};

struct MagneticDisturbance {
    TimeInterval window;
    double rampS = 0.5;                                ///< linear onset/offset inside the window
    Eigen::Vector3d field_r_UT = Eigen::Vector3d::Zero();  ///< field added in r at full strength
};

/// Trunk compensation, growing with the hand's distance from the centre
/// (0 at the centre, 1 on the circle).
struct TrunkParams {
    double translationPeakM = 0.0;  ///< shoulder translation towards the target
    double leanPeakRad = 0.0;       ///< tilt of the shoulder frame towards the target
    double twistPeakRad = 0.0;      ///< rotation about vertical towards the side of the target
};

struct ExerciseParams {
    Eigen::Vector3d center_r = Eigen::Vector3d(0.0, 0.45, 0.10);
    double radiusM = 0.18;
    int targets = 8;
    int movements = 24;  ///< ≥ 1
    double firstTargetRad = 0.0;  ///< angle of target 0 from +x of r, counter-clockwise
    bool randomOrder = false;     ///< false: targets in turn; true: random (seeded)
    /// Explicit target order (e.g. the one the application's roulette game
    /// chose): when non-empty, movement k (0-based) goes to target
    /// targetOrder[k % size()], and randomOrder is ignored. Each index in
    /// [0, targets); simulate() throws std::invalid_argument otherwise.
    /// JSON: "target_order": [3, 0, 5, ...].
    std::vector<int> targetOrder;
    double outS = 1.3;            ///< centre → target duration (minimum jerk)
    double backS = 1.3;           ///< target → centre duration
    double holdTargetS = 0.5;
    double holdCenterS = 0.8;
    double durationVariation = 0.1;  ///< uniform ± fraction applied to each duration
    double approachS = 1.5;       ///< reference handle position → centre (if they differ)
    double tailS = 2.0;           ///< still time after the last movement
};

struct Timeline {
    /// Magnetometer calibration by hand before the dock (0: none): the MARG is
    /// lifted 0.5 m above the dock, turned through many orientations (meta.json
    /// `mag_rotation` is the turning part) and put on the dock; the dock then
    /// starts at magRotationS.
    double magRotationS = 0.0;
    double dockS = 5.0;       ///< MARG on the dock: [magRotationS, magRotationS + dockS]
    double carryS = 4.0;      ///< hand carry of the MARG to the shoulder
    double settleS = 3.0;     ///< MARG on the shoulder, patient still, before the reference pose
    double referenceS = 5.0;  ///< reference pose q = 0; the exercise starts at its end
};

struct Scenario {
    std::string name;
    std::uint64_t seed = 1;
    double upperArmLengthM = 0.32;
    double forearmLengthM = 0.25;
    ArmSide side = ArmSide::Right;
    double patientYawRad = 0.0;  ///< patient frame P = Rot_z(yaw); 0: facing +y of r
    /// Reference posture of the shoulder frame relative to upright:
    /// R_r_s0 = P · Rot_y(−abduction) · Rot_x(flexion) · R_P_s0. A hanging upper
    /// arm slightly away from the trunk (abduction > 0) also keeps the planar
    /// handle constraint regular at q = 0 (docs/simulation.md, "Arm motion").
    double referenceAbductionRad = 10.0 * EIGEN_PI / 180.0;
    double referenceFlexionRad = 0.0;
    /// Handle position during the reference pose; NaN x: the exercise centre.
    Eigen::Vector3d referenceHandle_r = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
    double handleYawRefRad = 0.0;  ///< handle yaw during the reference pose
    /// Posture held in the reference pose (and before it), rad; 0: the
    /// paper's q = 0. The shoulder stays where the q = 0 posture would put it
    /// (same patient, same chair); the handle is wherever this posture puts
    /// it. Written to meta.json reference_pose.q_rad when non-zero. After the
    /// reference pose the arm blends into the exercise's posture within
    /// referenceReleaseS (minimum jerk).
    JointVector referenceQRad = JointVector::Zero();
    double referenceReleaseS = 1.5;
    /// Posture cost of the arm's two redundant degrees of freedom (the handle
    /// position fixes three): (handle tilt / σ_tilt)² + Σ (q_i / σ_q)².
    double handleTiltSigmaRad = 0.1;
    double postureSigmaRad = 1.0;
    Eigen::Vector3d p_ee_w = Eigen::Vector3d(0.0, -0.07, 0.03);  ///< wrist position in ee, m
    Timeline timeline;
    ExerciseParams exercise;
    TrunkParams trunk;
    EarthField earth;
    DockDistortion dockDistortion;
    std::vector<MagneticDisturbance> disturbances;
    RobotParams robot;
    ArmAccParams armAcc;
    MargParams marg;
    int csvSignificantDigits = 10;  ///< digits of the session and truth CSV numbers
};

/// Builds a scenario from its JSON document (docs/simulation.md).
/// @throws io::FileFormatError naming file, line, column and key.
Scenario parseScenario(const io::JsonValue& doc);
/// Reads a scenario file. @throws io::FileFormatError.
Scenario readScenarioFile(const std::filesystem::path& file);

/// R = Rot_z(yaw) · Rot_y(pitch) · Rot_x(roll) (angles in radians).
Eigen::Matrix3d rotationFromRollPitchYaw(double rollRad, double pitchRad, double yawRad);

}  // namespace armrehab::core::sim
