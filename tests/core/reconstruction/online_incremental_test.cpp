// SPDX-License-Identifier: GPL-3.0-or-later
// The incremental live path (issue 9) against the window path it replaces:
// the same session fed to two OnlineReconstructors, one with
// Params::incremental (the default) and one re-processing its 2.5 s window at
// every update (the reference, incremental = false), with the same update
// schedule. Every emitted sample must be the same sample: the same time and
// flags, joints within 1e-9 rad and positions within 1e-9 m. (The two differ
// only where the closed form's chained state — predicted shoulder, last elbow
// orientation — starts: at each window's start on the window path, at the
// reference pose on the incremental one; that state forgets its start within
// a few samples, 2.5 s before any sample is emitted.)
#include "core/reconstruction/session_reconstructor.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace armrehab::core {
namespace {

namespace fs = std::filesystem;

constexpr double kTolRad = 1e-9;
constexpr double kTolM = 1e-9;

/// A shipped scenario, shortened to `movements` movements (a test < 10 s in
/// Debug with the window path's reference run).
sim::SimulationOutput shortened(const fs::path& file, int movements) {
    sim::Scenario s = sim::readScenarioFile(fs::path(ARMREHAB_TEST_DATA_DIR) / file);
    s.exercise.movements = movements;
    return sim::simulate(s);
}

/// Session time of the update after one at `t` (the i-th update).
using Schedule = std::function<double(double t, std::size_t i)>;

struct LiveRun {
    std::vector<ReconstructedSample> samples;
    std::size_t robotSamples = 0;
    std::size_t maxHeld = 0;
    std::size_t closedForms = 0;
    std::size_t updates = 0;
};

/// Feeds the session in arrival order and calls update() on `next`'s schedule.
LiveRun run(const SessionData& s, OnlineReconstructor::Params params, const Schedule& next) {
    OnlineReconstructor online(s.meta, params);
    LiveRun r;
    std::size_t ir = 0, ia = 0, im = 0;
    const double tEnd = std::max({s.robot.back().t, s.armAcc.back().t, s.shoulderMarg.back().t});
    double t = next(0.0, 0);
    for (std::size_t i = 1;; ++i) {
        while (ir < s.robot.size() && s.robot[ir].t <= t) online.addRobot(s.robot[ir++]);
        while (ia < s.armAcc.size() && s.armAcc[ia].t <= t) online.addArmAcc(s.armAcc[ia++]);
        while (im < s.shoulderMarg.size() && s.shoulderMarg[im].t <= t) online.addShoulderMarg(s.shoulderMarg[im++]);
        const auto some = online.update();
        r.samples.insert(r.samples.end(), some.begin(), some.end());
        r.maxHeld = std::max(r.maxHeld, online.heldSamples());
        ++r.updates;
        if (t > tEnd) break;
        t = next(t, i);
    }
    EXPECT_TRUE(online.calibrated()) << online.calibrationStatus();
    r.robotSamples = ir;
    r.closedForms = online.closedFormsSolved();
    return r;
}

Schedule every(double periodS) {
    return [periodS](double t, std::size_t) { return t + periodS; };
}

/// Irregular: 5 ms, 15 ms, 100 ms and bursts of updates with nothing new,
/// then a 0.4 s stall (a busy GUI thread).
Schedule irregular() {
    return [](double t, std::size_t i) {
        static constexpr double kSteps[] = {0.005, 0.015, 0.1, 0.0, 0.0, 0.0, 0.005, 0.4, 0.015, 0.03, 0.0, 0.1};
        return t + kSteps[i % (sizeof(kSteps) / sizeof(kSteps[0]))];
    };
}

double angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }

