// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/game/roulette_game.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace armrehab::ui {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Durations compare with this slack: sample times like 17.0 + 30 × 0.01 are
/// not exact in binary, and a dwell of "0.3 s" must end on the sample 0.3 s
/// after the entry, not one sample later. 1 ns is far below any sample period.
constexpr double kTimeEpsilonS = 1e-9;

/// SplitMix64: a tiny generator whose sequence is the same on every platform
/// and standard library (std::shuffle's is not), so a seed names one order.
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) : m_state(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    /// Uniform in [0, n) (n small: the modulo bias is negligible).
    int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }

private:
    std::uint64_t m_state;
};

void require(bool ok, const std::string& message) {
    if (!ok) throw std::invalid_argument("RouletteGame: " + message);
}

}  // namespace

std::vector<int> RouletteGame::makeTargetOrder(int targets, int movements, TargetOrderMode mode, std::uint64_t seed) {
    require(targets >= 2, "expected at least 2 targets, got " + std::to_string(targets));
    require(movements >= 1, "expected at least 1 movement, got " + std::to_string(movements));
    std::vector<int> order;
    order.reserve(static_cast<std::size_t>(movements));
    if (mode == TargetOrderMode::InTurn) {
        for (int m = 0; m < movements; ++m) order.push_back(m % targets);
        return order;
    }
    SplitMix64 rng(seed);
    while (static_cast<int>(order.size()) < movements) {
        std::vector<int> block(static_cast<std::size_t>(targets));
        for (int k = 0; k < targets; ++k) block[static_cast<std::size_t>(k)] = k;
        for (int i = targets - 1; i > 0; --i) std::swap(block[static_cast<std::size_t>(i)], block[static_cast<std::size_t>(rng.below(i + 1))]);
        if (!order.empty() && block.front() == order.back()) {
            // The same box twice in a row would not be a movement: swap it away.
            std::swap(block.front(), block[static_cast<std::size_t>(1 + rng.below(targets - 1))]);
        }
        for (int k : block) {
            if (static_cast<int>(order.size()) == movements) break;
            order.push_back(k);
        }
    }
    return order;
}

RouletteGame::RouletteGame(const core::ExerciseInfo& exercise, const RouletteGameParams& params)
    : m_exercise(exercise), m_params(params), m_cursor_r(exercise.center_r), m_lastSampleS(kNaN) {
    require(std::isfinite(exercise.radiusM) && exercise.radiusM > 0.0,
            "expected exercise radius_m > 0, got " + std::to_string(exercise.radiusM));
    require(exercise.center_r.allFinite(), "expected a finite exercise centre");
    require(params.centreZoneFraction > 0.0 && params.centreZoneFraction < 1.0,
            "expected centreZoneFraction in (0, 1), got " + std::to_string(params.centreZoneFraction));
    require(params.targetZoneFraction > 0.0 && params.targetZoneFraction < 1.0,
            "expected targetZoneFraction in (0, 1), got " + std::to_string(params.targetZoneFraction));
    require(params.targetZoneNeighbourCap > 0.0 && params.targetZoneNeighbourCap <= 0.5,
            "expected targetZoneNeighbourCap in (0, 0.5], got " + std::to_string(params.targetZoneNeighbourCap));
    require(params.exitHysteresis >= 1.0, "expected exitHysteresis ≥ 1, got " + std::to_string(params.exitHysteresis));
    require(params.pickDwellS >= 0.0, "expected pickDwellS ≥ 0, got " + std::to_string(params.pickDwellS));
    require(params.restS >= 0.0, "expected restS ≥ 0, got " + std::to_string(params.restS));
    require(params.slowMovementS > params.fastMovementS, "expected slowMovementS > fastMovementS");
    require(params.trial >= 1, "expected trial ≥ 1, got " + std::to_string(params.trial));
    if (params.explicitOrder.empty()) {
        m_order = makeTargetOrder(exercise.targets, exercise.movements, params.orderMode, params.seed);
    } else {
        require(exercise.targets >= 2, "expected at least 2 targets, got " + std::to_string(exercise.targets));
        require(static_cast<int>(params.explicitOrder.size()) == exercise.movements,
                "expected an explicit order of " + std::to_string(exercise.movements) + " targets, got " +
                    std::to_string(params.explicitOrder.size()));
        for (int k : params.explicitOrder) {
            require(k >= 0 && k < exercise.targets, "expected explicit order targets in [0, " +
                                                        std::to_string(exercise.targets) + "), got " + std::to_string(k));
        }
        m_order = params.explicitOrder;
    }
    const double R = exercise.radiusM;
    const double neighbourM = 2.0 * R * std::sin(std::numbers::pi / exercise.targets);
    m_centreZoneM = params.centreZoneFraction * R;
    m_targetZoneM = std::min(params.targetZoneFraction * R, params.targetZoneNeighbourCap * neighbourM);
}

