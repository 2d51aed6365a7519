// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/live/live_feed.h"

#include "core/reconstruction/session_reconstructor.h"
#include "devices/sources/sample_source.h"

#include <QGuiApplication>
#include <QScreen>

#include <algorithm>
#include <cmath>

namespace armrehab::ui {
namespace {

ArmFrame toFrame(const core::ReconstructedSample& r, const Eigen::Vector3d& referenceShoulder_r) {
    ArmFrame f;
    f.tS = r.tS;
    f.valid = r.valid();
    if (f.valid) {
        f.shoulder_r = r.p_s_r;
        f.elbow_r = r.p_elbow_r;
        f.wrist_r = r.p_wrist_r;
        f.handle_r = r.p_hand_r;
        f.q_r_s0 = r.q_r_s0;
        f.referenceShoulder_r = referenceShoulder_r;
        f.qRad = r.qRad;
        f.shoulderDisplacementM = (r.p_s_r - referenceShoulder_r).norm();
    }
    return f;
}

}  // namespace

int LiveFeed::displayIntervalMs(double refreshHz) {
    const double screenHz = std::isfinite(refreshHz) && refreshHz > 0.0 ? refreshHz : 60.0;
    const double tickHz = std::min(90.0, 1.1 * std::max(60.0, screenHz));
    return std::clamp(static_cast<int>(std::floor(1000.0 / tickHz)), 11, 15);
}

LiveFeed::LiveFeed(devices::SampleSource& source, SessionClock clock, QObject* parent)
    : QObject(parent), m_clock(std::move(clock)) {
    connect(&source, &devices::SampleSource::robotSample, this, [this](const core::RobotSample& s) {
        if (m_online) m_online->addRobot(s);
    });
    connect(&source, &devices::SampleSource::armAccSample, this, [this](const core::AccSample& s) {
        if (m_online) m_online->addArmAcc(s);
    });
    connect(&source, &devices::SampleSource::shoulderMargSample, this, [this](const core::MargSample& s) {
        if (m_online) m_online->addShoulderMarg(s);
    });
    // A frame per display tick (#10); precise, so the rate does not sag.
    m_timer.setTimerType(Qt::PreciseTimer);
    m_timer.setInterval(displayIntervalMs(60.0));
    connect(&m_timer, &QTimer::timeout, this, &LiveFeed::displayTick);
}

LiveFeed::~LiveFeed() = default;

void LiveFeed::begin(const core::SessionMeta& meta) {
    m_online = std::make_unique<core::OnlineReconstructor>(meta);
    m_inputFlags = 0;
    m_history.clear();
    m_playout.reset();
    m_outputs = 0;
    // The screen the window opens on (the 3D view's); no screen (a console
    // program, a test without a GUI application): a 60 Hz one.
    const QScreen* screen = qobject_cast<QGuiApplication*>(QCoreApplication::instance()) != nullptr
                                ? QGuiApplication::primaryScreen()
                                : nullptr;
    m_timer.setInterval(displayIntervalMs(screen != nullptr ? screen->refreshRate() : 60.0));
    if (m_timerEnabled) m_timer.start();
}

void LiveFeed::setDisplayTimerEnabled(bool on) {
    m_timerEnabled = on;
    if (!on) m_timer.stop();
    else if (m_online) m_timer.start();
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

void LiveFeed::displayTick() {
    if (!m_online) return;
    const std::vector<core::ReconstructedSample> samples = m_online->update();
    // The checks run inside the reconstructor on every sample; polling after
    // update() is constant time and never blocks the stream.
    if (const quint32 flags = m_online->inputFlags(); flags != m_inputFlags) {
        m_inputFlags = flags;
        emit inputFlagsChanged(flags);
    }
    const Eigen::Vector3d reference = m_online->calibration().p_s_ref_r;
    for (const core::ReconstructedSample& r : samples) m_history.push(toFrame(r, reference));
    m_outputs += samples.size();
    if (m_history.empty()) return;
    const std::optional<double> displayS = m_playout.tick(m_clock(), m_history.newestS());
    if (!displayS) return;  // the clock stands still: nothing new to show
    const std::optional<ArmFrame> f = m_history.at(*displayS);
    m_history.dropBefore(*displayS);
    if (!f) return;  // past the newest output by more than a period: the source stalled
    m_last = *f;
    ++m_frames;
    emit frameReady(*f);
}

}  // namespace armrehab::ui
