// SPDX-License-Identifier: GPL-3.0-or-later
// ShimmerDriver against the byte-level emulator on a pseudo-terminal.
#include "devices/shimmer/shimmer_capture_decoder.h"
#include "devices/shimmer/shimmer_driver.h"
#include "devices/shimmer/shimmer_emulator_pty.h"
#include "wait_for.h"

#include <QBluetoothLocalDevice>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <pty.h>
#include <unistd.h>

namespace armrehab::devices {
namespace {

using shimmer::ShimmerEmulator;
constexpr double kPi = 3.14159265358979323846;

/// Largest error of c = R⁻¹K⁻¹(u − b) caused by rounding u to integers: |R⁻¹| row sums × 0.5/K.
double roundingBound(const shimmer::CalibrationBlock& b) {
    double worst = 0;
    const shimmer::AppliedCalibration cal(b);
    for (int axis = 0; axis < 3; ++axis) {
        double sum = 0;
        for (int j = 0; j < 3; ++j) {
            std::array<std::int32_t, 3> e{0, 0, 0};
            e[static_cast<std::size_t>(j)] = 1;
            const auto one = cal.apply(e);
            const auto zero = cal.apply({0, 0, 0});
            sum += std::abs(one[static_cast<std::size_t>(axis)] - zero[static_cast<std::size_t>(axis)]) * 0.5;
        }
        worst = std::max(worst, sum);
    }
    return worst * (1 + 1e-9);
}

struct Rig {
    QTemporaryDir dir;
    ShimmerEmulator emulator;
    shimmer::ShimmerEmulatorPty pty;
    ShimmerDriver driver;
    std::vector<ShimmerSample> samples;
    int linkLost = 0, linkRestored = 0;
    QString error;

