// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/analysis/movement_analysis.h"

#include "core/analysis/range_arithmetic.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace armrehab::core {
namespace {

using analysis_detail::emptyRanges;
using analysis_detail::finalize;
using analysis_detail::include;
using analysis_detail::median;
using analysis_detail::percentile;

/// Joint angles after a centred running median over kRomMedianSamples valid
/// samples (fewer at the ends, never fewer than what is there): the values
/// ROM is taken from, so that one bad sample cannot move it.
std::vector<JointVector> robustJoints(std::span<const ArmTrackPoint> track) {
    std::vector<std::size_t> valid;
    for (std::size_t i = 0; i < track.size(); ++i) {
        if (track[i].valid) valid.push_back(i);
    }
    std::vector<JointVector> out(track.size(), JointVector::Constant(std::numeric_limits<double>::quiet_NaN()));
    constexpr std::size_t half = kRomMedianSamples / 2;
    static_assert(kRomMedianSamples % 2 == 1, "a median of an odd count");
    std::array<double, kRomMedianSamples> w{};
    for (std::size_t j = 0; j < valid.size(); ++j) {
        // At the ends the window is shifted inwards (still kRomMedianSamples long).
        const std::size_t size = std::min(kRomMedianSamples, valid.size());
        const std::size_t start = std::min(j > half ? j - half : 0, valid.size() - size);
        for (int d = 0; d < kArmDof; ++d) {
            std::size_t n = 0;
            for (std::size_t k = start; k < start + size; ++k) w[n++] = track[valid[k]].qRad[d];
            std::nth_element(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(n / 2), w.begin() + static_cast<std::ptrdiff_t>(n));
            out[valid[j]][d] = w[n / 2];
        }
    }
    return out;
}

}  // namespace

std::vector<JointVector> romJointValues(std::span<const ArmTrackPoint> track) { return robustJoints(track); }

std::vector<Movement> segmentMovements(std::span<const ArmTrackPoint> track, const RouletteLayout& layout,
                                       const SegmentationParams& params) {
    std::vector<Movement> movements;
    if (track.size() < 3) return movements;
    Eigen::Vector2d center;
    if (layout.center_r) {
        center = *layout.center_r;
    } else {
        std::vector<double> xs, ys;
        for (const auto& p : track) {
            xs.push_back(p.p_hand_r.x());
            ys.push_back(p.p_hand_r.y());
        }
        center = {median(xs), median(ys)};
    }
    std::vector<double> dist(track.size());
    for (std::size_t i = 0; i < track.size(); ++i) dist[i] = (track[i].p_hand_r.head<2>() - center).norm();
    const double radius = layout.radiusM ? *layout.radiusM : percentile(dist, 0.9);
    if (!(radius > 1e-3)) return movements;
    const double leave = params.leaveFraction * radius;
    const double back = params.returnFraction * radius;

    std::size_t lastNear = 0;  // last index with dist < back
    bool out = false;
    Movement current;
    for (std::size_t i = 0; i < track.size(); ++i) {
        if (!out) {
            if (dist[i] < back) lastNear = i;
            if (dist[i] > leave) {
                out = true;
                current = Movement();
                current.firstIndex = lastNear;
                current.startS = track[lastNear].tS;
                current.peakDistanceM = dist[i];
                current.peakS = track[i].tS;
            }
        } else {
            if (dist[i] > current.peakDistanceM) {
                current.peakDistanceM = dist[i];
                current.peakS = track[i].tS;
                const Eigen::Vector2d d = track[i].p_hand_r.head<2>() - center;
                current.directionRad = std::atan2(d.y(), d.x());
            }
            if (dist[i] < back) {
                out = false;
                lastNear = i;
                current.lastIndex = i;
                current.endS = track[i].tS;
                if (current.endS - current.startS >= params.minDurationS) movements.push_back(current);
            }
        }
    }
    return movements;
}

