// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/recording/session_recording.h"

#include "core/io/json.h"
#include "core/session/session_io.h"

#include <chrono>
#include <cmath>

namespace armrehab::devices {

std::string sessionMetaJsonText(const core::SessionMeta& meta) { return core::io::writeJson(core::sessionMetaToJson(meta)); }

SessionRecording::SessionRecording(SampleSource& source, const std::filesystem::path& dir, const core::SessionMeta& meta,
                                   QObject* parent)
    : QObject(parent), m_recorder(std::make_unique<SessionRecorder>(dir, sessionMetaJsonText(meta))) {
    m_connections << connect(&source, &SampleSource::robotSample, this, [this](const core::RobotSample& s) {
        guarded(s.t, [&] {
            const double p[3] = {s.p_r_ee.x(), s.p_r_ee.y(), s.p_r_ee.z()};
            const double q[4] = {s.q_r_ee.w(), s.q_r_ee.x(), s.q_r_ee.y(), s.q_r_ee.z()};
            m_recorder->appendRobot(s.t, p, q);
            ++m_stats.robot;
        });
    });
    m_connections << connect(&source, &SampleSource::armAccSample, this, [this](const core::AccSample& s) {
        guarded(s.t, [&] {
            m_recorder->appendArmAcc(s.t, s.accMPerS2.data());
            ++m_stats.armAcc;
        });
    });
    m_connections << connect(&source, &SampleSource::shoulderMargSample, this, [this](const core::MargSample& s) {
        guarded(s.t, [&] {
            m_recorder->appendShoulderMarg(s.t, s.accMPerS2.data(), s.gyrRadPerS.data(), s.magUT.data());
            ++m_stats.shoulderMarg;
        });
    });
    // Rows written just before a pause of every stream must reach the disk too.
    m_syncTimer.setInterval(250);
    connect(&m_syncTimer, &QTimer::timeout, this, [this] {
        if (m_recorder && !m_finished) m_recorder->syncIfDue(std::chrono::milliseconds(500));
    });
    m_syncTimer.start();
}

SessionRecording::~SessionRecording() {
    try {
        finish();
    } catch (const std::exception&) {
        // The folder stays "running" and is recovered (marked interrupted) at the next start.
    }
}

template <typename F>
void SessionRecording::guarded(double t, F&& write) {
    if (m_finished) return;
    m_latestSeenS = std::max(m_latestSeenS, t);
    bool paused = m_paused && t >= m_pausedFromS;
    for (const auto& [from, to] : m_pauses) paused = paused || (t >= from && t < to);
    if (paused) {
        ++m_stats.skippedWhilePaused;
        return;
    }
    try {
        write();
        m_stats.lastTimeS = std::max(m_stats.lastTimeS, t);
    } catch (const std::exception& e) {
        fail(QString::fromStdString(e.what()));
    }
}

void SessionRecording::fail(const QString& message) {
    m_error = message;
    m_finished = true;
    m_syncTimer.stop();
    disconnectSource();
    emit recordingFailed(m_error);
}

void SessionRecording::disconnectSource() {
    for (const auto& c : m_connections) disconnect(c);
    m_connections.clear();
}

void SessionRecording::updateMeta(const core::SessionMeta& meta) {
    if (m_finished) throw std::logic_error("SessionRecording::updateMeta: the recording has ended");
    m_recorder->updateMeta(sessionMetaJsonText(meta));
}

void SessionRecording::setPaused(bool paused, double atS) {
    if (m_finished || paused == m_paused) return;
    if (paused) {
        m_pausedFromS = std::isnan(atS) ? m_stats.lastTimeS : atS;
    } else {
        const double to = std::isnan(atS) ? m_latestSeenS : atS;
        if (to > m_pausedFromS) m_pauses.emplace_back(m_pausedFromS, to);
    }
    m_paused = paused;
    // The rows before a pause are on disk before the pause is acknowledged.
    if (paused) m_recorder->syncIfDue(std::chrono::milliseconds(0));
}

bool SessionRecording::appendEvent(double t, const QString& kind, int target, int trial) {
    const std::string k = kind.toStdString();
    validateSessionEvent(t, k, target, trial, m_lastEventS);  // bad input is not a disk failure
    if (m_finished) return false;
    // Events are written while the streams are paused (trial_pause, trial_resume).
    try {
        m_recorder->appendEvent(t, k, target, trial);
        ++m_stats.events;
        m_lastEventS = t;
    } catch (const std::exception& e) {
        fail(QString::fromStdString(e.what()));
    }
    return !m_finished;
}

void SessionRecording::finish() {
    if (m_finished) return;
    m_finished = true;
    m_syncTimer.stop();
    disconnectSource();
    m_recorder->finish();
}

}  // namespace armrehab::devices