    Rig(shimmer::EmulatorParams params, ShimmerConfig config, double speed)
        : emulator(params), pty(emulator, speed), driver(config) {
        pty.open(dir.filePath(QStringLiteral("rfcomm-emu")));
        driver.setSampleSink([this](const ShimmerSample& s) { samples.push_back(s); });
        QObject::connect(&driver, &ShimmerDriver::linkLost, [this] { ++linkLost; });
        QObject::connect(&driver, &ShimmerDriver::linkRestored, [this] { ++linkRestored; });
        QObject::connect(&driver, &ShimmerDriver::errorOccurred, [this](const QString& e) { error = e; });
    }
    void start() { driver.connectSerial(pty.devicePath()); }
};

/// Emulator packets keyed by their 24-bit timestamp (unique over < 512 s).
std::map<std::uint32_t, const ShimmerEmulator::Generated*> byTimestamp(const ShimmerEmulator& emu) {
    std::map<std::uint32_t, const ShimmerEmulator::Generated*> m;
    for (const auto& g : emu.history()) m[static_cast<std::uint32_t>(g.ticks & 0xFFFFFF)] = &g;
    return m;
}

void expectMatchesTruth(const Rig& rig, bool marg) {
    const auto truth = byTimestamp(rig.emulator);
    const auto& cal = rig.emulator.calibration();
    const double accTol = roundingBound(cal.lnAccel);
    const double gyrTol = roundingBound(cal.gyro) * kPi / 180.0;
    const double magTol = roundingBound(cal.mag) * 100.0;
    std::size_t checked = 0;
    for (const auto& s : rig.samples) {
        const auto it = truth.find(static_cast<std::uint32_t>(s.value.ticks & 0xFFFFFF));
        ASSERT_NE(it, truth.end()) << "sample with a timestamp the emulator never produced";
        const auto& g = *it->second;
        ASSERT_TRUE(s.value.hasAccel);
        EXPECT_EQ(s.value.hasGyro, marg);
        EXPECT_EQ(s.value.hasMag, marg);
        for (std::size_t i = 0; i < 3; ++i) {
            ASSERT_NEAR(s.value.accMPerS2[i], g.truth.accMPerS2[i], accTol) << "axis " << i << " t " << g.trueTimeS;
            if (marg) {
                ASSERT_NEAR(s.value.gyrRadPerS[i], g.truth.gyrRadPerS[i], gyrTol) << "axis " << i;
                ASSERT_NEAR(s.value.magUT[i], g.truth.magUT[i], magTol) << "axis " << i;
            }
        }
        ++checked;
    }
    EXPECT_EQ(checked, rig.samples.size());
}

TEST(ShimmerDriver, ConfiguresCalibratesAndStreams60SecondsAt102Hz) {
    ShimmerConfig config;
    config.role = ShimmerRole::Shoulder;
    config.samplingRateHz = 102.4;
    Rig rig({}, config, 40.0);  // 60 emulated seconds in ~1.5 s
    rig.start();
    ASSERT_TRUE(test::waitFor([&] { return rig.driver.state() == ShimmerDriver::State::Streaming; }, 10000)) << rig.error.toStdString();
    EXPECT_EQ(rig.driver.hardwareVersion(), 3);
    EXPECT_EQ(rig.driver.firmware().minor, 16);
    EXPECT_EQ(rig.driver.generation(), shimmer::Generation::Gen1);
    EXPECT_EQ(rig.emulator.divider(), 320);
    EXPECT_EQ(rig.emulator.sensors(), ShimmerDriver::sensorsForRole(ShimmerRole::Shoulder));
    // The driver uses the device's stored calibration, not the datasheet defaults.
    EXPECT_EQ(rig.driver.calibration().gyro.sensitivity, rig.emulator.calibration().gyro.sensitivity);
    EXPECT_EQ(rig.driver.calibration().lnAccel.offset, rig.emulator.calibration().lnAccel.offset);
    const double startTrue = rig.pty.trueTimeS();
    ASSERT_TRUE(test::waitFor([&] { return rig.pty.trueTimeS() > startTrue + 60.0; }, 30000));
    rig.driver.requestBattery();
    ASSERT_TRUE(test::waitFor([&] { return rig.driver.batteryMilliVolt() > 0; }, 5000));
    EXPECT_NEAR(rig.driver.batteryMilliVolt(), 3950.0, 1.5);
    rig.driver.disconnectDevice();

    ASSERT_GT(rig.samples.size(), 6000u);  // 60 s × 102.4 Hz = 6144
    expectMatchesTruth(rig, true);
    for (std::size_t i = 1; i < rig.samples.size(); ++i) {
        ASSERT_EQ(rig.samples[i].value.ticks - rig.samples[i - 1].value.ticks, 320u) << "at " << i;
        ASSERT_GE(rig.samples[i].sessionTimeS, rig.samples[i - 1].sessionTimeS);
    }
    // Every delivered packet up to the last one received arrived.
    std::size_t delivered = 0;
    const std::uint64_t lastTicks = rig.samples.back().value.ticks & 0xFFFFFF;
    for (const auto& g : rig.emulator.history()) {
        ++delivered;
        if ((g.ticks & 0xFFFFFF) == lastTicks) break;
    }
    EXPECT_EQ(rig.samples.size(), delivered);
    EXPECT_EQ(rig.driver.stats().lostPackets, 0u);
    EXPECT_EQ(rig.driver.stats().skippedBytes, 0u);
}

TEST(ShimmerDriver, UpperArmRoleStreamsAccelerometerOnlyOnGen2) {
    shimmer::EmulatorParams params;
    params.boardMajor = 7;  // SR31-7: second generation (AHTR mag, KXTC9 accel)
    ShimmerConfig config;
    config.role = ShimmerRole::UpperArm;
    config.samplingRateHz = 51.2;
    Rig rig(params, config, 40.0);
    rig.start();
    ASSERT_TRUE(test::waitFor([&] { return rig.samples.size() >= 500; }, 20000)) << rig.error.toStdString();
    rig.driver.disconnectDevice();
    EXPECT_EQ(rig.driver.generation(), shimmer::Generation::Gen2Plus);
    EXPECT_EQ(rig.emulator.sensors(), shimmer::sensor::kLnAccel | shimmer::sensor::kVBatt);
    expectMatchesTruth(rig, false);
}

TEST(ShimmerDriver, FaultsAndThreeSecondDisconnectResyncAndCountLoss) {
    shimmer::EmulatorParams params;
    params.seed = 7;
    ShimmerConfig config;
    config.samplingRateHz = 102.4;
    config.crcBytes = 2;  // CRC-16 catches every single-bit error; the 1-byte mode misses 1 in 256
    config.reconnectInitialMs = 20;
    Rig rig(params, config, 20.0);
    shimmer::FaultPlan faults;
    faults.garbageProbability = 0.02;
    faults.truncateProbability = 0.01;
    faults.corruptProbability = 0.01;
    faults.dropProbability = 0.005;
    rig.emulator.setFaults(faults);
    // Every byte of the link (the packet trace of issue 11's rare miss).
    const QString capturePath = rig.dir.filePath(QStringLiteral("link.cap"));
    rig.driver.startCapture(capturePath);
    rig.start();
    ASSERT_TRUE(test::waitFor([&] { return rig.driver.state() == ShimmerDriver::State::Streaming; }, 10000)) << rig.error.toStdString();
    const double t0 = rig.pty.trueTimeS();
    ASSERT_TRUE(test::waitFor([&] { return rig.pty.trueTimeS() > t0 + 20.0; }, 20000));
    const double tDrop = rig.pty.trueTimeS();
    rig.pty.disconnectFor(3.0);
    ASSERT_TRUE(test::waitFor([&] { return rig.linkRestored > 0; }, 20000)) << rig.error.toStdString();
    const double t1 = rig.pty.trueTimeS();
    ASSERT_TRUE(test::waitFor([&] { return rig.pty.trueTimeS() > t1 + 20.0; }, 20000));
    rig.driver.disconnectDevice();
    rig.driver.stopCapture();

    EXPECT_EQ(rig.linkLost, 1);
    EXPECT_EQ(rig.linkRestored, 1);
    EXPECT_GE(rig.driver.stats().reconnects, 1u);
    expectMatchesTruth(rig, true);  // nothing invented, every value right
    // Every intact packet arrived, and the loss count is what the emulator did not deliver
    // plus the periods of the outage (the device RTC kept running).
    const auto& h = rig.emulator.history();
    const std::uint32_t lastTs = static_cast<std::uint32_t>(rig.samples.back().value.ticks & 0xFFFFFF);
    std::uint64_t intact = 0, missing = 0, outagePeriods = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
        if (i > 0 && h[i].ticks - h[i - 1].ticks > 320) outagePeriods += (h[i].ticks - h[i - 1].ticks + 160) / 320 - 1;
        if (h[i].fate == ShimmerEmulator::Fate::Delivered) ++intact;
        else ++missing;
        if ((h[i].ticks & 0xFFFFFF) == lastTs) break;
    }
    std::set<std::uint32_t> got;
    for (const auto& smp : rig.samples) got.insert(static_cast<std::uint32_t>(smp.value.ticks & 0xFFFFFF));
    // The last sample that made it over the first connection (before the outage gap).
    std::uint64_t lastBeforeOutage = 0;
    for (std::size_t i = 1; i < rig.samples.size(); ++i) {
        if (rig.samples[i].value.ticks - rig.samples[i - 1].value.ticks > 320 * 100) {
            lastBeforeOutage = rig.samples[i - 1].value.ticks;
            break;
        }
    }
    ASSERT_GT(lastBeforeOutage, 0u) << "no outage gap in the received samples";
    const double lastBeforeOutageS = rig.emulator.trueTimeAtTicks(
        h.front().ticks + ((lastBeforeOutage - (h.front().ticks & 0xFFFFFF)) & 0xFFFFFF));
    std::uint64_t inFlightLost = 0, missedGood = 0;
    for (std::size_t i = 0; i < h.size() && (h[i].ticks & 0xFFFFFF) != lastTs; ++i) {
        if (h[i].fate != ShimmerEmulator::Fate::Delivered || got.count(static_cast<std::uint32_t>(h[i].ticks & 0xFFFFFF))) continue;
        // Bytes still in the device's or the kernel's buffers when the link drops are
        // lost, as on a real RFCOMM link (however many a loaded machine left there);
        // anything else must arrive.
        if (h[i].trueTimeS > lastBeforeOutageS && h[i].trueTimeS <= tDrop) {
            ++inFlightLost;
            continue;
        }
        ++missedGood;
        std::cerr << "note: intact packet " << i << " at " << h[i].trueTimeS << " s not received; fates";
        for (std::size_t j = i >= 3 ? i - 3 : 0; j < std::min(h.size(), i + 4); ++j) std::cerr << ' ' << static_cast<int>(h[j].fate);
        // Did its exact bytes reach the host? The packet as the emulator encoded it
        // (Gen-1 layout, CRC-16), searched in everything the driver read.
        const shimmer::PacketLayout layout = shimmer::makeLayout(rig.emulator.inquiry(), 3, shimmer::MagLayout::Dlhc);
        std::vector<std::uint8_t> packet = shimmer::encodePacket(layout, h[i].raw);
        const std::uint16_t crc = shimmer::crc16(packet);
        packet.push_back(static_cast<std::uint8_t>(crc & 0xFF));
        packet.push_back(static_cast<std::uint8_t>(crc >> 8));
        std::vector<std::uint8_t> in;
        for (const auto& rec : shimmer::readCaptureFile(capturePath.toStdString())) {
            if (rec.direction == shimmer::CaptureRecord::Direction::DeviceToHost) in.insert(in.end(), rec.bytes.begin(), rec.bytes.end());
        }
        const auto at = std::search(in.begin(), in.end(), packet.begin(), packet.end());
        if (at == in.end()) {
            std::cerr << "; its bytes never reached the host (emulator/pty side)\n";
        } else {
            const auto from = at - std::min<std::ptrdiff_t>(24, at - in.begin());
            const auto to = at + std::min<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(packet.size()) + 24, in.end() - at);
            std::cerr << "; its bytes reached the host intact at offset " << (at - in.begin()) << " (driver side):";
            for (auto b = from; b != to; ++b) {
                if (b == at) std::cerr << " [";
                std::cerr << ' ' << std::hex << static_cast<int>(*b) << std::dec;
                if (b == at + static_cast<std::ptrdiff_t>(packet.size()) - 1) std::cerr << " ]";
            }
            std::cerr << "\n";
        }
    }
    EXPECT_GT(missing, 50u);
    EXPECT_GE(outagePeriods, 300u);  // ≥ 3 s at 102.4 Hz
    // Every intact packet arrives (issue 11: the rare single miss next to a fault was
    // a packet cut by its last byte 0x00 completed by the next header, fixed in
    // StreamDecoder; CrcFaultRecovery.APacketCutByItsLastByte… builds it by hand).
    // A miss prints its packet trace above: whether its bytes reached the host.
    EXPECT_EQ(missedGood, 0u);
    EXPECT_EQ(rig.samples.size() + inFlightLost + missedGood, intact);
    EXPECT_EQ(rig.driver.stats().lostPackets, missing + inFlightLost + missedGood + outagePeriods);
    EXPECT_GT(rig.driver.stats().skippedBytes, 0u);
    EXPECT_GT(rig.driver.stats().crcErrors, 0u);
    EXPECT_GT(rig.driver.packetLossPercent(), 0.0);
}

