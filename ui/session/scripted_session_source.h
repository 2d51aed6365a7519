// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The virtual patient as the calibration wizard needs it (issue 13): a
// simulated session played part by part in the order the therapist works,
// not in the order the simulator wrote it. The wizard asks for the gyroscope
// (the unit at rest), then the magnetometer (the unit turned by hand), the
// dock, the placement and the reference pose; each part is played from a
// chosen start and then looped over a chosen span for as long as the step
// lasts (a still unit stays still, a turned unit keeps turning), and the next
// part follows when the step changes.
//
// Re-timing: the samples leave with t_out = t_sim + offset, and every jump to
// another part moves the offset so that each stream stays strictly increasing
// on the output clock (the session clock of the recording and of the wizard):
// the first sample after a jump is `kJumpGapS` after the newest sample
// already emitted. offsetS() gives the current part's offset, so a caller can
// put simulator times (a trial's interval) on the output clock.
//
// Timing: a 10 ms timer advances the simulated position by the wall time
// elapsed × speed (at most 50 ms of wall time × speed, ≥ 0.5 s, per tick, so a
// stalled event loop does not flood the consumers). Samples of the three streams leave
// merged in time order. pause() from inside a sample's handler takes effect
// before the next sample. GUI thread.

#include "devices/sources/sample_source.h"

#include <QElapsedTimer>
#include <QTimer>

#include <limits>

namespace armrehab::ui {

class ScriptedSessionSource : public devices::SampleSource {
    Q_OBJECT
public:
    static constexpr double kJumpGapS = 0.01;

    explicit ScriptedSessionSource(core::SessionData session, QObject* parent = nullptr);

    /// The meta the source announces (the simulation's until setMeta()).
    [[nodiscard]] std::optional<core::SessionMeta> meta() const override { return m_meta; }
    void setMeta(const core::SessionMeta& meta) { m_meta = meta; }
    /// Starts the timer (emission begins with the part set by play(), or the
    /// whole session from its first sample when none was set).
    void start() override;
    void stop() override;

    /// Plays from simulated time `fromS`, then loops over [loopStartS, loopEndS)
    /// (loopEndS ≤ loopStartS or infinite: no loop, the session plays to its end
    /// and finished() follows). Moves the offset (see above).
    void play(double fromS, double loopStartS, double loopEndS);
    void play(double fromS) { play(fromS, 0.0, 0.0); }
    /// Goes on from where it is (no jump, the offset stays) into a new loop.
    void continueInto(double loopStartS, double loopEndS);
    /// Playback factor (> 0; others are ignored).
    void setSpeed(double factor);
    void pause();
    void resume();
    [[nodiscard]] bool isPaused() const { return m_paused; }
    [[nodiscard]] bool isRunning() const { return m_running; }
    /// t_out − t_sim of the part playing now, s.
    [[nodiscard]] double offsetS() const { return m_offsetS; }
    /// Simulated position, s.
    [[nodiscard]] double positionS() const { return m_posS; }
    /// The output clock now, s: the position on the output clock plus the wall
    /// time × speed since the last tick (what the next tick will emit up to),
    /// so it runs continuously between the 10 ms ticks (the live view's
    /// display time follows it, #10). Stops while paused or stopped.
    [[nodiscard]] double clockS() const;
    /// Newest output time emitted (−inf before the first sample).
    [[nodiscard]] double lastOutS() const { return m_lastOutS; }
    [[nodiscard]] const core::SessionData& session() const { return m_session; }

private:
    void onTick();
    void emitUpTo(double simS);
    void seekIndices(double simS);
    [[nodiscard]] double endS() const;

    core::SessionData m_session;
    std::optional<core::SessionMeta> m_meta;
    QTimer m_timer;
    QElapsedTimer m_wall;
    double m_speed = 1.0;
    bool m_running = false, m_paused = false, m_finished = false;
    double m_posS = 0.0;
    double m_loopStartS = 0.0, m_loopEndS = 0.0;
    double m_offsetS = 0.0;
    double m_lastOutS = -std::numeric_limits<double>::infinity();
    std::size_t m_iRobot = 0, m_iArm = 0, m_iMarg = 0;
};

}  // namespace armrehab::ui
