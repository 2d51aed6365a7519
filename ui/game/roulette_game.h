// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The roulette exercise for the patient (paper, section 3.1), as logic
// without widgets: eight boxes on the perimeter of a circle on the table, a
// cursor (the wrench) that follows the robot's end effector; a box lights up,
// the patient reaches it, picks it up by holding the wrench in it, and brings
// it to the centre. RouletteWidget only draws this object's state.
//
// Frames, units, clock:
// - positions are in the robot frame r (metres, z up; the table is the
//   horizontal plane through the exercise centre): every distance the game
//   measures is horizontal (x–y of r), the end effector's height is ignored;
// - target k sits at angle 2πk/N of the circle, counter-clockwise from +x of r
//   seen from above (the target index of events.csv);
// - every time is the session clock (s) of the samples given to update();
//   each event carries the time of the sample that caused it (start, pause,
//   resume and abort carry the time given by the caller, raised to the last
//   event's time if earlier, so the event list is always non-decreasing).
//   The game never reads a wall clock: replaying the same samples gives the
//   same events.
//
// Detection thresholds, derived from the exercise's radius R (defaults, see
// RouletteGameParams):
// - centre zone: within 0.25 R of the centre (4.5 cm for R = 18 cm);
// - target zone: within 0.25 R of the target, capped at 0.4 × the distance
//   between neighbouring targets so zones (even with the hysteresis) never
//   overlap (4.5 cm for R = 18 cm, 8 targets: the cap is 5.5 cm);
// - a zone is left only beyond 1.2 × its radius (hysteresis against the
//   robot's position noise and tremor at the border);
// - picking needs the wrench to stay in the lit box's zone for 0.3 s of
//   session time without leaving it (a dwell); delivering needs only to
//   enter the centre zone while carrying.
//
// One movement (events.csv): target_shown → target_reached (first entry into
// the target zone, once per movement) → target_picked (dwell complete) →
// target_delivered (centre zone entered with the box). After a delivery the
// patient rests 0.5 s at the centre before the next box lights; if the wrench
// is not in the centre zone then, the next box waits for it.
//
// Not thread-safe: call from one thread (the GUI thread in the application).

#include "core/session/session_data.h"
#include "core/session/session_events.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace armrehab::ui {

/// How the game chooses the next box.
enum class TargetOrderMode {
    InTurn,  ///< 0, 1, 2, … N−1, 0, 1, … (counter-clockwise round the circle)
    Random,  ///< every target equally often (blocks of N shuffled), no box twice in a row; seeded
};

struct RouletteGameParams {
    double centreZoneFraction = 0.25;    ///< centre zone radius / R
    double targetZoneFraction = 0.25;    ///< target zone radius / R (before the neighbour cap)
    double targetZoneNeighbourCap = 0.4;  ///< max target zone radius / distance between neighbours (× hysteresis < 0.5: exit zones never overlap)
    double exitHysteresis = 1.2;         ///< a zone is left beyond this × its radius (≥ 1)
    double pickDwellS = 0.3;             ///< time in the lit box to pick it up, s
    double restS = 0.5;                  ///< rest at the centre after a delivery, s
    /// Score: every delivered box earns basePoints, plus up to bonusPoints for
    /// a quick movement: full bonus at or under fastMovementS (target shown →
    /// delivered, pauses excluded), none at or over slowMovementS, linear between.
    int basePoints = 10;
    int bonusPoints = 10;
    double fastMovementS = 3.0;
    double slowMovementS = 8.0;
    TargetOrderMode orderMode = TargetOrderMode::InTurn;
    std::uint64_t seed = 1;              ///< for TargetOrderMode::Random
    /// An explicit order (size = movements, each in [0, targets)); overrides
    /// orderMode when not empty.
    std::vector<int> explicitOrder;
    int trial = 1;                       ///< trial index written in the events (≥ 1)
};

enum class GamePhase {
    NotStarted,        ///< before start(): the cursor moves, nothing is detected
    WaitingForCentre,  ///< no box lit yet: the wrench must come to the centre
    Reaching,          ///< a box is lit, the wrench is not (or no longer) in it
    Holding,           ///< the wrench is in the lit box, the dwell is running
    Carrying,          ///< the box is on the wrench, going to the centre
    Resting,           ///< box delivered; the next lights after the rest
    Paused,
    Complete,          ///< every movement delivered (trial_end emitted)
    Aborted,           ///< trial_abort emitted
};

/// What to tell the patient now (the widget words it, in the UI language).
enum class GameFeedback {
    None,
    GoToCentre,     ///< bring the wrench to the centre
    ReachLitBox,    ///< reach the lit box
    HoldToPick,     ///< hold still in the box
    BringToCentre,  ///< bring the box to the centre
    WellDone,       ///< after a delivery
    Quick,          ///< after a delivery earning at least 80 % of the speed bonus
    Halfway,        ///< after the delivery that completes half of the movements
    LastBox,        ///< after the delivery that leaves one movement
    TrialComplete,
    Paused,
    Aborted,
};

/// One movement's timing (session clock, s; NaN while not happened).
struct GameMovement {
    int target = -1;
    double shownS = 0.0;
    double reachedS = 0.0;
    double pickedS = 0.0;
    double deliveredS = 0.0;
    double pausedS = 0.0;  ///< time paused inside the movement
    int points = 0;        ///< base + speed bonus, once delivered
    /// Shown → delivered without the pauses (NaN until delivered).
    [[nodiscard]] double durationS() const { return deliveredS - shownS - pausedS; }
};

