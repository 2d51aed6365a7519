// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// From a SampleSource to frames for the 3D view: the samples go into an
// OnlineReconstructor, its output samples into a short playout history
// (frame_playout.h), and every display tick (a little faster than the screen
// refreshes, ~67 Hz on a 60 Hz screen) the pose at the display time — the
// session clock a steady delay behind the newest output — becomes an
// ArmFrame, interpolated between the output samples around it. So the view
// gets a new, true-to-time pose at every tick however the source bunches its
// samples (#10). One implementation for every source — the virtual patient,
// real devices, a replay — so the view shows the same chain whatever feeds
// it. GUI thread.

#include "ui/live/arm_frame.h"
#include "ui/live/frame_playout.h"
#include "core/session/session_data.h"

#include <Eigen/Core>

#include <QObject>
#include <QString>
#include <QTimer>

#include <functional>
#include <memory>

namespace armrehab::core {
class OnlineReconstructor;
}
namespace armrehab::devices {
class SampleSource;
}

namespace armrehab::ui {


class LiveFeed : public QObject {
    Q_OBJECT
public:
    /// The session clock now, s: the clock the source's sample times are on,
    /// read continuously (not only when samples arrive), e.g. a replay's
    /// position or the devices' session time. It may stop (paused), go back
    /// (a new session, a loop) or leap (a seek).
    using SessionClock = std::function<double()>;

    /// Takes the samples of `source` (which must outlive the feed) from now on;
    /// frames start after begin(). `clock` drives the display time.
    LiveFeed(devices::SampleSource& source, SessionClock clock, QObject* parent = nullptr);
    ~LiveFeed() override;

    /// The display tick for a screen that refreshes at refreshHz: about 10 %
    /// faster than the screen, so that every refresh finds a new frame (the
    /// timer is not synchronised with the refresh), at least 60 Hz (#10) and at
    /// most ~90 Hz (a software-rendered frame costs ~7 ms of CPU), ms.
    /// A refresh rate that is not a positive number counts as 60 Hz.
    static int displayIntervalMs(double refreshHz);

    /// Starts reconstructing with the session's facts (calibration happens when
    /// the reference pose has ended) and the display timer (its interval from
    /// the primary screen's refresh rate, 15 ms without a screen).
    void begin(const core::SessionMeta& meta);
    /// Feeds samples that arrived before begin() (e.g. those the calibration
    /// wizard saw), each stream in time order; call right after begin().
    void addSamples(const core::SessionData& samples);
    /// Stops the timer and drops the reconstructor.
    void end();
    [[nodiscard]] bool running() const { return m_online != nullptr; }
    /// The display timer's interval, ms.
    [[nodiscard]] int displayIntervalMs() const { return m_timer.interval(); }
    /// Off: the timer does not tick and the caller calls displayTick() (tests
    /// driving a simulated clock). On by default.
    void setDisplayTimerEnabled(bool on);
    /// One display tick: the reconstructor's new output joins the history and
    /// the pose at the display time is emitted as frameReady() — unless the
    /// clock has not advanced (paused) or the display time is more than one
    /// sample period past the newest output (the source stalled).
    void displayTick();
    /// Why no frame can be shown yet ("waiting for the end of the reference pose"), empty once calibrated.
    [[nodiscard]] QString calibrationStatus() const;
    [[nodiscard]] quint64 framesEmitted() const { return m_frames; }
    /// Output samples of the reconstruction received so far (since begin()).
    [[nodiscard]] quint64 outputSamples() const { return m_outputs; }
    /// The display's delay behind the session clock, s (the reconstruction's
    /// look-ahead plus the playout buffer); 0 before the first frame.
    [[nodiscard]] double displayDelayS() const { return m_playout.delayS(); }
    [[nodiscard]] const ArmFrame& lastFrame() const { return m_last; }
    /// The input checks' flags so far (core::InputFlags: a wrong unit or an
    /// implausible reading on a stream), 0 while every stream looks right.
    [[nodiscard]] quint32 inputFlags() const { return m_inputFlags; }

signals:
    void frameReady(const armrehab::ui::ArmFrame& frame);
    /// The input checks found a new problem (or the flags changed): a device
    /// problem to show, e.g. a sensor that streams in g instead of m/s².
    void inputFlagsChanged(quint32 flags);

private:
    SessionClock m_clock;
    QTimer m_timer;
    bool m_timerEnabled = true;
    std::unique_ptr<core::OnlineReconstructor> m_online;
    FrameHistory m_history;
    PlayoutClock m_playout;
    quint64 m_frames = 0;
    quint64 m_outputs = 0;
    quint32 m_inputFlags = 0;
    ArmFrame m_last;
};

}  // namespace armrehab::ui
