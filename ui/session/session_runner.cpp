// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/session/session_runner.h"

#include "core/reconstruction/input_check.h"
#include "core/session/session_io.h"
#include "core/simulation/scenario.h"
#include "db/repository.h"
#include "db/sensor_store.h"
#include "devices/device_manager.h"
#include "devices/live_session.h"
#include "devices/recording/session_recording.h"
#include "devices/sources/session_replay_source.h"
#include "ui/game/roulette_game.h"
#include "ui/calibration/calibration_wizard_logic.h"
#include "ui/live/live_feed.h"
#include "ui/session/scripted_session_source.h"
#include "ui/session/virtual_session.h"

#include <QDir>
#include <QHostInfo>
#include <QJsonArray>
#include <QJsonObject>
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

/// The roulette when a recording has no `exercise`: the paper's layout.
core::ExerciseInfo defaultExercise(int movements) {
    core::ExerciseInfo e;
    e.center_r = Eigen::Vector3d(0.0, 0.45, 0.10);
    e.radiusM = 0.18;
    e.targets = 8;
    e.movements = movements;
    return e;
}

/// The wizard's set-up for a session's nominal facts and the patient's record.
calibration::CalibrationSetup calibrationSetup(const core::SessionMeta& nominal, const SessionPlan& plan,
                                               const CalibrationPose& pose, bool robot) {
    calibration::CalibrationSetup setup;
    setup.nominal = nominal;
    setup.nominal.side = plan.side;
    setup.R_P_m = pose.R_P_m;
    setup.R_r_P = pose.R_r_P;
    setup.previousUpperArmM = plan.upperArmLengthM;
    setup.previousForearmM = plan.forearmLengthM;
    setup.robotExpected = robot;
    return setup;
}

}  // namespace

VirtualSensorErrors virtualSensorErrors() {
    // A unit near a phone or a watch strap: ~25 µT of hard iron, ±12 % soft
    // iron along tilted axes, a gyroscope bias of about 1.5 °/s.
    VirtualSensorErrors e;
    e.magHardIronUT = Eigen::Vector3d(14.0, -9.0, 22.0);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Vector3d k(1.12, 0.93, 1.0 / (1.12 * 0.93));
    e.magSoftIronDistortion = R * k.asDiagonal() * R.transpose();
    e.gyroBiasRadPerS = Eigen::Vector3d(0.021, -0.014, 0.008);
    return e;
}

core::sim::Scenario virtualPatientScenario(const SessionPlan& plan) {
    // The patient's own body, realistic sensors, a moderate pace; the MARG is
    // first turned by hand (the wizard's magnetometer step) and rests on the
    // dock long enough for the gyroscope and dock steps.
    core::sim::Scenario s;
    s.name = "session";
    s.seed = plan.seed;
    s.side = plan.side;
    s.upperArmLengthM = plan.upperArmLengthM;
    s.forearmLengthM = plan.forearmLengthM;
    s.exercise.movements = plan.movementsPerTrial;
    // Sensor noise as in the wizard's tests (Shimmer3-like).
    s.marg.gyrNoiseRadPerS = 0.005;
    s.marg.accNoiseMPerS2 = 0.03;
    s.marg.magNoiseUT = 0.4;
    s.armAcc.noiseMPerS2 = 0.03;
    s.robot.positionNoiseM = 0.0003;
    s.timeline.magRotationS = 20.0;
    s.timeline.dockS = 7.0;
    if (plan.virtualSensorErrors) {
        const VirtualSensorErrors e = virtualSensorErrors();
        s.marg.magBiasUT = e.magHardIronUT;
        s.marg.magSoftIronDistortion = e.magSoftIronDistortion;
        s.marg.gyrBiasRadPerS = e.gyroBiasRadPerS;
    }
    return s;
}

