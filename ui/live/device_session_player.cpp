// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/live/device_session_player.h"

#include "devices/device_manager.h"
#include "devices/recording/session_recording.h"
#include "devices/sources/live_device_source.h"

#include <QLoggingCategory>

#include <stdexcept>

namespace armrehab::ui {
namespace {

Q_LOGGING_CATEGORY(lcDevices, "armrehab.devices")

}  // namespace

DeviceSessionPlayer::DeviceSessionPlayer(DeviceSetup setup, QObject* parent) : QObject(parent), m_setup(std::move(setup)) {
    m_thread.setObjectName(QStringLiteral("armrehab-devices"));
    m_statusTimer.setInterval(1000);
    connect(&m_statusTimer, &QTimer::timeout, this, &DeviceSessionPlayer::updateStatus);
}

DeviceSessionPlayer::~DeviceSessionPlayer() { stop(); }

void DeviceSessionPlayer::start() {
    if (m_started) return;
    m_started = true;
    m_thread.start();
    m_context = new QObject;
    m_context->moveToThread(&m_thread);
    QStringList failures;
    // Every device object is created in the device thread, so its timers and
    // sockets belong to that thread's event loop.
    QMetaObject::invokeMethod(
        m_context,
        [this, &failures] {
            m_manager = new devices::DeviceManager(m_context);
            devices::ShimmerConfig config;
            config.crcBytes = 2;
            if (!m_setup.upperArm.isEmpty()) m_manager->assign(devices::ShimmerRole::UpperArm, m_setup.upperArm, config);
            if (!m_setup.shoulder.isEmpty()) m_manager->assign(devices::ShimmerRole::Shoulder, m_setup.shoulder, config);
            if (!m_setup.robot.isEmpty()) {
                try {
                    m_manager->assignRobot(devices::robotLinkParamsFor(m_setup.robot));
                } catch (const std::exception& e) {
                    failures << tr("robot: %1").arg(QString::fromStdString(e.what()));
                }
            }
            m_source = new devices::LiveDeviceSource(*m_manager, m_context);
            m_source->setMeta(m_setup.meta);
            connect(m_source, &devices::SampleSource::error, this, &DeviceSessionPlayer::problem);
        },
        Qt::BlockingQueuedConnection);
    // The view's feed is connected before the first sample can exist.
    m_feed = new LiveFeed(*m_source, this);
    connect(m_feed, &LiveFeed::frameReady, this, &DeviceSessionPlayer::frameReady);
    m_feed->begin(m_setup.meta);
    QMetaObject::invokeMethod(
        m_context,
        [this, &failures] {
            m_source->start();
            // Still inside this call, so no sample is emitted before the recording exists.
            if (!m_setup.recordingDir.isEmpty()) {
                try {
                    m_recording = new devices::SessionRecording(*m_source, m_setup.recordingDir.toStdString(), m_setup.meta, m_context);
                    connect(m_recording, &devices::SessionRecording::recordingFailed, this, [this](const QString& m) {
                        m_recordingActive = false;
                        emit problem(tr("Recording stopped: %1").arg(m));
                    });
                } catch (const std::exception& e) {
                    failures << tr("Cannot record the session: %1").arg(QString::fromStdString(e.what()));
                }
            }
        },
        Qt::BlockingQueuedConnection);
    m_recordingActive = m_recording != nullptr;
    m_statusTimer.start();
    qCInfo(lcDevices) << "live session: upper arm" << m_setup.upperArm << "shoulder" << m_setup.shoulder << "robot" << m_setup.robot
                      << "recording" << m_setup.recordingDir;
    for (const QString& failure : failures) {
        qCWarning(lcDevices) << failure;
        emit problem(failure);
    }
    updateStatus();
}

void DeviceSessionPlayer::stop() {
    if (!m_started) return;
    m_started = false;
    m_statusTimer.stop();
    if (m_feed) m_feed->end();
    QMetaObject::invokeMethod(
        m_context,
        [this] {
            if (m_recording && !m_recording->isFinished()) {
                try {
                    m_recording->finish();
                } catch (const std::exception& e) {
                    qCCritical(lcDevices) << "finishing the recording:" << e.what();
                }
            }
            if (m_source) m_source->stop();
            delete m_context;  // the recording, the source and the manager, in their thread
        },
        Qt::BlockingQueuedConnection);
    m_context = nullptr;
    m_manager = nullptr;
    m_source = nullptr;
    m_recording = nullptr;
    m_recordingActive = false;
    m_thread.quit();
    m_thread.wait();
}

void DeviceSessionPlayer::updateStatus() {
    if (!m_context) return;
    QStringList parts;
    // Read in the device thread: the manager's state belongs to it.
    QMetaObject::invokeMethod(
        m_context,
        [this, &parts] {
            auto sensor = [&](devices::ShimmerRole role, const QString& name) {
                if (!m_manager->driver(role)) return;
                const devices::LinkQuality q = m_manager->quality(role);
                const bool streaming = q.state == devices::ShimmerDriver::State::Streaming;
                parts << (streaming ? tr("%1 %2 % lost").arg(name).arg(q.packetLossPercent, 0, 'f', 1)
                                    : tr("%1 connecting…").arg(name));
            };
            sensor(devices::ShimmerRole::UpperArm, tr("upper arm"));
            sensor(devices::ShimmerRole::Shoulder, tr("shoulder"));
            if (m_manager->robotLink()) {
                const devices::RobotLinkQuality q = m_manager->robotQuality();
                parts << (q.connected ? tr("robot %1 % lost").arg(q.packetLossPercent, 0, 'f', 1) : tr("robot connecting…"));
            }
            if (m_recording && !m_recording->hasFailed()) parts << tr("recording %1 s").arg(m_recording->stats().lastTimeS, 0, 'f', 0);
        },
        Qt::BlockingQueuedConnection);
    const QString calibration = m_feed ? m_feed->calibrationStatus() : QString();
    if (!calibration.isEmpty() && m_feed->framesEmitted() == 0) parts << tr("calibration: %1").arg(calibration);
    emit statusChanged(tr("Live session · %1").arg(parts.join(QStringLiteral(" · "))));
}

}  // namespace armrehab::ui
