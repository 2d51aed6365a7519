// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// From a SampleSource to frames for the 3D view: the samples go into an
// OnlineReconstructor, and every display tick (~67 Hz) its newest output
// becomes an ArmFrame. One implementation for every source — the virtual
// patient, real devices, a replay — so the view shows the same chain whatever
// feeds it. GUI thread.

#include "ui/live/arm_frame.h"
#include "core/session/session_data.h"

#include <Eigen/Core>

#include <QObject>
#include <QString>
#include <QTimer>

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
    /// Takes the samples of `source` (which must outlive the feed) from now on;
    /// frames start after begin().
    explicit LiveFeed(devices::SampleSource& source, QObject* parent = nullptr);
    ~LiveFeed() override;

    /// Starts reconstructing with the session's facts (calibration happens when
    /// the reference pose has ended) and the display timer.
    void begin(const core::SessionMeta& meta);
    /// Feeds samples that arrived before begin() (e.g. those the calibration
    /// wizard saw), each stream in time order; call right after begin().
    void addSamples(const core::SessionData& samples);
    /// Stops the timer and drops the reconstructor.
    void end();
    [[nodiscard]] bool running() const { return m_timer.isActive(); }
    /// Why no frame can be shown yet ("waiting for the end of the reference pose"), empty once calibrated.
    [[nodiscard]] QString calibrationStatus() const;
    [[nodiscard]] quint64 framesEmitted() const { return m_frames; }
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
    void tick();

    QTimer m_timer;
    std::unique_ptr<core::OnlineReconstructor> m_online;
    quint64 m_frames = 0;
    quint32 m_inputFlags = 0;
    ArmFrame m_last;
};

}  // namespace armrehab::ui
