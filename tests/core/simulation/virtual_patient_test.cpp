// SPDX-License-Identifier: GPL-3.0-or-later
// The virtual patient against independent truth: forward kinematics of the
// truth joints, gravity, integrated gyroscope, the Earth field, the roulette
// geometry, determinism and the configured sampling defects.
#include "core/io/csv_reader.h"
#include "core/kinematics/arm_model.h"
#include "core/kinematics/arm_side.h"
#include "core/session/session_io.h"
#include "core/simulation/virtual_patient.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <unistd.h>

namespace armrehab::core::sim {
namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(ARMREHAB_TEST_DATA_DIR) / "scenarios";
constexpr double kDeg = M_PI / 180.0;

/// A short, noise-free scenario (8 movements) with compensation, so every
/// sensor value can be checked exactly.
Scenario shortScenario(ArmSide side = ArmSide::Right) {
    const std::string text = R"({
      "seed": 5,
      "subject": { "upper_arm_length_m": 0.31, "forearm_length_m": 0.26, "side": "right" },
      "setup": { "patient_yaw_deg": 7, "reference_abduction_deg": 10 },
      "timeline": { "dock_s": 2, "carry_s": 3, "settle_s": 1, "reference_s": 2 },
      "exercise": { "center_r": [0.01, 0.45, 0.10], "radius_m": 0.18, "targets": 8, "movements": 8,
                    "hold_target_s": 0.6, "hold_center_s": 0.8, "tail_s": 1.0, "first_target_deg": 10 },
      "trunk": { "translation_peak_m": 0.06, "lean_peak_deg": 10, "twist_peak_deg": 5 },
      "earth_field": { "magnitude_uT": 45, "inclination_deg": 60, "yaw_robot_to_enu_deg": 30 },
      "magnetic_disturbances": [ { "t_start": 12, "t_end": 16, "ramp_s": 1, "field_r_uT": [10, -5, 3] } ],
      "arm_acc": { "mounting_error_deg": 2.5 },
      "shoulder_marg": { "mounting_rpy_deg": [5, -3, 20], "dock_rpy_deg": [0, 0, 90] }
    })";
    Scenario s = parseScenario(io::parseJson(text, "short.json"));
    s.side = side;
    return s;
}

const SimulationOutput& shortRun() {
    static const SimulationOutput out = simulate(shortScenario());
    return out;
}

Eigen::Isometry3d fk(const SessionMeta& meta, const JointVector& q, int frame) {
    ArmModel model;
    model.upperArmLengthM = meta.upperArmLengthM;
    model.forearmLengthM = meta.forearmLengthM;
    return forwardKinematics(model, q).T_s0_i[static_cast<std::size_t>(frame)];
}

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
    return Eigen::AngleAxisd(a.transpose() * b).angle();
}

TEST(Scenario, shipped_scenarios_parse_and_match_the_issue) {
    const Scenario still = readScenarioFile(kScenarios / "still_trunk.json");
    EXPECT_EQ(still.trunk.translationPeakM, 0.0);
    EXPECT_EQ(still.trunk.leanPeakRad, 0.0);
    const Scenario strong = readScenarioFile(kScenarios / "strong_compensation.json");
    EXPECT_GE(strong.trunk.translationPeakM, 0.06);
    EXPECT_GE(strong.trunk.leanPeakRad, 10.0 * kDeg - 1e-12);
    const Scenario drops = readScenarioFile(kScenarios / "dropouts_51hz.json");
    EXPECT_EQ(drops.armAcc.timing.rateHz, 51.2);
    EXPECT_EQ(drops.marg.timing.rateHz, 51.2);
    EXPECT_GT(drops.marg.timing.dropProbability, 0.0);
    EXPECT_GT(drops.marg.gyrBiasRadPerS.norm(), 0.0);
    EXPECT_FALSE(drops.disturbances.empty());
    EXPECT_GE(drops.armAcc.mountingErrorRad, 2.0 * kDeg);
    EXPECT_LE(drops.armAcc.mountingErrorRad, 3.0 * kDeg);
    EXPECT_EQ(readScenarioFile(kScenarios / "left_arm.json").side, ArmSide::Left);
}

