// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The virtual patient in real time: what the application shows when no
// sensors are paired, so a new user can see the whole chain working.
//
// The devices layer's VirtualPatientSource simulates a default scenario in a
// worker thread and replays it at the pace of the wall clock (× speed); its
// samples go into the same OnlineReconstructor the real devices feed, and
// every update becomes an ArmFrame for the 3D view and the status bar. The
// dock and reference pose (calibration) are replayed fast, so the arm moves as
// soon as the simulation is ready. Playback loops. GUI thread only.

#include "core/kinematics/arm_model.h"

#include <QObject>
#include <QTimer>

#include <Eigen/Core>

#include <memory>

namespace armrehab::core {
class OnlineReconstructor;
}
namespace armrehab::devices {
class VirtualPatientSource;
}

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

    /// Playback speed factor (> 0; 1 = real time) once calibration is done.
    void setSpeed(double factor);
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
    void onStarted();

    /// Replay speed while the calibration phases play (they are not shown).
    static constexpr double kCalibrationSpeed = 100.0;

    double m_speed = 1.0;
    QTimer m_timer;
    devices::VirtualPatientSource* m_source = nullptr;
    std::unique_ptr<core::OnlineReconstructor> m_online;
    double m_calibrationEndS = 0.0;
    bool m_leftArm = false;
    double m_upperArmM = 0.32;
    double m_forearmM = 0.25;
    quint64 m_frames = 0;
    ArmFrame m_last;
};

}  // namespace armrehab::ui
