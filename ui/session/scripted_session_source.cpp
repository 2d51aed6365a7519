// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/session/scripted_session_source.h"

#include <algorithm>
#include <cmath>

namespace armrehab::ui {
namespace {

template <typename V>
std::size_t firstAtOrAfter(const V& v, double t) {
    return static_cast<std::size_t>(
        std::lower_bound(v.begin(), v.end(), t, [](const auto& s, double x) { return s.t < x; }) - v.begin());
}

}  // namespace

ScriptedSessionSource::ScriptedSessionSource(core::SessionData session, QObject* parent)
    : SampleSource(parent), m_session(std::move(session)), m_meta(m_session.meta) {
    m_timer.setInterval(10);
    connect(&m_timer, &QTimer::timeout, this, &ScriptedSessionSource::onTick);
    double first = std::numeric_limits<double>::infinity();
    if (!m_session.robot.empty()) first = std::min(first, m_session.robot.front().t);
    if (!m_session.armAcc.empty()) first = std::min(first, m_session.armAcc.front().t);
    if (!m_session.shoulderMarg.empty()) first = std::min(first, m_session.shoulderMarg.front().t);
    m_posS = std::isfinite(first) ? first : 0.0;
}

double ScriptedSessionSource::endS() const {
    double last = -std::numeric_limits<double>::infinity();
    if (!m_session.robot.empty()) last = std::max(last, m_session.robot.back().t);
    if (!m_session.armAcc.empty()) last = std::max(last, m_session.armAcc.back().t);
    if (!m_session.shoulderMarg.empty()) last = std::max(last, m_session.shoulderMarg.back().t);
    return last;
}

void ScriptedSessionSource::start() {
    m_running = true;
    m_finished = false;
    m_wall.start();
    m_timer.start();
    emit started();
}

void ScriptedSessionSource::stop() {
    m_running = false;
    m_timer.stop();
}

void ScriptedSessionSource::setSpeed(double factor) {
    if (factor > 0.0 && std::isfinite(factor)) m_speed = factor;
}

void ScriptedSessionSource::pause() { m_paused = true; }

void ScriptedSessionSource::resume() {
    m_paused = false;
    m_wall.restart();
}

void ScriptedSessionSource::seekIndices(double simS) {
    m_iRobot = firstAtOrAfter(m_session.robot, simS);
    m_iArm = firstAtOrAfter(m_session.armAcc, simS);
    m_iMarg = firstAtOrAfter(m_session.shoulderMarg, simS);
    m_posS = simS;
}

void ScriptedSessionSource::play(double fromS, double loopStartS, double loopEndS) {
    m_loopStartS = loopStartS;
    m_loopEndS = std::isfinite(loopEndS) ? loopEndS : loopStartS;
    seekIndices(fromS);
    // The first sample at or after fromS leaves kJumpGapS after the newest one emitted.
    if (std::isfinite(m_lastOutS)) m_offsetS = m_lastOutS + kJumpGapS - fromS;
    m_finished = false;
    m_wall.restart();
}

void ScriptedSessionSource::continueInto(double loopStartS, double loopEndS) {
    m_loopStartS = loopStartS;
    m_loopEndS = std::isfinite(loopEndS) ? loopEndS : loopStartS;
}

double ScriptedSessionSource::clockS() const {
    double aheadS = 0.0;
    if (m_running && !m_paused && m_wall.isValid()) {
        // As onTick() will advance: at most 50 ms of wall time × speed (≥ 0.5 s).
        aheadS = std::min(static_cast<double>(m_wall.nsecsElapsed()) * 1e-9 * m_speed, std::max(0.5, 0.05 * m_speed));
    }
    return m_posS + m_offsetS + aheadS;
}

void ScriptedSessionSource::onTick() {
    if (!m_running || m_paused) {
        m_wall.restart();
        return;
    }
    const double dt = static_cast<double>(m_wall.nsecsElapsed()) * 1e-9 * m_speed;
    m_wall.restart();
    // A stalled event loop does not flood the consumers: at most 50 ms of wall time per tick.
    double target = m_posS + std::min(dt, std::max(0.5, 0.05 * m_speed));
    const bool looping = m_loopEndS > m_loopStartS;
    while (m_running && !m_paused) {
        if (looping && target >= m_loopEndS) {
            emitUpTo(m_loopEndS);
            if (!m_running || m_paused) return;
            const double rest = target - m_loopEndS;
            play(m_loopStartS, m_loopStartS, m_loopEndS);
            target = m_loopStartS + std::min(rest, m_loopEndS - m_loopStartS);
            continue;
        }
        emitUpTo(target);
        break;
    }
    if (!looping && !m_finished && m_posS > endS()) {
        m_finished = true;
        m_timer.stop();
        m_running = false;
        emit finished();
    }
}

void ScriptedSessionSource::emitUpTo(double simS) {
    const auto& r = m_session.robot;
    const auto& a = m_session.armAcc;
    const auto& m = m_session.shoulderMarg;
    constexpr double kNone = std::numeric_limits<double>::infinity();
    for (;;) {
        if (!m_running || m_paused) return;  // pause() from a consumer's slot: stop right here
        const double tr = m_iRobot < r.size() && r[m_iRobot].t < simS ? r[m_iRobot].t : kNone;
        const double ta = m_iArm < a.size() && a[m_iArm].t < simS ? a[m_iArm].t : kNone;
        const double tm = m_iMarg < m.size() && m[m_iMarg].t < simS ? m[m_iMarg].t : kNone;
        const double t = std::min({tr, ta, tm});
        if (t == kNone) break;
        m_posS = t;
        m_lastOutS = std::max(m_lastOutS, t + m_offsetS);
        if (t == tr) {
            core::RobotSample s = r[m_iRobot++];
            s.t += m_offsetS;
            emit robotSample(s);
        } else if (t == ta) {
            core::AccSample s = a[m_iArm++];
            s.t += m_offsetS;
            emit armAccSample(s);
        } else {
            core::MargSample s = m[m_iMarg++];
            s.t += m_offsetS;
            emit shoulderMargSample(s);
        }
    }
    m_posS = std::max(m_posS, simS);
}

}  // namespace armrehab::ui
