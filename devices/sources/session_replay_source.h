// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Replay of a recorded (or simulated) session in real time, faster, paused or
// from a chosen time.

#include "devices/sources/sample_source.h"

#include <QElapsedTimer>
#include <QTimer>

#include <cstddef>
#include <filesystem>

namespace armrehab::devices {

/// Emits a SessionData's three streams merged in time order, paced by a wall
/// clock × speed.
///
/// Pacing: the replay position (session seconds) is
/// `anchorS + wallElapsedS × speed`; every tick (kTickMs) all samples with
/// t ≤ position are emitted, smallest t first across streams (ties: robot,
/// arm accelerometer, shoulder MARG). Each sample is emitted exactly once per
/// pass; finished() follows the last one. Start anchors at the earliest
/// sample of the session. Never busy-waits: a QTimer drives it, so it needs a
/// running event loop in its thread.
class SessionReplaySource : public SampleSource {
    Q_OBJECT
public:
    static constexpr int kTickMs = 10;  ///< timer period, ms

    explicit SessionReplaySource(QObject* parent = nullptr);
    explicit SessionReplaySource(core::SessionData session, QObject* parent = nullptr);

    /// Reads a session folder with core::readSession (throws what it throws:
    /// std::runtime_error naming file, line and problem).
    static SessionReplaySource* fromFolder(const std::filesystem::path& dir, QObject* parent = nullptr);

    /// Replaces the session (stops a running replay, position to the start).
    void setSession(core::SessionData session);
    [[nodiscard]] const core::SessionData& session() const noexcept { return m_session; }
    [[nodiscard]] bool hasSession() const noexcept { return m_hasSession; }

    [[nodiscard]] std::optional<core::SessionMeta> meta() const override;
    void start() override;
    void stop() override;

    /// Speed factor, > 0 (1 = real time). std::invalid_argument otherwise.
    void setSpeed(double factor);
    [[nodiscard]] double speed() const noexcept { return m_speed; }
    /// Holds the position; no sample is emitted until resume(). No-op unless running.
    void pause();
    void resume();
    /// Jumps to session time tS: every stream continues at its first sample
    /// with t ≥ tS; earlier samples are skipped (a backward seek emits the
    /// samples after tS again — that is what the user asked for). Meant for a
    /// running or paused replay; start() always begins at the session start.
    void seek(double tS);

    [[nodiscard]] bool isRunning() const noexcept { return m_running; }
    [[nodiscard]] bool isPaused() const noexcept { return m_paused; }
    /// Current replay position, session seconds.
    [[nodiscard]] double positionS() const;
    /// Time of the first sample of the session (0 if it has none), s.
    [[nodiscard]] double sessionStartS() const noexcept;

private:
    void onTick();
    void emitUpTo(double tS);
    void rebase();
    [[nodiscard]] bool exhausted() const noexcept;

    core::SessionData m_session;
    bool m_hasSession = false;
    std::size_t m_iRobot = 0;
    std::size_t m_iAcc = 0;
    std::size_t m_iMarg = 0;
    double m_speed = 1.0;
    double m_anchorS = 0.0;  ///< position when m_wall was (re)started, s
    bool m_running = false;
    bool m_paused = false;
    QElapsedTimer m_wall;
    QTimer m_timer;
};

}  // namespace armrehab::devices
