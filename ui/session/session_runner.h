// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The session runner: the therapist's session as a state machine, without
// widgets (the session page only shows it and calls its slots).
//
//   Idle → Preparing → Calibrating (the calibration wizard) → ReadyForTrial
//        → TrialRunning ⇄ TrialPaused → Analysing → TrialSummary
//        → ReadyForTrial (next trial) … → Finished
//   abort() from any active phase → Aborted;   a fatal problem → Failed
//
// Calibration (issue 13): on paired devices and on the virtual patient the
// session is calibrated by the calibration wizard. The runner owns its logic
// (calibration(): a CalibrationWizardLogic attached to the live source) and,
// on devices, the pairing (pairing(): PairingLogic with the remembered
// pairings of the sensors table); the page shows them in a CalibrationWizard.
// The stored self-checks of the shoulder unit (no older than
// SessionPlan::selfCheckMaxAgeDays) are offered for reuse; dock and reference
// pose are taken in every session. acceptCalibration() writes the outcome into
// the recording's meta.json (dock and reference-pose intervals on the session
// clock, mounting, subject, marg_calibration, reference_pose.q_rad), stores
// the self-checks per sensor and the lengths on the patient, and starts the
// live reconstruction with it. On devices the pairing's units are connected
// by a devices::LiveSession (the object `armrehab-cli record` uses) as soon
// as the wizard leaves the pairing page; the virtual patient plays the part
// of its simulated session each step needs (ScriptedSessionSource). Only a
// replayed recording keeps its own calibration, shown in the simple phases
// Dock → Carry → ReferencePose.
//
// Sources: the virtual patient (simulated for the game's target order, one
// calibration and N trials, played at a chosen speed), a recording replayed,
// or paired devices. Whatever the source, every sample is recorded into a new
// session folder (crash-safe, contract format) and reconstructed live for the
// 3D view and the plots; at the end of each trial the recording is
// reconstructed offline (full accuracy) in a worker thread, the trial's
// results are stored in the clinic database through the audited Repository,
// and the summary shows them. An aborted trial is stored with status
// "aborted" (never as complete); what was recorded stays in the folder.
//
// Times are seconds on the session clock (the source's), lengths metres,
// angles radians. GUI thread only.

#include "core/analysis/movement_analysis.h"
#include "core/kinematics/arm_side.h"
#include "core/session/session_data.h"
#include "core/session/session_events.h"
#include "core/simulation/scenario.h"
#include "ui/live/arm_frame.h"
#include "ui/session/trial_analysis.h"
#include "ui/session/virtual_session.h"

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include <cstdint>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <optional>
#include <vector>

namespace armrehab::db {
class Repository;
class SensorStore;
}
namespace armrehab::devices {
class DeviceManager;
class LiveSessionThread;
class SampleSource;
class SessionRecording;
class SessionReplaySource;
}  // namespace armrehab::devices
namespace armrehab::ui::calibration {
class CalibrationWizardLogic;
class PairingLogic;
enum class WizardStep;
}  // namespace armrehab::ui::calibration

