// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Live trunk-compensation monitor, without widgets: takes the display frames'
// shoulder displacement and decides the alert level shown to the therapist,
// the compensation episodes, and (when the application tells it where the
// movements are) each movement's share of time above the levels.
//
// Rules (../shared/docs/clinical-reference.md, "Trunk / shoulder compensation"):
// - Alert level 10 cm: Passon et al. 2020 classify a movement as compensatory
//   when the shoulder is displaced > 10 cm for > 20 % of the motion cycle. The
//   live monitor cannot know a movement's share until it ends, so:
//   * live level: the displacement must stay above a level for minDurationS
//     (0.5 s ≈ 20 % of a roulette movement of ≈ 2.5–3 s) before the level is
//     shown; a shorter spike (a sensor glitch, a cough) raises nothing.
//     Hysteresis: a level is left only when the displacement falls below
//     (level − hysteresisM), so noise around a threshold does not flicker;
//   * per movement: at each movement change the share of the movement's time
//     above each level is reported (movementAssessed), and the movement is
//     classified with the paper's rule (share > ruleFraction).
// - Caution level 5 cm: a therapist-set lower tier; the clinical reference
//   says it is NOT evidence-based for stroke (the banner says so).
// Both levels are per-patient settings (setParams()).
//
// Units: metres, seconds on the session clock. GUI thread; addFrame() is O(1).

#include "ui/live/arm_frame.h"

#include <QMetaType>
#include <QObject>

#include <optional>

namespace armrehab::ui {

enum class AlertLevel { Normal = 0, Caution = 1, Alert = 2 };

/// One live compensation episode: from the first sample above the caution
/// level to the first sample back below it (less the hysteresis), counted
/// only when it lasted at least minDurationS.
struct LiveCompensationEvent {
    double startS = 0.0;
    double endS = 0.0;
    double peakDisplacementM = 0.0;
    AlertLevel level = AlertLevel::Caution;  ///< the highest level shown during the episode
    std::optional<int> movementIndex;        ///< as given by setMovement() when the episode began
    std::optional<int> targetIndex;          ///< roulette target 0..7 (events.csv numbering)
};

/// One movement's compensation, reported when the movement ends.
struct MovementAssessment {
    std::optional<int> movementIndex;
    std::optional<int> targetIndex;
    double startS = 0.0;
    double endS = 0.0;
    double fractionAboveCaution = 0.0;  ///< share of the movement's time with displacement > cautionM
    double fractionAboveAlert = 0.0;    ///< ... > alertM
    double peakDisplacementM = 0.0;
    /// Alert when fractionAboveAlert > ruleFraction, else Caution when
    /// fractionAboveCaution > ruleFraction, else Normal.
    AlertLevel ruleLevel = AlertLevel::Normal;
};

class CompensationMonitor : public QObject {
    Q_OBJECT
public:
    struct Params {
        double cautionM = 0.05;     ///< therapist-set lower tier, m (0 < caution < alert)
        double alertM = 0.10;       ///< Passon et al. 2020, m
        double hysteresisM = 0.01;  ///< a level is left below (level − this), m (0 ≤ h < caution)
        double minDurationS = 0.5;  ///< a level is shown after the displacement stayed above it this long, s (≥ 0)
        double ruleFraction = 0.20; ///< share of a movement above a level that classifies it (0..1)
    };

    explicit CompensationMonitor(QObject* parent = nullptr);
    /// @throws std::invalid_argument ("expected 0 < caution < alert, got ...").
    explicit CompensationMonitor(const Params& params, QObject* parent = nullptr);

    /// Per-patient levels; keeps the current episode. @throws std::invalid_argument.
    void setParams(const Params& params);
    [[nodiscard]] const Params& params() const { return m_params; }

    /// The movement under way (from the game: target shown → delivered).
    /// Ends the previous movement, if any, reporting movementAssessed().
    /// Empty index = between movements.
    void setMovement(std::optional<int> movementIndex, std::optional<int> targetIndex);

    /// Starts afresh (a new trial): level Normal, no episode, no movement.
    /// Emits levelChanged(Normal) if the level was higher.
    void reset();
    /// Ends the trial: closes a running episode (compensationEvent with the
    /// last frame's time as end) and the running movement; level back to Normal.
    void endTrial();

    [[nodiscard]] AlertLevel level() const { return m_level; }
    /// Newest valid frame's displacement, m (0 before any).
    [[nodiscard]] double currentDisplacementM() const { return m_lastDisplacementM; }
    /// Peak displacement of the running episode, m (0 when none).
    [[nodiscard]] double episodePeakM() const { return m_episode ? m_episodePeakM : 0.0; }
    [[nodiscard]] quint64 ignoredFrames() const { return m_ignored; }

public slots:
    /// Invalid frames (valid = false, non-finite or negative displacement)
    /// are ignored. A frame earlier than the previous one restarts (reset()).
    void addFrame(const armrehab::ui::ArmFrame& frame);

signals:
    void levelChanged(armrehab::ui::AlertLevel level, double tS);
    void compensationEvent(const armrehab::ui::LiveCompensationEvent& event);
    void movementAssessed(const armrehab::ui::MovementAssessment& assessment);

private:
    void setLevel(AlertLevel level, double tS);
    void closeEpisode(double endS);
    void closeMovement();

    Params m_params;
    AlertLevel m_level = AlertLevel::Normal;
    bool m_hasLast = false;
    double m_lastS = 0.0;
    double m_lastDisplacementM = 0.0;
    quint64 m_ignored = 0;
    // Raw (hysteresis) state and how long it has held.
    bool m_aboveCaution = false;
    bool m_aboveAlert = false;
    std::optional<double> m_cautionSinceS;
    std::optional<double> m_alertSinceS;
    double m_runPeakM = 0.0;
    std::optional<int> m_runMovement;
    std::optional<int> m_runTarget;
    // The episode shown to the therapist.
    bool m_episode = false;
    LiveCompensationEvent m_current;
    double m_episodePeakM = 0.0;
    // The movement under way.
    bool m_inMovement = false;
    std::optional<int> m_movement;
    std::optional<int> m_target;
    double m_movementStartS = 0.0;
    double m_movementTimeS = 0.0;
    double m_timeAboveCautionS = 0.0;
    double m_timeAboveAlertS = 0.0;
    double m_movementPeakM = 0.0;
};

}  // namespace armrehab::ui

Q_DECLARE_METATYPE(armrehab::ui::LiveCompensationEvent)
Q_DECLARE_METATYPE(armrehab::ui::MovementAssessment)
