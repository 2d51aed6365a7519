// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One live session with real devices (or their emulators), the same object for
// the therapist's workstation and `armrehab-cli record` (issue 10):
//
//   roles (upper-arm unit, shoulder unit, robot endpoint)
//     → DeviceManager (drivers, reconnection, battery polls)
//     → LiveDeviceSource (one session clock, strictly increasing streams)
//     → SessionRecording (crash-safe contract folder, events.csv)
//
// LiveSession is itself a SampleSource: consumers (the live view's LiveFeed,
// a benchmark) connect to it before start() and see the devices' samples.
// Every `snapshotPeriodMs` it emits linkSnapshot(LiveSessionSnapshot), a value
// type registered as a metatype, so a widget in another thread receives it by
// queued connection and never calls into the device thread.
//
// Errors: start() returns false (and emits error()) when the session cannot
// start at all (no device, a robot address that does not resolve, a
// recording folder that cannot be created). A unit that cannot be opened or
// configured is reported by deviceFailed(device, message) with a specific
// message ("upper-arm sensor /dev/rfcomm0: cannot open /dev/rfcomm0: No such
// file or directory"); the other links keep streaming. A link lost later
// reconnects by itself and shows as "reconnecting" in the snapshot.
//
// Threads: a LiveSession lives in one thread with an event loop (the CLI's
// main thread, or the device thread of LiveSessionThread for the GUI); every
// method must be called in that thread, except sessionTimeS() (any thread).

#include "core/session/session_data.h"
#include "devices/device_manager.h"
#include "devices/recording/session_recording.h"
#include "devices/sources/live_device_source.h"

#include <QMetaType>
#include <QThread>
#include <QTimer>

#include <atomic>
#include <cstdint>
#include <functional>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

namespace armrehab::devices {

/// What a live session connects to and records. Empty strings: that link is not used.
struct LiveSessionSetup {
    QString upperArm;   ///< Bluetooth MAC ("00:06:66:…") or serial device (/dev/rfcomm0, an emulator's pty)
    QString shoulder;   ///< the same, for the MARG unit on the shoulder
    QString robot;      ///< HOST[:PORT] of the robot link (default port 47800)
    ShimmerConfig shimmer = [] {
        ShimmerConfig c;
        c.crcBytes = 2;  // both units append CRC-16 when their firmware supports it
        return c;
    }();  ///< rate, ranges, CRC, reconnection of both units (the role is set per unit)
    core::SessionMeta meta;             ///< subject, mounting, calibration timeline
    std::filesystem::path recordingDir; ///< session folder to create; empty: not recorded
    double startTimeS = 0.0;            ///< session time at start(), s (ignored when epochMs is set)
    /// Session time 0 as an instant on the system clock, ms since 1970 (UTC),
    /// shared with other tools (armrehab-cli record --epoch-ms, the emulators):
    /// the session clock then starts at "system time − epoch" read, to the
    /// microsecond, at the instant the clock starts — not at a start time
    /// computed earlier, which a start-up held up by a busy machine (≈ 10 ms
    /// seen, issue 11) would put late on every stream. Steady clock only
    /// (ignored with `clock`).
    std::optional<std::int64_t> epochMs;
    int snapshotPeriodMs = 500;         ///< period of linkSnapshot()
    int batteryPollMs = 60000;          ///< battery poll period of the sensors (protocol notes: 60 s)
    /// The clock the session clock counts (seconds, monotonic, thread-safe: it is
    /// read in the session's thread), e.g. wall time × speed for emulators that
    /// run faster than real time. Empty: the steady clock.
    std::function<double()> clock;
};

/// One device's link, as the status area shows it.
struct DeviceLinkSnapshot {
    enum class Device : std::uint8_t { UpperArm, Shoulder, Robot };
    enum class Status : std::uint8_t {
        Connecting,    ///< opening and configuring, no sample yet
        Streaming,     ///< samples flow
        Reconnecting,  ///< lost during the session; retrying by itself
        Failed,        ///< could not be opened or configured (see lastError)
        Stopped,       ///< the session is not running
    };
    Device device = Device::UpperArm;
    QString target;                  ///< address, path or HOST:PORT as given
    Status status = Status::Connecting;
    double batteryMilliVolt = 0.0;   ///< 0: unknown (the robot has none)
    double packetLossPercent = 0.0;  ///< lost / (received + lost) since start, %
    double lastSampleAgeS = -1.0;    ///< session time since the last sample; −1 before the first
    double latencyMs = 0.0;          ///< link latency estimate (see ClockAligner)
    std::uint64_t samples = 0;       ///< samples this device contributed to the session
    std::uint64_t reconnects = 0;    ///< reconnect attempts (sensors) or link losses (robot)
    QString lastError;               ///< the link's last problem, empty when none
};

/// Everything the GUI shows about a running session, by value.
struct LiveSessionSnapshot {
    double sessionTimeS = 0.0;
    bool running = false;
    std::vector<DeviceLinkSnapshot> links;  ///< only the devices of the setup, in the order upper arm, shoulder, robot
    bool recording = false;                 ///< a recording exists and has not failed or finished
    bool recordingPaused = false;
    QString recordingError;                 ///< why the recording stopped, empty when it did not
    RecordingStats rows;                    ///< rows written per stream, events
};

/// Short English name of a device ("upper-arm sensor", "shoulder sensor", "robot").
const char* deviceName(DeviceLinkSnapshot::Device device);
/// English name of a status ("streaming", "reconnecting", …).
const char* statusName(DeviceLinkSnapshot::Status status);

class LiveSession : public SampleSource {
    Q_OBJECT
public:
    explicit LiveSession(LiveSessionSetup setup, QObject* parent = nullptr);
    /// Stops the session (the recording is finished as "complete").
    ~LiveSession() override;

