// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end accuracy of the reconstruction on the virtual patient (issue 3):
// every scenario in tests/core/data/scenarios is simulated, reconstructed and
// compared with its ground truth. Targets, in every scenario: mean joint RMSE
// ≤ 0.010 rad, shoulder position RMSE ≤ 0.35 cm, ROM error ≤ 1° per joint (issue 9).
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
    // Flags only where a sensor really was missing: at most the simulated gaps.
    EXPECT_LT(static_cast<double>(a.flagged), 0.05 * static_cast<double>(a.compared));
}

INSTANTIATE_TEST_SUITE_P(VirtualPatients, ScenarioAccuracy, ::testing::ValuesIn(scenarioNames()),
                         [](const ::testing::TestParamInfo<std::string>& param) {
                             std::string n = param.param;
                             std::replace_if(n.begin(), n.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
                             return n;
                         });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(ScenarioAccuracy);

TEST(SessionReconstruction, a_left_arm_session_gives_the_joints_of_its_mirrored_right_twin) {
    const auto names = scenarioNames();
    ASSERT_FALSE(names.empty());
    const sim::SimulationOutput& sim = simulated(names.front());
    SessionData right = sim.session;
    right.meta.side = ArmSide::Right;
    const SessionData left = mirroredSession(right);
    ASSERT_EQ(left.meta.side, ArmSide::Left);
    const ReconstructionResult a = reconstructSession(right);
    const ReconstructionResult b = reconstructSession(left);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    double worstQ = 0.0, worstS = 0.0;
    for (std::size_t i = 0; i < a.samples.size(); ++i) {
        if (!a.samples[i].valid()) continue;
        worstQ = std::max(worstQ, (a.samples[i].qRad - b.samples[i].qRad).cwiseAbs().maxCoeff());
        worstS = std::max(worstS, (mirrorVector(a.samples[i].p_s_r) - b.samples[i].p_s_r).norm());
    }
    EXPECT_LT(worstQ, 1e-6);
    EXPECT_LT(worstS, 1e-6);
    // Mirroring twice is the identity.
    const SessionData twice = mirroredSession(left);
    EXPECT_TRUE(twice.meta.R_r_s0_ref.isApprox(right.meta.R_r_s0_ref, 0.0));
    EXPECT_EQ(twice.shoulderMarg.back().gyrRadPerS, right.shoulderMarg.back().gyrRadPerS);
}


TEST(OnlineReconstruction, with_enough_latency_reproduces_the_offline_result) {
    const auto names = scenarioNames();
    ASSERT_FALSE(names.empty());
    const sim::SimulationOutput& sim = simulated(names.front());
    const ReconstructionResult offline = reconstructSession(sim.session);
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
    for (const std::string name : {"dropouts_51hz", "strong_compensation"}) {
        if (std::find(names.begin(), names.end(), name) == names.end()) continue;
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
    }
}
