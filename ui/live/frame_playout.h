// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The live view's playout (#10): the online reconstruction's output arrives in
// bursts (the sources deliver several samples at once, and the reconstructor
// releases them when its look-ahead is covered), but a display wants one new,
// true-to-time pose at every screen refresh. As a video or game-network client
// does, the feed keeps the last few output samples (FrameHistory) and shows,
// at every display tick, the pose at a display time that follows the session
// clock at a small, steady delay behind the newest output (PlayoutClock),
// interpolated between the two output samples around it.
//
// No Qt, no clock of its own: the caller reads the session clock and drives
// the ticks, so both classes are tested with a simulated clock.

#include "ui/live/arm_frame.h"

#include <cstddef>
#include <deque>
#include <optional>

namespace armrehab::ui {

/// The newest output samples of the online reconstruction, and the pose
/// between them.
///
/// Interpolation between the two samples around t: positions (shoulder,
/// elbow, wrist, handle) and joint angles linear, the shoulder orientation by
/// slerp; the displacement is recomputed from the interpolated shoulder. Past
/// the newest sample the two newest are extrapolated by at most one sample
/// period, never more. An invalid sample, or two neighbours further apart than
/// kGapPeriods sample periods (the device stalled, samples were dropped), give
/// an invalid frame for every time between them: the view never draws an arm
/// the patient did not have.
class FrameHistory {
public:
    /// Two samples further apart than this many periods are a gap.
    static constexpr double kGapPeriods = 2.5;
    /// Spacings the period estimate uses (their median: robust to a dropped sample).
    static constexpr std::size_t kPeriodSpacings = 16;
    /// Most samples kept (20 s at 100 Hz): a display stuck far behind cannot
    /// make the history grow without bound.
    static constexpr std::size_t kMaxSamples = 2000;

    /// Appends an output sample (its tS on the session clock, s). A sample not
    /// after the newest, or with a non-finite time, is ignored (the stream is
    /// in time order; a new session starts with clear()).
    void push(const ArmFrame& sample);
    void clear();
    [[nodiscard]] bool empty() const { return m_samples.empty(); }
    [[nodiscard]] std::size_t size() const { return m_samples.size(); }
    /// Time of the newest sample, s (undefined when empty()).
    [[nodiscard]] double newestS() const { return m_samples.back().tS; }
    [[nodiscard]] double oldestS() const { return m_samples.front().tS; }
    /// The sample period: median spacing of the newest samples, s (0 with fewer than two).
    [[nodiscard]] double periodS() const { return m_periodS; }

    /// The pose at session time tS (frame.tS = tS): interpolated, or an
    /// invalid frame across an invalid sample or a gap; std::nullopt before
    /// the oldest sample or more than one period after the newest.
    [[nodiscard]] std::optional<ArmFrame> at(double tS) const;

    /// Forgets the samples no display time at or after tS needs (keeps the one
    /// at or before tS, for the interpolation).
    void dropBefore(double tS);

private:
    void updatePeriod();

    std::deque<ArmFrame> m_samples;
    double m_periodS = 0.0;
};

/// The display time of each tick: the session clock minus a delay that keeps
/// the display just behind the newest output sample.
///
/// The delay is the largest lag of the newest sample behind the clock seen
/// over the last kLagWindowS (a burst source's lag is a saw-tooth: the display
/// must stay behind its low point), so in steady state it is constant and the
/// display times of evenly spaced ticks are evenly spaced. It grows (the
/// source became burstier) and shrinks (by more than kHysteresisS) by at most
/// kSlew of the clock's advance, so the display time keeps running at
/// 1 ± kSlew of the session's pace: smooth, never backwards.
///
/// It is measured afresh (a warm-up of kWarmUpS of clock in which the lags
/// are only watched, no display time is returned, and the delay starts at
/// their largest) at the first tick, when the display has fallen more than
/// kSnapS behind the newest sample (a replay sped up, the end of a long
/// stall), or when the clock went back or leapt by more than kLeapS (a new
/// session, a loop, a seek). A stall of the source is not waited for: the display stops at most
/// one sample period past the newest sample (FrameHistory) and, when samples
/// flow again, goes on at the same delay behind the clock — it stays live
/// rather than replaying late poses.
class PlayoutClock {
public:
    static constexpr double kLagWindowS = 1.0;   ///< window of the lag's maximum, session s
    static constexpr double kSlew = 0.1;         ///< max change of the delay per second of clock
    static constexpr double kHysteresisS = 0.01; ///< excess delay tolerated before it shrinks, s
    static constexpr double kMarginS = 0.001;    ///< delay beyond the largest lag, s
    static constexpr double kSnapS = 0.25;       ///< display this far from the newest sample: set the delay
    static constexpr double kLeapS = 1.0;        ///< clock advance between ticks that restarts the playout, s
    static constexpr double kWarmUpS = 0.25;     ///< clock watched before the first display time of a restart, s

    /// Display time for a tick at session-clock reading clockS, given the
    /// newest output sample's time newestS (both s). std::nullopt during a
    /// warm-up and when the clock has not advanced since the last display time
    /// returned (paused), so every time returned is later than the one before
    /// (until reset() or the clock going back).
    std::optional<double> tick(double clockS, double newestS);
    /// Forgets the delay and the last display time (a new session).
    void reset();
    /// The current delay, s (0 before the first tick).
    [[nodiscard]] double delayS() const { return m_delayS; }

private:
    struct Lag {
        double clockS;
        double lagS;
    };
    std::deque<Lag> m_lags;
    double m_delayS = 0.0;
    bool m_haveDelay = false;
    double m_lastClockS = 0.0;
    double m_warmUntilS = 0.0;
    std::optional<double> m_lastDisplayS;

    void restart(double clockS, double lagS);
};

}  // namespace armrehab::ui
