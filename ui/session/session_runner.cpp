// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/session/session_runner.h"

#include "core/reconstruction/input_check.h"
#include "core/session/session_io.h"
#include "core/simulation/scenario.h"
#include "db/repository.h"
#include "devices/recording/session_recording.h"
#include "devices/sources/session_replay_source.h"
#include "ui/game/roulette_game.h"
#include "ui/live/live_feed.h"
#include "ui/session/virtual_session.h"

#include <QDir>
#include <QFileInfo>
#include <QLoggingCategory>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace armrehab::ui {
namespace {

Q_LOGGING_CATEGORY(lcRunner, "armrehab.session")

constexpr int kTickMs = 20;
constexpr double kStillWindowS = 0.5;
constexpr double kGravity = 9.81;

bool ready(const auto& future) {
    return future.valid() && future.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

/// The virtual patient the therapist sees: realistic sensors, the patient's
/// own body, a moderate pace.
core::sim::Scenario virtualPatientScenario(const SessionPlan& plan) {
    core::sim::Scenario s;
    s.name = "session";
    s.seed = plan.seed;
    s.side = plan.side;
    s.upperArmLengthM = plan.upperArmLengthM;
    s.forearmLengthM = plan.forearmLengthM;
    s.exercise.movements = plan.movementsPerTrial;
    return s;
}

/// The roulette when a recording has no `exercise`: the paper's layout.
core::ExerciseInfo defaultExercise(int movements) {
    core::ExerciseInfo e;
    e.center_r = Eigen::Vector3d(0.0, 0.45, 0.10);
    e.radiusM = 0.18;
    e.targets = 8;
    e.movements = movements;
    return e;
}

}  // namespace

const char* phaseName(SessionPhase phase) {
    switch (phase) {
        case SessionPhase::Idle: return "idle";
        case SessionPhase::Preparing: return "preparing";
        case SessionPhase::Dock: return "dock";
        case SessionPhase::Carry: return "carry";
        case SessionPhase::ReferencePose: return "reference pose";
        case SessionPhase::ReadyForTrial: return "ready for trial";
        case SessionPhase::TrialRunning: return "trial running";
        case SessionPhase::TrialPaused: return "trial paused";
        case SessionPhase::Analysing: return "analysing";
        case SessionPhase::TrialSummary: return "trial summary";
        case SessionPhase::Finished: return "finished";
        case SessionPhase::Aborted: return "aborted";
        case SessionPhase::Failed: return "failed";
    }
    return "?";
}

SessionRunner::SessionRunner(db::Repository* repository, QObject* parent)
    : QObject(parent), m_repository(repository) {
    qRegisterMetaType<SessionPhase>();
    m_tick.setInterval(kTickMs);
    connect(&m_tick, &QTimer::timeout, this, &SessionRunner::onTick);
}

SessionRunner::~SessionRunner() {
    if (m_analysis.valid()) m_analysis.wait();
    if (m_simulation.valid()) m_simulation.wait();
    if (m_recording && !m_recording->isFinished()) m_recording->finish();
}

void SessionRunner::setRepository(db::Repository* repository) {
    if (!isActive()) m_repository = repository;
}

bool SessionRunner::isActive() const {
    switch (m_phase) {
        case SessionPhase::Idle:
        case SessionPhase::Finished:
        case SessionPhase::Aborted:
        case SessionPhase::Failed: return false;
        default: return true;
    }
}

void SessionRunner::setPhase(SessionPhase phase) {
    if (phase == m_phase) return;
    qCInfo(lcRunner) << "phase" << phaseName(m_phase) << "→" << phaseName(phase);
    m_phase = phase;
    m_phaseStartS = m_lastSampleS;
    m_progress.elapsedS = 0.0;
    emit phaseChanged(phase);
}

void SessionRunner::fail(const QString& message) {
    qCWarning(lcRunner) << "session failed:" << message;
    m_problem = message;
    m_tick.stop();
    if (m_replay) m_replay->stop();
    if (m_feed) m_feed->end();
    finishRecording();
    setPhase(SessionPhase::Failed);
}

void SessionRunner::start(const SessionPlan& plan) {
    if (isActive()) return;
    // What a previous session left (its recording is finished already).
    delete m_feed;
    m_feed = nullptr;
    m_recording.reset();
    delete m_replay;
    m_replay = nullptr;
    m_plan = plan;
    m_trials.clear();
    m_inputFlagsShown = 0;
    m_virtualTrials.clear();
    m_current = 0;
    m_problem.clear();
    m_meta.reset();
    m_virtual.reset();
    m_lastSampleS = 0.0;
    m_lastEventS = 0.0;
    m_abortAfterAnalysis = false;
    if (plan.trunkRestraint.empty()) return fail(tr("expected at least one trial, got none"));
    if (m_repository == nullptr) return fail(tr("log in before starting a session"));
    if (plan.patientId <= 0) return fail(tr("choose a patient before starting a session"));
    if (!(plan.speed > 0.0)) return fail(tr("expected a playback speed > 0, got %1").arg(plan.speed));
    if (plan.sessionsDirectory.isEmpty()) return fail(tr("no folder for the session's recording"));

    const int targets = 8;
    for (std::size_t k = 0; k < plan.trunkRestraint.size(); ++k) {
        TrialRecord r;
        r.index = static_cast<int>(k) + 1;
        r.trunkRestraint = plan.trunkRestraint[k];
        // The game chooses the order; the virtual patient is simulated for it.
        r.targetOrder = RouletteGame::makeTargetOrder(
            targets, plan.movementsPerTrial, plan.randomTargetOrder ? TargetOrderMode::Random : TargetOrderMode::InTurn,
            plan.seed + static_cast<std::uint64_t>(r.index));
        m_trials.push_back(r);
    }
    setPhase(SessionPhase::Preparing);

    switch (plan.source) {
        case SessionSourceKind::VirtualPatient: {
            const core::sim::Scenario base = virtualPatientScenario(plan);
            std::vector<VirtualTrialSpec> specs;
            for (const TrialRecord& r : m_trials) {
                VirtualTrialSpec spec;
                spec.targetOrder = r.targetOrder;
                spec.trunkTranslationPeakM = r.trunkRestraint ? 0.0 : plan.virtualCompensationM;
                specs.push_back(spec);
            }
            m_simulation = std::async(std::launch::async,
                                      [base, specs]() { return simulateVirtualSession(base, specs); });
            break;
        }
        case SessionSourceKind::Replay: {
            try {
                m_replay = devices::SessionReplaySource::fromFolder(
                    std::filesystem::path(plan.replayFolder.toStdString()), this);
            } catch (const std::exception& e) {
                return fail(tr("cannot open the recording %1: %2").arg(plan.replayFolder, QString::fromUtf8(e.what())));
            }
            if (m_trials.size() > 1) m_trials.resize(1);  // a recording holds what it holds
            beginPlayback();
            break;
        }
        case SessionSourceKind::Devices:
            return fail(tr("paired devices are started from the devices page"));
    }
    m_tick.start();
}

void SessionRunner::onSimulationPoll() {
    if (!ready(m_simulation)) return;
    try {
        m_virtual = std::make_unique<VirtualSession>(m_simulation.get());
    } catch (const std::exception& e) {
        return fail(tr("the virtual patient could not be simulated: %1").arg(QString::fromUtf8(e.what())));
    }
    m_virtualTrials.clear();
    for (const VirtualTrial& t : m_virtual->trials) m_virtualTrials.push_back(t.interval);
    m_replay = new devices::SessionReplaySource(m_virtual->session, this);
    beginPlayback();
}

void SessionRunner::beginPlayback() {
    m_meta = m_replay->meta();
    if (!m_meta) return fail(tr("the source has no session facts (meta.json)"));
    if (m_plan.source == SessionSourceKind::Replay) {
        const double start = m_meta->exercise ? m_meta->exercise->startS : m_meta->referencePose.tEndS;
        m_virtualTrials = {core::TimeInterval{start, std::numeric_limits<double>::infinity()}};
    }

    // A new folder for the recording: <sessions>/<UTC start>-p<patient id>.
    const QDateTime startedAt = QDateTime::currentDateTimeUtc();
    QDir root(m_plan.sessionsDirectory);
    if (!root.mkpath(QStringLiteral("."))) return fail(tr("cannot create the folder %1").arg(m_plan.sessionsDirectory));
    const QString stem = startedAt.toString(QStringLiteral("yyyyMMdd-HHmmss")) +
                         QStringLiteral("-p%1").arg(m_plan.patientId);
    QString name = stem;
    for (int n = 2; root.exists(name); ++n) name = stem + QStringLiteral("-%1").arg(n);
    m_folder = root.absoluteFilePath(name);
    try {
        m_recording = std::make_unique<devices::SessionRecording>(
            *m_replay, std::filesystem::path(m_folder.toStdString()), *m_meta);
    } catch (const std::exception& e) {
        return fail(tr("cannot record the session: %1").arg(QString::fromUtf8(e.what())));
    }
    connect(m_recording.get(), &devices::SessionRecording::recordingFailed, this, [this](const QString& message) {
        m_problem = message;
        emit problem(tr("The recording stopped: %1").arg(message));
    });

    try {
        db::Session s;
        s.patientId = m_plan.patientId;
        s.therapistId = m_repository->actor().userId;
        s.startedAt = startedAt;
        s.armSide = m_plan.side == core::ArmSide::Left ? QStringLiteral("left") : QStringLiteral("right");
        s.recordingFolder = m_folder;
        const char* source = m_plan.source == SessionSourceKind::VirtualPatient ? "virtual patient" : "replay";
        s.devices.push_back({std::nullopt, QStringLiteral("source"), QString::fromLatin1(source)});
        m_sessionId = m_repository->addSession(s);
    } catch (const std::exception& e) {
        return fail(tr("cannot store the session: %1").arg(QString::fromUtf8(e.what())));
    }

    m_feed = new LiveFeed(*m_replay, this);
    connect(m_feed, &LiveFeed::frameReady, this, [this](const ArmFrame& frame) {
        m_lastFrame = frame;
        emit frameReady(frame);
    });
    connect(m_feed, &LiveFeed::inputFlagsChanged, this, [this](quint32 flags) {
        // Shown as a device problem: only what is new since the last report.
        const quint32 fresh = flags & ~m_inputFlagsShown;
        m_inputFlagsShown |= flags;
        for (const QString& text : describeInputFlags(fresh)) emit problem(text);
    });
    connect(m_replay, &devices::SampleSource::robotSample, this, &SessionRunner::onRobotSample);
    connect(m_replay, &devices::SampleSource::armAccSample, this, &SessionRunner::onAccSample);
    connect(m_replay, &devices::SampleSource::shoulderMargSample, this, &SessionRunner::onMargSample);
    connect(m_replay, &devices::SampleSource::error, this, [this](const QString& message) { fail(message); });
    connect(m_replay, &devices::SampleSource::finished, this, [this]() {
        if (m_phase == SessionPhase::TrialRunning) endTrial(false);
    });
    m_feed->begin(*m_meta);
    m_replay->setSpeed(m_plan.speed);
    m_replay->start();
    recordEvent(0.0, "calibration_start", -1);
    setPhase(SessionPhase::Dock);
}

double SessionRunner::sourceTimeS() const { return m_lastSampleS; }

QStringList SessionRunner::describeInputFlags(quint32 flags) {
    QStringList out;
    const QString fix = tr("Check the unit's configuration, then start a new session: this recording cannot be analysed as it is.");
    if (flags & core::kInputArmAccUnit)
        out << tr("Upper-arm sensor: the accelerometer reads about 1 at rest instead of 9.81 m/s² — it streams in g, not m/s².") + QLatin1Char(' ') + fix;
    if (flags & core::kInputMargAccUnit)
        out << tr("Shoulder sensor: the accelerometer reads about 1 at rest instead of 9.81 m/s² — it streams in g, not m/s².") + QLatin1Char(' ') + fix;
    if (flags & core::kInputGyroUnit)
        out << tr("Shoulder sensor: the gyroscope reads rates no arm can reach — it streams in degrees per second, not rad/s.") + QLatin1Char(' ') + fix;
    if (flags & core::kInputMagUnit)
        out << tr("Shoulder sensor: the magnetometer does not read an Earth field of 20–70 µT — it streams in gauss or nT, not µT.") + QLatin1Char(' ') + fix;
    if (flags & core::kInputArmAccImplausible)
        out << tr("Upper-arm sensor: the accelerometer at rest does not read gravity. Check that the unit is strapped firmly and working.");
    if (flags & core::kInputMargAccImplausible)
        out << tr("Shoulder sensor: the accelerometer at rest does not read gravity. Check that the unit is strapped firmly and working.");
    if (flags & core::kInputMagImplausible)
        out << tr("Shoulder sensor: the magnetic field is outside the Earth's range (20–70 µT). Move magnets, phones and metal away from the sensor.");
    return out;
}

void SessionRunner::onRobotSample(const core::RobotSample& sample) {
    onSample(sample.t);
    if (!m_game || m_phase != SessionPhase::TrialRunning) return;
    const TrialRecord& r = m_trials[static_cast<std::size_t>(m_current - 1)];
    if (sample.t < r.interval.tStartS) return;  // the rest before this trial
    recordEvents(m_game->update(sample.t, sample.p_r_ee));
    m_progress.movementsDone = m_game->completedMovements();
    if (m_game->phase() == GamePhase::Complete) endTrial(false);
}

void SessionRunner::recordEvents(const std::vector<core::SessionEvent>& events) {
    for (const core::SessionEvent& e : events) {
        recordEvent(e.tS, std::string(core::eventKindName(e.kind)).c_str(), e.target);
        emit gameEvent(e);
    }
}

void SessionRunner::setCompensationCue(bool on) {
    if (m_game) m_game->setCompensationCue(on);
}

void SessionRunner::onAccSample(const core::AccSample& sample) {
    onSample(sample.t);
    updateStillness(sample.t, -1.0, std::abs(sample.accMPerS2.norm() - kGravity));
}

void SessionRunner::onMargSample(const core::MargSample& sample) {
    onSample(sample.t);
    updateStillness(sample.t, sample.gyrRadPerS.norm(), -1.0);
}

void SessionRunner::updateStillness(double tS, double gyroNormRadPerS, double accDeviationMPerS2) {
    m_motion.push_back({tS, gyroNormRadPerS, accDeviationMPerS2});
    while (!m_motion.empty() && m_motion.front().tS < tS - kStillWindowS) m_motion.pop_front();
    double gyro = 0.0;
    double acc = 0.0;
    for (const Motion& m : m_motion) {
        gyro = std::max(gyro, m.gyro);
        acc = std::max(acc, m.acc);
    }
    // Still: the gyroscope below ~0.05 rad/s (3°/s) and the accelerometers within
    // ~0.3 m/s² of gravity; linear between still and clearly moving (×4).
    const double g = std::clamp((gyro - 0.05) / 0.15, 0.0, 1.0);
    const double a = std::clamp((acc - 0.3) / 0.9, 0.0, 1.0);
    m_progress.stillness = 1.0 - std::max(g, a);
}

void SessionRunner::updateCalibrationPhase(double t) {
    const core::SessionMeta& meta = *m_meta;
    if (t >= meta.referencePose.tEndS || t >= m_virtualTrials.front().tStartS) {
        // Called from the sample that crossed the end: the replay stops right
        // there (it re-checks its state after every sample it emits).
        m_replay->pause();
        recordEvent(t, "calibration_end", -1);
        m_current = 1;
        setPhase(SessionPhase::ReadyForTrial);
    } else if (t >= meta.referencePose.tStartS) {
        if (m_phase != SessionPhase::ReferencePose) setPhase(SessionPhase::ReferencePose);
        m_progress.durationS = meta.referencePose.durationS();
        m_progress.elapsedS = t - meta.referencePose.tStartS;
    } else if (t > meta.margDock.tEndS) {
        if (m_phase != SessionPhase::Carry) setPhase(SessionPhase::Carry);
        m_progress.durationS = meta.referencePose.tStartS - meta.margDock.tEndS;
        m_progress.elapsedS = t - meta.margDock.tEndS;
    } else {
        m_progress.durationS = meta.margDock.durationS();
        m_progress.elapsedS = t - meta.margDock.tStartS;
    }
}

void SessionRunner::onSample(double t) {
    m_lastSampleS = std::max(m_lastSampleS, t);
    switch (m_phase) {
        case SessionPhase::Dock:
        case SessionPhase::Carry:
        case SessionPhase::ReferencePose: updateCalibrationPhase(m_lastSampleS); break;
        case SessionPhase::TrialRunning: {
            // The virtual patient's trial has ended (it rests until the next one).
            const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(m_current - 1), m_virtualTrials.size() - 1);
            if (m_plan.source == SessionSourceKind::VirtualPatient && m_lastSampleS > m_virtualTrials[k].tEndS) {
                endTrial(false);
            }
            break;
        }
        default: break;
    }
}

