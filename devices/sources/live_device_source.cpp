// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/sources/live_device_source.h"

#include <chrono>

namespace armrehab::devices {
namespace {

Eigen::Vector3d vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

}  // namespace

LiveDeviceSource::LiveDeviceSource(DeviceManager& manager, QObject* parent) : SampleSource(parent), m_manager(manager) {
    connect(&m_manager, &DeviceManager::sample, this, &LiveDeviceSource::onShimmer);
    connect(&m_manager, &DeviceManager::robotPose, this, &LiveDeviceSource::onRobot);
    connect(&m_manager, &DeviceManager::deviceError, this, [this](const QString& m) {
        if (m_running) emit error(m);
    });
}

LiveDeviceSource::~LiveDeviceSource() {
    if (m_running) m_manager.stopAll();
}

namespace {
std::int64_t steadyNowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

double LiveDeviceSource::sessionTimeS() const {
    const std::int64_t origin = m_originNs.load();
    if (m_externalClock) return m_startTimeS.load() + (origin != 0 ? m_externalClock() - m_externalAtStartS : 0.0);
    return m_startTimeS.load() + (origin != 0 ? static_cast<double>(steadyNowNs() - origin) * 1e-9 : 0.0);
}

void LiveDeviceSource::start() {
    if (m_running) stop();
    if (!m_manager.driver(ShimmerRole::UpperArm) && !m_manager.driver(ShimmerRole::Shoulder) && !m_manager.robotLink()) {
        emit error(tr("No device is assigned: pair the sensors and the robot first, or use the virtual patient."));
        return;
    }
    m_stats = {};
    m_lastRobotS = m_lastArmS = m_lastMargS = -1e300;
    if (m_externalClock) m_externalAtStartS = m_externalClock();
    m_originNs.store(steadyNowNs());
    m_manager.setSessionClock([this] { return sessionTimeS(); });
    m_running = true;
    emit started();
    m_manager.startAll();
}

void LiveDeviceSource::stop() {
    if (!m_running) return;
    m_running = false;
    m_manager.stopAll();
}

void LiveDeviceSource::onShimmer(ShimmerRole role, const ShimmerSample& s) {
    if (!m_running) return;
    const auto& v = s.value;
    if (role == ShimmerRole::UpperArm) {
        if (!v.hasAccel) {
            ++m_stats.wrongSensors;
            return;
        }
        if (s.sessionTimeS <= m_lastArmS) {
            ++m_stats.nonIncreasing;
            return;
        }
        m_lastArmS = s.sessionTimeS;
        ++m_stats.armAcc;
        emit armAccSample(core::AccSample{s.sessionTimeS, vec(v.accMPerS2)});
        return;
    }
    if (!v.hasAccel || !v.hasGyro || !v.hasMag) {
        ++m_stats.wrongSensors;
        return;
    }
    if (s.sessionTimeS <= m_lastMargS) {
        ++m_stats.nonIncreasing;
        return;
    }
    m_lastMargS = s.sessionTimeS;
    ++m_stats.shoulderMarg;
    emit shoulderMargSample(core::MargSample{s.sessionTimeS, vec(v.accMPerS2), vec(v.gyrRadPerS), vec(v.magUT)});
}

void LiveDeviceSource::onRobot(const RobotPoseSample& s) {
    if (!m_running) return;
    if (s.sessionTimeS <= m_lastRobotS) {
        ++m_stats.nonIncreasing;
        return;
    }
    m_lastRobotS = s.sessionTimeS;
    ++m_stats.robot;
    core::RobotSample r;
    r.t = s.sessionTimeS;
    r.p_r_ee = vec(s.p_r_ee);
    r.q_r_ee = Eigen::Quaterniond(s.q_r_ee[0], s.q_r_ee[1], s.q_r_ee[2], s.q_r_ee[3]).normalized();
    emit robotSample(r);
}

}  // namespace armrehab::devices
