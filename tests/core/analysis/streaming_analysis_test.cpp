// SPDX-License-Identifier: GPL-3.0-or-later
// The streaming analysis (issue 9, memory) against the whole-track one
// (analyseExercise), on a virtual patient with sensor gaps (flagged samples),
// trunk compensation (alert and caution events) and an exercise start:
// every number equal to the bit, for the layout of meta.json, without one
// (the centre and radius from the whole track), and on every short prefix
// (the running median's ends). The samples it holds are bounded by counts
// that do not depend on the session's length.
#include "core/analysis/streaming_analysis.h"

#include "core/io/json.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace armrehab::core;

namespace {

const sim::SimulationOutput& patient() {
    static const sim::SimulationOutput s = sim::simulate(sim::parseScenario(io::parseJson(R"({
      "seed": 21,
      "timeline": { "dock_s": 2, "carry_s": 3, "settle_s": 1, "reference_s": 2 },
      "exercise": { "center_r": [0.0, 0.45, 0.10], "radius_m": 0.18, "targets": 8, "movements": 8, "order": "random" },
      "trunk": { "translation_peak_m": 0.09, "lean_peak_deg": 6.0 },
      "robot": { "rate_hz": 100, "jitter_s": 0.0005, "drop_probability": 0.01 },
      "arm_acc": { "rate_hz": 51.2, "drop_probability": 0.03, "random_gaps": 3, "random_gap_duration_s": 0.4,
                   "noise_mps2": 0.03 },
      "shoulder_marg": { "rate_hz": 51.2, "drop_probability": 0.03, "random_gaps": 2, "random_gap_duration_s": 0.6,
                         "gyr_noise_radps": 0.003, "mag_noise_uT": 0.4 }
    })", "streaming.json")));
    return s;
}

/// The track as the `rom` command sees it; a short gap limit flags samples.
const std::vector<ArmTrackPoint>& track() {
    static const std::vector<ArmTrackPoint> t = [] {
        ReconstructionParams params;
        params.maxSensorGapS = 0.06;
        return toTrack(reconstructSession(patient().session, params));
    }();
    return t;
}

Eigen::Vector3d reference() { return reconstructSession(patient().session).calibration.p_s_ref_r; }

/// Equal to the bit (NaN equals NaN).
void expectSame(double a, double b, const std::string& what) {
    EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << what << ": streaming " << a << ", whole track " << b;
}

void expectSame(const std::array<JointRange, kArmDof>& a, const std::array<JointRange, kArmDof>& b,
                const std::string& what) {
    for (std::size_t j = 0; j < a.size(); ++j) {
        expectSame(a[j].minRad, b[j].minRad, what + " q" + std::to_string(j + 1) + " min");
        expectSame(a[j].maxRad, b[j].maxRad, what + " q" + std::to_string(j + 1) + " max");
    }
}

void expectSame(const ExerciseResult& s, const ExerciseResult& b, const std::string& what) {
    expectSame(s.joints, b.joints, what + " exercise");
    expectSame(s.maxShoulderDisplacementM, b.maxShoulderDisplacementM, what + " displacement");
    EXPECT_EQ(s.validSamples, b.validSamples) << what;
    EXPECT_EQ(s.totalSamples, b.totalSamples) << what;
    ASSERT_EQ(s.movements.size(), b.movements.size()) << what;
    for (std::size_t m = 0; m < s.movements.size(); ++m) {
        const std::string w = what + " movement " + std::to_string(m);
        const Movement& x = s.movements[m].movement;
        const Movement& y = b.movements[m].movement;
        expectSame(x.startS, y.startS, w + " start");
        expectSame(x.endS, y.endS, w + " end");
        expectSame(x.peakS, y.peakS, w + " peak time");
        expectSame(x.peakDistanceM, y.peakDistanceM, w + " peak distance");
        expectSame(x.directionRad, y.directionRad, w + " direction");
        EXPECT_EQ(x.firstIndex, y.firstIndex) << w;
        EXPECT_EQ(x.lastIndex, y.lastIndex) << w;
        expectSame(s.movements[m].joints, b.movements[m].joints, w);
        expectSame(s.movements[m].maxShoulderDisplacementM, b.movements[m].maxShoulderDisplacementM, w + " displacement");
    }
    ASSERT_EQ(s.compensationEvents.size(), b.compensationEvents.size()) << what;
    for (std::size_t e = 0; e < s.compensationEvents.size(); ++e) {
        const std::string w = what + " event " + std::to_string(e);
        const CompensationEvent& x = s.compensationEvents[e];
        const CompensationEvent& y = b.compensationEvents[e];
        EXPECT_EQ(x.movement, y.movement) << w;
        EXPECT_EQ(x.level, y.level) << w;
        expectSame(x.startS, y.startS, w + " start");
        expectSame(x.endS, y.endS, w + " end");
        expectSame(x.peakDisplacementM, y.peakDisplacementM, w + " peak");
        expectSame(x.fractionAbove, y.fractionAbove, w + " fraction");
    }
}

ExerciseResult streamed(std::span<const ArmTrackPoint> t, const Eigen::Vector3d& ref, const RouletteLayout& layout,
                        const CompensationParams& comp = {}, std::size_t* maxRetained = nullptr) {
    StreamingExerciseAnalyser a(ref, layout, {}, comp);
    for (const ArmTrackPoint& p : t) a.add(p);
    if (maxRetained) *maxRetained = a.maxRetainedSamples();
    return a.finish();
}

/// Most consecutive flagged samples.
std::size_t longestInvalidRun(std::span<const ArmTrackPoint> t) {
    std::size_t run = 0, longest = 0;
    for (const auto& p : t) {
        run = p.valid ? 0 : run + 1;
        longest = std::max(longest, run);
    }
    return longest;
}

}  // namespace

TEST(StreamingAnalysis, the_session_has_what_the_comparison_needs) {
    // Otherwise the tests below would compare little: flagged samples,
    // movements, events of both levels' worth of displacement.
    const auto& t = track();
    const ExerciseResult b = analyseExercise(t, reference(), rouletteLayout(patient().session.meta));
    EXPECT_GT(t.size() - b.validSamples, 50U);
    EXPECT_EQ(b.movements.size(), 8U);
    EXPECT_GE(b.compensationEvents.size(), 1U);
}

TEST(StreamingAnalysis, equals_the_whole_track_analysis_with_the_sessions_layout) {
    const RouletteLayout layout = rouletteLayout(patient().session.meta);
    const Eigen::Vector3d ref = reference();
    expectSame(streamed(track(), ref, layout), analyseExercise(track(), ref, layout), "layout");
    // An exercise that starts after the first output samples (they are left out).
    RouletteLayout later = layout;
    later.startS = *layout.startS + 4.0;
    const ExerciseResult laterBatch = analyseExercise(track(), ref, later);
    EXPECT_LT(laterBatch.totalSamples, track().size() - 300);
    expectSame(streamed(track(), ref, later), laterBatch, "later start");
    // Lower thresholds: caution events, and alerts, where the default has none.
    for (const double alert : {0.02, 0.04, 0.06}) {
        CompensationParams comp;
        comp.alertDisplacementM = alert;
        comp.cautionDisplacementM = alert / 2.0;
        expectSame(streamed(track(), ref, layout, comp), analyseExercise(track(), ref, layout, {}, comp),
                   "alert " + std::to_string(alert));
    }
}

TEST(StreamingAnalysis, equals_the_whole_track_analysis_without_a_layout) {
    // No centre or radius: the median hand position and the percentile radius
    // over the whole exercise, which the streaming analysis keeps for it.
    const Eigen::Vector3d ref = reference();
    RouletteLayout layout = rouletteLayout(patient().session.meta);
    layout.center_r.reset();
    expectSame(streamed(track(), ref, layout), analyseExercise(track(), ref, layout), "no centre");
    layout = rouletteLayout(patient().session.meta);
    layout.radiusM.reset();
    expectSame(streamed(track(), ref, layout), analyseExercise(track(), ref, layout), "no radius");
    expectSame(streamed(track(), ref, RouletteLayout{}), analyseExercise(track(), ref, RouletteLayout{}), "none");
}

TEST(StreamingAnalysis, equals_the_whole_track_analysis_on_every_short_prefix_suffix_and_around_each_gap) {
    // The running median's shifted windows at the ends, the end of the track
    // inside a movement or inside a run of flagged samples, its start anywhere.
    const RouletteLayout layout = rouletteLayout(patient().session.meta);
    RouletteLayout noStart = layout;
    noStart.startS.reset();
    const Eigen::Vector3d ref = reference();
    const auto& t = track();
    std::vector<std::size_t> ends;
    for (std::size_t n = 0; n <= 12; ++n) ends.push_back(n);
    for (std::size_t i = 1; i < t.size(); ++i) {
        if (t[i].valid != t[i - 1].valid) {
            for (std::size_t k = i > 3 ? i - 3 : 0; k <= i + 3 && k <= t.size(); ++k) ends.push_back(k);
        }
    }
    for (std::size_t n = 200; n < t.size(); n += 997) ends.push_back(n);
    for (const std::size_t n : ends) {
        const std::span<const ArmTrackPoint> part(t.data(), n);
        expectSame(streamed(part, ref, noStart), analyseExercise(part, ref, noStart), "first " + std::to_string(n));
        expectSame(streamed(part, ref, layout), analyseExercise(part, ref, layout), "first " + std::to_string(n) + " from start");
        if (HasFailure()) return;
    }
    // A track that starts anywhere, e.g. with the hand out at the perimeter
    // (the first sample opens the first candidate movement).
    for (std::size_t first = 1; first + 10 < t.size(); first += 151) {
        const std::span<const ArmTrackPoint> part = std::span<const ArmTrackPoint>(t).subspan(first);
        expectSame(streamed(part, ref, noStart), analyseExercise(part, ref, noStart), "from " + std::to_string(first));
        if (HasFailure()) return;
    }
}

TEST(StreamingAnalysis, holds_a_number_of_samples_bounded_by_the_median_and_the_gaps_not_the_length) {
    const RouletteLayout layout = rouletteLayout(patient().session.meta);
    const Eigen::Vector3d ref = reference();
    const auto& t = track();
    std::size_t held = 0;
    streamed(t, ref, layout, {}, &held);
    // Pending: the valid samples the centred median has not settled (up to
    // kRomMedianSamples before the first median), the flagged runs between them.
    EXPECT_LE(held, kRomMedianSamples + (kRomMedianSamples - 1) * longestInvalidRun(t));

    // Four times the session: as many held at most, the same result as the
    // whole track's.
    const auto repeated = [](const std::vector<ArmTrackPoint>& once, int times) {
        std::vector<ArmTrackPoint> out = once;
        for (int rep = 1; rep < times; ++rep) {
            const double shift = out.back().tS - once.front().tS + 0.01;
            for (ArmTrackPoint p : once) {
                p.tS += shift;
                out.push_back(p);
            }
        }
        return out;
    };
    const std::vector<ArmTrackPoint> longer = repeated(t, 4);
    std::size_t heldLonger = 0;
    const ExerciseResult r = streamed(longer, ref, layout, {}, &heldLonger);
    EXPECT_EQ(heldLonger, held);
    EXPECT_GE(r.movements.size(), 3U * 8U);
    expectSame(r, analyseExercise(longer, ref, layout), "four times the session");

    // Without flagged samples: at most the median's window, however long.
    std::vector<ArmTrackPoint> clean;
    for (const auto& p : t) {
        if (p.valid) clean.push_back(p);
    }
    std::size_t heldClean = 0, heldCleanLonger = 0;
    streamed(clean, ref, layout, {}, &heldClean);
    streamed(repeated(clean, 4), ref, layout, {}, &heldCleanLonger);
    EXPECT_LE(heldClean, kRomMedianSamples);
    EXPECT_EQ(heldCleanLonger, heldClean);

    // The layout-less case keeps the track whole until finish(): in its
    // temporary file, not in memory.
    StreamingExerciseAnalyser whole(ref, RouletteLayout{});
    for (const auto& p : longer) whole.add(p);
    EXPECT_TRUE(whole.keepsWholeTrack());
    EXPECT_EQ(whole.spilledSamples(), longer.size());
    EXPECT_EQ(whole.maxRetainedSamples(), 0U);
    expectSame(whole.finish(), analyseExercise(longer, ref, RouletteLayout{}), "four times, no layout");
}

TEST(StreamingAnalysis, refuses_samples_after_finish) {
    StreamingExerciseAnalyser a(Eigen::Vector3d::Zero(), RouletteLayout{});
    a.finish();
    EXPECT_THROW(a.add(ArmTrackPoint{}), std::logic_error);
    EXPECT_THROW(a.finish(), std::logic_error);
}
