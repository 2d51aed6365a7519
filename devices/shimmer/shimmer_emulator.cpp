// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/shimmer/shimmer_emulator.h"

#include <algorithm>
#include <cmath>

namespace armrehab::devices::shimmer {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadToDeg = 180.0 / kPi;

/// Number of argument bytes after `opcode` (§1.2), or -1 for a length-prefixed command.
int argumentBytes(std::uint8_t opcode) {
    switch (opcode) {
    case 0x09: case 0x21: case 0x30: case 0x37: case 0x3A: case 0x40: case 0x43: case 0x46: case 0x49:
    case 0x4C: case 0x4F: case 0x52: case 0x5E: case 0x6A: case 0x7F: case 0x82: case 0x8B: case 0xA3:
        return 1;
    case 0x05: case 0x66: case 0xB7: return 2;
    case 0x08: case 0x63: case 0x73: case 0x8E: case 0x9A: return 3;
    case 0x0E: return 4;
    case 0x6D: case 0x8F: return 8;
    case 0x11: case 0x14: case 0x17: case 0x1A: return 21;
    default: return 0;
    }
}

std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

bool isSetCommand(std::uint8_t opcode) {
    switch (opcode) {
    case 0x05: case 0x08: case 0x09: case 0x0E: case 0x11: case 0x14: case 0x17: case 0x1A: case 0x21:
    case 0x37: case 0x3A: case 0x40: case 0x43: case 0x46: case 0x49: case 0x4C: case 0x4F: case 0x52:
        return true;
    default: return false;
    }
}

}  // namespace

MotionSample syntheticArmMotion(double t) {
    // Orientation R_W_s = Rz(α) · Rx(β); body rate ω = (β', α' sin β, α' cos β).
    const double wa = 2 * kPi / 4.0, wb = 2 * kPi / 3.0;
    const double a = 0.8 * std::sin(wa * t), ad = 0.8 * wa * std::cos(wa * t), add = -0.8 * wa * wa * std::sin(wa * t);
    const double b = 0.5 * std::sin(wb * t + 0.4), bd = 0.5 * wb * std::cos(wb * t + 0.4),
                 bdd = -0.5 * wb * wb * std::sin(wb * t + 0.4);
    const double sa = std::sin(a), ca = std::cos(a), sb = std::sin(b), cb = std::cos(b);
    const std::array<double, 3> w{bd, ad * sb, ad * cb};
    const std::array<double, 3> wdot{bdd, add * sb + ad * bd * cb, add * cb - ad * bd * sb};
    // R = Rz(a) Rx(b), rows: world axes.
    const std::array<double, 9> R{ca, -sa * cb, sa * sb, sa, ca * cb, -ca * sb, 0.0, sb, cb};
    auto toBody = [&R](const std::array<double, 3>& v) {  // Rᵀ v
        return std::array<double, 3>{R[0] * v[0] + R[3] * v[1] + R[6] * v[2], R[1] * v[0] + R[4] * v[1] + R[7] * v[2],
                                     R[2] * v[0] + R[5] * v[1] + R[8] * v[2]};
    };
    const std::array<double, 3> lever{0.0, -0.3, 0.0};  // sensor 0.3 m from the rotation centre, body frame
    const auto wxr = cross(w, lever);
    const auto centripetal = cross(w, wxr);
    const auto tangential = cross(wdot, lever);
    const auto up = toBody({0.0, 0.0, 9.81});
    MotionSample m;
    for (std::size_t i = 0; i < 3; ++i) m.accMPerS2[i] = up[i] + centripetal[i] + tangential[i];
    m.gyrRadPerS = w;
    m.magUT = toBody({0.0, 20.0, -40.0});
    return m;
}

