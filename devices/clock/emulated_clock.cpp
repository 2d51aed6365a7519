// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/clock/emulated_clock.h"

#include <algorithm>

namespace armrehab::devices {

EmulatedClock::EmulatedClock(double speed, double stepS, QObject* parent)
    : QObject(parent), m_speed(speed > 0 ? speed : 1.0), m_stepS(stepS > 0 ? stepS : 0.0005) {
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &EmulatedClock::onTick);
}

void EmulatedClock::attach(std::function<bool()> hostHasUnread, std::function<void(double)> service,
                           std::function<double()> nextDueS) {
    if (hostHasUnread) m_holdsFn.push_back(std::move(hostHasUnread));
    if (service) m_services.push_back(std::move(service));
    if (nextDueS) m_nextDue.push_back(std::move(nextDueS));
}

void EmulatedClock::addHold(std::function<bool()> hostHasUnread) { m_holdsFn.push_back(std::move(hostHasUnread)); }

void EmulatedClock::start() {
    m_wall.start();
    m_timer.start(0);
}

void EmulatedClock::stop() { m_timer.stop(); }

bool EmulatedClock::held() const {
    return std::any_of(m_holdsFn.begin(), m_holdsFn.end(), [](const auto& f) { return f(); });
}

void EmulatedClock::onTick() {
    const double target = static_cast<double>(m_wall.nsecsElapsed()) * 1e-9 * m_speed;
    // A bounded number of steps per event-loop turn, and none while the host still
    // has to read: it reads (and stamps) in the next turn, at the same emulated time.
    // Each step first serves the emulators at the time the clock shows (what the
    // host wrote since is stamped with the instant it was written: the clock has
    // not moved since), then advances.
    for (int i = 0; i < 64 && m_nowS < target; ++i) {
        if (held()) {
            ++m_holds;
            break;
        }
        for (const auto& s : m_services) s(m_nowS);
        if (held()) break;  // delivered now: the host reads it at this instant
        double next = std::min(m_nowS + m_stepS, target);
        for (const auto& d : m_nextDue) {
            const double due = d();
            if (due > m_nowS && due < next) next = due;
        }
        m_nowS = next;
        ++m_steps;
    }
    // Caught up: wait for wall time; behind: come back at the next turn of the loop.
    m_timer.setInterval(m_nowS < target ? 0 : 1);
}

}  // namespace armrehab::devices