void SessionRunner::onTick() {
    if (m_phase == SessionPhase::Preparing && m_simulation.valid()) {
        onSimulationPoll();
        return;
    }
    if (m_phase == SessionPhase::Analysing) {
        onAnalysisPoll();
        return;
    }
    if (!m_meta) return;
    const double t = m_lastSampleS;
    m_progress.sessionTimeS = t;
    m_progress.elapsedS = t - m_phaseStartS;
    switch (m_phase) {
        case SessionPhase::Dock:
        case SessionPhase::Carry:
        case SessionPhase::ReferencePose: updateCalibrationPhase(t); break;
        case SessionPhase::TrialRunning: {
            const TrialRecord& r = m_trials[static_cast<std::size_t>(m_current - 1)];
            m_progress.movementsPlanned = m_plan.movementsPerTrial;
            m_progress.durationS = 0.0;
            m_progress.elapsedS = t - r.interval.tStartS;
            break;
        }
        default: break;
    }
    emit progressChanged(m_progress);
}

void SessionRunner::startTrial() {
    if (m_phase != SessionPhase::ReadyForTrial) return;
    TrialRecord& r = m_trials[static_cast<std::size_t>(m_current - 1)];
    const core::TimeInterval& motion =
        m_virtualTrials[std::min<std::size_t>(static_cast<std::size_t>(m_current - 1), m_virtualTrials.size() - 1)];
    // The trial starts now on the session clock; for a simulated or recorded
    // trial, where its motion starts (the replay rests in the gap before it).
    r.interval.tStartS = std::max(m_lastSampleS, motion.tStartS);
    r.interval.tEndS = r.interval.tStartS;
    m_progress = PhaseProgress{};
    m_progress.movementsPlanned = m_plan.movementsPerTrial;
    RouletteGameParams params;
    params.explicitOrder = r.targetOrder;
    params.trial = r.index;
    core::ExerciseInfo exercise = m_meta->exercise ? *m_meta->exercise : defaultExercise(m_plan.movementsPerTrial);
    exercise.movements = m_plan.movementsPerTrial;
    try {
        m_game = std::make_unique<RouletteGame>(exercise, params);
    } catch (const std::exception& e) {
        return fail(tr("the roulette cannot be set up: %1").arg(QString::fromUtf8(e.what())));
    }
    emit gameChanged(m_game.get());
    setPhase(SessionPhase::TrialRunning);
    recordEvents(m_game->start(r.interval.tStartS));
    m_phaseStartS = r.interval.tStartS;
    m_replay->resume();
}

