// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// End of a trial: the session's recording is reconstructed offline (the
// full-accuracy path, the same code as `armrehab-cli rom`) and the trial's
// part of it analysed — movements, range of motion per joint for the trial and
// per movement, shoulder displacement, trunk-compensation events — in the
// form the clinic database stores. No widgets; runs in a worker thread.

#include "core/analysis/movement_analysis.h"
#include "core/session/session_data.h"
#include "db/results.h"

#include <filesystem>
#include <string>

namespace armrehab::ui {

struct TrialAnalysisRequest {
    std::filesystem::path sessionDir;  ///< the recording (meta.json and the three streams)
    core::TimeInterval trial;          ///< the trial on the session clock, s
    int trialIndex = 1;                ///< 1-based, as in events.csv
    core::CompensationParams compensation;  ///< the patient's caution/alert levels
};

struct TrialAnalysis {
    core::ExerciseResult exercise;  ///< times on the session clock
    db::TrialResults results;       ///< what the database stores (source "armrehab session runner")
    std::size_t robotSamples = 0;   ///< robot samples of the trial in the recording
    bool segmentedByEvents = false; ///< movements from events.csv (else from the hand's path)
};

/// Reads the recording, reconstructs it and analyses the trial. Movements
/// come from the game's events (events.csv rows of this trial, target_shown →
/// target_delivered) when the folder has them, else from the hand's path.
/// @throws std::exception with a message naming the folder and the problem
///         (unreadable file, no calibration, no sample in the trial).
TrialAnalysis analyseTrial(const TrialAnalysisRequest& request);

/// core → database form. Target indices come from each movement's direction
/// and the roulette of `exercise` (target 0 at angle 0 of the circle,
/// counter-clockwise, as in the session format); none without an exercise.
db::TrialResults toTrialResults(const core::ExerciseResult& exercise, const core::ExerciseInfo* roulette);

/// The roulette target nearest to a direction (rad, atan2 about the centre).
int targetIndexForDirection(double directionRad, int targets);

}  // namespace armrehab::ui