TEST(ShimmerDriver, GarbageWithoutCrcLosesNoGoodSample) {
    shimmer::EmulatorParams params;
    params.seed = 11;
    ShimmerConfig config;
    Rig rig(params, config, 40.0);
    shimmer::FaultPlan faults;
    faults.garbageProbability = 0.03;
    faults.dropProbability = 0.01;
    rig.emulator.setFaults(faults);
    rig.start();
    ASSERT_TRUE(test::waitFor([&] { return rig.samples.size() >= 3000; }, 20000)) << rig.error.toStdString();
    rig.driver.disconnectDevice();
    expectMatchesTruth(rig, true);
    const std::uint32_t lastTs = static_cast<std::uint32_t>(rig.samples.back().value.ticks & 0xFFFFFF);
    std::uint64_t intact = 0, dropped = 0;
    for (const auto& g : rig.emulator.history()) {
        (g.fate == ShimmerEmulator::Fate::Delivered ? intact : dropped) += 1;
        if ((g.ticks & 0xFFFFFF) == lastTs) break;
    }
    // A good packet squeezed between garbage with nothing to confirm it (the very
    // first one, say) may be dropped without CRC; that must stay rare, and counted.
    EXPECT_LE(intact - rig.samples.size(), intact / 1000);
    EXPECT_EQ(rig.driver.stats().lostPackets, intact + dropped - rig.samples.size());
}

