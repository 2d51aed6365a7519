// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/live/live_feed.h"

#include "core/reconstruction/session_reconstructor.h"
#include "devices/sources/sample_source.h"

namespace armrehab::ui {

LiveFeed::LiveFeed(devices::SampleSource& source, QObject* parent) : QObject(parent) {
    connect(&source, &devices::SampleSource::robotSample, this, [this](const core::RobotSample& s) {
        if (m_online) m_online->addRobot(s);
    });
    connect(&source, &devices::SampleSource::armAccSample, this, [this](const core::AccSample& s) {
        if (m_online) m_online->addArmAcc(s);
    });
    connect(&source, &devices::SampleSource::shoulderMargSample, this, [this](const core::MargSample& s) {
        if (m_online) m_online->addShoulderMarg(s);
    });
    // ~67 Hz display: at least 60 new frames per second reach the 3D view
    // (#10) from the ~100 Hz streams; precise, so the rate does not sag.
    m_timer.setTimerType(Qt::PreciseTimer);
    m_timer.setInterval(15);
    connect(&m_timer, &QTimer::timeout, this, &LiveFeed::tick);
}

LiveFeed::~LiveFeed() = default;

void LiveFeed::begin(const core::SessionMeta& meta) {
    m_online = std::make_unique<core::OnlineReconstructor>(meta);
    m_inputFlags = 0;
    m_timer.start();
}

void LiveFeed::addSamples(const core::SessionData& samples) {
    if (!m_online) return;
    for (const auto& s : samples.robot) m_online->addRobot(s);
    for (const auto& s : samples.armAcc) m_online->addArmAcc(s);
    for (const auto& s : samples.shoulderMarg) m_online->addShoulderMarg(s);
}

void LiveFeed::end() {
    m_timer.stop();
    m_online.reset();
}

QString LiveFeed::calibrationStatus() const {
    return m_online ? QString::fromStdString(m_online->calibrationStatus()) : QString();
}

void LiveFeed::tick() {
    if (!m_online) return;
    const auto samples = m_online->update();
    // The checks run inside the reconstructor on every sample; polling after
    // update() is constant time and never blocks the stream.
    if (const quint32 flags = m_online->inputFlags(); flags != m_inputFlags) {
        m_inputFlags = flags;
        emit inputFlagsChanged(flags);
    }
    if (samples.empty()) return;
    const core::ReconstructedSample& r = samples.back();
    ArmFrame f;
    f.tS = r.tS;
    f.valid = r.valid();
    if (f.valid) {
        f.shoulder_r = r.p_s_r;
        f.elbow_r = r.p_elbow_r;
        f.wrist_r = r.p_wrist_r;
        f.handle_r = r.p_hand_r;
        f.q_r_s0 = r.q_r_s0;
        f.referenceShoulder_r = m_online->calibration().p_s_ref_r;
        f.qRad = r.qRad;
        f.shoulderDisplacementM = (r.p_s_r - f.referenceShoulder_r).norm();
    }
    m_last = f;
    ++m_frames;
    emit frameReady(f);
}

}  // namespace armrehab::ui
