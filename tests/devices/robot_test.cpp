// SPDX-License-Identifier: GPL-3.0-or-later
// Robot link protocol: serialisation, rejection of damaged datagrams, and the
// RobotLink client against RobotSimulator on loopback.
#include "devices/robot/robot_link.h"
#include "devices/robot/robot_simulator.h"
#include "wait_for.h"

#include <gtest/gtest.h>

#include <cmath>

namespace armrehab::devices {
namespace {

using namespace robot;

Message poseMessage() {
    PosePayload p;
    p.robotTimeUs = 123456789;
    p.p_r_ee = {0.1, 0.45, -0.02};
    p.q_r_ee = {std::cos(0.3), 0.0, 0.0, std::sin(0.3)};
    p.forceN = std::array<float, 3>{1.5f, -2.0f, 0.25f};
    p.buttons = 0x5u;
    return Message{42, p};
}

TEST(RobotProtocol, RoundTripsEveryType) {
    const std::vector<Message> messages{
        poseMessage(),
        Message{1, HelloPayload{"armrehab ü", 200}},
        Message{2, HeartbeatPayload{987654321, 1}},
        Message{3, EventPayload{5000000, EventKind::TargetShown, 3, "target 3"}},
        Message{4, EventAckPayload{3}},
        Message{5, ByePayload{}},
    };
    for (const Message& m : messages) {
        const auto bytes = serializeMessage(m);
        ParseError err = ParseError::BadMagic;
        const auto back = parseMessage(bytes, &err);
        ASSERT_TRUE(back.has_value()) << toString(err);
        EXPECT_EQ(err, ParseError::None);
        EXPECT_EQ(back->seq, m.seq);
        EXPECT_EQ(back->type(), m.type());
        EXPECT_EQ(serializeMessage(*back), bytes);
    }
    const auto pose = std::get<PosePayload>(parseMessage(serializeMessage(poseMessage()))->payload);
    EXPECT_EQ(pose.robotTimeUs, 123456789u);
    EXPECT_EQ(pose.p_r_ee[1], 0.45);
    EXPECT_EQ(pose.q_r_ee[3], std::sin(0.3));
    ASSERT_TRUE(pose.forceN.has_value());
    EXPECT_EQ((*pose.forceN)[1], -2.0f);
    EXPECT_EQ(pose.buttons, 0x5u);
}

TEST(RobotProtocol, HeaderLayoutIsAsDocumented) {
    const auto b = serializeMessage(poseMessage());
    ASSERT_EQ(b.size(), 16u + 8 + 24 + 32 + 12 + 4 + 4);
    EXPECT_EQ(std::string(b.begin(), b.begin() + 4), "ARRB");
    EXPECT_EQ(b[4], 1);   // version
    EXPECT_EQ(b[5], 2);   // POSE
    EXPECT_EQ(b[6], 3);   // flags: force | buttons
    EXPECT_EQ(b[8], 42);  // seq LE
    EXPECT_EQ(b[12] | (b[13] << 8), 80);  // payload length
    // CRC-32 check value of the standard: "123456789" → CBF43926.
    const std::string check = "123456789";
    EXPECT_EQ(crc32(std::span(reinterpret_cast<const std::uint8_t*>(check.data()), check.size())), 0xCBF43926u);
}

TEST(RobotProtocol, RejectsDamagedDatagrams) {
    const auto good = serializeMessage(poseMessage());
    for (std::size_t i = 0; i < good.size(); ++i) {
        for (int bit = 0; bit < 8; ++bit) {
            auto bad = good;
            bad[i] ^= static_cast<std::uint8_t>(1 << bit);
            EXPECT_FALSE(parseMessage(bad).has_value()) << "flip of byte " << i << " bit " << bit << " accepted";
        }
    }
    ParseError err = ParseError::None;
    EXPECT_FALSE(parseMessage(std::span(good).first(good.size() - 1), &err));
    EXPECT_EQ(err, ParseError::BadLength);
    EXPECT_FALSE(parseMessage(std::span(good).first(10), &err));
    EXPECT_EQ(err, ParseError::TooShort);
    auto v2 = good;
    v2[4] = 2;
    EXPECT_FALSE(parseMessage(v2, &err));
    EXPECT_EQ(err, ParseError::UnsupportedVersion);
    // A pose with a non-unit quaternion is refused even with a valid CRC.
    Message m = poseMessage();
    std::get<PosePayload>(m.payload).q_r_ee = {2, 0, 0, 0};
    EXPECT_FALSE(parseMessage(serializeMessage(m), &err));
    EXPECT_EQ(err, ParseError::BadPayload);
    EXPECT_THROW(serializeMessage(Message{1, HelloPayload{std::string(65, 'x'), 1}}), std::invalid_argument);
}

TEST(RobotProtocol, HeartbeatEchoIsAppendedAndOptional) {
    // With the echo: 28 payload bytes, the two times after the version-1 fields.
    const auto b = serializeMessage(Message{9, HeartbeatPayload{1000, 1, HeartbeatEcho{0x0102030405060708ull, 77}}});
    ASSERT_EQ(b.size(), 16u + 28u + 4u);
    EXPECT_EQ(b[12] | (b[13] << 8), 28);
    EXPECT_EQ(b[16 + 12], 0x08);  // origin time, little-endian, right after the 12 bytes of version 1
    EXPECT_EQ(b[16 + 19], 0x01);
    EXPECT_EQ(b[16 + 20], 77);
    const auto m = parseMessage(b);
    ASSERT_TRUE(m.has_value());
    const auto& hb = std::get<HeartbeatPayload>(m->payload);
    EXPECT_EQ(hb.timeUs, 1000u);
    ASSERT_TRUE(hb.echo.has_value());
    EXPECT_EQ(hb.echo->originTimeUs, 0x0102030405060708ull);
    EXPECT_EQ(hb.echo->receiveTimeUs, 77u);
    // Without it: the version-1 datagram of 12 payload bytes, parsed with no echo.
    const auto old = serializeMessage(Message{10, HeartbeatPayload{55, 1}});
    EXPECT_EQ(old[12] | (old[13] << 8), 12);
    const auto mo = parseMessage(old);
    ASSERT_TRUE(mo.has_value());
    EXPECT_FALSE(std::get<HeartbeatPayload>(mo->payload).echo.has_value());
}

TEST(RobotLink, HeartbeatEchoesMeasureTheLinkLatency) {
    // 10 ms each way (± 1 ms): poses mapped onto the session clock at their sampling
    // instant, not 9–11 ms late. Real time here, but the bound is physics: the least of
    // ≥ 10 echoes is within the jitter of the least latency, and loopback adds ≥ 0.
    RobotSimParams sp;
    sp.latency = devices::LinkLatency::symmetric(0.010, 0.001, 5);
    RobotSimulator sim(sp);
    sim.listen();
    RobotLinkParams lp;
    lp.robotPort = sim.port();
    lp.heartbeatMs = 50;
    RobotLink link(lp);
    link.start();
    ASSERT_TRUE(test::waitFor([&] { return link.stats().roundTrips >= 10 && link.stats().poses > 200; }, 10000));
    EXPECT_GE(link.clockAligner().leastRoundTripS(), 0.018);  // two least latencies: ≥ 2 × 9 ms
    EXPECT_GE(link.clockAligner().oneWayLatencyS(), 0.009);
    link.stop();
}

TEST(RobotProtocol, LongerPayloadFromANewerMinorRevisionIsAccepted) {
    auto b = serializeMessage(Message{7, HeartbeatPayload{55, 1}});
    b.resize(b.size() - 4);
    b.insert(b.end(), {0xAA, 0xBB});  // two appended bytes of a later revision
    const std::uint16_t len = static_cast<std::uint16_t>(b.size() - 16);
    b[12] = static_cast<std::uint8_t>(len & 0xFF);
    b[13] = static_cast<std::uint8_t>(len >> 8);
    const std::uint32_t crc = crc32(b);
    for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
    const auto m = parseMessage(b);
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(std::get<HeartbeatPayload>(m->payload).timeUs, 55u);
}

TEST(RobotLink, StreamsPathOnLoopbackCountsLossAndDeliversEvents) {
    RobotSimParams sp;
    sp.rateHz = 200;
    sp.dropProbability = 0.05;
    RobotSimulator sim(sp);
    sim.listen();
    RobotLinkParams lp;
    lp.robotPort = sim.port();
    RobotLink link(lp);
    std::vector<RobotPoseSample> poses;
    link.setSampleSink([&](const RobotPoseSample& s) { poses.push_back(s); });
    std::vector<quint32> acked;
    QObject::connect(&link, &RobotLink::eventAcknowledged, [&](quint32 seq) { acked.push_back(seq); });
    link.start();
    ASSERT_TRUE(test::waitFor([&] { return poses.size() >= 300; }, 10000));
    EXPECT_TRUE(link.isConnected());
    const std::uint32_t e1 = link.sendEvent(EventKind::ExerciseStart, -1, QStringLiteral("roulette"));
    const std::uint32_t e2 = link.sendEvent(EventKind::TargetShown, 3);
    ASSERT_TRUE(test::waitFor([&] { return acked.size() == 2; }, 5000));
    EXPECT_EQ(acked, (std::vector<quint32>{e1, e2}));
    ASSERT_EQ(sim.events().size(), 2u);
    EXPECT_EQ(sim.events()[0].text, "roulette");
    EXPECT_EQ(sim.events()[1].target, 3);

    // Values are the path at the sample's time; the loss count equals the sequence gaps.
    std::uint64_t gaps = 0;
    for (std::size_t i = 0; i < poses.size(); ++i) {
        const double t = sim.robotTimeOfSeq(poses[i].seq);
        ASSERT_GE(t, 0.0);
        EXPECT_NEAR(poses[i].robotTimeS, t, 1e-6);
        const RobotPose truth = roulettePath(t);
        for (std::size_t a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(poses[i].p_r_ee[a], truth.p_r_ee[a]);
        for (std::size_t a = 0; a < 4; ++a) EXPECT_DOUBLE_EQ(poses[i].q_r_ee[a], truth.q_r_ee[a]);
        if (i > 0) gaps += poses[i].seq - poses[i - 1].seq - 1;
    }
    EXPECT_GT(gaps, 0u);
    EXPECT_EQ(link.stats().lost, gaps);
    EXPECT_EQ(link.stats().malformed, 0u);

    // The robot goes away: the link notices within its timeout and re-subscribes when it
    // is back. The simulator keeps its port meanwhile (pause/resume): a port released
    // and bound again could be taken in between by another test under ctest -j2.
    bool lost = false;
    QObject::connect(&link, &RobotLink::linkLost, [&] { lost = true; });
    sim.pause(/*sayBye=*/false);  // silent, not a BYE: the link's own timeout must notice
    ASSERT_TRUE(test::waitFor([&] { return lost; }, 5000));
    EXPECT_FALSE(link.isConnected());
    EXPECT_EQ(link.stats().linkLosses, 1u);
    sim.resume();
    const std::size_t before = poses.size();
    ASSERT_TRUE(test::waitFor([&] { return link.isConnected() && poses.size() > before + 50; }, 5000));
    link.stop();
}

}  // namespace
}  // namespace armrehab::devices
