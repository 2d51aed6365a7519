// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The session page: what the therapist sees of a SessionRunner. Three parts,
// shown by the runner's phase:
//   - setup: patient (chosen in the patient list), arm side, source (virtual
//     patient, a recording to replay, paired devices), trials with or without
//     trunk restraint, playback speed — and Start;
//   - the phase bar: the phase in large type, what to do now, time left, a
//     stillness meter during calibration, movements done, and the session's
//     actions (start trial F5, pause/resume Space, next trial F6, abort
//     Esc, end session) as QActions with shortcuts;
//   - the live area (the window puts the 3D view, the game and the plots in
//     it) or, after each trial, the trial summary.
// The page holds no session logic: it calls the runner's slots and shows its
// signals.

#include "ui/session/session_runner.h"

#include <QWidget>

class QAction;
class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QScrollArea;
class QSpinBox;
class QSplitter;
class QStackedWidget;
class QVBoxLayout;

namespace armrehab::ui {

class TrialSummaryWidget;

class SessionPage : public QWidget {
    Q_OBJECT

public:
    explicit SessionPage(SessionRunner& runner, QWidget* parent = nullptr);
    /// The calibration wizard shown while the runner calibrates (nullptr otherwise).
    [[nodiscard]] QWidget* calibrationWizard() const { return m_wizard; }

    /// The patient the next session is for (from the patient list); 0: none.
    void setPatient(qint64 patientId, const QString& displayName, double upperArmLengthM, double forearmLengthM,
                    const QString& affectedSide);
    /// Where new recordings go (the data folder's sessions/).
    void setSessionsDirectory(const QString& dir) { m_sessionsDirectory = dir; }
    /// The caution/alert levels for the next session (settings, per patient:
    /// ui/alerts/compensation_levels.h) and the share of a movement above a
    /// level that makes it compensatory (both tiers, as the live monitor).
    void setCompensationLevels(double cautionM, double alertM, double fraction = 0.20);
    /// Puts `widget` (3D view, game, plots) in the live area; the page owns it.
    void setLiveArea(QWidget* widget);
    /// The live charts, under the side panel and the live area across the
    /// page's width; hidden while the trial summary shows.
    void setLiveCharts(QWidget* widget);

    /// The plan the setup form describes now.
    [[nodiscard]] SessionPlan planFromForm() const;

    QAction* startTrialAction() const { return m_startTrial; }
    QAction* pauseAction() const { return m_pause; }
    QAction* nextTrialAction() const { return m_next; }
    QAction* abortAction() const { return m_abort; }
    QAction* endSessionAction() const { return m_endSession; }
    TrialSummaryWidget* summary() const { return m_summary; }

signals:
    /// The therapist asked for a session on paired devices (the window opens
    /// the pairing and calibration wizard).
    void devicesRequested(const armrehab::ui::SessionPlan& plan);
    /// The therapist closed a finished or aborted session (back to the form).
    void sessionClosed();

protected:
    void changeEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void fitRows();
    void fitPanel();

private:
    void buildSetup();
    void buildPhaseBar();
    void retranslate();
    void startFromForm();
    void onPhase(SessionPhase phase);
    void onProgress(const PhaseProgress& progress);
    void updateActions();
    void rebuildTrialRows();
    void refreshPairings();
    void openWizard();

    SessionRunner& m_runner;
    qint64 m_patientId = 0;
    double m_upperArmM = 0.30;
    double m_forearmM = 0.25;
    QString m_sessionsDirectory;
    double m_cautionM = 0.05;
    double m_alertM = 0.10;
    double m_fraction = 0.20;

    QSplitter* m_rows = nullptr;        // (side panel | body) over the charts
    QWidget* m_chartsArea = nullptr;    // the live charts (setLiveCharts)
    bool m_rowsMoved = false;           // the therapist dragged the charts' splitter
    bool m_panelMoved = false;          // the therapist dragged the side panel's splitter
    QSplitter* m_split = nullptr;       // side panel | body
    QScrollArea* m_panel = nullptr;     // the side panel (scrolls when taller than the page)
    QStackedWidget* m_stack = nullptr;  // setup | session, in the side panel
    // setup
    QWidget* m_setup = nullptr;
    QLabel* m_setupTitle = nullptr;
    QLabel* m_patientLabel = nullptr;
    QLabel* m_sideLabel = nullptr;
    QComboBox* m_side = nullptr;
    QLabel* m_sourceLabel = nullptr;
    QComboBox* m_source = nullptr;
    QLineEdit* m_replayFolder = nullptr;
    QPushButton* m_browse = nullptr;
    QLabel* m_trialsLabel = nullptr;
    QSpinBox* m_trialCount = nullptr;
    QVBoxLayout* m_trialRows = nullptr;
    std::vector<QCheckBox*> m_restraint;
    QLabel* m_robotLabel = nullptr;
    QLineEdit* m_robot = nullptr;
    QLabel* m_pairings = nullptr;
    QStringList m_rememberedText;  // "upper_arm\tlabel" per remembered pairing
    QLabel* m_speedLabel = nullptr;
    QDoubleSpinBox* m_speed = nullptr;
    QPushButton* m_start = nullptr;
    QLabel* m_setupProblem = nullptr;
    // session
    QWidget* m_session = nullptr;
    QLabel* m_phaseTitle = nullptr;
    QLabel* m_instruction = nullptr;
    QProgressBar* m_timeBar = nullptr;
    QLabel* m_stillLabel = nullptr;
    QProgressBar* m_stillness = nullptr;
    QLabel* m_movements = nullptr;
    QPushButton* m_startTrialButton = nullptr;
    QPushButton* m_pauseButton = nullptr;
    QPushButton* m_nextButton = nullptr;
    QPushButton* m_abortButton = nullptr;
    QPushButton* m_endButton = nullptr;
    QStackedWidget* m_body = nullptr;  // live area | summary
    QWidget* m_liveArea = nullptr;
    TrialSummaryWidget* m_summary = nullptr;

    QWidget* m_wizard = nullptr;  // the calibration wizard while the runner calibrates

    QAction* m_startTrial = nullptr;
    QAction* m_pause = nullptr;
    QAction* m_next = nullptr;
    QAction* m_abort = nullptr;
    QAction* m_endSession = nullptr;
};

}  // namespace armrehab::ui
