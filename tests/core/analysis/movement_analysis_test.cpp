// SPDX-License-Identifier: GPL-3.0-or-later
// Segmentation, ROM and compensation events on a synthetic roulette whose
// movements, joint extremes and shoulder excursions are known by construction.
#include "core/analysis/movement_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace armrehab::core;

namespace {

constexpr double kPi = EIGEN_PI;

double minimumJerk(double s) {  // 0 → 1 over s ∈ [0, 1]
    s = std::clamp(s, 0.0, 1.0);
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}

struct Roulette {
    std::vector<ArmTrackPoint> track;
    std::vector<double> peakDisplacement;  // per movement
    Eigen::Vector2d center{0.0, 0.45};
    double radius = 0.18;
    JointVector qMin = JointVector::Constant(1e9), qMax = JointVector::Constant(-1e9);
};

/// 24 movements to 8 targets; each: 0.5 s pause, 1.2 s out, 0.3 s hold, 1.2 s back.
/// Movement m bends the trunk so that the shoulder moves `bump(m)` metres at the
/// far point, following the hand's excursion profile.
Roulette makeRoulette(double (*bump)(std::size_t)) {
    Roulette r;
    const double dt = 0.01;
    double t = 0.0;
    for (std::size_t m = 0; m < 24; ++m) {
        const double dir = 2.0 * kPi * static_cast<double>(m % 8) / 8.0;
        const double segment = 3.2;
        r.peakDisplacement.push_back(bump(m));
        for (double tau = 0.0; tau < segment - 1e-9; tau += dt) {
            double s = 0.0;
            if (tau < 0.5) s = 0.0;
            else if (tau < 1.7) s = minimumJerk((tau - 0.5) / 1.2);
            else if (tau < 2.0) s = 1.0;
            else s = 1.0 - minimumJerk((tau - 2.0) / 1.2);
            ArmTrackPoint p;
            p.tS = t + tau;
            p.p_hand_r << r.center.x() + r.radius * s * std::cos(dir), r.center.y() + r.radius * s * std::sin(dir), 0.1;
            p.p_s_r = Eigen::Vector3d(0.2, 0.05, 0.42) + Eigen::Vector3d(0.0, bump(m) * s, 0.0);
            p.qRad << 0.3 * s * std::cos(dir), 0.2 + 0.5 * s, 0.1 * std::sin(dir) * s, -0.2 - 0.6 * s, 0.05 * m;
            r.qMin = r.qMin.cwiseMin(p.qRad);
            r.qMax = r.qMax.cwiseMax(p.qRad);
            r.track.push_back(p);
        }
        t += segment;
    }
    return r;
}

double noBump(std::size_t) { return 0.0; }
double mixedBump(std::size_t m) {
    if (m == 3) return 0.14;  // far over 10 cm: alert
    if (m == 7) return 0.08;  // over 5 cm for long: caution
    if (m == 11) return 0.03; // under every threshold
    return 0.0;
}

}  // namespace

TEST(MovementSegmentation, finds_the_24_roulette_movements_and_their_directions) {
    const Roulette r = makeRoulette(noBump);
    RouletteLayout layout;
    layout.center_r = r.center;
    layout.radiusM = r.radius;
    const auto movements = segmentMovements(r.track, layout);
    ASSERT_EQ(movements.size(), 24U);
    for (std::size_t m = 0; m < movements.size(); ++m) {
        EXPECT_NEAR(movements[m].peakDistanceM, r.radius, 1e-6);
        const double expected = 2.0 * kPi * static_cast<double>(m % 8) / 8.0;
        EXPECT_NEAR(std::remainder(movements[m].directionRad - expected, 2 * kPi), 0.0, 1e-6);
        EXPECT_NEAR(movements[m].startS, 3.2 * static_cast<double>(m) + 0.5 + 0.30, 0.32);  // leaves after the pause
        EXPECT_LT(movements[m].startS, movements[m].peakS);
        EXPECT_LT(movements[m].peakS, movements[m].endS);
    }
}