const char* phaseName(SessionPhase phase) {
    switch (phase) {
        case SessionPhase::Idle: return "idle";
        case SessionPhase::Preparing: return "preparing";
        case SessionPhase::Calibrating: return "calibrating";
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
    m_live.reset();  // finishes the devices' recording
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

void SessionRunner::pauseSource() {
    if (m_replay) m_replay->pause();
    if (m_scripted) m_scripted->pause();
    // Devices go on streaming (and recording): the trial's interval says what belongs to it.
}

void SessionRunner::resumeSource() {
    if (m_replay) m_replay->resume();
    if (m_scripted) m_scripted->resume();
}

void SessionRunner::stopSource() {
    if (m_replay) m_replay->stop();
    if (m_scripted) m_scripted->stop();
    if (m_pairingManager) m_pairingManager->stopAll();
    if (m_live) m_live->stop();  // finishes the devices' recording
}

void SessionRunner::fail(const QString& message) {
    qCWarning(lcRunner) << "session failed:" << message;
    m_problem = message;
    m_tick.stop();
    stopSource();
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
    m_live.reset();
    delete m_replay;
    m_replay = nullptr;
    delete m_scripted;
    m_scripted = nullptr;
    m_source = nullptr;
    m_wizard.reset();
    m_pairing.reset();
    m_pairingManager.reset();
    m_nominal.reset();
    m_calibrationSamples = {};
    m_wizardCalibrated = false;
    m_autoCalibrate = false;
    m_trialOffsetS = 0.0;
    m_shoulderSensorId.reset();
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
    m_store = std::make_unique<db::SensorStore>(m_repository->database(), m_repository->actor());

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
            m_source = m_replay;
            if (m_trials.size() > 1) m_trials.resize(1);  // a recording holds what it holds
            beginPlayback();
            break;
        }
        case SessionSourceKind::Devices: {
            core::SessionMeta nominal;
            CalibrationPose pose;
            if (plan.nominalMeta) {
                nominal = *plan.nominalMeta;
            } else {
                // The default patient's mounting, dock and reference posture (one short simulation).
                core::sim::Scenario sc = virtualPatientScenario(plan);
                sc.exercise.movements = 1;
                try {
                    nominal = core::sim::simulate(sc).session.meta;
                } catch (const std::exception& e) {
                    return fail(tr("the nominal session facts could not be computed: %1").arg(QString::fromUtf8(e.what())));
                }
                pose.R_P_m = sc.marg.R_P_m;
            }
            nominal.upperArmLengthM = plan.upperArmLengthM;
            nominal.forearmLengthM = plan.forearmLengthM;
            m_pairingManager = std::make_unique<devices::DeviceManager>();
            if (plan.deviceClock) m_pairingManager->setSessionClock(plan.deviceClock);
            m_pairing = std::make_unique<calibration::PairingLogic>(*m_pairingManager);
            for (const QString& port : plan.serialPorts) m_pairing->addSerialPath(port);
            m_pairing->setStore(m_store.get(), plan.workstation);
            QString robot = plan.robotEndpoint;
            if (robot.isEmpty()) {
                try {
                    const QString ws = plan.workstation.isEmpty() ? QHostInfo::localHostName() : plan.workstation;
                    for (const auto& p : m_store->pairings(ws))
                        if (p.bodySite == QLatin1String("robot")) {
                            robot = p.sensor.serial;
                            break;
                        }
                } catch (const std::exception&) {
                    // Only the suggestion is lost.
                }
            }
            m_pairing->setRobotEndpoint(robot);
            beginCalibration(nominal, pose);
            break;
        }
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
    m_scripted = new ScriptedSessionSource(m_virtual->session, this);
    m_scripted->setSpeed(m_plan.speed);
    m_source = m_scripted;
    const core::SessionMeta nominal = m_virtual->session.meta;
    if (!openSessionRecord(QStringLiteral("virtual patient"))) return;
    if (!recordFrom(*m_scripted, nominal)) return;
    const core::sim::Scenario sc = virtualPatientScenario(m_plan);
    CalibrationPose pose;
    pose.R_P_m = sc.marg.R_P_m;
    pose.R_r_P = Eigen::AngleAxisd(sc.patientYawRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    connectSource(m_scripted);
    beginCalibration(nominal, pose);
    m_scripted->start();
    recordEvent(0.0, "calibration_start", -1);
    onWizardStep(m_wizard->step());
}

bool SessionRunner::openSessionRecord(const QString& sourceName) {
    // A new folder for the recording: <sessions>/<UTC start>-p<patient id>.
    const QDateTime startedAt = QDateTime::currentDateTimeUtc();
    QDir root(m_plan.sessionsDirectory);
    if (!root.mkpath(QStringLiteral("."))) {
        fail(tr("cannot create the folder %1").arg(m_plan.sessionsDirectory));
        return false;
    }
    const QString stem = startedAt.toString(QStringLiteral("yyyyMMdd-HHmmss")) +
                         QStringLiteral("-p%1").arg(m_plan.patientId);
    QString name = stem;
    for (int n = 2; root.exists(name); ++n) name = stem + QStringLiteral("-%1").arg(n);
    m_folder = root.absoluteFilePath(name);
    try {
        db::Session s;
        s.patientId = m_plan.patientId;
        s.therapistId = m_repository->actor().userId;
        s.startedAt = startedAt;
        s.armSide = m_plan.side == core::ArmSide::Left ? QStringLiteral("left") : QStringLiteral("right");
        s.recordingFolder = m_folder;
        s.devices.push_back({std::nullopt, QStringLiteral("source"), sourceName});
        if (m_pairing) {
            for (auto role : {devices::ShimmerRole::UpperArm, devices::ShimmerRole::Shoulder})
                s.devices.push_back({m_pairing->sensorId(role),
                                     role == devices::ShimmerRole::UpperArm ? QStringLiteral("upper_arm") : QStringLiteral("shoulder"),
                                     m_pairing->assigned(role)});
            if (!m_pairing->robotEndpoint().isEmpty())
                s.devices.push_back({std::nullopt, QStringLiteral("robot"), m_pairing->robotEndpoint()});
        }
        m_sessionId = m_repository->addSession(s);
    } catch (const std::exception& e) {
        fail(tr("cannot store the session: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    return true;
}

void SessionRunner::connectSource(devices::SampleSource* source) {
    connect(source, &devices::SampleSource::robotSample, this, &SessionRunner::onRobotSample);
    connect(source, &devices::SampleSource::armAccSample, this, &SessionRunner::onAccSample);
    connect(source, &devices::SampleSource::shoulderMargSample, this, &SessionRunner::onMargSample);
    connect(source, &devices::SampleSource::error, this, [this](const QString& message) {
        // A live link's problem is not fatal (it reconnects); a replay's is.
        if (m_live) emit problem(message);
        else fail(message);
    });
    connect(source, &devices::SampleSource::finished, this, [this]() {
        if (m_phase == SessionPhase::TrialRunning) endTrial(false);
    });
}

void SessionRunner::beginCalibration(const core::SessionMeta& nominal, const CalibrationPose& pose) {
    m_nominal = nominal;
    const bool robot = m_plan.source == SessionSourceKind::VirtualPatient || !m_pairing->robotEndpoint().isEmpty();
    m_wizard = std::make_unique<calibration::CalibrationWizardLogic>(calibrationSetup(nominal, m_plan, pose, robot));
    connect(m_wizard.get(), &calibration::CalibrationWizardLogic::stepChanged, this, &SessionRunner::onWizardStep);
    if (m_source) m_wizard->attach(m_source);
    if (m_plan.source == SessionSourceKind::VirtualPatient) {
        // The virtual patient's shoulder unit is one virtual sensor: its self-checks are remembered too.
        try {
            m_shoulderSensorId = m_store->upsertSensor(QStringLiteral("shimmer3"), QStringLiteral("virtual-patient:shoulder"),
                                                       tr("virtual patient (shoulder)"));
        } catch (const std::exception& e) {
            qCWarning(lcRunner) << "virtual sensor not stored:" << e.what();
        }
    }
    offerStoredSelfChecks();
    setPhase(SessionPhase::Calibrating);
    emit calibrationStarted();
}

void SessionRunner::onWizardStep(calibration::WizardStep step) {
    using calibration::WizardStep;
    if (m_phase != SessionPhase::Calibrating) return;
    if (m_plan.source == SessionSourceKind::Devices) {
        if (step != WizardStep::Pairing && !m_live) startDevices();
        return;
    }
    if (!m_scripted || !m_nominal) return;
    // The virtual patient does what the step asks the therapist for: the unit at
    // rest on the dock, turned by hand, docked, strapped on, the reference pose.
    const core::SessionMeta& m = m_virtual->session.meta;
    const double dock0 = m.margDock.tStartS + 0.3, dock1 = m.margDock.tEndS - 0.05;
    const double ref0 = m.referencePose.tStartS, ref1 = m.referencePose.tEndS - 0.05;
    const double settle0 = std::max(m.margDock.tEndS, ref0 - 2.0);
    switch (step) {
        case WizardStep::Pairing:
        case WizardStep::GyroBias:
        case WizardStep::Dock: m_scripted->play(dock0, dock0, dock1); break;
        case WizardStep::MagCalibration: {
            const core::TimeInterval rot = m.magRotation.value_or(core::TimeInterval{0.0, m.margDock.tStartS});
            m_scripted->play(rot.tStartS, rot.tStartS, rot.tEndS);
            break;
        }
        case WizardStep::Placement:
            // The unit is carried from the dock to the shoulder, then the patient sits still.
            m_scripted->play(m.margDock.tEndS, settle0, ref0 - 0.05);
            break;
        case WizardStep::SegmentLengths:
        case WizardStep::Summary:
            if (m_scripted->positionS() < settle0 || m_scripted->positionS() > ref0) m_scripted->play(settle0, settle0, ref0 - 0.05);
            break;
        case WizardStep::ReferencePose: {
            // Straight on from the carry or the sitting still, without a jump
            // (the reconstruction bridges the dock to the reference pose with
            // the gyroscope: the unit's orientation must be continuous).
            const double p = m_scripted->positionS();
            if (p >= m.margDock.tEndS && p < ref0) m_scripted->continueInto(ref0, ref1);
            else m_scripted->play(ref0, ref0, ref1);
            break;
        }
    }
}

void SessionRunner::startDevices() {
    // The pairing's units, now connected by the session's own link set-up.
    m_pairing->remember();
    m_shoulderSensorId = m_pairing->sensorId(devices::ShimmerRole::Shoulder);
    m_wizard->setRobotExpected(!m_pairing->robotEndpoint().isEmpty());
    if (!openSessionRecord(QStringLiteral("devices"))) return;
    devices::LiveSessionSetup setup;
    setup.upperArm = m_pairing->assigned(devices::ShimmerRole::UpperArm);
    setup.shoulder = m_pairing->assigned(devices::ShimmerRole::Shoulder);
    setup.robot = m_pairing->robotEndpoint();
    setup.meta = *m_nominal;
    setup.recordingDir = std::filesystem::path(m_folder.toStdString());
    setup.clock = m_plan.deviceClock;
    m_pairingManager->stopAll();
    m_live = std::make_unique<devices::LiveSessionThread>(setup);
    devices::LiveSession* live = m_live->session();
    m_source = live;
    connectSource(live);
    m_wizard->attach(live);
    connect(live, &devices::LiveSession::deviceFailed, this,
            [this](devices::DeviceLinkSnapshot::Device, const QString& message) { emit problem(message); });
    connect(live, &devices::LiveSession::problem, this, &SessionRunner::problem);
    connect(live, &devices::LiveSession::recordingFailed, this, [this](const QString& message) {
        m_problem = message;
        emit problem(tr("The recording stopped: %1").arg(message));
    });
    // The stored self-checks of the unit now known to be on the shoulder.
    offerStoredSelfChecks();
    m_live->start();
}

void SessionRunner::bufferForCalibration(const core::RobotSample* r, const core::AccSample* a, const core::MargSample* m) {
    if (m_phase != SessionPhase::Calibrating) return;
    if (r) m_calibrationSamples.robot.push_back(*r);
    if (a) m_calibrationSamples.armAcc.push_back(*a);
    if (m) m_calibrationSamples.shoulderMarg.push_back(*m);
}

bool SessionRunner::acceptCalibration(QString* why) {
    const auto refuse = [&](const QString& reason) {
        if (why) *why = reason;
        if (m_scripted && m_scripted->isPaused()) {
            // The virtual patient goes back to what the wizard's step asks.
            m_scripted->resume();
            onWizardStep(m_wizard->step());
        }
        return false;
    };
    if (m_phase != SessionPhase::Calibrating || !m_wizard || !m_nominal) return refuse(tr("no calibration is running"));
    const calibration::CalibrationOutcome o = m_wizard->outcome();
    if (!o.complete) {
        QStringList missing;
        if (!o.selfChecksReused && !o.gyroBiasRadPerS) missing << calibration::stepTitle(calibration::WizardStep::GyroBias);
        if (!o.selfChecksReused && !o.magFit) missing << calibration::stepTitle(calibration::WizardStep::MagCalibration);
        if (!o.margDock) missing << calibration::stepTitle(calibration::WizardStep::Dock);
        if (!o.referencePose) missing << calibration::stepTitle(calibration::WizardStep::ReferencePose);
        if (missing.isEmpty()) missing << calibration::stepTitle(calibration::WizardStep::SegmentLengths);
        return refuse(tr("the calibration is not complete: %1").arg(missing.join(QStringLiteral(", "))));
    }
    core::SessionMeta meta = o.applyTo(*m_nominal);
    // Where the trials go on the session clock: the virtual patient goes on
    // from its first trial (moved onto the session clock with it); devices from now.
    double trialOffset = 0.0;
    if (m_scripted) {
        m_scripted->play(m_virtualTrials.front().tStartS - 0.3);
        m_scripted->pause();
        trialOffset = m_scripted->offsetS();
    }
    if (meta.exercise) meta.exercise->startS = m_scripted ? meta.exercise->startS + trialOffset : m_lastSampleS;
    // meta.json of the recording: the wizard's intervals are on its clock.
    try {
        if (m_recording) m_recording->updateMeta(meta);
    } catch (const std::exception& e) {
        return refuse(tr("cannot write the session's meta.json: %1").arg(QString::fromUtf8(e.what())));
    }
    if (m_live) {
        QString error;
        if (!m_live->updateMeta(meta, &error)) return refuse(tr("cannot write the session's meta.json: %1").arg(error));
    }
    // The self-checks per sensor (reusable for days), the lengths on the patient.
    try {
        if (m_shoulderSensorId && !o.selfChecksReused && o.magFit && o.gyroBiasRadPerS)
            m_store->addCalibration(*m_shoulderSensorId, QStringLiteral("marg_self_check"), m_wizard->selfCheckJson());
        if (o.armAccOffsetMPerS2 && o.armAccScale && m_pairing) {
            if (const auto id = m_pairing->sensorId(devices::ShimmerRole::UpperArm)) {
                const auto vec = [](const Eigen::Vector3d& v) { return QJsonArray{v.x(), v.y(), v.z()}; };
                m_store->addCalibration(*id, QStringLiteral("acc_six_position"),
                                        QJsonObject{{QStringLiteral("acc_offset_m_s2"), vec(*o.armAccOffsetMPerS2)},
                                                    {QStringLiteral("acc_scale"), vec(*o.armAccScale)}});
            }
        }
        db::Patient p = m_repository->patient(m_plan.patientId);
        if (p.upperArmLengthM != o.upperArmLengthM || p.forearmLengthM != o.forearmLengthM) {
            p.upperArmLengthM = o.upperArmLengthM;
            p.forearmLengthM = o.forearmLengthM;
            m_repository->updatePatient(p);
        }
    } catch (const std::exception& e) {
        emit problem(tr("The calibration is used but could not be stored: %1").arg(QString::fromUtf8(e.what())));
    }
    m_meta = meta;
    m_plan.upperArmLengthM = o.upperArmLengthM;
    m_plan.forearmLengthM = o.forearmLengthM;
    m_wizardCalibrated = true;
    if (m_scripted) m_scripted->setMeta(meta);
    startLiveFeed();
    recordEvent(m_lastSampleS, "calibration_end", -1);
    if (m_scripted) {
        m_trialOffsetS = trialOffset;
        for (core::TimeInterval& t : m_virtualTrials) {
            t.tStartS += m_trialOffsetS;
            t.tEndS += m_trialOffsetS;
        }
    } else {
        m_virtualTrials = {core::TimeInterval{m_lastSampleS, std::numeric_limits<double>::infinity()}};
    }
    m_calibrationSamples = {};
    m_current = 1;
    setPhase(SessionPhase::ReadyForTrial);
    return true;
}

void SessionRunner::calibrateAutomatically() {
    const bool early = m_phase == SessionPhase::Preparing || m_phase == SessionPhase::Calibrating;
    if (!early || m_plan.source != SessionSourceKind::VirtualPatient) return;
    m_autoCalibrate = true;
    m_autoStepStartS = m_lastSampleS;
}

void SessionRunner::autoCalibrationTick() {
    using calibration::WizardStep;
    const WizardStep step = m_wizard->step();
    if (step == WizardStep::Summary) {
        m_autoCalibrate = false;
        QString why;
        if (!acceptCalibration(&why)) fail(why);
        return;
    }
    const double dwell = step == WizardStep::MagCalibration && !m_wizard->usingStoredSelfChecks() ? 20.0
                         : step == WizardStep::Placement                                       ? 4.5
                                                                                               : 0.0;
    if (!m_wizard->canAdvance() || m_lastSampleS < m_autoStepStartS + dwell) return;
    m_autoStepStartS = m_lastSampleS;
    m_wizard->setStep(static_cast<WizardStep>(static_cast<int>(step) + 1));
}

void SessionRunner::startLiveFeed() {
    // The display follows the source's own clock, read continuously (#10).
    m_feed = new LiveFeed(*m_source, [this] { return sessionClockS(); }, this);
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
    m_feed->begin(*m_meta);
    // What the wizard saw (the calibration) goes first.
    if (!m_calibrationSamples.robot.empty() || !m_calibrationSamples.shoulderMarg.empty())
        m_feed->addSamples(m_calibrationSamples);
}

void SessionRunner::beginPlayback() {
    m_meta = m_replay->meta();
    if (!m_meta) return fail(tr("the source has no session facts (meta.json)"));
    const double start = m_meta->exercise ? m_meta->exercise->startS : m_meta->referencePose.tEndS;
    m_virtualTrials = {core::TimeInterval{start, std::numeric_limits<double>::infinity()}};
    if (!openSessionRecord(QStringLiteral("replay"))) return;
    if (!recordFrom(*m_replay, *m_meta)) return;
    startLiveFeed();
    connectSource(m_replay);
    m_replay->setSpeed(m_plan.speed);
    m_replay->start();
    recordEvent(0.0, "calibration_start", -1);
    setPhase(SessionPhase::Dock);
}

double SessionRunner::sourceTimeS() const { return m_lastSampleS; }

double SessionRunner::sessionClockS() const {
    if (m_scripted != nullptr && m_source == m_scripted) return m_scripted->clockS();
    if (m_replay != nullptr && m_source == m_replay) return m_replay->positionS();
    if (m_live) return m_live->sessionTimeS();
    return m_lastSampleS;  // (no source: the feed is not running)
}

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
    bufferForCalibration(&sample, nullptr, nullptr);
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
    bufferForCalibration(nullptr, &sample, nullptr);
    onSample(sample.t);
    updateStillness(sample.t, -1.0, std::abs(sample.accMPerS2.norm() - kGravity));
}

void SessionRunner::onMargSample(const core::MargSample& sample) {
    bufferForCalibration(nullptr, nullptr, &sample);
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
    if (m_phase == SessionPhase::Calibrating) {
        if (m_autoCalibrate) autoCalibrationTick();
        if (m_phase != SessionPhase::Calibrating) return;
        m_progress.sessionTimeS = m_lastSampleS;
        emit progressChanged(m_progress);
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
    resumeSource();
}

void SessionRunner::pause() {
    if (m_phase != SessionPhase::TrialRunning) return;
    pauseSource();
    recordEvents(m_game->pause(m_lastSampleS));
    setPhase(SessionPhase::TrialPaused);
}

void SessionRunner::resume() {
    if (m_phase != SessionPhase::TrialPaused) return;
    recordEvents(m_game->resume(m_lastSampleS));
    setPhase(SessionPhase::TrialRunning);
    resumeSource();
}

void SessionRunner::endTrial(bool aborted) {
    TrialRecord& r = m_trials[static_cast<std::size_t>(m_current - 1)];
    pauseSource();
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
        stopSource();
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
    stopSource();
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
    stopSource();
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

bool SessionRunner::recordFrom(devices::SampleSource& source, const core::SessionMeta& meta) {
    // The recording of a source the runner plays (virtual patient, replay);
    // devices are recorded by their LiveSession.
    try {
        m_recording =
            std::make_unique<devices::SessionRecording>(source, std::filesystem::path(m_folder.toStdString()), meta);
    } catch (const std::exception& e) {
        fail(tr("cannot record the session: %1").arg(QString::fromUtf8(e.what())));
        return false;
    }
    connect(m_recording.get(), &devices::SessionRecording::recordingFailed, this, [this](const QString& message) {
        m_problem = message;
        emit problem(tr("The recording stopped: %1").arg(message));
    });
    return true;
}

void SessionRunner::offerStoredSelfChecks() {
    // The shoulder unit's last self-checks (gyroscope bias, magnetometer fit),
    // if recent enough, offered to the wizard for reuse.
    if (!m_shoulderSensorId || !m_wizard) return;
    try {
        const auto stored = m_store->latestCalibration(*m_shoulderSensorId, QStringLiteral("marg_self_check"),
                                                       m_plan.selfCheckMaxAgeDays);
        if (stored) {
            if (const auto info = calibration::CalibrationWizardLogic::selfCheckFromJson(stored->data))
                m_wizard->offerStoredSelfChecks(*info, stored->performedAt);
        }
    } catch (const std::exception& e) {
        qCWarning(lcRunner) << "stored self-checks not read:" << e.what();
    }
}

}  // namespace armrehab::ui
