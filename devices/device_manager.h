// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Device manager: Bluetooth discovery of Shimmer3 units, the two sensor roles,
// one ShimmerDriver per role (each reconnects with exponential backoff on its
// own while the session keeps running), periodic battery polls, and link
// quality per role for the UI.
//
// Thread: lives in one thread with an event loop; drivers are its children.

#include "devices/shimmer/shimmer_driver.h"

#include <QBluetoothDeviceDiscoveryAgent>
#include <QObject>
#include <QTimer>

#include <array>
#include <memory>

namespace armrehab::devices {

/// Link quality of one role, for the UI.
struct LinkQuality {
    ShimmerDriver::State state = ShimmerDriver::State::Disconnected;
    double packetLossPercent = 0.0;
    double latencyMs = 0.0;         ///< delay above the link minimum (see ClockAligner)
    double batteryMilliVolt = 0.0;  ///< 0 until the first reply
    std::uint64_t reconnects = 0;
};

/// A discovered unit.
struct DiscoveredShimmer {
    QString name;     ///< e.g. "Shimmer3-5E2A"
    QString address;  ///< Bluetooth MAC
};

class DeviceManager : public QObject {
    Q_OBJECT
public:
    explicit DeviceManager(QObject* parent = nullptr);
    ~DeviceManager() override;

    /// Searches for Shimmer units. Without an adapter emits discoveryFailed at once.
    void startDiscovery(int timeoutMs = 15000);
    [[nodiscard]] const std::vector<DiscoveredShimmer>& discovered() const { return m_found; }

    /// Assigns a unit to a role: a Bluetooth MAC ("00:06:66:…") or a serial path.
    void assign(ShimmerRole role, const QString& addressOrPath, ShimmerConfig config = {});
    /// Connects every assigned role (each driver reconnects by itself after a loss).
    void startAll();
    void stopAll();
    [[nodiscard]] ShimmerDriver* driver(ShimmerRole role) const;
    [[nodiscard]] LinkQuality quality(ShimmerRole role) const;
    /// Battery poll period (default 60 s, as the protocol notes recommend).
    void setBatteryPollMs(int ms) { m_batteryTimer.setInterval(ms); }

signals:
    void deviceFound(const armrehab::devices::DiscoveredShimmer& device);
    void discoveryFinished();
    void discoveryFailed(const QString& message);
    void linkQualityChanged(armrehab::devices::ShimmerRole role);
    void sample(armrehab::devices::ShimmerRole role, const armrehab::devices::ShimmerSample& sample);

private:
    struct Slot {
        QString target;
        std::unique_ptr<ShimmerDriver> driver;
    };
    static std::size_t index(ShimmerRole r) { return r == ShimmerRole::UpperArm ? 0 : 1; }
    std::array<Slot, 2> m_slots;
    std::unique_ptr<QBluetoothDeviceDiscoveryAgent> m_agent;
    std::vector<DiscoveredShimmer> m_found;
    QTimer m_batteryTimer;
};

}  // namespace armrehab::devices

Q_DECLARE_METATYPE(armrehab::devices::DiscoveredShimmer)
