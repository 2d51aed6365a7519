// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/shimmer/shimmer_protocol.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace armrehab::devices::shimmer {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

std::string hexByte(std::uint8_t b) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    return std::string("0x") + kHex[b >> 4] + kHex[b & 0x0F];
}

std::int16_t readI16Be(const std::uint8_t* p) {
    return static_cast<std::int16_t>(static_cast<std::uint16_t>((p[0] << 8) | p[1]));
}

void writeI16Be(std::uint8_t* p, long v) {
    const auto u = static_cast<std::uint16_t>(static_cast<std::int16_t>(std::clamp(v, -32768L, 32767L)));
    p[0] = static_cast<std::uint8_t>(u >> 8);
    p[1] = static_cast<std::uint8_t>(u & 0xFF);
}

bool allEqual(std::span<const std::uint8_t> bytes, std::uint8_t value) {
    return std::all_of(bytes.begin(), bytes.end(), [value](std::uint8_t b) { return b == value; });
}

CalibrationBlock makeBlock(double offset, std::array<double, 3> k, std::array<double, 9> r) {
    CalibrationBlock b;
    b.offset = {offset, offset, offset};
    b.sensitivity = k;
    b.alignment = r;
    return b;
}

constexpr std::array<double, 9> kAlignKionixGyro{0, -1, 0, -1, 0, 0, 0, 0, -1};
constexpr std::array<double, 9> kAlignDlhc{-1, 0, 0, 0, 1, 0, 0, 0, -1};
constexpr std::array<double, 9> kAlignAhtr{0, -1, 0, 1, 0, 0, 0, 0, -1};

std::int32_t readValue(const std::uint8_t* p, ValueType type) {
    switch (type) {
    case ValueType::U12Le:
    case ValueType::U16Le: return static_cast<std::int32_t>(p[0] | (p[1] << 8));
    case ValueType::I16Le: return static_cast<std::int16_t>(static_cast<std::uint16_t>(p[0] | (p[1] << 8)));
    case ValueType::I16Be: return readI16Be(p);
    case ValueType::U16Be: return static_cast<std::int32_t>((p[0] << 8) | p[1]);
    case ValueType::U24Be: return static_cast<std::int32_t>((p[0] << 16) | (p[1] << 8) | p[2]);
    case ValueType::I24Be: {
        std::int32_t v = (p[0] << 16) | (p[1] << 8) | p[2];
        if (v & 0x800000) v -= 0x1000000;
        return v;
    }
    case ValueType::U8: return p[0];
    }
    return 0;
}

void writeValue(std::uint8_t* p, ValueType type, std::int32_t v) {
    switch (type) {
    case ValueType::U12Le:
    case ValueType::U16Le: {
        const auto u = static_cast<std::uint16_t>(std::clamp(v, 0, type == ValueType::U12Le ? 4095 : 65535));
        p[0] = static_cast<std::uint8_t>(u & 0xFF);
        p[1] = static_cast<std::uint8_t>(u >> 8);
        return;
    }
    case ValueType::I16Le: {
        const auto u = static_cast<std::uint16_t>(static_cast<std::int16_t>(std::clamp(v, -32768, 32767)));
        p[0] = static_cast<std::uint8_t>(u & 0xFF);
        p[1] = static_cast<std::uint8_t>(u >> 8);
        return;
    }
    case ValueType::I16Be: writeI16Be(p, v); return;
    case ValueType::U16Be: {
        const auto u = static_cast<std::uint16_t>(std::clamp(v, 0, 65535));
        p[0] = static_cast<std::uint8_t>(u >> 8);
        p[1] = static_cast<std::uint8_t>(u & 0xFF);
        return;
    }
    case ValueType::U24Be:
    case ValueType::I24Be: {
        const auto u = static_cast<std::uint32_t>(v) & 0xFFFFFFu;
        p[0] = static_cast<std::uint8_t>(u >> 16);
        p[1] = static_cast<std::uint8_t>((u >> 8) & 0xFF);
        p[2] = static_cast<std::uint8_t>(u & 0xFF);
        return;
    }
    case ValueType::U8: p[0] = static_cast<std::uint8_t>(std::clamp(v, 0, 255)); return;
    }
}

bool invert3(const std::array<double, 9>& a, std::array<double, 9>& inv) {
    const double det = a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
                       a[2] * (a[3] * a[7] - a[4] * a[6]);
    if (!(std::abs(det) > 1e-12)) return false;
    inv = {(a[4] * a[8] - a[5] * a[7]) / det, (a[2] * a[7] - a[1] * a[8]) / det, (a[1] * a[5] - a[2] * a[4]) / det,
           (a[5] * a[6] - a[3] * a[8]) / det, (a[0] * a[8] - a[2] * a[6]) / det, (a[2] * a[3] - a[0] * a[5]) / det,
           (a[3] * a[7] - a[4] * a[6]) / det, (a[1] * a[6] - a[0] * a[7]) / det, (a[0] * a[4] - a[1] * a[3]) / det};
    return true;
}

}  // namespace

std::uint16_t crc16(std::span<const std::uint8_t> bytes) {
    std::uint16_t crc = 0xB0CA;
    auto step = [&crc](std::uint8_t byte) {
        crc = static_cast<std::uint16_t>(crc ^ (byte << 8));
        for (int i = 0; i < 8; ++i) {
            crc = (crc & 0x8000) ? static_cast<std::uint16_t>((crc << 1) ^ 0x1021) : static_cast<std::uint16_t>(crc << 1);
        }
    };
    for (std::uint8_t b : bytes) step(b);
    if (bytes.size() % 2 == 1) step(0x00);
    return crc;
}

std::uint16_t dividerForRate(double rateHz) {
    if (!(rateHz >= 0.5 && rateHz <= kClockHz)) {
        throw std::invalid_argument("expected a sampling rate in [0.5, 32768] Hz, got " + std::to_string(rateHz));
    }
    return static_cast<std::uint16_t>(std::clamp(std::lround(kClockHz / rateHz), 1L, 65535L));
}