namespace {

/// The analysis of `track` (the exercise part, already trimmed) over
/// `movements` (indices into `track`): exercise-wide and per-movement ROM from
/// the robust joint values (romJointValues), shoulder displacement, one
/// compensation event per movement at most (alert before caution).
ExerciseResult analyseTrimmed(std::span<const ArmTrackPoint> track, const Eigen::Vector3d& p_s_ref_r,
                              std::span<const Movement> movements, const CompensationParams& compensation) {
    ExerciseResult result;
    result.joints = emptyRanges();
    result.totalSamples = track.size();
    const std::vector<JointVector> robust = robustJoints(track);
    for (std::size_t i = 0; i < track.size(); ++i) {
        const ArmTrackPoint& p = track[i];
        if (!p.valid) continue;
        ++result.validSamples;
        include(result.joints, robust[i]);
        result.maxShoulderDisplacementM = std::max(result.maxShoulderDisplacementM, (p.p_s_r - p_s_ref_r).norm());
    }
    finalize(result.joints);
    for (std::size_t m = 0; m < movements.size(); ++m) {
        const Movement& mv = movements[m];
        MovementResult mr;
        mr.movement = mv;
        mr.joints = emptyRanges();
        // Durations above each threshold, by the time each sample represents.
        double total = 0.0, aboveAlert = 0.0, aboveCaution = 0.0;
        double alertStart = 0.0, alertEnd = 0.0, cautionStart = 0.0, cautionEnd = 0.0;
        bool anyAlert = false, anyCaution = false;
        for (std::size_t i = mv.firstIndex; i <= mv.lastIndex && i < track.size(); ++i) {
            const ArmTrackPoint& p = track[i];
            const double dt = (i + 1 <= mv.lastIndex && i + 1 < track.size()) ? track[i + 1].tS - p.tS : 0.0;
            if (!p.valid) continue;
            include(mr.joints, robust[i]);
            const double disp = (p.p_s_r - p_s_ref_r).norm();
            mr.maxShoulderDisplacementM = std::max(mr.maxShoulderDisplacementM, disp);
            total += dt;
            if (disp > compensation.alertDisplacementM) {
                aboveAlert += dt;
                if (!anyAlert) alertStart = p.tS;
                alertEnd = p.tS;
                anyAlert = true;
            }
            if (disp > compensation.cautionDisplacementM) {
                aboveCaution += dt;
                if (!anyCaution) cautionStart = p.tS;
                cautionEnd = p.tS;
                anyCaution = true;
            }
        }
        finalize(mr.joints);
        if (total > 0.0) {
            if (anyAlert && aboveAlert / total > compensation.alertFraction) {
                result.compensationEvents.push_back(
                    {m, alertStart, alertEnd, mr.maxShoulderDisplacementM, aboveAlert / total, CompensationLevel::Alert});
            } else if (anyCaution && aboveCaution / total > compensation.cautionFraction) {
                result.compensationEvents.push_back({m, cautionStart, cautionEnd, mr.maxShoulderDisplacementM,
                                                     aboveCaution / total, CompensationLevel::Caution});
            }
        }
        result.movements.push_back(mr);
    }
    return result;
}


/// Index of the first sample at or after layout.startS (0 without it).
std::size_t exerciseStart(std::span<const ArmTrackPoint> track, const RouletteLayout& layout) {
    std::size_t first = 0;
    if (layout.startS) {
        while (first < track.size() && track[first].tS < *layout.startS) ++first;
    }
    return first;
}

}  // namespace

ExerciseResult analyseExercise(std::span<const ArmTrackPoint> fullTrack, const Eigen::Vector3d& p_s_ref_r,
                               const RouletteLayout& layout, const SegmentationParams& segmentation,
                               const CompensationParams& compensation) {
    const std::span<const ArmTrackPoint> track = fullTrack.subspan(exerciseStart(fullTrack, layout));
    const std::vector<Movement> movements = segmentMovements(track, layout, segmentation);
    return analyseTrimmed(track, p_s_ref_r, movements, compensation);
}

ExerciseResult analyseMovements(std::span<const ArmTrackPoint> fullTrack, const Eigen::Vector3d& p_s_ref_r,
                                const RouletteLayout& layout, std::span<const Movement> movements,
                                const CompensationParams& compensation) {
    // The movements index the whole track; the analysis runs on its exercise
    // part, so their indices move with it (a part before layout.startS is left out).
    const std::size_t first = exerciseStart(fullTrack, layout);
    const std::span<const ArmTrackPoint> track = fullTrack.subspan(first);
    std::vector<Movement> trimmed;
    for (const Movement& m : movements) {
        if (m.lastIndex < first || track.empty()) continue;
        Movement t = m;
        t.firstIndex = std::max(m.firstIndex, first) - first;
        t.lastIndex = m.lastIndex - first;
        trimmed.push_back(t);
    }
    ExerciseResult result = analyseTrimmed(track, p_s_ref_r, trimmed, compensation);
    for (MovementResult& mr : result.movements) {  // report the caller's indices
        mr.movement.firstIndex += first;
        mr.movement.lastIndex += first;
    }
    return result;
}

}  // namespace armrehab::core
