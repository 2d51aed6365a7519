// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-cli shimmer-decode as a process, on captures made by the emulator.
#include "cli_runner.h"
#include "devices/shimmer/shimmer_capture.h"
#include "devices/shimmer/shimmer_emulator.h"

#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

namespace armrehab::test {
namespace {

using namespace devices::shimmer;
constexpr double kPi = 3.14159265358979323846;

/// Talks to the emulator like the driver does and records both directions.
void makeCapture(ShimmerEmulator& emu, const std::string& path, std::uint32_t sensors, int crcBytes, double seconds,
                 bool framed) {
    std::vector<std::uint8_t> raw;
    std::unique_ptr<CaptureWriter> w;
    if (framed) w = std::make_unique<CaptureWriter>(path);
    std::uint64_t t = 0;
    auto exchange = [&](std::vector<std::uint8_t> cmd) {
        if (w) w->write(CaptureRecord::Direction::HostToDevice, t++, cmd);
        const auto reply = emu.receive(cmd);
        if (w) w->write(CaptureRecord::Direction::DeviceToHost, t++, reply);
        raw.insert(raw.end(), reply.begin(), reply.end());
    };
    exchange({0x3F});
    exchange({0x2E});
    exchange({0x66, 0x03, 0x00});
    if (crcBytes > 0) exchange({0x8B, static_cast<std::uint8_t>(crcBytes)});
    exchange({0x05, 0x40, 0x01});
    exchange({0x08, static_cast<std::uint8_t>(sensors & 0xFF), static_cast<std::uint8_t>((sensors >> 8) & 0xFF), 0x00});
    exchange({0x2C});
    exchange({0x01});
    exchange({0x07});
    for (int i = 1; i <= static_cast<int>(seconds * 100); ++i) {
        const auto bytes = emu.advance(i * 0.01);
        if (w) w->write(CaptureRecord::Direction::DeviceToHost, t++, bytes);
        raw.insert(raw.end(), bytes.begin(), bytes.end());
    }
    if (!framed) {
        QFile f(QString::fromStdString(path));
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(reinterpret_cast<const char*>(raw.data()), static_cast<qint64>(raw.size()));
    }
}

QStringList readLines(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    return QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

TEST(CliShimmerDecode, FramedCaptureDecodesToEmulatorTruth) {
    QTemporaryDir dir;
    ShimmerEmulator emu;
    FaultPlan faults;
    faults.garbageProbability = 0.02;
    faults.dropProbability = 0.01;
    emu.setFaults(faults);
    const QString cap = dir.filePath(QStringLiteral("cap.bin"));
    makeCapture(emu, cap.toStdString(), sensor::kLnAccel | sensor::kGyro | sensor::kMag | sensor::kVBatt, 2, 10.0, true);
    const QString out = dir.filePath(QStringLiteral("out.csv"));
    const CliResult r = runCli({QStringLiteral("shimmer-decode"), cap, QStringLiteral("--out"), out});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("skipped bytes"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("lost packets"))) << r.err.toStdString();
    const QStringList lines = readLines(out);
    ASSERT_GT(lines.size(), 900);
    EXPECT_EQ(lines.first(), QStringLiteral("t,ax,ay,az,gx,gy,gz,mx,my,mz"));
    // Match rows to the emulator's packets by time since the first packet.
    std::vector<const ShimmerEmulator::Generated*> delivered;
    for (const auto& g : emu.history()) {
        if (g.fate == ShimmerEmulator::Fate::Delivered) delivered.push_back(&g);
    }
    ASSERT_FALSE(delivered.empty());
    const ShimmerEmulator::Generated& first = *delivered[0];  // t = 0 is the first decoded packet
    const std::uint64_t firstTicks = first.ticks;
    std::map<long, const ShimmerEmulator::Generated*> byTime;
    for (const auto* g : delivered) byTime[static_cast<long>(g->ticks - firstTicks)] = g;
    const double accTol = 0.5 / 80.0 * 1.001, gyrTol = 0.5 / 65.0 * kPi / 180.0 * 1.001, magTol = 0.5 / 970.0 * 100.0 * 1.001;
    int matched = 0;
    for (qsizetype i = 1; i < lines.size(); ++i) {
        const QStringList f = lines[i].split(QLatin1Char(','));
        ASSERT_EQ(f.size(), 10) << lines[i].toStdString();
        const long ticks = std::lround(f[0].toDouble() * 32768.0);
        const auto it = byTime.find(ticks);
        ASSERT_NE(it, byTime.end()) << "row at t=" << f[0].toStdString() << " has no emulator packet";
        const MotionSample& m = it->second->truth;
        for (int a = 0; a < 3; ++a) {
            EXPECT_NEAR(f[1 + a].toDouble(), m.accMPerS2[static_cast<std::size_t>(a)], accTol);
            EXPECT_NEAR(f[4 + a].toDouble(), m.gyrRadPerS[static_cast<std::size_t>(a)], gyrTol);
            EXPECT_NEAR(f[7 + a].toDouble(), m.magUT[static_cast<std::size_t>(a)], magTol);
        }
        ++matched;
    }
    EXPECT_GE(matched, static_cast<int>(delivered.size()) - 2);
}

TEST(CliShimmerDecode, RawAccelerometerOnlyCaptureLeavesGyroAndMagEmpty) {
    QTemporaryDir dir;
    ShimmerEmulator emu;
    const QString cap = dir.filePath(QStringLiteral("raw.bin"));
    makeCapture(emu, cap.toStdString(), sensor::kLnAccel | sensor::kVBatt, 0, 3.0, false);
    const QString out = dir.filePath(QStringLiteral("out.csv"));
    const CliResult r = runCli({QStringLiteral("shimmer-decode"), cap, QStringLiteral("--out"), out});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QStringList lines = readLines(out);
    ASSERT_GT(lines.size(), 250);
    const QStringList f = lines[5].split(QLatin1Char(','));
    ASSERT_EQ(f.size(), 10);
    EXPECT_FALSE(f[1].isEmpty());
    for (int i = 4; i < 10; ++i) EXPECT_TRUE(f[i].isEmpty()) << lines[5].toStdString();
    // At rest-ish the specific force magnitude is near 9.81 (the synthetic motion adds < 1 m/s²).
    const double norm = std::hypot(f[1].toDouble(), f[2].toDouble(), f[3].toDouble());
    EXPECT_NEAR(norm, 9.81, 1.5);
    EXPECT_TRUE(r.err.contains(QStringLiteral("lost packets 0"))) << r.err.toStdString();
}

// Raw captures (`cat /dev/rfcomm0`) in every CRC mode and timestamp width
// decode without options to the emulator's truth (|a| ≈ 9.81 at rest-ish, the
// sample count of the capture's duration, nothing skipped, t from 0).
class RawCapture : public ::testing::TestWithParam<std::pair<int, int>> {};
TEST_P(RawCapture, DecodesWithoutOptions) {
    const auto [crc, tsBytes] = GetParam();
    QTemporaryDir dir;
    EmulatorParams ep;
    if (tsBytes == 2) ep.firmware = FirmwareVersion{3, 0, 4, 0};  // LogAndStream 0.4.0: 16-bit timestamps, no CRC mode
    ShimmerEmulator emu(ep);
    const QString cap = dir.filePath(QStringLiteral("raw.bin"));
    makeCapture(emu, cap.toStdString(), sensor::kLnAccel | sensor::kGyro | sensor::kMag | sensor::kVBatt, crc, 3.0, false);
    const QString out = dir.filePath(QStringLiteral("out.csv"));
    const CliResult r = runCli({QStringLiteral("shimmer-decode"), cap, QStringLiteral("--out"), out});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.endsWith(QLatin1Char('\n')));
    // A raw capture decoded in CRC mode from its first byte: the few configuration
    // replies sent before SET_CRC took effect may be skipped, never a packet.
    const auto skipped = QRegularExpression(QStringLiteral("skipped bytes (\\d+)")).match(r.err);
    ASSERT_TRUE(skipped.hasMatch()) << r.err.toStdString();
    EXPECT_LT(skipped.captured(1).toInt(), 32) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("lost packets 0"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("detected CRC %1 byte(s)").arg(crc))) << r.err.toStdString();
    const QStringList lines = readLines(out);
    EXPECT_NEAR(lines.size() - 1, 3.0 * 102.4, 3.0);
    double tLast = 0;
    for (int i = 1; i < lines.size(); ++i) {
        const QStringList f = lines[i].split(QLatin1Char(','));
        ASSERT_EQ(f.size(), 10);
        EXPECT_NEAR(std::hypot(f[1].toDouble(), f[2].toDouble(), f[3].toDouble()), 9.81, 1.5) << lines[i].toStdString();
        tLast = f[0].toDouble();
    }
    EXPECT_NEAR(tLast, 3.0, 0.05);
}
INSTANTIATE_TEST_SUITE_P(EveryMode, RawCapture,
                         ::testing::Values(std::pair{0, 3}, std::pair{1, 3}, std::pair{2, 3}, std::pair{0, 2}),
                         [](const ::testing::TestParamInfo<std::pair<int, int>>& i) {
                             return "crc" + std::to_string(i.param.first) + "_ts" + std::to_string(i.param.second);
                         });