/// Both paths on the same schedule; every emitted sample compared.
void expectSameOutput(const sim::SimulationOutput& sim, const Schedule& schedule, double latencyS,
                      const std::string& what, const ReconstructionParams& reconstruction = {}) {
    OnlineReconstructor::Params inc;
    inc.reconstruction = reconstruction;
    inc.latencyS = latencyS;
    OnlineReconstructor::Params ref = inc;
    ref.incremental = false;
    const LiveRun a = run(sim.session, inc, schedule);
    const LiveRun b = run(sim.session, ref, schedule);
    ASSERT_EQ(a.samples.size(), b.samples.size()) << what;
    ASSERT_GT(a.samples.size(), 1000U) << what;
    double worstQ = 0.0, worstP = 0.0;
    std::size_t valid = 0;
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
        const ReconstructedSample& x = a.samples[i];
        const ReconstructedSample& y = b.samples[i];
        ASSERT_EQ(x.tS, y.tS) << what << " sample " << i;
        ASSERT_EQ(x.flags, y.flags) << what << " t = " << x.tS;
        ASSERT_EQ(x.valid(), y.valid());
        EXPECT_EQ(x.p_hand_r, y.p_hand_r) << what << " t = " << x.tS;
        if (!x.qRad.allFinite() || !y.qRad.allFinite()) {
            EXPECT_EQ(x.qRad.allFinite(), y.qRad.allFinite()) << what << " t = " << x.tS;
            continue;
        }
        ++valid;
        const double dq = (x.qRad - y.qRad).cwiseAbs().maxCoeff();
        const double dp = std::max({(x.p_s_r - y.p_s_r).norm(), (x.p_elbow_r - y.p_elbow_r).norm(),
                                    (x.p_wrist_r - y.p_wrist_r).norm()});
        worstQ = std::max({worstQ, dq, angle(x.q_r_s0, y.q_r_s0)});
        worstP = std::max(worstP, dp);
        ASSERT_LE(dq, kTolRad) << what << " t = " << x.tS << ": incremental " << x.qRad.transpose() << ", window "
                               << y.qRad.transpose();
        ASSERT_LE(dp, kTolM) << what << " t = " << x.tS;
    }
    // At no latency the newest robot sample has no acc or MARG sample after it
    // yet: most samples are flagged (on both paths alike).
    if (latencyS >= 0.1) {
        EXPECT_GT(valid, a.samples.size() / 2) << what;
    }
    EXPECT_LE(worstQ, kTolRad) << what;
    std::cout << "[incremental] " << what << ": " << a.samples.size() << " samples (" << valid
              << " valid), worst joint difference " << worstQ << " rad, worst position " << worstP << " m, "
              << static_cast<double>(a.closedForms) / static_cast<double>(a.robotSamples)
              << " closed forms per robot sample, at most " << a.maxHeld << " samples held\n";
}

TEST(OnlineIncremental, equals_the_window_path_on_a_clean_session_updated_every_15_ms) {
    const sim::SimulationOutput sim = shortened("scenarios/still_trunk.json", 6);
    expectSameOutput(sim, every(0.015), 0.15, "still_trunk 15 ms");
}

TEST(OnlineIncremental, equals_the_window_path_on_a_left_arm) {
    const sim::SimulationOutput sim = shortened("scenarios/left_arm.json", 6);
    ASSERT_EQ(sim.session.meta.side, ArmSide::Left);
    expectSameOutput(sim, every(0.015), 0.15, "left_arm 15 ms");
}

TEST(OnlineIncremental, equals_the_window_path_through_marg_and_sensor_dropouts_at_51_hz) {
    const sim::SimulationOutput sim = shortened("scenarios/dropouts_51hz.json", 8);
    std::size_t longMargGaps = 0;
    for (const auto& g : sim.facts.gapsMarg) longMargGaps += g.durationS() > 0.25 ? 1 : 0;
    ASSERT_GE(longMargGaps, 1U) << "the case this test is about: a MARG gap longer than maxSensorGapS";
    expectSameOutput(sim, every(0.015), 0.15, "dropouts_51hz 15 ms");
}

TEST(OnlineIncremental, equals_the_window_path_with_a_distorted_dock) {
    const sim::SimulationOutput sim = shortened("clinic/dock_distortion.json", 6);
    expectSameOutput(sim, every(0.015), 0.15, "dock_distortion 15 ms");
}

