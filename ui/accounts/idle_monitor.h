// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Auto-lock after an idle time. An application-wide event filter notes every
// user input (keys, mouse buttons and movement, wheel, touch, tablet); a
// periodic check compares the time since the last input with the timeout and
// emits idleTimeout() once. No widgets: the window decides what locking means
// (AccountSession::lock() and the log-in dialog in unlock mode).
//
// The clock is injected (milliseconds, monotonic), so tests move time forward
// without waiting; the periodic check is a QTimer whose interval tests may
// shorten, or check() may be called directly.

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <functional>

namespace armrehab::ui {

class IdleMonitor : public QObject {
    Q_OBJECT
public:
    /// Milliseconds from any fixed origin, never decreasing.
    using Clock = std::function<qint64()>;

    /// `clock` defaults to a monotonic QElapsedTimer. The filter is installed
    /// on QCoreApplication::instance() (if any) and removed on destruction.
    explicit IdleMonitor(Clock clock = {}, QObject* parent = nullptr);
    ~IdleMonitor() override;

    /// Idle time before idleTimeout(), ms (> 0). From the settings' minutes.
    void setTimeoutMs(qint64 timeoutMs);
    qint64 timeoutMs() const { return m_timeoutMs; }
    void setTimeoutMinutes(int minutes) { setTimeoutMs(static_cast<qint64>(minutes) * 60'000); }
    /// How often the idle time is checked, ms (default 1 s; at most the timeout).
    void setCheckIntervalMs(int intervalMs);
    int checkIntervalMs() const { return m_timer.interval(); }

    /// Starts (or restarts) watching: the idle time counts from now.
    void start();
    /// Stops watching (while the lock dialog is shown, or logged out).
    void stop();
    bool isRunning() const { return m_running; }

    /// Notes user activity now (the event filter calls it; a feature with
    /// input that does not pass through Qt events, e.g. a foot switch, may too).
    void noteActivity();
    /// Time since the last input, ms.
    qint64 idleMs() const;
    /// Number of input events noted since construction (diagnostics, tests).
    qint64 activityCount() const { return m_activityCount; }

    /// Compares the idle time with the timeout now; emits idleTimeout() and
    /// stops when it is reached. The timer calls it.
    void check();

signals:
    /// Emitted once per start() when the idle time reaches the timeout.
    void idleTimeout();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    Clock m_clock;
    QElapsedTimer m_elapsed;
    QTimer m_timer;
    qint64 m_timeoutMs = 10 * 60'000;
    qint64 m_lastActivityMs = 0;
    qint64 m_activityCount = 0;
    bool m_running = false;
};

/// True for the events that count as a person using the application.
bool isUserInputEvent(const QEvent* event);

}  // namespace armrehab::ui