TEST(CliShimmerDecode, RandomBytesAndATruncatedCaptureAreRefused) {
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("out.csv"));
    // A valid start (the replies and a few packets) followed by random bytes: mostly skipped.
    ShimmerEmulator emu;
    const QString cap = dir.filePath(QStringLiteral("raw.bin"));
    makeCapture(emu, cap.toStdString(), sensor::kLnAccel | sensor::kVBatt, 2, 0.05, false);
    {
        QFile f(cap);
        ASSERT_TRUE(f.open(QIODevice::Append));
        std::uint64_t x = 88172645463325252ull;
        QByteArray noise;
        for (int i = 0; i < 20000; ++i) {
            x ^= x << 13, x ^= x >> 7, x ^= x << 17;
            noise.append(static_cast<char>(x & 0xFF));
        }
        f.write(noise);
    }
    CliResult r = runCli({QStringLiteral("shimmer-decode"), cap, QStringLiteral("--out"), out});
    EXPECT_EQ(r.exitCode, 1) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("decode to no packet"))) << r.err.toStdString();
    EXPECT_FALSE(QFile::exists(out));

    // Truncated: only the first replies, cut inside the inquiry reply.
    const QString cut = dir.filePath(QStringLiteral("cut.bin"));
    {
        QFile f(cap);
        ASSERT_TRUE(f.open(QIODevice::ReadOnly));
        const QByteArray all = f.readAll();
        QFile g(cut);
        ASSERT_TRUE(g.open(QIODevice::WriteOnly));
        g.write(all.left(40));
    }
    r = runCli({QStringLiteral("shimmer-decode"), cut, QStringLiteral("--out"), out});
    EXPECT_EQ(r.exitCode, 1) << r.err.toStdString();
    EXPECT_FALSE(QFile::exists(out));
}