TEST(ShimmerDriver, SilentDeviceTimesOutWithClearError) {
    int master = -1, slave = -1;
    char name[256] = {};
    ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
    ShimmerConfig config;
    config.commandTimeoutMs = 100;
    ShimmerDriver driver(config);
    QString error;
    QObject::connect(&driver, &ShimmerDriver::errorOccurred, [&](const QString& e) { error = e; });
    driver.connectSerial(QString::fromLocal8Bit(name));
    ASSERT_TRUE(test::waitFor([&] { return driver.state() == ShimmerDriver::State::Failed; }, 5000));
    EXPECT_TRUE(error.contains(QStringLiteral("did not answer GET_DEVICE_VERSION"))) << error.toStdString();
    ::close(master);
    ::close(slave);
}

TEST(ShimmerDriver, MissingSerialDeviceFailsAtOnce) {
    ShimmerDriver driver;
    QString error;
    QObject::connect(&driver, &ShimmerDriver::errorOccurred, [&](const QString& e) { error = e; });
    driver.connectSerial(QStringLiteral("/nonexistent/rfcomm9"));
    ASSERT_TRUE(test::waitFor([&] { return driver.state() == ShimmerDriver::State::Failed; }, 2000));
    // "cannot open <path>: <the system's reason>".
    EXPECT_TRUE(error.startsWith(QStringLiteral("cannot open /nonexistent/rfcomm9: "))) << error.toStdString();
    EXPECT_GT(error.size(), QStringLiteral("cannot open /nonexistent/rfcomm9: ").size()) << "the reason is missing";
}

