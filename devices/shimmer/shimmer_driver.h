// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shimmer3 driver: one unit over Bluetooth RFCOMM (QBluetoothSocket, serial-port
// UUID) or a serial device (/dev/rfcomm0, a pty of the emulator).
//
// The connect sequence follows shimmer3-protocol.md §5: stop, hardware version,
// firmware version, board id (generation), ACK prefix off, optional CRC, rate,
// sensors, ranges (config bytes), all calibration, inquiry, start. Each command
// waits for its ACK/reply with a timeout (one retry). Samples are calibrated to
// SI units in the sensor frame and stamped with the session clock (ClockAligner,
// with the link's latency measured by round trips while streaming: see
// ShimmerConfig::clockPingMs);
// loss is counted from timestamp gaps, also across reconnects (the device RTC
// keeps running). With autoReconnect the driver reopens the link with
// exponential backoff after a loss and resumes streaming.
//
// Thread: lives in one thread with an event loop (a device thread); all signals
// are emitted from it. A sink callback, if set, is called synchronously in that
// thread for each sample (lowest latency, for a lock-free hand-off).

#include "devices/clock/clock_aligner.h"
#include "devices/shimmer/shimmer_capture.h"
#include "devices/shimmer/shimmer_protocol.h"

#include <QBluetoothAddress>
#include <QElapsedTimer>
#include <QIODevice>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QTimer>

#include <deque>
#include <functional>
#include <memory>

namespace armrehab::devices {

/// Which body segment a unit is mounted on.
enum class ShimmerRole : std::uint8_t {
    UpperArm,  ///< accelerometer only (LN accel + battery)
    Shoulder   ///< MARG: LN accel + gyro + mag + battery
};

struct ShimmerConfig {
    ShimmerRole role = ShimmerRole::Shoulder;
    double samplingRateHz = 102.4;   ///< becomes round(32768 / f) ticks
    std::uint8_t gyroRangeCode = 1;  ///< 0 ±250, 1 ±500, 2 ±1000, 3 ±2000 °/s
    std::uint8_t magRangeCode = 1;   ///< LSM303DLHC 1..7 (±1.3 Ga default); AHTR ignores it
    int crcBytes = 0;                ///< 0 off, 1 or 2: used only when the firmware supports it
    int commandTimeoutMs = 2000;     ///< per command; one retry
    bool autoReconnect = true;
    /// After a loss during a session the link is retried every sessionRetryMs
    /// (so samples flow again within about half a second of the unit's return,
    /// issue 11) for the first sessionRetryForMs / sessionRetryMs attempts (a
    /// count: 480 attempts, 2 min of retries, with the defaults); a unit gone
    /// longer than that falls back to the exponential back-off below
    /// (reconnectInitialMs doubling up to reconnectMaxMs). See retryDelayMs().
    int sessionRetryMs = 250;
    int sessionRetryForMs = 120000;
    int reconnectInitialMs = 200;    ///< first backoff; doubles up to reconnectMaxMs
    int reconnectMaxMs = 8000;
    /// false: the connect sequence stops after configuring (state Connected, the
    /// unit idle: pairing, "which unit is this" blinks); startStreaming() streams.
    bool streamOnConnect = true;
    /// Clock alignment by round trips (issue 11): while streaming, one GET_RWC
    /// (0x91; TEST_CONNECTION 0x96 on a unit that does not answer it) every
    /// clockPingMs after the previous answer. Its reply sits in the byte stream
    /// between the packets sampled before and after the unit read the request,
    /// which bounds when that was on the packets' clock; the RWC value, once its
    /// offset to the packet clock is pinned down by those bounds (it counts the
    /// same 32768 Hz RTC; checked, and dropped if the bounds contradict it), gives
    /// it to a tick. The aligner turns these into the link's least latency and
    /// removes it from the mapping. 0: no pings (latency absorbed, as before).
    int clockPingMs = 20;
};

/// One calibrated sample on the session clock.
struct ShimmerSample {
    shimmer::CalibratedSample value;  ///< SI units, sensor frame; has* flags per sensor
    double sessionTimeS = 0.0;        ///< device time mapped to the session clock
    double arrivalTimeS = 0.0;        ///< when the packet's bytes were read (session clock)
    std::uint64_t lostBefore = 0;     ///< packets missing just before this one
};

/// Link statistics for the UI and support.
struct ShimmerLinkStats {
    std::uint64_t packets = 0;
    std::uint64_t lostPackets = 0;
    std::uint64_t skippedBytes = 0;
    std::uint64_t crcErrors = 0;
    std::uint64_t reconnects = 0;  ///< times the link was lost and came back (streaming again)
    std::uint64_t reconnectAttempts = 0;
    int lastRetryDelayMs = 0;  ///< the delay before the latest reconnect attempt, ms
    /// Smoothed arrival − mapped time, ms: the packets' one-way delay once round
    /// trips measured the link (before that: the delay above the link minimum).
    double excessLatencyMs = 0.0;
    double oneWayLatencyMs = 0.0;   ///< least one-way latency removed from the mapping (ClockAligner)
    std::uint64_t roundTrips = 0;   ///< pings whose reply was bracketed by packets
    bool rwcClock = false;          ///< the RWC pins the pings' device time (else packet bounds only)
    [[nodiscard]] double lossPercent() const {
        const double total = static_cast<double>(packets + lostPackets);
        return total > 0 ? 100.0 * static_cast<double>(lostPackets) / total : 0.0;
    }
};

class ShimmerDriver : public QObject {
    Q_OBJECT
    Q_PROPERTY(double packetLossPercent READ packetLossPercent NOTIFY statsChanged)
    Q_PROPERTY(double batteryMilliVolt READ batteryMilliVolt NOTIFY batteryChanged)
    Q_PROPERTY(double latencyMs READ latencyMs NOTIFY statsChanged)
    Q_PROPERTY(int state READ stateInt NOTIFY stateChanged)
public:
    /// Connected: configured and idle (ShimmerConfig::streamOnConnect false).
    enum class State : std::uint8_t { Disconnected, Connecting, Configuring, Streaming, Reconnecting, Failed, Connected };
    Q_ENUM(State)

