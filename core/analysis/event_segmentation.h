// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Movements from the exercise's events (events.csv,
// ../shared/spec/session-format.md): "a movement goes from the centre to the
// perimeter and back: from target_shown to the following target_delivered".
// When a session has events, these movements replace the path-based ones of
// movement_analysis.h (segmentMovements), so the ROM per movement and the
// compensation events follow what the game showed rather than a guess from
// the hand's distance to the centre. Units: seconds, radians, metres.
//
// Rules for event lists that are not a clean sequence (a recording paused,
// aborted, cut by a crash, or written by another tool):
// - a target_shown while a movement is open abandons the open one;
// - a target_delivered with no open movement, or naming a target other than
//   the open one's (a target of -1 matches any), is ignored (counted);
// - trial_start, trial_end, trial_abort, calibration_start or an event of
//   another trial abandon the open movement (an aborted trial keeps the
//   movements it completed before the abort);
// - trial_pause / trial_resume inside a movement keep it; the paused time is
//   reported (EventMovement::pausedS) and the movement can be dropped by
//   EventSegmentationParams::keepPausedMovements = false;
// - target_reached / target_picked are optional (their times are NaN when
//   absent); when repeated, the first one in the movement counts;
// - a movement whose span holds fewer than 2 track samples is dropped
//   (counted), it cannot have a range.

#include "core/analysis/movement_analysis.h"
#include "core/session/session_events.h"

#include <cstddef>
#include <span>
#include <vector>

namespace armrehab::core {

/// One movement as the events describe it.
struct EventMovement {
    int trial = 1;
    int target = -1;
    double shownS = 0.0;      ///< target_shown
    double reachedS = 0.0;    ///< first target_reached in the movement, NaN if none
    double pickedS = 0.0;     ///< first target_picked in the movement, NaN if none
    double deliveredS = 0.0;  ///< target_delivered
    double pausedS = 0.0;     ///< time between trial_pause and trial_resume inside the movement
};

/// What the event segmentation could not use.
struct EventSegmentationDiagnostics {
    std::size_t abandoned = 0;            ///< target_shown never followed by its delivery
    std::size_t unmatchedDeliveries = 0;  ///< target_delivered without its open movement
    std::size_t tooFewSamples = 0;        ///< movements dropped for lack of track samples
    std::size_t pausedDropped = 0;        ///< movements dropped because they held a pause
};

struct EventSegmentationParams {
    /// Keep movements interrupted by a pause (their span includes the pause).
    bool keepPausedMovements = true;
};

/// The complete movements of `events` (which must be in time order, as
/// events.csv guarantees), in time order.
std::vector<EventMovement> movementsFromEvents(std::span<const SessionEvent> events,
                                               const EventSegmentationParams& params = {},
                                               EventSegmentationDiagnostics* diagnostics = nullptr);

/// The same movements in movement_analysis.h's form, on `track` (time order):
/// firstIndex = first sample at or after target_shown, lastIndex = last
/// sample at or before target_delivered; startS/endS are the event times; the
/// peak is the sample farthest (in the x–y plane of r) from the roulette's
/// centre — layout.center_r, or without it the median hand position as in
/// segmentMovements — and directionRad its direction about the centre.
std::vector<Movement> segmentMovementsFromEvents(std::span<const ArmTrackPoint> track,
                                                 std::span<const SessionEvent> events,
                                                 const RouletteLayout& layout,
                                                 const EventSegmentationParams& params = {},
                                                 EventSegmentationDiagnostics* diagnostics = nullptr);

/// (analyseMovements, the analysis over given movements, is in movement_analysis.h.)

/// analyseExercise with the events' movements when `events` yields at least
/// one; otherwise exactly analyseExercise (path-based segmentation).
ExerciseResult analyseExerciseWithEvents(std::span<const ArmTrackPoint> track, const Eigen::Vector3d& p_s_ref_r,
                                         const RouletteLayout& layout, std::span<const SessionEvent> events,
                                         const SegmentationParams& segmentation = {},
                                         const CompensationParams& compensation = {},
                                         const EventSegmentationParams& eventParams = {},
                                         EventSegmentationDiagnostics* diagnostics = nullptr);

}  // namespace armrehab::core
