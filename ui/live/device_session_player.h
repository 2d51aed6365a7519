// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A live session with real devices (or their emulators) for the window: the
// devices-level LiveSession (the same object `armrehab-cli record` uses: the
// two Shimmer3 units, the robot, the crash-safe recording and events.csv) in
// its own thread (LiveSessionThread), and its samples reconstructed for the 3D
// view by the same LiveFeed the virtual patient uses.
//
// Threads: the links, the source and the recording live in the device thread
// (their event loop never waits for the GUI, and disk writes stay off it); the
// samples reach the LiveFeed in the GUI thread through queued connections, and
// so does link quality: linkSnapshot() (a value) and statusChanged() (its
// one-line summary) are re-emitted from the session's queued snapshot signal;
// nothing here blocks on the device thread except start's set-up and stop().

#include "core/session/session_data.h"
#include "ui/live/live_feed.h"

#include <QObject>
#include <QString>

#include <memory>

#include "devices/live_session.h"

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
    /// Pause / resume the recording of the samples (the view goes on).
    void pauseRecording();
    void resumeRecording();
    /// Records a game event (events.csv) and sends it to the robot; `t` is
    /// sessionTimeS() when it happened. A bad event is reported by problem().
    void appendEvent(double t, const QString& kind, int target, int trial);
    /// Session time now, s (0 before start()).
    [[nodiscard]] double sessionTimeS() const { return m_live ? m_live->sessionTimeS() : 0.0; }
    /// The latest link-quality snapshot received (queued), empty before the first.
    [[nodiscard]] const devices::LiveSessionSnapshot& lastSnapshot() const { return m_snapshot; }

    [[nodiscard]] const DeviceSetup& setup() const { return m_setup; }
    [[nodiscard]] quint64 framesEmitted() const { return m_feed ? m_feed->framesEmitted() : 0; }
    [[nodiscard]] ArmFrame lastFrame() const { return m_feed ? m_feed->lastFrame() : ArmFrame{}; }
    [[nodiscard]] bool recording() const { return m_recordingActive; }

signals:
    void frameReady(const armrehab::ui::ArmFrame& frame);
    /// One line for the status bar: links, loss, recording.
    void statusChanged(const QString& text);
    /// Link quality of every device, about twice a second (GUI thread).
    void linkSnapshot(const armrehab::devices::LiveSessionSnapshot& snapshot);
    /// A link or the recording reported a problem (already phrased for the user).
    void problem(const QString& message);

private:
    void onSnapshot(const devices::LiveSessionSnapshot& snapshot);

    DeviceSetup m_setup;
    std::unique_ptr<devices::LiveSessionThread> m_live;
    LiveFeed* m_feed = nullptr;
    devices::LiveSessionSnapshot m_snapshot;
    bool m_started = false;
    bool m_recordingActive = false;
};

}  // namespace armrehab::ui