    explicit ShimmerDriver(ShimmerConfig config = {}, QObject* parent = nullptr);
    ~ShimmerDriver() override;

    /// The session clock: seconds, monotonic. Default: time since construction.
    /// A new clock invalidates the mapping learnt so far: the aligner starts again.
    void setSessionClock(std::function<double()> clock) {
        m_clock = std::move(clock);
        m_aligner.reset();
        m_lastSessionS = -1e300;
    }
    void setSampleSink(std::function<void(const ShimmerSample&)> sink) { m_sink = std::move(sink); }

    /// Opens a serial device (bound RFCOMM tty or emulator pty) and starts streaming.
    void connectSerial(const QString& path);
    /// Connects over RFCOMM; channel 0 = SDP lookup of the serial-port UUID.
    void connectBluetooth(const QBluetoothAddress& address, quint16 channel = 0);
    /// Stops streaming (best effort) and closes the link; no reconnect.
    void disconnectDevice();
    /// Asks for the battery voltage (reply arrives as batteryChanged()).
    void requestBattery();
    /// Starts streaming a unit left idle by ShimmerConfig::streamOnConnect = false
    /// (state Connected → Streaming). Returns false, nothing sent, in any other state.
    bool startStreaming();

    /// Blinks the unit's red LED so the user can see which unit this is: `toggles`
    /// TOGGLE_LED commands (0x06, §1.2; the firmware answers each with a bare ACK)
    /// `intervalMs` apart (ms of wall time, ≥ 20), each sent only after the
    /// previous one was acknowledged. An even count leaves the LED as it was.
    /// Usable while the link is up: Connected (idle), Configuring (queued behind
    /// the connect sequence) and Streaming (the ACK interleaves with the data
    /// packets, §3.4; TOGGLE_LED is not a SET command, so v1.x firmware does not
    /// block it). A toggle is never resent (it is not idempotent: a resend after a
    /// lost ACK would undo it); a NACK or a missing ACK ends the blink with
    /// ledBlinkFinished(false, why) and leaves the link as it was.
    /// @return false, nothing sent, when no link is up (Disconnected, Connecting,
    ///         Reconnecting, Failed) or a blink is still running.
    bool blinkLed(int toggles = 6, int intervalMs = 250);
    [[nodiscard]] bool blinking() const { return m_blinkLeft > 0 || m_blinkInFlight; }
    /// TOGGLE_LED commands acknowledged since construction (all blinks).
    [[nodiscard]] int ledTogglesAcknowledged() const { return m_ledAcks; }