TEST(MovementSegmentation, estimates_centre_and_radius_when_meta_json_has_no_exercise) {
    const Roulette r = makeRoulette(noBump);
    EXPECT_EQ(segmentMovements(r.track, RouletteLayout()).size(), 24U);
}

TEST(ExerciseAnalysis, rom_is_the_joint_extremes_over_valid_samples) {
    Roulette r = makeRoulette(noBump);
    // An invalid sample with absurd values must not count.
    r.track[100].valid = false;
    r.track[100].qRad.setConstant(3.0);
    RouletteLayout layout;
    layout.center_r = r.center;
    layout.radiusM = r.radius;
    const ExerciseResult res = analyseExercise(r.track, Eigen::Vector3d(0.2, 0.05, 0.42), layout);
    for (int i = 0; i < kArmDof; ++i) {
        EXPECT_NEAR(res.joints[static_cast<std::size_t>(i)].minRad, r.qMin[i], 1e-12) << i;
        EXPECT_NEAR(res.joints[static_cast<std::size_t>(i)].maxRad, r.qMax[i], 1e-12) << i;
    }
    EXPECT_EQ(res.movements.size(), 24U);
    EXPECT_EQ(res.validSamples + 1, res.totalSamples);
    EXPECT_NEAR(res.maxShoulderDisplacementM, 0.0, 1e-12);
    EXPECT_TRUE(res.compensationEvents.empty());
}

TEST(ExerciseAnalysis, compensation_events_follow_the_10cm_20percent_rule_with_a_caution_tier) {
    const Roulette r = makeRoulette(mixedBump);
    RouletteLayout layout;
    layout.center_r = r.center;
    layout.radiusM = r.radius;
    const ExerciseResult res = analyseExercise(r.track, Eigen::Vector3d(0.2, 0.05, 0.42), layout);
    ASSERT_EQ(res.compensationEvents.size(), 2U);
    EXPECT_EQ(res.compensationEvents[0].movement, 3U);
    EXPECT_EQ(res.compensationEvents[0].level, CompensationLevel::Alert);
    EXPECT_NEAR(res.compensationEvents[0].peakDisplacementM, 0.14, 1e-9);
    EXPECT_GT(res.compensationEvents[0].fractionAbove, 0.2);
    EXPECT_LT(res.compensationEvents[0].startS, res.compensationEvents[0].endS);
    EXPECT_EQ(res.compensationEvents[1].movement, 7U);
    EXPECT_EQ(res.compensationEvents[1].level, CompensationLevel::Caution);
    EXPECT_NEAR(res.maxShoulderDisplacementM, 0.14, 1e-9);
    EXPECT_NEAR(res.movements[11].maxShoulderDisplacementM, 0.03, 1e-9);
}

TEST(ExerciseAnalysis, only_samples_after_the_exercise_start_count) {
    const Roulette r = makeRoulette(noBump);
    RouletteLayout layout;
    layout.center_r = r.center;
    layout.radiusM = r.radius;
    layout.startS = 3.2 * 12;  // second half only
    EXPECT_EQ(analyseExercise(r.track, Eigen::Vector3d(0.2, 0.05, 0.42), layout).movements.size(), 12U);
}

