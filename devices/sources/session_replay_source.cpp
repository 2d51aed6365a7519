// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/sources/session_replay_source.h"

#include "core/session/session_io.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace armrehab::devices {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

template <typename Sample>
double headTime(const std::vector<Sample>& v, std::size_t i) noexcept {
    return i < v.size() ? v[i].t : kInf;
}

template <typename Sample>
std::size_t firstAtOrAfter(const std::vector<Sample>& v, double tS) {
    const auto it = std::lower_bound(v.begin(), v.end(), tS,
                                     [](const Sample& s, double t) { return s.t < t; });
    return static_cast<std::size_t>(it - v.begin());
}

}  // namespace

SessionReplaySource::SessionReplaySource(QObject* parent) : SampleSource(parent) {
    m_timer.setInterval(kTickMs);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &SessionReplaySource::onTick);
}

SessionReplaySource::SessionReplaySource(core::SessionData session, QObject* parent)
    : SessionReplaySource(parent) {
    setSession(std::move(session));
}

SessionReplaySource* SessionReplaySource::fromFolder(const std::filesystem::path& dir, QObject* parent) {
    return new SessionReplaySource(core::readSession(dir), parent);
}

void SessionReplaySource::setSession(core::SessionData session) {
    stop();
    m_session = std::move(session);
    m_hasSession = true;
    m_iRobot = m_iAcc = m_iMarg = 0;
    m_anchorS = sessionStartS();
}

std::optional<core::SessionMeta> SessionReplaySource::meta() const {
    if (!m_hasSession) return std::nullopt;
    return m_session.meta;
}

double SessionReplaySource::sessionStartS() const noexcept {
    const double t = std::min({headTime(m_session.robot, 0), headTime(m_session.armAcc, 0),
                               headTime(m_session.shoulderMarg, 0)});
    return t == kInf ? 0.0 : t;
}

void SessionReplaySource::start() {
    stop();
    m_iRobot = m_iAcc = m_iMarg = 0;
    m_anchorS = sessionStartS();
    m_running = true;
    m_paused = false;
    m_wall.start();
    emit started();
    if (!m_running) return;  // a receiver stopped us
    if (exhausted()) {
        m_running = false;
        emit finished();
        return;
    }
    m_timer.start();
}

void SessionReplaySource::stop() {
    m_timer.stop();
    m_running = false;
    m_paused = false;
}

void SessionReplaySource::setSpeed(double factor) {
    if (!(factor > 0.0) || factor == kInf) {
        throw std::invalid_argument("SessionReplaySource::setSpeed: expected a finite factor > 0, got " +
                                    std::to_string(factor));
    }
    rebase();  // keep the position continuous across the change
    m_speed = factor;
}

void SessionReplaySource::pause() {
    if (!m_running || m_paused) return;
    rebase();
    m_paused = true;
    m_timer.stop();
}

void SessionReplaySource::resume() {
    if (!m_running || !m_paused) return;
    m_paused = false;
    m_wall.start();
    m_timer.start();
}

void SessionReplaySource::seek(double tS) {
    m_iRobot = firstAtOrAfter(m_session.robot, tS);
    m_iAcc = firstAtOrAfter(m_session.armAcc, tS);
    m_iMarg = firstAtOrAfter(m_session.shoulderMarg, tS);
    m_anchorS = tS;
    if (m_wall.isValid()) m_wall.start();
}

double SessionReplaySource::positionS() const {
    if (!m_running || m_paused || !m_wall.isValid()) return m_anchorS;
    return m_anchorS + static_cast<double>(m_wall.nsecsElapsed()) * 1e-9 * m_speed;
}

void SessionReplaySource::rebase() {
    m_anchorS = positionS();
    if (m_running && !m_paused) m_wall.start();
}

bool SessionReplaySource::exhausted() const noexcept {
    return m_iRobot >= m_session.robot.size() && m_iAcc >= m_session.armAcc.size() &&
           m_iMarg >= m_session.shoulderMarg.size();
}

void SessionReplaySource::onTick() {
    if (!m_running || m_paused) return;
    emitUpTo(positionS());
    if (m_running && !m_paused && exhausted()) {
        stop();
        emit finished();
    }
}

void SessionReplaySource::emitUpTo(double tS) {
    // Receivers may stop, pause or seek from inside a slot (direct
    // connections), so the state is re-checked after every emission.
    while (m_running && !m_paused) {
        const double tR = headTime(m_session.robot, m_iRobot);
        const double tA = headTime(m_session.armAcc, m_iAcc);
        const double tM = headTime(m_session.shoulderMarg, m_iMarg);
        const double tNext = std::min({tR, tA, tM});
        if (tNext == kInf || tNext > tS) return;
        if (tR == tNext) {
            emit robotSample(m_session.robot[m_iRobot++]);
        } else if (tA == tNext) {
            emit armAccSample(m_session.armAcc[m_iAcc++]);
        } else {
            emit shoulderMargSample(m_session.shoulderMarg[m_iMarg++]);
        }
    }
}

}  // namespace armrehab::devices
