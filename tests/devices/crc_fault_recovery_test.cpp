// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 11, "the rare single missed intact packet next to a fault in the CRC-16
// fault test": the emulator's fault-injected byte stream fed straight into the
// driver's StreamDecoder (no pty, no driver, no timing), in random chunk sizes,
// over many seeds. Every packet the emulator delivered intact must come out, each
// once, and nothing else; where one does not, the bytes around it are printed
// (the packet trace that locates the cause).
#include "devices/shimmer/shimmer_emulator.h"
#include "devices/shimmer/shimmer_protocol.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <set>
#include <sstream>

namespace armrehab::devices {
namespace {

using shimmer::ShimmerEmulator;

struct Outcome {
    std::uint64_t intact = 0, decoded = 0, missed = 0, invented = 0;

    Outcome& operator+=(const Outcome& o) {
        intact += o.intact;
        decoded += o.decoded;
        missed += o.missed;
        invented += o.invented;
        return *this;
    }
};

/// The CRC-16 fault test's faults (the default), or with `crcBytes` 0 the
/// no-CRC garbage test's (ShimmerDriver.GarbageWithoutCrcLosesNoGoodSample).
shimmer::FaultPlan faultsFor(int crcBytes) {
    shimmer::FaultPlan faults;
    if (crcBytes > 0) {
        faults.garbageProbability = 0.02;
        faults.truncateProbability = 0.01;
        faults.corruptProbability = 0.01;
        faults.dropProbability = 0.005;
    } else {
        faults.garbageProbability = 0.03;
        faults.dropProbability = 0.01;
    }
    return faults;
}

/// `pingEveryS` > 0: the driver's clock pings (GET_RWC, ShimmerConfig::clockPingMs)
/// interleaved as on the link: the reply lands between the packets sampled before
/// and after the unit read the request, the decoder told to expect it.
/// `crcBytes` 0: no CRC; `startS`: the unit's timer when it starts streaming.
Outcome runSeed(std::uint64_t seed, double seconds, bool print, double pingEveryS = 0.0, int crcBytes = 2,
                double startS = 0.0) {
    shimmer::EmulatorParams params;
    params.seed = seed;
    ShimmerEmulator emu(params);
    emu.advance(startS);  // the unit's timer when streaming starts (its timestamps' origin)
    shimmer::StreamDecoder decoder;
    decoder.setCrcBytes(crcBytes);
    std::vector<shimmer::StreamEvent> events;
    auto send = [&](std::vector<std::uint8_t> cmd) {
        const auto reply = emu.receive(cmd);
        decoder.setAckHint(cmd[0] == shimmer::op::kInquiry ? shimmer::StreamDecoder::AckHint::Reply
                                                          : shimmer::StreamDecoder::AckHint::BareAck);
        decoder.feed(reply, events);
    };
    send({shimmer::op::kSetSamplingRate, 0x40, 0x01});  // 102.4 Hz
    if (crcBytes > 0) send({shimmer::op::kSetCrc, static_cast<std::uint8_t>(crcBytes)});
    send({shimmer::op::kInquiry});
    EXPECT_TRUE(decoder.hasLayout());
    send({shimmer::op::kStartStreaming});
    decoder.setAckHint(shimmer::StreamDecoder::AckHint::BareAck);
    events.clear();
    emu.setFaults(faultsFor(crcBytes));

    std::mt19937_64 rng(seed * 7919);
    double nextPingS = pingEveryS > 0 ? pingEveryS : 1e300;
    bool pingInFlight = false;
    std::size_t answered = 0;
    double pingSentS = 0.0;
    for (double t = startS + 0.01; t <= startS + seconds; t += 0.01) {
        auto bytes = emu.advance(t);
        if (pingInFlight && t - pingSentS > 0.2) {
            // As the driver when a ping goes unanswered (its reply lost in garbage
            // without CRC): the command times out, an FF is a bare ACK again.
            pingInFlight = false;
            decoder.setAckHint(shimmer::StreamDecoder::AckHint::BareAck);
            decoder.setExpectedReply(0);
            nextPingS = t + pingEveryS;
        }
        if (t >= nextPingS && !pingInFlight) {
            pingSentS = t;
            const std::vector<std::uint8_t> cmd{shimmer::op::kGetRwc};
            const auto reply = emu.receive(cmd);
            bytes.insert(bytes.end(), reply.begin(), reply.end());
            decoder.setAckHint(shimmer::StreamDecoder::AckHint::Reply);
            decoder.setExpectedReply(shimmer::op::kRwcRsp);
            pingInFlight = true;
        }
        std::size_t pos = 0;
        while (pos < bytes.size()) {
            const std::size_t n = std::min<std::size_t>(bytes.size() - pos, 1 + rng() % 64);
            const std::size_t before = events.size();
            decoder.feed(std::span<const std::uint8_t>(bytes.data() + pos, n), events);
            pos += n;
            for (std::size_t i = before; i < events.size() && pingInFlight; ++i) {
                if (events[i].kind == shimmer::StreamEvent::Kind::Response && events[i].opcode == shimmer::op::kRwcRsp) {
                    pingInFlight = false;  // as the driver: nothing in flight, an FF is a bare ACK again
                    decoder.setAckHint(shimmer::StreamDecoder::AckHint::BareAck);
                    decoder.setExpectedReply(0);
                    nextPingS = t + pingEveryS;
                    ++answered;
                }
            }
        }
    }
    if (pingEveryS > 0) {
        EXPECT_GT(answered, static_cast<std::size_t>(seconds / pingEveryS / 4)) << "seed " << seed;
    }
    const double lastT = emu.history().back().trueTimeS;
    std::set<std::uint32_t> got;
    Outcome o;
    for (const auto& ev : events) {
        if (ev.kind != shimmer::StreamEvent::Kind::Packet) continue;
        got.insert(ev.sample.timestamp);
        ++o.decoded;
    }
    std::set<std::uint32_t> delivered;
    for (const auto& g : emu.history()) {
        if (g.fate != ShimmerEmulator::Fate::Delivered) continue;
        delivered.insert(static_cast<std::uint32_t>(g.ticks & 0xFFFFFF));
        if (g.trueTimeS > lastT - 0.05) continue;  // the last ones may wait for more bytes
        ++o.intact;
        if (!got.count(static_cast<std::uint32_t>(g.ticks & 0xFFFFFF))) {
            ++o.missed;
            if (print) {
                std::cerr << "seed " << seed << ": intact packet ts 0x" << std::hex << (g.ticks & 0xFFFFFF) << std::dec << " at "
                          << g.trueTimeS << " s not decoded; fates around it:";
                for (const auto& h : emu.history()) {
                    if (std::abs(h.trueTimeS - g.trueTimeS) < 0.035) std::cerr << " " << static_cast<int>(h.fate);
                }
                std::cerr << "\n";
            }
        }
    }
    for (std::uint32_t ts : got) {
        if (delivered.count(ts)) continue;
        ++o.invented;
        if (print) std::cerr << "seed " << seed << ": decoded ts 0x" << std::hex << ts << std::dec << " the emulator never sent\n";
    }
    return o;
}

TEST(CrcFaultRecovery, DecoderAloneRecoversEveryIntactPacketInAnyChunking) {
    Outcome total;
    for (std::uint64_t seed = 1; seed <= 24; ++seed) {
        total += runSeed(seed, 25.0, true);
    }
    std::cout << "intact " << total.intact << ", decoded " << total.decoded << ", missed " << total.missed << ", invented "
              << total.invented << "\n";
    EXPECT_GT(total.intact, 50000u);
    EXPECT_EQ(total.missed, 0u);
    EXPECT_EQ(total.invented, 0u);
}

// The same stream with the driver's clock pings in it (a GET_RWC reply every
// 20 ms of answered time, ShimmerConfig::clockPingMs): every intact packet next
// to a reply still comes out.
TEST(CrcFaultRecovery, DecoderRecoversEveryIntactPacketWithClockPingRepliesInTheStream) {
    Outcome total;
    for (std::uint64_t seed = 1; seed <= 24; ++seed) {
        total += runSeed(seed, 25.0, true, 0.02);
    }
    std::cout << "with pings: intact " << total.intact << ", decoded " << total.decoded << ", missed " << total.missed
              << ", invented " << total.invented << "\n";
    EXPECT_GT(total.intact, 50000u);
    EXPECT_EQ(total.missed, 0u);
    EXPECT_EQ(total.invented, 0u);
}

// The cause, found with the driver test's packet trace (1 run in ~70 under load:
// "its bytes reached the host intact … fates 0 0 2 0"): a packet truncated by
// exactly its last byte, when that byte (the CRC's high byte) is 0x00, is
// completed by the next packet's header 0x00, so its CRC holds and the decoder
// took the next packet's header with it, losing that packet. Built here by hand
// from a clean stream: every such pair, the first packet cut by one byte.
TEST(CrcFaultRecovery, APacketCutByItsLastByteWhenThatByteIsZeroLosesNeitherPacket) {
    shimmer::EmulatorParams params;
    params.seed = 7;
    ShimmerEmulator emu(params);
    shimmer::StreamDecoder configured;  // as the driver: CRC from SET_CRC's own ACK on
    std::vector<shimmer::StreamEvent> ignored;
    const std::array<std::array<std::uint8_t, 3>, 4> commands{{{shimmer::op::kSetSamplingRate, 0x40, 0x01},
                                                              {shimmer::op::kSetCrc, 2, 0},
                                                              {shimmer::op::kInquiry, 0, 0},
                                                              {shimmer::op::kStartStreaming, 0, 0}}};
    const std::array<std::size_t, 4> lengths{3, 2, 1, 1};
    for (std::size_t i = 0; i < commands.size(); ++i) {
        configured.setAckHint(i == 2 ? shimmer::StreamDecoder::AckHint::Reply : shimmer::StreamDecoder::AckHint::BareAck);
        if (i == 1) configured.setCrcBytes(2);
        configured.feed(emu.receive(std::span<const std::uint8_t>(commands[i].data(), lengths[i])), ignored);
    }
    ASSERT_TRUE(configured.hasLayout());
    ASSERT_EQ(configured.crcBytes(), 2);
    configured.setAckHint(shimmer::StreamDecoder::AckHint::BareAck);
    const std::size_t total = configured.layout().packetBytes + 2;
    const std::vector<std::uint8_t> clean = emu.advance(60.0);  // no faults: packets back to back
    ASSERT_EQ(clean.size() % total, 0u);
    const std::size_t n = clean.size() / total;
    int pairs = 0;
    for (std::size_t a = 0; a + 1 < n; ++a) {
        if (clean[(a + 1) * total - 1] != shimmer::op::kDataPacket) continue;  // CRC high byte 0x00
        ++pairs;
        std::vector<std::uint8_t> cut(clean.begin(), clean.begin() + static_cast<std::ptrdiff_t>((a + 1) * total - 1));
        cut.insert(cut.end(), clean.begin() + static_cast<std::ptrdiff_t>((a + 1) * total), clean.end());
        for (std::size_t chunk : {std::size_t{1}, std::size_t{7}, total - 1, total, cut.size()}) {
            shimmer::StreamDecoder d = configured;
            std::vector<shimmer::StreamEvent> events;
            for (std::size_t pos = 0; pos < cut.size(); pos += chunk) {
                d.feed(std::span<const std::uint8_t>(cut.data() + pos, std::min(chunk, cut.size() - pos)), events);
            }
            std::size_t packets = 0;
            for (const auto& ev : events) packets += ev.kind == shimmer::StreamEvent::Kind::Packet ? 1 : 0;
            EXPECT_EQ(packets, n) << "packet " << a << " cut by its last byte, chunks of " << chunk;
            EXPECT_EQ(d.stats().lostPackets, configured.stats().lostPackets) << a;
            EXPECT_EQ(d.stats().skippedBytes, configured.stats().skippedBytes) << "packet " << a << ", chunks of " << chunk;
        }
    }
    std::cout << pairs << " packets of " << n << " end in 0x00\n";
    EXPECT_GT(pairs, 5);  // ≈ 1 in 256
}


// Without CRC (ShimmerDriver.GarbageWithoutCrcLosesNoGoodSample, 1 failure in 70
// loaded runs: "a sample with a timestamp the emulator never produced"): the same
// stream with garbage and drops and no CRC, the driver's clock pings in it, from
// many timer origins (the unit's timestamps depend on when it started), in random
// chunkings. Nothing is invented, and an intact packet is missed only rarely (one
// squeezed between garbage with nothing to confirm it). Red before the fix:
// seed 1583 decoded 0x1f0156, bytes of the sensor data inside packet 0x1ef897
// (which was lost), its clock-ping reply right after it.
TEST(NoCrcFaultRecovery, DecoderAloneInventsNoSampleFromAnyTimerOriginInAnyChunking) {
    Outcome total;
    std::mt19937_64 origins(2026);
    for (std::uint64_t seed = 1; seed <= 1600; ++seed) {
        const double startS = std::uniform_real_distribution<double>(0.0, 160.0)(origins);
        total += runSeed(seed, 20.0, true, 0.02, 0, startS);
    }
    std::cout << "intact " << total.intact << ", decoded " << total.decoded << ", missed " << total.missed << ", invented "
              << total.invented << "\n";
    EXPECT_GT(total.intact, 100000u);
    EXPECT_EQ(total.invented, 0u);
    EXPECT_LE(total.missed, total.intact / 1000);
}

}  // namespace
}  // namespace armrehab::devices
