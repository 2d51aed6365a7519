// SPDX-License-Identifier: GPL-3.0-or-later
// Accuracy that survives a real clinic (issue 9), on own virtual patients
// (tests/core/data/clinic) and their twins built here: each effect must cost
// at most 0.002 rad of mean joint RMSE against the twin without it, offline
// and live, with ROM within 1° per joint.
#include "accuracy_eval.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

namespace armrehab::core {
namespace {

using testing::Accuracy;
using testing::evaluate;
using testing::print;
using testing::runOnline;
namespace fs = std::filesystem;
constexpr double kDeg = EIGEN_PI / 180.0;

sim::Scenario clinicScenario(const std::string& name) {
    return sim::readScenarioFile(fs::path(ARMREHAB_TEST_DATA_DIR) / "clinic" / (name + ".json"));
}

/// Simulated once per test run, by key.
const sim::SimulationOutput& simulated(const std::string& key, const sim::Scenario& s) {
    static std::map<std::string, sim::SimulationOutput> cache;
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(key, sim::simulate(s)).first;
    return it->second;
}

sim::Scenario dockDistorted() { return clinicScenario("dock_distortion"); }
sim::Scenario dockClean() {
    sim::Scenario s = dockDistorted();
    s.dockDistortion.magnitudeUT = 0.0;
    return s;
}
sim::Scenario magUncalibrated() { return clinicScenario("uncalibrated_magnetometer"); }
sim::Scenario magPerfect() {
    sim::Scenario s = magUncalibrated();
    s.marg.magBiasUT.setZero();
    s.marg.magSoftIronDistortion.setIdentity();
    return s;
}
sim::Scenario magGivenCalibration() {
    sim::Scenario s = magUncalibrated();
    s.marg.writeCalibration = true;
    return s;
}

Accuracy offline(const std::string& key, const sim::Scenario& s, ReconstructionResult* out = nullptr) {
    const sim::SimulationOutput& sim = simulated(key, s);
    ReconstructionResult rec = reconstructSession(sim.session);
    const Accuracy a = evaluate(sim, rec);
    print("offline " + key, a);
    if (out != nullptr) *out = std::move(rec);
    return a;
}

Accuracy live(const std::string& key, const sim::Scenario& s) {
    const sim::SimulationOutput& sim = simulated(key, s);
    OnlineReconstructor::Params params;
    params.latencyS = 0.15;
    ReconstructionResult rec;
    OnlineReconstructor online(sim.session.meta, params);
    rec.samples = runOnline(sim.session, params, 0.1, &online);
    rec.calibration = online.calibration();
    const Accuracy a = evaluate(sim, rec);
    print("live-0.15s " + key, a);
    return a;
}

void expectTargets(const Accuracy& a, const std::string& what) {
    EXPECT_GT(a.compared, 1000U) << what;
    EXPECT_LE(a.meanJointRmseRad, 0.010) << what;
    EXPECT_LE(a.shoulderRmseM, 0.0035) << what;
    for (std::size_t i = 0; i < kArmDof; ++i) EXPECT_LE(a.romErrorRad[i], 1.0 * kDeg) << what << " ROM of q" << i + 1;
}

TEST(ClinicAccuracy, distorted_dock_costs_at_most_0_002_rad_offline_and_live) {
    const Accuracy clean = offline("dock_clean", dockClean());
    const Accuracy bent = offline("dock_distorted", dockDistorted());
    expectTargets(clean, "clean dock");
    expectTargets(bent, "distorted dock");
    EXPECT_LE(bent.meanJointRmseRad, clean.meanJointRmseRad + 0.002);
    EXPECT_LE(bent.jointRmseRad[2], clean.jointRmseRad[2] + 0.004) << "q3 carries the heading";
    const Accuracy cleanLive = live("dock_clean", dockClean());
    const Accuracy bentLive = live("dock_distorted", dockDistorted());
    EXPECT_LE(bentLive.meanJointRmseRad, cleanLive.meanJointRmseRad + 0.002);
    EXPECT_LE(bentLive.meanJointRmseRad, 0.015);
}

TEST(ClinicAccuracy, forward_backward_pass_is_more_accurate_than_the_forward_filter_alone) {
    // Why it is the offline default: the backward pass averages out the
    // forward filter's heading error away from the reference pose (measured
    // on every clinic scenario, docs/reconstruction.md; here the
    // uncalibrated magnetometer, whose q3 gains most).
    const sim::Scenario s = magUncalibrated();
    const sim::SimulationOutput& sim = simulated("mag_uncalibrated", s);
    const Accuracy both = offline("mag_uncalibrated", s);
    ReconstructionParams forwardOnly;
    forwardOnly.margForwardBackward = false;
    const Accuracy forward = evaluate(sim, reconstructSession(sim.session, forwardOnly));
    print("forward only mag_uncalibrated", forward);
    expectTargets(both, "forward-backward");
    EXPECT_LT(both.meanJointRmseRad, forward.meanJointRmseRad);
    EXPECT_LT(both.jointRmseRad[2], 0.8 * forward.jointRmseRad[2]) << "q3 carries the heading";
}

TEST(ClinicAccuracy, uncalibrated_magnetometer_with_mag_rotation_matches_a_perfect_one) {
    ReconstructionResult rec;
    const Accuracy perfect = offline("mag_perfect", magPerfect());
    const Accuracy fitted = offline("mag_uncalibrated", magUncalibrated(), &rec);
    expectTargets(perfect, "perfect magnetometer");
    expectTargets(fitted, "uncalibrated magnetometer + mag_rotation");
    EXPECT_LE(fitted.meanJointRmseRad, perfect.meanJointRmseRad + 0.002);
    // The fit was used and found the simulated hard iron.
    const MargSensorCalibration& used = rec.calibration.sensor;
    EXPECT_EQ(used.magSource, "mag_rotation") << used.magFitRefusal;
    EXPECT_LT((used.magHardIronUT - magUncalibrated().marg.magBiasUT).norm(), 0.3);
    EXPECT_LT(used.magFitResidual, 0.02);
    EXPECT_GT(used.magFitCoverage, 0.7);
    EXPECT_EQ(used.gyroSource, "dock");
    EXPECT_LT((used.gyroBiasRadPerS - magUncalibrated().marg.gyrBiasRadPerS).norm(), 0.002);
    const Accuracy fittedLive = live("mag_uncalibrated", magUncalibrated());
    const Accuracy perfectLive = live("mag_perfect", magPerfect());
    EXPECT_LE(fittedLive.meanJointRmseRad, perfectLive.meanJointRmseRad + 0.002);
}

TEST(ClinicAccuracy, marg_calibration_of_meta_json_is_used_first) {
    ReconstructionResult rec;
    const Accuracy perfect = offline("mag_perfect", magPerfect());
    const Accuracy given = offline("mag_given", magGivenCalibration(), &rec);
    expectTargets(given, "marg_calibration given");
    EXPECT_LE(given.meanJointRmseRad, perfect.meanJointRmseRad + 0.002);
    EXPECT_EQ(rec.calibration.sensor.magSource, "marg_calibration");
    EXPECT_EQ(rec.calibration.sensor.gyroSource, "marg_calibration");
    EXPECT_TRUE(rec.calibration.sensor.magHardIronUT.isApprox(magUncalibrated().marg.magBiasUT, 1e-9));
}

TEST(ClinicAccuracy, without_calibration_the_hard_iron_is_what_costs_accuracy) {
    // The control experiment: the same uncalibrated sensor with its
    // mag_rotation interval removed from meta.json falls back to the filter's
    // own estimates, and the hard iron shows in q3 (what the fit removes; the
    // settled start at the reference pose already absorbs most of it).
    const sim::SimulationOutput& sim = simulated("mag_uncalibrated", magUncalibrated());
    SessionData s = sim.session;
    s.meta.magRotation.reset();
    const ReconstructionResult rec = reconstructSession(s);
    EXPECT_EQ(rec.calibration.sensor.magSource, "none");
    const Accuracy raw = evaluate(sim, rec);
    print("offline mag_uncalibrated without mag_rotation", raw);
    const Accuracy fitted = offline("mag_uncalibrated", magUncalibrated());
    EXPECT_GT(raw.jointRmseRad[2], fitted.jointRmseRad[2]);
}

TEST(ClinicAccuracy, first_second_after_the_reference_pose_is_no_worse_than_the_rest) {
    for (const auto& [key, scenario] : {std::pair{std::string("dock_distorted"), dockDistorted()},
                                        std::pair{std::string("mag_uncalibrated"), magUncalibrated()}}) {
        const sim::SimulationOutput& sim = simulated(key, scenario);
        const ReconstructionResult rec = reconstructSession(sim.session);
        const double tRef = sim.session.meta.referencePose.tEndS;
        const Accuracy first = evaluate(sim, rec, tRef, tRef + 1.0);
        const Accuracy rest = evaluate(sim, rec, tRef + 1.0);
        print("first second " + key, first);
        ASSERT_GT(first.compared, 50U);
        EXPECT_LE(first.meanJointRmseRad, rest.meanJointRmseRad + 0.001) << key;
        EXPECT_LE(first.worstJointErrorRad, 2.0 * kDeg) << key;  // no start transient
    }
}

TEST(ClinicAccuracy, a_held_posture_other_than_zero_calibrates_as_well_as_q_zero) {
    // Same patient, same exercise; the reference pose held at q1 = 15°,
    // q4 = −40° (reference_pose.q_rad) instead of q = 0. Compared after the
    // arm has left the held posture (1.5 s release).
    sim::Scenario held = dockClean();
    held.referenceQRad << 15.0 * kDeg, 0.0, 0.0, -40.0 * kDeg, 0.0;
    const sim::SimulationOutput& simHeld = simulated("dock_clean_held", held);
    const sim::SimulationOutput& simZero = simulated("dock_clean", dockClean());
    ASSERT_TRUE(simHeld.session.meta.referenceQRad.has_value());
    const double from = simHeld.session.meta.referencePose.tEndS + held.referenceReleaseS + 0.5;
    const ReconstructionResult recHeld = reconstructSession(simHeld.session);
    const ReconstructionResult recZero = reconstructSession(simZero.session);
    const Accuracy aHeld = evaluate(simHeld, recHeld, from);
    const Accuracy aZero = evaluate(simZero, recZero, from);
    print("held posture q1=15 q4=-40", aHeld);
    print("held posture twin q=0", aZero);
    EXPECT_LE(std::abs(aHeld.meanJointRmseRad - aZero.meanJointRmseRad), 0.002);
    EXPECT_LE(aHeld.shoulderRmseM, 0.0035);
    EXPECT_LT((recHeld.calibration.p_s_ref_r - simHeld.facts.p_shoulder_ref_r).norm(), 0.003);
    // Without q_rad the same recording calibrates as if q = 0 was held: the
    // shoulder lands centimetres away (the check that q_rad is what is used).
    SessionData ignored = simHeld.session;
    ignored.meta.referenceQRad.reset();
    const ReconstructionResult recIgnored = reconstructSession(ignored);
    EXPECT_GT((recIgnored.calibration.p_s_ref_r - simHeld.facts.p_shoulder_ref_r).norm(), 0.03);
}

}  // namespace
}  // namespace armrehab::core