    /// Records every byte of the link from now on (docs/devices.md, capture format).
    /// @throws std::runtime_error when the file cannot be created.
    void startCapture(const QString& path);
    void stopCapture();

    [[nodiscard]] State state() const { return m_state; }
    [[nodiscard]] const ShimmerConfig& config() const { return m_config; }
    [[nodiscard]] const ShimmerLinkStats& stats() const { return m_stats; }
    [[nodiscard]] double packetLossPercent() const { return m_stats.lossPercent(); }
    [[nodiscard]] double latencyMs() const { return m_stats.excessLatencyMs; }
    [[nodiscard]] double batteryMilliVolt() const { return m_batteryMilliVolt; }
    [[nodiscard]] int hardwareVersion() const { return m_hardwareVersion; }
    [[nodiscard]] const shimmer::FirmwareVersion& firmware() const { return m_firmware; }
    [[nodiscard]] shimmer::Generation generation() const { return m_generation; }
    [[nodiscard]] const shimmer::DeviceCalibration& calibration() const { return m_calibration; }
    [[nodiscard]] const std::optional<shimmer::InquiryInfo>& inquiry() const { return m_inquiry; }
    [[nodiscard]] const ClockAligner& clockAligner() const { return m_aligner; }
    [[nodiscard]] QString lastError() const { return m_lastError; }
    /// Bytes read from the link since construction (all connections).
    [[nodiscard]] std::uint64_t bytesRead() const { return m_bytesRead; }
    /// Sensor bitmap for a role (§2.3).
    static std::uint32_t sensorsForRole(ShimmerRole role);
    /// The delay before reconnect attempt `attempt` (0 = the first after the loss)
    /// of a unit lost during a session, ms: sessionRetryMs while attempt ×
    /// sessionRetryMs < sessionRetryForMs, then reconnectInitialMs doubling at each
    /// attempt up to reconnectMaxMs. A schedule by counts, not by the wall clock,
    /// so a busy machine retries as often as an idle one. attempt < 0 counts as 0.
    static int retryDelayMs(const ShimmerConfig& config, long long attempt);

signals:
    void stateChanged(armrehab::devices::ShimmerDriver::State state);
    void streamingStarted();
    void sampleReady(const armrehab::devices::ShimmerSample& sample);
    void batteryChanged(double milliVolt, int chargeStatus);
    void statsChanged();
    void linkLost();
    void linkRestored();
    /// A reconnect attempt is scheduled `delayMs` from now; `attempt` counts the
    /// attempts since the loss from 0 (retryDelayMs(config, attempt) == delayMs).
    void reconnectScheduled(int attempt, int delayMs);
    void errorOccurred(const QString& message);
    /// One TOGGLE_LED acknowledged; `done` of `total` toggles of the running blink.
    void ledToggled(int done, int total);
    /// The blink ended: all toggles acknowledged (ok), or why not ("the Shimmer
    /// refused TOGGLE_LED (NACK)", "… did not acknowledge TOGGLE_LED within … ms",
    /// "the link was lost during the blink").
    void ledBlinkFinished(bool ok, const QString& message);

private:
    struct Command {
        std::vector<std::uint8_t> bytes;
        std::uint8_t reply = 0;  ///< reply opcode; 0 = bare ACK; op::kInstream = 8A push
        QString name;
        bool optional = false;   ///< a timeout is not an error
        std::function<void(const shimmer::StreamEvent&)> done;
        int attempts = 0;
        int maxAttempts = 2;  ///< sends before a timeout counts (1: never resent)
        /// If set, a NACK or the last timeout calls this instead of failing the link.
        std::function<void(const QString& why)> failed = {};
        double sentAtS = 0.0;  ///< session clock when the last send was written
    };
    [[nodiscard]] int stateInt() const { return static_cast<int>(m_state); }
    void setState(State s);
    void openLink();
    void attach(QIODevice* io);
    void onLinkUp();
    void onReadyRead();
    void onLinkError(const QString& message);
    void onCommandTimeout();
    void queue(Command c);
    void sendNext();
    void handle(const shimmer::StreamEvent& ev, double arrivalS);
    void completeCommand(const shimmer::StreamEvent& ev);
    void buildSequence();
    void fail(const QString& message);
    void scheduleReconnect();
    void closeLink();
    void writeBytes(const std::vector<std::uint8_t>& bytes);
    void absorbDecoderStats();
    void sendLedToggle();
    void sendPing();
    void schedulePing();
    void bracketPing(std::uint64_t packetTicks);
    void queueStart();
    void endBlink(bool ok, const QString& message);
    [[nodiscard]] double nowS() const { return m_clock ? m_clock() : static_cast<double>(m_elapsed.nsecsElapsed()) * 1e-9; }

