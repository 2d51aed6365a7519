// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Shimmer3 Bluetooth streaming protocol: the pure packet layer.
//
// Everything here is free of I/O and of Qt so it can be fuzzed, benchmarked
// and reused by the driver, the emulator and `armrehab-cli shimmer-decode`.
// The normative source is ../shared/spec/shimmer3-protocol.md (section numbers
// below refer to it). All multi-byte fields are little-endian unless a
// channel type says otherwise.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace armrehab::devices::shimmer {

/// Sampling clock of the MSP430 (LFXT), Hz (§2.1). Timestamps count its ticks.
inline constexpr double kClockHz = 32768.0;
inline constexpr double kStandardGravity = 9.80665;  ///< m/s² per g
inline constexpr double kMicroTeslaPerGauss = 100.0;

/// Host → device opcodes and device → host reply opcodes used here (§1.2).
namespace op {
inline constexpr std::uint8_t kInquiry = 0x01;
inline constexpr std::uint8_t kInquiryRsp = 0x02;
inline constexpr std::uint8_t kGetSamplingRate = 0x03;
inline constexpr std::uint8_t kSamplingRateRsp = 0x04;
inline constexpr std::uint8_t kSetSamplingRate = 0x05;
inline constexpr std::uint8_t kToggleLed = 0x06;  ///< red LED, bare ACK (§1.2)
inline constexpr std::uint8_t kStartStreaming = 0x07;
inline constexpr std::uint8_t kSetSensors = 0x08;
inline constexpr std::uint8_t kSetConfigBytes = 0x0E;
inline constexpr std::uint8_t kConfigBytesRsp = 0x0F;
inline constexpr std::uint8_t kGetConfigBytes = 0x10;
inline constexpr std::uint8_t kLnAccelCalRsp = 0x12;
inline constexpr std::uint8_t kGetLnAccelCal = 0x13;
inline constexpr std::uint8_t kGyroCalRsp = 0x15;
inline constexpr std::uint8_t kGetGyroCal = 0x16;
inline constexpr std::uint8_t kMagCalRsp = 0x18;
inline constexpr std::uint8_t kGetMagCal = 0x19;
inline constexpr std::uint8_t kWrAccelCalRsp = 0x1B;
inline constexpr std::uint8_t kGetWrAccelCal = 0x1C;
inline constexpr std::uint8_t kStopStreaming = 0x20;
inline constexpr std::uint8_t kHwVersionRsp = 0x25;
inline constexpr std::uint8_t kGetAllCalibration = 0x2C;
inline constexpr std::uint8_t kAllCalibrationRsp = 0x2D;
inline constexpr std::uint8_t kGetFwVersion = 0x2E;
inline constexpr std::uint8_t kFwVersionRsp = 0x2F;
inline constexpr std::uint8_t kGetHwVersion = 0x3F;
inline constexpr std::uint8_t kDaughterCardIdRsp = 0x65;
inline constexpr std::uint8_t kGetDaughterCardId = 0x66;
inline constexpr std::uint8_t kGetStatus = 0x72;
inline constexpr std::uint8_t kInstream = 0x8A;
inline constexpr std::uint8_t kSetCrc = 0x8B;
inline constexpr std::uint8_t kSetRwc = 0x8F;  ///< u64 LE ticks of 32768 Hz (§1.3)
inline constexpr std::uint8_t kRwcRsp = 0x90;
inline constexpr std::uint8_t kGetRwc = 0x91;
inline constexpr std::uint8_t kGetVbatt = 0x95;
inline constexpr std::uint8_t kTestConnection = 0x96;
inline constexpr std::uint8_t kSetAckPrefix = 0xA3;
inline constexpr std::uint8_t kAck = 0xFF;
inline constexpr std::uint8_t kNack = 0xFE;
inline constexpr std::uint8_t kDataPacket = 0x00;
inline constexpr std::uint8_t kInstreamStatus = 0x71;
inline constexpr std::uint8_t kInstreamBattery = 0x94;
inline constexpr std::uint8_t kInstreamDir = 0x88;
}  // namespace op

