// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/live/simulated_patient_player.h"

#include "core/kinematics/arm_side.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include <QLoggingCategory>

#include <chrono>

namespace armrehab::ui {
namespace {

Q_LOGGING_CATEGORY(lcSim, "armrehab.simulation")

/// A patient who compensates moderately with the trunk, with realistic sensors.
core::sim::Scenario demoScenario() {
    core::sim::Scenario s;
    s.name = "demo";
    s.seed = 2026;
    s.trunk.translationPeakM = 0.06;
    return s;
}

}  // namespace

SimulatedPatientPlayer::SimulatedPatientPlayer(QObject* parent) : QObject(parent) {
    m_timer.setInterval(20);  // 50 Hz display
    connect(&m_timer, &QTimer::timeout, this, &SimulatedPatientPlayer::tick);
}

SimulatedPatientPlayer::~SimulatedPatientPlayer() {
    if (m_pending.valid()) m_pending.wait();
}

void SimulatedPatientPlayer::start() {
    if (m_timer.isActive()) return;
    if (!m_sim && !m_pending.valid()) {
        emit statusChanged(tr("Simulated patient: preparing…"));
        m_pending = std::async(std::launch::async, [] {
            return std::make_shared<core::sim::SimulationOutput>(core::sim::simulate(demoScenario()));
        });
    }
    m_timer.start();
}

void SimulatedPatientPlayer::stop() { m_timer.stop(); }

void SimulatedPatientPlayer::restartPlayback() {
    m_online = std::make_unique<core::OnlineReconstructor>(m_sim->session.meta);
    m_robot = m_acc = m_marg = 0;
    // Dock, carry and reference pose at once: the calibration needs them, the
    // user does not need to watch them.
    const double tStart = m_sim->session.meta.referencePose.tEndS + 0.5;
    feedUntil(tStart);
    m_clockOffsetS = tStart;
    m_clock.restart();
}

void SimulatedPatientPlayer::feedUntil(double tS) {
    const core::SessionData& s = m_sim->session;
    while (m_robot < s.robot.size() && s.robot[m_robot].t <= tS) m_online->addRobot(s.robot[m_robot++]);
    while (m_acc < s.armAcc.size() && s.armAcc[m_acc].t <= tS) m_online->addArmAcc(s.armAcc[m_acc++]);
    while (m_marg < s.shoulderMarg.size() && s.shoulderMarg[m_marg].t <= tS) {
        m_online->addShoulderMarg(s.shoulderMarg[m_marg++]);
    }
}

void SimulatedPatientPlayer::tick() {
    if (!m_sim) {
        if (!m_pending.valid() || m_pending.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
        try {
            m_sim = m_pending.get();
        } catch (const std::exception& e) {
            qCCritical(lcSim) << "simulation failed:" << e.what();
            emit statusChanged(tr("Simulated patient unavailable: %1").arg(QString::fromUtf8(e.what())));
            m_timer.stop();
            return;
        }
        restartPlayback();
    }
    const double now = m_clockOffsetS + m_speed * static_cast<double>(m_clock.nsecsElapsed()) * 1e-9;
    feedUntil(now);
    const auto samples = m_online->update();
    if (!samples.empty()) {
        const core::ReconstructedSample& r = samples.back();
        ArmFrame f;
        f.tS = r.tS;
        f.valid = r.valid();
        if (f.valid) {
            // Elbow and wrist from the reconstructed joints (right-arm model;
            // a left arm is mirrored into it and back).
            const bool left = m_sim->session.meta.side == core::ArmSide::Left;
            Eigen::Isometry3d T_r_s0 = Eigen::Isometry3d::Identity();
            T_r_s0.linear() = (left ? core::mirrorQuaternion(r.q_r_s0) : r.q_r_s0).toRotationMatrix();
            T_r_s0.translation() = left ? core::mirrorVector(r.p_s_r) : r.p_s_r;
            core::ArmModel model;
            model.upperArmLengthM = m_sim->session.meta.upperArmLengthM;
            model.forearmLengthM = m_sim->session.meta.forearmLengthM;
            const core::ArmKinematics k = core::forwardKinematics(model, r.qRad);
            const Eigen::Vector3d e = T_r_s0 * k.T_s0_e().translation();
            const Eigen::Vector3d w = T_r_s0 * k.T_s0_w().translation();
            f.shoulder_r = r.p_s_r;
            f.elbow_r = left ? core::mirrorVector(e) : e;
            f.wrist_r = left ? core::mirrorVector(w) : w;
            f.qRad = r.qRad;
            f.shoulderDisplacementM = (r.p_s_r - m_online->calibration().p_s_ref_r).norm();
        }
        m_last = f;
        ++m_frames;
        emit frameReady(f);
    }
    const core::SessionData& s = m_sim->session;
    if (m_robot >= s.robot.size() && m_acc >= s.armAcc.size() && m_marg >= s.shoulderMarg.size()) {
        restartPlayback();  // loop
    }
}

}  // namespace armrehab::ui
