// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/live/simulated_patient_player.h"

#include "core/kinematics/arm_side.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/simulation/scenario.h"
#include "devices/sources/virtual_patient_source.h"

#include <QLoggingCategory>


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
    m_source = new devices::VirtualPatientSource(demoScenario(), this);
    connect(m_source, &devices::SampleSource::started, this, &SimulatedPatientPlayer::onStarted);
    connect(m_source, &devices::SampleSource::robotSample, this, [this](const core::RobotSample& s) {
        if (m_online) m_online->addRobot(s);
    });
    connect(m_source, &devices::SampleSource::armAccSample, this, [this](const core::AccSample& s) {
        if (m_online) m_online->addArmAcc(s);
    });
    connect(m_source, &devices::SampleSource::shoulderMargSample, this, [this](const core::MargSample& s) {
        if (m_online) m_online->addShoulderMarg(s);
    });
    // Loop: the replay always starts again from the first sample.
    connect(m_source, &devices::SampleSource::finished, m_source, &devices::SampleSource::start,
            Qt::QueuedConnection);
    connect(m_source, &devices::SampleSource::error, this, [this](const QString& message) {
        qCCritical(lcSim) << "virtual patient:" << message;
        emit statusChanged(tr("Simulated patient unavailable: %1").arg(message));
        m_timer.stop();
    });
    m_timer.setInterval(20);  // 50 Hz display
    connect(&m_timer, &QTimer::timeout, this, &SimulatedPatientPlayer::tick);
}

SimulatedPatientPlayer::~SimulatedPatientPlayer() = default;

void SimulatedPatientPlayer::setSpeed(double factor) {
    m_speed = factor > 0.0 ? factor : 1.0;
    if (m_online && m_source->replay().positionS() >= m_calibrationEndS) m_source->replay().setSpeed(m_speed);
}

void SimulatedPatientPlayer::start() {
    if (m_timer.isActive()) return;
    emit statusChanged(tr("Simulated patient: preparing…"));
    m_source->start();
    m_timer.start();
}

void SimulatedPatientPlayer::stop() {
    m_timer.stop();
    m_source->stop();
}

void SimulatedPatientPlayer::onStarted() {
    const std::optional<core::SessionMeta> meta = m_source->meta();
    if (!meta) return;
    m_online = std::make_unique<core::OnlineReconstructor>(*meta);
    m_calibrationEndS = meta->referencePose.tEndS + 0.5;
    m_leftArm = meta->side == core::ArmSide::Left;
    m_upperArmM = meta->upperArmLengthM;
    m_forearmM = meta->forearmLengthM;
    m_source->replay().setSpeed(kCalibrationSpeed);
}

void SimulatedPatientPlayer::tick() {
    if (!m_online) return;
    if (m_source->replay().positionS() >= m_calibrationEndS) m_source->replay().setSpeed(m_speed);
    const auto samples = m_online->update();
    if (samples.empty()) return;
    const core::ReconstructedSample& r = samples.back();
    ArmFrame f;
    f.tS = r.tS;
    f.valid = r.valid();
    if (f.valid) {
        // Elbow and wrist from the reconstructed joints (right-arm model; a
        // left arm is mirrored into it and back).
        Eigen::Isometry3d T_r_s0 = Eigen::Isometry3d::Identity();
        T_r_s0.linear() = (m_leftArm ? core::mirrorQuaternion(r.q_r_s0) : r.q_r_s0).toRotationMatrix();
        T_r_s0.translation() = m_leftArm ? core::mirrorVector(r.p_s_r) : r.p_s_r;
        core::ArmModel model;
        model.upperArmLengthM = m_upperArmM;
        model.forearmLengthM = m_forearmM;
        const core::ArmKinematics k = core::forwardKinematics(model, r.qRad);
        const Eigen::Vector3d e = T_r_s0 * k.T_s0_e().translation();
        const Eigen::Vector3d w = T_r_s0 * k.T_s0_w().translation();
        f.shoulder_r = r.p_s_r;
        f.elbow_r = m_leftArm ? core::mirrorVector(e) : e;
        f.wrist_r = m_leftArm ? core::mirrorVector(w) : w;
        f.qRad = r.qRad;
        f.shoulderDisplacementM = (r.p_s_r - m_online->calibration().p_s_ref_r).norm();
    }
    m_last = f;
    ++m_frames;
    emit frameReady(f);
}

}  // namespace armrehab::ui