namespace armrehab::core {
namespace {

/// Not a check: prints the before/after figures of docs/reconstruction.md.
/// Run: core_tests --gtest_also_run_disabled_tests --gtest_filter='*DISABLED_before_and_after*'
TEST(ClinicAccuracy, DISABLED_before_and_after_figures) {
    const std::vector<std::pair<std::string, sim::Scenario>> all = {
        {"dock_distorted", dockDistorted()},       {"dock_clean", dockClean()},
        {"mag_uncalibrated", magUncalibrated()},   {"mag_perfect", magPerfect()},
        {"mag_given", magGivenCalibration()},
        {"clinic_combined", sim::readScenarioFile(fs::path(ARMREHAB_TEST_DATA_DIR) / "scenarios" / "clinic_combined.json")},
    };
    for (const auto& [key, scenario] : all) {
        const sim::SimulationOutput& sim = simulated(key, scenario);
        for (const bool settled : {false, true}) {
            ReconstructionParams p;
            p.settledStart = settled;
            print(std::string(settled ? "after  offline " : "before offline ") + key, evaluate(sim, reconstructSession(sim.session, p)));
            OnlineReconstructor::Params op;
            op.reconstruction = p;
            op.latencyS = 0.15;
            OnlineReconstructor online(sim.session.meta, op);
            ReconstructionResult rec;
            rec.samples = runOnline(sim.session, op, 0.1, &online);
            rec.calibration = online.calibration();
            print(std::string(settled ? "after  live    " : "before live    ") + key, evaluate(sim, rec));
        }
        ReconstructionParams fb;
        fb.margForwardBackward = true;
        print("fwd-bwd offline " + key, evaluate(sim, reconstructSession(sim.session, fb)));
    }
}

}  // namespace
}  // namespace armrehab::core
