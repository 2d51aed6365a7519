// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/robot/robot_protocol.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace armrehab::devices::robot {
namespace {

class Writer {
public:
    void u8(std::uint8_t v) { m_b.push_back(v); }
    void u16(std::uint16_t v) { le(v, 2); }
    void u32(std::uint32_t v) { le(v, 4); }
    void u64(std::uint64_t v) { le(v, 8); }
    void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
    void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
    void text(const std::string& s, std::size_t maxBytes, const char* what) {
        if (s.size() > maxBytes) {
            throw std::invalid_argument(std::string("expected ") + what + " of at most " + std::to_string(maxBytes) +
                                        " bytes, got " + std::to_string(s.size()));
        }
        u8(static_cast<std::uint8_t>(s.size()));
        m_b.insert(m_b.end(), s.begin(), s.end());
    }
    std::vector<std::uint8_t>& bytes() { return m_b; }

private:
    void le(std::uint64_t v, int n) {
        for (int i = 0; i < n; ++i) m_b.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF));
    }
    std::vector<std::uint8_t> m_b;
};

class Reader {
public:
    explicit Reader(std::span<const std::uint8_t> b) : m_b(b) {}
    bool ok() const { return m_ok; }
    std::uint64_t le(std::size_t n) {
        if (m_pos + n > m_b.size()) {
            m_ok = false;
            return 0;
        }
        std::uint64_t v = 0;
        for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(m_b[m_pos + i]) << (8 * i);
        m_pos += n;
        return v;
    }
    std::uint8_t u8() { return static_cast<std::uint8_t>(le(1)); }
    std::uint16_t u16() { return static_cast<std::uint16_t>(le(2)); }
    std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
    std::uint64_t u64() { return le(8); }
    float f32() { return std::bit_cast<float>(u32()); }
    double f64() { return std::bit_cast<double>(u64()); }
    std::string text(std::size_t maxBytes) {
        const std::size_t n = u8();
        if (n > maxBytes || m_pos + n > m_b.size()) {
            m_ok = false;
            return {};
        }
        std::string s(reinterpret_cast<const char*>(m_b.data() + m_pos), n);
        m_pos += n;
        return s;
    }

private:
    std::span<const std::uint8_t> m_b;
    std::size_t m_pos = 0;
    bool m_ok = true;
};

constexpr std::size_t kMaxName = 64;
constexpr std::size_t kMaxText = 200;

}  // namespace

MessageType Message::type() const {
    switch (payload.index()) {
    case 0: return MessageType::Hello;
    case 1: return MessageType::Pose;
    case 2: return MessageType::Heartbeat;
    case 3: return MessageType::Event;
    case 4: return MessageType::EventAck;
    default: return MessageType::Bye;
    }
}

std::optional<EventKind> eventKindForSessionEvent(std::string_view kind) {
    struct Entry {
        std::string_view name;
        EventKind kind;
    };
    static constexpr Entry kTable[] = {
        {"trial_start", EventKind::ExerciseStart},     {"trial_end", EventKind::ExerciseEnd},
        {"target_shown", EventKind::TargetShown},      {"target_reached", EventKind::TargetReached},
        {"trial_pause", EventKind::Pause},             {"trial_resume", EventKind::Resume},
        {"target_picked", EventKind::TargetPicked},    {"target_delivered", EventKind::TargetDelivered},
        {"trial_abort", EventKind::ExerciseAbort},     {"calibration_start", EventKind::CalibrationStart},
        {"calibration_end", EventKind::CalibrationEnd},
    };
    for (const auto& e : kTable) {
        if (e.name == kind) return e.kind;
    }
    return std::nullopt;
}

const char* toString(ParseError e) {
    switch (e) {
    case ParseError::None: return "no error";
    case ParseError::TooShort: return "datagram shorter than header and trailer";
    case ParseError::BadMagic: return "expected magic ARRB";
    case ParseError::UnsupportedVersion: return "unsupported protocol version";
    case ParseError::BadLength: return "payload length does not match the datagram size";
    case ParseError::BadCrc: return "CRC-32 mismatch";
    case ParseError::UnknownType: return "unknown message type";
    case ParseError::BadPayload: return "payload too short or malformed for its type";
    }
    return "?";
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes) {
    std::uint32_t crc = 0xFFFFFFFFu;
    for (std::uint8_t b : bytes) {
        crc ^= b;
        for (int i = 0; i < 8; ++i) crc = (crc & 1u) ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
    }
    return crc ^ 0xFFFFFFFFu;
}

