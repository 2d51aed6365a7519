// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// analyseExercise (movement_analysis.h) one sample at a time, for sessions of
// any length (issue 9, memory): the offline reconstruction gives its samples
// as they are produced, and the analysis keeps only what it still needs —
// the few samples the ROM's running median has not settled yet (at most
// kRomMedianSamples / 2 valid ones and the invalid ones between them), the
// open movement's running ranges and durations, and the results.
//
// The result is the same, to the bit, as analyseExercise over the whole
// track (same arithmetic in the same order; tests/core/analysis checks it).
// One case needs the whole track: a layout without a centre or a radius
// (meta.json without its `exercise` description), because then the centre is
// the hand's median position and the radius a percentile of its distance
// from it, which are known only at the end. Then the analyser keeps the
// hand's x and y in memory (16 B per sample, for the exact median) and the
// samples in an anonymous temporary file (std::tmpfile, 104 B per sample,
// removed when the analyser goes), and analyses them at finish(); if no
// temporary file can be made, the samples are kept in memory instead.
//
// With the exercise's events (events.csv, event_segmentation.h) the analyser
// is analyseExerciseWithEvents one sample at a time, to the bit: the events
// are small and known up front, so their movements (movementsFromEvents) are
// computed at construction and each sample is summed into the one or two
// movements whose [target_shown, target_delivered] holds it as it settles.
// The path-based segmentation runs alongside (a few numbers of state), for
// the case where no event movement holds two samples and
// analyseExerciseWithEvents falls back to it. The samples before
// layout.startS count there (the events' movements index the whole track,
// their peak is over their whole span), so in that mode they are passed
// through too, and without a centre in the layout their hand position joins
// the median (kept whole as above).
//
// Units: seconds, radians, metres.

#include "core/analysis/event_segmentation.h"
#include "core/analysis/movement_analysis.h"
#include "core/session/session_events.h"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <deque>
#include <optional>
#include <span>
#include <vector>

namespace armrehab::core {

class StreamingExerciseAnalyser {
public:
    /// `p_s_ref_r`: the shoulder's reference position (calibration), robot frame, m.
    StreamingExerciseAnalyser(const Eigen::Vector3d& p_s_ref_r, const RouletteLayout& layout,
                              const SegmentationParams& segmentation = {}, const CompensationParams& compensation = {});

    /// The same with the session's events: equal to analyseExerciseWithEvents
    /// (track, p_s_ref_r, layout, events, segmentation, compensation,
    /// eventParams). `events` in time order (as readSessionEvents gives
    /// them); only their movements are kept. No events (or none that form a
    /// movement) is the constructor above.
    StreamingExerciseAnalyser(const Eigen::Vector3d& p_s_ref_r, const RouletteLayout& layout,
                              std::span<const SessionEvent> events, const SegmentationParams& segmentation = {},
                              const CompensationParams& compensation = {},
                              const EventSegmentationParams& eventParams = {});

    /// The next sample of the track (time order, as the reconstruction gives
    /// them; samples before layout.startS are skipped as analyseExercise does).
    /// @throws std::logic_error after finish().
    void add(const ArmTrackPoint& point);

    /// The analysis of every sample added: equal to analyseExercise over them.
    /// Once; later calls throw std::logic_error.
    ExerciseResult finish();

    /// Samples held whole in memory now (not yet settled by the running
    /// median, or kept for a layout without centre or radius when no
    /// temporary file could be made) and the most held at once.
    std::size_t retainedSamples() const { return m_pending.size() + m_kept.size(); }
    std::size_t maxRetainedSamples() const { return m_maxRetained; }

    /// True when the layout lacks a centre or a radius: the track is kept
    /// whole until finish(), in the temporary file (spilledSamples()) or in memory.
    bool keepsWholeTrack() const { return m_keepWhole; }
    std::size_t spilledSamples() const { return m_spilled; }

    /// After finish(): true when the result's movements are the events'
    /// (at least one event movement held two samples), false when they were
    /// found from the hand's path (no events, or none usable).
    bool segmentedByEvents() const { return m_byEvents; }
    /// The event movements (movementsFromEvents) the analyser was given.
    std::size_t eventMovements() const { return m_eventMovements.size(); }
    /// After finish(): what the event segmentation could not use, as
    /// segmentMovementsFromEvents counts it.
    const EventSegmentationDiagnostics& eventDiagnostics() const { return m_eventDiagnostics; }

private:
    /// A sample of the exercise with what the per-movement sums need.
    struct Settled {
        double tS = 0.0;
        bool valid = false;
        JointVector robust;   ///< running-median joints (NaN when not valid)
        double displacementM = 0.0;
        Eigen::Vector2d hand_xy = Eigen::Vector2d::Zero();
    };

