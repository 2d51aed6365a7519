// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/session/trial_analysis.h"

#include "core/analysis/event_segmentation.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/session/session_events.h"
#include "core/session/session_io.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace armrehab::ui {

int targetIndexForDirection(double directionRad, int targets) {
    if (targets <= 0) return -1;
    const double step = 2.0 * M_PI / targets;
    const long k = std::lround(directionRad / step);
    return static_cast<int>(((k % targets) + targets) % targets);
}

db::TrialResults toTrialResults(const core::ExerciseResult& exercise, const core::ExerciseInfo* roulette) {
    const auto ranges = [](const std::array<core::JointRange, core::kArmDof>& joints) {
        std::vector<db::JointRange> out;
        for (int i = 0; i < core::kArmDof; ++i) {
            const core::JointRange& r = joints[static_cast<std::size_t>(i)];
            if (!std::isfinite(r.minRad) || !std::isfinite(r.maxRad)) continue;  // not observed
            out.push_back({db::kAllJoints[i], r.minRad, r.maxRad, r.rangeRad()});
        }
        return out;
    };
    db::TrialResults results;
    results.source = QStringLiteral("armrehab session runner");
    results.rom = ranges(exercise.joints);
    results.movementsDetected = static_cast<int>(exercise.movements.size());
    if (exercise.validSamples > 0) results.maxShoulderDisplacementM = exercise.maxShoulderDisplacementM;
    for (std::size_t m = 0; m < exercise.movements.size(); ++m) {
        const core::MovementResult& mr = exercise.movements[m];
        db::MovementResult row;
        row.index = static_cast<int>(m);
        row.tStartS = mr.movement.startS;
        row.tEndS = mr.movement.endS;
        if (roulette != nullptr && roulette->targets > 0) {
            row.targetIndex = targetIndexForDirection(mr.movement.directionRad, roulette->targets);
        }
        row.maxShoulderDisplacementM = mr.maxShoulderDisplacementM;
        row.rom = ranges(mr.joints);
        results.movements.push_back(std::move(row));
    }
    for (const core::CompensationEvent& e : exercise.compensationEvents) {
        db::CompensationEvent row;
        row.tStartS = e.startS;
        row.tEndS = e.endS;
        row.peakDisplacementM = e.peakDisplacementM;
        row.movementIndex = static_cast<int>(e.movement);
        results.compensationEvents.push_back(row);
    }
    return results;
}

TrialAnalysis analyseTrial(const TrialAnalysisRequest& request) {
    const std::string where = request.sessionDir.string();
    const core::SessionData session = core::readSession(request.sessionDir);
    core::ReconstructionResult reconstruction;
    try {
        reconstruction = core::reconstructSession(session);
    } catch (const std::exception& e) {
        throw std::runtime_error(where + ": cannot reconstruct the recording: " + e.what());
    }
    std::vector<core::ArmTrackPoint> track;
    for (const core::ArmTrackPoint& p : core::toTrack(reconstruction)) {
        if (request.trial.contains(p.tS)) track.push_back(p);
    }
    if (track.empty()) {
        throw std::runtime_error(where + ": no reconstructed sample between " + std::to_string(request.trial.tStartS) +
                                 " s and " + std::to_string(request.trial.tEndS) + " s (the trial)");
    }
    core::RouletteLayout layout = core::rouletteLayout(session.meta);
    layout.startS = request.trial.tStartS;
    TrialAnalysis out;
    out.robotSamples = track.size();
    std::vector<core::SessionEvent> events;
    if (const auto all = core::readSessionEvents(request.sessionDir)) {
        for (const core::SessionEvent& e : all->events) {
            if (e.trial == request.trialIndex) events.push_back(e);
        }
    }
    out.exercise = core::analyseExerciseWithEvents(track, reconstruction.calibration.p_s_ref_r, layout, events, {},
                                                   request.compensation);
    out.segmentedByEvents = std::any_of(events.begin(), events.end(), [](const core::SessionEvent& e) {
        return e.kind == core::SessionEventKind::TargetDelivered;
    });
    out.results = toTrialResults(out.exercise, session.meta.exercise ? &*session.meta.exercise : nullptr);
    return out;
}

}  // namespace armrehab::ui
