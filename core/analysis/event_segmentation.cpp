// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/event_segmentation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace armrehab::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

}  // namespace

std::vector<EventMovement> movementsFromEvents(std::span<const SessionEvent> events,
                                               const EventSegmentationParams& params,
                                               EventSegmentationDiagnostics* diagnostics) {
    EventSegmentationDiagnostics diag;
    std::vector<EventMovement> out;
    std::optional<EventMovement> open;
    bool paused = false;   // a trial_pause in the open movement awaits its resume
    double pausedAtS = 0.0;  // its time

    const auto abandon = [&] {
        if (open) ++diag.abandoned;
        open.reset();
        paused = false;
    };

    for (const SessionEvent& e : events) {
        if (open && e.trial != open->trial) abandon();
        switch (e.kind) {
        case SessionEventKind::TargetShown:
            abandon();
            open = EventMovement{e.trial, e.target, e.tS, kNaN, kNaN, kNaN, 0.0};
            break;
        case SessionEventKind::TargetReached:
            if (open && (e.target == -1 || e.target == open->target) && std::isnan(open->reachedS)) open->reachedS = e.tS;
            break;
        case SessionEventKind::TargetPicked:
            if (open && (e.target == -1 || e.target == open->target) && std::isnan(open->pickedS)) open->pickedS = e.tS;
            break;
        case SessionEventKind::TargetDelivered:
            if (!open || (e.target != -1 && e.target != open->target)) {
                ++diag.unmatchedDeliveries;
                break;
            }
            if (paused) {  // delivered while paused: count the pause up to the delivery
                open->pausedS += e.tS - pausedAtS;
                paused = false;
            }
            open->deliveredS = e.tS;
            if (open->pausedS > 0.0 && !params.keepPausedMovements) {
                ++diag.pausedDropped;
            } else {
                out.push_back(*open);
            }
            open.reset();
            break;
        case SessionEventKind::TrialPause:
            if (open && !paused) {
                paused = true;
                pausedAtS = e.tS;
            }
            break;
        case SessionEventKind::TrialResume:
            if (open && paused) {
                open->pausedS += e.tS - pausedAtS;
                paused = false;
            }
            break;
        case SessionEventKind::TrialStart:
        case SessionEventKind::TrialEnd:
        case SessionEventKind::TrialAbort:
        case SessionEventKind::CalibrationStart:
            abandon();
            break;
        case SessionEventKind::CalibrationEnd:
            break;
        }
    }
    abandon();  // a movement still open at the end of the file never ended
    if (diagnostics) {
        diagnostics->abandoned += diag.abandoned;
        diagnostics->unmatchedDeliveries += diag.unmatchedDeliveries;
        diagnostics->pausedDropped += diag.pausedDropped;
    }
    return out;
}

std::vector<Movement> segmentMovementsFromEvents(std::span<const ArmTrackPoint> track,
                                                 std::span<const SessionEvent> events, const RouletteLayout& layout,
                                                 const EventSegmentationParams& params,
                                                 EventSegmentationDiagnostics* diagnostics) {
    const std::vector<EventMovement> evMovements = movementsFromEvents(events, params, diagnostics);
    std::vector<Movement> out;
    if (evMovements.empty()) return out;

    Eigen::Vector2d center = Eigen::Vector2d::Zero();
    if (layout.center_r) {
        center = *layout.center_r;
    } else if (!track.empty()) {
        std::vector<double> xs, ys;
        xs.reserve(track.size());
        ys.reserve(track.size());
        for (const auto& p : track) {
            xs.push_back(p.p_hand_r.x());
            ys.push_back(p.p_hand_r.y());
        }
        center = {median(xs), median(ys)};
    }

    const auto byTime = [](const ArmTrackPoint& p, double t) { return p.tS < t; };
    for (const EventMovement& em : evMovements) {
        const auto firstIt = std::lower_bound(track.begin(), track.end(), em.shownS, byTime);
        // One past the last sample with tS <= deliveredS.
        const auto endIt = std::upper_bound(track.begin(), track.end(), em.deliveredS,
                                            [](double t, const ArmTrackPoint& p) { return t < p.tS; });
        if (endIt - firstIt < 2) {
            if (diagnostics) ++diagnostics->tooFewSamples;
            continue;
        }
        Movement m;
        m.startS = em.shownS;
        m.endS = em.deliveredS;
        m.firstIndex = static_cast<std::size_t>(firstIt - track.begin());
        m.lastIndex = static_cast<std::size_t>(endIt - track.begin()) - 1;
        m.peakDistanceM = -1.0;
        for (std::size_t i = m.firstIndex; i <= m.lastIndex; ++i) {
            const Eigen::Vector2d d = track[i].p_hand_r.head<2>() - center;
            const double dist = d.norm();
            if (dist > m.peakDistanceM) {
                m.peakDistanceM = dist;
                m.peakS = track[i].tS;
                m.directionRad = std::atan2(d.y(), d.x());
            }
        }
        out.push_back(m);
    }
    return out;
}

ExerciseResult analyseExerciseWithEvents(std::span<const ArmTrackPoint> track, const Eigen::Vector3d& p_s_ref_r,
                                         const RouletteLayout& layout, std::span<const SessionEvent> events,
                                         const SegmentationParams& segmentation,
                                         const CompensationParams& compensation,
                                         const EventSegmentationParams& eventParams,
                                         EventSegmentationDiagnostics* diagnostics) {
    const std::vector<Movement> movements =
        segmentMovementsFromEvents(track, events, layout, eventParams, diagnostics);
    if (movements.empty()) return analyseExercise(track, p_s_ref_r, layout, segmentation, compensation);
    return analyseMovements(track, p_s_ref_r, layout, movements, compensation);
}

}  // namespace armrehab::core