    /// One movement being summed, as analyseTrimmed sums it: a sample's
    /// duration (to the next sample of the movement; 0 for its last) is
    /// known when the next sample comes, so the newest one waits.
    struct MovementSums {
        Movement movement;
        std::array<JointRange, kArmDof> joints{};
        double maxDisplacementM = 0.0;
        double total = 0.0, aboveAlert = 0.0, aboveCaution = 0.0;
        double alertStart = 0.0, alertEnd = 0.0, cautionStart = 0.0, cautionEnd = 0.0;
        bool anyAlert = false, anyCaution = false;
        std::optional<Settled> newest;
    };

    /// One event movement being summed: its span's samples (all of them,
    /// for the count and the peak; the exercise's ones into the sums).
    struct EventSums {
        MovementSums sums;
        std::size_t samples = 0;
        bool anyExercise = false;
    };

    void feed(const ArmTrackPoint& point, bool beforeStart);
    void addToPipeline(const ArmTrackPoint& point);
    void processEvents(const Settled& s, bool exercise);
    void closeEventMovement(EventSums& m);
    void emitMovement(MovementSums& m, ExerciseResult& into) const;
    void settleValid(std::size_t count);
    void release();
    void process(const Settled& s);
    void sumInto(MovementSums& m, const Settled& s) const;
    void applySample(MovementSums& m, const Settled& s, double dtS) const;
    void closeMovement(MovementSums& m);
    void noteRetained();
    std::vector<ArmTrackPoint> readSpill() const;
    template <class F>
    void forEachSpilled(F&& f) const;

    Eigen::Vector3d m_p_s_ref_r;
    RouletteLayout m_layout;
    SegmentationParams m_segmentation;
    CompensationParams m_compensation;
    bool m_keepWhole = false;
    bool m_started = false;
    bool m_finished = false;
    // Only when m_keepWhole: the hand's x–y, the samples in a temporary file
    // (or in memory without one).
    std::vector<double> m_handX, m_handY;
    struct FileCloser {
        void operator()(std::FILE* f) const;
    };
    std::unique_ptr<std::FILE, FileCloser> m_spill;
    std::size_t m_spilled = 0;
    std::vector<ArmTrackPoint> m_kept;

    // Event segmentation (empty without events).
    std::vector<EventMovement> m_eventMovements;
    EventSegmentationDiagnostics m_eventDiagnostics;
    std::size_t m_eventNext = 0;          ///< the next event movement not opened yet
    std::vector<EventSums> m_eventOpen;   ///< those whose span holds the latest sample
    std::size_t m_eventUsable = 0;        ///< event movements with >= 2 samples
    std::size_t m_trackIndex = 0;         ///< index in the whole track of the next sample processed
    std::size_t m_beforeStart = 0;        ///< samples before layout.startS (the whole track's first ones)
    std::size_t m_keptBeforeStart = 0;    ///< of which kept whole (m_handX's first ones), events only
    Eigen::Vector2d m_eventCenter = Eigen::Vector2d::Zero();
    ExerciseResult m_eventResult;         ///< movements and compensation events only
    bool m_byEvents = false;

    // Segmentation geometry (set at construction, or at finish() when kept whole).
    bool m_segment = false;  ///< a usable radius (> 1 mm)
    Eigen::Vector2d m_center = Eigen::Vector2d::Zero();
    double m_leaveM = 0.0, m_backM = 0.0;

    // Running median: pending samples in order, the valid ones' joints.
    struct Pending {
        Settled s;
        bool ready = false;
    };
    std::deque<Pending> m_pending;
    std::array<JointVector, kRomMedianSamples> m_lastValid{};  ///< the newest valid joints, oldest first
    std::size_t m_validSeen = 0;                                 ///< valid samples added so far
    std::deque<std::size_t> m_unsettledValid;  ///< positions (count since the start) of valid samples not settled
    std::size_t m_released = 0;                ///< samples released from m_pending's front so far

    // Segmentation state over settled samples (analyseTrimmed's indices).
    std::size_t m_index = 0;  ///< index of the next settled sample
    bool m_out = false;
    MovementSums m_candidate;  ///< from the last sample near the centre on

    ExerciseResult m_result;
    std::size_t m_maxRetained = 0;
};

}  // namespace armrehab::core
