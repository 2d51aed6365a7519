// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The virtual patient in real time: what the application shows when no
// sensors are paired, so a new user can see the whole chain working.
//
// The devices layer's VirtualPatientSource simulates a default scenario in a
// worker thread and replays it at the pace of the wall clock (× speed); a
// LiveFeed reconstructs its samples with the same OnlineReconstructor the real
// devices feed. The dock and reference pose (calibration) are replayed fast,
// so the arm moves as soon as the simulation is ready. Playback loops. GUI
// thread only.

#include "core/simulation/scenario.h"
#include "ui/live/live_feed.h"

#include <QObject>
#include <QTimer>

namespace armrehab::devices {
class VirtualPatientSource;
}

namespace armrehab::ui {

class SimulatedPatientPlayer : public QObject {
    Q_OBJECT
public:
    explicit SimulatedPatientPlayer(QObject* parent = nullptr);
    ~SimulatedPatientPlayer() override;

    /// Playback speed factor (> 0; 1 = real time) once calibration is done.
    void setSpeed(double factor);
    /// Starts simulating (in a worker thread), then plays. Idempotent.
    void start();
    void stop();
    bool isPlaying() const { return m_pace.isActive(); }
    quint64 framesEmitted() const { return m_feed->framesEmitted(); }
    /// The virtual patient played (deterministic: simulating it again gives the
    /// same session and its truth; frame times are the session's own).
    const core::sim::Scenario& scenario() const;
    const ArmFrame& lastFrame() const { return m_feed->lastFrame(); }

signals:
    void frameReady(const armrehab::ui::ArmFrame& frame);
    void statusChanged(const QString& text);

private:
    void onStarted();
    void pace();

    /// Replay speed while the calibration phases play (they are not shown).
    static constexpr double kCalibrationSpeed = 100.0;
    double m_speed = 1.0;
    QTimer m_pace;  // switches from calibration speed to m_speed
    devices::VirtualPatientSource* m_source = nullptr;
    LiveFeed* m_feed = nullptr;
    double m_calibrationEndS = 0.0;
    bool m_haveMeta = false;
};

}  // namespace armrehab::ui