std::vector<std::uint8_t> serializeMessage(const Message& m) {
    Writer body;
    std::uint16_t flags = 0;
    std::visit(
        [&](const auto& p) {
            using T = std::decay_t<decltype(p)>;
            if constexpr (std::is_same_v<T, HelloPayload>) {
                body.u16(p.requestedRateHz);
                body.text(p.clientName, kMaxName, "a client name");
            } else if constexpr (std::is_same_v<T, PosePayload>) {
                body.u64(p.robotTimeUs);
                for (double v : p.p_r_ee) body.f64(v);
                for (double v : p.q_r_ee) body.f64(v);
                if (p.forceN) {
                    flags |= kFlagForce;
                    for (float v : *p.forceN) body.f32(v);
                }
                if (p.buttons) {
                    flags |= kFlagButtons;
                    body.u32(*p.buttons);
                }
            } else if constexpr (std::is_same_v<T, HeartbeatPayload>) {
                body.u64(p.timeUs);
                body.u8(p.state);
                body.u8(0);
                body.u8(0);
                body.u8(0);
                if (p.echo) {  // appended in a minor revision: version-1 readers ignore it
                    body.u64(p.echo->originTimeUs);
                    body.u64(p.echo->receiveTimeUs);
                }
            } else if constexpr (std::is_same_v<T, EventPayload>) {
                body.u64(p.sessionTimeUs);
                body.u16(static_cast<std::uint16_t>(p.kind));
                body.u16(static_cast<std::uint16_t>(p.target));
                body.text(p.text, kMaxText, "an event text");
            } else if constexpr (std::is_same_v<T, EventAckPayload>) {
                body.u32(p.eventSeq);
            }
        },
        m.payload);
    Writer out;
    for (std::uint8_t b : kMagic) out.u8(b);
    out.u8(kProtocolVersion);
    out.u8(static_cast<std::uint8_t>(m.type()));
    out.u16(flags);
    out.u32(m.seq);
    out.u16(static_cast<std::uint16_t>(body.bytes().size()));
    out.u16(0);
    auto& bytes = out.bytes();
    bytes.insert(bytes.end(), body.bytes().begin(), body.bytes().end());
    out.u32(crc32(bytes));
    return std::move(out.bytes());
}

std::optional<Message> parseMessage(std::span<const std::uint8_t> d, ParseError* error) {
    auto fail = [error](ParseError e) -> std::optional<Message> {
        if (error) *error = e;
        return std::nullopt;
    };
    if (error) *error = ParseError::None;
    if (d.size() < kHeaderBytes + kTrailerBytes) return fail(ParseError::TooShort);
    if (!std::equal(kMagic.begin(), kMagic.end(), d.begin())) return fail(ParseError::BadMagic);
    if (d[4] != kProtocolVersion) return fail(ParseError::UnsupportedVersion);
    Reader h(d.subspan(5, kHeaderBytes - 5));
    const std::uint8_t type = h.u8();
    const std::uint16_t flags = h.u16();
    const std::uint32_t seq = h.u32();
    const std::uint16_t length = h.u16();
    if (kHeaderBytes + length + kTrailerBytes != d.size()) return fail(ParseError::BadLength);
    const std::size_t crcAt = kHeaderBytes + length;
    const std::uint32_t stored = static_cast<std::uint32_t>(d[crcAt] | (d[crcAt + 1] << 8) | (d[crcAt + 2] << 16)) |
                                 (static_cast<std::uint32_t>(d[crcAt + 3]) << 24);
    if (crc32(d.first(crcAt)) != stored) return fail(ParseError::BadCrc);
    Reader r(d.subspan(kHeaderBytes, length));
    Message m;
    m.seq = seq;
    switch (static_cast<MessageType>(type)) {
    case MessageType::Hello: {
        HelloPayload p;
        p.requestedRateHz = r.u16();
        p.clientName = r.text(kMaxName);
        m.payload = p;
        break;
    }
    case MessageType::Pose: {
        PosePayload p;
        p.robotTimeUs = r.u64();
        for (double& v : p.p_r_ee) v = r.f64();
        for (double& v : p.q_r_ee) v = r.f64();
        if (flags & kFlagForce) {
            std::array<float, 3> f{};
            for (float& v : f) v = r.f32();
            p.forceN = f;
        }
        if (flags & kFlagButtons) p.buttons = r.u32();
        if (!r.ok()) return fail(ParseError::BadPayload);
        for (double v : p.p_r_ee) {
            if (!std::isfinite(v)) return fail(ParseError::BadPayload);
        }
        double n2 = 0;
        for (double v : p.q_r_ee) n2 += v * v;
        if (!std::isfinite(n2) || std::abs(std::sqrt(n2) - 1.0) > 1e-3) return fail(ParseError::BadPayload);
        m.payload = p;
        break;
    }
    case MessageType::Heartbeat: {
        HeartbeatPayload p;
        p.timeUs = r.u64();
        p.state = r.u8();
        if (length >= kHeartbeatEchoBytes) {
            r.u8();
            r.u8();
            r.u8();
            HeartbeatEcho e;
            e.originTimeUs = r.u64();
            e.receiveTimeUs = r.u64();
            p.echo = e;
        }
        m.payload = p;
        break;
    }
    case MessageType::Event: {
        EventPayload p;
        p.sessionTimeUs = r.u64();
        p.kind = static_cast<EventKind>(r.u16());
        p.target = static_cast<std::int16_t>(r.u16());
        p.text = r.text(kMaxText);
        m.payload = p;
        break;
    }
    case MessageType::EventAck: {
        EventAckPayload p;
        p.eventSeq = r.u32();
        m.payload = p;
        break;
    }
    case MessageType::Bye: m.payload = ByePayload{}; break;
    default: return fail(ParseError::UnknownType);
    }
    if (!r.ok()) return fail(ParseError::BadPayload);
    return m;
}

}  // namespace armrehab::devices::robot
