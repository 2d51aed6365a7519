// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/live/frame_playout.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace armrehab::ui {
namespace {

/// The pose a fraction u of the way from a to b (u in [0, 2]: past 1 it
/// extrapolates), at time tS.
ArmFrame interpolate(const ArmFrame& a, const ArmFrame& b, double u, double tS) {
    ArmFrame f;
    f.tS = tS;
    f.valid = true;
    const auto lerp = [u](const auto& x, const auto& y) { return (x + u * (y - x)).eval(); };
    f.shoulder_r = lerp(a.shoulder_r, b.shoulder_r);
    f.elbow_r = lerp(a.elbow_r, b.elbow_r);
    f.wrist_r = lerp(a.wrist_r, b.wrist_r);
    f.handle_r = lerp(a.handle_r, b.handle_r);
    f.qRad = lerp(a.qRad, b.qRad);
    // Eigen's slerp takes the shorter arc and, for u > 1, goes on along it.
    f.q_r_s0 = a.q_r_s0.slerp(u, b.q_r_s0).normalized();
    // The reference is the calibration's: the same in both unless a new
    // calibration arrived between them, then the newer one.
    f.referenceShoulder_r = b.referenceShoulder_r;
    f.shoulderDisplacementM = (f.shoulder_r - f.referenceShoulder_r).norm();
    return f;
}

ArmFrame invalidAt(double tS) {
    ArmFrame f;
    f.tS = tS;
    f.valid = false;
    return f;
}

}  // namespace

void FrameHistory::push(const ArmFrame& sample) {
    if (!std::isfinite(sample.tS)) return;
    if (!m_samples.empty() && sample.tS <= m_samples.back().tS) return;
    m_samples.push_back(sample);
    while (m_samples.size() > kMaxSamples) m_samples.pop_front();
    updatePeriod();
}

void FrameHistory::clear() {
    m_samples.clear();
    m_periodS = 0.0;
}

void FrameHistory::updatePeriod() {
    const std::size_t n = std::min(m_samples.size() - 1, kPeriodSpacings);
    if (n == 0) {
        m_periodS = 0.0;
        return;
    }
    std::array<double, kPeriodSpacings> spacing{};
    const std::size_t last = m_samples.size() - 1;
    for (std::size_t k = 0; k < n; ++k) spacing[k] = m_samples[last - k].tS - m_samples[last - k - 1].tS;
    const auto mid = spacing.begin() + static_cast<std::ptrdiff_t>(n / 2);
    std::nth_element(spacing.begin(), mid, spacing.begin() + static_cast<std::ptrdiff_t>(n));
    m_periodS = *mid;
}

std::optional<ArmFrame> FrameHistory::at(double tS) const {
    if (m_samples.empty() || !std::isfinite(tS) || tS < m_samples.front().tS) return std::nullopt;
    const auto it = std::lower_bound(m_samples.begin(), m_samples.end(), tS,
                                     [](const ArmFrame& s, double t) { return s.tS < t; });
    if (it != m_samples.end() && it->tS == tS) return *it;
    const double gapS = kGapPeriods * m_periodS;
    if (it == m_samples.end()) {
        // Past the newest: at most one period, from the two newest samples.
        if (m_samples.size() < 2 || tS - m_samples.back().tS > m_periodS) return std::nullopt;
        const ArmFrame& a = m_samples[m_samples.size() - 2];
        const ArmFrame& b = m_samples.back();
        if (!a.valid || !b.valid || b.tS - a.tS > gapS) return invalidAt(tS);
        return interpolate(a, b, (tS - a.tS) / (b.tS - a.tS), tS);
    }
    const ArmFrame& b = *it;
    const ArmFrame& a = *(it - 1);  // it != begin(): tS > front().tS
    if (!a.valid || !b.valid || b.tS - a.tS > gapS) return invalidAt(tS);
    return interpolate(a, b, (tS - a.tS) / (b.tS - a.tS), tS);
}

void FrameHistory::dropBefore(double tS) {
    while (m_samples.size() >= 2 && m_samples[1].tS <= tS) m_samples.pop_front();
}

void PlayoutClock::reset() {
    m_lags.clear();
    m_delayS = 0.0;
    m_haveDelay = false;
    m_lastClockS = 0.0;
    m_warmUntilS = 0.0;
    m_lastDisplayS.reset();
}

void PlayoutClock::restart(double clockS, double lagS) {
    m_lags.clear();
    m_lags.push_back({clockS, lagS});
    m_delayS = lagS + kMarginS;
    m_haveDelay = true;
    m_warmUntilS = clockS + kWarmUpS;
}

std::optional<double> PlayoutClock::tick(double clockS, double newestS) {
    if (!std::isfinite(clockS) || !std::isfinite(newestS)) return std::nullopt;
    const double lagS = clockS - newestS;
    if (m_haveDelay && clockS < m_lastClockS) {
        // The clock went back: another session, a loop, a seek back. A new timeline.
        restart(clockS, lagS);
        m_lastDisplayS.reset();
    } else if (!m_haveDelay || clockS - m_lastClockS > kLeapS) {
        restart(clockS, lagS);
    } else {
        const double advanceS = clockS - m_lastClockS;
        m_lags.push_back({clockS, lagS});
        while (m_lags.front().clockS < clockS - kLagWindowS) m_lags.pop_front();
        double maxLagS = lagS;
        for (const Lag& l : m_lags) maxLagS = std::max(maxLagS, l.lagS);
        const double wantS = maxLagS + kMarginS;
        if (clockS < m_warmUntilS) {
            m_delayS = wantS;  // nothing shown yet: no smoothness to keep
        } else if (m_delayS - lagS > kSnapS) {
            // Far behind the newest sample: measure again (and forget the lags
            // that made the delay long, or it would come back).
            restart(clockS, lagS);
        } else if (wantS > m_delayS) {
            m_delayS = std::min(wantS, m_delayS + kSlew * advanceS);
        } else if (wantS < m_delayS - kHysteresisS) {
            m_delayS = std::max(wantS, m_delayS - kSlew * advanceS);
        }
    }
    m_lastClockS = clockS;
    if (clockS < m_warmUntilS) return std::nullopt;
    const double displayS = clockS - m_delayS;
    if (m_lastDisplayS && displayS <= *m_lastDisplayS) return std::nullopt;
    m_lastDisplayS = displayS;
    return displayS;
}

}  // namespace armrehab::ui