Generation generationFromBoard(std::uint8_t boardId, std::uint8_t major, std::uint8_t minor) {
    const bool newImu = (boardId == 31 && major >= 6) || (boardId == 47 && major >= 3) ||
                        (boardId == 48 && major >= 3) || (boardId == 49 && major >= 3) ||
                        ((boardId == 36 || boardId == 38) && major >= 3) || minor == 171;
    return newImu ? Generation::Gen2Plus : Generation::Gen1;
}

int FirmwareVersion::timestampBytes() const {
    // BtStream < 0.7.3 and LogAndStream < 0.5.4 use a 16-bit timer value (§3.1).
    if (firmwareId == 1) return code() < 7003u ? 2 : 3;
    if (firmwareId == 3) return code() < 5004u ? 2 : 3;
    return 3;
}

bool FirmwareVersion::supportsCrc() const { return firmwareId == 3 && code() >= 13007u; }
bool FirmwareVersion::supportsAckPrefixSwitch() const { return firmwareId == 3 && code() >= 15004u; }
bool FirmwareVersion::supportsBoardId() const {
    return (firmwareId == 3 && code() >= 3000u) || (firmwareId == 1 && code() >= 5000u) || firmwareId == 2;
}

std::string FirmwareVersion::toString() const {
    const char* name = firmwareId == 1 ? "BtStream" : firmwareId == 2 ? "SDLog" : firmwareId == 3 ? "LogAndStream" : "unknown";
    return std::string(name) + " " + std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

FirmwareVersion parseFirmwareVersion(std::span<const std::uint8_t> p) {
    if (p.size() != 6) {
        throw std::invalid_argument("expected a 6-byte firmware version, got " + std::to_string(p.size()) + " bytes");
    }
    FirmwareVersion v;
    v.firmwareId = static_cast<std::uint16_t>(p[0] | (p[1] << 8));
    v.major = static_cast<std::uint16_t>(p[2] | (p[3] << 8));
    v.minor = p[4];
    v.patch = p[5];
    return v;
}

ChannelInfo channelInfo(std::uint8_t id, MagLayout magLayout) {
    ChannelInfo c{id, 2, ValueType::U12Le};
    if (id <= 0x03) return c;                                        // LN accel, VBatt
    if (id <= 0x06) return {id, 2, ValueType::I16Le};                // WR accel
    if (id <= 0x09) return {id, 2, magLayout == MagLayout::Dlhc ? ValueType::I16Be : ValueType::I16Le};
    if (id <= 0x0C) return {id, 2, ValueType::I16Be};                // gyro
    if (id <= 0x13) return c;                                        // ADCs
    if (id <= 0x16) return {id, 2, ValueType::I16Be};                // alt accel
    if (id <= 0x19) return {id, 2, ValueType::I16Le};                // alt mag
    if (id == 0x1A) return {id, 2, ValueType::U16Be};
    if (id == 0x1B) return {id, 3, ValueType::U24Be};
    if (id == 0x1C) return {id, 2, ValueType::U16Le};
    if (id == 0x1D || id == 0x20) return {id, 1, ValueType::U8};
    if (id == 0x1E || id == 0x1F || id == 0x21 || id == 0x22) return {id, 3, ValueType::I24Be};
    if (id <= 0x26) return {id, 2, ValueType::I16Be};
    if (id <= 0x28) return c;
    return {id, 0, ValueType::U8};
}

MagLayout InquiryInfo::inferredMagLayout() const {
    for (std::size_t i = 0; i + 1 < channels.size(); ++i) {
        if (channels[i] == 0x07) return channels[i + 1] == 0x09 ? MagLayout::Dlhc : MagLayout::Ahtr;
    }
    return MagLayout::Ahtr;
}

std::optional<std::size_t> inquiryPayloadLength(std::span<const std::uint8_t> head) {
    if (head.size() < 7) return std::nullopt;
    return std::size_t{8} + head[6];
}

InquiryInfo parseInquiry(std::span<const std::uint8_t> p) {
    if (p.size() < 8) {
        throw std::invalid_argument("expected an inquiry payload of at least 8 bytes, got " + std::to_string(p.size()));
    }
    InquiryInfo info;
    info.divider = static_cast<std::uint16_t>(p[0] | (p[1] << 8));
    std::copy(p.begin() + 2, p.begin() + 6, info.config.begin());
    const std::size_t n = p[6];
    info.bufferSize = p[7];
    if (p.size() != 8 + n) {
        throw std::invalid_argument("expected an inquiry payload of " + std::to_string(8 + n) + " bytes for " +
                                    std::to_string(n) + " channels, got " + std::to_string(p.size()));
    }
    if (info.divider == 0) throw std::invalid_argument("expected a sampling divider > 0, got 0");
    info.channels.assign(p.begin() + 8, p.end());
    for (std::uint8_t id : info.channels) {
        if (channelInfo(id, MagLayout::Ahtr).sizeBytes == 0) {
            throw std::invalid_argument("expected a known channel id (0x00-0x28), got " + hexByte(id));
        }
    }
    return info;
}

std::vector<std::uint8_t> serializeInquiry(const InquiryInfo& info) {
    std::vector<std::uint8_t> out{static_cast<std::uint8_t>(info.divider & 0xFF),
                                  static_cast<std::uint8_t>(info.divider >> 8)};
    out.insert(out.end(), info.config.begin(), info.config.end());
    out.push_back(static_cast<std::uint8_t>(info.channels.size()));
    out.push_back(info.bufferSize);
    out.insert(out.end(), info.channels.begin(), info.channels.end());
    return out;
}

std::vector<std::uint8_t> channelListForSensors(std::uint32_t bitmap, MagLayout magLayout) {
    std::vector<std::uint8_t> list;
    if (bitmap & sensor::kLnAccel) list.insert(list.end(), {0x00, 0x01, 0x02});
    if (bitmap & sensor::kVBatt) list.push_back(0x03);
    if (bitmap & sensor::kGyro) list.insert(list.end(), {0x0A, 0x0B, 0x0C});
    if (bitmap & sensor::kWrAccel) list.insert(list.end(), {0x04, 0x05, 0x06});
    if (bitmap & sensor::kMag) {
        if (magLayout == MagLayout::Dlhc) list.insert(list.end(), {0x07, 0x09, 0x08});
        else list.insert(list.end(), {0x07, 0x08, 0x09});
    }
    return list;
}

PacketLayout makeLayout(const InquiryInfo& inquiry, int timestampBytes, MagLayout magLayout) {
    if (timestampBytes != 2 && timestampBytes != 3) {
        throw std::invalid_argument("expected a timestamp width of 2 or 3 bytes, got " + std::to_string(timestampBytes));
    }
    PacketLayout layout;
    layout.timestampBytes = timestampBytes;
    layout.magLayout = magLayout;
    std::size_t offset = 1 + static_cast<std::size_t>(timestampBytes);
    for (std::size_t i = 0; i < inquiry.channels.size(); ++i) {
        const std::uint8_t id = inquiry.channels[i];
        const ChannelInfo c = channelInfo(id, magLayout);
        if (c.sizeBytes == 0) throw std::invalid_argument("expected a known channel id, got " + hexByte(id));
        layout.channels.push_back(c);
        layout.offsets.push_back(offset);
        offset += c.sizeBytes;
        const int idx = static_cast<int>(i);
        if (id <= 0x02) layout.lnAccel[id] = idx;
        else if (id == 0x03) layout.vbatt = idx;
        else if (id <= 0x06) layout.wrAccel[id - 0x04] = idx;
        else if (id <= 0x09) layout.mag[id - 0x07] = idx;
        else if (id <= 0x0C) layout.gyro[id - 0x0A] = idx;
    }
    layout.packetBytes = offset;
    return layout;
}

namespace {
bool complete(const std::array<int, 3>& idx) { return idx[0] >= 0 && idx[1] >= 0 && idx[2] >= 0; }
}  // namespace

bool decodePacket(const PacketLayout& layout, std::span<const std::uint8_t> packet, RawSample& out) {
    if (layout.packetBytes == 0 || packet.size() < layout.packetBytes || packet[0] != op::kDataPacket) return false;
    const std::uint8_t* p = packet.data();
    out.timestamp = static_cast<std::uint32_t>(p[1] | (p[2] << 8));
    if (layout.timestampBytes == 3) out.timestamp |= static_cast<std::uint32_t>(p[3]) << 16;
    auto read3 = [&](const std::array<int, 3>& idx, std::array<std::int32_t, 3>& dst) {
        if (!complete(idx)) return false;
        for (int a = 0; a < 3; ++a) {
            const auto ci = static_cast<std::size_t>(idx[static_cast<std::size_t>(a)]);
            dst[static_cast<std::size_t>(a)] = readValue(p + layout.offsets[ci], layout.channels[ci].type);
        }
        return true;
    };
    out.hasLnAccel = read3(layout.lnAccel, out.lnAccel);
    out.hasWrAccel = read3(layout.wrAccel, out.wrAccel);
    out.hasGyro = read3(layout.gyro, out.gyro);
    out.hasMag = read3(layout.mag, out.mag);
    out.hasVBatt = layout.vbatt >= 0;
    if (out.hasVBatt) {
        const auto ci = static_cast<std::size_t>(layout.vbatt);
        out.vbatt = readValue(p + layout.offsets[ci], layout.channels[ci].type);
    }
    return true;
}

std::vector<std::uint8_t> encodePacket(const PacketLayout& layout, const RawSample& s) {
    std::vector<std::uint8_t> out(std::max<std::size_t>(layout.packetBytes, 4), 0);
    out.resize(std::max<std::size_t>(layout.packetBytes, 4));
    out[0] = op::kDataPacket;
    out[1] = static_cast<std::uint8_t>(s.timestamp & 0xFF);
    out[2] = static_cast<std::uint8_t>((s.timestamp >> 8) & 0xFF);
    if (layout.timestampBytes == 3) out[3] = static_cast<std::uint8_t>((s.timestamp >> 16) & 0xFF);
    auto write3 = [&](const std::array<int, 3>& idx, const std::array<std::int32_t, 3>& src) {
        for (std::size_t a = 0; a < 3; ++a) {
            if (idx[a] < 0) continue;
            const auto ci = static_cast<std::size_t>(idx[a]);
            writeValue(out.data() + layout.offsets[ci], layout.channels[ci].type, src[a]);
        }
    };
    write3(layout.lnAccel, s.lnAccel);
    write3(layout.wrAccel, s.wrAccel);
    write3(layout.gyro, s.gyro);
    write3(layout.mag, s.mag);
    if (layout.vbatt >= 0) {
        const auto ci = static_cast<std::size_t>(layout.vbatt);
        writeValue(out.data() + layout.offsets[ci], layout.channels[ci].type, s.vbatt);
    }
    return out;
}

std::optional<CalibrationBlock> parseCalibrationBlock(std::span<const std::uint8_t> b, CalSensor sensor) {
    if (b.size() != kCalibrationBlockBytes) {
        throw std::invalid_argument("expected a 21-byte calibration block, got " + std::to_string(b.size()) + " bytes");
    }
    if (allEqual(b, 0x00) || allEqual(b, 0xFF)) return std::nullopt;
    CalibrationBlock block;
    const double kScale = sensor == CalSensor::Gyro ? 100.0 : 1.0;
    for (std::size_t i = 0; i < 3; ++i) {
        block.offset[i] = readI16Be(b.data() + 2 * i);
        block.sensitivity[i] = readI16Be(b.data() + 6 + 2 * i) / kScale;
    }
    for (std::size_t i = 0; i < 9; ++i) block.alignment[i] = static_cast<std::int8_t>(b[12 + i]) / 100.0;
    return block;
}

std::array<std::uint8_t, kCalibrationBlockBytes> serializeCalibrationBlock(const CalibrationBlock& block,
                                                                           CalSensor sensor) {
    std::array<std::uint8_t, kCalibrationBlockBytes> b{};
    const double kScale = sensor == CalSensor::Gyro ? 100.0 : 1.0;
    for (std::size_t i = 0; i < 3; ++i) {
        writeI16Be(b.data() + 2 * i, std::lround(block.offset[i]));
        writeI16Be(b.data() + 6 + 2 * i, std::lround(block.sensitivity[i] * kScale));
    }
    for (std::size_t i = 0; i < 9; ++i) {
        const long v = std::clamp(std::lround(block.alignment[i] * 100.0), -128L, 127L);
        b[12 + i] = static_cast<std::uint8_t>(static_cast<std::int8_t>(v));
    }
    return b;
}

CalibrationBlock defaultLnAccelCalibration(Generation gen) {
    if (gen == Generation::Gen2Plus) return makeBlock(2253, {92, 92, 92}, kAlignKionixGyro);
    return makeBlock(2047, {83, 83, 83}, kAlignKionixGyro);
}

CalibrationBlock defaultGyroCalibration(std::uint8_t rangeCode) {
    static constexpr std::array<double, 4> kSens{131.0, 65.5, 32.8, 16.4};
    const double k = kSens[rangeCode < 4 ? rangeCode : 1];
    return makeBlock(0, {k, k, k}, kAlignKionixGyro);
}

CalibrationBlock defaultMagCalibration(Generation gen, std::uint8_t rangeCode) {
    if (gen == Generation::Gen2Plus) return makeBlock(0, {667, 667, 667}, kAlignAhtr);
    static constexpr std::array<double, 7> kXy{1100, 855, 670, 450, 400, 330, 230};
    static constexpr std::array<double, 7> kZ{980, 760, 600, 400, 355, 295, 205};
    const std::size_t i = (rangeCode >= 1 && rangeCode <= 7) ? rangeCode - 1u : 0u;
    return makeBlock(0, {kXy[i], kXy[i], kZ[i]}, kAlignDlhc);
}

CalibrationBlock defaultWrAccelCalibration(Generation gen, std::uint8_t rangeCode) {
    const std::size_t code = rangeCode < 4 ? rangeCode : 0u;
    if (gen == Generation::Gen2Plus) {
        static constexpr std::array<double, 4> kSens{1671, 209, 836, 418};  // codes 0/1/2/3 = ±2/16/4/8 g
        return makeBlock(0, {kSens[code], kSens[code], kSens[code]}, kAlignAhtr);
    }
    static constexpr std::array<double, 4> kSens{1631, 815, 408, 135};
    return makeBlock(0, {kSens[code], kSens[code], kSens[code]}, kAlignDlhc);
}

AppliedCalibration::AppliedCalibration(const CalibrationBlock& block) : m_block(block) {
    std::array<double, 9> rInv{};
    if (!invert3(block.alignment, rInv)) throw std::invalid_argument("expected an invertible alignment matrix, got a singular one");
    for (double k : block.sensitivity) {
        if (!(std::abs(k) > 1e-9)) throw std::invalid_argument("expected non-zero sensitivities, got 0");
    }
    for (std::size_t r = 0; r < 3; ++r) {
        for (std::size_t c = 0; c < 3; ++c) m_m[r * 3 + c] = rInv[r * 3 + c] / block.sensitivity[c];
    }
}

std::array<double, 3> AppliedCalibration::apply(const std::array<std::int32_t, 3>& raw) const {
    const double d0 = raw[0] - m_block.offset[0];
    const double d1 = raw[1] - m_block.offset[1];
    const double d2 = raw[2] - m_block.offset[2];
    return {m_m[0] * d0 + m_m[1] * d1 + m_m[2] * d2, m_m[3] * d0 + m_m[4] * d1 + m_m[5] * d2,
            m_m[6] * d0 + m_m[7] * d1 + m_m[8] * d2};
}

std::array<double, 3> AppliedCalibration::unapply(const std::array<double, 3>& v) const {
    const auto& r = m_block.alignment;
    std::array<double, 3> u{};
    for (std::size_t i = 0; i < 3; ++i) {
        const double rv = r[i * 3] * v[0] + r[i * 3 + 1] * v[1] + r[i * 3 + 2] * v[2];
        u[i] = m_block.sensitivity[i] * rv + m_block.offset[i];
    }
    return u;
}

DeviceCalibration defaultDeviceCalibration(Generation gen, const std::array<std::uint8_t, 4>& config) {
    DeviceCalibration cal;
    cal.lnAccel = defaultLnAccelCalibration(gen);
    cal.gyro = defaultGyroCalibration(config[2] & 0x03);
    cal.mag = defaultMagCalibration(gen, (config[2] >> 5) & 0x07);
    cal.wrAccel = defaultWrAccelCalibration(gen, (config[0] >> 2) & 0x03);
    return cal;
}

DeviceCalibration parseAllCalibration(std::span<const std::uint8_t> payload, Generation gen,
                                      const std::array<std::uint8_t, 4>& config) {
    if (payload.size() < 4 * kCalibrationBlockBytes) {
        throw std::invalid_argument("expected 84 bytes of calibration, got " + std::to_string(payload.size()));
    }
    DeviceCalibration cal = defaultDeviceCalibration(gen, config);
    auto take = [&](std::size_t i, CalSensor s, CalibrationBlock& dst) {
        if (auto b = parseCalibrationBlock(payload.subspan(i * kCalibrationBlockBytes, kCalibrationBlockBytes), s)) dst = *b;
    };
    take(0, CalSensor::LnAccel, cal.lnAccel);
    take(1, CalSensor::Gyro, cal.gyro);
    take(2, CalSensor::Mag, cal.mag);
    take(3, CalSensor::WrAccel, cal.wrAccel);
    return cal;
}

std::vector<std::uint8_t> serializeAllCalibration(const DeviceCalibration& cal) {
    std::vector<std::uint8_t> out;
    for (const auto& [block, sensor] : {std::pair{&cal.lnAccel, CalSensor::LnAccel}, std::pair{&cal.gyro, CalSensor::Gyro},
                                        std::pair{&cal.mag, CalSensor::Mag}, std::pair{&cal.wrAccel, CalSensor::WrAccel}}) {
        const auto b = serializeCalibrationBlock(*block, sensor);
        out.insert(out.end(), b.begin(), b.end());
    }
    return out;
}

SampleCalibrator::SampleCalibrator(const DeviceCalibration& cal)
    : m_ln(cal.lnAccel), m_gyro(cal.gyro), m_mag(cal.mag), m_wr(cal.wrAccel) {}

void SampleCalibrator::apply(const RawSample& raw, CalibratedSample& out) const {
    out.hasAccel = raw.hasLnAccel || raw.hasWrAccel;
    if (raw.hasLnAccel) out.accMPerS2 = m_ln.apply(raw.lnAccel);
    else if (raw.hasWrAccel) out.accMPerS2 = m_wr.apply(raw.wrAccel);
    out.hasGyro = raw.hasGyro;
    if (raw.hasGyro) {
        const auto dps = m_gyro.apply(raw.gyro);
        out.gyrRadPerS = {dps[0] * kDegToRad, dps[1] * kDegToRad, dps[2] * kDegToRad};
    }
    out.hasMag = raw.hasMag;
    if (raw.hasMag) {
        const auto gauss = m_mag.apply(raw.mag);
        out.magUT = {gauss[0] * kMicroTeslaPerGauss, gauss[1] * kMicroTeslaPerGauss, gauss[2] * kMicroTeslaPerGauss};
    }
    out.hasVBatt = raw.hasVBatt;
    if (raw.hasVBatt) out.vbattMilliVolt = raw.vbatt * 3000.0 / 4095.0 * 2.0;
}

void TimestampUnwrapper::reset(int timestampBytes) {
    m_modulus = timestampBytes == 2 ? (1u << 16) : (1u << 24);
    m_wraps = 0;
    m_last = 0;
    m_started = false;
}

std::uint64_t TimestampUnwrapper::push(std::uint32_t raw) {
    raw = static_cast<std::uint32_t>(raw % m_modulus);
    if (m_started && raw < m_last) ++m_wraps;
    m_last = raw;
    m_started = true;
    return m_wraps * m_modulus + raw;
}

// ---------------------------------------------------------------------------
// Reply lengths (§1.2): bytes after the reply opcode, or nullopt if more are needed.

std::optional<long> replyPayloadLength(std::uint8_t opcode, std::span<const std::uint8_t> rest) {
    auto lenPrefixed = [&](long extra) -> std::optional<long> {
        if (rest.empty()) return std::nullopt;
        return 1 + extra + rest[0];
    };
    switch (opcode) {
    case op::kInquiryRsp: {
        const auto n = inquiryPayloadLength(rest);
        if (!n) return std::nullopt;
        return static_cast<long>(*n);
    }
    case op::kSamplingRateRsp: return 2;
    case 0x0A: case 0x22: case op::kHwVersionRsp: case 0x31: case 0x35: case 0x38: case 0x3B:
    case 0x41: case 0x44: case 0x47: case 0x4A: case 0x4D: case 0x50: case 0x53: case 0x5F:
    case 0x6B: case 0x77: case 0x80: case 0x83: return 1;
    case op::kConfigBytesRsp: return 4;
    case op::kLnAccelCalRsp: case op::kGyroCalRsp: case op::kMagCalRsp: case op::kWrAccelCalRsp:
    case 0xAA: case 0xB0: return 21;
    case op::kAllCalibrationRsp: return 84;
    case op::kFwVersionRsp: return 6;
    case 0x3D: return 8;
    case 0x58: return 22;
    case 0x5C: return 3;
    case 0x6E: return 8;
    case 0x74: return 3;
    case 0x90: return 8;
    case 0x9F: return 24;
    case 0x62: case op::kDaughterCardIdRsp: case 0x68: case 0x7A: case 0x7D: case 0x86: case 0x8D: case 0xA2:
        return lenPrefixed(0);
    case 0x99: return lenPrefixed(2);
    default: return -1;
    }
}

// ---------------------------------------------------------------------------
// StreamDecoder

namespace {
constexpr std::uint32_t kTsTolerance = 2;  // ticks of jitter accepted around a multiple of the divider
constexpr std::uint64_t kMaxFastGap = 8;    // dividers; larger gaps need the look-ahead check
constexpr std::size_t kCompactThreshold = 8192;

/// A byte every device → host transmission can start with (§1.1, §3.4): a data
/// packet, an ACK (with or without a reply), a NACK, an in-stream response.
constexpr bool startsTransmission(std::uint8_t b) {
    return b == op::kDataPacket || b == op::kAck || b == op::kNack || b == op::kInstream;
}
}  // namespace

StreamDecoder::StreamDecoder() { m_buf.reserve(1024); }

void StreamDecoder::setLayout(const PacketLayout& layout, std::uint16_t divider) {
    m_layout = layout;
    m_hasLayout = layout.packetBytes > 0;
    m_divider = divider == 0 ? 1 : divider;
    m_unwrap.reset(layout.timestampBytes);
    m_haveLastTicks = false;
    m_locked = false;
}

void StreamDecoder::clearLayout() {
    m_hasLayout = false;
    m_locked = false;
    m_haveLastTicks = false;
}

void StreamDecoder::setCrcBytes(int crcBytes) { m_crcBytes = std::clamp(crcBytes, 0, 2); }

bool StreamDecoder::crcOk(std::size_t start, std::size_t len) const {
    if (m_crcBytes == 0) return true;
    const std::uint16_t crc = crc16(std::span<const std::uint8_t>(m_buf.data() + start, len));
    if (m_buf[start + len] != (crc & 0xFF)) return false;
    return m_crcBytes == 1 || m_buf[start + len + 1] == (crc >> 8);
}

void StreamDecoder::skip() {
    ++m_pos;
    ++m_stats.skippedBytes;
    m_skipping = true;
    if (m_locked) ++m_stats.resyncs;
    m_locked = false;
}

StreamDecoder::Step StreamDecoder::tryPacket(std::vector<StreamEvent>& events, bool atEnd) {
    if (!m_hasLayout) return Step::Skip;
    const std::size_t avail = m_buf.size() - m_pos;
    const std::size_t len = m_layout.packetBytes;
    const std::size_t total = len + static_cast<std::size_t>(m_crcBytes);
    if (avail < total) return atEnd ? Step::Skip : Step::NeedMore;
    const std::uint8_t* p = m_buf.data() + m_pos;
    const int tsBytes = m_layout.timestampBytes;
    const std::uint64_t modulus = tsBytes == 2 ? (1u << 16) : (1u << 24);
    auto rawTs = [tsBytes](const std::uint8_t* q) {
        std::uint32_t v = static_cast<std::uint32_t>(q[0] | (q[1] << 8));
        if (tsBytes == 3) v |= static_cast<std::uint32_t>(q[2]) << 16;
        return v;
    };
    const std::uint32_t raw = rawTs(p + 1);
    // The same timestamp twice is a duplicate (or a candidate inside one), never a new sample.
    if (m_haveLastTicks && raw == m_lastRaw) return Step::Skip;
    std::uint64_t gap = 0;  // in dividers, 0 = unknown
    bool onGrid = false;
    if (m_haveLastTicks) {
        const std::uint64_t delta = (raw + modulus - m_lastRaw) % modulus;
        gap = (delta + m_divider / 2) / m_divider;
        const std::uint64_t grid = gap * m_divider;
        const std::uint64_t err = delta > grid ? delta - grid : grid - delta;
        onGrid = gap >= 1 && err <= kTsTolerance;
    }

    if (m_crcBytes > 0) {
        if (!crcOk(m_pos, len)) {
            ++m_stats.crcErrors;
            return Step::Skip;
        }
        // A 1-byte CRC passes 1 in 256 random candidates (garbage, or a 0x00 inside a
        // packet after a resync): the timestamp must also fit the grid.
        if (m_haveLastTicks && !onGrid) {
            bool nextFits = false;
            const std::size_t next = total;
            if (avail >= next + 1 + static_cast<std::size_t>(tsBytes) && p[next] == op::kDataPacket) {
                const std::uint64_t d = (rawTs(p + next + 1) + modulus - raw) % modulus;
                nextFits = d >= m_divider - kTsTolerance && d <= m_divider + kTsTolerance;
            } else if (avail < next + 1 + static_cast<std::size_t>(tsBytes) && !atEnd) {
                return Step::NeedMore;
            }
            if (!nextFits) return Step::Skip;
        }
    } else {
        auto gridStep = [&](std::uint32_t from, std::uint32_t to) -> bool {
            const std::uint64_t d = (to + modulus - from) % modulus;
            const std::uint64_t k = (d + m_divider / 2) / m_divider;
            const std::uint64_t e = d > k * m_divider ? d - k * m_divider : k * m_divider - d;
            return k >= 1 && k <= kMaxFastGap && e <= kTsTolerance;
        };
        const bool endKnown = avail > len;
        const std::uint8_t after = endKnown ? p[len] : 0;
        const bool headerAfter = endKnown && after == op::kDataPacket;
        const bool fullHeaderAfter = headerAfter && avail >= len + 1 + static_cast<std::size_t>(tsBytes);
        // Strong evidence: the next packet starts right after this one, one divider on.
        const bool strongEnd = fullHeaderAfter && gridStep(raw, rawTs(p + len + 1));
        if (!strongEnd) {
            if (headerAfter && !fullHeaderAfter && !atEnd) return Step::NeedMore;
            // Weak evidence: a reply, a NACK or a status push follows (they
            // interleave with packets, §3.4); only trusted when the timestamp also
            // fits the grid. A NACK (v1.x, §1.1) stands where the ACK of a refused
            // command would and carries no payload, so the next transmission starts
            // right after it. Issue 11: without it the first packet after START,
            // followed by the NACK of a TOGGLE_LED sent meanwhile, was skipped byte by
            // byte and an FF among its bytes taken for the ACK the driver waited for.
            bool weakEnd = false;
            if (endKnown && (after == op::kAck || after == op::kNack || after == op::kInstream) &&
                (!m_haveLastTicks || onGrid)) {
                if (avail < len + 2) {
                    if (!atEnd) return Step::NeedMore;
                    weakEnd = true;
                } else {
                    const std::uint8_t second = p[len + 1];
                    if (after == op::kAck) {
                        weakEnd = second == op::kDataPacket || second == op::kInstream ||
                                  replyPayloadLength(second, {}) != std::optional<long>(-1);
                    } else if (after == op::kNack) {
                        weakEnd = startsTransmission(second);
                    } else {
                        weakEnd = second == op::kInstreamStatus || second == op::kInstreamBattery ||
                                  second == op::kInstreamDir;
                    }
                }
            }
            // A continuation starting inside the candidate means it was truncated.
            for (std::size_t q = 1; q < len; ++q) {
                if (p[q] != op::kDataPacket) continue;
                const std::size_t have = std::min<std::size_t>(static_cast<std::size_t>(tsBytes), avail - q - 1);
                if (have == static_cast<std::size_t>(tsBytes)) {
                    const std::uint32_t innerRaw = rawTs(p + q + 1);
                    if (!gridStep(raw, innerRaw)) continue;
                    // Wait for this candidate's end before throwing it away: a
                    // complete packet followed by the next one is kept (strongEnd).
                    if (!endKnown && !atEnd) return Step::NeedMore;
                    // The inner header is only evidence of a truncated packet when it
                    // is one itself: the next packet starts right after it, on the
                    // grid; or, failing that, it is the very next sample (a packet cut
                    // short is followed by its successor) and no reply or ACK vouches
                    // for this packet's end. Sensor bytes inside a whole packet can
                    // read as a header a few periods on: "00 56 01 1f" inside packet
                    // 0x1ef897, 7 periods on, followed by a clock-ping reply (so no
                    // strongEnd) threw the real packet away and the fast path then took
                    // the bytes for sample 0x1f0156 (issue 12: GarbageWithoutCrc, 1 in
                    // 70 loaded runs; NoCrcFaultRecovery.* replays it).
                    const std::size_t innerEnd = q + len;
                    if (avail >= innerEnd + 1 + static_cast<std::size_t>(tsBytes)) {
                        if (p[innerEnd] == op::kDataPacket && gridStep(innerRaw, rawTs(p + innerEnd + 1))) return Step::Skip;
                    } else if (!atEnd) {
                        return Step::NeedMore;
                    }
                    const std::uint64_t innerStep = ((innerRaw + modulus - raw) % modulus + m_divider / 2) / m_divider;
                    if (innerStep == 1 && !weakEnd) return Step::Skip;
                    continue;
                }
                // A 0x00 as the very last byte proves nothing yet; waiting for it would
                // delay one packet in 256 by a whole period, so only a header that has
                // begun to match makes the decoder wait.
                if (atEnd || have == 0) continue;
                for (std::uint64_t k = 1; k <= 2; ++k) {
                    const auto next = static_cast<std::uint32_t>((raw + k * m_divider) % modulus);
                    bool match = true;
                    for (std::size_t i = 0; i < have && match; ++i) {
                        match = p[q + 1 + i] == static_cast<std::uint8_t>((next >> (8 * i)) & 0xFF);
                    }
                    if (match) return Step::NeedMore;
                }
            }
            // The timestamp continuing the last accepted packet within a few periods is
            // itself strong evidence with 24-bit stamps (a random candidate fits with
            // p ≈ 2e-6), so it re-locks even between two garbage bursts; 16-bit stamps
            // (p ≈ 6e-4) only keep an existing lock.
            const bool fast = (m_locked || tsBytes == 3) && onGrid && gap <= kMaxFastGap;
            if (!fast && !weakEnd) {
                if (!endKnown && !atEnd) return Step::NeedMore;
                if (endKnown) return Step::Skip;
            }
        }
    }

    StreamEvent ev;
    ev.kind = StreamEvent::Kind::Packet;
    decodePacket(m_layout, std::span<const std::uint8_t>(p, len), ev.sample);
    if (m_haveLastTicks) {
        const std::uint64_t delta = (raw + modulus - m_lastRaw) % modulus;
        m_lastTicks += delta;
        if (gap > 1) {
            ev.lostBefore = gap - 1;
            m_stats.lostPackets += gap - 1;
        }
    } else {
        m_lastTicks = raw;
        m_haveLastTicks = true;
    }
    m_lastRaw = raw;
    ev.ticks = m_lastTicks;
    events.push_back(std::move(ev));
    ++m_stats.packets;
    m_locked = true;
    // Issue 11's rare missed packet: a packet truncated by exactly its last CRC
    // byte, where that byte is 0x00, is completed by the next packet's header
    // (0x00): the CRC holds and the bytes alone cannot tell. Both readings are
    // kept: the shared 0x00 stays in the buffer as a candidate header, and if no
    // packet starts there it is passed over without counting it as skipped.
    if (m_crcBytes > 0 && p[total - 1] == op::kDataPacket) {
        m_pos += total - 1;
        m_sharedHeader = true;
    } else {
        m_pos += total;
    }
    return Step::Consumed;
}

StreamDecoder::Step StreamDecoder::tryInstream(std::size_t start, bool withAck, std::vector<StreamEvent>& events) {
    const std::size_t at = start + (withAck ? 1 : 0);  // index of the 0x8A
    if (m_buf.size() < at + 2) return Step::NeedMore;
    const std::uint8_t sub = m_buf[at + 1];
    std::size_t payload = 0;
    if (sub == op::kInstreamStatus) payload = 1;
    else if (sub == op::kInstreamBattery) payload = 3;
    else if (sub == op::kInstreamDir && m_ackHint != AckHint::BareAck) {
        // Only ever a reply to GET_DIR: a host that expects no reply treats it as noise,
        // so a stray "8A 88 len" in garbage cannot swallow up to 256 bytes of packets.
        if (m_buf.size() < at + 3) return Step::NeedMore;
        payload = 1u + m_buf[at + 2];
    } else {
        return Step::Skip;
    }
    const std::size_t msgLen = at + 2 + payload - start;
    if (m_buf.size() < start + msgLen + static_cast<std::size_t>(m_crcBytes)) return Step::NeedMore;
    if (!crcOk(start, msgLen)) {
        ++m_stats.crcErrors;
        return Step::Skip;
    }
    StreamEvent ev;
    ev.kind = StreamEvent::Kind::Instream;
    ev.opcode = sub;
    ev.payload.assign(m_buf.begin() + static_cast<std::ptrdiff_t>(at + 2),
                      m_buf.begin() + static_cast<std::ptrdiff_t>(at + 2 + payload));
    events.push_back(std::move(ev));
    m_pos = start + msgLen + static_cast<std::size_t>(m_crcBytes);
    return Step::Consumed;
}

StreamDecoder::Step StreamDecoder::tryAck(std::vector<StreamEvent>& events, bool atEnd) {
    const std::size_t avail = m_buf.size() - m_pos;
    auto bareAck = [&]() {
        events.push_back(StreamEvent{});
        m_pos += 1 + static_cast<std::size_t>(m_crcBytes);
        return Step::Consumed;
    };
    if (m_crcBytes > 0) {
        if (avail < 1 + static_cast<std::size_t>(m_crcBytes)) return atEnd ? Step::Skip : Step::NeedMore;
        if (crcOk(m_pos, 1)) return bareAck();
    } else {
        if (m_ackHint == AckHint::BareAck) {
            // Without CRC a bare ACK is one byte of evidence. Right after skipped
            // bytes of a stream that may carry packets (a layout is known), an FF
            // is as likely a byte of what is being skipped (a packet's value,
            // noise) as an ACK, and taking it for one completes the wrong command
            // (issue 11): there it must be followed by the start of a
            // transmission. While streaming that byte comes within one sampling
            // period; idle, no noise precedes an ACK (if some did, the command
            // would time out: a refusal, never a false acknowledgement).
            if (m_skipping && m_hasLayout) {
                if (avail < 2) return atEnd ? Step::Skip : Step::NeedMore;
                if (!startsTransmission(m_buf[m_pos + 1])) return Step::Skip;
            }
            return bareAck();
        }
        if (avail < 2) {
            if (atEnd) return bareAck();
            return Step::NeedMore;
        }
    }
    const std::uint8_t opcode = m_buf[m_pos + 1];
    if (m_ackHint == AckHint::Reply && m_expectedReply != 0 && opcode != m_expectedReply && opcode != op::kInstream) return Step::Skip;
    if (opcode == op::kInstream) {
        const Step s = tryInstream(m_pos, true, events);
        if (s == Step::NeedMore && atEnd) return Step::Skip;
        return s;
    }
    const auto rest = std::span<const std::uint8_t>(m_buf.data() + m_pos + 2, avail - 2);
    const auto payloadLen = replyPayloadLength(opcode, rest);
    if (!payloadLen) return atEnd ? Step::Skip : Step::NeedMore;
    if (*payloadLen < 0) {
        if (m_crcBytes > 0) {
            ++m_stats.crcErrors;
            return Step::Skip;
        }
        return bareAck();
    }
    const std::size_t msgLen = 2 + static_cast<std::size_t>(*payloadLen);
    if (avail < msgLen + static_cast<std::size_t>(m_crcBytes)) return atEnd ? Step::Skip : Step::NeedMore;
    if (!crcOk(m_pos, msgLen)) {
        ++m_stats.crcErrors;
        return Step::Skip;
    }
    StreamEvent ev;
    ev.kind = StreamEvent::Kind::Response;
    ev.opcode = opcode;
    ev.payload.assign(rest.begin(), rest.begin() + *payloadLen);
    observeResponse(ev);
    events.push_back(std::move(ev));
    m_pos += msgLen + static_cast<std::size_t>(m_crcBytes);
    return Step::Consumed;
}

void StreamDecoder::observeResponse(const StreamEvent& ev) {
    if (!m_autoLayout) return;
    if (ev.opcode == op::kFwVersionRsp && ev.payload.size() == 6) {
        m_tsBytes = parseFirmwareVersion(ev.payload).timestampBytes();
    } else if (ev.opcode == op::kDaughterCardIdRsp && ev.payload.size() >= 4) {
        m_generation = generationFromBoard(ev.payload[1], ev.payload[2], ev.payload[3]);
    } else if (ev.opcode == op::kInquiryRsp) {
        try {
            InquiryInfo info = parseInquiry(ev.payload);
            const MagLayout mag = m_generation == Generation::Gen1       ? MagLayout::Dlhc
                                  : m_generation == Generation::Gen2Plus ? MagLayout::Ahtr
                                                                         : info.inferredMagLayout();
            setLayout(makeLayout(info, m_tsBytes, mag), info.divider);
            m_inquiry = std::move(info);
        } catch (const std::invalid_argument&) {
            // A corrupt inquiry leaves the previous layout in place.
        }
    }
}

StreamDecoder::Step StreamDecoder::tryNack(std::vector<StreamEvent>& events, bool atEnd) {
    if (m_crcBytes > 0) {
        if (m_buf.size() - m_pos < 1 + static_cast<std::size_t>(m_crcBytes)) return Step::NeedMore;
        if (!crcOk(m_pos, 1)) return Step::Skip;
    } else if (m_skipping && m_hasLayout) {
        // As for a bare ACK (tryAck): an FE among skipped bytes would refuse the
        // command in flight unless a transmission starts right after it.
        if (m_buf.size() - m_pos < 2) return atEnd ? Step::Skip : Step::NeedMore;
        if (!startsTransmission(m_buf[m_pos + 1])) return Step::Skip;
    }
    StreamEvent ev;
    ev.kind = StreamEvent::Kind::Nack;
    events.push_back(std::move(ev));
    m_pos += 1 + static_cast<std::size_t>(m_crcBytes);
    return Step::Consumed;
}

bool StreamDecoder::sharedMayStartPacket() const {
    // Only a header whose timestamp continues the packet just accepted (1..2
    // dividers on) is worth waiting for: anything else (an ACK, a reply) after a
    // packet ending in 0x00 must not wait for a whole packet's worth of bytes.
    const int tsBytes = m_layout.timestampBytes;
    const std::size_t have = std::min<std::size_t>(static_cast<std::size_t>(tsBytes), m_buf.size() - m_pos - 1);
    const std::uint64_t modulus = tsBytes == 2 ? (1u << 16) : (1u << 24);
    for (std::uint64_t k = 1; k <= 2; ++k) {
        const auto next = static_cast<std::uint32_t>((m_lastRaw + k * m_divider) % modulus);
        bool match = true;
        for (std::size_t i = 0; i < have && match; ++i) {
            const std::uint32_t b = (next >> (8 * i)) & 0xFF;
            // Within the timestamp tolerance only the low byte can differ.
            match = i == 0 ? (m_buf[m_pos + 1] + 256 - b) % 256 <= kTsTolerance || (b + 256 - m_buf[m_pos + 1]) % 256 <= kTsTolerance
                           : m_buf[m_pos + 1 + i] == b;
        }
        if (match) return true;
    }
    return false;
}

void StreamDecoder::parse(std::vector<StreamEvent>& events, bool atEnd) {
    while (m_pos < m_buf.size()) {
        // The byte here is the last one of the packet just accepted (see tryPacket).
        const bool shared = m_sharedHeader;
        m_sharedHeader = false;
        const auto crcErrorsBefore = m_stats.crcErrors;
        Step step = Step::Skip;
        switch (m_buf[m_pos]) {
        case op::kDataPacket: step = tryPacket(events, atEnd); break;
        case op::kAck: step = tryAck(events, atEnd); break;
        case op::kNack: step = tryNack(events, atEnd); break;
        case op::kInstream:
            step = tryInstream(m_pos, false, events);
            if (step == Step::NeedMore && atEnd) step = Step::Skip;
            break;
        default: break;
        }
        if (step == Step::NeedMore && shared && !sharedMayStartPacket()) step = Step::Skip;
        if (step == Step::NeedMore) {
            if (!atEnd) {
                m_sharedHeader = shared;
                break;
            }
            step = Step::Skip;
        }
        if (step == Step::Consumed) m_skipping = false;
        if (step == Step::Skip) {
            // A candidate read at the shared byte that fails its checksum is the
            // expected case (the byte was the previous packet's last): not a
            // corrupt packet, so not a CRC error (an ACK or a reply right after
            // such a packet made the driver report CRC errors on a clean link).
            if (shared) m_stats.crcErrors = crcErrorsBefore;
            if (shared) {
                ++m_pos;  // no packet starts there: it was that packet's byte, not noise
            } else {
                skip();
            }
        }
    }
    if (m_pos > kCompactThreshold || m_pos == m_buf.size()) {
        m_buf.erase(m_buf.begin(), m_buf.begin() + static_cast<std::ptrdiff_t>(m_pos));
        m_pos = 0;
    }
}

void StreamDecoder::feed(std::span<const std::uint8_t> bytes, std::vector<StreamEvent>& events) {
    m_stats.bytesIn += bytes.size();
    m_buf.insert(m_buf.end(), bytes.begin(), bytes.end());
    parse(events, false);
}

void StreamDecoder::finish(std::vector<StreamEvent>& events) { parse(events, true); }

}  // namespace armrehab::devices::shimmer
