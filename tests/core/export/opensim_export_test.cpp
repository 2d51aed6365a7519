// SPDX-License-Identifier: GPL-3.0-or-later
// OpenSim exports of a short simulated session with a 0.6 s MARG gap (rows
// with a sensor missing): headers exactly as OpenSim's readers expect, row
// counts, units, and values against the simulator's truth and physics — the
// elbow angle from the joint centres, segment lengths, gravity seen through
// the exported sensor orientations — read back with the independent readers
// of export_test_support.h.
#include "core/export/opensim_export.h"
#include "core/export/session_export.h"
#include "core/io/json.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"
#include "export_test_support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace armrehab::core {
namespace {

using namespace exporttest;
constexpr double kDeg = 180.0 / EIGEN_PI;

struct Fixture {
    sim::SimulationOutput sim;
    ReconstructionResult result;
    ExportSession session;
    std::size_t invalid = 0;
};

const Fixture& fixture() {
    static const Fixture f = [] {
        Fixture x;
        sim::Scenario sc = sim::parseScenario(io::parseJson(R"({
          "seed": 7,
          "timeline": { "dock_s": 2, "carry_s": 3, "settle_s": 1, "reference_s": 2 },
          "exercise": { "movements": 3, "tail_s": 1.5 },
          "shoulder_marg": { "gaps": [ { "t_start": 11.0, "duration_s": 0.6 } ] }
        })", "export.json"));
        x.sim = sim::simulate(sc);
        x.result = reconstructSession(x.sim.session);
        x.session.id = "1";
        x.session.startedAtUtc = "2026-12-16T09:30:00Z";
        x.session.side = x.sim.session.meta.side;
        x.session.trials = trialsFromReconstruction(x.sim.session.meta, x.result, std::nullopt);
        x.session.series = seriesFromReconstruction(x.sim.session.meta, x.result);
        for (const auto& r : x.session.series->rows) x.invalid += r.valid ? 0 : 1;
        return x;
    }();
    return f;
}

std::filesystem::path tempFile(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "armrehab-export-tests";
    std::filesystem::create_directories(dir);
    return dir / name;
}

/// Truth sample at the same time as a reconstructed one (same robot clock).
const sim::TruthSample& truthAt(double t) {
    const auto& truth = fixture().sim.truth;
    auto it = std::lower_bound(truth.begin(), truth.end(), t - 1e-9,
                               [](const sim::TruthSample& s, double v) { return s.t < v; });
    if (it == truth.end() || std::abs(it->t - t) > 1e-6) throw std::runtime_error("no truth at t");
    return *it;
}

TEST(OpenSimExport, the_fixture_has_rows_with_a_sensor_missing) {
    const auto& f = fixture();
    ASSERT_TRUE(f.session.series);
    EXPECT_GT(f.invalid, 30U) << "a 0.6 s MARG gap at 100 Hz should flag about 35 rows";
    EXPECT_LT(f.invalid, f.session.series->rows.size() / 4);
    EXPECT_NEAR(f.session.series->dataRateHz, 100.0, 1.0);
}

TEST(OpenSimExport, mot_header_units_rows_and_coordinate_names) {
    const auto& f = fixture();
    const auto file = tempFile("trial.mot");
    const std::size_t n = writeOpenSimMot(file, f.session);
    const StorageFile mot = readStorage(file.string());
    ASSERT_GE(mot.headerLines.size(), 5U);
    EXPECT_EQ(mot.headerLines[0], "trial");
    EXPECT_EQ(mot.headerLines[1], "version=1");
    EXPECT_EQ(mot.keys.at("nRows"), std::to_string(f.result.samples.size()));
    EXPECT_EQ(mot.keys.at("nColumns"), "6");
    EXPECT_EQ(mot.keys.at("inDegrees"), "yes");
    EXPECT_EQ(mot.labels, (std::vector<std::string>{"time", "arm_flex_r", "arm_add_r", "arm_rot_r", "elbow_flex_r",
                                                     "pro_sup_r"}));
    EXPECT_EQ(n, f.result.samples.size());
    ASSERT_EQ(mot.rows.size(), f.result.samples.size()) << "nRows and the data rows must agree";
    std::size_t nanRows = 0;
    for (std::size_t i = 0; i < mot.rows.size(); ++i) {
        const auto& row = mot.rows[i];
        const bool isNan = std::isnan(toNumber(row[1]));
        nanRows += isNan ? 1 : 0;
        EXPECT_EQ(isNan, !f.session.series->rows[i].valid) << "row " << i;
        for (std::size_t c = 2; c < row.size(); ++c) EXPECT_EQ(std::isnan(toNumber(row[c])), isNan);
        EXPECT_NEAR(toNumber(row[0]), f.result.samples[i].tS, 1e-6);
    }
    EXPECT_EQ(nanRows, f.invalid);
}

TEST(OpenSimExport, mot_angles_match_the_simulated_arm_in_degrees) {
    const auto& f = fixture();
    const auto file = tempFile("angles.mot");
    writeOpenSimMot(file, f.session);
    const StorageFile mot = readStorage(file.string());
    double sqFlex = 0.0;
    double sqElbow = 0.0;
    std::size_t n = 0;
    for (const auto& row : mot.rows) {
        const double flex = toNumber(row[1]);
        if (std::isnan(flex)) continue;
        const auto& truth = truthAt(toNumber(row[0]));
        // The shoulder's flexion in the file against the simulator's q2 (degrees, same sign).
        sqFlex += std::pow(flex - truth.qRad[1] * kDeg, 2);
        // The elbow's flexion against physics: 180° minus the angle at the
        // elbow between the true shoulder and wrist centres.
        const Eigen::Vector3d a = truth.T_r_s0.translation() - truth.p_elbow_r;
        const Eigen::Vector3d b = truth.p_wrist_r - truth.p_elbow_r;
        const double included = std::acos(a.normalized().dot(b.normalized())) * kDeg;
        sqElbow += std::pow(toNumber(row[4]) - (180.0 - included), 2);
        ++n;
    }
    ASSERT_GT(n, 1000U);
    EXPECT_LT(std::sqrt(sqFlex / n), 4.0) << "RMS of arm_flex_r against the true shoulder flexion, degrees";
    EXPECT_LT(std::sqrt(sqElbow / n), 4.0) << "RMS of elbow_flex_r against the true elbow angle, degrees";
}

TEST(OpenSimExport, coordinate_signs_follow_the_arm_models_geometry) {
    // Right arm, s0: x lateral, y up, z backwards (forearm along −z at q = 0).
    const ArmModel model;
    auto wristAt = [&](int joint, double q) {
        JointVector v = JointVector::Zero();
        v[joint] = q;
        const ArmKinematics k = forwardKinematics(model, v);
        return Eigen::Vector3d(k.T_s0_w().translation());
    };
    auto elbowAt = [&](int joint, double q) {
        JointVector v = JointVector::Zero();
        v[joint] = q;
        const ArmKinematics k = forwardKinematics(model, v);
        return Eigen::Vector3d(k.T_s0_e().translation());
    };
    JointVector q = JointVector::Zero();
    q[kShoulderAbduction] = 0.3;  // elbow moves laterally: abduction, arm_add_r < 0
    EXPECT_GT(elbowAt(kShoulderAbduction, 0.3).x(), 0.05);
    EXPECT_LT(openSimCoordinatesDeg(q)[1], 0.0);
    q.setZero();
    q[kShoulderFlexion] = 0.3;  // elbow moves forwards: flexion, arm_flex_r > 0
    EXPECT_LT(elbowAt(kShoulderFlexion, 0.3).z(), -0.05);
    EXPECT_GT(openSimCoordinatesDeg(q)[0], 0.0);
    q.setZero();
    q[kShoulderRotation] = 0.3;  // forearm swings laterally: external rotation, arm_rot_r < 0
    EXPECT_GT(wristAt(kShoulderRotation, 0.3).x(), 0.05);
    EXPECT_LT(openSimCoordinatesDeg(q)[2], 0.0);
    q.setZero();
    EXPECT_DOUBLE_EQ(openSimCoordinatesDeg(q)[3], 90.0) << "q4 = 0 is a right angle at the elbow";
    const Eigen::Vector3d wristUp = wristAt(kElbowFlexion, 0.3);
    EXPECT_GT(wristUp.y(), wristAt(kElbowFlexion, 0.0).y()) << "q4 > 0 raises the hand: more flexion";
}

TEST(OpenSimExport, sto_header_quaternions_and_gravity_through_the_orientations) {
    const auto& f = fixture();
    const auto file = tempFile("orient.sto");
    const auto calib = tempFile("orient_calibration.sto");
    writeOpenSimSto(file, f.session, calib);
    const StorageFile sto = readStorage(file.string());
    ASSERT_EQ(sto.headerLines.size(), 4U);
    EXPECT_EQ(sto.headerLines[0].rfind("DataRate=", 0), 0U);
    EXPECT_NEAR(std::stod(sto.keys.at("DataRate")), 100.0, 1.0);
    EXPECT_EQ(sto.headerLines[1], "DataType=Quaternion");
    EXPECT_EQ(sto.headerLines[2], "version=3");
    EXPECT_EQ(sto.headerLines[3].rfind("OpenSimVersion=", 0), 0U);
    EXPECT_EQ(sto.labels, (std::vector<std::string>{"time", "torso_imu", "humerus_r_imu"}));
    ASSERT_EQ(sto.rows.size(), f.result.samples.size());

    const auto& marg = f.sim.session.shoulderMarg;
    const auto& acc = f.sim.session.armAcc;
    auto nearest = [](const auto& samples, double t) {
        return *std::min_element(samples.begin(), samples.end(),
                                 [t](const auto& a, const auto& b) { return std::abs(a.t - t) < std::abs(b.t - t); });
    };
    std::size_t nanRows = 0;
    std::size_t checked = 0;
    const double tEnd = f.result.samples.back().tS;
    for (const auto& row : sto.rows) {
        std::array<Eigen::Quaterniond, 2> q;
        bool missing = false;
        for (int k = 0; k < 2; ++k) {
            const auto parts = split(row[static_cast<std::size_t>(k + 1)], ',');
            ASSERT_EQ(parts.size(), 4U) << "a quaternion cell is w,x,y,z";
            if (std::isnan(toNumber(parts[0]))) {
                missing = true;
                continue;
            }
            q[static_cast<std::size_t>(k)] = Eigen::Quaterniond(toNumber(parts[0]), toNumber(parts[1]),
                                                                toNumber(parts[2]), toNumber(parts[3]));
            EXPECT_NEAR(q[static_cast<std::size_t>(k)].norm(), 1.0, 1e-6);
        }
        nanRows += missing ? 1 : 0;
        const double t = toNumber(row[0]);
        if (missing || t < tEnd - 1.0) continue;
        // The arm is still in the tail: each sensor's specific force, turned
        // into OpenSim's ground by the exported orientation, points up (+Y).
        const Eigen::Vector3d up(0.0, 1.0, 0.0);
        const Eigen::Vector3d gMarg = q[0].toRotationMatrix() * nearest(marg, t).accMPerS2;
        const Eigen::Vector3d gArm = q[1].toRotationMatrix() * nearest(acc, t).accMPerS2;
        EXPECT_LT(std::acos(std::clamp(gMarg.normalized().dot(up), -1.0, 1.0)) * kDeg, 4.0) << "t " << t;
        EXPECT_LT(std::acos(std::clamp(gArm.normalized().dot(up), -1.0, 1.0)) * kDeg, 6.0) << "t " << t;
        ++checked;
    }
    EXPECT_GT(checked, 50U);
    EXPECT_EQ(nanRows, f.invalid);

    const StorageFile cal = readStorage(calib.string());
    EXPECT_EQ(cal.keys.at("DataType"), "Quaternion");
    ASSERT_EQ(cal.rows.size(), 1U) << "the calibration file holds the reference pose only";
    EXPECT_EQ(split(cal.rows[0][1], ',').size(), 4U);
}

TEST(OpenSimExport, trc_header_millimetres_segment_lengths_and_blank_missing_markers) {
    const auto& f = fixture();
    const auto file = tempFile("centres.trc");
    writeOpenSimTrc(file, f.session);
    const TrcFile trc = readTrc(file.string());
    EXPECT_EQ(trc.lines[0], "PathFileType\t4\t(X/Y/Z)\tcentres.trc");
    EXPECT_EQ(trc.lines[1],
              "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\tOrigNumFrames");
    EXPECT_EQ(trc.keys.at("Units"), "mm");
    EXPECT_EQ(trc.keys.at("NumMarkers"), "3");
    EXPECT_EQ(trc.keys.at("NumFrames"), std::to_string(f.result.samples.size()));
    EXPECT_EQ(trc.keys.at("OrigDataStartFrame"), "1");
    EXPECT_EQ(trc.markers, (std::vector<std::string>{"r_shoulder_jc", "r_elbow_jc", "r_wrist_jc"}));
    EXPECT_EQ(trc.lines[4], "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\tX3\tY3\tZ3");
    ASSERT_EQ(trc.rows.size(), f.result.samples.size());
    std::size_t blank = 0;
    const double lu = f.sim.session.meta.upperArmLengthM * 1000.0;
    const double lf = f.sim.session.meta.forearmLengthM * 1000.0;
    for (std::size_t i = 0; i < trc.rows.size(); ++i) {
        const auto& row = trc.rows[i];
        ASSERT_EQ(row.size(), 11U) << "frame, time and 3 × 3 coordinates (blank when missing)";
        EXPECT_EQ(row[0], std::to_string(i + 1));
        if (row[2].empty()) {
            ++blank;
            for (std::size_t c = 2; c < 11; ++c) EXPECT_TRUE(row[c].empty());
            continue;
        }
        std::array<Eigen::Vector3d, 3> p;
        for (std::size_t m = 0; m < 3; ++m) {
            p[m] = {toNumber(row[2 + 3 * m]), toNumber(row[3 + 3 * m]), toNumber(row[4 + 3 * m])};
        }
        EXPECT_NEAR((p[0] - p[1]).norm(), lu, 0.5) << "upper arm in mm, row " << i;
        EXPECT_NEAR((p[1] - p[2]).norm(), lf, 0.5) << "forearm in mm, row " << i;
        // Y is up: the robot's z, in millimetres.
        EXPECT_NEAR(p[1].y(), f.result.samples[i].p_elbow_r.z() * 1000.0, 1e-3);
    }
    EXPECT_EQ(blank, f.invalid);
}

TEST(OpenSimExport, writers_refuse_a_session_without_a_time_series) {
    ExportSession s;
    s.id = "3";
    try {
        writeOpenSimMot(tempFile("none.mot"), s);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("expected a reconstructed time series"), std::string::npos) << e.what();
    }
    EXPECT_THROW(writeOpenSimTrc(tempFile("none.trc"), s), std::invalid_argument);
    EXPECT_THROW(writeOpenSimSto(tempFile("none.sto"), s), std::invalid_argument);
}

TEST(OpenSimExport, a_left_arm_gets_left_names) {
    auto s = fixture().session;
    s.side = ArmSide::Left;
    const auto file = tempFile("left.mot");
    writeOpenSimMot(file, s);
    EXPECT_EQ(readStorage(file.string()).labels[1], "arm_flex_l");
    EXPECT_EQ(openSenseSensorNames(ArmSide::Left)[1], "humerus_l_imu");
    EXPECT_EQ(trcMarkerNames(ArmSide::Left)[0], "l_shoulder_jc");
}

}  // namespace
}  // namespace armrehab::core