/// Sensor bitmap bits for SET_SENSORS (§2.3), as the 24-bit LE value.
namespace sensor {
inline constexpr std::uint32_t kLnAccel = 0x000080;
inline constexpr std::uint32_t kGyro = 0x000040;
inline constexpr std::uint32_t kMag = 0x000020;
inline constexpr std::uint32_t kVBatt = 0x002000;
inline constexpr std::uint32_t kWrAccel = 0x001000;
}  // namespace sensor

/// CRC-16/CCITT as the firmware computes it (§1.4): poly 0x1021, init 0xB0CA,
/// odd-length messages padded with one 0x00. Returned value: low byte is sent first.
std::uint16_t crc16(std::span<const std::uint8_t> bytes);

/// Sampling divider for a wanted rate, round(32768 / f) as the firmware does.
/// @throws std::invalid_argument unless 0.5 Hz <= rateHz <= 32768 Hz.
std::uint16_t dividerForRate(double rateHz);

/// Hardware generation (§4.5); decides default calibrations and the mag layout.
enum class Generation : std::uint8_t {
    Unknown,
    Gen1,     ///< KXRB5-2042 / MPU-9150 / LSM303DLHC
    Gen2Plus  ///< KXTC9-2050 / MPU-9250 or ICM-20948 / LSM303AHTR
};

/// Generation from the daughter-card reply `65 03 ID MAJ MIN` (§4.5 step 4).
Generation generationFromBoard(std::uint8_t boardId, std::uint8_t major, std::uint8_t minor);

/// Firmware identity from the `2F` reply (§1.3).
struct FirmwareVersion {
    std::uint16_t firmwareId = 0;  ///< 1 BtStream, 2 SDLog, 3 LogAndStream
    std::uint16_t major = 0;
    std::uint8_t minor = 0;
    std::uint8_t patch = 0;

    /// Version as major·10⁶ + minor·10³ + patch, for comparisons.
    [[nodiscard]] std::uint32_t code() const { return major * 1000000u + minor * 1000u + patch; }
    /// Width of the packet timestamp: 2 bytes before BtStream 0.7.3 / LogAndStream 0.5.4 (§3.1).
    [[nodiscard]] int timestampBytes() const;
    /// Optional CRC mode available (LogAndStream ≥ 0.13.7, §1.4).
    [[nodiscard]] bool supportsCrc() const;
    /// `A3 00` available (LogAndStream ≥ 0.15.4).
    [[nodiscard]] bool supportsAckPrefixSwitch() const;
    /// Daughter-card id read supported (LogAndStream ≥ 0.3.0 / BtStream ≥ 0.5.0).
    [[nodiscard]] bool supportsBoardId() const;
    [[nodiscard]] std::string toString() const;
};
/// Parses the 6 bytes after `2F`. @throws std::invalid_argument on a wrong size.
FirmwareVersion parseFirmwareVersion(std::span<const std::uint8_t> payload);

/// Byte order and signedness of one channel value (§3.2).
enum class ValueType : std::uint8_t { U12Le, I16Le, I16Be, U16Be, U16Le, U24Be, I24Be, U8 };

/// Byte order of the magnetometer (§3.2): gen 1 LSM303DLHC is BE and listed X,Z,Y.
enum class MagLayout : std::uint8_t { Dlhc, Ahtr };

struct ChannelInfo {
    std::uint8_t id = 0;
    std::uint8_t sizeBytes = 0;  ///< 0 for an id this decoder does not know
    ValueType type = ValueType::U8;
};
/// Size and type of channel `id` (§2.4, §3.2).
ChannelInfo channelInfo(std::uint8_t id, MagLayout magLayout);

