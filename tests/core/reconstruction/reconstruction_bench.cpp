// SPDX-License-Identifier: GPL-3.0-or-later
// Speed of the reconstruction (issue 3): one step of each stage, and a whole
// session end to end (read + reconstruct) when ARMREHAB_BENCH_SESSION names a
// session folder (e.g. one written by `armrehab-cli simulate`).
#include "core/orientation/shoulder_marg_filter.h"
#include "core/reconstruction/arm_solver.h"
#include "core/reconstruction/ik_integrator.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/session/session_io.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include "synthetic_arm.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

using namespace armrehab;
using namespace armrehab::core;

namespace {

struct Fixture {
    ArmGeometry geometry;
    std::vector<test::SyntheticArm> arms;
    Fixture() {
        std::mt19937 rng(99);
        geometry.T_ee_w.translation() = Eigen::Vector3d(0, 0, 0.02);
        geometry.R_e_acc = test::randomRotation(rng, 1.0);
        for (int i = 0; i < 256; ++i) {
            arms.push_back(test::makeArm(geometry, test::randomWorkingJoints(rng), test::seatedShoulder(rng, 0.2)));
        }
    }
};

const Fixture& fixture() {
    static const Fixture f;
    return f;
}

void BM_ClosedFormStep(benchmark::State& state) {
    const Fixture& f = fixture();
    std::size_t i = 0;
    for (auto _ : state) {
        const auto& a = f.arms[i++ & 255U];
        benchmark::DoNotOptimize(solveArmClosedForm(f.geometry, a.T_r_ee, a.specAcc, a.T_r_s0.linear(),
                                                    a.T_r_s0.translation()));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ClosedFormStep);

void BM_ClikStep(benchmark::State& state) {
    const Fixture& f = fixture();
    ArmIkIntegrator ik(f.geometry.model);
    ik.reset(f.arms[0].q);
    std::size_t i = 0;
    for (auto _ : state) {
        const auto& a = f.arms[i++ & 255U];
        const Eigen::Isometry3d T = a.T_r_s0.inverse() * a.T_r_w;
        benchmark::DoNotOptimize(ik.step(T, Twist::Zero(), 0.01));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ClikStep);

/// What one robot sample costs live: a MARG filter update, the closed form
/// and a CLIK step.
void BM_FullStep(benchmark::State& state) {
    const Fixture& f = fixture();
    ArmIkIntegrator ik(f.geometry.model);
    ik.reset(f.arms[0].q);
    ShoulderMargFilter filter;
    std::size_t i = 0;
    for (auto _ : state) {
        const auto& a = f.arms[i++ & 255U];
        filter.update(Eigen::Vector3d(0.01, -0.02, 0.005), Eigen::Vector3d(0.1, 0.2, 9.8),
                      Eigen::Vector3d(20.0, 1.0, -40.0), 0.01);
        const ArmPoseEstimate est =
            solveArmClosedForm(f.geometry, a.T_r_ee, a.specAcc, a.T_r_s0.linear(), a.T_r_s0.translation());
        Eigen::Isometry3d T_r_s0 = Eigen::Isometry3d::Identity();
        T_r_s0.linear() = est.R_r_s0;
        T_r_s0.translation() = est.p_s_r;
        benchmark::DoNotOptimize(ik.step(T_r_s0.inverse() * est.T_r_w, Twist::Zero(), 0.01));
        benchmark::DoNotOptimize(filter.quaternion());
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FullStep);

/// The live path as the application drives it (ui/live/live_feed.cpp): every
/// sample of a simulated 2-minute session (still_trunk: 100 Hz robot, 102.4 Hz
/// sensors, with their jitter) added to an OnlineReconstructor as it arrives,
/// update() every range(0) ms of session time (15: the live feed's timer);
/// range(1) = 1: the incremental path (the default), 0: the window path it
/// replaced (Params::incremental = false); range(2): the latency, ms (150:
/// the default and the live feed's). Reported per robot sample: the
/// whole cost of the live reconstruction (calibration, MARG filter, fits,
/// both closed forms, the CLIK step) divided by the robot samples.
void BM_OnlineReconstructorPerRobotSample(benchmark::State& state) {
    static const sim::SimulationOutput sim = sim::simulate(sim::readScenarioFile(
        std::filesystem::path(ARMREHAB_TEST_DATA_DIR) / "scenarios" / "still_trunk.json"));
    const SessionData& s = sim.session;
    const double every = static_cast<double>(state.range(0)) * 1e-3;
    const double tEnd = std::max({s.robot.back().t, s.armAcc.back().t, s.shoulderMarg.back().t});
    std::size_t emitted = 0;
    for (auto _ : state) {
        OnlineReconstructor::Params params;
        params.incremental = state.range(1) != 0;
        params.latencyS = static_cast<double>(state.range(2)) * 1e-3;
        OnlineReconstructor online(s.meta, params);
        std::size_t ir = 0, ia = 0, im = 0;
        for (double t = every; t < tEnd + every; t += every) {
            while (ir < s.robot.size() && s.robot[ir].t <= t) online.addRobot(s.robot[ir++]);
            while (ia < s.armAcc.size() && s.armAcc[ia].t <= t) online.addArmAcc(s.armAcc[ia++]);
            while (im < s.shoulderMarg.size() && s.shoulderMarg[im].t <= t) online.addShoulderMarg(s.shoulderMarg[im++]);
            emitted += online.update().size();
        }
    }
    benchmark::DoNotOptimize(emitted);
    state.counters["robot_samples"] = static_cast<double>(s.robot.size());
    // Seconds of CPU per robot sample (the inverse of items_per_second).
    state.counters["s_per_robot_sample"] =
        benchmark::Counter(static_cast<double>(state.iterations() * s.robot.size()),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(s.robot.size()));
}
BENCHMARK(BM_OnlineReconstructorPerRobotSample)
    ->ArgNames({"update_ms", "incremental", "latency_ms"})
    ->Args({15, 1, 150})
    ->Args({15, 0, 150})
    ->Args({5, 1, 150})
    ->Args({100, 1, 150})
    ->Args({15, 1, 600})
    ->Unit(benchmark::kMillisecond);

/// The floor of the live path: the same session reconstructed offline in one
/// window, forward filter only (every robot sample processed once: the MARG
/// filter, two closed forms, the four fits, the CLIK step), per robot sample.
void BM_OfflineForwardPerRobotSample(benchmark::State& state) {
    static const sim::SimulationOutput sim = sim::simulate(sim::readScenarioFile(
        std::filesystem::path(ARMREHAB_TEST_DATA_DIR) / "scenarios" / "still_trunk.json"));
    ReconstructionParams p;
    p.margForwardBackward = false;
    p.offlineWindowS = 0.0;
    for (auto _ : state) {
        const ReconstructionResult r = reconstructSession(sim.session, p);
        benchmark::DoNotOptimize(r.samples.data());
    }
    state.counters["s_per_robot_sample"] =
        benchmark::Counter(static_cast<double>(state.iterations() * sim.session.robot.size()),
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_OfflineForwardPerRobotSample)->Unit(benchmark::kMillisecond);

void BM_SessionEndToEnd(benchmark::State& state) {
    const char* dir = std::getenv("ARMREHAB_BENCH_SESSION");
    if (dir == nullptr) {
        state.SkipWithError("set ARMREHAB_BENCH_SESSION to a session folder");
        return;
    }
    std::size_t samples = 0;
    for (auto _ : state) {
        const SessionData session = readSession(dir);
        const ReconstructionResult r = reconstructSession(session);
        samples = session.robot.size();
        benchmark::DoNotOptimize(r.samples.data());
    }
    state.counters["robot_samples"] = static_cast<double>(samples);
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(samples));
}
BENCHMARK(BM_SessionEndToEnd)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