TEST(CliShimmerDecode, ErrorsNameTheProblem) {
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("out.csv"));
    CliResult r = runCli({QStringLiteral("shimmer-decode"), dir.filePath(QStringLiteral("missing.bin")), QStringLiteral("--out"), out});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("missing.bin"))) << r.err.toStdString();

    const QString junk = dir.filePath(QStringLiteral("junk.bin"));
    {
        QFile f(junk);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(500, '\x00'));
    }
    r = runCli({QStringLiteral("shimmer-decode"), junk, QStringLiteral("--out"), out});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("expected an inquiry reply"))) << r.err.toStdString();

    const QString bad = dir.filePath(QStringLiteral("bad.bin"));
    {
        QFile f(bad);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QByteArray("ARSHCAP1\x01\x00\x00\x00\x00\x00\x00\x00\x07", 17));
    }
    r = runCli({QStringLiteral("shimmer-decode"), bad, QStringLiteral("--out"), out});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("at byte 16"))) << r.err.toStdString();

    r = runCli({QStringLiteral("shimmer-decode"), junk});
    EXPECT_EQ(r.exitCode, 2);
    r = runCli({QStringLiteral("shimmer-decode"), junk, QStringLiteral("--out"), out, QStringLiteral("--crc"), QStringLiteral("5")});
    EXPECT_EQ(r.exitCode, 2);
}

}  // namespace
}  // namespace armrehab::test