namespace armrehab::ui {

class LiveFeed;
class RouletteGame;
class ScriptedSessionSource;

/// Where the MARG sits on the patient (for the wizard's reference-pose checks).
struct CalibrationPose {
    Eigen::Matrix3d R_P_m = Eigen::Matrix3d::Identity();  ///< MARG in the patient frame
    Eigen::Matrix3d R_r_P = Eigen::Matrix3d::Identity();  ///< patient frame in r
};

enum class SessionPhase {
    Idle,
    Preparing,      ///< simulating the virtual patient / opening the recording or devices
    Calibrating,    ///< the calibration wizard (devices, virtual patient)
    Dock,           ///< shoulder sensor still on the robot's dock (Earth-to-robot relation)
    Carry,          ///< sensor carried from the dock to the shoulder
    ReferencePose,  ///< the patient holds the reference posture still
    ReadyForTrial,  ///< calibrated; waiting for the therapist to start the next trial
    TrialRunning,
    TrialPaused,
    Analysing,      ///< offline reconstruction of the trial (worker thread)
    TrialSummary,   ///< the trial's results are stored and shown
    Finished,       ///< every planned trial done (or the therapist ended the session)
    Aborted,
    Failed,
};

/// A short English name ("trial running"); the widgets translate their own labels.
const char* phaseName(SessionPhase phase);

enum class SessionSourceKind { VirtualPatient, Replay, Devices };

/// What the therapist chose on the session page.
struct SessionPlan {
    qint64 patientId = 0;
    core::ArmSide side = core::ArmSide::Right;
    double upperArmLengthM = 0.30;  ///< l_u, m (the patient's record)
    double forearmLengthM = 0.25;   ///< l_f, m
    SessionSourceKind source = SessionSourceKind::VirtualPatient;
    QString replayFolder;             ///< Replay: the session folder to play
    std::vector<bool> trunkRestraint = {true, false};  ///< one entry per trial (≥ 1)
    int movementsPerTrial = 24;
    double speed = 1.0;               ///< playback factor of the virtual patient / replay (> 0)
    /// Virtual patient: trunk compensation (peak shoulder translation towards
    /// the target, m) in trials without restraint; with restraint it is 0.
    double virtualCompensationM = 0.12;
    std::uint64_t seed = 1;           ///< virtual patient and random target order
    bool randomTargetOrder = true;
    core::CompensationParams compensation;  ///< caution/alert levels (per patient)
    QString sessionsDirectory;        ///< parent of the new session folder
    /// Virtual patient: the shoulder MARG has a hard/soft-iron distortion and a
    /// gyroscope bias (virtualSensorErrors()) for the wizard to recover.
    bool virtualSensorErrors = true;
    /// Devices: serial ports offered besides the system's (a typed path, emulators' ptys).
    QStringList serialPorts;
    /// Devices: the robot endpoint HOST[:PORT] proposed (the remembered one when empty).
    QString robotEndpoint;
    /// Devices: the nominal session facts (mounting, dock, expected reference
    /// posture); nullopt: those of the default virtual patient.
    std::optional<core::SessionMeta> nominalMeta;
    /// Devices: the clock the session clock counts (thread-safe; wall time ×
    /// speed for accelerated emulators). Empty: the steady clock.
    std::function<double()> deviceClock;
    /// Workstation name of the remembered pairings (empty: the host name).
    QString workstation;
    /// Stored self-checks older than this are not offered.
    double selfCheckMaxAgeDays = 7.0;
};

/// The sensor errors the virtual patient's shoulder MARG carries (plan.virtualSensorErrors).
struct VirtualSensorErrors {
    Eigen::Vector3d magHardIronUT;
    Eigen::Matrix3d magSoftIronDistortion;  ///< raw = D·m + hard iron; the calibration is D⁻¹
    Eigen::Vector3d gyroBiasRadPerS;
};
VirtualSensorErrors virtualSensorErrors();
/// The virtual patient of a plan (timeline with a magnetometer rotation for the wizard).
core::sim::Scenario virtualPatientScenario(const SessionPlan& plan);

/// Feedback for the current phase.
struct PhaseProgress {
    double elapsedS = 0.0;   ///< session time in this phase
    double durationS = 0.0;  ///< planned duration (0: open-ended)
    double stillness = 0.0;  ///< 0 (moving) … 1 (perfectly still), from the gyroscope and accelerometers
    int movementsDone = 0;   ///< TrialRunning/Paused: movements completed
    int movementsPlanned = 0;
    double sessionTimeS = 0.0;
};

/// One trial as the runner knows it.
struct TrialRecord {
    int index = 0;  ///< 1-based
    bool trunkRestraint = false;
    std::vector<int> targetOrder;
    core::TimeInterval interval;  ///< trial_start … trial_end/abort on the session clock
    bool aborted = false;
    qint64 trialId = 0;  ///< database id once stored
    std::optional<TrialAnalysis> analysis;
    QString analysisError;  ///< why there is no analysis, if so
};

class SessionRunner : public QObject {
    Q_OBJECT

public:
    /// `repository` (with the logged-in actor) must outlive the runner or be
    /// replaced with setRepository() first (log-out, another user).
    explicit SessionRunner(db::Repository* repository, QObject* parent = nullptr);
    /// The audited repository of the logged-in user; nullptr: nobody is logged
    /// in (start() then fails). Not while a session is active.
    void setRepository(db::Repository* repository);
    ~SessionRunner() override;

