// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Results of a reconstructed exercise: the roulette movements, range of motion
// per joint (per trial and per movement), shoulder displacement from its
// reference position and trunk-compensation events
// (docs/analysis.md; thresholds from ../shared/docs/clinical-reference.md).
//
// A movement is one excursion of the hand from the centre of the roulette to
// the perimeter and back (paper, section 3.1). Units: seconds, radians, metres.

#include "core/kinematics/arm_model.h"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace armrehab::core {

/// One reconstructed instant, as the analysis sees it.
struct ArmTrackPoint {
    double tS = 0.0;
    JointVector qRad = JointVector::Zero();
    Eigen::Vector3d p_s_r = Eigen::Vector3d::Zero();     ///< shoulder, robot frame, m
    Eigen::Vector3d p_hand_r = Eigen::Vector3d::Zero();  ///< handle (end effector), robot frame, m
    bool valid = true;  ///< false where the reconstruction was flagged (sensor missing too long)
};

/// The roulette as meta.json describes it (all optional there).
struct RouletteLayout {
    std::optional<Eigen::Vector2d> center_r;  ///< centre in the robot's x–y plane, m
    std::optional<double> radiusM;            ///< circle radius, m
    std::optional<double> startS;             ///< exercise start on the session clock, s
};

struct SegmentationParams {
    /// The hand has left the centre when it is farther than this fraction of the radius.
    double leaveFraction = 0.5;
    /// ... and is back when nearer than this fraction (hysteresis), < leaveFraction.
    double returnFraction = 0.25;
    /// Excursions shorter than this are noise, s.
    double minDurationS = 0.3;
};

struct Movement {
    double startS = 0.0;        ///< last time the hand was near the centre before leaving
    double endS = 0.0;          ///< first time it was back near the centre
    double peakS = 0.0;         ///< time of the farthest point
    double peakDistanceM = 0.0; ///< distance of that point from the centre
    double directionRad = 0.0;  ///< direction of the farthest point, atan2(y, x) about the centre
    std::size_t firstIndex = 0; ///< index range into the track [firstIndex, lastIndex]
    std::size_t lastIndex = 0;
};

/// Finds the movements. Without a layout, the centre is the hand's median
/// position and the radius the 90th percentile of its distance from it.
std::vector<Movement> segmentMovements(std::span<const ArmTrackPoint> track, const RouletteLayout& layout,
                                       const SegmentationParams& params = {});

/// ROM (range of motion) of a joint, over the exercise or one movement: the
/// maximum minus the minimum of the joint angle over the valid samples, after
/// a centred running median of kRomMedianSamples valid samples (50 ms at
/// 100 Hz; shifted inwards at the ends). An extreme therefore
/// counts only when held for at least (kRomMedianSamples + 1) / 2 consecutive
/// samples: a single bad sample cannot move the ROM. Samples flagged by the
/// reconstruction (sensor missing, MARG re-converging) are left out.
inline constexpr std::size_t kRomMedianSamples = 5;

/// The joint values ROM is taken from, one per track point (NaN for invalid
/// points): the running median above. Any other ROM (e.g. per movement from
/// events) should take min/max of these, so that every ROM has one definition.
std::vector<JointVector> romJointValues(std::span<const ArmTrackPoint> track);

struct JointRange {
    double minRad = 0.0;
    double maxRad = 0.0;
    double rangeRad() const { return maxRad - minRad; }
};

struct CompensationParams {
    double alertDisplacementM = 0.10;   ///< Passon et al. 2020: > 10 cm ...
    double alertFraction = 0.20;        ///< ... for > 20 % of a movement
    double cautionDisplacementM = 0.05; ///< therapist-set lower tier (not evidence-based for stroke)
    double cautionFraction = 0.20;
};

enum class CompensationLevel { Caution, Alert };

struct CompensationEvent {
    std::size_t movement = 0;           ///< 0-based movement index
    double startS = 0.0;                ///< first sample above the level's threshold in the movement
    double endS = 0.0;                  ///< last sample above it
    double peakDisplacementM = 0.0;     ///< largest shoulder displacement in the movement
    double fractionAbove = 0.0;         ///< share of the movement's duration above the threshold
    CompensationLevel level = CompensationLevel::Caution;
};

struct MovementResult {
    Movement movement;
    std::array<JointRange, kArmDof> joints{};
    double maxShoulderDisplacementM = 0.0;
};

struct ExerciseResult {
    std::array<JointRange, kArmDof> joints{};  ///< over the whole exercise (valid samples)
    std::vector<MovementResult> movements;
    double maxShoulderDisplacementM = 0.0;
    std::vector<CompensationEvent> compensationEvents;
    std::size_t validSamples = 0;
    std::size_t totalSamples = 0;
};

/// Analyses the exercise part of a track (samples at or after layout.startS).
/// `p_s_ref_r` is the shoulder's reference position (calibration).
ExerciseResult analyseExercise(std::span<const ArmTrackPoint> track, const Eigen::Vector3d& p_s_ref_r,
                               const RouletteLayout& layout, const SegmentationParams& segmentation = {},
                               const CompensationParams& compensation = {});

/// The same analysis over given movements (e.g. from the game's events,
/// event_segmentation.h), indices into `track`: the exercise-wide ranges and
/// displacement over the valid samples at or after layout.startS, each
/// movement's over its index range (the part before layout.startS left out),
/// ROM from romJointValues() everywhere, one compensation event per movement
/// at most (alert before caution). analyseExercise is this over
/// segmentMovements().
ExerciseResult analyseMovements(std::span<const ArmTrackPoint> track, const Eigen::Vector3d& p_s_ref_r,
                                const RouletteLayout& layout, std::span<const Movement> movements,
                                const CompensationParams& compensation = {});

}  // namespace armrehab::core
