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

// --- with the exercise's events (events.csv): analyseExerciseWithEvents ------

namespace {

SessionEvent ev(double t, SessionEventKind k, int target, int trial = 1) { return {t, k, target, trial}; }

/// Events of the simulated movements (their truth times), with what a real
/// events.csv holds besides: movements the events leave out, a pause inside
/// one, an abort in the middle of one and a new trial, a delivery of another
/// target, a kind for none, movements that share a boundary sample, one
/// before and one after the track.
std::vector<SessionEvent> eventsOfTheSession(std::span<const ArmTrackPoint> t) {
    using K = SessionEventKind;
    const auto& mv = patient().movements;
    std::vector<SessionEvent> e;
    e.push_back(ev(t.front().tS - 2.0, K::TargetShown, 0));  // before the track: no sample
    e.push_back(ev(t.front().tS - 1.0, K::TargetDelivered, 0));
    e.push_back(ev(mv.front().tStartS - 0.25, K::TrialStart, -1));  // the first movement starts before the track
    for (std::size_t m = 0; m < mv.size(); ++m) {
        const auto& x = mv[m];
        if (m == 2) continue;  // the events mark 7 of the 8
        int trial = m >= 5 ? 2 : 1;
        if (m == 5) e.push_back(ev(x.tStartS - 0.3, K::TrialStart, -1, 2));
        e.push_back(ev(x.tStartS - 0.2, K::TargetShown, x.target, trial));
        if (m == 1) {  // paused on the way out
            e.push_back(ev(x.tStartS + 0.3, K::TrialPause, -1, trial));
            e.push_back(ev(x.tStartS + 0.6, K::TrialResume, -1, trial));
        }
        e.push_back(ev(x.tAtTargetS, K::TargetReached, x.target, trial));
        if (m == 4) {  // aborted at the target: this movement is lost, not the earlier ones
            e.push_back(ev(x.tAtTargetS + 0.1, K::TrialAbort, -1, trial));
            continue;
        }
        e.push_back(ev(x.tLeaveTargetS, K::TargetPicked, x.target, trial));
        if (m == 3) e.push_back(ev(x.tAtCenterS - 0.05, K::TargetDelivered, x.target + 1, trial));  // not its target
        if (m == 6) {
            // Delivered exactly at a sample's time, and the next one shown at
            // the same time: that sample belongs to both.
            const auto it = std::lower_bound(t.begin(), t.end(), x.tAtCenterS,
                                             [](const ArmTrackPoint& p, double s) { return p.tS < s; });
            const double at = it == t.end() ? x.tAtCenterS : it->tS;
            e.push_back(ev(at, K::TargetDelivered, -1, trial));
            continue;
        }
        e.push_back(ev(x.tAtCenterS + 0.1, K::TargetDelivered, x.target, trial));
    }
    // The last movement shown at the previous one's delivery (m == 7 follows 6).
    for (std::size_t i = 0; i + 1 < e.size(); ++i) {
        if (e[i].kind == K::TargetDelivered && e[i].target == -1 && e[i + 1].kind == K::TargetShown) {
            e[i + 1].tS = e[i].tS;
        }
    }
    std::stable_sort(e.begin(), e.end(), [](const SessionEvent& a, const SessionEvent& b) { return a.tS < b.tS; });
    e.push_back(ev(t.back().tS + 1.0, K::TargetShown, 3, 2));  // after the track: no sample
    e.push_back(ev(t.back().tS + 2.0, K::TargetDelivered, 3, 2));
    return e;
}

struct StreamedWithEvents {
    ExerciseResult result;
    bool byEvents = false;
    EventSegmentationDiagnostics diagnostics;
    std::size_t maxRetained = 0;
};

StreamedWithEvents streamedWithEvents(std::span<const ArmTrackPoint> t, const Eigen::Vector3d& ref,
                                      const RouletteLayout& layout, std::span<const SessionEvent> events,
                                      const CompensationParams& comp = {}, const EventSegmentationParams& ep = {}) {
    StreamingExerciseAnalyser a(ref, layout, events, {}, comp, ep);
    for (const ArmTrackPoint& p : t) a.add(p);
    StreamedWithEvents out;
    out.result = a.finish();
    out.byEvents = a.segmentedByEvents();
    out.diagnostics = a.eventDiagnostics();
    out.maxRetained = a.maxRetainedSamples();
    return out;
}

void expectSameWithEvents(std::span<const ArmTrackPoint> t, const Eigen::Vector3d& ref, const RouletteLayout& layout,
                          std::span<const SessionEvent> events, const std::string& what,
                          const CompensationParams& comp = {}, const EventSegmentationParams& ep = {}) {
    EventSegmentationDiagnostics d;
    const ExerciseResult batch = analyseExerciseWithEvents(t, ref, layout, events, {}, comp, ep, &d);
    const StreamedWithEvents s = streamedWithEvents(t, ref, layout, events, comp, ep);
    expectSame(s.result, batch, what);
    EXPECT_EQ(s.byEvents, !segmentMovementsFromEvents(t, events, layout, ep).empty()) << what;
    EXPECT_EQ(s.diagnostics.abandoned, d.abandoned) << what;
    EXPECT_EQ(s.diagnostics.unmatchedDeliveries, d.unmatchedDeliveries) << what;
    EXPECT_EQ(s.diagnostics.tooFewSamples, d.tooFewSamples) << what;
    EXPECT_EQ(s.diagnostics.pausedDropped, d.pausedDropped) << what;
}

}  // namespace

