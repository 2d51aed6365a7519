// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/accounts/idle_monitor.h"

#include <QCoreApplication>
#include <QEvent>

#include <algorithm>

namespace armrehab::ui {

bool isUserInputEvent(const QEvent* event) {
    switch (event->type()) {
        case QEvent::KeyPress:
        case QEvent::KeyRelease:
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonRelease:
        case QEvent::MouseButtonDblClick:
        case QEvent::MouseMove:
        case QEvent::Wheel:
        case QEvent::TouchBegin:
        case QEvent::TouchUpdate:
        case QEvent::TabletPress:
        case QEvent::TabletMove:
        case QEvent::InputMethod:
            return true;
        default:
            return false;
    }
}

IdleMonitor::IdleMonitor(Clock clock, QObject* parent) : QObject(parent), m_clock(std::move(clock)) {
    if (!m_clock) {
        m_elapsed.start();
        m_clock = [this] { return m_elapsed.elapsed(); };
    }
    m_timer.setInterval(1000);
    connect(&m_timer, &QTimer::timeout, this, &IdleMonitor::check);
    if (QCoreApplication* app = QCoreApplication::instance()) app->installEventFilter(this);
    m_lastActivityMs = m_clock();
}

IdleMonitor::~IdleMonitor() {
    if (QCoreApplication* app = QCoreApplication::instance()) app->removeEventFilter(this);
}

void IdleMonitor::setTimeoutMs(qint64 timeoutMs) {
    m_timeoutMs = std::max<qint64>(1, timeoutMs);
    if (m_timer.interval() > m_timeoutMs) m_timer.setInterval(static_cast<int>(m_timeoutMs));
}

void IdleMonitor::setCheckIntervalMs(int intervalMs) {
    m_timer.setInterval(static_cast<int>(std::clamp<qint64>(intervalMs, 1, m_timeoutMs)));
}

void IdleMonitor::start() {
    m_lastActivityMs = m_clock();
    m_running = true;
    m_timer.start();
}

void IdleMonitor::stop() {
    m_running = false;
    m_timer.stop();
}

void IdleMonitor::noteActivity() {
    m_lastActivityMs = m_clock();
    ++m_activityCount;
}

qint64 IdleMonitor::idleMs() const { return m_clock() - m_lastActivityMs; }

void IdleMonitor::check() {
    if (!m_running) return;
    if (idleMs() >= m_timeoutMs) {
        stop();
        emit idleTimeout();
    }
}

bool IdleMonitor::eventFilter(QObject* watched, QEvent* event) {
    // Every input event reaches the application filter once per receiver it
    // propagates to; counting it more than once only refreshes the same time.
    if (isUserInputEvent(event)) noteActivity();
    return QObject::eventFilter(watched, event);
}

}  // namespace armrehab::ui