Eigen::Vector3d RouletteGame::targetPosition_r(int k) const {
    const double a = 2.0 * std::numbers::pi * k / m_exercise.targets;
    return m_exercise.center_r + m_exercise.radiusM * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0);
}

double RouletteGame::distanceToCentreM(const Eigen::Vector3d& p) const {
    return (p.head<2>() - m_exercise.center_r.head<2>()).norm();
}

double RouletteGame::distanceToTargetM(const Eigen::Vector3d& p, int k) const {
    return (p.head<2>() - targetPosition_r(k).head<2>()).norm();
}

double RouletteGame::eventTime(double tS) const {
    if (!m_events.empty()) return std::max(tS, m_events.back().tS);
    return tS;
}

void RouletteGame::emitEvent(Events& out, double tS, core::SessionEventKind kind, int target) {
    const core::SessionEvent e{eventTime(tS), kind, target, m_params.trial};
    m_events.push_back(e);
    out.push_back(e);
}

bool RouletteGame::running() const noexcept {
    switch (m_phase) {
    case GamePhase::WaitingForCentre:
    case GamePhase::Reaching:
    case GamePhase::Holding:
    case GamePhase::Carrying:
    case GamePhase::Resting:
        return true;
    default:
        return false;
    }
}

int RouletteGame::litTarget() const noexcept {
    const GamePhase p = m_phase == GamePhase::Paused ? m_phaseBeforePause : m_phase;
    if (p == GamePhase::Reaching || p == GamePhase::Holding || p == GamePhase::Carrying) {
        return m_movements.back().target;
    }
    return -1;
}

bool RouletteGame::carrying() const noexcept {
    return m_phase == GamePhase::Carrying || (m_phase == GamePhase::Paused && m_phaseBeforePause == GamePhase::Carrying);
}

double RouletteGame::dwellFraction() const noexcept {
    if (m_phase != GamePhase::Holding) return 0.0;
    if (m_params.pickDwellS <= 0.0) return 1.0;
    return std::clamp((m_lastSampleS - m_dwellStartS) / m_params.pickDwellS, 0.0, 1.0);
}

int RouletteGame::maxScore() const noexcept { return m_exercise.movements * (m_params.basePoints + m_params.bonusPoints); }

GameFeedback RouletteGame::feedback() const noexcept {
    switch (m_phase) {
    case GamePhase::NotStarted: return GameFeedback::None;
    case GamePhase::WaitingForCentre: return GameFeedback::GoToCentre;
    case GamePhase::Reaching: return GameFeedback::ReachLitBox;
    case GamePhase::Holding: return GameFeedback::HoldToPick;
    case GamePhase::Carrying: return GameFeedback::BringToCentre;
    case GamePhase::Resting: return m_afterDelivery;
    case GamePhase::Paused: return GameFeedback::Paused;
    case GamePhase::Complete: return GameFeedback::TrialComplete;
    case GamePhase::Aborted: return GameFeedback::Aborted;
    }
    return GameFeedback::None;
}

RouletteGame::Events RouletteGame::start(double tS) {
    Events out;
    if (m_phase != GamePhase::NotStarted) return out;
    emitEvent(out, tS, core::SessionEventKind::TrialStart, -1);
    m_phase = GamePhase::WaitingForCentre;
    // The wrench may already be at the centre: light the first box now.
    if (m_hasCursor && distanceToCentreM(m_cursor_r) < m_centreZoneM) showNext(out, tS);
    return out;
}

void RouletteGame::showNext(Events& out, double tS) {
    const int target = m_order[static_cast<std::size_t>(m_completed)];
    emitEvent(out, tS, core::SessionEventKind::TargetShown, target);
    GameMovement m;
    m.target = target;
    m.shownS = out.back().tS;
    m.reachedS = m.pickedS = m.deliveredS = kNaN;
    m_movements.push_back(m);
    m_phase = GamePhase::Reaching;
}

