// SPDX-License-Identifier: GPL-3.0-or-later
// DeviceManager: discovery without an adapter, two roles on emulators, one link
// dropped while the other keeps streaming, link quality for the UI.
#include "devices/device_manager.h"
#include "devices/shimmer/shimmer_emulator_pty.h"
#include "wait_for.h"

#include <QBluetoothLocalDevice>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace armrehab::devices {
namespace {

TEST(DeviceManager, DiscoveryWithoutAdapterFailsWithAClearMessage) {
    if (!QBluetoothLocalDevice::allDevices().isEmpty()) GTEST_SKIP() << "this machine has a Bluetooth adapter";
    DeviceManager manager;
    QString message;
    QObject::connect(&manager, &DeviceManager::discoveryFailed, [&](const QString& m) { message = m; });
    manager.startDiscovery();
    // A hang would time out here; the failure is reported from the event loop at once.
    ASSERT_TRUE(test::waitFor([&] { return !message.isEmpty(); }, 5000));
    EXPECT_TRUE(message.contains(QStringLiteral("No Bluetooth adapter"))) << message.toStdString();
    EXPECT_TRUE(manager.discovered().empty());
}

TEST(DeviceManager, TwoRolesOneLinkDropsTheOtherKeepsStreaming) {
    QTemporaryDir dir;
    shimmer::EmulatorParams armParams, shoulderParams;
    armParams.seed = 3;
    armParams.batteryMilliVolt = 3700;
    shimmer::ShimmerEmulator armEmu(armParams), shoulderEmu(shoulderParams);
    shimmer::ShimmerEmulatorPty armPty(armEmu, 20.0), shoulderPty(shoulderEmu, 20.0);
    armPty.open(dir.filePath(QStringLiteral("arm")));
    shoulderPty.open(dir.filePath(QStringLiteral("shoulder")));

    DeviceManager manager;
    manager.setBatteryPollMs(100);
    ShimmerConfig config;
    config.reconnectInitialMs = 20;
    manager.assign(ShimmerRole::UpperArm, armPty.devicePath(), config);
    manager.assign(ShimmerRole::Shoulder, shoulderPty.devicePath(), config);
    std::size_t armSamples = 0, shoulderSamples = 0;
    QObject::connect(&manager, &DeviceManager::sample, [&](ShimmerRole role, const ShimmerSample& s) {
        if (role == ShimmerRole::UpperArm) {
            ++armSamples;
            EXPECT_FALSE(s.value.hasGyro);
        } else {
            ++shoulderSamples;
            EXPECT_TRUE(s.value.hasGyro && s.value.hasMag);
        }
    });
    manager.startAll();
    ASSERT_TRUE(test::waitFor([&] { return armSamples > 200 && shoulderSamples > 200; }, 10000));
    ASSERT_TRUE(test::waitFor([&] { return manager.quality(ShimmerRole::UpperArm).batteryMilliVolt > 0; }, 5000));
    EXPECT_NEAR(manager.quality(ShimmerRole::UpperArm).batteryMilliVolt, 3700.0, 1.5);
    EXPECT_EQ(manager.quality(ShimmerRole::Shoulder).packetLossPercent, 0.0);

    // The upper-arm link drops for 2 s of device time; the shoulder keeps streaming meanwhile.
    armPty.disconnectFor(2.0);
    ASSERT_TRUE(test::waitFor([&] { return manager.quality(ShimmerRole::UpperArm).state != ShimmerDriver::State::Streaming; }, 5000));
    const std::size_t shoulderAtDrop = shoulderSamples;
    ASSERT_TRUE(test::waitFor([&] { return manager.quality(ShimmerRole::UpperArm).state == ShimmerDriver::State::Streaming; }, 10000));
    EXPECT_GT(shoulderSamples, shoulderAtDrop + 100);  // ≥ 1 s of shoulder data during the outage
    const std::size_t armAfter = armSamples;
    ASSERT_TRUE(test::waitFor([&] { return armSamples > armAfter + 100; }, 10000));
    const LinkQuality q = manager.quality(ShimmerRole::UpperArm);
    EXPECT_GT(q.packetLossPercent, 0.0);
    EXPECT_GE(q.reconnects, 1u);
    manager.stopAll();
}

}  // namespace
}  // namespace armrehab::devices
