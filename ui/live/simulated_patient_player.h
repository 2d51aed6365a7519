// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The virtual patient in real time: what the application shows when no
// sensors are paired, so a new user can see the whole chain working.
//
// A default scenario (core/simulation) is simulated once in a worker thread;
// its streams are then fed, at the pace of the wall clock (× speed), into the
// same OnlineReconstructor the real devices feed, and every reconstructed
// sample becomes a Frame for the 3D view and the status bar. The dock and
// reference pose (calibration) are fed at once, so the arm moves as soon as
// the simulation is ready. Playback loops. GUI thread only.

#include "core/kinematics/arm_model.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <Eigen/Core>

#include <future>
#include <memory>

namespace armrehab::core {
class OnlineReconstructor;
namespace sim {
struct SimulationOutput;
}
}  // namespace armrehab::core

namespace armrehab::ui {

/// One reconstructed instant, in the robot frame (m, rad).
struct ArmFrame {
    double tS = 0.0;
    Eigen::Vector3d shoulder_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d elbow_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d wrist_r = Eigen::Vector3d::Zero();
    core::JointVector qRad = core::JointVector::Zero();
    double shoulderDisplacementM = 0.0;  ///< from the calibrated reference position
    bool valid = false;
};

class SimulatedPatientPlayer : public QObject {
    Q_OBJECT

public:
    explicit SimulatedPatientPlayer(QObject* parent = nullptr);
    ~SimulatedPatientPlayer() override;

    /// Playback speed factor (> 0; 1 = real time).
    void setSpeed(double factor) { m_speed = factor > 0.0 ? factor : 1.0; }
    /// Starts simulating (in a worker thread), then plays. Idempotent.
    void start();
    void stop();
    bool isPlaying() const { return m_timer.isActive(); }
    quint64 framesEmitted() const { return m_frames; }
    const ArmFrame& lastFrame() const { return m_last; }

signals:
    void frameReady(const armrehab::ui::ArmFrame& frame);
    void statusChanged(const QString& text);

private:
    void tick();
    void restartPlayback();
    void feedUntil(double tS);

    double m_speed = 1.0;
    QTimer m_timer;
    QElapsedTimer m_clock;
    double m_clockOffsetS = 0.0;  ///< session time at m_clock's start
    std::future<std::shared_ptr<core::sim::SimulationOutput>> m_pending;
    std::shared_ptr<core::sim::SimulationOutput> m_sim;
    std::unique_ptr<core::OnlineReconstructor> m_online;
    std::size_t m_robot = 0, m_acc = 0, m_marg = 0;
    quint64 m_frames = 0;
    ArmFrame m_last;
};

}  // namespace armrehab::ui