/// Decoded inquiry reply (§2.1, §2.2).
struct InquiryInfo {
    std::uint16_t divider = 640;                 ///< sampling divider, ticks of 32768 Hz
    std::array<std::uint8_t, 4> config{};        ///< config setup bytes 0..3
    std::uint8_t bufferSize = 1;
    std::vector<std::uint8_t> channels;          ///< channel ids in packet order

    [[nodiscard]] double samplingRateHz() const { return kClockHz / divider; }
    [[nodiscard]] std::uint8_t wrAccelRangeCode() const { return (config[0] >> 2) & 0x03; }
    [[nodiscard]] std::uint8_t gyroRangeCode() const { return config[2] & 0x03; }
    [[nodiscard]] std::uint8_t magRangeCode() const { return (config[2] >> 5) & 0x07; }
    /// Mag layout implied by the list order when the generation is unknown:
    /// DLHC lists 07, 09, 08 (§3.3).
    [[nodiscard]] MagLayout inferredMagLayout() const;
};
/// Length of an inquiry payload whose first bytes are `head` (needs ≥ 7 bytes),
/// or nullopt when fewer are available.
std::optional<std::size_t> inquiryPayloadLength(std::span<const std::uint8_t> head);
/// Parses the payload after `02`.
/// @throws std::invalid_argument ("expected ..., got ...") on a short payload,
/// a zero divider or an unknown channel id.
InquiryInfo parseInquiry(std::span<const std::uint8_t> payload);
/// Serialises an inquiry payload (the emulator's reply; inverse of parseInquiry).
std::vector<std::uint8_t> serializeInquiry(const InquiryInfo& info);

/// Builds the firmware's channel list from a sensor bitmap by the order rule of §3.3
/// (only the channels this project streams: LN accel, VBatt, gyro, WR accel, mag).
std::vector<std::uint8_t> channelListForSensors(std::uint32_t sensorBitmap, MagLayout magLayout);

/// Where each channel sits in a packet (built once per inquiry).
struct PacketLayout {
    int timestampBytes = 3;                  ///< 3, or 2 on old firmware
    MagLayout magLayout = MagLayout::Ahtr;
    std::vector<ChannelInfo> channels;       ///< packet order
    std::vector<std::size_t> offsets;        ///< byte offset of each channel in the packet
    std::size_t packetBytes = 0;             ///< 0x00 + timestamp + channels, CRC excluded
    std::array<int, 3> lnAccel{-1, -1, -1};  ///< channel index of X,Y,Z or -1
    std::array<int, 3> wrAccel{-1, -1, -1};
    std::array<int, 3> gyro{-1, -1, -1};
    std::array<int, 3> mag{-1, -1, -1};
    int vbatt = -1;
};
/// @throws std::invalid_argument for a timestamp width other than 2 or 3, or an unknown channel.
PacketLayout makeLayout(const InquiryInfo& inquiry, int timestampBytes, MagLayout magLayout);

/// Raw values of one data packet, before calibration.
struct RawSample {
    std::uint32_t timestamp = 0;  ///< raw 24- or 16-bit counter value
    bool hasLnAccel = false, hasWrAccel = false, hasGyro = false, hasMag = false, hasVBatt = false;
    std::array<std::int32_t, 3> lnAccel{}, wrAccel{}, gyro{}, mag{};  ///< X,Y,Z
    std::int32_t vbatt = 0;
};
/// Decodes one packet (starting with 0x00, at least layout.packetBytes long).
/// Returns false for a wrong first byte or a short span. Never throws.
bool decodePacket(const PacketLayout& layout, std::span<const std::uint8_t> packet, RawSample& out);
/// Encodes a packet (the emulator's side; inverse of decodePacket). Values are clamped to the type.
std::vector<std::uint8_t> encodePacket(const PacketLayout& layout, const RawSample& sample);

