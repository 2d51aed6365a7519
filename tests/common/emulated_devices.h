// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The emulated devices of a session, shared by every test that runs the live
// path on them (tests/devices live session and soak, tests/cli record,
// tests/ui main window; offered to tests/ui/calibration): two byte-level
// Shimmer3 emulators on pseudo-terminals (upper arm: accelerometer; shoulder:
// MARG) and the robot simulator on a UDP port bound by the system (port 0, no
// free-port race under ctest -j2), all three replaying one simulated session in
// step from one epoch.
//
// Time: "rig time" is seconds since the epoch (the steady clock, or the
// EmulatedClock when one is given: then the run does not depend on the host's
// load). At rig time r every device plays the original session's time r + t0,
// t0 = the session's first robot sample (the time 0 of session_motion.h), so
// the truth of any recorded instant is one subtraction away: a recording whose
// session clock started at rig time r0 holds at its time t what the original
// holds at t + r0 + t0. `epochMs` (ms since 1970) puts the epoch on the system
// clock too, so a process given the same --epoch-ms (armrehab-cli record) uses
// it as its session clock.
//
// Header-only: any test target that links armrehab_devices can include it.
// GUI thread only (the emulators and the simulator run on its event loop).

#include "core/session/session_data.h"
#include "devices/clock/emulated_clock.h"
#include "devices/robot/replay_path.h"
#include "devices/robot/robot_simulator.h"
#include "devices/shimmer/session_motion.h"
#include "devices/shimmer/shimmer_emulator_pty.h"

#include <QDateTime>
#include <QDir>
#include <QString>

#include <chrono>
#include <memory>
#include <optional>

namespace armrehab::test {

struct EmulatedDevicesParams {
    devices::shimmer::EmulatorParams arm = [] {
        devices::shimmer::EmulatorParams p;
        p.seed = 21;
        return p;
    }();
    /// The shoulder unit is a second-generation board (the other magnetometer).
    devices::shimmer::EmulatorParams shoulder = [] {
        devices::shimmer::EmulatorParams p;
        p.seed = 22;
        p.boardMajor = 7;
        return p;
    }();
    devices::RobotSimParams robot;  ///< port 0: the system picks a free one
    /// Replay the session over and over (the robot's period, session_motion.h).
    bool loop = false;
    /// Run on this clock instead of the steady clock (must outlive the rig; the
    /// rig attaches the emulators to it; start it after the rig is built).
    devices::EmulatedClock* clock = nullptr;
    /// Epoch on the system clock, ms since 1970 (steady clock only); default: now.
    std::optional<qint64> epochMs;
    /// Link latencies (default none).
    devices::LinkLatency armLatency, shoulderLatency;
};

class EmulatedDevices {
public:
    using Steady = std::chrono::steady_clock;