DeviceCalibration emulatorFactoryCalibration(Generation gen) {
    DeviceCalibration cal = defaultDeviceCalibration(gen, {0x50, 0x9B, 0x39, 0x08});
    const double ln0 = cal.lnAccel.offset[0];
    const double lnK = cal.lnAccel.sensitivity[0];
    cal.lnAccel.offset = {ln0 - 7, ln0 + 8, ln0 + 2};
    cal.lnAccel.sensitivity = {lnK, lnK + 1, lnK - 1};
    cal.gyro.offset = {3, -5, 2};
    cal.gyro.sensitivity = {65.12, 65.87, 65.5};
    cal.mag.offset = {5, -12, 8};
    const auto& k = cal.mag.sensitivity;
    cal.mag.sensitivity = {k[0] - 10, k[1] + 10, k[2] - 5};
    return cal;
}

ShimmerEmulator::ShimmerEmulator(EmulatorParams params, MotionSource motion)
    : m_params(std::move(params)),
      m_motion(std::move(motion)),
      m_generation(generationFromBoard(m_params.boardId, m_params.boardMajor, m_params.boardMinor)),
      m_rng(m_params.seed) {
    m_calibration = calibrationForRanges();
}

DeviceCalibration ShimmerEmulator::calibrationForRanges() const {
    const DeviceCalibration factory = m_params.calibration ? *m_params.calibration : emulatorFactoryCalibration(m_generation);
    DeviceCalibration cal = defaultDeviceCalibration(m_generation, m_config);
    cal.lnAccel = factory.lnAccel;
    // The stored blocks belong to the default ranges; other ranges use the datasheet values.
    if ((m_config[2] & 0x03) == 1) cal.gyro = factory.gyro;
    if (((m_config[2] >> 5) & 0x07) == 1 || m_generation == Generation::Gen2Plus) cal.mag = factory.mag;
    if (((m_config[0] >> 2) & 0x03) == 0) cal.wrAccel = factory.wrAccel;
    return cal;
}

std::uint64_t ShimmerEmulator::ticksAt(double t) const {
    return m_params.startTicks + static_cast<std::uint64_t>(std::floor(t * kClockHz * (1.0 + m_params.clockSkewPpm * 1e-6)));
}

double ShimmerEmulator::trueTimeAtTicks(std::uint64_t ticks) const {
    return static_cast<double>(ticks - m_params.startTicks) / (kClockHz * (1.0 + m_params.clockSkewPpm * 1e-6));
}

InquiryInfo ShimmerEmulator::inquiry() const {
    InquiryInfo info;
    info.divider = m_divider;
    info.config = m_config;
    info.bufferSize = 1;
    info.channels = channelListForSensors(m_sensors, m_generation == Generation::Gen1 ? MagLayout::Dlhc : MagLayout::Ahtr);
    return info;
}

void ShimmerEmulator::reply(std::vector<std::uint8_t> msg, std::vector<std::uint8_t>& out) const {
    if (m_crcBytes > 0) {
        const std::uint16_t crc = crc16(msg);
        msg.push_back(static_cast<std::uint8_t>(crc & 0xFF));
        if (m_crcBytes == 2) msg.push_back(static_cast<std::uint8_t>(crc >> 8));
    }
    out.insert(out.end(), msg.begin(), msg.end());
}

std::vector<std::uint8_t> ShimmerEmulator::receive(std::span<const std::uint8_t> hostBytes) {
    std::vector<std::uint8_t> out;
    m_hostBuf.insert(m_hostBuf.end(), hostBytes.begin(), hostBytes.end());
    std::size_t pos = 0;
    while (pos < m_hostBuf.size()) {
        const std::uint8_t opcode = m_hostBuf[pos];
        std::size_t args = static_cast<std::size_t>(argumentBytes(opcode));
        if (m_hostBuf.size() - pos < 1 + args) break;
        handleCommand(opcode, std::span<const std::uint8_t>(m_hostBuf.data() + pos + 1, args), out);
        pos += 1 + args;
    }
    m_hostBuf.erase(m_hostBuf.begin(), m_hostBuf.begin() + static_cast<std::ptrdiff_t>(pos));
    return out;
}