    [[nodiscard]] SessionPhase phase() const { return m_phase; }
    [[nodiscard]] db::Repository* repository() const { return m_repository; }
    [[nodiscard]] const SessionPlan& plan() const { return m_plan; }
    [[nodiscard]] const PhaseProgress& progress() const { return m_progress; }
    [[nodiscard]] const std::vector<TrialRecord>& trials() const { return m_trials; }
    /// 1-based index of the trial running, next or last shown; 0 before the first.
    [[nodiscard]] int currentTrial() const { return m_current; }
    [[nodiscard]] qint64 sessionId() const { return m_sessionId; }
    [[nodiscard]] QString sessionFolder() const { return m_folder; }
    [[nodiscard]] QString lastProblem() const { return m_problem; }
    /// The session's facts (meta.json) once known.
    [[nodiscard]] std::optional<core::SessionMeta> meta() const { return m_meta; }
    /// The game of the current session (nullptr before start()).
    [[nodiscard]] RouletteGame* game() const { return m_game.get(); }
    [[nodiscard]] const ArmFrame& lastFrame() const { return m_lastFrame; }
    /// Virtual patient: the simulated session with each trial's ground truth
    /// (nullptr for other sources, or before the simulation has finished).
    [[nodiscard]] const VirtualSession* virtualSession() const { return m_virtual.get(); }
    [[nodiscard]] bool canPause() const { return m_phase == SessionPhase::TrialRunning; }
    [[nodiscard]] bool canResume() const { return m_phase == SessionPhase::TrialPaused; }
    [[nodiscard]] bool canStartTrial() const { return m_phase == SessionPhase::ReadyForTrial; }
    [[nodiscard]] bool canGoOn() const { return m_phase == SessionPhase::TrialSummary; }
    [[nodiscard]] bool isActive() const;
    /// Calibrating: the wizard's logic (attached to the live source); nullptr otherwise.
    [[nodiscard]] calibration::CalibrationWizardLogic* calibration() const { return m_phase == SessionPhase::Calibrating ? m_wizard.get() : nullptr; }
    /// Devices, while calibrating: the pairing (nullptr for the virtual patient).
    [[nodiscard]] calibration::PairingLogic* pairing() const { return m_phase == SessionPhase::Calibrating ? m_pairing.get() : nullptr; }
    /// The remembered pairings and per-sensor calibrations (nullptr before start()).
    [[nodiscard]] db::SensorStore* sensorStore() const { return m_store.get(); }
    /// The wizard's outcome applied once the calibration was accepted.
    [[nodiscard]] bool calibratedByWizard() const { return m_wizardCalibrated; }
    /// Virtual patient: output (session) time − simulated time of the trials
    /// (the truth of virtualSession() is on the simulated clock).
    [[nodiscard]] double virtualClockOffsetS() const { return m_trialOffsetS; }
    /// Devices: the session's devices (nullptr before the pairing is done).
    [[nodiscard]] devices::LiveSessionThread* liveSession() const { return m_live.get(); }

public slots:
    /// Idle → Preparing. Problems (no patient, folder not writable, simulation
    /// failure) end in Failed with lastProblem() set.
    void start(const armrehab::ui::SessionPlan& plan);
    void startTrial();
    void pause();
    void resume();
    /// TrialSummary → ReadyForTrial, or Finished after the last planned trial.
    void nextTrial();
    /// Ends the session after a summary (the remaining trials are not run).
    void finishSession();
    /// Stops whatever runs: a running/paused trial is stored as aborted; the
    /// recording is finished (complete up to now) and stays readable.
    void abort();
    /// Shows or hides the game's trunk-compensation cue for the patient.
    void setCompensationCue(bool on);
    /// Calibrating → ReadyForTrial with the wizard's outcome (see above). Returns
    /// false with the reason (the step that is missing, a file that cannot be
    /// written) and stays in Calibrating.
    bool acceptCalibration(QString* why = nullptr);
    /// Virtual patient: the runner plays the therapist too and goes through the
    /// wizard by itself (each step left as soon as it may: the magnetometer
    /// after a whole turn, the placement after the carry), then accepts — for
    /// benchmarks and demos (call after start(), while preparing or calibrating).
    /// An open wizard widget is closed when it accepts.
    void calibrateAutomatically();

