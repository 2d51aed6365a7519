// SPDX-License-Identifier: GPL-3.0-or-later
// Shimmer3 packet layer against the test vectors of shimmer3-protocol.md §1.4, §8, §9.
#include "devices/shimmer/shimmer_protocol.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>

namespace armrehab::devices::shimmer {
namespace {

using Bytes = std::vector<std::uint8_t>;

// §8: gen-1 Shimmer3, LN accel + VBatt + gyro + mag, 51.2 Hz, default config.
const Bytes kInquiryReply{0xFF, 0x02, 0x80, 0x02, 0x50, 0x9B, 0x39, 0x08, 0x0A, 0x01,
                          0x00, 0x01, 0x02, 0x03, 0x0A, 0x0B, 0x0C, 0x07, 0x09, 0x08};
const Bytes kPacket{0x00, 0xF0, 0xFF, 0xFF, 0xFF, 0x07, 0xFF, 0x07, 0xD1, 0x04, 0x1E, 0x0B,
                    0x01, 0x06, 0xFE, 0xFA, 0x00, 0x00, 0x00, 0x6E, 0x00, 0x62, 0xFF, 0x24};

constexpr double kPi = 3.14159265358979323846;

TEST(ShimmerCrc, FirmwareSelfTestVectors) {
    auto seq = [](int n) {
        Bytes b;
        for (int i = 1; i <= n; ++i) b.push_back(static_cast<std::uint8_t>(i));
        return b;
    };
    EXPECT_EQ(crc16(seq(8)), 0x48AA);
    EXPECT_EQ(crc16(seq(9)), 0x2A5D);
    EXPECT_EQ(crc16(seq(10)), 0x8B17);
    EXPECT_EQ(crc16(seq(11)), 0x794E);
    EXPECT_EQ(crc16(Bytes{0xFF}) & 0xFF, 0xF4);  // §9: a bare ACK in CRC mode is FF F4
    EXPECT_EQ(crc16(Bytes{0xFF, 0x8A, 0x94, 0x24, 0x0B, 0x80}) & 0xFF, 0x61);
    EXPECT_EQ(crc16(Bytes{0x00, 0xEF, 0xBE, 0x1B, 0xE7, 0x09, 0x3C, 0x08, 0x3F, 0x09}) & 0xFF, 0x7A);
}

TEST(ShimmerCrc, PacketVector) {
    const std::uint16_t crc = crc16(kPacket);
    EXPECT_EQ(crc & 0xFF, 0xD2);
    EXPECT_EQ(crc >> 8, 0xCB);
}

TEST(ShimmerInquiry, ParsesVector) {
    const auto info = parseInquiry(std::span(kInquiryReply).subspan(2));
    EXPECT_EQ(info.divider, 640);
    EXPECT_DOUBLE_EQ(info.samplingRateHz(), 51.2);
    EXPECT_EQ(info.config, (std::array<std::uint8_t, 4>{0x50, 0x9B, 0x39, 0x08}));
    EXPECT_EQ(info.gyroRangeCode(), 1);  // ±500 °/s
    EXPECT_EQ(info.magRangeCode(), 1);   // ±1.3 Ga
    EXPECT_EQ(info.wrAccelRangeCode(), 0);
    EXPECT_EQ(info.channels, (Bytes{0x00, 0x01, 0x02, 0x03, 0x0A, 0x0B, 0x0C, 0x07, 0x09, 0x08}));
    EXPECT_EQ(info.inferredMagLayout(), MagLayout::Dlhc);
    EXPECT_EQ(serializeInquiry(info), Bytes(kInquiryReply.begin() + 2, kInquiryReply.end()));
    // The firmware's order rule gives the same list for the same sensors (§3.3).
    EXPECT_EQ(channelListForSensors(0x0020E0, MagLayout::Dlhc), info.channels);
    const auto layout = makeLayout(info, 3, MagLayout::Dlhc);
    EXPECT_EQ(layout.packetBytes, 24u);
}

TEST(ShimmerInquiry, RejectsBadPayloadsWithReason) {
    Bytes shortList(kInquiryReply.begin() + 2, kInquiryReply.end() - 1);
    try {
        parseInquiry(shortList);
        FAIL() << "no throw";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("expected an inquiry payload of 18 bytes"), std::string::npos) << e.what();
    }
    Bytes unknown(kInquiryReply.begin() + 2, kInquiryReply.end());
    unknown.back() = 0x77;
    EXPECT_THROW(parseInquiry(unknown), std::invalid_argument);
}

TEST(ShimmerPacket, DecodesVectorExactly) {
    const auto info = parseInquiry(std::span(kInquiryReply).subspan(2));
    const auto layout = makeLayout(info, 3, MagLayout::Dlhc);
    RawSample raw;
    ASSERT_TRUE(decodePacket(layout, kPacket, raw));
    EXPECT_EQ(raw.timestamp, 0xFFFFF0u);
    EXPECT_EQ(raw.lnAccel, (std::array<std::int32_t, 3>{2047, 2047, 1233}));
    EXPECT_EQ(raw.vbatt, 2846);
    EXPECT_EQ(raw.gyro, (std::array<std::int32_t, 3>{262, -262, 0}));
    EXPECT_EQ(raw.mag, (std::array<std::int32_t, 3>{110, -220, 98}));
    EXPECT_EQ(encodePacket(layout, raw), kPacket);

    const auto cal = defaultDeviceCalibration(Generation::Gen1, info.config);
    CalibratedSample c;
    SampleCalibrator(cal).apply(raw, c);
    // §8: LN (0, 0, 9.8072) m/s², exactly (2047-1233)/83.
    EXPECT_DOUBLE_EQ(c.accMPerS2[0], 0.0);
    EXPECT_DOUBLE_EQ(c.accMPerS2[1], 0.0);
    EXPECT_DOUBLE_EQ(c.accMPerS2[2], 814.0 / 83.0);
    EXPECT_NEAR(c.accMPerS2[2], 9.8072, 5e-5);
    // gyro (4, −4, 0) °/s: 262 / 65.5 = 4 exactly, then the alignment swaps and negates x,y.
    EXPECT_NEAR(c.gyrRadPerS[0], 4.0 * kPi / 180.0, 1e-15);
    EXPECT_NEAR(c.gyrRadPerS[1], -4.0 * kPi / 180.0, 1e-15);
    EXPECT_NEAR(c.gyrRadPerS[2], 0.0, 1e-15);
    // mag (−0.1, −0.2, −0.1) Ga = (−10, −20, −10) µT.
    EXPECT_NEAR(c.magUT[0], -10.0, 1e-12);
    EXPECT_NEAR(c.magUT[1], -20.0, 1e-12);
    EXPECT_NEAR(c.magUT[2], -10.0, 1e-12);
    EXPECT_NEAR(c.vbattMilliVolt, 4169.96, 0.005);
}

TEST(ShimmerCalibration, DefaultBlocksMatchVectors) {
    const Bytes gyroBlock{0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x19, 0x96, 0x19, 0x96, 0x19,
                          0x96, 0x00, 0x9C, 0x00, 0x9C, 0x00, 0x00, 0x00, 0x00, 0x9C};
    const Bytes lnBlock{0x07, 0xFF, 0x07, 0xFF, 0x07, 0xFF, 0x00, 0x53, 0x00, 0x53, 0x00,
                        0x53, 0x00, 0x9C, 0x00, 0x9C, 0x00, 0x00, 0x00, 0x00, 0x9C};
    const auto g = serializeCalibrationBlock(defaultGyroCalibration(1), CalSensor::Gyro);
    EXPECT_EQ(Bytes(g.begin(), g.end()), gyroBlock);
    const auto l = serializeCalibrationBlock(defaultLnAccelCalibration(Generation::Gen1), CalSensor::LnAccel);
    EXPECT_EQ(Bytes(l.begin(), l.end()), lnBlock);
    const auto parsed = parseCalibrationBlock(gyroBlock, CalSensor::Gyro);
    ASSERT_TRUE(parsed.has_value());
    EXPECT_DOUBLE_EQ(parsed->sensitivity[0], 65.5);
    EXPECT_DOUBLE_EQ(parsed->alignment[1], -1.0);
    EXPECT_FALSE(parseCalibrationBlock(Bytes(21, 0x00), CalSensor::Mag).has_value());
    EXPECT_FALSE(parseCalibrationBlock(Bytes(21, 0xFF), CalSensor::Mag).has_value());
    EXPECT_THROW(parseCalibrationBlock(Bytes(20, 0x01), CalSensor::Mag), std::invalid_argument);
}

TEST(ShimmerCalibration, AllCalibrationFallsBackToDefaultsForUnsetBlocks) {
    // §4.3: PY's gen-2/3 vector: LN 08CD×3 005C×3, gyro defaults, mag unset, WR 0687×3.
    Bytes payload;
    auto add = [&payload](std::initializer_list<int> v) {
        for (int b : v) payload.push_back(static_cast<std::uint8_t>(b));
    };
    add({0x08, 0xCD, 0x08, 0xCD, 0x08, 0xCD, 0x00, 0x5C, 0x00, 0x5C, 0x00, 0x5C, 0x00, 0x9C, 0x00, 0x9C, 0, 0, 0, 0, 0x9C});
    add({0, 0, 0, 0, 0, 0, 0x19, 0x96, 0x19, 0x96, 0x19, 0x96, 0x00, 0x9C, 0x00, 0x9C, 0, 0, 0, 0, 0x9C});
    payload.insert(payload.end(), 21, 0x00);
    add({0, 0, 0, 0, 0, 0, 0x06, 0x87, 0x06, 0x87, 0x06, 0x87, 0x00, 0x9C, 0x00, 0x64, 0, 0, 0, 0, 0x9C});
    const std::array<std::uint8_t, 4> config{0x50, 0x9B, 0x39, 0x08};
    const auto cal = parseAllCalibration(payload, Generation::Gen2Plus, config);
    EXPECT_DOUBLE_EQ(cal.lnAccel.offset[0], 2253);
    EXPECT_DOUBLE_EQ(cal.lnAccel.sensitivity[2], 92);
    EXPECT_DOUBLE_EQ(cal.mag.sensitivity[0], 667);  // default for the unset block
    EXPECT_DOUBLE_EQ(cal.wrAccel.sensitivity[1], 1671);
    EXPECT_DOUBLE_EQ(cal.wrAccel.alignment[3], 1.0);
    EXPECT_EQ(serializeAllCalibration(cal).size(), 84u);
}

TEST(ShimmerCalibration, ApplyInvertsUnapply) {
    CalibrationBlock b;
    b.offset = {12, -30, 7};
    b.sensitivity = {101.5, 99.0, 97.25};
    b.alignment = {0.99, 0.05, 0.0, -0.05, 0.99, 0.02, 0.0, -0.02, 1.0};
    const AppliedCalibration cal(b);
    const std::array<double, 3> v{1.5, -9.8, 0.25};
    const auto u = cal.unapply(v);
    const auto back = cal.apply({static_cast<std::int32_t>(std::lround(u[0])), static_cast<std::int32_t>(std::lround(u[1])),
                                 static_cast<std::int32_t>(std::lround(u[2]))});
    for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(back[i], v[i], 0.02);
    CalibrationBlock singular = b;
    singular.alignment = {1, 0, 0, 1, 0, 0, 0, 0, 1};
    EXPECT_THROW(AppliedCalibration{singular}, std::invalid_argument);
}

TEST(ShimmerTimestamp, UnwrapsVector) {
    TimestampUnwrapper u(3);
    const std::uint64_t a = u.push(0xFFFE00);
    const std::uint64_t b = u.push(0xFFFF80);
    const std::uint64_t c = u.push(0x000100);
    const std::uint64_t d = u.push(0x000280);
    EXPECT_EQ(b - a, 384u);
    EXPECT_EQ(c - b, 384u);
    EXPECT_EQ(d - c, 384u);
    TimestampUnwrapper u2(2);
    const std::uint64_t e = u2.push(0xFF00);
    EXPECT_EQ(u2.push(0x0040) - e, 0x140u);
}

TEST(ShimmerFirmware, VersionFeatures) {
    const auto v = parseFirmwareVersion(Bytes{0x03, 0x00, 0x00, 0x00, 0x0B, 0x00});
    EXPECT_EQ(v.firmwareId, 3);
    EXPECT_EQ(v.minor, 11);
    EXPECT_EQ(v.timestampBytes(), 3);
    EXPECT_FALSE(v.supportsCrc());
    EXPECT_EQ(parseFirmwareVersion(Bytes{0x03, 0x00, 0x00, 0x00, 0x05, 0x03}).timestampBytes(), 2);
    EXPECT_EQ(parseFirmwareVersion(Bytes{0x01, 0x00, 0x00, 0x00, 0x07, 0x02}).timestampBytes(), 2);
    EXPECT_TRUE(parseFirmwareVersion(Bytes{0x03, 0x00, 0x00, 0x00, 0x10, 0x0B}).supportsAckPrefixSwitch());
    EXPECT_EQ(generationFromBoard(31, 5, 0), Generation::Gen1);
    EXPECT_EQ(generationFromBoard(31, 7, 0), Generation::Gen2Plus);
    EXPECT_EQ(dividerForRate(102.4), 320);
    EXPECT_THROW(dividerForRate(0.0), std::invalid_argument);
}

// ---- stream decoder -------------------------------------------------------

struct StreamFixture {
    InquiryInfo info;
    PacketLayout layout;
    explicit StreamFixture(int tsBytes = 3) {
        info = parseInquiry(std::span(kInquiryReply).subspan(2));
        layout = makeLayout(info, tsBytes, MagLayout::Dlhc);
    }
    Bytes packet(std::uint32_t ts, std::int32_t seed) const {
        RawSample s;
        s.timestamp = ts;
        s.lnAccel = {2000 + seed % 50, 2047, 1233};
        s.vbatt = 2846;
        s.gyro = {seed, -seed, 0};
        s.mag = {110, -220, seed % 100};
        return encodePacket(layout, s);
    }
};

std::vector<StreamEvent> feedAll(StreamDecoder& d, const Bytes& bytes, std::size_t chunk) {
    std::vector<StreamEvent> ev;
    for (std::size_t i = 0; i < bytes.size(); i += chunk) {
        d.feed(std::span(bytes).subspan(i, std::min(chunk, bytes.size() - i)), ev);
    }
    d.finish(ev);
    return ev;
}

TEST(ShimmerStream, RepliesThenPacketsInAnyChunking) {
    StreamFixture f;
    Bytes stream{0xFF, 0x25, 0x03};                                 // hw version
    stream.insert(stream.end(), kInquiryReply.begin(), kInquiryReply.end());
    stream.push_back(0xFF);                                          // ACK of start streaming
    for (int i = 0; i < 50; ++i) {
        const auto p = f.packet(static_cast<std::uint32_t>(0xFFF000 + i * 640) & 0xFFFFFF, i);
        stream.insert(stream.end(), p.begin(), p.end());
    }
    for (std::size_t chunk : {std::size_t{1}, std::size_t{7}, std::size_t{4096}}) {
        StreamDecoder d;
        const auto ev = feedAll(d, stream, chunk);  // the inquiry reply sets the layout itself
        EXPECT_EQ(d.layout().magLayout, MagLayout::Dlhc);
        std::size_t packets = 0;
        std::uint64_t firstTicks = 0;
        for (const auto& e : ev) {
            if (e.kind != StreamEvent::Kind::Packet) continue;
            if (packets == 0) firstTicks = e.ticks;
            EXPECT_EQ(e.ticks - firstTicks, packets * 640) << "chunk " << chunk;  // unwrapped across 0xFFFFFF
            EXPECT_EQ(e.sample.gyro[0], static_cast<std::int32_t>(packets));
            ++packets;
        }
        EXPECT_EQ(packets, 50u) << "chunk " << chunk;
        EXPECT_EQ(d.stats().skippedBytes, 0u);
        EXPECT_EQ(d.stats().lostPackets, 0u);
        ASSERT_GE(ev.size(), 3u);
        EXPECT_EQ(ev[0].kind, StreamEvent::Kind::Response);
        EXPECT_EQ(ev[0].opcode, op::kHwVersionRsp);
        EXPECT_EQ(ev[2].kind, StreamEvent::Kind::Ack);
    }
}

TEST(ShimmerStream, ResynchronisesAfterGarbageAndTruncation) {
    StreamFixture f;
    std::mt19937 rng(42);
    Bytes stream;
    std::vector<int> intact;
    int lost = 0;
    bool lastTruncated = false;
    for (int i = 0; i < 400; ++i) {
        auto p = f.packet(static_cast<std::uint32_t>(1000 + i * 640), i);
        int r = static_cast<int>(rng() % 20);
        // Without CRC a truncated packet followed directly by garbage cannot be told
        // from a complete one (docs/devices.md); that case is CRC mode's job.
        if (r == 0 && lastTruncated) r = 3;
        lastTruncated = r == 1;
        if (r == 0) {  // garbage burst between packets
            for (int g = 0; g < 1 + static_cast<int>(rng() % 40); ++g) stream.push_back(static_cast<std::uint8_t>(rng()));
        }
        if (r == 1) {  // truncated packet
            p.resize(1 + rng() % (p.size() - 1));
            ++lost;
        } else if (r == 2) {  // packet lost on the link
            ++lost;
            continue;
        } else {
            intact.push_back(i);
        }
        stream.insert(stream.end(), p.begin(), p.end());
    }
    StreamDecoder d;
    d.setLayout(f.layout, 640);
    const auto ev = feedAll(d, stream, 13);
    std::vector<int> got;
    for (const auto& e : ev) {
        if (e.kind == StreamEvent::Kind::Packet) got.push_back(e.sample.gyro[0]);
    }
    // Every intact packet, in order, nothing invented; a packet directly after a
    // garbage burst that starts with a plausible byte may be dropped (at most a few).
    std::size_t j = 0;
    for (int g : got) {
        while (j < intact.size() && intact[j] != g) ++j;
        ASSERT_LT(j, intact.size()) << "decoded a packet that was not sent intact: " << g;
    }
    EXPECT_GE(got.size() + 3, intact.size());
    EXPECT_GT(lost, 10);
    EXPECT_GT(d.stats().skippedBytes, 0u);
    // Lost = the timestamp span between the first and last decoded packet minus what arrived.
    EXPECT_EQ(d.stats().lostPackets, static_cast<std::uint64_t>(got.back() - got.front() + 1) - got.size());
}

TEST(ShimmerStream, CrcModeRejectsCorruptPackets) {
    StreamFixture f;
    Bytes stream;
    for (int i = 0; i < 100; ++i) {
        auto p = f.packet(static_cast<std::uint32_t>(i * 640), i);
        const std::uint16_t crc = crc16(p);
        p.push_back(static_cast<std::uint8_t>(crc & 0xFF));
        if (i % 10 == 5) p[8] ^= 0x10;  // corrupted on the way
        stream.insert(stream.end(), p.begin(), p.end());
    }
    StreamDecoder d;
    d.setLayout(f.layout, 640);
    d.setCrcBytes(1);
    const auto ev = feedAll(d, stream, 64);
    std::size_t packets = 0;
    for (const auto& e : ev) {
        if (e.kind == StreamEvent::Kind::Packet) {
            EXPECT_NE(e.sample.gyro[0] % 10, 5);
            ++packets;
        }
    }
    EXPECT_EQ(packets, 90u);
    EXPECT_GE(d.stats().crcErrors, 10u);
    EXPECT_EQ(d.stats().lostPackets, 10u);
}

TEST(ShimmerStream, TwoByteTimestampsUnwrap) {
    StreamFixture f(2);
    Bytes stream;
    for (int i = 0; i < 300; ++i) {  // 300 × 640 ticks ≈ 3 wraps of 65536
        const auto p = f.packet(static_cast<std::uint32_t>(i * 640) & 0xFFFF, i);
        stream.insert(stream.end(), p.begin(), p.end());
    }
    StreamDecoder d;
    d.setLayout(f.layout, 640);
    const auto ev = feedAll(d, stream, 100);
    std::uint64_t n = 0;
    for (const auto& e : ev) {
        if (e.kind == StreamEvent::Kind::Packet) {
            EXPECT_EQ(e.ticks, n++ * 640);
        }
    }
    EXPECT_EQ(n, 300u);
}

TEST(ShimmerStream, InstreamStatusAndBattery) {
    StreamFixture f;
    Bytes stream = f.packet(0, 1);
    for (std::uint8_t b : {0xFF, 0x8A, 0x94, 0x24, 0x0B, 0x80}) stream.push_back(b);
    const auto p2 = f.packet(640, 2);
    stream.insert(stream.end(), p2.begin(), p2.end());
    for (std::uint8_t b : {0x8A, 0x71, 0x21}) stream.push_back(b);
    StreamDecoder d;
    d.setLayout(f.layout, 640);
    const auto ev = feedAll(d, stream, 5);
    ASSERT_EQ(ev.size(), 4u);
    EXPECT_EQ(ev[1].kind, StreamEvent::Kind::Instream);
    EXPECT_EQ(ev[1].opcode, op::kInstreamBattery);
    EXPECT_EQ(ev[1].payload, (Bytes{0x24, 0x0B, 0x80}));
    EXPECT_EQ(ev[3].opcode, op::kInstreamStatus);
    EXPECT_EQ(d.stats().skippedBytes, 0u);
}

// ---- repro for #11: ShimmerLed.RefusalWhileStreamingEndsTheBlinkNotTheLink counted
// an acknowledged toggle the emulator never made (≈ 5 % of runs under load). The
// packet trace of the failing runs showed the driver's bytes (CRC off): the ACK of
// START_STREAMING, then the first packet, then the NACK (0xFE) that refused the
// TOGGLE_LED sent meanwhile. With no timestamp history yet, the first packet is
// only accepted when what follows it is a boundary; 0xFE was not one, so the packet
// was skipped byte by byte and the 0xFF of its timestamp (0xFFFB62) was taken as
// the bare ACK the driver was waiting for.

Bytes hexBytes(const char* text) {
    Bytes out;
    for (const char* p = text; *p != '\0';) {
        char* end = nullptr;
        const unsigned long v = std::strtoul(p, &end, 16);
        if (end == p) break;
        out.push_back(static_cast<std::uint8_t>(v));
        p = end;
    }
    return out;
}

/// "Response Ack Packet Nack …": the events' kinds, readable in a failure message.
std::string kindsOf(const std::vector<StreamEvent>& events) {
    std::string out;
    for (const auto& e : events) {
        if (!out.empty()) out += ' ';
        switch (e.kind) {
        case StreamEvent::Kind::Ack: out += "Ack"; break;
        case StreamEvent::Kind::Nack: out += "Nack"; break;
        case StreamEvent::Kind::Response: out += "Response"; break;
        case StreamEvent::Kind::Instream: out += "Instream"; break;
        case StreamEvent::Kind::Packet: out += "Packet"; break;
        }
    }
    return out;
}

struct TraceReplay {
    std::vector<StreamEvent> events;
    StreamStats stats;
};

/// The failing run's bytes as the driver fed them, read by read: the inquiry reply
/// (a reply is expected), the START_STREAMING ACK, then — a bare ACK expected for
/// TOGGLE_LED — the first packet, the NACK, two more packets; the reads after the
/// ACK cut into `chunk`-byte pieces (0: as in the trace).
TraceReplay replayRefusalTrace(std::size_t chunk) {
    const Bytes inquiry = hexBytes("ff 2 40 1 50 9b 39 8 a 1 0 1 2 3 a b c 7 9 8");
    const Bytes read1 = hexBytes("0 62 fb ff 7a 6 29 8 7 5 88 a f9 2e f9 1d f1 b3 ff af 1 b5 ff ec fe");
    const Bytes read2 = hexBytes("0 a2 fc ff 78 6 29 8 8 5 88 a f9 2e f9 66 f1 dd ff ad 1 b5 ff e9 "
                                 "0 e2 fd ff 76 6 29 8 9 5 88 a f9 2f f9 af f2 6 ff ab 1 b4 ff e6");
    StreamDecoder d;
    d.setGeneration(Generation::Gen1);
    TraceReplay r;
    d.setAckHint(StreamDecoder::AckHint::Reply);
    d.setExpectedReply(op::kInquiryRsp);
    d.feed(inquiry, r.events);
    d.setAckHint(StreamDecoder::AckHint::BareAck);
    d.setExpectedReply(0);
    d.feed(Bytes{op::kAck}, r.events);  // START_STREAMING acknowledged
    for (const Bytes* read : {&read1, &read2}) {
        const std::size_t n = chunk == 0 ? read->size() : chunk;
        for (std::size_t i = 0; i < read->size(); i += n) {
            d.feed(std::span(*read).subspan(i, std::min(n, read->size() - i)), r.events);
        }
    }
    r.stats = d.stats();
    return r;
}

TEST(NackAfterPacket, TheFirstPacketFollowedByANackIsKeptAndNoneOfItsBytesIsAnAck) {
    for (std::size_t chunk : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{25}}) {
        const TraceReplay r = replayRefusalTrace(chunk);
        std::vector<std::uint32_t> stamps;
        for (const auto& e : r.events) {
            if (e.kind == StreamEvent::Kind::Packet) stamps.push_back(e.sample.timestamp);
        }
        // The inquiry, START's ACK, then exactly what the unit sent: packet, NACK, packet, packet.
        EXPECT_EQ(kindsOf(r.events), "Response Ack Packet Nack Packet Packet") << "chunk " << chunk;
        // Timestamps as encoded (LE), one divider (320) apart: none lost, none invented.
        EXPECT_EQ(stamps, (std::vector<std::uint32_t>{0xFFFB62, 0xFFFCA2, 0xFFFDE2})) << "chunk " << chunk;
        EXPECT_EQ(r.stats.skippedBytes, 0u) << "chunk " << chunk;
        EXPECT_EQ(r.stats.lostPackets, 0u) << "chunk " << chunk;
    }
}

