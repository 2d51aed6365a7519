// SPDX-License-Identifier: GPL-3.0-or-later
// Event-based segmentation: synthetic event lists and a synthetic hand path
// whose movements, directions, joint ranges and shoulder displacement are
// known by construction.
#include "core/analysis/event_segmentation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace armrehab::core {
namespace {

using K = SessionEventKind;
constexpr double kPi = std::numbers::pi;
const Eigen::Vector2d kCenter(0.0, 0.45);
constexpr double kRadius = 0.18;
constexpr double kDt = 0.01;  // 100 Hz track

/// Minimum-jerk progress 0 → 1 over τ ∈ [0, 1].
double minJerk(double tau) {
    tau = std::clamp(tau, 0.0, 1.0);
    return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
}

struct PlannedMovement {
    int target;
    double reachFraction;  ///< how far towards the target the hand goes (1 = on the circle)
    double q1PeakRad;      ///< q1 grows with the distance to this value at the far point
    double shoulderPeakM;  ///< shoulder displacement at the far point
};

/// A synthetic exercise: each movement waits 0.5 s at the centre (target shown
/// at its start), goes out in 1.2 s, holds 0.4 s, comes back in 1.2 s
/// (delivered when back). Returns the track and the events of the game.
struct Synthetic {
    std::vector<ArmTrackPoint> track;
    std::vector<SessionEvent> events;
};

Synthetic makeExercise(const std::vector<PlannedMovement>& plan, double t0 = 20.0) {
    Synthetic s;
    s.events.push_back({t0, K::TrialStart, -1, 1});
    double t = t0;
    const auto sample = [&](double tS, const Eigen::Vector2d& hand, double q1, double shoulderM) {
        ArmTrackPoint p;
        p.tS = tS;
        p.qRad = JointVector::Zero();
        p.qRad[0] = q1;
        p.qRad[3] = 0.1;  // constant elbow: range 0 in every movement
        p.p_hand_r = Eigen::Vector3d(hand.x(), hand.y(), 0.10);
        p.p_s_r = Eigen::Vector3d(shoulderM, 0.0, 0.5);
        s.track.push_back(p);
    };
    for (const PlannedMovement& m : plan) {
        const double angle = 2.0 * kPi * m.target / 8.0;
        const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
        const double shown = t;
        s.events.push_back({shown, K::TargetShown, m.target, 1});
        const double outStart = shown + 0.5, outEnd = outStart + 1.2, backStart = outEnd + 0.4, backEnd = backStart + 1.2;
        for (; t < backEnd + 0.5 * kDt; t += kDt) {
            double f = 0.0;
            if (t >= outStart && t < outEnd) f = minJerk((t - outStart) / 1.2);
            else if (t >= outEnd && t < backStart) f = 1.0;
            else if (t >= backStart) f = 1.0 - minJerk((t - backStart) / 1.2);
            const double reach = f * m.reachFraction;
            sample(t, kCenter + reach * kRadius * dir, f * m.q1PeakRad, f * m.shoulderPeakM);
        }
        s.events.push_back({outEnd - 0.1, K::TargetReached, m.target, 1});
        s.events.push_back({outEnd + 0.3, K::TargetPicked, m.target, 1});
        s.events.push_back({s.track.back().tS, K::TargetDelivered, m.target, 1});
    }
    s.events.push_back({t, K::TrialEnd, -1, 1});
    std::stable_sort(s.events.begin(), s.events.end(),
                     [](const SessionEvent& a, const SessionEvent& b) { return a.tS < b.tS; });
    return s;
}

RouletteLayout layout() {
    RouletteLayout l;
    l.center_r = kCenter;
    l.radiusM = kRadius;
    l.startS = 20.0;
    return l;
}

TEST(EventSegmentation, CleanSequenceGivesOneMovementPerDelivery) {
    const std::vector<SessionEvent> ev{
        {17.0, K::TrialStart, -1, 1},    {17.0, K::TargetShown, 2, 1},     {18.0, K::TargetReached, 2, 1},
        {18.4, K::TargetPicked, 2, 1},   {19.5, K::TargetDelivered, 2, 1}, {19.5, K::TargetShown, 3, 1},
        {21.5, K::TargetDelivered, 3, 1}, {22.0, K::TrialEnd, -1, 1},
    };
    EventSegmentationDiagnostics d;
    const auto m = movementsFromEvents(ev, {}, &d);
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[0].target, 2);
    EXPECT_DOUBLE_EQ(m[0].shownS, 17.0);
    EXPECT_DOUBLE_EQ(m[0].reachedS, 18.0);
    EXPECT_DOUBLE_EQ(m[0].pickedS, 18.4);
    EXPECT_DOUBLE_EQ(m[0].deliveredS, 19.5);
    EXPECT_EQ(m[1].target, 3);
    EXPECT_TRUE(std::isnan(m[1].reachedS)) << "reached/picked are optional";
    EXPECT_TRUE(std::isnan(m[1].pickedS));
    EXPECT_EQ(d.abandoned + d.unmatchedDeliveries, 0u);
}