    ShimmerConfig m_config;
    State m_state = State::Disconnected;
    QString m_serialPath;
    QBluetoothAddress m_btAddress;
    quint16 m_btChannel = 0;
    bool m_useBluetooth = false;
    QPointer<QIODevice> m_io;
    std::unique_ptr<QIODevice> m_ownedIo;
    shimmer::StreamDecoder m_decoder;
    std::deque<Command> m_commands;
    bool m_inFlight = false;
    QTimer m_commandTimer;
    QTimer m_reconnectTimer;
    long long m_retryAttempt = 0;  // attempts since the loss being retried (0 while streaming)
    bool m_wantConnected = false;
    bool m_everStreamed = false;
    std::function<double()> m_clock;
    QElapsedTimer m_elapsed;
    std::function<void(const ShimmerSample&)> m_sink;
    std::unique_ptr<shimmer::CaptureWriter> m_capture;
    QElapsedTimer m_captureClock;

    int m_hardwareVersion = 0;
    shimmer::FirmwareVersion m_firmware;
    shimmer::Generation m_generation = shimmer::Generation::Unknown;
    std::array<std::uint8_t, 4> m_configBytes{0x50, 0x9B, 0x39, 0x08};
    shimmer::DeviceCalibration m_calibration;
    shimmer::SampleCalibrator m_calibrator;
    std::optional<shimmer::InquiryInfo> m_inquiry;
    double m_batteryMilliVolt = 0.0;

    // Timestamps continue across reconnects: global ticks = decoder ticks + base.
    bool m_haveGlobal = false;
    bool m_rebase = false;
    std::uint64_t m_lastGlobalTicks = 0;
    std::uint32_t m_lastRawTs = 0;
    std::int64_t m_tickBase = 0;
    ClockAligner m_aligner;
    double m_lastSessionS = -1e300;
    ShimmerLinkStats m_stats;
    shimmer::StreamStats m_decoderBase;  // totals of the decoders of earlier connections
    QString m_lastError;
    std::vector<shimmer::StreamEvent> m_events;

    // Round trips for the clock alignment.
    QTimer m_pingTimer;
    bool m_pingWithRwc = true;
    struct PendingPing {
        bool active = false;
        double sentS = 0.0;
        std::uint64_t prevTicks = 0;  // global ticks of the packet before the reply
        bool haveRwc = false;
        std::uint64_t rwc = 0;
    } m_ping;
    double m_completedSentS = 0.0;    // sentAtS of the command being completed
    std::uint64_t m_packetsThisLink = 0;
    std::uint64_t m_bytesRead = 0;
    bool m_haveRwcOffset = false;
    std::int64_t m_rwcOffsetLo = 0, m_rwcOffsetHi = 0;  // RWC − packet ticks ∈ [lo, hi]
    int m_rwcContradictions = 0;

    // LED blink ("which unit is this").
    QTimer m_blinkTimer;
    int m_blinkLeft = 0;      // toggles still to send
    int m_blinkTotal = 0;
    int m_blinkIntervalMs = 250;
    bool m_blinkInFlight = false;
    int m_ledAcks = 0;
};

}  // namespace armrehab::devices

Q_DECLARE_METATYPE(armrehab::devices::ShimmerSample)
