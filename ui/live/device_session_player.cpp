// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/live/device_session_player.h"

#include <QLoggingCategory>

namespace armrehab::ui {
namespace {

Q_LOGGING_CATEGORY(lcDevices, "armrehab.devices")

}  // namespace

DeviceSessionPlayer::DeviceSessionPlayer(DeviceSetup setup, QObject* parent) : QObject(parent), m_setup(std::move(setup)) {}

DeviceSessionPlayer::~DeviceSessionPlayer() { stop(); }

void DeviceSessionPlayer::start() {
    if (m_started) return;
    m_started = true;
    devices::LiveSessionSetup ls;
    ls.upperArm = m_setup.upperArm;
    ls.shoulder = m_setup.shoulder;
    ls.robot = m_setup.robot;
    ls.meta = m_setup.meta;
    if (!m_setup.recordingDir.isEmpty()) ls.recordingDir = m_setup.recordingDir.toStdString();
    m_live = std::make_unique<devices::LiveSessionThread>(ls);
    devices::LiveSession* session = m_live->session();
    // Every connection is queued (the session lives in the device thread), the
    // view's feed before the first sample can exist.
    m_feed = new LiveFeed(*session, [session] { return session->sessionTimeS(); }, this);
    connect(m_feed, &LiveFeed::frameReady, this, &DeviceSessionPlayer::frameReady);
    m_feed->begin(m_setup.meta);
    connect(session, &devices::LiveSession::linkSnapshot, this, &DeviceSessionPlayer::onSnapshot);
    connect(session, &devices::LiveSession::problem, this, [this](const QString& m) {
        qCWarning(lcDevices) << m;
        emit problem(m);
    });
    connect(session, &devices::SampleSource::error, this, [this](const QString& m) {
        qCWarning(lcDevices) << m;
        emit problem(m);
    });
    connect(session, &devices::LiveSession::deviceFailed, this, [this](devices::DeviceLinkSnapshot::Device, const QString& m) {
        qCWarning(lcDevices) << m;
        emit problem(tr("Cannot open %1").arg(m));
    });
    connect(session, &devices::LiveSession::recordingFailed, this, [this](const QString&) { m_recordingActive = false; });
    m_recordingActive = !m_setup.recordingDir.isEmpty();
    qCInfo(lcDevices) << "live session: upper arm" << m_setup.upperArm << "shoulder" << m_setup.shoulder << "robot" << m_setup.robot
                      << (m_setup.recordingDir.isEmpty() ? "not recorded" : "recorded");
    m_live->start();
}

void DeviceSessionPlayer::stop() {
    if (!m_started) return;
    m_started = false;
    if (m_feed) m_feed->end();
    m_live.reset();  // finishes the recording ("complete") and disconnects, in the device thread
    m_recordingActive = false;
}

void DeviceSessionPlayer::pauseRecording() {
    if (m_live) m_live->pauseRecording();
}

void DeviceSessionPlayer::resumeRecording() {
    if (m_live) m_live->resumeRecording();
}

void DeviceSessionPlayer::appendEvent(double t, const QString& kind, int target, int trial) {
    if (m_live) m_live->appendEvent(t, kind, target, trial);
}

void DeviceSessionPlayer::onSnapshot(const devices::LiveSessionSnapshot& snapshot) {
    if (!m_started) return;
    m_snapshot = snapshot;
    m_recordingActive = snapshot.recording;
    QStringList parts;
    for (const auto& l : snapshot.links) {
        using D = devices::DeviceLinkSnapshot::Device;
        using S = devices::DeviceLinkSnapshot::Status;
        const QString name = l.device == D::UpperArm ? tr("upper arm") : l.device == D::Shoulder ? tr("shoulder") : tr("robot");
        switch (l.status) {
        case S::Streaming: parts << tr("%1 %2 % lost").arg(name).arg(l.packetLossPercent, 0, 'f', 1); break;
        case S::Reconnecting: parts << tr("%1 reconnecting…").arg(name); break;
        case S::Failed: parts << tr("%1 failed").arg(name); break;
        case S::Connecting:
        case S::Stopped: parts << tr("%1 connecting…").arg(name); break;
        }
    }
    if (snapshot.recording) {
        parts << (snapshot.recordingPaused ? tr("recording paused") : tr("recording %1 s").arg(snapshot.rows.lastTimeS, 0, 'f', 0));
    }
    const QString calibration = m_feed ? m_feed->calibrationStatus() : QString();
    if (!calibration.isEmpty() && m_feed->framesEmitted() == 0) parts << tr("calibration: %1").arg(calibration);
    emit linkSnapshot(snapshot);
    emit statusChanged(tr("Live session · %1").arg(parts.join(QStringLiteral(" · "))));
}

}  // namespace armrehab::ui