    /// What a therapist reads for the live input checks' flags (core::InputFlags):
    /// one sentence per problem, naming the sensor and what to do; empty for 0.
    [[nodiscard]] static QStringList describeInputFlags(quint32 flags);

signals:
    /// A new trial's game exists (the window shows it); nullptr never.
    void gameChanged(armrehab::ui::RouletteGame* game);
    /// Calibrating has begun: calibration() (and pairing() on devices) exist; the page opens the wizard.
    void calibrationStarted();
    /// An event of the game (target shown, reached, picked, delivered, …), recorded.
    void gameEvent(const armrehab::core::SessionEvent& event);
    void phaseChanged(armrehab::ui::SessionPhase phase);
    void progressChanged(const armrehab::ui::PhaseProgress& progress);
    void frameReady(const armrehab::ui::ArmFrame& frame);
    /// A trial's results are stored (or its analysis failed: record.analysisError).
    void trialStored(const armrehab::ui::TrialRecord& record);
    /// A non-fatal problem to show (a write failure, a device that dropped out).
    void problem(const QString& message);

private:
    void setPhase(SessionPhase phase);
    void fail(const QString& message);
    void onSimulationPoll();
    void beginPlayback();
    bool openSessionRecord(const QString& sourceName);
    void beginCalibration(const core::SessionMeta& nominal, const CalibrationPose& pose);
    void offerStoredSelfChecks();
    bool recordFrom(devices::SampleSource& source, const core::SessionMeta& meta);
    void onWizardStep(calibration::WizardStep step);
    void startDevices();
    void connectSource(devices::SampleSource* source);
    void startLiveFeed();
    /// The session clock of whichever source plays, read continuously (the
    /// live view's display time follows it), s.
    [[nodiscard]] double sessionClockS() const;
    void pauseSource();
    void resumeSource();
    void stopSource();
    void bufferForCalibration(const core::RobotSample* r, const core::AccSample* a, const core::MargSample* m);
    void onTick();
    void onSample(double tS);
    void updateCalibrationPhase(double tS);
    void onRobotSample(const core::RobotSample& sample);
    void onMargSample(const core::MargSample& sample);
    void onAccSample(const core::AccSample& sample);
    void endTrial(bool aborted);
    void startAnalysis(std::size_t trial);
    void onAnalysisPoll();
    void storeTrial(TrialRecord& record);
    void recordEvent(double tS, const char* kind, int target);
    void recordEvents(const std::vector<core::SessionEvent>& events);
    void finishRecording();
    double sourceTimeS() const;
    void updateStillness(double tS, double gyroNormRadPerS, double accDeviationMPerS2);

    db::Repository* m_repository = nullptr;
    SessionPlan m_plan;
    SessionPhase m_phase = SessionPhase::Idle;
    PhaseProgress m_progress;
    QString m_problem;
    QString m_folder;
    qint64 m_sessionId = 0;
    quint32 m_inputFlagsShown = 0;  // input-check flags already reported this session
    std::optional<core::SessionMeta> m_meta;
    std::vector<TrialRecord> m_trials;
    std::vector<core::TimeInterval> m_virtualTrials;  ///< virtual patient: where each trial's motion is
    int m_current = 0;
    double m_phaseStartS = 0.0;
    double m_lastSampleS = 0.0;
    double m_lastEventS = 0.0;
    ArmFrame m_lastFrame;

    std::unique_ptr<RouletteGame> m_game;
    devices::SessionReplaySource* m_replay = nullptr;  ///< virtual patient and replay
    std::unique_ptr<devices::SessionRecording> m_recording;
    devices::SampleSource* m_source = nullptr;         ///< whichever source feeds the session
    ScriptedSessionSource* m_scripted = nullptr; ///< virtual patient
    std::unique_ptr<devices::DeviceManager> m_pairingManager;  ///< devices, during the pairing
    std::unique_ptr<calibration::PairingLogic> m_pairing;
    std::unique_ptr<calibration::CalibrationWizardLogic> m_wizard;
    std::unique_ptr<db::SensorStore> m_store;
    std::unique_ptr<devices::LiveSessionThread> m_live;
    std::optional<core::SessionMeta> m_nominal;       ///< before the wizard's outcome
    core::SessionData m_calibrationSamples;           ///< what the wizard saw, for the live reconstruction
    bool m_wizardCalibrated = false;
    bool m_autoCalibrate = false;
    double m_autoStepStartS = 0.0;
    void autoCalibrationTick();
    double m_trialOffsetS = 0.0;
    std::optional<qint64> m_shoulderSensorId;
    LiveFeed* m_feed = nullptr;
    QTimer m_tick;
    std::future<VirtualSession> m_simulation;
    std::unique_ptr<VirtualSession> m_virtual;  ///< the simulated session and its truth
    bool m_abortAfterAnalysis = false;
    std::future<TrialAnalysis> m_analysis;
    std::size_t m_analysing = 0;  ///< index into m_trials of the trial being analysed

    struct Motion {
        double tS;
        double gyro;
        double acc;
    };
    std::deque<Motion> m_motion;  ///< last 0.5 s of sensor motion, for stillness
};

}  // namespace armrehab::ui

Q_DECLARE_METATYPE(armrehab::ui::SessionPhase)
