// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A live session with real devices (or their emulators): the two Shimmer3
// units and the robot through devices' DeviceManager and LiveDeviceSource, the
// session recorded while it runs (SessionRecording, crash-safe), and the
// samples reconstructed for the 3D view by the same LiveFeed the virtual
// patient uses.
//
// Threads: the links, the source and the recording live in one device thread
// (their event loop never waits for the GUI, and disk writes stay off it); the
// samples reach the LiveFeed in the GUI thread through queued connections.
// Link quality and problems arrive as statusChanged()/problem() in the GUI thread.

#include "core/session/session_data.h"
#include "ui/live/live_feed.h"

#include <QObject>
#include <QString>
#include <QThread>
#include <QTimer>

#include <memory>

namespace armrehab::devices {
class DeviceManager;
class LiveDeviceSource;
class SessionRecording;
}  // namespace armrehab::devices

namespace armrehab::ui {

/// What a live session connects to. Empty strings: that link is not used.
struct DeviceSetup {
    QString upperArm;        ///< Bluetooth MAC or serial device (/dev/rfcomm0)
    QString shoulder;        ///< Bluetooth MAC or serial device
    QString robot;           ///< HOST[:PORT] of the robot link (default port 47800)
    core::SessionMeta meta;  ///< subject, mounting, calibration timeline of the session
    QString recordingDir;    ///< session folder to create; empty: not recorded
};

class DeviceSessionPlayer : public QObject {
    Q_OBJECT
public:
    explicit DeviceSessionPlayer(DeviceSetup setup, QObject* parent = nullptr);
    /// Stops the session (the recording is finished as "complete").
    ~DeviceSessionPlayer() override;

    /// Connects the links and starts recording. Problems (a device that cannot
    /// be opened, a recording that cannot be created) arrive as problem().
    void start();
    /// Finishes the recording and disconnects. Idempotent.
    void stop();

    [[nodiscard]] const DeviceSetup& setup() const { return m_setup; }
    [[nodiscard]] quint64 framesEmitted() const { return m_feed ? m_feed->framesEmitted() : 0; }
    [[nodiscard]] ArmFrame lastFrame() const { return m_feed ? m_feed->lastFrame() : ArmFrame{}; }
    [[nodiscard]] bool recording() const { return m_recordingActive; }

signals:
    void frameReady(const armrehab::ui::ArmFrame& frame);
    /// One line for the status bar: links, loss, recording.
    void statusChanged(const QString& text);
    /// A link or the recording reported a problem (already phrased for the user).
    void problem(const QString& message);

private:
    void updateStatus();

    DeviceSetup m_setup;
    QThread m_thread;
    QObject* m_context = nullptr;  // lives in m_thread; parent of the device objects
    devices::DeviceManager* m_manager = nullptr;
    devices::LiveDeviceSource* m_source = nullptr;
    devices::SessionRecording* m_recording = nullptr;
    LiveFeed* m_feed = nullptr;
    QTimer m_statusTimer;
    bool m_started = false;
    bool m_recordingActive = false;
};

}  // namespace armrehab::ui