TEST(NackAfterPacket, AnAckOrNackByteInsideSkippedBytesIsNeitherButARealAckAfterThemIs) {
    StreamFixture f;
    Bytes stream;
    auto packet = [&](int i) {
        const auto p = f.packet(static_cast<std::uint32_t>(0x1000 + i * 640), i);
        stream.insert(stream.end(), p.begin(), p.end());
    };
    packet(0);
    packet(1);
    // Noise on the link with an FF inside (a corrupt packet's bytes, say), then the
    // NACK of a refused command: the FF is followed by no boundary (00, FF, FE, 8A).
    for (std::uint8_t b : {0x12, 0xFF, 0x34, 0xFE}) stream.push_back(b);
    packet(2);
    // Noise with an FE inside (no NACK either), then a real ACK right before the
    // next packet: it is an ACK.
    for (std::uint8_t b : {0x56, 0xFE, 0x78, 0xFF}) stream.push_back(b);
    packet(3);
    packet(4);
    for (std::size_t chunk : {std::size_t{1}, std::size_t{5}, stream.size()}) {
        StreamDecoder dc;
        dc.setLayout(f.layout, 640);
        dc.setAckHint(StreamDecoder::AckHint::BareAck);
        std::vector<StreamEvent> ev;
        for (std::size_t i = 0; i < stream.size(); i += chunk) {
            dc.feed(std::span(stream).subspan(i, std::min(chunk, stream.size() - i)), ev);
        }
        EXPECT_EQ(kindsOf(ev), "Packet Packet Nack Packet Ack Packet Packet") << "chunk " << chunk;
        EXPECT_EQ(dc.stats().skippedBytes, 6u) << "chunk " << chunk;  // 12 FF 34, 56 FE 78
    }
}

}  // namespace
}  // namespace armrehab::devices::shimmer
