// SPDX-License-Identifier: GPL-3.0-or-later
// "Which unit is this": ShimmerDriver::blinkLed (TOGGLE_LED 0x06) against two
// byte-level emulators on pseudo-terminals. The emulators count the toggles they
// executed, so the test sees that the blink reached the unit it was sent to and
// not the other one — idle (streamOnConnect = false) and while streaming.
#include "devices/shimmer/shimmer_driver.h"
#include "devices/shimmer/shimmer_emulator_pty.h"
#include "wait_for.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <sstream>

namespace armrehab::devices {
namespace {

using shimmer::ShimmerEmulator;

struct Unit {
    ShimmerEmulator emulator;
    shimmer::ShimmerEmulatorPty pty;
    ShimmerDriver driver;
    int toggledSignals = 0;
    std::vector<std::pair<bool, QString>> finished;
    std::size_t samples = 0;
    QString capturePath;             ///< every byte of the link (the packet trace)
    std::vector<std::uint64_t> ackReadAt;  ///< driver.bytesRead() when each toggle was acknowledged

    Unit(const QTemporaryDir& dir, const QString& name, shimmer::EmulatorParams params, ShimmerConfig config)
        : emulator(params), pty(emulator, 20.0), driver(config), capturePath(dir.filePath(name + QStringLiteral(".cap"))) {
        pty.open(dir.filePath(name));
        driver.startCapture(capturePath);
        QObject::connect(&driver, &ShimmerDriver::ledToggled, [this](int, int) {
            ++toggledSignals;
            ackReadAt.push_back(driver.bytesRead());
        });
        QObject::connect(&driver, &ShimmerDriver::ledBlinkFinished,
                         [this](bool ok, const QString& why) { finished.emplace_back(ok, why); });
        driver.setSampleSink([this](const ShimmerSample&) { ++samples; });
        driver.connectSerial(pty.devicePath());
    }
};

/// The packet trace of issue 11's flake (an acknowledged toggle the emulator
/// never made): the device → host bytes around the read that completed each
/// acknowledged toggle, in hex, with "|" between the driver's reads, the host's
/// writes in brackets where they were written, and "<" before every byte where
/// a packet the emulator generated starts (re-encoded from its history).
std::string linkTrace(Unit& u) {
    u.driver.stopCapture();
    struct Byte {
        std::uint8_t value;
        bool chunkStart;
        std::string hostBefore;
    };
    std::vector<Byte> in;
    std::string pendingHost;
    bool chunkStart = true;
    for (const auto& rec : shimmer::readCaptureFile(u.capturePath.toStdString())) {
        if (rec.direction == shimmer::CaptureRecord::Direction::HostToDevice) {
            std::ostringstream h;
            h << " [host";
            for (auto b : rec.bytes) h << ' ' << std::hex << static_cast<int>(b);
            h << ']';
            pendingHost += h.str();
            continue;
        }
        for (auto b : rec.bytes) {
            in.push_back({b, chunkStart, pendingHost});
            pendingHost.clear();
            chunkStart = false;
        }
        chunkStart = true;
    }
    std::vector<bool> packetStart(in.size(), false);
    const shimmer::PacketLayout layout = shimmer::makeLayout(u.emulator.inquiry(), 3, shimmer::MagLayout::Dlhc);
    std::vector<std::uint8_t> raw(in.size());
    std::transform(in.begin(), in.end(), raw.begin(), [](const Byte& b) { return b.value; });
    for (const auto& g : u.emulator.history()) {
        const auto packet = shimmer::encodePacket(layout, g.raw);
        const auto at = std::search(raw.begin(), raw.end(), packet.begin(), packet.end());
        if (at != raw.end()) packetStart[static_cast<std::size_t>(at - raw.begin())] = true;
    }
    std::ostringstream out;
    out << "packet trace (" << in.size() << " bytes read, packets of " << layout.packetBytes << " bytes):\n";
    for (std::uint64_t readAt : u.ackReadAt) {
        const std::size_t end = std::min<std::size_t>(in.size(), readAt);
        const std::size_t from = end > 160 ? end - 160 : 0;
        out << "  toggle acknowledged by the read ending at byte " << readAt << ":";
        for (std::size_t i = from; i < std::min(in.size(), end + 60); ++i) {
            out << in[i].hostBefore;
            if (in[i].chunkStart) out << " |";
            if (i == end) out << " ^";
            out << ' ' << (packetStart[i] ? "<" : "") << std::hex << static_cast<int>(in[i].value) << std::dec;
        }
        out << '\n';
    }
    return out.str();
}

ShimmerConfig idleConfig() {
    ShimmerConfig c;
    c.streamOnConnect = false;
    return c;
}

TEST(ShimmerLed, BlinkWhileIdleReachesOnlyTheAddressedUnit) {
    QTemporaryDir dir;
    Unit a(dir, QStringLiteral("a"), {}, idleConfig());
    Unit b(dir, QStringLiteral("b"), {}, idleConfig());
    ASSERT_TRUE(test::waitFor([&] {
        return a.driver.state() == ShimmerDriver::State::Connected && b.driver.state() == ShimmerDriver::State::Connected;
    }, 10000)) << a.driver.lastError().toStdString() << " / " << b.driver.lastError().toStdString();
    EXPECT_FALSE(a.emulator.streaming());  // idle: configured, nothing streamed

    ASSERT_TRUE(a.driver.blinkLed(5, 20));
    EXPECT_FALSE(a.driver.blinkLed(2, 20)) << "a second blink while one runs must be refused";
    ASSERT_TRUE(test::waitFor([&] { return !a.finished.empty(); }, 10000));
    EXPECT_TRUE(a.finished.front().first) << a.finished.front().second.toStdString();
    EXPECT_EQ(a.emulator.ledToggles(), 5);
    EXPECT_TRUE(a.emulator.ledOn());  // odd count: off → on
    EXPECT_EQ(a.driver.ledTogglesAcknowledged(), 5);
    EXPECT_EQ(a.toggledSignals, 5);
    EXPECT_EQ(b.emulator.ledToggles(), 0);  // the other unit did not blink
    // Spaced by the interval: one toggle per acknowledged command, never two at once
    // (the emulator's clock runs 20× wall time, ≥ 20 ms wall apart ⇒ ≥ 0.4 s apart).
    const auto& t = a.emulator.ledToggleTimesS();
    for (std::size_t i = 1; i < t.size(); ++i) EXPECT_GE(t[i] - t[i - 1], 0.39) << i;
    // Still usable: the idle unit streams when asked, the other one never blinked.
    ASSERT_TRUE(a.driver.startStreaming());
    ASSERT_TRUE(test::waitFor([&] { return a.samples > 50; }, 10000)) << a.driver.lastError().toStdString();
    EXPECT_EQ(b.emulator.ledToggles(), 0);
    EXPECT_FALSE(b.emulator.streaming());
}

TEST(ShimmerLed, BlinkWhileStreamingKeepsEveryPacket) {
    QTemporaryDir dir;
    ShimmerConfig config;
    config.crcBytes = 2;  // ACK as FF + CRC between packets
    Unit a(dir, QStringLiteral("a"), {}, config);
    Unit b(dir, QStringLiteral("b"), {}, config);
    ASSERT_TRUE(test::waitFor([&] {
        return a.driver.state() == ShimmerDriver::State::Streaming && b.driver.state() == ShimmerDriver::State::Streaming;
    }, 10000));
    ASSERT_TRUE(b.driver.blinkLed(6, 20));
    ASSERT_TRUE(test::waitFor([&] { return !b.finished.empty(); }, 10000));
    EXPECT_TRUE(b.finished.front().first) << b.finished.front().second.toStdString();
    EXPECT_EQ(b.emulator.ledToggles(), 6);
    EXPECT_FALSE(b.emulator.ledOn());  // even count: as before
    EXPECT_EQ(a.emulator.ledToggles(), 0);
    const std::size_t before = b.samples;
    ASSERT_TRUE(test::waitFor([&] { return b.samples > before + 200; }, 10000));
    a.driver.disconnectDevice();
    b.driver.disconnectDevice();
    // The ACKs interleaved with the packets cost nothing: every packet generated
    // before the last one received arrived, none was skipped or failed its CRC.
    EXPECT_EQ(b.driver.state(), ShimmerDriver::State::Disconnected);
    EXPECT_EQ(b.driver.stats().lostPackets, 0u);
    EXPECT_EQ(b.driver.stats().skippedBytes, 0u);
    EXPECT_EQ(b.driver.stats().crcErrors, 0u);
}

TEST(ShimmerLed, RefusalWhileStreamingEndsTheBlinkNotTheLink) {
    QTemporaryDir dir;
    shimmer::EmulatorParams strict;
    strict.nackLedWhileStreaming = true;
    Unit a(dir, QStringLiteral("a"), strict, {});
    ASSERT_TRUE(test::waitFor([&] { return a.driver.state() == ShimmerDriver::State::Streaming; }, 10000));
    ASSERT_TRUE(a.driver.blinkLed(4, 20));
    ASSERT_TRUE(test::waitFor([&] { return !a.finished.empty(); }, 10000));
    EXPECT_FALSE(a.finished.front().first);
    EXPECT_TRUE(a.finished.front().second.contains(QStringLiteral("refused TOGGLE_LED (NACK)"))) << a.finished.front().second.toStdString();
    EXPECT_EQ(a.emulator.ledToggles(), 0);
    EXPECT_EQ(a.driver.ledTogglesAcknowledged(), 0) << linkTrace(a);
    EXPECT_EQ(a.driver.state(), ShimmerDriver::State::Streaming);  // the link survives
    const std::size_t before = a.samples;
    ASSERT_TRUE(test::waitFor([&] { return a.samples > before + 100; }, 10000));
    EXPECT_TRUE(a.driver.blinkLed(2, 20));  // a later blink may be tried again
}

TEST(ShimmerLed, NoLinkNoBlink) {
    ShimmerDriver driver;
    EXPECT_FALSE(driver.blinkLed());
    EXPECT_EQ(driver.ledTogglesAcknowledged(), 0);
}

}  // namespace
}  // namespace armrehab::devices