    [[nodiscard]] std::optional<core::SessionMeta> meta() const override { return m_setup.meta; }
    /// SampleSource::start(): see startSession().
    void start() override { startSession(); }
    /// Starts the session clock at setup.startTimeS, every link and the
    /// recording. Returns false, with error() emitted and errorString() set,
    /// when it cannot start at all. A second call while running does nothing.
    bool startSession();
    /// Finishes the recording ("complete") and disconnects every link. Idempotent.
    void stop() override;

    /// The session's facts once the calibration wizard has produced them (dock
    /// and reference-pose intervals on the session clock, mounting, subject,
    /// marg_calibration): replaces meta.json of the recording (still
    /// "running") and what meta() returns. Returns false, with the reason in
    /// `error`, when meta.json cannot be written (the previous one stays).
    bool updateMeta(const core::SessionMeta& meta, QString* error = nullptr);

    /// Pauses / resumes the recording of the sample streams from session time
    /// `atS` (the links keep streaming, the live view goes on); see
    /// SessionRecording::setPaused.
    void pauseRecording(double atS);
    void resumeRecording(double atS);

    /// The game's event `kind` (events.csv of session-format.md) at session time
    /// `t` (s; sessionTimeS() when it happened): written to events.csv when
    /// recording and sent to the robot as an EVENT datagram (retransmitted until
    /// acknowledged, docs/robot-protocol.md). @throws std::invalid_argument when
    /// the event breaks the contract (unknown kind, t before the previous event…).
    void appendEvent(double t, const QString& kind, int target, int trial);

    /// Session time now, s. Thread-safe.
    [[nodiscard]] double sessionTimeS() const;
    [[nodiscard]] bool running() const { return m_running; }
    [[nodiscard]] QString errorString() const { return m_error; }
    [[nodiscard]] LiveSessionSnapshot snapshot() const;
    [[nodiscard]] const LiveSessionSetup& setup() const { return m_setup; }

    /// The parts, for the CLI's summary and tests (null before start()).
    [[nodiscard]] DeviceManager* manager() const { return m_manager.get(); }
    [[nodiscard]] LiveDeviceSource* source() const { return m_source.get(); }
    [[nodiscard]] SessionRecording* recording() const { return m_recording.get(); }

signals:
    void linkSnapshot(const armrehab::devices::LiveSessionSnapshot& snapshot);
    /// A unit could not be opened or configured (never streamed); the others go on.
    void deviceFailed(armrehab::devices::DeviceLinkSnapshot::Device device, const QString& message);
    /// A problem during the session (a link lost, an event the robot did not acknowledge).
    void problem(const QString& message);
    /// The recording stopped on a write failure; the rows before it are kept.
    void recordingFailed(const QString& message);

private:
    void fail(const QString& message);
    void emitSnapshot();
    [[nodiscard]] DeviceLinkSnapshot shimmerLink(ShimmerRole role) const;

    LiveSessionSetup m_setup;
    std::unique_ptr<DeviceManager> m_manager;
    std::unique_ptr<LiveDeviceSource> m_source;
    std::unique_ptr<SessionRecording> m_recording;
    QTimer m_snapshotTimer;
    bool m_running = false;
    QString m_error;
    double m_lastSampleS[3] = {-1.0, -1.0, -1.0};  // session time of each device's last sample
    double m_lastEventS = -1e300;
    std::atomic<std::int64_t> m_originNs{0};
    std::atomic<double> m_startTimeS{0.0};  // session time at m_originNs (setup.startTimeS, or from setup.epochMs)
    std::atomic<const LiveDeviceSource*> m_clockSource{nullptr};  // setup.clock: the source counts it  // the source's clock origin, for sessionTimeS() from any thread
};

/// A LiveSession in its own thread, for the GUI: construction and destruction,
/// start and stop happen in the device thread; the GUI connects to session()'s
/// signals (queued connections: it never blocks on the devices) and calls the
/// methods below, which are thread-safe.
class LiveSessionThread : public QObject {
    Q_OBJECT
public:
    explicit LiveSessionThread(LiveSessionSetup setup, QObject* parent = nullptr);
    /// stop(), then ends the thread.
    ~LiveSessionThread() override;

    /// The session, living in the device thread: connect to its signals (they
    /// arrive queued in the receiver's thread); do not call its methods directly.
    [[nodiscard]] LiveSession* session() const { return m_session; }
    /// Starts the session in the device thread (asynchronous; problems arrive as
    /// session()->error() / deviceFailed()).
    void start();
    /// Finishes the recording and disconnects; returns when that is done. Idempotent.
    void stop();
    /// From sessionTimeS() at the call (queued to the device thread, where it
    /// may run later: the samples stamped from then on are left out).
    void pauseRecording();
    void resumeRecording();
    /// LiveSession::updateMeta in the device thread; waits for it (a file write).
    bool updateMeta(const core::SessionMeta& meta, QString* error = nullptr);
    /// Queued to the device thread; an event that breaks the contract is reported by problem().
    void appendEvent(double t, const QString& kind, int target, int trial);
    /// Session time now, s (thread-safe).
    [[nodiscard]] double sessionTimeS() const { return m_session->sessionTimeS(); }

private:
    QThread m_thread;
    LiveSession* m_session = nullptr;
};

}  // namespace armrehab::devices

Q_DECLARE_METATYPE(armrehab::devices::LiveSessionSnapshot)
Q_DECLARE_METATYPE(armrehab::devices::DeviceLinkSnapshot::Device)