TEST(EventSegmentation, BrokenSequencesAreHandledAndCounted) {
    const std::vector<SessionEvent> ev{
        {1.0, K::TargetShown, 0, 1},       // abandoned: another shown follows
        {2.0, K::TargetShown, 1, 1},       // completed
        {3.0, K::TargetDelivered, 1, 1},
        {3.5, K::TargetDelivered, 1, 1},   // no open movement
        {4.0, K::TargetShown, 2, 1},
        {4.5, K::TargetDelivered, 5, 1},   // wrong target: ignored, movement stays open
        {5.0, K::TargetDelivered, -1, 1},  // -1 matches: completes target 2
        {6.0, K::TargetShown, 3, 1},
        {7.0, K::TrialAbort, -1, 1},       // abandoned by the abort
        {8.0, K::TargetShown, 4, 2},       // abandoned by the next trial's event
        {9.0, K::TrialStart, -1, 3},
        {10.0, K::TargetShown, 6, 3},      // abandoned: the file ends
    };
    EventSegmentationDiagnostics d;
    const auto m = movementsFromEvents(ev, {}, &d);
    ASSERT_EQ(m.size(), 2u);
    EXPECT_EQ(m[0].target, 1);
    EXPECT_DOUBLE_EQ(m[0].shownS, 2.0);
    EXPECT_EQ(m[1].target, 2);
    EXPECT_DOUBLE_EQ(m[1].deliveredS, 5.0);
    EXPECT_EQ(d.abandoned, 4u);
    EXPECT_EQ(d.unmatchedDeliveries, 2u);
    EXPECT_TRUE(movementsFromEvents({}).empty());
}

TEST(EventSegmentation, PauseInsideAMovementIsMeasuredAndCanDropIt) {
    const std::vector<SessionEvent> ev{
        {10.0, K::TargetShown, 1, 1}, {11.0, K::TrialPause, -1, 1}, {14.5, K::TrialResume, -1, 1},
        {16.0, K::TargetDelivered, 1, 1},
        {16.0, K::TargetShown, 2, 1}, {17.0, K::TrialPause, -1, 1}, {18.0, K::TargetDelivered, 2, 1},  // still paused
        {18.0, K::TargetShown, 3, 1}, {19.0, K::TargetDelivered, 3, 1},
    };
    const auto kept = movementsFromEvents(ev);
    ASSERT_EQ(kept.size(), 3u);
    EXPECT_DOUBLE_EQ(kept[0].pausedS, 3.5);
    EXPECT_DOUBLE_EQ(kept[1].pausedS, 1.0);
    EXPECT_DOUBLE_EQ(kept[2].pausedS, 0.0);
    EventSegmentationDiagnostics d;
    const auto dropped = movementsFromEvents(ev, {.keepPausedMovements = false}, &d);
    ASSERT_EQ(dropped.size(), 1u);
    EXPECT_EQ(dropped[0].target, 3);
    EXPECT_EQ(d.pausedDropped, 2u);
}

TEST(EventSegmentation, MovementsOnTheTrackSpanTheEventsAndPointAtTheirTargets) {
    std::vector<PlannedMovement> plan;
    for (int k = 0; k < 8; ++k) plan.push_back({(3 * k) % 8, 1.0, 0.1 * (k + 1), 0.0});
    const Synthetic s = makeExercise(plan);
    const auto movements = segmentMovementsFromEvents(s.track, s.events, layout());
    const auto ev = movementsFromEvents(s.events);
    ASSERT_EQ(movements.size(), plan.size());
    for (std::size_t i = 0; i < movements.size(); ++i) {
        const Movement& m = movements[i];
        EXPECT_DOUBLE_EQ(m.startS, ev[i].shownS);
        EXPECT_DOUBLE_EQ(m.endS, ev[i].deliveredS);
        // Index range: first sample at/after shown, last at/before delivered.
        EXPECT_GE(s.track[m.firstIndex].tS, m.startS);
        if (m.firstIndex > 0) {
            EXPECT_LT(s.track[m.firstIndex - 1].tS, m.startS);
        }
        EXPECT_LE(s.track[m.lastIndex].tS, m.endS);
        if (m.lastIndex + 1 < s.track.size()) {
            EXPECT_GT(s.track[m.lastIndex + 1].tS, m.endS);
        }
        EXPECT_NEAR(m.peakDistanceM, kRadius, 1e-9);
        const double expectedAngle = 2.0 * kPi * plan[i].target / 8.0;
        EXPECT_NEAR(std::remainder(m.directionRad - expectedAngle, 2.0 * kPi), 0.0, 1e-9) << "movement " << i;
        EXPECT_GT(m.peakS, ev[i].shownS + 0.5);
        EXPECT_LT(m.peakS, ev[i].deliveredS - 1.2);
    }
}