void RouletteGame::deliver(Events& out, double tS) {
    GameMovement& m = m_movements.back();
    emitEvent(out, tS, core::SessionEventKind::TargetDelivered, m.target);
    m.deliveredS = out.back().tS;
    const double d = m.durationS();
    const double speed = std::clamp((m_params.slowMovementS - d) / (m_params.slowMovementS - m_params.fastMovementS), 0.0, 1.0);
    const int bonus = static_cast<int>(std::lround(speed * m_params.bonusPoints));
    m.points = m_params.basePoints + bonus;
    m_score += m.points;
    ++m_completed;
    const int left = m_exercise.movements - m_completed;
    if (left == 0) {
        emitEvent(out, tS, core::SessionEventKind::TrialEnd, -1);
        m_phase = GamePhase::Complete;
        return;
    }
    if (left == 1) m_afterDelivery = GameFeedback::LastBox;
    else if (m_completed == m_exercise.movements / 2 && m_exercise.movements >= 4) m_afterDelivery = GameFeedback::Halfway;
    else if (m_params.bonusPoints > 0 && bonus * 5 >= m_params.bonusPoints * 4) m_afterDelivery = GameFeedback::Quick;
    else m_afterDelivery = GameFeedback::WellDone;
    m_phase = GamePhase::Resting;
    m_restStartS = m.deliveredS;
}

RouletteGame::Events RouletteGame::update(double tS, const Eigen::Vector3d& p_r_ee) {
    Events out;
    if (!std::isfinite(tS) || !p_r_ee.allFinite()) return out;  // a flagged sample: nothing to see
    if (m_hasCursor && tS < m_lastSampleS) return out;
    m_cursor_r = p_r_ee;
    m_hasCursor = true;
    m_lastSampleS = tS;

    const double toCentre = distanceToCentreM(p_r_ee);
    switch (m_phase) {
    case GamePhase::WaitingForCentre:
        if (toCentre < m_centreZoneM) showNext(out, tS);
        break;
    case GamePhase::Resting:
        if (toCentre > m_centreZoneM * m_params.exitHysteresis) {
            m_phase = GamePhase::WaitingForCentre;  // left the centre before the next box lit
        } else if (tS - m_restStartS >= m_params.restS - kTimeEpsilonS) {
            showNext(out, tS);
        }
        break;
    case GamePhase::Reaching: {
        GameMovement& m = m_movements.back();
        if (distanceToTargetM(p_r_ee, m.target) < m_targetZoneM) {
            if (std::isnan(m.reachedS)) {
                emitEvent(out, tS, core::SessionEventKind::TargetReached, m.target);
                m.reachedS = out.back().tS;
            }
            m_phase = GamePhase::Holding;
            m_dwellStartS = tS;
            if (m_params.pickDwellS <= 0.0) {
                emitEvent(out, tS, core::SessionEventKind::TargetPicked, m.target);
                m.pickedS = out.back().tS;
                m_phase = GamePhase::Carrying;
            }
        }
        break;
    }
    case GamePhase::Holding: {
        GameMovement& m = m_movements.back();
        if (distanceToTargetM(p_r_ee, m.target) > m_targetZoneM * m_params.exitHysteresis) {
            m_phase = GamePhase::Reaching;  // left before the dwell: it starts again on re-entry
        } else if (tS - m_dwellStartS >= m_params.pickDwellS - kTimeEpsilonS) {
            emitEvent(out, tS, core::SessionEventKind::TargetPicked, m.target);
            m.pickedS = out.back().tS;
            m_phase = GamePhase::Carrying;
        }
        break;
    }
    case GamePhase::Carrying:
        if (toCentre < m_centreZoneM) deliver(out, tS);
        break;
    case GamePhase::NotStarted:
    case GamePhase::Paused:
    case GamePhase::Complete:
    case GamePhase::Aborted:
        break;
    }
    return out;
}

RouletteGame::Events RouletteGame::pause(double tS) {
    Events out;
    if (!running()) return out;
    emitEvent(out, tS, core::SessionEventKind::TrialPause, -1);
    m_pausedAtS = out.back().tS;
    m_phaseBeforePause = m_phase;
    m_phase = GamePhase::Paused;
    return out;
}

RouletteGame::Events RouletteGame::resume(double tS) {
    Events out;
    if (m_phase != GamePhase::Paused) return out;
    emitEvent(out, tS, core::SessionEventKind::TrialResume, -1);
    const double resumedS = out.back().tS;
    GamePhase p = m_phaseBeforePause;
    if (p == GamePhase::Reaching || p == GamePhase::Holding || p == GamePhase::Carrying) {
        m_movements.back().pausedS += resumedS - m_pausedAtS;
    }
    // A dwell must be continuous on running samples: it restarts at the next one in the box.
    if (p == GamePhase::Holding) p = GamePhase::Reaching;
    if (p == GamePhase::Resting) m_restStartS = resumedS;
    m_phase = p;
    return out;
}

RouletteGame::Events RouletteGame::abort(double tS) {
    Events out;
    if (m_phase == GamePhase::NotStarted || over()) return out;
    emitEvent(out, tS, core::SessionEventKind::TrialAbort, -1);
    m_phase = GamePhase::Aborted;
    return out;
}

}  // namespace armrehab::ui