void SessionRunner::pause() {
    if (m_phase != SessionPhase::TrialRunning) return;
    m_replay->pause();
    recordEvents(m_game->pause(m_lastSampleS));
    setPhase(SessionPhase::TrialPaused);
}

void SessionRunner::resume() {
    if (m_phase != SessionPhase::TrialPaused) return;
    recordEvents(m_game->resume(m_lastSampleS));
    setPhase(SessionPhase::TrialRunning);
    m_replay->resume();
}

void SessionRunner::endTrial(bool aborted) {
    TrialRecord& r = m_trials[static_cast<std::size_t>(m_current - 1)];
    m_replay->pause();
    r.interval.tEndS = std::max(r.interval.tStartS, m_lastSampleS);
    r.aborted = aborted;
    // The game wrote trial_end when the last box was delivered; an abort or a
    // trial that ran out of motion ends here.
    if (aborted) {
        recordEvents(m_game->abort(r.interval.tEndS));
    } else if (m_game->phase() != GamePhase::Complete) {
        recordEvent(r.interval.tEndS, "trial_end", -1);
    }
    startAnalysis(static_cast<std::size_t>(m_current - 1));
}

void SessionRunner::startAnalysis(std::size_t trial) {
    m_analysing = trial;
    TrialAnalysisRequest request;
    request.sessionDir = std::filesystem::path(m_folder.toStdString());
    request.trial = m_trials[trial].interval;
    request.compensation = m_plan.compensation;
    request.trialIndex = m_trials[trial].index;
    m_analysis = std::async(std::launch::async, [request]() { return analyseTrial(request); });
    setPhase(SessionPhase::Analysing);
}

