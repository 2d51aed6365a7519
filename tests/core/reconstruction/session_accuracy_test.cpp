// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end accuracy of the reconstruction on the virtual patient (issue 3):
// every scenario in tests/core/data/scenarios is simulated, reconstructed and
// compared with its ground truth. Targets, in every scenario: mean joint RMSE
// ≤ 0.010 rad, shoulder position RMSE ≤ 0.35 cm, ROM error ≤ 1° per joint (issue 9).
// On top of the product targets, each known scenario has a regression bound at
// about 1.5× the figure measured when it was set (issue 12): a 30 % loss of
// accuracy fails although the product target would still be met.
#include "accuracy_eval.h"
#include "core/analysis/movement_analysis.h"
#include "core/reconstruction/session_mirror.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

using namespace armrehab::core;
using armrehab::core::testing::Accuracy;
using armrehab::core::testing::evaluate;
using armrehab::core::testing::print;
using armrehab::core::testing::runOnline;
namespace fs = std::filesystem;

namespace {

constexpr double kDeg = EIGEN_PI / 180.0;

fs::path scenarioDir() { return fs::path(ARMREHAB_TEST_DATA_DIR) / "scenarios"; }

std::vector<std::string> scenarioNames() {
    std::vector<std::string> names;
    if (!fs::exists(scenarioDir())) return names;
    for (const auto& e : fs::directory_iterator(scenarioDir())) {
        if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

/// Each scenario is simulated once per test run (about 2–3 s in Debug).
const sim::SimulationOutput& simulated(const std::string& name) {
    static std::map<std::string, sim::SimulationOutput> cache;
    auto it = cache.find(name);
    if (it == cache.end()) {
        it = cache.emplace(name, sim::simulate(sim::readScenarioFile(scenarioDir() / (name + ".json")))).first;
    }
    return it->second;
}

class ScenarioAccuracy : public ::testing::TestWithParam<std::string> {};

/// Regression bounds, ≈ 1.5× the figures measured on 2026-12-16 (dev build,
/// `core_tests --gtest_filter='*ScenarioAccuracy*'`, measured values in the
/// comments). A scenario without an entry (new data) is held to the product
/// targets only.
struct RegressionBound {
    double meanJointRmseRad;
    double shoulderRmseM;
    double worstRomErrorRad;
};
const std::map<std::string, RegressionBound>& regressionBounds() {
    static const std::map<std::string, RegressionBound> bounds{
        // measured: 0.00272 rad, 0.0711 cm, 0.159°
        {"clinic_combined", {0.0041, 0.00107, 0.24 * kDeg}},
        // measured: 0.00598 rad, 0.1206 cm, 0.352°
        {"dropouts_51hz", {0.0090, 0.00181, 0.53 * kDeg}},
        // measured: 0.00148 rad, 0.0668 cm, 0.175°
        {"left_arm", {0.0022, 0.00100, 0.26 * kDeg}},
        // measured: 0.00126 rad, 0.0696 cm, 0.116°
        {"still_trunk", {0.0019, 0.00104, 0.17 * kDeg}},
        // measured: 0.00172 rad, 0.0778 cm, 0.327°
        {"strong_compensation", {0.0026, 0.00117, 0.49 * kDeg}},
    };
    return bounds;
}

}  // namespace

TEST_P(ScenarioAccuracy, meets_joint_shoulder_and_rom_targets) {
    const sim::SimulationOutput& sim = simulated(GetParam());
    const ReconstructionResult rec = reconstructSession(sim.session);
    const Accuracy a = evaluate(sim, rec);
    print(GetParam(), a);
    ASSERT_GT(a.compared, 1000U);
    EXPECT_LE(a.meanJointRmseRad, 0.010);
    EXPECT_LE(a.shoulderRmseM, 0.0035);
    // The elbow and wrist the 3D view draws: FK of the estimate from the estimated shoulder.
    EXPECT_LE(a.elbowRmseM, 0.002);  // measured ≤ 0.04 cm: the chain is anchored at the robot's wrist
    EXPECT_LE(a.wristRmseM, 0.002);
    for (std::size_t i = 0; i < kArmDof; ++i) EXPECT_LE(a.romErrorRad[i], 1.0 * kDeg) << "joint q" << i + 1;
    EXPECT_EQ(a.movementsFound, a.movementsTrue);
    // Which samples are flagged is checked exactly in GapFlagging below.
    const auto bound = regressionBounds().find(GetParam());
    if (bound != regressionBounds().end()) {
        const RegressionBound& b = bound->second;
        EXPECT_LE(a.meanJointRmseRad, b.meanJointRmseRad) << "regression: expected ≤ " << b.meanJointRmseRad << " rad";
        EXPECT_LE(a.shoulderRmseM, b.shoulderRmseM) << "regression: expected ≤ " << b.shoulderRmseM * 100 << " cm";
        EXPECT_LE(a.worstRomErrorRad, b.worstRomErrorRad)
            << "regression: expected a worst ROM error ≤ " << b.worstRomErrorRad / kDeg << "°";
    }
}

INSTANTIATE_TEST_SUITE_P(VirtualPatients, ScenarioAccuracy, ::testing::ValuesIn(scenarioNames()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                             std::string n = param.param;
                             std::replace_if(n.begin(), n.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
                             return n;
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ScenarioAccuracy);

// A left arm (left_arm.json: the simulator builds the mirror image of a right
// arm, with its own seed, trunk motion and mountings) through both paths, each
// against the simulation's own truth: the offline reconstruction mirrors the
// whole session, the online reconstructor mirrors sample by sample.
TEST(SessionReconstruction, a_left_arm_session_meets_the_targets_against_its_own_truth_offline_and_live) {
    const auto names = scenarioNames();
    ASSERT_NE(std::find(names.begin(), names.end(), "left_arm"), names.end()) << "tests/core/data/scenarios/left_arm.json is missing";
    const sim::SimulationOutput& sim = simulated("left_arm");
    ASSERT_EQ(sim.session.meta.side, ArmSide::Left);
    // Forward only: what live computes (the forward–backward pass needs the future).
    ReconstructionParams forwardOnly;
    forwardOnly.margForwardBackward = false;
    const ReconstructionResult offline = reconstructSession(sim.session, forwardOnly);
    const Accuracy a = evaluate(sim, offline);
    print("left_arm offline", a);
    ASSERT_GT(a.compared, 1000U);
    EXPECT_LE(a.meanJointRmseRad, 0.010);
    EXPECT_LE(a.shoulderRmseM, 0.0035);
    EXPECT_LE(a.worstRomErrorRad, 1.0 * kDeg);

    OnlineReconstructor::Params params;
    params.latencyS = 0.6;
    ReconstructionResult live;
    live.samples = runOnline(sim.session, params, 0.1);
    live.calibration = offline.calibration;
    const Accuracy b = evaluate(sim, live);
    print("left_arm live 0.6 s", b);
    ASSERT_GT(b.compared, 1000U);
    EXPECT_LE(b.meanJointRmseRad, 0.010);
    EXPECT_LE(b.shoulderRmseM, 0.0035);
    // And, sample by sample, the live joints and shoulder are the offline ones.
    ASSERT_GE(live.samples.size() + 70, offline.samples.size());
    double worstQ = 0.0, worstS = 0.0;
    for (std::size_t i = 0; i < live.samples.size() && i < offline.samples.size(); ++i) {
        ASSERT_EQ(live.samples[i].tS, offline.samples[i].tS);
        if (!offline.samples[i].valid()) continue;
        worstQ = std::max(worstQ, (live.samples[i].qRad - offline.samples[i].qRad).cwiseAbs().maxCoeff());
        worstS = std::max(worstS, (live.samples[i].p_s_r - offline.samples[i].p_s_r).norm());
    }
    EXPECT_LT(worstQ, 1e-6);
    EXPECT_LT(worstS, 1e-6);
}

TEST(SessionReconstruction, mirroring_a_session_twice_is_the_identity) {
    const sim::SimulationOutput& sim = simulated("left_arm");
    const SessionData once = mirroredSession(sim.session);
    EXPECT_EQ(once.meta.side, ArmSide::Right);
    EXPECT_FALSE(once.meta.R_r_s0_ref.isApprox(sim.session.meta.R_r_s0_ref, 1e-6)) << "mirroring must change the frames";
    const SessionData twice = mirroredSession(once);
    EXPECT_EQ(twice.meta.side, ArmSide::Left);
    EXPECT_TRUE(twice.meta.R_r_s0_ref.isApprox(sim.session.meta.R_r_s0_ref, 0.0));
    EXPECT_EQ(twice.shoulderMarg.back().gyrRadPerS, sim.session.shoulderMarg.back().gyrRadPerS);
    EXPECT_EQ(twice.robot.back().p_r_ee, sim.session.robot.back().p_r_ee);
}

// Gap flagging, exactly: with the 51.2 Hz scenario's gaps (explicit and random,
// in both sensors' streams), every robot sample inside a simulated sensor gap
// longer than the limit is flagged and NaN, and no sample away from a gap is.
// "Away" allows one bracket of the stream around each gap: the last sample
// before a gap and the first after it are up to a period (plus jitter and an
// occasional dropped sample) outside it, and the reconstruction flags the whole
// bracket between them. The first and last output samples may lie outside a
// sensor's first/last sample (no bracket at all).
TEST(GapFlagging, flags_every_sample_in_a_long_sensor_gap_and_no_other) {
    const auto names = scenarioNames();
    ASSERT_NE(std::find(names.begin(), names.end(), "dropouts_51hz"), names.end()) << "tests/core/data/scenarios/dropouts_51hz.json is missing";
    const sim::SimulationOutput& sim = simulated("dropouts_51hz");
    const ReconstructionParams params;
    const ReconstructionResult rec = reconstructSession(sim.session, params);
    const double margin = 3.0 / 51.2;  // three sample periods of the 51.2 Hz streams
    auto longGaps = [&](const std::vector<TimeInterval>& gaps) {
        std::vector<TimeInterval> out;
        for (const auto& g : gaps) {
            if (g.durationS() > params.maxSensorGapS) out.push_back(g);
        }
        return out;
    };
    const auto accGaps = longGaps(sim.facts.gapsArmAcc);
    const auto margGaps = longGaps(sim.facts.gapsMarg);
    ASSERT_GE(accGaps.size(), 3U) << "the scenario must hold long accelerometer gaps";
    ASSERT_GE(margGaps.size(), 3U) << "the scenario must hold long MARG gaps";
    auto inside = [](const std::vector<TimeInterval>& gaps, double t, double pad) {
        return std::any_of(gaps.begin(), gaps.end(), [&](const TimeInterval& g) { return t >= g.tStartS - pad && t < g.tEndS + pad; });
    };
    const double tFirstSensor = std::max(sim.session.armAcc.front().t, sim.session.shoulderMarg.front().t);
    const double tLastSensor = std::min(sim.session.armAcc.back().t, sim.session.shoulderMarg.back().t);
    std::size_t mustFlag = 0, flaggedInside = 0, wronglyFlagged = 0, missed = 0, notNaN = 0;
    for (const ReconstructedSample& s : rec.samples) {
        const bool inAcc = inside(accGaps, s.tS, 0.0), inMarg = inside(margGaps, s.tS, 0.0);
        if (inAcc || inMarg) {
            ++mustFlag;
            if (s.valid()) {
                if (++missed <= 5) ADD_FAILURE() << "t = " << s.tS << " s lies in a simulated " << (inAcc ? "accelerometer" : "MARG") << " gap: expected flagged, got valid";
            } else {
                ++flaggedInside;
            }
            if (inAcc && (s.flags & kReconAccMissing) == 0) ADD_FAILURE() << "t = " << s.tS << ": expected kReconAccMissing";
            if (inMarg && (s.flags & kReconMargMissing) == 0) ADD_FAILURE() << "t = " << s.tS << ": expected kReconMargMissing";
        }
        if (!s.valid()) {
            if (!s.qRad.array().isNaN().all() || !s.p_s_r.array().isNaN().all()) {
                if (++notNaN <= 5) ADD_FAILURE() << "t = " << s.tS << ": a flagged sample must be NaN, got q " << s.qRad.transpose();
            }
            const bool nearGap = inside(accGaps, s.tS, margin) || inside(margGaps, s.tS, margin);
            const bool atEdge = s.tS < tFirstSensor || s.tS > tLastSensor;
            if (!nearGap && !atEdge && ++wronglyFlagged <= 5) {
                ADD_FAILURE() << "t = " << s.tS << " s is flagged (flags " << s.flags << ") but no simulated gap is within " << margin << " s";
            }
        }
    }
    EXPECT_GT(mustFlag, 100U) << "the gaps must cover robot samples";
    EXPECT_EQ(flaggedInside, mustFlag);
    EXPECT_EQ(missed, 0U);
    EXPECT_EQ(wronglyFlagged, 0U);
    EXPECT_EQ(notNaN, 0U);
}

// After a MARG gap the orientation filter re-converges: those samples are
// output but marked, and ROM leaves them out. Corrupting exactly the marked
// samples must leave every joint's ROM unchanged; corrupting one held stretch
// just after the recovery window must change it (the control).
TEST(GapFlagging, re_convergence_after_a_marg_gap_is_left_out_of_rom) {
    const sim::SimulationOutput& sim = simulated("dropouts_51hz");
    const ReconstructionParams params;
    const ReconstructionResult rec = reconstructSession(sim.session, params);
    std::vector<TimeInterval> margGaps;
    for (const auto& g : sim.facts.gapsMarg) {
        if (g.durationS() > params.maxSensorGapS) margGaps.push_back(g);
    }
    ASSERT_FALSE(margGaps.empty());
    // Every valid sample within margRecoveryS after a long MARG gap (less one
    // bracket for where the flagged stretch really ends) is marked recovering.
    std::size_t recovering = 0;
    for (const ReconstructedSample& s : rec.samples) {
        if (!s.valid()) continue;
        for (const auto& g : margGaps) {
            const double after = s.tS - g.tEndS;
            if (after > 3.0 / 51.2 && after < params.margRecoveryS - 3.0 / 51.2) {
                EXPECT_NE(s.flags & kReconMargRecovering, 0U) << "t = " << s.tS << " s, " << after << " s after a MARG gap: expected kReconMargRecovering";
                ++recovering;
            }
        }
    }
    ASSERT_GT(recovering, 100U);
    const RouletteLayout layout = rouletteLayout(sim.session.meta);
    const ExerciseResult clean = analyseExercise(toTrack(rec), rec.calibration.p_s_ref_r, layout);
    ReconstructionResult corrupted = rec;
    std::size_t changed = 0;
    for (ReconstructedSample& s : corrupted.samples) {
        if (s.valid() && (s.flags & kReconMargRecovering) != 0) {
            s.qRad.setConstant(1.4);  // far outside anything the patient did
            ++changed;
        }
    }
    ASSERT_GT(changed, 100U);
    const ExerciseResult withBad = analyseExercise(toTrack(corrupted), rec.calibration.p_s_ref_r, layout);
    for (std::size_t i = 0; i < kArmDof; ++i) {
        EXPECT_EQ(withBad.joints[i].maxRad, clean.joints[i].maxRad) << "q" << i + 1 << ": a re-converging sample reached the ROM";
        EXPECT_EQ(withBad.joints[i].minRad, clean.joints[i].minRad) << "q" << i + 1;
    }
    // Control: the same corruption on settled samples (20 in a row after the
    // first recovery window) does reach the ROM.
    ReconstructionResult control = rec;
    std::size_t k = 0;
    for (ReconstructedSample& s : control.samples) {
        if (s.tS > margGaps.front().tEndS + params.margRecoveryS + 1.0 && s.valid() && (s.flags & kReconMargRecovering) == 0 && k < 20) {
            s.qRad.setConstant(1.4);
            ++k;
        }
    }
    ASSERT_EQ(k, 20U);
    const ExerciseResult withSettledBad = analyseExercise(toTrack(control), rec.calibration.p_s_ref_r, layout);
    EXPECT_NEAR(withSettledBad.joints[0].maxRad, 1.4, 1e-12);
}

TEST(OnlineReconstruction, with_enough_latency_reproduces_the_offline_result) {
    const auto names = scenarioNames();
    ASSERT_FALSE(names.empty());
    const sim::SimulationOutput& sim = simulated(names.front());
    // Forward only: what live computes (the forward–backward pass needs the future).
    ReconstructionParams forwardOnly;
    forwardOnly.margForwardBackward = false;
    const ReconstructionResult offline = reconstructSession(sim.session, forwardOnly);
    OnlineReconstructor::Params params;
    params.latencyS = 0.6;
    const auto online = runOnline(sim.session, params, 0.1);
    // Every sample up to the last latency window is emitted, in order, at the same times.
    ASSERT_GE(online.size() + 70, offline.samples.size());
    double worstQ = 0.0, worstS = 0.0;
    for (std::size_t i = 0; i < online.size(); ++i) {
        ASSERT_EQ(online[i].tS, offline.samples[i].tS);
        if (!offline.samples[i].valid()) continue;
        const double dq = (online[i].qRad - offline.samples[i].qRad).cwiseAbs().maxCoeff();
        if (dq > 1e-6 && worstQ <= 1e-6) {
            std::cout << "first difference at t = " << online[i].tS << ": online " << online[i].qRad.transpose()
                      << " offline " << offline.samples[i].qRad.transpose() << '\n';
        }
        worstQ = std::max(worstQ, dq);
        worstS = std::max(worstS, (online[i].p_s_r - offline.samples[i].p_s_r).norm());
    }
    EXPECT_LT(worstQ, 1e-6);
    EXPECT_LT(worstS, 1e-6);
}

TEST(OnlineReconstruction, at_low_latency_still_meets_the_accuracy_targets) {
    const auto names = scenarioNames();
    ASSERT_FALSE(names.empty());
    // The two hardest: gaps with 51.2 Hz sensors, and strong compensation.
    // Regression bounds ≈ 1.5× the figures measured on 2026-12-16: dropouts_51hz
    // 0.00762 rad, 0.253 cm; strong_compensation 0.00431 rad, 0.177 cm.
    const std::map<std::string, std::pair<double, double>> regression{{"dropouts_51hz", {0.0114, 0.0038}},
                                                                        {"strong_compensation", {0.0065, 0.0027}}};
    for (const std::string name : {"dropouts_51hz", "strong_compensation"}) {
        ASSERT_NE(std::find(names.begin(), names.end(), name), names.end()) << "scenario " << name << ".json is missing";
        const sim::SimulationOutput& sim = simulated(name);
        OnlineReconstructor::Params params;
        params.latencyS = 0.15;
        ReconstructionResult rec;
        rec.samples = runOnline(sim.session, params, 0.1);
        rec.calibration = reconstructSession(sim.session).calibration;
        const Accuracy a = evaluate(sim, rec);
        print("online-0.15s " + name, a);
        EXPECT_LE(a.meanJointRmseRad, 0.015) << name;
        EXPECT_LE(a.shoulderRmseM, 0.005) << name;
        EXPECT_LE(a.meanJointRmseRad, regression.at(name).first) << name << ": regression";
        EXPECT_LE(a.shoulderRmseM, regression.at(name).second) << name << ": regression";
    }
}
