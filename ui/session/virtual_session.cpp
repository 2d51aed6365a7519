// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/session/virtual_session.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace armrehab::ui {
namespace {

/// Appends the samples of `from` with t ≥ tFromS, moved by `shiftS`.
template <typename Sample>
void appendShifted(std::vector<Sample>& to, const std::vector<Sample>& from, double tFromS, double shiftS) {
    for (const Sample& s : from) {
        if (s.t < tFromS) continue;
        Sample moved = s;
        moved.t += shiftS;
        to.push_back(moved);
    }
}

double lastTime(const core::SessionData& s) {
    double t = 0.0;
    if (!s.robot.empty()) t = std::max(t, s.robot.back().t);
    if (!s.armAcc.empty()) t = std::max(t, s.armAcc.back().t);
    if (!s.shoulderMarg.empty()) t = std::max(t, s.shoulderMarg.back().t);
    return t;
}

}  // namespace

VirtualSession simulateVirtualSession(const core::sim::Scenario& base, const std::vector<VirtualTrialSpec>& trials,
                                      double restS) {
    if (trials.empty()) throw std::invalid_argument("virtual session: expected at least one trial, got none");
    if (!(restS > 0.0)) throw std::invalid_argument("virtual session: expected a rest between trials > 0 s");
    VirtualSession out;
    for (std::size_t k = 0; k < trials.size(); ++k) {
        core::sim::Scenario scenario = base;
        scenario.exercise.targetOrder = trials[k].targetOrder;
        scenario.trunk.translationPeakM = trials[k].trunkTranslationPeakM;
        scenario.trunk.leanPeakRad = trials[k].trunkLeanPeakRad;
        const core::sim::SimulationOutput sim = core::sim::simulate(scenario);
        // The exercise starts at the end of the reference pose (simulator's timeline).
        const double exerciseStartS = sim.session.meta.exercise ? sim.session.meta.exercise->startS
                                                                : sim.session.meta.referencePose.tEndS;
        double shiftS = 0.0;
        if (k == 0) {
            out.session = sim.session;
        } else {
            // The rest is the last `restS` of this simulation's reference pose:
            // the patient holds the reference posture, still, with the hand at
            // the centre — where every trial of the simulator ends — so the
            // streams go on without a seam, as real units stream between
            // trials. (A gap here would make the shoulder filter re-converge
            // through the first movement of the trial, whose ROM would then
            // be missing.) A rest longer than the reference pose starts with a
            // gap for the difference.
            const double last = lastTime(out.session);
            shiftS = last + restS - exerciseStartS;
            const double restFromS = std::max(exerciseStartS - restS, sim.session.meta.referencePose.tStartS);
            // Strictly after the previous trial's last sample on the session clock.
            const double fromS = std::nextafter(std::max(restFromS, last - shiftS), std::numeric_limits<double>::infinity());
            appendShifted(out.session.robot, sim.session.robot, fromS, shiftS);
            appendShifted(out.session.armAcc, sim.session.armAcc, fromS, shiftS);
            appendShifted(out.session.shoulderMarg, sim.session.shoulderMarg, fromS, shiftS);
        }
        VirtualTrial trial;
        trial.interval.tStartS = exerciseStartS + shiftS;
        trial.interval.tEndS = lastTime(sim.session) + shiftS;
        for (const core::sim::TruthSample& t : sim.truth) {
            if (t.t < exerciseStartS) continue;
            core::sim::TruthSample moved = t;
            moved.t += shiftS;
            trial.truth.push_back(moved);
        }
        for (core::sim::MovementTruth m : sim.movements) {
            m.tStartS += shiftS;
            m.tAtTargetS += shiftS;
            m.tLeaveTargetS += shiftS;
            m.tAtCenterS += shiftS;
            m.tEndS += shiftS;
            trial.movements.push_back(m);
        }
        out.trials.push_back(std::move(trial));
    }
    return out;
}

core::JointVector truthRangeOfMotion(const VirtualTrial& trial) {
    core::JointVector lo = core::JointVector::Constant(std::numeric_limits<double>::infinity());
    core::JointVector hi = -lo;
    for (const core::sim::TruthSample& t : trial.truth) {
        lo = lo.cwiseMin(t.qRad);
        hi = hi.cwiseMax(t.qRad);
    }
    if (trial.truth.empty()) return core::JointVector::Zero();
    return hi - lo;
}

}  // namespace armrehab::ui