TEST(ShimmerDriver, BluetoothWithoutAdapterFailsWithClearMessage) {
    ShimmerDriver driver;
    QString error;
    QObject::connect(&driver, &ShimmerDriver::errorOccurred, [&](const QString& e) { error = e; });
    driver.connectBluetooth(QBluetoothAddress(QStringLiteral("00:06:66:AA:BB:CC")));
    ASSERT_TRUE(test::waitFor([&] { return driver.state() == ShimmerDriver::State::Failed; }, 10000));
    // docs/devices.md: "Without an adapter the Bluetooth path fails at once with
    // 'no Bluetooth adapter on this machine'"; with one, BlueZ's own error
    // (no such unit) — either way naming the unit.
    if (QBluetoothLocalDevice::allDevices().isEmpty()) {
        EXPECT_TRUE(error.startsWith(QStringLiteral("no Bluetooth adapter on this machine"))) << error.toStdString();
    } else {
        EXPECT_TRUE(error.startsWith(QStringLiteral("Bluetooth 00:06:66:AA:BB:CC"))) << error.toStdString();
    }
    EXPECT_TRUE(error.contains(QStringLiteral("00:06:66:AA:BB:CC"))) << error.toStdString();
}

TEST(ShimmerDriver, CaptureDecodesToTheSameSamples) {
    QTemporaryDir dir;
    ShimmerConfig config;
    config.crcBytes = 2;
    Rig rig({}, config, 40.0);
    const QString capture = dir.filePath(QStringLiteral("cap.bin"));
    rig.driver.startCapture(capture);
    rig.start();
    ASSERT_TRUE(test::waitFor([&] { return rig.samples.size() >= 400; }, 20000)) << rig.error.toStdString();
    rig.driver.stopCapture();
    const std::size_t n = rig.samples.size();
    rig.driver.disconnectDevice();
    const auto decoded = shimmer::decodeCapture(shimmer::readCaptureFile(capture.toStdString()));
    ASSERT_GE(decoded.samples.size(), n);
    EXPECT_TRUE(decoded.calibrationFound);
    EXPECT_EQ(decoded.stats.skippedBytes, 0u);
    for (std::size_t i = 0; i < n; ++i) {
        EXPECT_EQ(decoded.samples[i].ticks, rig.samples[i].value.ticks - rig.samples[0].value.ticks);
        for (std::size_t a = 0; a < 3; ++a) {
            ASSERT_DOUBLE_EQ(decoded.samples[i].accMPerS2[a], rig.samples[i].value.accMPerS2[a]);
            ASSERT_DOUBLE_EQ(decoded.samples[i].gyrRadPerS[a], rig.samples[i].value.gyrRadPerS[a]);
            ASSERT_DOUBLE_EQ(decoded.samples[i].magUT[a], rig.samples[i].value.magUT[a]);
        }
    }
}