TEST(RangeOfMotion, a_single_bad_sample_cannot_move_it_but_a_held_extreme_does) {
    Roulette r = makeRoulette(noBump);
    RouletteLayout layout;
    layout.center_r = r.center;
    layout.radiusM = r.radius;
    const ExerciseResult clean = analyseExercise(r.track, Eigen::Vector3d(0.2, 0.05, 0.42), layout);
    // One spike of +0.8 rad in q1 (a start transient, a glitch) in the middle
    // of a hold, and one at the very first sample: ROM unchanged.
    std::vector<ArmTrackPoint> spiked = r.track;
    spiked[400].qRad[0] += 0.8;
    spiked[0].qRad[4] -= 0.8;
    const ExerciseResult withSpike = analyseExercise(spiked, Eigen::Vector3d(0.2, 0.05, 0.42), layout);
    for (std::size_t i = 0; i < kArmDof; ++i) {
        EXPECT_NEAR(withSpike.joints[i].rangeRad(), clean.joints[i].rangeRad(), 1e-3) << "q" << i + 1;
    }
    // The same excursion held for five samples (50 ms) is a real extreme.
    std::vector<ArmTrackPoint> held = r.track;
    for (std::size_t k = 400; k < 405; ++k) held[k].qRad[0] = r.qMax[0] + 0.3;
    const ExerciseResult withHeld = analyseExercise(held, Eigen::Vector3d(0.2, 0.05, 0.42), layout);
    EXPECT_NEAR(withHeld.joints[0].maxRad, r.qMax[0] + 0.3, 1e-12);
}

// The 20 %-of-the-movement rule (clinical-reference.md, Passon et al. 2020):
// a shoulder excursion above 10 cm is an alert only when it lasts more than
// 20 % of the movement. A plateau of 12 cm over 18 % of one movement's
// duration must not raise anything (nor a caution: above 5 cm also only 18 %),
// one over 22 % must raise an alert — both measured in time over the
// movement's own samples as segmented from the hand's path.
TEST(ExerciseAnalysis, an_excursion_over_10cm_for_18_percent_is_no_alert_and_for_22_percent_is_one) {
    const Roulette base = makeRoulette(noBump);
    RouletteLayout layout;
    layout.center_r = base.center;
    layout.radiusM = base.radius;
    const Eigen::Vector3d p_ref(0.2, 0.05, 0.42);
    const auto movements = segmentMovements(base.track, layout);
    ASSERT_EQ(movements.size(), 24U);
    for (const double fraction : {0.18, 0.22}) {
        SCOPED_TRACE("plateau over " + std::to_string(fraction) + " of movement 5");
        std::vector<ArmTrackPoint> track = base.track;
        const Movement& mv = movements[5];
        // The movement's duration as the analysis weighs it: each sample stands
        // for the time to the next one inside the movement.
        const double duration = track[mv.lastIndex].tS - track[mv.firstIndex].tS;
        const std::size_t first = mv.firstIndex + 10;
        std::size_t last = first;
        while (track[last + 1].tS - track[first].tS < fraction * duration) ++last;
        // Samples first..last stand for [t_first, t_last+1): fraction of the duration.
        for (std::size_t k = first; k <= last; ++k) track[k].p_s_r = p_ref + Eigen::Vector3d(0.0, 0.12, 0.0);
        const double expected = (track[last + 1].tS - track[first].tS) / duration;
        ASSERT_NEAR(expected, fraction, 0.01);
        const ExerciseResult res = analyseExercise(track, p_ref, layout);
        ASSERT_EQ(res.movements.size(), 24U);
        EXPECT_NEAR(res.movements[5].maxShoulderDisplacementM, 0.12, 1e-12);
        if (fraction < 0.2) {
            EXPECT_TRUE(res.compensationEvents.empty())
                << "expected no event for 12 cm over " << expected * 100 << " % of the movement, got "
                << res.compensationEvents.size() << " (first: movement " << res.compensationEvents[0].movement
                << ", fraction " << res.compensationEvents[0].fractionAbove << ")";
        } else {
            ASSERT_EQ(res.compensationEvents.size(), 1U);
            const CompensationEvent& e = res.compensationEvents[0];
            EXPECT_EQ(e.movement, 5U);
            EXPECT_EQ(e.level, CompensationLevel::Alert);
            EXPECT_NEAR(e.fractionAbove, expected, 1e-9);
            EXPECT_DOUBLE_EQ(e.startS, track[first].tS);
            EXPECT_DOUBLE_EQ(e.endS, track[last].tS);
            EXPECT_NEAR(e.peakDisplacementM, 0.12, 1e-12);
        }
    }
}