TEST(EventSegmentation, RomPerMovementAndCompensationFollowTheEvents) {
    // q1 reaches 0.1·(k+1) rad in movement k; only movement 2 has the trunk
    // moving (shoulder 0.15 m away at the far point: > 10 cm for a good part).
    std::vector<PlannedMovement> plan;
    for (int k = 0; k < 6; ++k) plan.push_back({k, 1.0, 0.1 * (k + 1), k == 2 ? 0.15 : 0.0});
    const Synthetic s = makeExercise(plan);
    const Eigen::Vector3d p_s_ref(0.0, 0.0, 0.5);
    const ExerciseResult r = analyseExerciseWithEvents(s.track, p_s_ref, layout(), s.events);
    ASSERT_EQ(r.movements.size(), plan.size());
    for (std::size_t k = 0; k < plan.size(); ++k) {
        EXPECT_NEAR(r.movements[k].joints[0].minRad, 0.0, 1e-12) << k;
        EXPECT_NEAR(r.movements[k].joints[0].maxRad, plan[k].q1PeakRad, 1e-12) << k;
        EXPECT_NEAR(r.movements[k].joints[3].rangeRad(), 0.0, 1e-12) << k;
        EXPECT_NEAR(r.movements[k].maxShoulderDisplacementM, plan[k].shoulderPeakM, 1e-12) << k;
    }
    EXPECT_NEAR(r.joints[0].maxRad, 0.6, 1e-12);
    ASSERT_EQ(r.compensationEvents.size(), 1u);
    EXPECT_EQ(r.compensationEvents[0].movement, 2u);
    EXPECT_EQ(r.compensationEvents[0].level, CompensationLevel::Alert);
    EXPECT_NEAR(r.compensationEvents[0].peakDisplacementM, 0.15, 1e-12);
    EXPECT_EQ(r.totalSamples, s.track.size());

    // The same path without events: the path-based analysis finds the same
    // movements here, and the same per-movement ranges.
    const ExerciseResult byPath = analyseExerciseWithEvents(s.track, p_s_ref, layout(), {});
    const ExerciseResult reference = analyseExercise(s.track, p_s_ref, layout());
    ASSERT_EQ(byPath.movements.size(), reference.movements.size());
    ASSERT_EQ(byPath.movements.size(), plan.size());
    for (std::size_t k = 0; k < plan.size(); ++k) {
        EXPECT_DOUBLE_EQ(byPath.movements[k].joints[0].maxRad, reference.movements[k].joints[0].maxRad);
        EXPECT_NEAR(byPath.movements[k].joints[0].maxRad, plan[k].q1PeakRad, 1e-12);
    }
    EXPECT_EQ(byPath.compensationEvents.size(), 1u);
}

TEST(EventSegmentation, ShortReachesTheHandPathMissesAreStillMovements) {
    // A weak patient reaching only 40 % of the radius: below the path-based
    // leave threshold (50 %), but the game's events still delimit each try.
    std::vector<PlannedMovement> plan;
    for (int k = 0; k < 4; ++k) plan.push_back({k * 2, 0.4, 0.2, 0.0});
    const Synthetic s = makeExercise(plan);
    EXPECT_TRUE(segmentMovements(s.track, layout()).empty());
    const auto movements = segmentMovementsFromEvents(s.track, s.events, layout());
    ASSERT_EQ(movements.size(), 4u);
    for (const Movement& m : movements) EXPECT_NEAR(m.peakDistanceM, 0.4 * kRadius, 1e-9);
}

TEST(EventSegmentation, MovementsWithoutSamplesAreDroppedAndCounted) {
    const Synthetic s = makeExercise({{0, 1.0, 0.3, 0.0}});
    std::vector<SessionEvent> ev = s.events;
    // A movement after the end of the track (the recording stopped early).
    const double tEnd = s.track.back().tS;
    ev.push_back({tEnd + 1.0, K::TargetShown, 1, 1});
    ev.push_back({tEnd + 3.0, K::TargetDelivered, 1, 1});
    EventSegmentationDiagnostics d;
    const auto m = segmentMovementsFromEvents(s.track, ev, layout(), {}, &d);
    EXPECT_EQ(m.size(), 1u);
    EXPECT_EQ(d.tooFewSamples, 1u);
    // Without a layout centre: the median hand position, on the segment from
    // the centre to target 0, so the far point is still in direction 0.
    RouletteLayout noCentre;
    const auto m2 = segmentMovementsFromEvents(s.track, ev, noCentre);
    ASSERT_EQ(m2.size(), 1u);
    EXPECT_NEAR(m2[0].directionRad, 0.0, 1e-6);
}

}  // namespace
}  // namespace armrehab::core