/// One tri-axial calibration: c = R⁻¹ K⁻¹ (u − b) (§4.1).
struct CalibrationBlock {
    std::array<double, 3> offset{};                ///< b, raw units
    std::array<double, 3> sensitivity{1, 1, 1};    ///< K, LSB per unit (m/s², °/s or gauss)
    std::array<double, 9> alignment{1, 0, 0, 0, 1, 0, 0, 0, 1};  ///< R row-major, rows = device axes
};
/// Which sensor a block belongs to: gyro sensitivity is stored ×100 (§4.2).
enum class CalSensor : std::uint8_t { LnAccel, Gyro, Mag, WrAccel };
inline constexpr std::size_t kCalibrationBlockBytes = 21;
/// Parses a 21-byte block; nullopt when all bytes are 0x00 or all 0xFF ("not set").
/// @throws std::invalid_argument on a size other than 21.
std::optional<CalibrationBlock> parseCalibrationBlock(std::span<const std::uint8_t> block, CalSensor sensor);
/// Serialises a block (rounds to the stored integer resolution).
std::array<std::uint8_t, kCalibrationBlockBytes> serializeCalibrationBlock(const CalibrationBlock& block,
                                                                           CalSensor sensor);

/// Default calibrations (§4.3). Range codes as in the config bytes; an unknown
/// code falls back to the firmware default range.
CalibrationBlock defaultLnAccelCalibration(Generation gen);
CalibrationBlock defaultGyroCalibration(std::uint8_t rangeCode);
CalibrationBlock defaultMagCalibration(Generation gen, std::uint8_t rangeCode);
CalibrationBlock defaultWrAccelCalibration(Generation gen, std::uint8_t rangeCode);

/// A calibration ready to apply: M = R⁻¹ K⁻¹ precomputed.
class AppliedCalibration {
public:
    AppliedCalibration() = default;
    /// @throws std::invalid_argument when R or K is singular.
    explicit AppliedCalibration(const CalibrationBlock& block);
    /// c = M (u − b) in the block's units.
    [[nodiscard]] std::array<double, 3> apply(const std::array<std::int32_t, 3>& raw) const;
    /// Inverse: u = K R c + b (not rounded). Used by the emulator to quantise truth.
    [[nodiscard]] std::array<double, 3> unapply(const std::array<double, 3>& value) const;
    [[nodiscard]] const CalibrationBlock& block() const { return m_block; }

private:
    CalibrationBlock m_block;
    std::array<double, 9> m_m{1, 0, 0, 0, 1, 0, 0, 0, 1};
};

/// The four calibrations of a Shimmer3 (the 84-byte ALL_CALIBRATION reply, §4.2).
struct DeviceCalibration {
    CalibrationBlock lnAccel, gyro, mag, wrAccel;
};
/// Parses the 84 bytes after `2D` (order LN accel, gyro, mag, WR accel); blocks that
/// are not set are replaced by the defaults for `gen` and the ranges in `config`.
/// @throws std::invalid_argument on a payload shorter than 84 bytes.
DeviceCalibration parseAllCalibration(std::span<const std::uint8_t> payload, Generation gen,
                                      const std::array<std::uint8_t, 4>& config);
DeviceCalibration defaultDeviceCalibration(Generation gen, const std::array<std::uint8_t, 4>& config);
std::vector<std::uint8_t> serializeAllCalibration(const DeviceCalibration& cal);

/// A sample in SI units, in the sensor frame. Absent sensors have has* == false.
struct CalibratedSample {
    double deviceTimeS = 0.0;  ///< unwrapped device clock, seconds since the first packet's epoch
    std::uint64_t ticks = 0;   ///< unwrapped timestamp, 32768 Hz ticks
    bool hasAccel = false, hasGyro = false, hasMag = false, hasVBatt = false;
    std::array<double, 3> accMPerS2{};  ///< LN accel if present, else WR accel
    std::array<double, 3> gyrRadPerS{};
    std::array<double, 3> magUT{};
    double vbattMilliVolt = 0.0;
};