    /// Opens both ptys (symlinks `dir`/arm and `dir`/shoulder) and binds the robot.
    /// @throws std::runtime_error from the pty or the UDP bind.
    EmulatedDevices(const core::SessionData& session, const QString& dir, EmulatedDevicesParams params = {})
        : m_params(std::move(params)),
          m_t0(session.robot.front().t),
          m_armMotion(devices::shimmer::sessionMotion(session, devices::shimmer::MotionRole::UpperArm, m_params.loop)),
          m_shoulderMotion(devices::shimmer::sessionMotion(session, devices::shimmer::MotionRole::Shoulder, m_params.loop)),
          m_robotPath(devices::replayRobotSamples(session.robot, m_params.loop)) {
        // The epoch on both clocks: to the microsecond, not to the system
        // clock's truncated millisecond (up to 1 ms off, ≈ 0.2 mm RMS at the handle).
        const auto sysNow = std::chrono::system_clock::now().time_since_epoch();
        const Steady::time_point now = Steady::now();
        m_epochMs = m_params.epochMs.value_or(std::chrono::duration_cast<std::chrono::milliseconds>(sysNow).count());
        m_epoch = now + std::chrono::duration_cast<Steady::duration>(std::chrono::milliseconds(m_epochMs) - sysNow);
        // A device's own time d (since its open/listen, or the emulated clock's)
        // is rig time d + its offset, read off the device's clock once it runs
        // (issue 11: the robot's clock starts after its UDP bind, which a busy
        // machine held up 5–15 ms: an offset taken before it put the robot's
        // motion that much late against the other streams).
        m_arm = std::make_unique<devices::shimmer::ShimmerEmulator>(
            m_params.arm, [this](double d) { return m_armMotion(d + m_armOffset); });
        m_shoulder = std::make_unique<devices::shimmer::ShimmerEmulator>(
            m_params.shoulder, [this](double d) { return m_shoulderMotion(d + m_shoulderOffset); });
        m_armPty = std::make_unique<devices::shimmer::ShimmerEmulatorPty>(*m_arm, 1.0);
        m_shoulderPty = std::make_unique<devices::shimmer::ShimmerEmulatorPty>(*m_shoulder, 1.0);
        m_armPty->setLatency(m_params.armLatency);
        m_shoulderPty->setLatency(m_params.shoulderLatency);
        m_robot = std::make_unique<devices::RobotSimulator>(m_params.robot,
                                                            [this](double d) { return m_robotPath(d + m_robotOffset); });
        if (m_params.clock != nullptr) {
            m_armPty->setClock(m_params.clock);
            m_shoulderPty->setClock(m_params.clock);
            m_robot->setClock(m_params.clock);
        }
        const QDir d(dir);
        m_armPty->open(d.filePath(QStringLiteral("arm")));
        m_armOffset = deviceOffsetS([this] { return m_armPty->trueTimeS(); });
        m_shoulderPty->open(d.filePath(QStringLiteral("shoulder")));
        m_shoulderOffset = deviceOffsetS([this] { return m_shoulderPty->trueTimeS(); });
        m_robot->listen();
        m_robotOffset = deviceOffsetS([this] { return m_robot->trueTimeS(); });
    }

    /// Rig time now, s (see above).
    [[nodiscard]] double nowS() const {
        if (m_params.clock != nullptr) return m_params.clock->nowS();
        return std::chrono::duration<double>(Steady::now() - m_epoch).count();
    }
    /// The original session's time that the devices play at rig time `rigS`.
    [[nodiscard]] double originalTimeS(double rigS) const { return rigS + m_t0; }
    /// The epoch on the system clock (ms since 1970): --epoch-ms for a process.
    [[nodiscard]] qint64 epochMs() const { return m_epochMs; }

    [[nodiscard]] QString armPath() const { return m_armPty->devicePath(); }
    [[nodiscard]] QString shoulderPath() const { return m_shoulderPty->devicePath(); }
    [[nodiscard]] quint16 robotPort() const { return m_robot->port(); }
    /// "127.0.0.1:PORT", as armrehab-cli record --robot and DeviceSetup take it.
    [[nodiscard]] QString robotAddress() const { return QStringLiteral("127.0.0.1:%1").arg(robotPort()); }

    devices::shimmer::ShimmerEmulator& armEmulator() { return *m_arm; }
    devices::shimmer::ShimmerEmulator& shoulderEmulator() { return *m_shoulder; }
    devices::shimmer::ShimmerEmulatorPty& armPty() { return *m_armPty; }
    devices::shimmer::ShimmerEmulatorPty& shoulderPty() { return *m_shoulderPty; }
    devices::RobotSimulator& robot() { return *m_robot; }

private:
    /// Rig time at which a running device read its own time 0: rig time minus
    /// its time, read back to back (with an emulated clock every device reads
    /// that clock: no offset). The devices run at speed 1 on the steady clock.
    template <class DeviceTime>
    [[nodiscard]] double deviceOffsetS(DeviceTime deviceTimeS) const {
        if (m_params.clock != nullptr) return 0.0;
        const double rig = nowS();
        return rig - deviceTimeS();
    }

    EmulatedDevicesParams m_params;
    double m_t0 = 0.0;
    devices::shimmer::MotionSource m_armMotion, m_shoulderMotion;
    devices::RobotPath m_robotPath;
    qint64 m_epochMs = 0;
    Steady::time_point m_epoch;
    double m_armOffset = 0.0, m_shoulderOffset = 0.0, m_robotOffset = 0.0;
    std::unique_ptr<devices::shimmer::ShimmerEmulator> m_arm, m_shoulder;
    std::unique_ptr<devices::shimmer::ShimmerEmulatorPty> m_armPty, m_shoulderPty;
    std::unique_ptr<devices::RobotSimulator> m_robot;
};

}  // namespace armrehab::test