TEST(OnlineIncremental, equals_the_window_path_whatever_the_update_cadence) {
    const sim::SimulationOutput sim = shortened("scenarios/dropouts_51hz.json", 4);
    expectSameOutput(sim, every(0.005), 0.15, "dropouts_51hz 5 ms");
    expectSameOutput(sim, every(0.1), 0.15, "dropouts_51hz 100 ms");
    expectSameOutput(sim, irregular(), 0.15, "dropouts_51hz irregular and bursts");
}

TEST(OnlineIncremental, equals_the_window_path_at_no_latency_and_at_the_offline_latency) {
    const sim::SimulationOutput sim = shortened("scenarios/dropouts_51hz.json", 4);
    expectSameOutput(sim, every(0.015), 0.0, "dropouts_51hz latency 0");
    expectSameOutput(sim, every(0.015), 0.6, "dropouts_51hz latency 0.6 s");
}

TEST(OnlineIncremental, equals_the_window_path_with_other_filters_and_without_smoothing) {
    const sim::SimulationOutput sim = shortened("scenarios/dropouts_51hz.json", 3);
    ReconstructionParams madgwick;
    madgwick.filter = MargFilterKind::Madgwick;
    madgwick.integrate = false;
    expectSameOutput(sim, every(0.015), 0.15, "Madgwick, closed form only", madgwick);
    ReconstructionParams raw;
    raw.accSmoothingHalfWindowS = 0.0;
    raw.shoulderSmoothingHalfWindowS = 0.0;
    raw.settledStart = false;
    expectSameOutput(sim, every(0.015), 0.15, "no smoothing, unsettled start", raw);
}

/// Work and memory by counts, not clocks: a robot sample costs its own two
/// closed forms plus the re-solved provisional tail (≈ 0.12 s of first pass
/// and ≈ 0.4 s of second pass per 15 ms update at 100 Hz: ≈ 35 per sample);
/// the window path solves ≈ 2 × 250 per update. The history held stays a few
/// seconds of each stream over a session of any length.
TEST(OnlineIncremental, solves_a_bounded_number_of_closed_forms_per_robot_sample_and_holds_bounded_history) {
    const sim::SimulationOutput sim = shortened("scenarios/still_trunk.json", 16);
    OnlineReconstructor::Params params;
    const LiveRun r = run(sim.session, params, every(0.015));
    ASSERT_GT(r.robotSamples, 6000U);
    const double perSample = static_cast<double>(r.closedForms) / static_cast<double>(r.robotSamples);
    EXPECT_LT(perSample, 45.0);
    EXPECT_GT(perSample, 2.0) << "every robot sample is solved at least once per pass";
    // 100 Hz robot, 102.4 Hz sensors: the calibration prefix (≈ 17 s) is
    // dropped after calibration; then at most ≈ 1 s + latency + a 256-sample
    // chunk of each stream.
    EXPECT_LT(r.maxHeld, 3U * (100U + 15U + 256U + 100U) + 3U * 1800U) << "before calibration the prefix is held";
    OnlineReconstructor online(sim.session.meta, params);
    std::size_t ir = 0, ia = 0, im = 0, heldLate = 0;
    const SessionData& s = sim.session;
    for (double t = 0.015; t < s.robot.back().t; t += 0.015) {
        while (ir < s.robot.size() && s.robot[ir].t <= t) online.addRobot(s.robot[ir++]);
        while (ia < s.armAcc.size() && s.armAcc[ia].t <= t) online.addArmAcc(s.armAcc[ia++]);
        while (im < s.shoulderMarg.size() && s.shoulderMarg[im].t <= t) online.addShoulderMarg(s.shoulderMarg[im++]);
        online.update();
        if (t > s.meta.referencePose.tEndS + 5.0) heldLate = std::max(heldLate, online.heldSamples());
    }
    EXPECT_LT(heldLate, 3U * (100U + 15U + 256U + 60U)) << "after calibration: ≈ 1 s and a chunk per stream";
    std::cout << "[incremental] " << perSample << " closed forms per robot sample, at most " << heldLate
              << " samples held after calibration\n";
}

}  // namespace
}  // namespace armrehab::core
