// SPDX-License-Identifier: GPL-3.0-or-later
// ROM on the live path (issue 9): the samples the MARG filter needs to
// re-converge after a gap are left out of ROM live exactly as offline — for
// the whole margRecoveryS, although a live update re-processes a window
// shorter than that.
#include "accuracy_eval.h"

#include "core/io/json.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <sstream>

namespace armrehab::core {
namespace {

namespace fs = std::filesystem;

/// 51.2 Hz sensors, two MARG gaps longer than maxSensorGapS.
sim::SimulationOutput gappyPatient() {
    return sim::simulate(sim::parseScenario(io::parseJson(R"({ "seed": 77,
      "timeline": { "dock_s": 2, "carry_s": 3, "settle_s": 1, "reference_s": 2 },
      "exercise": { "movements": 4, "tail_s": 0.5 },
      "trunk": { "translation_peak_m": 0.03, "lean_peak_deg": 4.0 },
      "arm_acc": { "rate_hz": 51.2, "jitter_s": 0.001, "noise_mps2": 0.03 },
      "shoulder_marg": { "rate_hz": 51.2, "jitter_s": 0.001, "gyr_noise_radps": 0.003, "mag_noise_uT": 0.4,
                         "gyr_bias_radps": [0.02, -0.015, 0.01],
                         "gaps": [ { "t_start": 10.5, "duration_s": 0.8 }, { "t_start": 16.0, "duration_s": 1.0 } ] } })",
                                                          "live_rom.json")));
}

TEST(LiveRom, every_sample_within_the_recovery_time_after_a_marg_gap_is_left_out_live_as_offline) {
    const sim::SimulationOutput sim = gappyPatient();
    const ReconstructionParams params;
    OnlineReconstructor::Params live;
    live.latencyS = 0.15;
    ASSERT_LT(live.windowS, params.margRecoveryS) << "the case this test is about: a window shorter than the recovery";
    const std::vector<ReconstructedSample> online = testing::runOnline(sim.session, live, 0.1);
    const ReconstructionResult offline = reconstructSession(sim.session, params);
    std::vector<TimeInterval> gaps;
    for (const auto& g : sim.facts.gapsMarg) {
        if (g.durationS() > params.maxSensorGapS) gaps.push_back(g);
    }
    ASSERT_EQ(gaps.size(), 2U);
    const auto check = [&](const std::vector<ReconstructedSample>& samples, const char* what) {
        std::size_t inRecovery = 0, late = 0;
        for (const ReconstructedSample& s : samples) {
            if (!s.valid()) continue;
            for (const auto& g : gaps) {
                // Less one bracket (3 samples at 51.2 Hz) at each end of the stretch.
                const double after = s.tS - g.tEndS;
                if (after > 3.0 / 51.2 && after < params.margRecoveryS - 3.0 / 51.2) {
                    ++inRecovery;
                    if (after > live.windowS) ++late;
                    EXPECT_NE(s.flags & kReconMargRecovering, 0U)
                        << what << ": t = " << s.tS << " s, " << after
                        << " s after a MARG gap: expected kReconMargRecovering";
                }
            }
        }
        // 2 gaps × ~2.9 s × 100 Hz, of which ~0.5 s each beyond the live window.
        EXPECT_GT(inRecovery, 450U) << what;
        EXPECT_GT(late, 60U) << what;
    };
    check(offline.samples, "offline");
    check(online, "live");
    // Live and offline leave out the same samples.
    std::size_t j = 0, compared = 0;
    for (const ReconstructedSample& s : online) {
        while (j < offline.samples.size() && offline.samples[j].tS < s.tS) ++j;
        if (j >= offline.samples.size() || offline.samples[j].tS != s.tS) continue;
        EXPECT_EQ(s.flags & (kReconMargRecovering | kReconMargMissing),
                  offline.samples[j].flags & (kReconMargRecovering | kReconMargMissing))
            << "t = " << s.tS;
        ++compared;
    }
    EXPECT_GT(compared, online.size() - 5);
}

/// Live and offline ROM error per joint on every shipped scenario (the
/// figures of docs/reconstruction.md). Run by hand:
///   core_tests --gtest_also_run_disabled_tests --gtest_filter='LiveRom.DISABLED_*'
TEST(LiveRom, DISABLED_rom_error_per_scenario_offline_and_live) {
    for (const auto& entry : fs::directory_iterator(fs::path(ARMREHAB_TEST_DATA_DIR) / "scenarios")) {
        if (entry.path().extension() != ".json") continue;
        const sim::SimulationOutput sim = sim::simulate(sim::readScenarioFile(entry.path()));
        const ReconstructionResult offline = reconstructSession(sim.session);
        OnlineReconstructor::Params live;
        live.latencyS = 0.15;
        ReconstructionResult online;
        online.samples = testing::runOnline(sim.session, live, 0.1);
        online.calibration = offline.calibration;
        const std::string name = entry.path().stem().string();
        const testing::Accuracy a = testing::evaluate(sim, offline);
        const testing::Accuracy b = testing::evaluate(sim, online);
        testing::print("offline " + name, a);
        testing::print("live-0.15s " + name, b);
        ReconstructionParams fbParams;
        fbParams.margForwardBackward = true;
        const testing::Accuracy c = testing::evaluate(sim, reconstructSession(sim.session, fbParams));
        testing::print("fwd-bwd offline " + name, c);
        std::cout << "[rom] " << name << " offline/live ROM error (deg):";
        for (std::size_t i = 0; i < kArmDof; ++i) {
            std::cout << " q" << i + 1 << " " << a.romErrorRad[i] * 180.0 / M_PI << "/" << b.romErrorRad[i] * 180.0 / M_PI;
        }
        std::cout << '\n';
    }
}

}  // namespace
}  // namespace armrehab::core