/// Calibrated conversion of raw packets; one per connection configuration.
class SampleCalibrator {
public:
    SampleCalibrator() = default;
    explicit SampleCalibrator(const DeviceCalibration& cal);
    /// Fills the SI fields of `out` from `raw` (time fields are left untouched).
    void apply(const RawSample& raw, CalibratedSample& out) const;

private:
    AppliedCalibration m_ln, m_gyro, m_mag, m_wr;
};

/// Unwraps the 24-bit (or 16-bit) timestamp counter (§3.1).
class TimestampUnwrapper {
public:
    explicit TimestampUnwrapper(int timestampBytes = 3) { reset(timestampBytes); }
    void reset(int timestampBytes);
    /// Returns the unwrapped tick count; a value smaller than its predecessor adds one wrap.
    std::uint64_t push(std::uint32_t raw);
    [[nodiscard]] bool started() const { return m_started; }

private:
    std::uint64_t m_modulus = 1u << 24;
    std::uint64_t m_wraps = 0;
    std::uint32_t m_last = 0;
    bool m_started = false;
};

/// One thing found in the device → host byte stream.
struct StreamEvent {
    enum class Kind : std::uint8_t {
        Ack,       ///< bare ACK (0xFF)
        Nack,      ///< 0xFE
        Response,  ///< ACK followed by reply `opcode` and `payload`
        Instream,  ///< 0x8A `opcode` (sub-opcode) `payload`, with or without ACK prefix
        Packet,    ///< data packet in `sample`
    };
    Kind kind = Kind::Ack;
    std::uint8_t opcode = 0;
    std::vector<std::uint8_t> payload;
    RawSample sample;
    std::uint64_t ticks = 0;        ///< unwrapped timestamp of a packet
    std::uint64_t lostBefore = 0;   ///< packets missing before this one (timestamp gap)
};

/// Payload length of reply `opcode` given the bytes after it (`rest`); nullopt when
/// more bytes are needed; -1 for an opcode that is not a reply.
std::optional<long> replyPayloadLength(std::uint8_t opcode, std::span<const std::uint8_t> rest);

/// Counters of a StreamDecoder.
struct StreamStats {
    std::uint64_t bytesIn = 0;
    std::uint64_t skippedBytes = 0;   ///< bytes that belonged to nothing recognisable
    std::uint64_t packets = 0;
    std::uint64_t lostPackets = 0;    ///< from timestamp gaps
    std::uint64_t crcErrors = 0;
    std::uint64_t resyncs = 0;        ///< times the decoder lost lock and searched again
};

/// Incremental decoder of the device → host stream with resynchronisation (§3.4).
///
/// Bytes are fed in chunks of any size. At a 0x00 with a known layout a packet is
/// accepted when (a) CRC mode is on and the CRC matches, or (b) the decoder is in
/// lock and the timestamp continues the last accepted one by 1..8 dividers, or
/// (c) out of lock: the next packet starts right after it with a timestamp one
/// divider on (or the next bytes are an FF/8A reply or a NACK, FE, followed by the
/// start of a transmission). In (b) and (c) a continuation starting inside the
/// candidate (a truncated packet) rejects it. Otherwise one
/// byte is skipped and the search goes on. In lock no look-ahead is needed, so a
/// packet is delivered as soon as its last byte arrives. With CRC, an accepted
/// packet whose last byte is 0x00 leaves that byte as a candidate header too (a
/// packet cut by exactly its last byte, 0x00, is completed by the next header:
/// both are kept). Without CRC, an FF (with AckHint::BareAck) or an FE right after
/// skipped bytes of a stream with a packet layout is an ACK or a NACK only when
/// the next byte starts a transmission (00, FF, FE, 8A): a packet's FF read while
/// resynchronising completed the wrong command (issue 11). Never throws; bounded memory.
class StreamDecoder {
public:
    /// What the decoder should assume follows an ACK (the driver knows; a capture
    /// decoder does not).
    enum class AckHint : std::uint8_t { Auto, BareAck, Reply };

