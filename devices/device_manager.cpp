// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/device_manager.h"

#include <QBluetoothAddress>
#include <QBluetoothLocalDevice>

namespace armrehab::devices {

const char* roleName(ShimmerRole role) { return role == ShimmerRole::UpperArm ? "upper-arm sensor" : "shoulder sensor"; }

DeviceManager::DeviceManager(QObject* parent) : QObject(parent) {
    qRegisterMetaType<DiscoveredShimmer>();
    m_batteryTimer.setInterval(60000);
    connect(&m_batteryTimer, &QTimer::timeout, this, [this] {
        for (auto& s : m_slots) {
            if (s.driver && s.driver->state() == ShimmerDriver::State::Streaming) s.driver->requestBattery();
        }
    });
}

DeviceManager::~DeviceManager() { stopAll(); }

void DeviceManager::startDiscovery(int timeoutMs) {
    m_found.clear();
    if (QBluetoothLocalDevice::allDevices().isEmpty()) {
        // No adapter (or no bluetoothd): say so now instead of letting the agent time out.
        QTimer::singleShot(0, this, [this] {
            emit discoveryFailed(tr("No Bluetooth adapter found. Plug in or enable a Bluetooth adapter, "
                                    "or bind the sensors with rfcomm and use their /dev/rfcommN paths."));
        });
        return;
    }
    m_agent = std::make_unique<QBluetoothDeviceDiscoveryAgent>();
    m_agent->setLowEnergyDiscoveryTimeout(timeoutMs);
    connect(m_agent.get(), &QBluetoothDeviceDiscoveryAgent::deviceDiscovered, this, [this](const QBluetoothDeviceInfo& info) {
        // Shimmer3 units advertise "Shimmer3-XXXX" (RN42/RN4678 serialized name); ignore the BLE twin "S3BLE".
        if (!info.name().startsWith(QLatin1String("Shimmer"))) return;
        DiscoveredShimmer d{info.name(), info.address().toString()};
        for (const auto& f : m_found) {
            if (f.address == d.address) return;
        }
        m_found.push_back(d);
        emit deviceFound(d);
    });
    connect(m_agent.get(), &QBluetoothDeviceDiscoveryAgent::finished, this, &DeviceManager::discoveryFinished);
    connect(m_agent.get(), &QBluetoothDeviceDiscoveryAgent::errorOccurred, this,
            [this](QBluetoothDeviceDiscoveryAgent::Error) { emit discoveryFailed(m_agent->errorString()); });
    m_agent->start(QBluetoothDeviceDiscoveryAgent::ClassicMethod);
    if (m_agent->error() != QBluetoothDeviceDiscoveryAgent::NoError) {
        const QString why = m_agent->errorString();
        QTimer::singleShot(0, this, [this, why] { emit discoveryFailed(why); });
    }
}

void DeviceManager::assign(ShimmerRole role, const QString& target, ShimmerConfig config) {
    Slot& s = m_slots[index(role)];
    s.driver.reset();
    s.target = target;
    config.role = role;
    s.driver = std::make_unique<ShimmerDriver>(config);
    ShimmerDriver* d = s.driver.get();
    if (m_clock) d->setSessionClock(m_clock);
    connect(d, &ShimmerDriver::errorOccurred, this,
            [this, role](const QString& m) { emit deviceError(QString::fromLatin1(roleName(role)) + QStringLiteral(": ") + m); });
    auto changed = [this, role] { emit linkQualityChanged(role); };
    connect(d, &ShimmerDriver::stateChanged, this, changed);
    connect(d, &ShimmerDriver::batteryChanged, this, changed);
    connect(d, &ShimmerDriver::statsChanged, this, changed);
    connect(d, &ShimmerDriver::sampleReady, this, [this, role](const ShimmerSample& smp) { emit sample(role, smp); });
    // The status area shows the battery from the start, not after the first poll period.
    connect(d, &ShimmerDriver::streamingStarted, d, &ShimmerDriver::requestBattery);
}

void DeviceManager::startAll() {
    for (auto& s : m_slots) {
        if (!s.driver) continue;
        const QBluetoothAddress address(s.target);
        if (!address.isNull()) s.driver->connectBluetooth(address);
        else s.driver->connectSerial(s.target);
    }
    if (m_robot) {
        try {
            m_robot->start();
        } catch (const std::exception& e) {
            emit deviceError(QStringLiteral("robot: ") + QString::fromStdString(e.what()));
        }
    }
    m_batteryTimer.start();
}

void DeviceManager::assignRobot(RobotLinkParams params) {
    m_robot = std::make_unique<RobotLink>(std::move(params));
    RobotLink* link = m_robot.get();
    if (m_clock) link->setSessionClock(m_clock);
    connect(link, &RobotLink::poseReceived, this, &DeviceManager::robotPose);
    connect(link, &RobotLink::connectedChanged, this, &DeviceManager::robotQualityChanged);
    connect(link, &RobotLink::statsChanged, this, &DeviceManager::robotQualityChanged);
    connect(link, &RobotLink::linkLost, this, [this] {
        emit deviceError(tr("robot: no data for %1 ms; resubscribing").arg(m_robot->params().timeoutMs));
    });
}

RobotLinkQuality DeviceManager::robotQuality() const {
    RobotLinkQuality q;
    if (!m_robot) return q;
    q.assigned = true;
    q.connected = m_robot->isConnected();
    q.packetLossPercent = m_robot->packetLossPercent();
    q.latencyMs = m_robot->clockAligner().lastExcessDelayS() * 1e3;
    q.linkLosses = m_robot->stats().linkLosses;
    return q;
}

void DeviceManager::setSessionClock(std::function<double()> clock) {
    m_clock = std::move(clock);
    for (auto& s : m_slots) {
        if (s.driver) s.driver->setSessionClock(m_clock);
    }
    if (m_robot) m_robot->setSessionClock(m_clock);
}

void DeviceManager::stopAll() {
    m_batteryTimer.stop();
    for (auto& s : m_slots) {
        if (s.driver) s.driver->disconnectDevice();
    }
    if (m_robot) m_robot->stop();
}

ShimmerDriver* DeviceManager::driver(ShimmerRole role) const { return m_slots[index(role)].driver.get(); }

LinkQuality DeviceManager::quality(ShimmerRole role) const {
    LinkQuality q;
    const ShimmerDriver* d = driver(role);
    if (!d) return q;
    q.state = d->state();
    q.packetLossPercent = d->packetLossPercent();
    q.latencyMs = d->latencyMs();
    q.batteryMilliVolt = d->batteryMilliVolt();
    q.reconnects = d->stats().reconnects;
    return q;
}

}  // namespace armrehab::devices