void ShimmerEmulator::handleCommand(std::uint8_t opcode, std::span<const std::uint8_t> args, std::vector<std::uint8_t>& out) {
    m_commandLog.push_back(opcode);
    if (m_streaming && m_params.nackWhileStreaming && isSetCommand(opcode)) {
        reply({op::kNack}, out);
        return;
    }
    const std::uint8_t ack = op::kAck;
    auto withAck = [&](std::uint8_t rsp, std::span<const std::uint8_t> payload) {
        std::vector<std::uint8_t> msg{ack, rsp};
        msg.insert(msg.end(), payload.begin(), payload.end());
        reply(std::move(msg), out);
    };
    auto setCal = [&](CalibrationBlock& dst, CalSensor s) {
        if (auto b = parseCalibrationBlock(args, s)) dst = *b;
        reply({ack}, out);
    };
    switch (opcode) {
    case op::kGetHwVersion: withAck(op::kHwVersionRsp, std::array<std::uint8_t, 1>{m_params.hardwareVersion}); break;
    case op::kGetFwVersion: {
        const auto& f = m_params.firmware;
        const std::array<std::uint8_t, 6> p{static_cast<std::uint8_t>(f.firmwareId & 0xFF), static_cast<std::uint8_t>(f.firmwareId >> 8),
                                            static_cast<std::uint8_t>(f.major & 0xFF), static_cast<std::uint8_t>(f.major >> 8),
                                            f.minor, f.patch};
        withAck(op::kFwVersionRsp, p);
        break;
    }
    case op::kGetDaughterCardId: {
        const std::array<std::uint8_t, 3> card{m_params.boardId, m_params.boardMajor, m_params.boardMinor};
        const std::size_t len = std::min<std::size_t>(args[0], 3);
        const std::size_t off = std::min<std::size_t>(args[1], 3);
        std::vector<std::uint8_t> p{static_cast<std::uint8_t>(len)};
        for (std::size_t i = 0; i < len; ++i) p.push_back(off + i < 3 ? card[off + i] : 0);
        withAck(op::kDaughterCardIdRsp, p);
        break;
    }
    case op::kSetAckPrefix: m_ackPrefix = args[0] != 0; reply({ack}, out); break;
    case op::kSetCrc:
        if (!m_params.firmware.supportsCrc()) break;  // unknown to older firmware: ignored
        m_crcBytes = std::min<int>(args[0], 2);  // switched before the ACK is built (§1.4)
        reply({ack}, out);
        break;
    case op::kStopStreaming: m_streaming = false; reply({ack}, out); break;
    case op::kSetSamplingRate: {
        const auto d = static_cast<std::uint16_t>(args[0] | (args[1] << 8));
        if (d > 0) m_divider = d;
        reply({ack}, out);
        break;
    }
    case op::kGetSamplingRate:
        withAck(op::kSamplingRateRsp, std::array<std::uint8_t, 2>{static_cast<std::uint8_t>(m_divider & 0xFF),
                                                                   static_cast<std::uint8_t>(m_divider >> 8)});
        break;
    case op::kSetSensors:
        // This emulator supports the kinematic sensors only (the firmware would also
        // correct conflicting selections, §2.3).
        m_sensors = static_cast<std::uint32_t>(args[0] | (args[1] << 8) | (args[2] << 16)) &
                    (sensor::kLnAccel | sensor::kGyro | sensor::kMag | sensor::kVBatt | sensor::kWrAccel);
        reply({ack}, out);
        break;
    case op::kSetConfigBytes:
        std::copy(args.begin(), args.end(), m_config.begin());
        m_calibration = calibrationForRanges();
        reply({ack}, out);
        break;
    case op::kGetConfigBytes: withAck(op::kConfigBytesRsp, m_config); break;
    case 0x49:  // SET_GYRO_RANGE
        m_config[2] = static_cast<std::uint8_t>((m_config[2] & ~0x03) | (args[0] & 0x03));
        m_calibration = calibrationForRanges();
        reply({ack}, out);
        break;
    case op::kGetAllCalibration: withAck(op::kAllCalibrationRsp, serializeAllCalibration(m_calibration)); break;
    case op::kGetLnAccelCal: withAck(op::kLnAccelCalRsp, serializeCalibrationBlock(m_calibration.lnAccel, CalSensor::LnAccel)); break;
    case op::kGetGyroCal: withAck(op::kGyroCalRsp, serializeCalibrationBlock(m_calibration.gyro, CalSensor::Gyro)); break;
    case op::kGetMagCal: withAck(op::kMagCalRsp, serializeCalibrationBlock(m_calibration.mag, CalSensor::Mag)); break;
    case op::kGetWrAccelCal: withAck(op::kWrAccelCalRsp, serializeCalibrationBlock(m_calibration.wrAccel, CalSensor::WrAccel)); break;
    case 0x11: setCal(m_calibration.lnAccel, CalSensor::LnAccel); break;
    case 0x14: setCal(m_calibration.gyro, CalSensor::Gyro); break;
    case 0x17: setCal(m_calibration.mag, CalSensor::Mag); break;
    case 0x1A: setCal(m_calibration.wrAccel, CalSensor::WrAccel); break;
    case op::kInquiry: withAck(op::kInquiryRsp, serializeInquiry(inquiry())); break;
    case op::kStartStreaming:
        reply({ack}, out);
        if (!m_streaming) {
            m_streaming = true;
            m_nextPacketTicks = ticksAt(m_now) + m_divider;
        }
        break;
    case op::kGetRwc:
        if (!m_params.answersRwc) break;
        {
            const std::uint64_t rwc = m_rwcOffsetTicks + ticksAt(m_now);
            std::array<std::uint8_t, 8> p{};
            for (std::size_t i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(rwc >> (8 * i));
            withAck(op::kRwcRsp, p);
        }
        break;
    case op::kSetRwc:
        if (!m_params.answersRwc) break;
        {
            std::uint64_t v = 0;
            for (std::size_t i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(args[i]) << (8 * i);
            m_rwcOffsetTicks = v - ticksAt(m_now);
            reply({ack}, out);
        }
        break;
    case op::kToggleLed:
        if (m_streaming && m_params.nackLedWhileStreaming) {
            reply({op::kNack}, out);
            break;
        }
        m_ledOn = !m_ledOn;
        m_ledToggleTimesS.push_back(m_now);
        reply({ack}, out);
        break;
    case op::kGetStatus: {
        // bit 1 sensing, bit 4 BT streaming, bit 7 red-LED toggle state (§1.3)
        const std::uint8_t status = static_cast<std::uint8_t>((m_streaming ? 0x12 : 0x00) | (m_ledOn ? 0x80 : 0x00));
        reply({ack, op::kInstream, op::kInstreamStatus, status}, out);
        break;
    }
    case op::kGetVbatt: {
        const auto raw = static_cast<std::uint16_t>(std::lround(m_params.batteryMilliVolt / (3000.0 / 4095.0 * 2.0)));
        std::vector<std::uint8_t> msg;
        if (m_ackPrefix) msg.push_back(ack);
        msg.insert(msg.end(), {op::kInstream, op::kInstreamBattery, static_cast<std::uint8_t>(raw & 0xFF),
                               static_cast<std::uint8_t>(raw >> 8), 0x80});
        reply(std::move(msg), out);
        break;
    }
    case op::kTestConnection: reply({ack}, out); break;
    default:
        // Unknown opcodes are ignored without reply (§1.1); so are ones this emulator does not model.
        if (argumentBytes(opcode) > 0 || opcode == 0x5A || opcode == 0x5B) reply({ack}, out);
        break;
    }
}

RawSample ShimmerEmulator::quantise(const MotionSample& m, std::uint32_t timestamp) const {
    RawSample s;
    s.timestamp = timestamp;
    auto round3 = [](const std::array<double, 3>& u) {
        return std::array<std::int32_t, 3>{static_cast<std::int32_t>(std::lround(u[0])), static_cast<std::int32_t>(std::lround(u[1])),
                                           static_cast<std::int32_t>(std::lround(u[2]))};
    };
    s.hasLnAccel = (m_sensors & sensor::kLnAccel) != 0;
    s.lnAccel = round3(AppliedCalibration(m_calibration.lnAccel).unapply(m.accMPerS2));
    s.hasWrAccel = (m_sensors & sensor::kWrAccel) != 0;
    s.wrAccel = round3(AppliedCalibration(m_calibration.wrAccel).unapply(m.accMPerS2));
    s.hasGyro = (m_sensors & sensor::kGyro) != 0;
    const std::array<double, 3> dps{m.gyrRadPerS[0] * kRadToDeg, m.gyrRadPerS[1] * kRadToDeg, m.gyrRadPerS[2] * kRadToDeg};
    s.gyro = round3(AppliedCalibration(m_calibration.gyro).unapply(dps));
    s.hasMag = (m_sensors & sensor::kMag) != 0;
    const std::array<double, 3> gauss{m.magUT[0] / kMicroTeslaPerGauss, m.magUT[1] / kMicroTeslaPerGauss,
                                      m.magUT[2] / kMicroTeslaPerGauss};
    s.mag = round3(AppliedCalibration(m_calibration.mag).unapply(gauss));
    s.hasVBatt = (m_sensors & sensor::kVBatt) != 0;
    s.vbatt = static_cast<std::int32_t>(std::lround(m_params.batteryMilliVolt / (3000.0 / 4095.0 * 2.0)));
    return s;
}

std::vector<std::uint8_t> ShimmerEmulator::advance(double trueTimeS) {
    std::vector<std::uint8_t> out;
    m_now = std::max(m_now, trueTimeS);
    if (!m_streaming) return out;
    const int tsBytes = m_params.firmware.timestampBytes();
    const PacketLayout layout = makeLayout(inquiry(), tsBytes, m_generation == Generation::Gen1 ? MagLayout::Dlhc : MagLayout::Ahtr);
    const std::uint64_t mask = tsBytes == 2 ? 0xFFFFu : 0xFFFFFFu;
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    while (trueTimeAtTicks(m_nextPacketTicks) <= m_now) {
        Generated g;
        g.ticks = m_nextPacketTicks;
        g.trueTimeS = trueTimeAtTicks(g.ticks);
        g.truth = m_motion(g.trueTimeS);
        g.raw = quantise(g.truth, static_cast<std::uint32_t>(g.ticks & mask));
        m_nextPacketTicks += m_divider;
        std::vector<std::uint8_t> packet = encodePacket(layout, g.raw);
        if (m_crcBytes > 0) {
            const std::uint16_t crc = crc16(packet);
            packet.push_back(static_cast<std::uint8_t>(crc & 0xFF));
            if (m_crcBytes == 2) packet.push_back(static_cast<std::uint8_t>(crc >> 8));
        }
        if (u01(m_rng) < m_faults.garbageProbability) {
            const int n = 1 + static_cast<int>(m_rng() % static_cast<std::uint64_t>(std::max(1, m_faults.garbageMaxBytes)));
            for (int i = 0; i < n; ++i) out.push_back(static_cast<std::uint8_t>(m_rng()));
        }
        if (u01(m_rng) < m_faults.dropProbability) {
            g.fate = Fate::Dropped;
        } else if (u01(m_rng) < m_faults.truncateProbability) {
            packet.resize(1 + m_rng() % (packet.size() - 1));
            g.fate = Fate::Truncated;
        } else if (u01(m_rng) < m_faults.corruptProbability) {
            packet[4 + m_rng() % (packet.size() - 4)] ^= static_cast<std::uint8_t>(1u << (m_rng() % 8));
            g.fate = Fate::Garbled;
        }
        if (g.fate != Fate::Dropped) out.insert(out.end(), packet.begin(), packet.end());
        ++m_fateCounts[static_cast<std::size_t>(g.fate)];
        m_history.push_back(std::move(g));
        if (m_params.historyLimit > 0 && m_history.size() > m_params.historyLimit) m_history.pop_front();
    }
    return out;
}

void ShimmerEmulator::connectionLost() {
    m_streaming = false;
    m_crcBytes = 0;
    m_ackPrefix = true;
    m_hostBuf.clear();
}

}  // namespace armrehab::devices::shimmer