    StreamDecoder();
    /// Sets the packet layout (from the inquiry). Resets timestamp unwrapping.
    void setLayout(const PacketLayout& layout, std::uint16_t divider);
    void clearLayout();
    [[nodiscard]] bool hasLayout() const { return m_hasLayout; }
    [[nodiscard]] const PacketLayout& layout() const { return m_layout; }
    /// 0 = off, 1 or 2 CRC bytes after every device transmission (§1.4).
    void setCrcBytes(int crcBytes);
    [[nodiscard]] int crcBytes() const { return m_crcBytes; }
    void setAckHint(AckHint hint) { m_ackHint = hint; }
    /// With AckHint::Reply: the reply opcode the host waits for (0 = any). An FF
    /// followed by another opcode (except an 8A push) is then noise, one byte: a
    /// stray FF in garbage must not swallow the packets after it as a "reply".
    void setExpectedReply(std::uint8_t opcode) { m_expectedReply = opcode; }
    /// When on (default), an inquiry reply found in the stream sets the layout at
    /// once (so packets in the same chunk decode), a firmware-version reply sets the
    /// timestamp width and a daughter-card reply the generation (mag byte order).
    void setAutoLayout(bool on) { m_autoLayout = on; }
    void setTimestampBytes(int bytes) { m_tsBytes = bytes == 2 ? 2 : 3; }
    void setGeneration(Generation gen) { m_generation = gen; }
    [[nodiscard]] Generation generation() const { return m_generation; }
    [[nodiscard]] int timestampBytes() const { return m_tsBytes; }
    /// The last inquiry applied by auto layout (divider, config, channels).
    [[nodiscard]] const std::optional<InquiryInfo>& inquiry() const { return m_inquiry; }
    /// Forget the timestamp history (after a reconnect the device restarts its timer phase).
    void resetTiming() { m_haveLastTicks = false; }

    /// Appends bytes and appends every complete event to `events`.
    void feed(std::span<const std::uint8_t> bytes, std::vector<StreamEvent>& events);
    /// End of input: whatever is left is decoded where possible, the rest counted as skipped.
    void finish(std::vector<StreamEvent>& events);
    [[nodiscard]] const StreamStats& stats() const { return m_stats; }
    [[nodiscard]] std::size_t pendingBytes() const { return m_buf.size() - m_pos; }

private:
    enum class Step : std::uint8_t { Consumed, NeedMore, Skip };
    Step tryPacket(std::vector<StreamEvent>& events, bool atEnd);
    Step tryAck(std::vector<StreamEvent>& events, bool atEnd);
    Step tryInstream(std::size_t start, bool withAck, std::vector<StreamEvent>& events);
    Step tryNack(std::vector<StreamEvent>& events, bool atEnd);
    bool crcOk(std::size_t start, std::size_t len) const;
    void parse(std::vector<StreamEvent>& events, bool atEnd);
    void observeResponse(const StreamEvent& ev);
    [[nodiscard]] bool sharedMayStartPacket() const;
    void skip();

    std::vector<std::uint8_t> m_buf;
    std::size_t m_pos = 0;
    PacketLayout m_layout;
    bool m_hasLayout = false;
    std::uint16_t m_divider = 640;
    int m_crcBytes = 0;
    AckHint m_ackHint = AckHint::Auto;
    std::uint8_t m_expectedReply = 0;
    bool m_autoLayout = true;
    int m_tsBytes = 3;
    Generation m_generation = Generation::Unknown;
    std::optional<InquiryInfo> m_inquiry;
    TimestampUnwrapper m_unwrap;
    bool m_haveLastTicks = false;
    std::uint64_t m_lastTicks = 0;
    std::uint32_t m_lastRaw = 0;
    bool m_locked = false;
    bool m_skipping = false;      ///< the byte before m_pos was skipped (no lock on the stream)
    bool m_sharedHeader = false;  ///< m_pos is the last byte (0x00) of the packet just accepted
    StreamStats m_stats;
};

}  // namespace armrehab::devices::shimmer
