// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/shimmer/shimmer_emulator_pty.h"

#include <QFile>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <stdexcept>
#include <termios.h>
#include <unistd.h>

namespace armrehab::devices::shimmer {

ShimmerEmulatorPty::ShimmerEmulatorPty(ShimmerEmulator& emulator, double speed, QObject* parent)
    : QObject(parent), m_emulator(emulator), m_speed(speed > 0 ? speed : 1.0) {
    m_tick.setInterval(2);
    m_tick.setTimerType(Qt::PreciseTimer);
    connect(&m_tick, &QTimer::timeout, this, &ShimmerEmulatorPty::onTick);
}

ShimmerEmulatorPty::~ShimmerEmulatorPty() {
    // The host's read counter is not asked on the way out: the host (a driver
    // declared after the emulator, or a device manager) may be gone already
    // (UBSan: a member call on a destroyed ShimmerDriver), and nothing is
    // counted once the link is torn down for good.
    m_readCounter = nullptr;
    closePty();
    if (!m_linkPath.isEmpty()) QFile::remove(m_linkPath);
}

double ShimmerEmulatorPty::trueTimeS() const {
    if (m_emulatedClock) return m_emulatedClock->nowS();
    return m_clock.isValid() ? static_cast<double>(m_clock.nsecsElapsed()) * 1e-9 * m_speed : 0.0;
}

void ShimmerEmulatorPty::setClock(EmulatedClock* clock) {
    m_emulatedClock = clock;
    if (clock) {
        clock->attach([this] { return hostHasUnread(); }, [this](double now) { service(now); },
                      [this] {
                          double due = m_emulator.nextPacketTrueTimeS();
                          if (!m_up.empty()) due = std::min(due, m_up.front().dueS);
                          if (!m_down.empty()) due = std::min(due, m_down.front().dueS);
                          if (m_reconnectAtS >= 0) due = std::min(due, m_reconnectAtS);
                          return due;
                      });
    }
}

void ShimmerEmulatorPty::setHostReadCounter(std::function<std::uint64_t()> bytesRead) {
    m_readCounter = std::move(bytesRead);
    if (m_readCounter) m_readBase = m_readCounter() - m_written;
}

bool ShimmerEmulatorPty::hostHasUnread() const {
    if (m_slave < 0) return false;
    if (m_readCounter) return m_readCounter() - m_readBase < m_written;
    int n = 0;
    return ::ioctl(m_slave, FIONREAD, &n) == 0 && n > 0;
}

void ShimmerEmulatorPty::open(const QString& linkPath) {
    m_linkPath = linkPath;
    m_clock.start();
    openPty();
    if (!m_emulatedClock) m_tick.start();
}

void ShimmerEmulatorPty::openPty() {
    int master = -1, slave = -1;
    char name[256] = {};
    if (::openpty(&master, &slave, name, nullptr, nullptr) != 0) {
        throw std::runtime_error(std::string("openpty failed: ") + std::strerror(errno));
    }
    termios tio{};
    ::tcgetattr(slave, &tio);
    ::cfmakeraw(&tio);  // no echo, no CR/LF translation: the protocol is binary
    ::tcsetattr(slave, TCSANOW, &tio);
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    m_master = master;
    m_slave = slave;  // kept open so the pty survives until a host opens it
    m_slavePath = QString::fromLocal8Bit(name);
    if (!m_linkPath.isEmpty()) {
        QFile::remove(m_linkPath);
        if (!QFile::link(m_slavePath, m_linkPath)) {
            throw std::runtime_error("cannot create the symlink " + m_linkPath.toStdString());
        }
    }
    m_readNotifier = std::make_unique<QSocketNotifier>(m_master, QSocketNotifier::Read);
    connect(m_readNotifier.get(), &QSocketNotifier::activated, this, &ShimmerEmulatorPty::onReadable);
    m_writeNotifier = std::make_unique<QSocketNotifier>(m_master, QSocketNotifier::Write);
    m_writeNotifier->setEnabled(false);
    connect(m_writeNotifier.get(), &QSocketNotifier::activated, this, &ShimmerEmulatorPty::flushOut);
}

void ShimmerEmulatorPty::closePty() {
    m_readNotifier.reset();
    m_writeNotifier.reset();
    if (m_master >= 0) ::close(m_master);
    if (m_slave >= 0) ::close(m_slave);
    m_master = m_slave = -1;
    m_out.clear();
    m_up.clear();
    m_down.clear();  // bytes in flight are lost with the link, as on RFCOMM
    if (m_readCounter) m_readBase = m_readCounter() - m_written;  // and count as read
}

void ShimmerEmulatorPty::disconnectFor(double trueSeconds) {
    if (m_master < 0) return;
    closePty();
    // The unit is gone: so is its device path. The old /dev/pts/N is free for
    // the kernel to give to another process's pty, and a host retrying the
    // link would otherwise reach a different emulator (seen under ctest -j2:
    // two reconnect tests talking to each other's units). openPty() links the
    // new pty when the unit returns.
    if (!m_linkPath.isEmpty()) QFile::remove(m_linkPath);
    m_emulator.connectionLost();
    m_reconnectAtS = trueTimeS() + trueSeconds;
    emit disconnected();
}

void ShimmerEmulatorPty::stallFor(double trueSeconds) { m_stallUntilS = trueTimeS() + trueSeconds; }

void ShimmerEmulatorPty::readHost(double now) {
    if (m_master < 0) return;
    std::uint8_t buf[512];
    for (;;) {
        const ssize_t n = ::read(m_master, buf, sizeof buf);
        // EIO: no host has the slave open (our own slave fd keeps it alive); EAGAIN: drained.
        if (n <= 0) break;
        const double due = std::max(m_lastUpDueS, now + m_latency.up());
        m_lastUpDueS = due;
        m_up.push_back({due, std::vector<std::uint8_t>(buf, buf + n)});
    }
}

void ShimmerEmulatorPty::queueDown(double createdS, const std::vector<std::uint8_t>& bytes) {
    if (bytes.empty()) return;
    const double due = std::max(m_lastDownDueS, createdS + m_latency.down());
    m_lastDownDueS = due;
    if (!m_down.empty() && m_down.back().dueS == due) {
        m_down.back().bytes.insert(m_down.back().bytes.end(), bytes.begin(), bytes.end());
    } else {
        m_down.push_back({due, bytes});
    }
}

void ShimmerEmulatorPty::packetsUntil(double t) {
    // Packet by packet, so each leaves at its own sampling instant.
    for (double next = m_emulator.nextPacketTrueTimeS(); next <= t; next = m_emulator.nextPacketTrueTimeS()) {
        queueDown(next, m_emulator.advance(next));
    }
    m_emulator.advance(t);  // the emulator's "now" (LED toggles, START) moves on too
}

void ShimmerEmulatorPty::service(double now) {
    if (m_master < 0) {
        m_emulator.advance(now);  // time passes while disconnected (nothing is streaming)
        if (m_reconnectAtS >= 0 && now >= m_reconnectAtS) {
            m_reconnectAtS = -1.0;
            openPty();
            emit reconnected();
        }
        return;
    }
    readHost(now);
    while (!m_up.empty() && m_up.front().dueS <= now) {
        const Chunk c = std::move(m_up.front());
        m_up.pop_front();
        packetsUntil(c.dueS);  // packets due before the command go first
        queueDown(c.dueS, m_emulator.receive(std::span<const std::uint8_t>(c.bytes)));
    }
    packetsUntil(now);
    while (!m_down.empty() && m_down.front().dueS <= now) {
        m_out.insert(m_out.end(), m_down.front().bytes.begin(), m_down.front().bytes.end());
        m_down.pop_front();
    }
    flushOut();
}

void ShimmerEmulatorPty::onReadable() { service(trueTimeS()); }

void ShimmerEmulatorPty::onTick() { service(trueTimeS()); }

void ShimmerEmulatorPty::flushOut() {
    if (m_master < 0 || m_out.empty()) {
        if (m_writeNotifier) m_writeNotifier->setEnabled(false);
        return;
    }
    if (m_stallUntilS >= 0 && trueTimeS() < m_stallUntilS) return;
    const ssize_t n = ::write(m_master, m_out.data(), m_out.size());
    if (n > 0) {
        m_out.erase(m_out.begin(), m_out.begin() + n);
        m_written += static_cast<std::uint64_t>(n);
    }
    m_writeNotifier->setEnabled(!m_out.empty());
}

}  // namespace armrehab::devices::shimmer
