// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/live_session.h"

#include "devices/recording/session_recorder.h"
#include "devices/robot/robot_protocol.h"

#include <chrono>
#include <stdexcept>
#include <utility>

namespace armrehab::devices {
namespace {

std::size_t slot(DeviceLinkSnapshot::Device d) { return static_cast<std::size_t>(d); }

DeviceLinkSnapshot::Device deviceOf(ShimmerRole role) {
    return role == ShimmerRole::UpperArm ? DeviceLinkSnapshot::Device::UpperArm : DeviceLinkSnapshot::Device::Shoulder;
}

std::int64_t steadyNowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The system clock (ns since 1970) and the steady clock (ns) at one instant:
/// the system clock read between two steady reads less than 20 µs apart (a
/// thread preempted between the reads tries again), the steady time their midpoint.
std::pair<std::int64_t, std::int64_t> systemAndSteadyNowNs() {
    std::pair<std::int64_t, std::int64_t> best{0, 0};
    std::int64_t bestWidth = -1;
    for (int attempt = 0; attempt < 8; ++attempt) {
        const std::int64_t a = steadyNowNs();
        const std::int64_t sys =
            std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
        const std::int64_t b = steadyNowNs();
        if (bestWidth < 0 || b - a < bestWidth) bestWidth = b - a, best = {sys, a + (b - a) / 2};
        if (bestWidth < 20000) break;
    }
    return best;
}

/// Session time at steady instant `steadyNs` when session time 0 is `epochMs` on the system clock.
double sessionTimeAt(std::int64_t epochMs, std::int64_t steadyNs) {
    const auto [sysNs, nowNs] = systemAndSteadyNowNs();
    return static_cast<double>(sysNs - epochMs * 1000000 - (nowNs - steadyNs)) * 1e-9;
}

}  // namespace

const char* deviceName(DeviceLinkSnapshot::Device device) {
    switch (device) {
    case DeviceLinkSnapshot::Device::UpperArm: return "upper-arm sensor";
    case DeviceLinkSnapshot::Device::Shoulder: return "shoulder sensor";
    case DeviceLinkSnapshot::Device::Robot: return "robot";
    }
    return "device";
}

const char* statusName(DeviceLinkSnapshot::Status status) {
    switch (status) {
    case DeviceLinkSnapshot::Status::Connecting: return "connecting";
    case DeviceLinkSnapshot::Status::Streaming: return "streaming";
    case DeviceLinkSnapshot::Status::Reconnecting: return "reconnecting";
    case DeviceLinkSnapshot::Status::Failed: return "failed";
    case DeviceLinkSnapshot::Status::Stopped: return "stopped";
    }
    return "unknown";
}

LiveSession::LiveSession(LiveSessionSetup setup, QObject* parent) : SampleSource(parent), m_setup(std::move(setup)) {
    qRegisterMetaType<LiveSessionSnapshot>();
    qRegisterMetaType<DeviceLinkSnapshot::Device>();
    m_snapshotTimer.setParent(this);  // moves with the session to its thread
    m_snapshotTimer.setInterval(std::max(20, m_setup.snapshotPeriodMs));
    connect(&m_snapshotTimer, &QTimer::timeout, this, &LiveSession::emitSnapshot);
}

LiveSession::~LiveSession() {
    m_snapshotTimer.setParent(nullptr);  // a member: not deleted by the QObject tree
    try {
        stop();
    } catch (const std::exception&) {
        // stop() reports through problem(); nothing may leave a destructor.
    }
}

double LiveSession::sessionTimeS() const {
    if (m_setup.clock) {
        const LiveDeviceSource* src = m_clockSource.load();
        return src ? src->sessionTimeS() : m_setup.startTimeS;
    }
    const std::int64_t origin = m_originNs.load();
    return m_startTimeS.load() + (origin != 0 ? static_cast<double>(steadyNowNs() - origin) * 1e-9 : 0.0);
}

void LiveSession::fail(const QString& message) {
    m_error = message;
    emit error(message);
}

bool LiveSession::startSession() {
    if (m_running) return true;
    m_error.clear();
    if (m_setup.upperArm.isEmpty() && m_setup.shoulder.isEmpty() && m_setup.robot.isEmpty()) {
        fail(tr("No device is assigned: pair the sensors and the robot first, or use the virtual patient."));
        return false;
    }
    m_recording.reset();
    m_clockSource.store(nullptr);
    m_source.reset();
    m_manager = std::make_unique<DeviceManager>();
    m_manager->setBatteryPollMs(m_setup.batteryPollMs);
    for (const auto& [role, target] : {std::pair{ShimmerRole::UpperArm, m_setup.upperArm}, std::pair{ShimmerRole::Shoulder, m_setup.shoulder}}) {
        if (target.isEmpty()) continue;
        m_manager->assign(role, target, m_setup.shimmer);
        ShimmerDriver* d = m_manager->driver(role);
        connect(d, &ShimmerDriver::stateChanged, this, [this, d, role, target = target](ShimmerDriver::State st) {
            if (st != ShimmerDriver::State::Failed) return;
            const auto device = deviceOf(role);
            emit deviceFailed(device, QStringLiteral("%1 %2: %3").arg(QLatin1String(deviceName(device)), target, d->lastError()));
        });
    }
    if (!m_setup.robot.isEmpty()) {
        try {
            m_manager->assignRobot(robotLinkParamsFor(m_setup.robot));
        } catch (const std::exception& e) {
            m_manager.reset();
            fail(tr("robot %1: %2").arg(m_setup.robot, QString::fromStdString(e.what())));
            return false;
        }
        connect(m_manager->robotLink(), &RobotLink::eventFailed, this, [this](quint32 seq) {
            emit problem(tr("robot: event %1 was not acknowledged after %2 tries").arg(seq).arg(m_manager->robotLink()->params().eventRetries + 1));
        });
    }
    m_source = std::make_unique<LiveDeviceSource>(*m_manager);
    m_source->setMeta(m_setup.meta);
    // With a shared epoch the start time is read now (close to the clock's
    // origin, taken in src->start()), then refined to that origin below.
    const bool onEpoch = m_setup.epochMs.has_value() && !m_setup.clock;
    m_startTimeS.store(onEpoch ? sessionTimeAt(*m_setup.epochMs, steadyNowNs()) : m_setup.startTimeS);
    m_source->setStartTimeS(m_startTimeS.load());
    if (m_setup.clock) m_source->setClock(m_setup.clock);
    m_clockSource.store(m_source.get());
    std::fill(std::begin(m_lastSampleS), std::end(m_lastSampleS), -1.0);
    m_lastEventS = -1e300;
    LiveDeviceSource* src = m_source.get();
    connect(src, &SampleSource::robotSample, this, [this](const core::RobotSample& s) {
        m_lastSampleS[slot(DeviceLinkSnapshot::Device::Robot)] = s.t;
        emit robotSample(s);
    });
    connect(src, &SampleSource::armAccSample, this, [this](const core::AccSample& s) {
        m_lastSampleS[slot(DeviceLinkSnapshot::Device::UpperArm)] = s.t;
        emit armAccSample(s);
    });
    connect(src, &SampleSource::shoulderMargSample, this, [this](const core::MargSample& s) {
        m_lastSampleS[slot(DeviceLinkSnapshot::Device::Shoulder)] = s.t;
        emit shoulderMargSample(s);
    });
    connect(src, &SampleSource::error, this, &LiveSession::problem);
    src->start();  // the links open from the event loop: no sample before the recording exists
    if (onEpoch) {
        // Exact: the session time at the origin the source took. Only the few
        // microseconds between the estimate above and the origin change, so a
        // link that stamped something in start() is not moved noticeably.
        m_startTimeS.store(sessionTimeAt(*m_setup.epochMs, src->clockOriginNs()));
        src->setStartTimeS(m_startTimeS.load());
    }
    m_originNs.store(src->clockOriginNs());
    if (!m_setup.recordingDir.empty()) {
        try {
            m_recording = std::make_unique<SessionRecording>(*src, m_setup.recordingDir, m_setup.meta);
        } catch (const std::exception& e) {
            src->stop();
            fail(tr("Cannot record the session: %1").arg(QString::fromStdString(e.what())));
            return false;
        }
        connect(m_recording.get(), &SessionRecording::recordingFailed, this, [this](const QString& m) {
            emit recordingFailed(m);
            emit problem(tr("Recording stopped: %1").arg(m));
        });
    }
    m_running = true;
    m_snapshotTimer.start();
    emit started();
    emitSnapshot();
    return true;
}

void LiveSession::stop() {
    if (!m_running) return;
    m_running = false;
    m_snapshotTimer.stop();
    if (m_recording && !m_recording->isFinished()) {
        try {
            m_recording->finish();
        } catch (const std::exception& e) {
            emit problem(tr("Finishing the recording: %1").arg(QString::fromStdString(e.what())));
        }
    }
    if (m_source) m_source->stop();
    emitSnapshot();
}

bool LiveSession::updateMeta(const core::SessionMeta& meta, QString* error) {
    m_setup.meta = meta;
    if (m_source) m_source->setMeta(meta);
    if (!m_recording || m_recording->isFinished()) return true;
    try {
        m_recording->updateMeta(meta);
    } catch (const std::exception& e) {
        if (error) *error = QString::fromUtf8(e.what());
        return false;
    }
    return true;
}

void LiveSession::pauseRecording(double atS) {
    if (m_recording) m_recording->setPaused(true, atS);
}

void LiveSession::resumeRecording(double atS) {
    if (m_recording) m_recording->setPaused(false, atS);
}

void LiveSession::appendEvent(double t, const QString& kind, int target, int trial) {
    const std::string k = kind.toStdString();
    validateSessionEvent(t, k, target, trial, m_lastEventS);
    m_lastEventS = t;
    if (m_recording && !m_recording->isFinished()) m_recording->appendEvent(t, kind, target, trial);
    if (m_running && m_manager && m_manager->robotLink()) {
        const auto robotKind = robot::eventKindForSessionEvent(k);  // validated above: always known
        m_manager->robotLink()->sendEvent(*robotKind, static_cast<std::int16_t>(std::min(target, 32767)),
                                          QStringLiteral("%1 trial=%2").arg(kind).arg(trial), t);
    }
}

DeviceLinkSnapshot LiveSession::shimmerLink(ShimmerRole role) const {
    DeviceLinkSnapshot l;
    l.device = deviceOf(role);
    l.target = role == ShimmerRole::UpperArm ? m_setup.upperArm : m_setup.shoulder;
    const ShimmerDriver* d = m_manager ? m_manager->driver(role) : nullptr;
    if (!d) {
        l.status = DeviceLinkSnapshot::Status::Stopped;
        return l;
    }
    const LinkQuality q = m_manager->quality(role);
    using S = ShimmerDriver::State;
    switch (q.state) {
    case S::Streaming: l.status = DeviceLinkSnapshot::Status::Streaming; break;
    case S::Reconnecting: l.status = DeviceLinkSnapshot::Status::Reconnecting; break;
    case S::Failed: l.status = DeviceLinkSnapshot::Status::Failed; break;
    case S::Disconnected: l.status = DeviceLinkSnapshot::Status::Stopped; break;
    case S::Connecting:
    case S::Connected:  // not used by a session (it streams on connect)
    case S::Configuring: l.status = DeviceLinkSnapshot::Status::Connecting; break;
    }
    l.batteryMilliVolt = q.batteryMilliVolt;
    l.packetLossPercent = q.packetLossPercent;
    l.latencyMs = q.latencyMs;
    l.reconnects = q.reconnects;
    l.lastError = d->lastError();
    if (m_source) l.samples = role == ShimmerRole::UpperArm ? m_source->stats().armAcc : m_source->stats().shoulderMarg;
    return l;
}

LiveSessionSnapshot LiveSession::snapshot() const {
    LiveSessionSnapshot s;
    s.sessionTimeS = sessionTimeS();
    s.running = m_running;
    if (!m_setup.upperArm.isEmpty()) s.links.push_back(shimmerLink(ShimmerRole::UpperArm));
    if (!m_setup.shoulder.isEmpty()) s.links.push_back(shimmerLink(ShimmerRole::Shoulder));
    if (!m_setup.robot.isEmpty()) {
        DeviceLinkSnapshot l;
        l.device = DeviceLinkSnapshot::Device::Robot;
        l.target = m_setup.robot;
        if (m_manager && m_manager->robotLink()) {
            const RobotLinkQuality q = m_manager->robotQuality();
            const bool everStreamed = m_source && m_source->stats().robot > 0;
            l.status = !m_running     ? DeviceLinkSnapshot::Status::Stopped
                       : q.connected  ? DeviceLinkSnapshot::Status::Streaming
                       : everStreamed ? DeviceLinkSnapshot::Status::Reconnecting
                                      : DeviceLinkSnapshot::Status::Connecting;
            l.packetLossPercent = q.packetLossPercent;
            l.latencyMs = q.latencyMs;
            l.reconnects = q.linkLosses;
            if (m_source) l.samples = m_source->stats().robot;
        } else {
            l.status = DeviceLinkSnapshot::Status::Stopped;
        }
        s.links.push_back(l);
    }
    for (auto& l : s.links) {
        const double last = m_lastSampleS[slot(l.device)];
        l.lastSampleAgeS = last < 0.0 && l.samples == 0 ? -1.0 : std::max(0.0, s.sessionTimeS - last);
        if (!m_running && l.status != DeviceLinkSnapshot::Status::Failed) l.status = DeviceLinkSnapshot::Status::Stopped;
    }
    if (m_recording) {
        s.rows = m_recording->stats();
        s.recordingError = m_recording->errorString();
        s.recording = !m_recording->isFinished();
        s.recordingPaused = m_recording->isPaused();
    }
    return s;
}

void LiveSession::emitSnapshot() { emit linkSnapshot(snapshot()); }

LiveSessionThread::LiveSessionThread(LiveSessionSetup setup, QObject* parent) : QObject(parent) {
    m_thread.setObjectName(QStringLiteral("armrehab-devices"));
    m_session = new LiveSession(std::move(setup));
    m_session->moveToThread(&m_thread);
    m_thread.start();
}

LiveSessionThread::~LiveSessionThread() {
    stop();
    // Deleted in its own thread (its timers and sockets belong to it).
    QMetaObject::invokeMethod(m_session, [s = m_session] { delete s; }, Qt::BlockingQueuedConnection);
    m_thread.quit();
    m_thread.wait();
}

void LiveSessionThread::start() {
    QMetaObject::invokeMethod(m_session, [s = m_session] { s->startSession(); }, Qt::QueuedConnection);
}

void LiveSessionThread::stop() {
    if (!m_thread.isRunning()) return;
    QMetaObject::invokeMethod(m_session, [s = m_session] { s->stop(); }, Qt::BlockingQueuedConnection);
}

bool LiveSessionThread::updateMeta(const core::SessionMeta& meta, QString* error) {
    bool ok = false;
    QString why;
    QMetaObject::invokeMethod(
        m_session, [&, s = m_session] { ok = s->updateMeta(meta, &why); }, Qt::BlockingQueuedConnection);
    if (error) *error = why;
    return ok;
}

void LiveSessionThread::pauseRecording() {
    const double atS = sessionTimeS();
    QMetaObject::invokeMethod(m_session, [s = m_session, atS] { s->pauseRecording(atS); }, Qt::QueuedConnection);
}

void LiveSessionThread::resumeRecording() {
    const double atS = sessionTimeS();
    QMetaObject::invokeMethod(m_session, [s = m_session, atS] { s->resumeRecording(atS); }, Qt::QueuedConnection);
}

void LiveSessionThread::appendEvent(double t, const QString& kind, int target, int trial) {
    QMetaObject::invokeMethod(
        m_session,
        [s = m_session, t, kind, target, trial] {
            try {
                s->appendEvent(t, kind, target, trial);
            } catch (const std::exception& e) {
                emit s->problem(QString::fromStdString(e.what()));
            }
        },
        Qt::QueuedConnection);
}

}  // namespace armrehab::devices