TEST(StreamingAnalysisEvents, the_events_make_other_movements_than_the_path) {
    // Otherwise equality with events would prove nothing the path tests do not.
    const RouletteLayout layout = rouletteLayout(patient().session.meta);
    const auto events = eventsOfTheSession(track());
    const ExerciseResult byEvents = analyseExerciseWithEvents(track(), reference(), layout, events);
    const ExerciseResult byPath = analyseExercise(track(), reference(), layout);
    ASSERT_EQ(byPath.movements.size(), 8U);
    // 7 marked, one aborted: 6, their spans the events'.
    ASSERT_EQ(byEvents.movements.size(), 6U);
    EXPECT_NE(byEvents.movements[0].movement.startS, byPath.movements[0].movement.startS);
    EXPECT_GE(byEvents.compensationEvents.size(), 1U);
    const StreamedWithEvents s = streamedWithEvents(track(), reference(), layout, events);
    EXPECT_TRUE(s.byEvents);
    EXPECT_EQ(s.diagnostics.abandoned, 1U);            // the aborted one
    EXPECT_EQ(s.diagnostics.unmatchedDeliveries, 1U);  // the other target's delivery
    EXPECT_EQ(s.diagnostics.tooFewSamples, 2U);        // before and after the track
    // The shared boundary sample: last of one movement, first of the next.
    EXPECT_EQ(s.result.movements[4].movement.lastIndex, s.result.movements[5].movement.firstIndex);
}

TEST(StreamingAnalysisEvents, equals_the_whole_track_analysis_with_events_for_every_layout) {
    const RouletteLayout layout = rouletteLayout(patient().session.meta);
    const Eigen::Vector3d ref = reference();
    const auto events = eventsOfTheSession(track());
    expectSameWithEvents(track(), ref, layout, events, "layout");
    // An exercise start inside the second marked movement: the first is left
    // out, the second keeps its part after the start, indices of the whole track.
    RouletteLayout later = layout;
    later.startS = patient().movements[1].tStartS + 0.4;
    expectSameWithEvents(track(), ref, later, events, "later start");
    RouletteLayout noCentre = layout, noRadius = layout;
    noCentre.center_r.reset();
    noRadius.radiusM.reset();
    expectSameWithEvents(track(), ref, noCentre, events, "no centre");
    expectSameWithEvents(track(), ref, noRadius, events, "no radius");
    expectSameWithEvents(track(), ref, RouletteLayout{}, events, "none");
    RouletteLayout noneLater;
    noneLater.startS = later.startS;
    expectSameWithEvents(track(), ref, noneLater, events, "none, later start");
    // Lower thresholds (caution and alert events); paused movements dropped.
    for (const double alert : {0.02, 0.04}) {
        CompensationParams comp;
        comp.alertDisplacementM = alert;
        comp.cautionDisplacementM = alert / 2.0;
        expectSameWithEvents(track(), ref, layout, events, "alert " + std::to_string(alert), comp);
    }
    expectSameWithEvents(track(), ref, layout, events, "paused dropped", {}, {.keepPausedMovements = false});
}

TEST(StreamingAnalysisEvents, falls_back_to_the_path_as_the_whole_track_analysis_does) {
    // Events that form no movement with two samples: the hand path's movements.
    const RouletteLayout layout = rouletteLayout(patient().session.meta);
    const Eigen::Vector3d ref = reference();
    const double t0 = track()[100].tS;
    const std::vector<SessionEvent> none = {ev(t0 + 1e-4, SessionEventKind::TargetShown, 1),
                                            ev(t0 + 2e-4, SessionEventKind::TargetDelivered, 1),
                                            ev(t0 + 3e-4, SessionEventKind::TargetShown, 2)};
    expectSameWithEvents(track(), ref, layout, none, "no usable movement");
    const StreamedWithEvents s = streamedWithEvents(track(), ref, layout, none);
    EXPECT_FALSE(s.byEvents);
    EXPECT_EQ(s.result.movements.size(), 8U);
    expectSameWithEvents(track(), ref, RouletteLayout{}, none, "no usable movement, no layout");
}

TEST(StreamingAnalysisEvents, equals_the_whole_track_analysis_on_prefixes_and_suffixes) {
    // The end of the track inside a movement, before any, on its shared sample.
    const RouletteLayout layout = rouletteLayout(patient().session.meta);
    const Eigen::Vector3d ref = reference();
    const auto& t = track();
    const auto events = eventsOfTheSession(t);
    for (std::size_t n : {0UL, 1UL, 2UL, 3UL, 7UL}) {
        expectSameWithEvents(std::span<const ArmTrackPoint>(t.data(), n), ref, layout, events, "first " + std::to_string(n));
    }
    for (std::size_t n = 150; n < t.size(); n += 433) {
        expectSameWithEvents(std::span<const ArmTrackPoint>(t.data(), n), ref, layout, events, "first " + std::to_string(n));
        expectSameWithEvents(std::span<const ArmTrackPoint>(t).subspan(n), ref, layout, events, "from " + std::to_string(n));
        if (HasFailure()) return;
    }
}

TEST(StreamingAnalysisEvents, the_events_add_no_held_samples) {
    // The events are known up front; the samples still stream.
    const RouletteLayout layout = rouletteLayout(patient().session.meta);
    const Eigen::Vector3d ref = reference();
    std::size_t without = 0;
    streamed(track(), ref, layout, {}, &without);
    const auto events = eventsOfTheSession(track());
    EXPECT_EQ(streamedWithEvents(track(), ref, layout, events).maxRetained, without);
}
