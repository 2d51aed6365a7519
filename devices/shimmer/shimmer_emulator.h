// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Byte-level Shimmer3 emulator: the device side of the protocol, free of I/O.
//
// `receive()` takes the bytes a host wrote and returns the device's replies;
// `advance()` returns the data packets due up to a point of *true* time. The
// transports (pseudo-terminal, tests) move those bytes. The emulator samples a
// motion source (the truth, in SI units, sensor frame) and quantises it with its
// own stored calibration, exactly as the firmware's raw values relate to the
// calibration a host reads back; every generated packet is kept in `history()`
// with its fate (delivered, garbled, truncated, dropped) so tests can compare.

#include "devices/shimmer/shimmer_protocol.h"

#include <cstdint>
#include <deque>
#include <functional>
#include <limits>
#include <random>
#include <span>
#include <vector>

namespace armrehab::devices::shimmer {

/// What the sensors feel, in the sensor frame.
struct MotionSample {
    std::array<double, 3> accMPerS2{};   ///< specific force
    std::array<double, 3> gyrRadPerS{};  ///< angular rate
    std::array<double, 3> magUT{};       ///< magnetic field
};
/// Truth as a function of true time in seconds since the emulator was created.
using MotionSource = std::function<MotionSample(double tS)>;

/// A smooth synthetic arm motion: the sensor turns about two axes (periods of a
/// few seconds) in a world frame with gravity (0, 0, −9.81) and an Earth field of
/// (0, 20, −40) µT; specific force includes the centripetal and tangential terms of
/// a sensor 0.3 m from the rotation centre. Gyro, accelerometer and magnetometer
/// are mutually consistent (same orientation trajectory).
MotionSample syntheticArmMotion(double tS);

/// Emulated device identity and clock.
struct EmulatorParams {
    FirmwareVersion firmware{3, 0, 16, 13};  ///< LogAndStream 0.16.13 (3-byte ts, CRC, ACK-prefix switch)
    std::uint8_t hardwareVersion = 3;        ///< Shimmer3
    std::uint8_t boardId = 31;               ///< SR31 IMU board
    std::uint8_t boardMajor = 5;             ///< rev 5 → first generation (DLHC mag)
    std::uint8_t boardMinor = 0;
    bool nackWhileStreaming = false;         ///< v1.x behaviour: SET commands refused while streaming
    /// A firmware that also blocks TOGGLE_LED while streaming (the protocol notes list
    /// only SET commands "and more"; this lets a test check the host copes with a NACK).
    bool nackLedWhileStreaming = false;
    /// GET_RWC (0x91) answered with the real-world clock: the RTC counter that also
    /// stamps the packets, plus the offset SET_RWC (0x8F) set. false: ignored, as by
    /// a firmware without it.
    bool answersRwc = true;
    double clockSkewPpm = 0.0;               ///< device RTC rate error vs true time, ppm
    std::uint32_t startTicks = 0xFFD000;     ///< RTC value at true time 0 (wraps 24 bits soon)
    double batteryMilliVolt = 3950.0;
    std::uint64_t seed = 1;                  ///< for fault injection and noise
    /// Packets kept in history() (oldest dropped first); 0 = all (a long soak keeps
    /// the memory of a test bounded with a limit; fateCount() counts every packet).
    std::size_t historyLimit = 0;
    /// Stored calibration; empty → a factory calibration that differs from the
    /// datasheet defaults (so a host that ignores it is caught).
    std::optional<DeviceCalibration> calibration;
};

/// Faults applied to data packets, each with a probability per packet.
struct FaultPlan {
    double garbageProbability = 0.0;    ///< random bytes inserted before a packet
    int garbageMaxBytes = 24;
    double truncateProbability = 0.0;   ///< the packet is cut short
    double corruptProbability = 0.0;    ///< one byte flipped (caught by CRC mode only)
    double dropProbability = 0.0;       ///< the packet never leaves the device
};

/// The factory calibration used when EmulatorParams::calibration is empty.
DeviceCalibration emulatorFactoryCalibration(Generation gen);

class ShimmerEmulator {
public:
    enum class Fate : std::uint8_t { Delivered, Garbled, Truncated, Dropped };
    struct Generated {
        std::uint64_t ticks = 0;   ///< device RTC, unwrapped
        double trueTimeS = 0.0;    ///< true time the sample was taken
        MotionSample truth;
        RawSample raw;
        Fate fate = Fate::Delivered;
    };

