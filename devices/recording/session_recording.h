// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Records a running SampleSource (live devices, the virtual patient, a replay)
// into a session folder while the session runs (issue 4, item 7).
//
// Every sample the source emits becomes one row of its stream's CSV through a
// crash-safe SessionRecorder; a timer syncs the files at least every 0.5 s even
// when the streams pause (a sensor reconnecting), so a power loss loses at most
// the last second. The meta.json facts that become known during the session
// (the dock and reference-pose intervals of the calibration wizard) are written
// with updateMeta(). A write failure (disk full, I/O error) stops the
// recording at once with recordingFailed(message): every row written before
// stays, the folder is marked "interrupted", and the source keeps running (the
// live view does not depend on the disk).
//
// Thread: the thread of the source's signals (direct connections).

#include "core/session/session_data.h"
#include "devices/recording/session_recorder.h"
#include "devices/sources/sample_source.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <filesystem>
#include <limits>
#include <utility>
#include <vector>
#include <memory>

namespace armrehab::devices {

struct RecordingStats {
    std::uint64_t robot = 0, armAcc = 0, shoulderMarg = 0;  ///< rows written per stream
    std::uint64_t events = 0;                               ///< rows of events.csv
    std::uint64_t skippedWhilePaused = 0;                   ///< samples not written because the recording was paused
    double lastTimeS = 0.0;                                 ///< latest sample time written, s
};

/// The contract's meta.json text for `meta` (core's writer).
std::string sessionMetaJsonText(const core::SessionMeta& meta);

class SessionRecording : public QObject {
    Q_OBJECT
public:
    /// Creates `dir` with meta.json and the CSV headers and starts taking the
    /// source's samples. @throws std::runtime_error naming the file and the
    /// system error (e.g. the folder already holds a session, no space).
    SessionRecording(SampleSource& source, const std::filesystem::path& dir, const core::SessionMeta& meta,
                     QObject* parent = nullptr);
    /// Finishes the recording if finish() was not called (the session is "complete").
    ~SessionRecording() override;
    SessionRecording(const SessionRecording&) = delete;
    SessionRecording& operator=(const SessionRecording&) = delete;

    /// Replaces meta.json (still "running"). @throws std::runtime_error on I/O
    /// errors (the previous meta.json stays), std::logic_error after finish().
    void updateMeta(const core::SessionMeta& meta);
    /// Stops taking samples, syncs and marks the session "complete". No-op after a failure.
    void finish();

    /// Pauses the sample streams from session time `atS` (s), or resumes them
    /// from `atS`: no sample stamped in [pause, resume) becomes a row, every
    /// other one does, whenever it arrives (a link's samples can arrive late,
    /// and the thread that records them can be held up, by a disk sync on a
    /// busy machine, past the resume itself). The rows before a pause reach the
    /// disk now; events are still recorded while paused (trial_pause,
    /// trial_resume). The gap reads as missing samples (the contract allows
    /// gaps). `atS` NaN: the latest sample time written (pause) or seen (resume).
    void setPaused(bool paused, double atS = std::numeric_limits<double>::quiet_NaN());
    [[nodiscard]] bool isPaused() const { return m_paused; }

    /// One row of events.csv (session-format.md): `t` on the session clock.
    /// @throws std::invalid_argument when the event breaks the contract
    /// (nothing written, the recording goes on). Returns false when the
    /// recording has ended or failed (the failure is reported by recordingFailed()).
    bool appendEvent(double t, const QString& kind, int target, int trial);

    [[nodiscard]] bool hasFailed() const { return !m_error.isEmpty(); }
    [[nodiscard]] QString errorString() const { return m_error; }
    [[nodiscard]] bool isFinished() const { return m_finished; }
    [[nodiscard]] const RecordingStats& stats() const { return m_stats; }

signals:
    /// The recording stopped because a write failed; `message` names the file and the cause.
    void recordingFailed(const QString& message);

private:
    template <typename F>
    void guarded(double t, F&& write);
    void disconnectSource();
    void fail(const QString& message);

    std::unique_ptr<SessionRecorder> m_recorder;
    QTimer m_syncTimer;
    QList<QMetaObject::Connection> m_connections;
    RecordingStats m_stats;
    QString m_error;
    bool m_finished = false;
    bool m_paused = false;
    double m_pausedFromS = 0.0;                             ///< the open pause's start, s
    std::vector<std::pair<double, double>> m_pauses;        ///< closed pauses [from, to), s
    double m_latestSeenS = 0.0;                             ///< latest sample time seen, written or not
    double m_lastEventS = -1e300;
};

}  // namespace armrehab::devices
