// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Device manager: Bluetooth discovery of Shimmer3 units, the two sensor roles,
// one ShimmerDriver per role (each reconnects with exponential backoff on its
// own while the session keeps running), periodic battery polls, and link
// quality per role for the UI.
//
// Thread: lives in one thread with an event loop; drivers are its children.

#include "devices/robot/robot_link.h"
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
    double latencyMs = 0.0;         ///< packets' one-way delay once round trips measured it, else the delay above the link minimum (ClockAligner)
    double batteryMilliVolt = 0.0;  ///< 0 until the first reply
    std::uint64_t reconnects = 0;
};

/// Link quality of the robot, for the UI.
struct RobotLinkQuality {
    bool assigned = false;
    bool connected = false;
    double packetLossPercent = 0.0;
    double latencyMs = 0.0;  ///< one-way delay once heartbeat echoes measured it, else the delay above the link minimum (ClockAligner)
    std::uint64_t linkLosses = 0;
};

/// Display name of a role ("upper-arm sensor", "shoulder sensor"), English; the UI translates its own.
const char* roleName(ShimmerRole role);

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

    /// Assigns the robot (address and port of its link, docs/robot-protocol.md).
    /// startAll() starts it with the sensors; the link resubscribes by itself after a loss.
    void assignRobot(RobotLinkParams params);
    [[nodiscard]] RobotLink* robotLink() const { return m_robot.get(); }
    [[nodiscard]] RobotLinkQuality robotQuality() const;

    /// The session clock (s, monotonic) used by every link from now on: all
    /// samples are mapped onto it. Default: each link's own elapsed time.
    void setSessionClock(std::function<double()> clock);
    /// Battery poll period (default 60 s, as the protocol notes recommend).
    void setBatteryPollMs(int ms) { m_batteryTimer.setInterval(ms); }

signals:
    void deviceFound(const armrehab::devices::DiscoveredShimmer& device);
    void discoveryFinished();
    void discoveryFailed(const QString& message);
    void linkQualityChanged(armrehab::devices::ShimmerRole role);
    void sample(armrehab::devices::ShimmerRole role, const armrehab::devices::ShimmerSample& sample);
    void robotPose(const armrehab::devices::RobotPoseSample& sample);
    void robotQualityChanged();
    /// A link reported a problem, prefixed with its role ("shoulder sensor: …", "robot: …").
    void deviceError(const QString& message);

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
    std::unique_ptr<RobotLink> m_robot;
    std::function<double()> m_clock;
};

}  // namespace armrehab::devices

Q_DECLARE_METATYPE(armrehab::devices::DiscoveredShimmer)