void SessionRunner::onAnalysisPoll() {
    if (!ready(m_analysis)) return;
    TrialRecord& r = m_trials[m_analysing];
    try {
        r.analysis = m_analysis.get();
    } catch (const std::exception& e) {
        r.analysisError = QString::fromUtf8(e.what());
        qCWarning(lcRunner) << "trial" << r.index << "analysis failed:" << r.analysisError;
    }
    storeTrial(r);
    emit trialStored(r);
    if (r.aborted || m_abortAfterAnalysis) {
        m_abortAfterAnalysis = false;
        if (m_replay) m_replay->stop();
        if (m_feed) m_feed->end();
        finishRecording();
        m_tick.stop();
        setPhase(SessionPhase::Aborted);
    } else {
        setPhase(SessionPhase::TrialSummary);
    }
}

void SessionRunner::storeTrial(TrialRecord& r) {
    try {
        db::Trial t;
        t.sessionId = m_sessionId;
        t.trialIndex = r.index;
        t.trunkRestraint = r.trunkRestraint;
        t.exerciseKind = QStringLiteral("roulette");
        t.plannedMovements = m_plan.movementsPerTrial;
        t.status = r.aborted ? QStringLiteral("aborted") : QStringLiteral("complete");
        r.trialId = m_repository->addTrial(t);
        if (r.analysis) m_repository->storeTrialResults(r.trialId, r.analysis->results);
    } catch (const std::exception& e) {
        const QString message = tr("cannot store trial %1: %2").arg(r.index).arg(QString::fromUtf8(e.what()));
        m_problem = message;
        emit problem(message);
    }
}