class RouletteGame {
public:
    using Events = std::vector<core::SessionEvent>;

    /// @throws std::invalid_argument ("expected …, got …") unless
    /// exercise.radiusM > 0, targets ≥ 2, movements ≥ 1, the parameters are
    /// positive where they must be, and an explicit order fits.
    explicit RouletteGame(const core::ExerciseInfo& exercise, const RouletteGameParams& params = {});

    /// The order of the targets over the trial, one per movement (deterministic
    /// for a mode and seed: the simulation can generate the patient's trial for it).
    static std::vector<int> makeTargetOrder(int targets, int movements, TargetOrderMode mode, std::uint64_t seed);

    // --- geometry (robot frame r, metres) -----------------------------------
    [[nodiscard]] const core::ExerciseInfo& exercise() const noexcept { return m_exercise; }
    [[nodiscard]] const RouletteGameParams& params() const noexcept { return m_params; }
    [[nodiscard]] int targetCount() const noexcept { return m_exercise.targets; }
    [[nodiscard]] int movementCount() const noexcept { return m_exercise.movements; }
    /// Target k's position on the table (z = the centre's height).
    [[nodiscard]] Eigen::Vector3d targetPosition_r(int k) const;
    [[nodiscard]] double centreZoneRadiusM() const noexcept { return m_centreZoneM; }
    [[nodiscard]] double targetZoneRadiusM() const noexcept { return m_targetZoneM; }
    [[nodiscard]] const std::vector<int>& targetOrder() const noexcept { return m_order; }

    // --- control (each returns the events it emitted, in order) ------------
    /// Starts the trial at session time tS (trial_start). Only from NotStarted.
    Events start(double tS);
    /// One end-effector sample: session time and position p_r_ee in r.
    /// Samples older than the previous one are ignored (nothing emitted).
    Events update(double tS, const Eigen::Vector3d& p_r_ee);
    /// Pauses (trial_pause); the samples until resume() move the cursor only.
    /// A dwell in progress restarts after the resume. No-op unless running.
    Events pause(double tS);
    /// Resumes (trial_resume). No-op unless paused.
    Events resume(double tS);
    /// Aborts (trial_abort): the trial is over, not complete. No-op once over.
    Events abort(double tS);
    /// Shows or hides the trunk-compensation cue for the patient (set by the
    /// application from the live compensation detection).
    void setCompensationCue(bool on) noexcept { m_compensationCue = on; }

    // --- state ------------------------------------------------------------
    [[nodiscard]] GamePhase phase() const noexcept { return m_phase; }
    [[nodiscard]] bool running() const noexcept;  ///< started, not paused, not over
    [[nodiscard]] bool over() const noexcept { return m_phase == GamePhase::Complete || m_phase == GamePhase::Aborted; }
    [[nodiscard]] GameFeedback feedback() const noexcept;
    [[nodiscard]] bool compensationCue() const noexcept { return m_compensationCue; }
    /// The lit target (Reaching, Holding, Carrying; also while paused in them), or -1.
    [[nodiscard]] int litTarget() const noexcept;
    /// True while the lit box is on the wrench (Carrying, or paused in it).
    [[nodiscard]] bool carrying() const noexcept;
    /// Share of the pick dwell done, in [0, 1] (0 outside Holding).
    [[nodiscard]] double dwellFraction() const noexcept;
    /// Movements delivered so far.
    [[nodiscard]] int completedMovements() const noexcept { return m_completed; }
    [[nodiscard]] int score() const noexcept { return m_score; }
    /// The highest score a trial can reach.
    [[nodiscard]] int maxScore() const noexcept;
    /// Every movement shown so far (the last may be unfinished).
    [[nodiscard]] const std::vector<GameMovement>& movements() const noexcept { return m_movements; }
    /// Every event emitted so far.
    [[nodiscard]] const Events& events() const noexcept { return m_events; }
    /// The last end-effector position given to update() (the centre before any).
    [[nodiscard]] const Eigen::Vector3d& cursor_r() const noexcept { return m_cursor_r; }
    [[nodiscard]] bool hasCursor() const noexcept { return m_hasCursor; }
    /// Session time of the last sample given to update() (NaN before any).
    [[nodiscard]] double lastSampleS() const noexcept { return m_lastSampleS; }

private:
    void emitEvent(Events& out, double tS, core::SessionEventKind kind, int target);
    void showNext(Events& out, double tS);
    void deliver(Events& out, double tS);
    [[nodiscard]] double distanceToCentreM(const Eigen::Vector3d& p) const;
    [[nodiscard]] double distanceToTargetM(const Eigen::Vector3d& p, int k) const;
    [[nodiscard]] double eventTime(double tS) const;

    core::ExerciseInfo m_exercise;
    RouletteGameParams m_params;
    std::vector<int> m_order;
    double m_centreZoneM = 0.0;
    double m_targetZoneM = 0.0;

    GamePhase m_phase = GamePhase::NotStarted;
    GamePhase m_phaseBeforePause = GamePhase::NotStarted;
    double m_pausedAtS = 0.0;
    double m_dwellStartS = 0.0;
    double m_restStartS = 0.0;
    GameFeedback m_afterDelivery = GameFeedback::WellDone;
    int m_completed = 0;
    int m_score = 0;
    bool m_compensationCue = false;
    std::vector<GameMovement> m_movements;
    Events m_events;
    Eigen::Vector3d m_cursor_r;
    bool m_hasCursor = false;
    double m_lastSampleS;
};

}  // namespace armrehab::ui