// Shimmer3 gen-2 (LSM303AHTR, KXTC9-2050, MPU-9250) packets, built by hand
// from shimmer3-protocol.md §2.1–§3.3 and §4.3 — not from the project's encoder
// — and decoded and calibrated with the gen-2 defaults. On that board the
// magnetometer is little-endian and listed X, Y, Z (gen 1: big-endian, X, Z, Y),
// which is the classic bug this pins down; its alignment differs from gen 1's.
namespace gen2 {
using Bytes = std::vector<std::uint8_t>;

// LN accel + VBatt + gyro + mag at 51.2 Hz (divider 640 = 80 02). Config bytes
// 50 9B 0D 08: WR accel 100 Hz; gyro divider 0x9B; byte 2 = 0b000'011'01: gyro
// ±500 °/s (1), mag rate code 3 (100 Hz on the AHTR), mag range 0 (±49.152 Ga,
// the AHTR's only one). 10 channels, buffer 1; list by §3.3 with the AHTR mag order.
const Bytes kInquiryLn{0xFF, 0x02, 0x80, 0x02, 0x50, 0x9B, 0x0D, 0x08, 0x0A, 0x01,
                       0x00, 0x01, 0x02, 0x03, 0x0A, 0x0B, 0x0C, 0x07, 0x08, 0x09};
// 24 bytes: 00 | ts 0x123456 LE | LN u12 LE (2345, 2253, 1333) | VBatt 2846 LE |
// gyro i16 BE (131, 0, −655) | mag i16 LE X, Y, Z (667, −1334, 300).
const Bytes kPacketLn{0x00, 0x56, 0x34, 0x12, 0x29, 0x09, 0xCD, 0x08, 0x35, 0x05, 0x1E, 0x0B,
                      0x00, 0x83, 0x00, 0x00, 0xFD, 0x71, 0x9B, 0x02, 0xCA, 0xFA, 0x2C, 0x01};
// WR accel instead of LN (08 60 30 00): byte 0 = 0x4C: WR rate code 4, range
// code 3 (±8 g on the AHTR, 418 LSB per m/s²). List: VBatt, gyro, WR accel, mag.
const Bytes kInquiryWr{0xFF, 0x02, 0x80, 0x02, 0x4C, 0x9B, 0x0D, 0x08, 0x0A, 0x01,
                       0x03, 0x0A, 0x0B, 0x0C, 0x04, 0x05, 0x06, 0x07, 0x08, 0x09};
// 24 bytes: 00 | ts 0x000100 | VBatt 2846 | gyro as above | WR i16 LE (836, −418,
// 4180) | mag as above.
const Bytes kPacketWr{0x00, 0x00, 0x01, 0x00, 0x1E, 0x0B, 0x00, 0x83, 0x00, 0x00, 0xFD, 0x71,
                      0x44, 0x03, 0x5E, 0xFE, 0x54, 0x10, 0x9B, 0x02, 0xCA, 0xFA, 0x2C, 0x01};

void expectGyroAndMag(const shimmer::CalibratedSample& c) {
    // Gyro ±500: 131/65.5 = 2 °/s, −655/65.5 = −10 °/s; R = [[0,−1,0],[−1,0,0],[0,0,−1]]
    // (R⁻¹ = R): (0, −2, 10) °/s.
    EXPECT_NEAR(c.gyrRadPerS[0], 0.0, 1e-15);
    EXPECT_NEAR(c.gyrRadPerS[1], -2.0 * kPi / 180.0, 1e-15);
    EXPECT_NEAR(c.gyrRadPerS[2], 10.0 * kPi / 180.0, 1e-14);
    // Mag 667 LSB/Ga: (1, −2, 300/667) Ga; R = [[0,−1,0],[1,0,0],[0,0,−1]],
    // R⁻¹ = Rᵀ = [[0,1,0],[−1,0,0],[0,0,−1]]: (−2, −1, −300/667) Ga = (−200, −100, −44.978) µT.
    EXPECT_NEAR(c.magUT[0], -200.0, 1e-10) << "mag x: byte order or axis order of the AHTR";
    EXPECT_NEAR(c.magUT[1], -100.0, 1e-10) << "mag y";
    EXPECT_NEAR(c.magUT[2], -30000.0 / 667.0, 1e-10) << "mag z";
    EXPECT_NEAR(c.vbattMilliVolt, 2846.0 * 3000.0 / 4095.0 * 2.0, 1e-9);
}

TEST(ShimmerGen2Vectors, LnAccelGyroMagPacketDecodesAndCalibrates) {
    const auto info = shimmer::parseInquiry(std::span(kInquiryLn).subspan(2));
    EXPECT_EQ(info.inferredMagLayout(), shimmer::MagLayout::Ahtr);
    EXPECT_EQ(info.magRangeCode(), 0);
    EXPECT_EQ(shimmer::channelListForSensors(0x0020E0, shimmer::MagLayout::Ahtr), info.channels);
    const auto layout = shimmer::makeLayout(info, 3, shimmer::MagLayout::Ahtr);
    ASSERT_EQ(layout.packetBytes, kPacketLn.size());
    shimmer::RawSample raw;
    ASSERT_TRUE(shimmer::decodePacket(layout, kPacketLn, raw));
    EXPECT_EQ(raw.timestamp, 0x123456u);
    EXPECT_EQ(raw.lnAccel, (std::array<std::int32_t, 3>{2345, 2253, 1333}));
    EXPECT_EQ(raw.vbatt, 2846);
    EXPECT_EQ(raw.gyro, (std::array<std::int32_t, 3>{131, 0, -655}));
    EXPECT_EQ(raw.mag, (std::array<std::int32_t, 3>{667, -1334, 300})) << "AHTR mag is i16 LE in X, Y, Z order";
    EXPECT_EQ(shimmer::encodePacket(layout, raw), kPacketLn) << "the emulator's encoder must write the same bytes";

    const auto cal = shimmer::defaultDeviceCalibration(shimmer::Generation::Gen2Plus, info.config);
    shimmer::CalibratedSample c;
    shimmer::SampleCalibrator(cal).apply(raw, c);
    // KXTC9-2050: b = 2253, K = 92 per m/s²: (u − b)/K = (1, 0, −10); R as the gyro's: (0, −1, 10) m/s².
    EXPECT_NEAR(c.accMPerS2[0], 0.0, 1e-12);
    EXPECT_NEAR(c.accMPerS2[1], -1.0, 1e-12);
    EXPECT_NEAR(c.accMPerS2[2], 10.0, 1e-12);
    expectGyroAndMag(c);
}

TEST(ShimmerGen2Vectors, WideRangeAccelPacketDecodesAndCalibrates) {
    const auto info = shimmer::parseInquiry(std::span(kInquiryWr).subspan(2));
    EXPECT_EQ(info.wrAccelRangeCode(), 3);
    EXPECT_EQ(shimmer::channelListForSensors(0x003060, shimmer::MagLayout::Ahtr), info.channels);
    const auto layout = shimmer::makeLayout(info, 3, shimmer::MagLayout::Ahtr);
    ASSERT_EQ(layout.packetBytes, kPacketWr.size());
    shimmer::RawSample raw;
    ASSERT_TRUE(shimmer::decodePacket(layout, kPacketWr, raw));
    EXPECT_EQ(raw.timestamp, 0x000100u);
    EXPECT_EQ(raw.wrAccel, (std::array<std::int32_t, 3>{836, -418, 4180}));
    EXPECT_EQ(raw.mag, (std::array<std::int32_t, 3>{667, -1334, 300}));
    EXPECT_EQ(shimmer::encodePacket(layout, raw), kPacketWr);
    const auto cal = shimmer::defaultDeviceCalibration(shimmer::Generation::Gen2Plus, info.config);
    shimmer::CalibratedSample c;
    shimmer::SampleCalibrator(cal).apply(raw, c);
    // AHTR code 3 = ±8 g, K = 418: (2, −1, 10); R⁻¹ = Rᵀ = [[0,1,0],[−1,0,0],[0,0,−1]]: (−1, −2, −10) m/s².
    EXPECT_NEAR(c.accMPerS2[0], -1.0, 1e-12);
    EXPECT_NEAR(c.accMPerS2[1], -2.0, 1e-12);
    EXPECT_NEAR(c.accMPerS2[2], -10.0, 1e-12);
    expectGyroAndMag(c);
}

TEST(ShimmerGen2Vectors, TheGen1DecoderReadsTheSameBytesDifferently) {
    // Control: decoding the AHTR bytes as a DLHC (BE, X Z Y) gives other values,
    // so the vectors above do tell the two layouts apart.
    const auto info = shimmer::parseInquiry(std::span(kInquiryLn).subspan(2));
    const auto layout = shimmer::makeLayout(info, 3, shimmer::MagLayout::Dlhc);
    shimmer::RawSample raw;
    ASSERT_TRUE(shimmer::decodePacket(layout, kPacketLn, raw));
    EXPECT_NE(raw.mag, (std::array<std::int32_t, 3>{667, -1334, 300}));
}
}  // namespace gen2

}  // namespace
}  // namespace armrehab::devices
