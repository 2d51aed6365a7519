// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shimmer3 driver: one unit over Bluetooth RFCOMM (QBluetoothSocket, serial-port
// UUID) or a serial device (/dev/rfcomm0, a pty of the emulator).
//
// The connect sequence follows shimmer3-protocol.md §5: stop, hardware version,
// firmware version, board id (generation), ACK prefix off, optional CRC, rate,
// sensors, ranges (config bytes), all calibration, inquiry, start. Each command
// waits for its ACK/reply with a timeout (one retry). Samples are calibrated to
// SI units in the sensor frame and stamped with the session clock (ClockAligner);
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
    /// issue 11) for sessionRetryForMs; a unit gone longer than that falls back
    /// to the exponential back-off below (reconnectInitialMs doubling up to
    /// reconnectMaxMs), which also paces a unit that never streamed.
    int sessionRetryMs = 250;
    int sessionRetryForMs = 120000;
    int reconnectInitialMs = 200;    ///< first backoff; doubles up to reconnectMaxMs
    int reconnectMaxMs = 8000;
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
    double excessLatencyMs = 0.0;  ///< smoothed arrival − mapped time (delay above the link minimum)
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
    enum class State : std::uint8_t { Disconnected, Connecting, Configuring, Streaming, Reconnecting, Failed };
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
    /// Sensor bitmap for a role (§2.3).
    static std::uint32_t sensorsForRole(ShimmerRole role);

signals:
    void stateChanged(armrehab::devices::ShimmerDriver::State state);
    void streamingStarted();
    void sampleReady(const armrehab::devices::ShimmerSample& sample);
    void batteryChanged(double milliVolt, int chargeStatus);
    void statsChanged();
    void linkLost();
    void linkRestored();
    void errorOccurred(const QString& message);

private:
    struct Command {
        std::vector<std::uint8_t> bytes;
        std::uint8_t reply = 0;  ///< reply opcode; 0 = bare ACK; op::kInstream = 8A push
        QString name;
        bool optional = false;   ///< a timeout is not an error
        std::function<void(const shimmer::StreamEvent&)> done;
        int attempts = 0;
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
    int m_backoffMs = 0;
    QElapsedTimer m_lostClock;  // since the loss being retried; invalid while streaming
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
};

}  // namespace armrehab::devices

Q_DECLARE_METATYPE(armrehab::devices::ShimmerSample)
