// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The virtual patient for a whole session of several roulette trials: one
// calibration (dock, carry, reference pose), then each trial with its own
// target order (the one the game chose) and its own trunk behaviour (e.g. a
// trial without restraint in which the patient compensates).
//
// The simulator writes one session per scenario. A session of N trials is
// built from N simulations of the same patient (same seed, body, sensors and
// timeline, so their calibration phases are identical): all of the first, and
// from each further one only its exercise, moved on the session clock to
// start `restS` after the previous trial ended. The streams go on through the
// rest, as real units do between trials: the rest is the end of that
// simulation's reference pose (the patient holds the reference posture, still,
// hand at the centre, where every simulated trial ends). Each trial
// keeps its own ground truth, on the session clock. No Qt: plain C++ on core.

#include "core/session/session_data.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include <vector>

namespace armrehab::ui {

/// One trial of the virtual patient.
struct VirtualTrialSpec {
    std::vector<int> targetOrder;        ///< the game's order; empty: targets in turn
    double trunkTranslationPeakM = 0.0;  ///< trunk compensation towards the target, m
    double trunkLeanPeakRad = 0.0;       ///< lean towards the target, rad
};

/// One trial as simulated, on the session clock.
struct VirtualTrial {
    core::TimeInterval interval;                     ///< first to last sample of the trial, s
    std::vector<core::sim::TruthSample> truth;       ///< one per robot sample of the trial
    std::vector<core::sim::MovementTruth> movements; ///< times on the session clock
};

struct VirtualSession {
    core::SessionData session;         ///< meta of the first simulation, all streams
    std::vector<VirtualTrial> trials;  ///< in order
};

/// Simulates `base` once per trial (each with its spec's order and trunk) and
/// joins them as described above. `base.exercise.movements` is the number of
/// movements of each trial; `restS` > 0 is the pause between trials.
/// @throws std::invalid_argument for no trial, restS ≤ 0 or a target index out
///         of range (from the simulator).
VirtualSession simulateVirtualSession(const core::sim::Scenario& base,
                                      const std::vector<VirtualTrialSpec>& trials, double restS = 3.0);

/// Range of motion per joint (max − min of the truth, rad) over a trial.
core::JointVector truthRangeOfMotion(const VirtualTrial& trial);

}  // namespace armrehab::ui