void SessionRunner::nextTrial() {
    if (m_phase != SessionPhase::TrialSummary) return;
    if (m_current < static_cast<int>(m_trials.size())) {
        ++m_current;
        setPhase(SessionPhase::ReadyForTrial);
    } else {
        finishSession();
    }
}

void SessionRunner::finishSession() {
    if (m_phase != SessionPhase::TrialSummary && m_phase != SessionPhase::ReadyForTrial) return;
    m_tick.stop();
    if (m_replay) m_replay->stop();
    if (m_feed) m_feed->end();
    finishRecording();
    setPhase(SessionPhase::Finished);
}

void SessionRunner::abort() {
    // Synchronous: when abort() returns the trial is stored (as aborted) and
    // the recording finished, so a log-out right after it loses nothing.
    switch (m_phase) {
        case SessionPhase::TrialRunning:
        case SessionPhase::TrialPaused:
            endTrial(true);  // starts the analysis of what was done
            [[fallthrough]];
        case SessionPhase::Analysing:
            m_abortAfterAnalysis = true;
            if (m_analysis.valid()) m_analysis.wait();
            onAnalysisPoll();  // stores the trial, then Aborted
            return;
        default: break;
    }
    if (!isActive()) return;
    m_tick.stop();
    if (m_simulation.valid()) m_simulation.wait();
    if (m_replay) m_replay->stop();
    if (m_feed) m_feed->end();
    finishRecording();
    setPhase(SessionPhase::Aborted);
}

void SessionRunner::recordEvent(double tS, const char* kind, int target) {
    if (!m_recording || m_recording->isFinished()) return;
    // Events never go back in time, even when a sample of another stream was
    // later than the one that caused this event.
    m_lastEventS = std::max(m_lastEventS, tS);
    const int trial = std::max(1, m_current);
    try {
        if (!m_recording->appendEvent(m_lastEventS, QString::fromLatin1(kind), target, trial)) {
            qCWarning(lcRunner) << "event not recorded:" << kind << m_recording->errorString();
        }
    } catch (const std::invalid_argument& e) {
        qCWarning(lcRunner) << "event not recorded:" << kind << e.what();
    }
}

void SessionRunner::finishRecording() {
    if (m_recording && !m_recording->isFinished()) m_recording->finish();
}

}  // namespace armrehab::ui