TEST(Scenario, typos_and_out_of_range_values_are_errors_with_position) {
    try {
        (void)parseScenario(io::parseJson("{\n \"trunk\": {\"lean_peak_degs\": 3}\n}", "s.json"));
        FAIL();
    } catch (const io::FileFormatError& e) {
        EXPECT_EQ(e.line(), 2u);
        EXPECT_NE(e.problem().find("unknown key 'lean_peak_degs'"), std::string::npos) << e.what();
    }
    try {
        (void)parseScenario(io::parseJson("{\"arm_acc\": {\"rate_hz\": -5}}", "s.json"));
        FAIL();
    } catch (const io::FileFormatError& e) {
        EXPECT_NE(e.problem().find("expected a value in (0, 2000] at 'arm_acc.rate_hz', got -5"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW((void)parseScenario(io::parseJson("{\"subject\": {\"side\": \"up\"}}", "s.json")), io::FileFormatError);
    EXPECT_THROW((void)parseScenario(io::parseJson("{\"exercise\": {\"order\": \"zigzag\"}}", "s.json")),
                 io::FileFormatError);
}

TEST(Scenario, unreachable_targets_are_rejected) {
    Scenario s = shortScenario();
    s.exercise.radiusM = 0.45;
    EXPECT_THROW((void)simulate(s), std::invalid_argument);
}

TEST(VirtualPatient, robot_pose_is_forward_kinematics_of_the_truth_joints) {
    const SimulationOutput& out = shortRun();
    const SessionData& s = out.session;
    ASSERT_EQ(s.robot.size(), out.truth.size());
    const Eigen::Isometry3d T_w_ee = s.meta.T_ee_w.inverse();
    double maxPos = 0.0;
    double maxRot = 0.0;
    for (std::size_t i = 0; i < s.robot.size(); ++i) {
        const TruthSample& t = out.truth[i];
        ASSERT_EQ(t.t, s.robot[i].t);
        const Eigen::Isometry3d T_r_ee = t.T_r_s0 * fk(s.meta, t.qRad, 5) * T_w_ee;
        maxPos = std::max(maxPos, (T_r_ee.translation() - s.robot[i].p_r_ee).norm());
        maxRot = std::max(maxRot, angleBetween(T_r_ee.linear(), s.robot[i].q_r_ee.toRotationMatrix()));
        EXPECT_NEAR(s.robot[i].p_r_ee.z(), 0.10, 1e-12);  // planar robot: constant height
        EXPECT_LT((t.p_elbow_r - (t.T_r_s0 * fk(s.meta, t.qRad, 3)).translation()).norm(), 1e-12);
        // The contract's wrist formula T_r_w = T_r_ee · T_ee_w (session-format.md)
        // with meta.json's T_ee_w and the noise-free handle pose gives the true
        // wrist of the FK chain (p_wrist_r), and the robot stream's handle pose
        // — written from the same world — carries the same handle position.
        EXPECT_LT((t.p_wrist_r - (t.T_r_ee * s.meta.T_ee_w).translation()).norm(), 1e-12) << "t = " << t.t;
        EXPECT_LT((t.p_wrist_r - (t.T_r_s0 * fk(s.meta, t.qRad, 5)).translation()).norm(), 1e-12) << "t = " << t.t;
    }
    // T_ee_w is the scenario's wrist offset in the handle (p_ee_w, default
    // (0, −0.07, 0.03) m in ee, scenario.h) and a proper rotation.
    EXPECT_LT((s.meta.T_ee_w.translation() - shortScenario().p_ee_w).norm(), 1e-15)
        << "expected T_ee_w's translation " << shortScenario().p_ee_w.transpose() << ", got "
        << s.meta.T_ee_w.translation().transpose();
    EXPECT_NEAR(s.meta.T_ee_w.linear().determinant(), 1.0, 1e-12);
    EXPECT_TRUE((s.meta.T_ee_w.linear() * s.meta.T_ee_w.linear().transpose()).isIdentity(1e-12));
    EXPECT_LT(maxPos, 1e-12);
    EXPECT_LT(maxRot, 1e-9);
    // Joints stay in the paper's limits and q = 0 holds through the reference pose.
    for (const TruthSample& t : out.truth) {
        EXPECT_TRUE(JointLimits::paper().contains(t.qRad));
        if (s.meta.referencePose.contains(t.t)) {
            EXPECT_LT(t.qRad.norm(), 1e-12);
            EXPECT_TRUE(t.T_r_s0.linear().isApprox(s.meta.R_r_s0_ref, 1e-15));
        }
    }
}

TEST(VirtualPatient, sensors_at_rest_read_gravity_in_their_own_frames) {
    const SimulationOutput& out = shortRun();
    const SessionData& s = out.session;
    const Eigen::Vector3d up(0.0, 0.0, 9.81);
    int checked = 0;
    // Before the exercise the arm is still at q = 0 with the shoulder at its reference pose.
    const Eigen::Matrix3d R_r_acc = s.meta.R_r_s0_ref * fk(s.meta, JointVector::Zero(), 3).linear() * out.facts.R_e_acc_true;
    for (const AccSample& a : s.armAcc) {
        if (a.t > s.meta.exercise->startS - 0.05) break;
        EXPECT_LT((a.accMPerS2 - R_r_acc.transpose() * up).norm(), 1e-6) << a.t;
        ++checked;
    }
    // The meta.json mounting differs from the true one by the configured angle.
    EXPECT_NEAR(angleBetween(s.meta.R_e_acc, out.facts.R_e_acc_true), 2.5 * kDeg, 1e-12);
    // In the centre holds of the exercise the arm is still again.
    for (const MovementTruth& m : out.movements) {
        for (const AccSample& a : s.armAcc) {
            if (a.t < m.tAtCenterS + 0.02 || a.t > m.tEndS - 0.02) continue;
            const Eigen::Matrix3d R = out.truth.front().T_r_s0.linear() * fk(s.meta, JointVector::Zero(), 3).linear() *
                                      out.facts.R_e_acc_true;
            EXPECT_LT((a.accMPerS2 - R.transpose() * up).norm(), 1e-6) << a.t;
            ++checked;
        }
    }
    // MARG on the dock.
    for (const MargSample& m : s.shoulderMarg) {
        if (!s.meta.margDock.contains(m.t)) continue;
        EXPECT_LT((m.accMPerS2 - s.meta.R_r_m_dock.transpose() * up).norm(), 1e-6);
        EXPECT_LT(m.gyrRadPerS.norm(), 1e-9);
        EXPECT_LT((m.magUT - s.meta.R_r_m_dock.transpose() * out.facts.earthField_r_UT).norm(), 1e-9);
        ++checked;
    }
    EXPECT_GT(checked, 500);
}

TEST(VirtualPatient, moving_arm_accelerometer_matches_second_differences_of_the_truth) {
    // Independent of the simulator's own differentiation: the sensor position
    // from FK of the 100 Hz truth joints, a plain second difference, gravity
    // removed, rotated into the sensor, against the accelerometer samples
    // linearly interpolated to the robot instants.
    const SimulationOutput& out = shortRun();
    const SessionData& s = out.session;
    const auto& acc = s.armAcc;
    double maxErr = 0.0;
    double maxDynamic = 0.0;
    int compared = 0;
    std::size_t j = 0;
    for (std::size_t i = 1; i + 1 < out.truth.size(); ++i) {
        const TruthSample& a = out.truth[i - 1];
        const TruthSample& b = out.truth[i];
        const TruthSample& c = out.truth[i + 1];
        if (b.phase != Phase::Exercise) continue;
        auto sensor = [&](const TruthSample& t) {
            Eigen::Isometry3d T_e_acc = Eigen::Isometry3d::Identity();
            T_e_acc.linear() = out.facts.R_e_acc_true;
            T_e_acc.translation() = out.facts.p_e_acc;
            return t.T_r_s0 * fk(s.meta, t.qRad, 3) * T_e_acc;
        };
        const double h1 = b.t - a.t;
        const double h2 = c.t - b.t;
        const Eigen::Vector3d pa = sensor(a).translation();
        const Eigen::Vector3d pb = sensor(b).translation();
        const Eigen::Vector3d pc = sensor(c).translation();
        const Eigen::Vector3d accR = 2.0 * ((pc - pb) / h2 - (pb - pa) / h1) / (h1 + h2);
        const Eigen::Vector3d expected = sensor(b).linear().transpose() * (accR - Eigen::Vector3d(0, 0, -9.81));
        while (j + 1 < acc.size() && acc[j + 1].t < b.t) ++j;
        if (j + 1 >= acc.size() || acc[j].t > b.t) continue;
        const double w = (b.t - acc[j].t) / (acc[j + 1].t - acc[j].t);
        const Eigen::Vector3d measured = (1.0 - w) * acc[j].accMPerS2 + w * acc[j + 1].accMPerS2;
        maxErr = std::max(maxErr, (measured - expected).norm());
        maxDynamic = std::max(maxDynamic, accR.norm());
        ++compared;
    }
    EXPECT_GT(compared, 1000);
    EXPECT_GT(maxDynamic, 0.2);  // the check is meaningful: real movement accelerations
    EXPECT_LT(maxErr, 0.01);
}

TEST(VirtualPatient, earth_field_has_the_configured_inclination_and_points_north) {
    const SimulationOutput& out = shortRun();
    const Eigen::Vector3d B_r = out.facts.earthField_r_UT;
    EXPECT_NEAR(B_r.norm(), 45.0, 1e-12);
    EXPECT_NEAR(std::atan2(-B_r.z(), B_r.head<2>().norm()), 60.0 * kDeg, 1e-12);
    // R_ENU_r = Rot_z(30°): the horizontal field maps to north (+y of ENU).
    const Eigen::Vector3d B_enu = Eigen::AngleAxisd(30.0 * kDeg, Eigen::Vector3d::UnitZ()) * B_r;
    EXPECT_NEAR(B_enu.x(), 0.0, 1e-12);
    EXPECT_GT(B_enu.y(), 0.0);
    // Inside the disturbance the magnetometer sees the added field.
    for (const MargSample& m : out.session.shoulderMarg) {
        if (m.t < 13.0 || m.t > 15.0) continue;
        const double normSeen = m.magUT.norm();
        EXPECT_NEAR(normSeen, (B_r + Eigen::Vector3d(10, -5, 3)).norm(), 1e-9);
    }
}

/// Integrates body rates with the midpoint rule between samples.
Eigen::Matrix3d integrate(Eigen::Matrix3d R, const std::vector<MargSample>& samples, double t0, double t1) {
    const MargSample* previous = nullptr;
    for (const MargSample& m : samples) {
        if (m.t < t0) continue;
        if (m.t > t1) break;
        if (previous != nullptr) {
            const Eigen::Vector3d w = 0.5 * (previous->gyrRadPerS + m.gyrRadPerS) * (m.t - previous->t);
            if (w.norm() > 0.0) R = R * Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
        }
        previous = &m;
    }
    return R;
}

TEST(VirtualPatient, gyroscope_integrates_to_the_true_orientation_change) {
    const SimulationOutput& out = shortRun();
    const SessionData& s = out.session;
    // Dock → shoulder (the hand carry turns the sensor by tens of degrees).
    const Eigen::Matrix3d onShoulder = s.meta.R_r_s0_ref * out.facts.R_s0_m;
    EXPECT_GT(angleBetween(s.meta.R_r_m_dock, onShoulder), 20.0 * kDeg);
    const Eigen::Matrix3d R1 = integrate(s.meta.R_r_m_dock, s.shoulderMarg, 0.0, s.meta.referencePose.tStartS);
    EXPECT_LT(angleBetween(R1, onShoulder), 0.05 * kDeg);
    // Through the whole exercise with trunk compensation, up to the last truth sample.
    const TruthSample& last = out.truth.back();
    const Eigen::Matrix3d R2 = integrate(s.meta.R_r_m_dock, s.shoulderMarg, 0.0, last.t);
    EXPECT_LT(angleBetween(R2, last.T_r_s0.linear() * out.facts.R_s0_m), 0.1 * kDeg);
    // And at the peak of a compensating movement.
    const MovementTruth& m = out.movements[2];
    const double tMid = 0.5 * (m.tAtTargetS + m.tLeaveTargetS);
    const Eigen::Matrix3d R3 = integrate(s.meta.R_r_m_dock, s.shoulderMarg, 0.0, tMid);
    const TruthSample* near = nullptr;
    for (const MargSample& g : s.shoulderMarg) {
        if (g.t > tMid) break;
        for (const TruthSample& t : out.truth) {
            if (std::abs(t.t - g.t) < 0.006) near = &t;
        }
    }
    ASSERT_NE(near, nullptr);
    // The shoulder is still during the target hold, so any nearby truth sample holds.
    EXPECT_LT(angleBetween(R3, near->T_r_s0.linear() * out.facts.R_s0_m), 0.1 * kDeg);
}

TEST(VirtualPatient, hand_path_visits_each_target_of_the_roulette_in_turn) {
    const SimulationOutput& out = shortRun();
    const ExerciseInfo& ex = *out.session.meta.exercise;
    ASSERT_EQ(out.movements.size(), 8u);
    for (const MovementTruth& m : out.movements) {
        EXPECT_EQ(m.target, (m.index - 1) % 8);
        const double angle = (10.0 + 45.0 * m.target) * kDeg;
        const Eigen::Vector3d expected = ex.center_r + 0.18 * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
        int holds = 0;
        for (std::size_t i = 0; i < out.truth.size(); ++i) {
            const double t = out.truth[i].t;
            if (t > m.tAtTargetS && t < m.tLeaveTargetS) {
                EXPECT_LT((out.session.robot[i].p_r_ee - expected).norm(), 1e-12);
                EXPECT_EQ(out.truth[i].movement, m.index);
                ++holds;
            }
            if (t > m.tAtCenterS && t < m.tEndS) {
                EXPECT_LT((out.session.robot[i].p_r_ee - ex.center_r).norm(), 1e-12);
            }
        }
        EXPECT_GE(holds, 50);
    }
}

TEST(VirtualPatient, hand_follows_an_explicit_target_order_from_the_robot_path) {
    // The game chooses the order; the simulated hand must visit exactly those
    // targets in that order (read from the robot stream, not the schedule),
    // wrapping around when there are more movements than entries.
    const std::string text = R"({
      "seed": 3,
      "timeline": { "dock_s": 1, "carry_s": 2, "settle_s": 1, "reference_s": 1 },
      "exercise": { "targets": 6, "movements": 7, "target_order": [3, 0, 5, 5, 1], "first_target_deg": 15,
                    "order": "random", "hold_target_s": 0.4, "hold_center_s": 0.4, "tail_s": 0.5 }
    })";
    const Scenario s = parseScenario(io::parseJson(text, "order.json"));
    ASSERT_EQ(s.exercise.targetOrder, (std::vector<int>{3, 0, 5, 5, 1}));
    const SimulationOutput out = simulate(s);
    const Eigen::Vector3d c = out.session.meta.exercise->center_r;
    const double radius = s.exercise.radiusM;
    // Excursions: contiguous runs of robot samples more than 0.8 R from the
    // centre; the target is the angle of the farthest sample of each run.
    std::vector<int> visited;
    double best = 0.0;
    Eigen::Vector3d farthest = Eigen::Vector3d::Zero();
    bool inside = true;
    for (const RobotSample& r : out.session.robot) {
        const Eigen::Vector3d d = r.p_r_ee - c;
        const double dist = std::hypot(d.x(), d.y());
        if (dist > 0.8 * radius) {
            if (inside) best = 0.0;
            inside = false;
            if (dist > best) {
                best = dist;
                farthest = d;
            }
        } else if (!inside) {
            inside = true;
            EXPECT_NEAR(best, radius, 1e-9);
            const double angle = std::atan2(farthest.y(), farthest.x()) - 15.0 * kDeg;
            const double k = angle / (2.0 * M_PI / 6.0);
            const int idx = ((static_cast<int>(std::lround(k)) % 6) + 6) % 6;
            EXPECT_NEAR(k, std::round(k), 1e-6) << "farthest point not on a target";
            visited.push_back(idx);
        }
    }
    EXPECT_EQ(visited, (std::vector<int>{3, 0, 5, 5, 1, 3, 0}));
}

TEST(Scenario, target_order_out_of_range_is_rejected_with_its_index) {
    try {
        (void)parseScenario(io::parseJson(R"({"exercise": {"targets": 4, "target_order": [0, 4]}})", "o.json"));
        FAIL();
    } catch (const io::FileFormatError& e) {
        EXPECT_NE(e.problem().find("expected an integer in [0, 3] at 'exercise.target_order[1]', got 4"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_THROW((void)parseScenario(io::parseJson(R"({"exercise": {"target_order": []}})", "o.json")),
                 io::FileFormatError);
    Scenario s = readScenarioFile(kScenarios / "still_trunk.json");
    s.exercise.targetOrder = {1, -1};
    try {
        (void)simulate(s);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("target_order[1]: expected a target index in [0, 7], got -1"),
                  std::string::npos)
            << e.what();
    }
}

TEST(VirtualPatient, trunk_compensation_reaches_the_configured_peaks) {
    const SimulationOutput& out = shortRun();
    double maxShift = 0.0;
    double maxAngle = 0.0;
    for (const TruthSample& t : out.truth) {
        maxShift = std::max(maxShift, (t.T_r_s0.translation() - out.facts.p_shoulder_ref_r).norm());
        maxAngle = std::max(maxAngle, angleBetween(t.T_r_s0.linear(), out.session.meta.R_r_s0_ref));
    }
    EXPECT_NEAR(maxShift, 0.06, 1e-12);
    EXPECT_GE(maxAngle, 10.0 * kDeg);
    EXPECT_LE(maxAngle, 15.0 * kDeg + 1e-9);
    // A still trunk stays still.
    Scenario still = shortScenario();
    still.trunk = {};
    const SimulationOutput s = simulate(still);
    for (const TruthSample& t : s.truth) {
        EXPECT_LT((t.T_r_s0.translation() - s.facts.p_shoulder_ref_r).norm(), 1e-15);
    }
}

TEST(VirtualPatient, same_seed_same_output_other_seed_other_noise) {
    Scenario noisy = shortScenario();
    noisy.armAcc.noiseMPerS2 = 0.02;
    noisy.marg.gyrNoiseRadPerS = 0.002;
    noisy.armAcc.timing.jitterS = 0.001;
    noisy.marg.timing.dropProbability = 0.05;
    noisy.exercise.movements = 2;
    const SimulationOutput a = simulate(noisy);
    const SimulationOutput b = simulate(noisy);
    ASSERT_EQ(a.session.armAcc.size(), b.session.armAcc.size());
    ASSERT_EQ(a.session.shoulderMarg.size(), b.session.shoulderMarg.size());
    for (std::size_t i = 0; i < a.session.armAcc.size(); ++i) {
        ASSERT_EQ(a.session.armAcc[i].t, b.session.armAcc[i].t);
        ASSERT_EQ(a.session.armAcc[i].accMPerS2, b.session.armAcc[i].accMPerS2);
    }
    for (std::size_t i = 0; i < a.session.shoulderMarg.size(); ++i) {
        ASSERT_EQ(a.session.shoulderMarg[i].gyrRadPerS, b.session.shoulderMarg[i].gyrRadPerS);
    }
    noisy.seed = 6;
    const SimulationOutput c = simulate(noisy);
    EXPECT_NE(a.session.armAcc[10].accMPerS2, c.session.armAcc[10].accMPerS2);
    // Noise has the configured standard deviation (on the still part before the exercise).
    double sum2 = 0.0;
    int n = 0;
    const Eigen::Matrix3d R_r_acc =
        a.session.meta.R_r_s0_ref * fk(a.session.meta, JointVector::Zero(), 3).linear() * a.facts.R_e_acc_true;
    for (const AccSample& s : a.session.armAcc) {
        if (s.t > a.session.meta.exercise->startS - 0.05) break;
        sum2 += (s.accMPerS2 - R_r_acc.transpose() * Eigen::Vector3d(0, 0, 9.81)).squaredNorm();
        n += 3;
    }
    EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.002);
}

TEST(VirtualPatient, drops_gaps_and_jitter_are_as_configured) {
    Scenario s = shortScenario();
    s.exercise.movements = 4;
    s.marg.timing.rateHz = 51.2;
    s.marg.timing.dropProbability = 0.1;
    s.marg.timing.gaps = {{9.0, 9.7}};
    s.marg.timing.randomGaps = 2;
    s.marg.timing.randomGapDurationS = 0.5;
    s.armAcc.timing.jitterS = 0.002;
    const SimulationOutput out = simulate(s);
    const auto& marg = out.session.shoulderMarg;
    ASSERT_EQ(out.facts.gapsMarg.size(), 3u);
    for (const MargSample& m : marg) {
        for (const TimeInterval& g : out.facts.gapsMarg) EXPECT_FALSE(m.t >= g.tStartS && m.t < g.tEndS) << m.t;
    }
    for (const TimeInterval& g : out.facts.gapsMarg) {
        // Each gap shows as a missing stretch at least as long as itself.
        bool found = false;
        for (std::size_t i = 1; i < marg.size(); ++i) {
            found = found || (marg[i - 1].t < g.tStartS && marg[i].t >= g.tEndS && marg[i].t - marg[i - 1].t >= g.durationS());
        }
        EXPECT_TRUE(found) << g.tStartS;
    }
    // Drop fraction (outside the gaps) ≈ 10 %, within 4 binomial sigmas.
    double gapTime = 0.0;
    for (const TimeInterval& g : out.facts.gapsMarg) gapTime += g.durationS();
    const double expected = (out.facts.sessionEndS - gapTime) * 51.2;
    const double kept = static_cast<double>(marg.size()) / expected;
    EXPECT_NEAR(kept, 0.9, 4.0 * std::sqrt(0.09 / expected) + 0.01);
    // Jitter: spacing of the arm accelerometer varies with std ≈ √2 · 2 ms.
    const auto& acc = out.session.armAcc;
    double sum = 0.0;
    double sum2 = 0.0;
    for (std::size_t i = 1; i < acc.size(); ++i) {
        const double d = acc[i].t - acc[i - 1].t - 1.0 / 102.4;
        sum += d;
        sum2 += d * d;
    }
    const double n = static_cast<double>(acc.size() - 1);
    EXPECT_NEAR(sum / n, 0.0, 1e-4);
    EXPECT_NEAR(std::sqrt(sum2 / n), std::sqrt(2.0) * 0.002, 0.0005);
    // The robot stream is complete at 100 Hz when not configured otherwise.
    EXPECT_NEAR(static_cast<double>(out.session.robot.size()), out.facts.sessionEndS * 100.0, 1.5);
}

TEST(VirtualPatient, left_arm_is_the_exact_mirror_image_of_its_right_twin) {
    Scenario leftScenario = shortScenario(ArmSide::Left);
    leftScenario.exercise.movements = 3;
    const SimulationOutput left = simulate(leftScenario);
    // The right twin: every input given in r mirrored by M = diag(-1, 1, 1).
    Scenario twin = leftScenario;
    twin.side = ArmSide::Right;
    twin.exercise.center_r = mirrorVector(leftScenario.exercise.center_r);
    twin.exercise.firstTargetRad = M_PI - leftScenario.exercise.firstTargetRad;
    twin.patientYawRad = -leftScenario.patientYawRad;
    twin.marg.dockPosition_r = mirrorVector(leftScenario.marg.dockPosition_r);
    twin.marg.R_r_m_dock = mirrorRotation(leftScenario.marg.R_r_m_dock);
    twin.earth.yawRobotToEnuRad = -leftScenario.earth.yawRobotToEnuRad;
    for (auto& d : twin.disturbances) d.field_r_UT = mirrorVector(d.field_r_UT);
    const SimulationOutput right = simulate(twin);

    // Targets run the other way round on the twin; pick the same physical
    // target sequence by comparing positions, not indices.
    ASSERT_EQ(left.session.robot.size(), right.session.robot.size());
    EXPECT_TRUE(mirrorRotation(left.session.meta.R_r_s0_ref).isApprox(right.session.meta.R_r_s0_ref, 1e-14));
    EXPECT_TRUE(mirrorTransform(left.session.meta.T_ee_w).isApprox(right.session.meta.T_ee_w, 1e-14));
    EXPECT_TRUE(mirrorRotation(left.session.meta.R_e_acc).isApprox(right.session.meta.R_e_acc, 1e-14));
    EXPECT_TRUE(mirrorRotation(left.session.meta.R_r_m_dock).isApprox(right.session.meta.R_r_m_dock, 1e-14));
    // With the twin's targets reversed, the movements differ in order: compare the
    // first movement only where both go to mirror-image targets.
    ASSERT_FALSE(left.movements.empty());
    EXPECT_LT((mirrorVector(left.movements[0].target_r) - right.movements[0].target_r).norm(), 1e-12);
    const double tEnd = left.movements[0].tEndS - 0.01;  // finite-difference stencils stay inside
    for (std::size_t i = 0; i < left.session.robot.size() && left.session.robot[i].t < tEnd; ++i) {
        EXPECT_LT((mirrorVector(left.session.robot[i].p_r_ee) - right.session.robot[i].p_r_ee).norm(), 1e-12);
        EXPECT_LT((left.truth[i].qRad - right.truth[i].qRad).norm(), 1e-10);
    }
    for (std::size_t i = 0; i < left.session.armAcc.size() && left.session.armAcc[i].t < tEnd; ++i) {
        // Second differences of positions solved to ~1e-14 m: agreement to 1e-6 m/s².
        EXPECT_LT((mirrorVector(left.session.armAcc[i].accMPerS2) - right.session.armAcc[i].accMPerS2).norm(), 1e-6);
    }
    for (std::size_t i = 0; i < left.session.shoulderMarg.size() && left.session.shoulderMarg[i].t < tEnd; ++i) {
        const MargSample& l = left.session.shoulderMarg[i];
        const MargSample& r = right.session.shoulderMarg[i];
        EXPECT_LT((mirrorAxialVector(l.gyrRadPerS) - r.gyrRadPerS).norm(), 1e-9);
        EXPECT_LT((mirrorVector(l.accMPerS2) - r.accMPerS2).norm(), 1e-6) << l.t;
        EXPECT_LT((mirrorVector(l.magUT) - r.magUT).norm(), 1e-9);
    }
    // Physically a left arm: the abducted upper arm hangs to the -x side of its shoulder.
    const TruthSample& l0 = left.truth.front();
    EXPECT_LT(l0.p_elbow_r.x(), l0.T_r_s0.translation().x() - 0.02);
    const TruthSample& r0 = right.truth.front();
    EXPECT_GT(r0.p_elbow_r.x(), r0.T_r_s0.translation().x() + 0.02);
    // And the left session is self-consistent: T_r_ee · T_ee_w is the mirrored FK.
    for (std::size_t i = 0; i < left.truth.size(); i += 37) {
        const TruthSample& t = left.truth[i];
        const Eigen::Isometry3d T_r_w = left.session.robot[i].T_r_ee() * left.session.meta.T_ee_w;
        const Eigen::Isometry3d expected = mirrorTransform(mirrorTransform(t.T_r_s0) * fk(left.session.meta, t.qRad, 5));
        EXPECT_LT((T_r_w.translation() - expected.translation()).norm(), 1e-12);
        EXPECT_LT(angleBetween(T_r_w.linear(), expected.linear()), 1e-9);
    }
}

TEST(VirtualPatient, reference_handle_away_from_the_centre_adds_an_approach_move) {
    Scenario s = shortScenario();
    s.exercise.movements = 2;
    s.referenceHandle_r = s.exercise.center_r + Eigen::Vector3d(0.02, -0.04, 0.0);
    const SimulationOutput out = simulate(s);
    const SessionData& d = out.session;
    // Reference pose: the handle at the reference position, q = 0.
    for (std::size_t i = 0; i < d.robot.size(); ++i) {
        if (d.meta.referencePose.contains(d.robot[i].t) && d.robot[i].t < d.meta.referencePose.tEndS) {
            EXPECT_LT((d.robot[i].p_r_ee - s.referenceHandle_r).norm(), 1e-12);
        }
    }
    // The first movement starts from the centre, after the approach and a hold.
    ASSERT_EQ(out.movements.size(), 2u);
    EXPECT_NEAR(out.movements[0].tStartS, d.meta.exercise->startS + s.exercise.approachS + s.exercise.holdCenterS, 1e-9);
    for (std::size_t i = 0; i < d.robot.size(); ++i) {
        const double t = d.robot[i].t;
        if (t > out.movements[0].tStartS - 0.5 && t < out.movements[0].tStartS) {
            EXPECT_LT((d.robot[i].p_r_ee - s.exercise.center_r).norm(), 1e-12);
            EXPECT_EQ(out.truth[i].phase, Phase::Exercise);
            EXPECT_EQ(out.truth[i].movement, 0);
        }
    }
    // Shoulder reference: FK of q = 0 from it reaches the reference wrist pose.
    const Eigen::Isometry3d T_r_w = d.robot.front().T_r_ee() * d.meta.T_ee_w;
    Eigen::Isometry3d T_r_s0 = Eigen::Isometry3d::Identity();
    T_r_s0.linear() = d.meta.R_r_s0_ref;
    T_r_s0.translation() = out.facts.p_shoulder_ref_r;
    EXPECT_LT((T_r_w.translation() - (T_r_s0 * fk(d.meta, JointVector::Zero(), 5)).translation()).norm(), 1e-12);
    // Phases in order.
    int lastPhase = 0;
    for (const TruthSample& t : out.truth) {
        EXPECT_GE(static_cast<int>(t.phase), lastPhase);
        lastPhase = static_cast<int>(t.phase);
    }
    EXPECT_EQ(lastPhase, static_cast<int>(Phase::Tail));
}

TEST(VirtualPatient, session_and_truth_files_are_written_in_the_contract_format) {
    const SimulationOutput& out = shortRun();
    const fs::path dir = fs::temp_directory_path() / ("armrehab_sim_" + std::to_string(::getpid()));
    writeSession(dir / "session", out.session);
    writeTruthCsv(dir / "truth.csv", out.truth);
    const SessionData back = readSession(dir / "session");
    EXPECT_EQ(back.robot.size(), out.session.robot.size());
    EXPECT_EQ(back.meta.exercise->movements, 8);
    io::CsvReadOptions o;
    o.strictlyIncreasing = "t";
    const io::CsvTable truth = io::readCsv(dir / "truth.csv", o);
    EXPECT_EQ(truth.columns, truthCsvColumns());
    ASSERT_EQ(truth.rows(), out.truth.size());
    const std::size_t k = truth.rows() / 2;
    EXPECT_NEAR(truth.at(k, truth.columnIndex("q2")), out.truth[k].qRad[1], 1e-9);
    EXPECT_NEAR(truth.at(k, truth.columnIndex("sy")), out.truth[k].T_r_s0.translation().y(), 1e-9);
    const Eigen::Quaterniond q(truth.at(k, truth.columnIndex("sqw")), truth.at(k, truth.columnIndex("sqx")),
                               truth.at(k, truth.columnIndex("sqy")), truth.at(k, truth.columnIndex("sqz")));
    EXPECT_LT(angleBetween(q.toRotationMatrix(), out.truth[k].T_r_s0.linear()), 1e-8);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace armrehab::core::sim
