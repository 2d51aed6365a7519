// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/alerts/compensation_monitor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace armrehab::ui {
namespace {

// A gap between valid frames longer than this (a dropped link) counts as this
// long in a movement's time shares, so a pause is not taken as compensation.
constexpr double kMaxFrameGapS = 0.25;

CompensationMonitor::Params checked(const CompensationMonitor::Params& p) {
    auto fail = [](const std::string& what) { throw std::invalid_argument("CompensationMonitor: " + what); };
    if (!(std::isfinite(p.cautionM) && std::isfinite(p.alertM) && p.cautionM > 0.0 && p.alertM > p.cautionM))
        fail("expected 0 < caution < alert (m), got caution " + std::to_string(p.cautionM) + ", alert " +
             std::to_string(p.alertM));
    if (!(std::isfinite(p.hysteresisM) && p.hysteresisM >= 0.0 && p.hysteresisM < p.cautionM))
        fail("expected 0 <= hysteresis < caution (m), got " + std::to_string(p.hysteresisM));
    if (!(std::isfinite(p.minDurationS) && p.minDurationS >= 0.0))
        fail("expected minDurationS >= 0 s, got " + std::to_string(p.minDurationS));
    if (!(std::isfinite(p.ruleFraction) && p.ruleFraction >= 0.0 && p.ruleFraction <= 1.0))
        fail("expected a rule fraction in [0, 1], got " + std::to_string(p.ruleFraction));
    return p;
}

}  // namespace

CompensationMonitor::CompensationMonitor(QObject* parent) : CompensationMonitor(Params{}, parent) {}

CompensationMonitor::CompensationMonitor(const Params& params, QObject* parent)
    : QObject(parent), m_params(checked(params)) {}

void CompensationMonitor::setParams(const Params& params) { m_params = checked(params); }

void CompensationMonitor::addFrame(const ArmFrame& frame) {
    const double d = frame.shoulderDisplacementM;
    if (!frame.valid || !std::isfinite(d) || d < 0.0 || !std::isfinite(frame.tS)) {
        ++m_ignored;
        return;
    }
    const double t = frame.tS;
    if (m_hasLast && t < m_lastS) reset();  // the clock went back: a new session or a replay sought back
    const double dt = m_hasLast ? std::min(t - m_lastS, kMaxFrameGapS) : 0.0;
    m_hasLast = true;
    m_lastS = t;
    m_lastDisplacementM = d;

    // The movement's shares use the plain thresholds, as the offline analysis does.
    if (m_inMovement) {
        m_movementTimeS += dt;
        if (d > m_params.cautionM) m_timeAboveCautionS += dt;
        if (d > m_params.alertM) m_timeAboveAlertS += dt;
        m_movementPeakM = std::max(m_movementPeakM, d);
    }

    // Raw state with hysteresis.
    const double h = m_params.hysteresisM;
    m_aboveAlert = m_aboveAlert ? d >= m_params.alertM - h : d > m_params.alertM;
    m_aboveCaution = m_aboveAlert || (m_aboveCaution ? d >= m_params.cautionM - h : d > m_params.cautionM);
    if (m_aboveCaution) {
        if (!m_cautionSinceS) {
            m_cautionSinceS = t;
            m_runPeakM = d;
            m_runMovement = m_movement;
            m_runTarget = m_target;
        }
        m_runPeakM = std::max(m_runPeakM, d);
    } else {
        m_cautionSinceS.reset();
        m_runPeakM = 0.0;
    }
    if (m_aboveAlert) {
        if (!m_alertSinceS) m_alertSinceS = t;
    } else {
        m_alertSinceS.reset();
    }

    // The level shown: held long enough going up, immediate going down (the
    // hysteresis already keeps it from flickering).
    AlertLevel level = AlertLevel::Normal;
    // 1e-9 s: frames exactly minDurationS after the onset count despite rounding.
    if (m_cautionSinceS && t - *m_cautionSinceS >= m_params.minDurationS - 1e-9) level = AlertLevel::Caution;
    if (m_alertSinceS && t - *m_alertSinceS >= m_params.minDurationS - 1e-9) level = AlertLevel::Alert;

    if (level != AlertLevel::Normal && !m_episode) {
        m_episode = true;
        m_current = LiveCompensationEvent{};
        m_current.startS = *m_cautionSinceS;  // back-dated to the onset, not the confirmation
        m_current.movementIndex = m_runMovement;
        m_current.targetIndex = m_runTarget;
        m_current.level = level;
        m_episodePeakM = m_runPeakM;
    }
    if (m_episode) {
        m_episodePeakM = std::max(m_episodePeakM, d);
        m_current.level = std::max(m_current.level, level);
    }
    setLevel(level, t);
    if (level == AlertLevel::Normal && m_episode) closeEpisode(t);
}

void CompensationMonitor::setLevel(AlertLevel level, double tS) {
    if (level == m_level) return;
    m_level = level;
    emit levelChanged(level, tS);
}

void CompensationMonitor::closeEpisode(double endS) {
    m_episode = false;
    m_current.endS = endS;
    m_current.peakDisplacementM = m_episodePeakM;
    m_episodePeakM = 0.0;
    emit compensationEvent(m_current);
}

void CompensationMonitor::closeMovement() {
    if (!m_inMovement) return;
    MovementAssessment a;
    a.movementIndex = m_movement;
    a.targetIndex = m_target;
    a.startS = m_movementStartS;
    a.endS = m_lastS;
    if (m_movementTimeS > 0.0) {
        a.fractionAboveCaution = m_timeAboveCautionS / m_movementTimeS;
        a.fractionAboveAlert = m_timeAboveAlertS / m_movementTimeS;
    }
    a.peakDisplacementM = m_movementPeakM;
    if (a.fractionAboveAlert > m_params.ruleFraction) {
        a.ruleLevel = AlertLevel::Alert;
    } else if (a.fractionAboveCaution > m_params.ruleFraction) {
        a.ruleLevel = AlertLevel::Caution;
    }
    m_inMovement = false;
    emit movementAssessed(a);
}

void CompensationMonitor::setMovement(std::optional<int> movementIndex, std::optional<int> targetIndex) {
    closeMovement();
    m_movement = movementIndex;
    m_target = targetIndex;
    if (movementIndex) {
        m_inMovement = true;
        m_movementStartS = m_lastS;
        m_movementTimeS = 0.0;
        m_timeAboveCautionS = 0.0;
        m_timeAboveAlertS = 0.0;
        m_movementPeakM = 0.0;
    }
}

void CompensationMonitor::endTrial() {
    if (m_episode) closeEpisode(m_lastS);
    closeMovement();
    m_movement.reset();
    m_target.reset();
    m_aboveCaution = m_aboveAlert = false;
    m_cautionSinceS.reset();
    m_alertSinceS.reset();
    setLevel(AlertLevel::Normal, m_lastS);
}

void CompensationMonitor::reset() {
    const double t = m_lastS;
    m_episode = false;
    m_inMovement = false;
    m_movement.reset();
    m_target.reset();
    m_aboveCaution = m_aboveAlert = false;
    m_cautionSinceS.reset();
    m_alertSinceS.reset();
    m_runPeakM = 0.0;
    m_episodePeakM = 0.0;
    m_hasLast = false;
    m_lastS = 0.0;
    m_lastDisplacementM = 0.0;
    setLevel(AlertLevel::Normal, t);
}

}  // namespace armrehab::ui
