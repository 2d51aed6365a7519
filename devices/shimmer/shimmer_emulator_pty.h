// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Serves a ShimmerEmulator on a pseudo-terminal, so a driver opens it exactly
// like a bound RFCOMM device (/dev/rfcomm0) with QSerialPort.
//
// The emulator's true time runs `speed` times faster than the wall clock (an
// accelerated clock lets a 60 s stream run in a few seconds). A stable symlink
// (`linkPath`) points at the current pty slave; `disconnectFor()` closes the pty
// (the host sees a hang-up, like an RFCOMM drop), and after the outage a new pty
// appears behind the same symlink. Lives in the thread that created it.
//
// Latency (setLatency): every data packet leaves the device at its sampling
// instant and reaches the pty a down-link delay later; a command written by the
// host reaches the emulator an up-link delay after the emulator read it, and
// is then executed (packets sampled up to that instant are already queued
// before its reply, as in the firmware's TX buffer); the reply takes a
// down-link delay. The byte stream stays in order (a message waits behind the
// one before it). With an EmulatedClock (setClock) true time is that clock's
// and the clock steps the emulator; the pty counts as unread by the host while
// the slave side has bytes waiting, so nothing steps until the host has read.

#include "devices/clock/emulated_clock.h"
#include "devices/shimmer/shimmer_emulator.h"

#include <QElapsedTimer>
#include <QObject>
#include <QSocketNotifier>
#include <QString>
#include <QTimer>

#include <deque>
#include <functional>
#include <memory>

namespace armrehab::devices::shimmer {

class ShimmerEmulatorPty : public QObject {
    Q_OBJECT
public:
    /// @param speed true-time seconds per wall-clock second (> 0).
    ShimmerEmulatorPty(ShimmerEmulator& emulator, double speed = 1.0, QObject* parent = nullptr);
    ~ShimmerEmulatorPty() override;

    /// Opens the pty; `linkPath` (optional) becomes a symlink to the slave.
    /// @throws std::runtime_error naming the failing call.
    void open(const QString& linkPath = {});
    /// Path a host should open: the symlink if given, else the slave device.
    [[nodiscard]] QString devicePath() const { return m_linkPath.isEmpty() ? m_slavePath : m_linkPath; }
    /// Emulator true time now, seconds.
    [[nodiscard]] double trueTimeS() const;
    /// Drops the link for `trueSeconds` of emulator time, then offers a new pty.
    void disconnectFor(double trueSeconds);
    /// Holds back all output for `trueSeconds` (a Bluetooth stall); it then arrives in a burst.
    void stallFor(double trueSeconds);
    /// Latency of the emulated link from now on (default: none).
    void setLatency(const LinkLatency& latency) { m_latency = LatencySampler(latency); }
    /// Runs on `clock` instead of wall time × speed (call before open()). The clock
    /// must outlive this object.
    void setClock(EmulatedClock* clock);
    /// True while the host has not read every byte already delivered to the pty.
    /// Without a read counter: bytes wait in the slave's input queue (the kernel
    /// moves pty bytes to it asynchronously, so right after a write this can still
    /// say no); with one (setHostReadCounter): the host's count of bytes read is
    /// behind the bytes written — exact.
    [[nodiscard]] bool hostHasUnread() const;
    /// The host's running count of bytes read from this pty (e.g. ShimmerDriver::bytesRead).
    void setHostReadCounter(std::function<std::uint64_t()> bytesRead);
    [[nodiscard]] std::uint64_t bytesWritten() const { return m_written; }
    [[nodiscard]] bool connected() const { return m_master >= 0; }
    [[nodiscard]] ShimmerEmulator& emulator() { return m_emulator; }

signals:
    void disconnected();
    void reconnected();

private:
    void openPty();
    void closePty();
    void onReadable();
    void onTick();
    void flushOut();
    void service(double now);
    void readHost(double now);
    void queueDown(double createdS, const std::vector<std::uint8_t>& bytes);
    void packetsUntil(double t);
    struct Chunk {
        double dueS;
        std::vector<std::uint8_t> bytes;
    };

    ShimmerEmulator& m_emulator;
    double m_speed;
    QElapsedTimer m_clock;
    QTimer m_tick;
    QString m_linkPath;
    QString m_slavePath;
    int m_master = -1;
    int m_slave = -1;
    std::unique_ptr<QSocketNotifier> m_readNotifier;
    std::unique_ptr<QSocketNotifier> m_writeNotifier;
    std::vector<std::uint8_t> m_out;
    std::deque<Chunk> m_up, m_down;
    double m_lastUpDueS = -1e300, m_lastDownDueS = -1e300;
    LatencySampler m_latency;
    EmulatedClock* m_emulatedClock = nullptr;
    std::function<std::uint64_t()> m_readCounter;
    std::uint64_t m_written = 0, m_readBase = 0;
    double m_reconnectAtS = -1.0;
    double m_stallUntilS = -1.0;
};

}  // namespace armrehab::devices::shimmer
