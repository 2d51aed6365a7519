// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// ArmRehab robot link protocol, version 1 (docs/robot-protocol.md): UDP
// datagrams, one message each, little-endian, CRC-32 trailer. Pure parser and
// serialiser (no I/O) so they can be fuzzed.

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace armrehab::devices::robot {

inline constexpr std::array<std::uint8_t, 4> kMagic{'A', 'R', 'R', 'B'};
inline constexpr std::uint8_t kProtocolVersion = 1;
inline constexpr std::size_t kHeaderBytes = 16;
inline constexpr std::size_t kTrailerBytes = 4;
inline constexpr std::size_t kMaxDatagramBytes = 1200;  ///< below any LAN MTU
inline constexpr std::uint16_t kDefaultPort = 47800;

enum class MessageType : std::uint8_t {
    Hello = 1,      ///< app → robot: subscribe to the pose stream
    Pose = 2,       ///< robot → app: one end-effector sample
    Heartbeat = 3,  ///< both ways, ≥ 1 Hz
    Event = 4,      ///< app → robot: exercise event
    EventAck = 5,   ///< robot → app: event received
    Bye = 6,        ///< either side: leaving
};

/// Pose flags (header `flags`).
inline constexpr std::uint16_t kFlagForce = 0x0001;
inline constexpr std::uint16_t kFlagButtons = 0x0002;

struct HelloPayload {
    std::string clientName;         ///< UTF-8, ≤ 64 bytes
    std::uint16_t requestedRateHz = 100;
};
struct PosePayload {
    std::uint64_t robotTimeUs = 0;                ///< robot clock, µs
    std::array<double, 3> p_r_ee{};               ///< m, robot frame r
    std::array<double, 4> q_r_ee{1, 0, 0, 0};     ///< Hamilton (w, x, y, z), ee → r
    std::optional<std::array<float, 3>> forceN;   ///< handle force in r, N
    std::optional<std::uint32_t> buttons;         ///< bit mask, bit 0 = handle button
};
/// Echo of the peer's last HEARTBEAT (NTP-style round trip, docs/robot-protocol.md):
/// appended to the HEARTBEAT payload (12 → 28 bytes) by a minor revision; a
/// version-1 reader ignores it, and a heartbeat without it parses as before.
struct HeartbeatEcho {
    std::uint64_t originTimeUs = 0;   ///< `timeUs` of the heartbeat answered (the peer's clock), µs
    std::uint64_t receiveTimeUs = 0;  ///< when it arrived, on this sender's clock, µs
};
struct HeartbeatPayload {
    std::uint64_t timeUs = 0;  ///< sender's clock when sent, µs
    std::uint8_t state = 0;    ///< 0 idle, 1 running, 2 fault
    std::optional<HeartbeatEcho> echo = std::nullopt;  ///< the robot answers each HEARTBEAT of the application with one
};
/// Payload bytes of a HEARTBEAT that carries an echo.
inline constexpr std::size_t kHeartbeatEchoBytes = 28;
/// Exercise event kinds (docs/robot-protocol.md). 7…11 were added with the
/// game's events (events.csv of session-format.md); a robot ignores kinds it
/// does not know, so older robots keep working.
enum class EventKind : std::uint16_t {
    ExerciseStart = 1, ExerciseEnd = 2, TargetShown = 3, TargetReached = 4, Pause = 5, Resume = 6,
    TargetPicked = 7, TargetDelivered = 8, ExerciseAbort = 9, CalibrationStart = 10, CalibrationEnd = 11,
};
/// The EVENT kind of an events.csv kind ("trial_start" → ExerciseStart, …);
/// std::nullopt for a kind outside the contract.
std::optional<EventKind> eventKindForSessionEvent(std::string_view kind);
struct EventPayload {
    std::uint64_t sessionTimeUs = 0;  ///< application's session clock, µs
    EventKind kind = EventKind::ExerciseStart;
    std::int16_t target = -1;         ///< target index or −1
    std::string text;                 ///< UTF-8, ≤ 200 bytes
};
struct EventAckPayload {
    std::uint32_t eventSeq = 0;  ///< seq of the acknowledged Event
};
struct ByePayload {};

using Payload = std::variant<HelloPayload, PosePayload, HeartbeatPayload, EventPayload, EventAckPayload, ByePayload>;

struct Message {
    std::uint32_t seq = 0;  ///< per sender, +1 per message sent
    Payload payload;
    [[nodiscard]] MessageType type() const;
};

enum class ParseError : std::uint8_t {
    None, TooShort, BadMagic, UnsupportedVersion, BadLength, BadCrc, UnknownType, BadPayload,
};
const char* toString(ParseError e);

/// Parses one datagram. Never throws; on failure returns nullopt and sets `error`.
/// Payloads longer than this version's fields are accepted (later minor additions
/// are appended and ignored); shorter ones are BadPayload.
std::optional<Message> parseMessage(std::span<const std::uint8_t> datagram, ParseError* error = nullptr);
/// Serialises a message. @throws std::invalid_argument when a text field is too long.
std::vector<std::uint8_t> serializeMessage(const Message& message);
/// CRC-32 (IEEE 802.3, reflected, init and final XOR 0xFFFFFFFF).
std::uint32_t crc32(std::span<const std::uint8_t> bytes);

}  // namespace armrehab::devices::robot
