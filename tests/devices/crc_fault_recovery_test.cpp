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
};

/// `pingEveryS` > 0: the driver's clock pings (GET_RWC, ShimmerConfig::clockPingMs)
/// interleaved as on the link: the reply lands between the packets sampled before
/// and after the unit read the request, the decoder told to expect it.
Outcome runSeed(std::uint64_t seed, double seconds, bool print, double pingEveryS = 0.0) {
    shimmer::EmulatorParams params;
    params.seed = seed;
    ShimmerEmulator emu(params);
    shimmer::StreamDecoder decoder;
    decoder.setCrcBytes(2);
    std::vector<shimmer::StreamEvent> events;
    auto send = [&](std::vector<std::uint8_t> cmd) {
        const auto reply = emu.receive(cmd);
        decoder.setAckHint(cmd[0] == shimmer::op::kInquiry ? shimmer::StreamDecoder::AckHint::Reply
                                                          : shimmer::StreamDecoder::AckHint::BareAck);
        decoder.feed(reply, events);
    };
    send({shimmer::op::kSetSamplingRate, 0x40, 0x01});  // 102.4 Hz
    send({shimmer::op::kSetCrc, 2});
    send({shimmer::op::kInquiry});
    EXPECT_TRUE(decoder.hasLayout());
    send({shimmer::op::kStartStreaming});
    decoder.setAckHint(shimmer::StreamDecoder::AckHint::BareAck);
    events.clear();
    shimmer::FaultPlan faults;  // as the driver's CRC-16 fault test
    faults.garbageProbability = 0.02;
    faults.truncateProbability = 0.01;
    faults.corruptProbability = 0.01;
    faults.dropProbability = 0.005;
    emu.setFaults(faults);

    std::mt19937_64 rng(seed * 7919);
    double nextPingS = pingEveryS > 0 ? pingEveryS : 1e300;
    bool pingInFlight = false;
    std::size_t answered = 0;
    for (double t = 0.01; t <= seconds; t += 0.01) {
        auto bytes = emu.advance(t);
        if (t >= nextPingS && !pingInFlight) {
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
    for (std::uint32_t ts : got) o.invented += delivered.count(ts) ? 0 : 1;
    return o;
}

TEST(CrcFaultRecovery, DecoderAloneRecoversEveryIntactPacketInAnyChunking) {
    Outcome total;
    for (std::uint64_t seed = 1; seed <= 24; ++seed) {
        const Outcome o = runSeed(seed, 25.0, true);
        total.intact += o.intact;
        total.decoded += o.decoded;
        total.missed += o.missed;
        total.invented += o.invented;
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
        const Outcome o = runSeed(seed, 25.0, true, 0.02);
        total.intact += o.intact;
        total.decoded += o.decoded;
        total.missed += o.missed;
        total.invented += o.invented;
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

}  // namespace
}  // namespace armrehab::devices
