// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One interface for everything that produces session samples (issue 4, item 4):
// real devices, the virtual patient in real time and replay of a recording.
// Consumers (recorder, reconstruction, UI) connect to these signals only and do
// not care where the samples come from.

#include "core/session/session_data.h"

#include <QMetaType>
#include <QObject>
#include <QString>

#include <optional>

namespace armrehab::devices {

/// Abstract source of the three session streams on the session clock.
///
/// Contract for implementations: every sample's `t` is in seconds on the
/// session clock; within one stream times strictly increase; started() is
/// emitted once per start() before the first sample, finished() once when the
/// source has nothing more to emit (never after stop()). Errors are reported
/// with error(message) rather than thrown from slots or timers.
class SampleSource : public QObject {
    Q_OBJECT
public:
    explicit SampleSource(QObject* parent = nullptr);
    ~SampleSource() override;

    /// The session's meta (lengths, mounting, reference pose) when the source
    /// knows it; std::nullopt for live devices before calibration or a
    /// simulation that has not finished yet.
    [[nodiscard]] virtual std::optional<core::SessionMeta> meta() const = 0;

    /// Begins (or restarts) emission. Asynchronous: returns at once.
    virtual void start() = 0;
    /// Stops emission; no signal of this source follows until the next start().
    virtual void stop() = 0;

signals:
    void robotSample(const armrehab::core::RobotSample& sample);
    void armAccSample(const armrehab::core::AccSample& sample);
    void shoulderMargSample(const armrehab::core::MargSample& sample);
    void started();
    void finished();
    void error(const QString& message);
};

}  // namespace armrehab::devices

Q_DECLARE_METATYPE(armrehab::core::RobotSample)
Q_DECLARE_METATYPE(armrehab::core::AccSample)
Q_DECLARE_METATYPE(armrehab::core::MargSample)
