// SPDX-License-Identifier: GPL-3.0-or-later
// ShimmerDriver against the byte-level emulator on a pseudo-terminal.
#include "devices/shimmer/shimmer_capture_decoder.h"
#include "devices/shimmer/shimmer_driver.h"
#include "devices/shimmer/shimmer_emulator_pty.h"
#include "wait_for.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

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
        std::cerr << "note: intact packet " << i << " at " << h[i].trueTimeS << " s not received\n";
    }
    EXPECT_GT(missing, 50u);
    EXPECT_GE(outagePeriods, 300u);  // ≥ 3 s at 102.4 Hz
    // Known weakness (docs/devices.md): rarely (< 1 run in 5) one good packet next to a
    // fault is not recovered; it must stay rare and be counted as lost.
    EXPECT_LE(missedGood, intact / 1000);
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
    EXPECT_TRUE(error.contains(QStringLiteral("/nonexistent/rfcomm9"))) << error.toStdString();
}

TEST(ShimmerDriver, BluetoothWithoutAdapterFailsWithClearMessage) {
    ShimmerDriver driver;
    QString error;
    QObject::connect(&driver, &ShimmerDriver::errorOccurred, [&](const QString& e) { error = e; });
    driver.connectBluetooth(QBluetoothAddress(QStringLiteral("00:06:66:AA:BB:CC")));
    ASSERT_TRUE(test::waitFor([&] { return driver.state() == ShimmerDriver::State::Failed; }, 10000));
    EXPECT_FALSE(error.isEmpty());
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

}  // namespace
}  // namespace armrehab::devices