    explicit ShimmerEmulator(EmulatorParams params = {}, MotionSource motion = syntheticArmMotion);

    /// Host → device bytes (any chunking); returns the replies.
    std::vector<std::uint8_t> receive(std::span<const std::uint8_t> hostBytes);
    /// Packets sampled in (last advance, trueTimeS], with faults applied.
    std::vector<std::uint8_t> advance(double trueTimeS);
    /// The RFCOMM link dropped: stop streaming, CRC off, ACK prefix on (§1.1).
    void connectionLost();

    void setFaults(const FaultPlan& faults) { m_faults = faults; }
    [[nodiscard]] bool streaming() const { return m_streaming; }
    [[nodiscard]] const std::deque<Generated>& history() const { return m_history; }
    /// Packets generated with each fate since construction (history() may hold fewer).
    [[nodiscard]] std::uint64_t fateCount(Fate f) const { return m_fateCounts[static_cast<std::size_t>(f)]; }
    [[nodiscard]] const DeviceCalibration& calibration() const { return m_calibration; }
    [[nodiscard]] Generation generation() const { return m_generation; }
    [[nodiscard]] std::uint16_t divider() const { return m_divider; }
    [[nodiscard]] std::uint32_t sensors() const { return m_sensors; }
    [[nodiscard]] int crcBytes() const { return m_crcBytes; }
    /// True time of the next data packet, s (+∞ while not streaming).
    [[nodiscard]] double nextPacketTrueTimeS() const {
        return m_streaming ? trueTimeAtTicks(m_nextPacketTicks) : std::numeric_limits<double>::infinity();
    }
    /// Device RTC (unwrapped ticks) at true time t.
    [[nodiscard]] std::uint64_t ticksAt(double trueTimeS) const;
    /// True time at which the RTC shows `ticks`.
    [[nodiscard]] double trueTimeAtTicks(std::uint64_t ticks) const;
    /// Host commands seen (opcodes), for tests of the driver's sequence.
    [[nodiscard]] const std::vector<std::uint8_t>& commandLog() const { return m_commandLog; }
    /// Red LED (TOGGLE_LED 0x06): times it was toggled (each acknowledged toggle
    /// counts once; a refused one does not), its state now (off at power-up; also
    /// bit 7 of the GET_STATUS byte, §1.3), and the true time of each toggle, s.
    [[nodiscard]] int ledToggles() const { return static_cast<int>(m_ledToggleTimesS.size()); }
    [[nodiscard]] bool ledOn() const { return m_ledOn; }
    [[nodiscard]] const std::vector<double>& ledToggleTimesS() const { return m_ledToggleTimesS; }
    /// What INQUIRY answers now (sensors, divider, channels): with history() it
    /// re-encodes any packet byte for byte (tests' packet traces).
    [[nodiscard]] InquiryInfo inquiry() const;

private:
    void handleCommand(std::uint8_t opcode, std::span<const std::uint8_t> args, std::vector<std::uint8_t>& out);
    void reply(std::vector<std::uint8_t> msg, std::vector<std::uint8_t>& out) const;
    [[nodiscard]] RawSample quantise(const MotionSample& m, std::uint32_t timestamp) const;
    [[nodiscard]] DeviceCalibration calibrationForRanges() const;

    EmulatorParams m_params;
    MotionSource m_motion;
    Generation m_generation;
    DeviceCalibration m_calibration;  // as stored for the current ranges
    std::vector<std::uint8_t> m_hostBuf;
    std::vector<std::uint8_t> m_commandLog;
    std::uint16_t m_divider = 640;
    std::uint32_t m_sensors = sensor::kLnAccel | sensor::kGyro | sensor::kMag | sensor::kVBatt;
    std::array<std::uint8_t, 4> m_config{0x50, 0x9B, 0x39, 0x08};
    int m_crcBytes = 0;
    bool m_ackPrefix = true;
    bool m_streaming = false;
    bool m_ledOn = false;
    std::uint64_t m_rwcOffsetTicks = 0;
    std::vector<double> m_ledToggleTimesS;
    std::uint64_t m_nextPacketTicks = 0;
    double m_now = 0.0;
    FaultPlan m_faults;
    std::mt19937_64 m_rng;
    std::deque<Generated> m_history;
    std::array<std::uint64_t, 4> m_fateCounts{};
};

}  // namespace armrehab::devices::shimmer
