// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Waiting for a condition in a test, shared by every test folder: runs the Qt
// event loop (when there is one) until `done()` holds. The timeout is a hang
// detector, never a bound on the behaviour: a test asserts on what happened
// (counts, values), and a slow machine only makes it take longer.
// `pollMs` spaces the checks when `done` is costly (e.g. reads files another
// process writes); 0 checks as often as the event loop allows.
// ARMREHAB_TEST_TIMEOUT_SCALE (a factor ≥ 1, set by scripts/sanitizers.sh)
// stretches every timeout for instrumented builds, where the virtual patient's
// simulation alone runs tens of times slower.

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

#include <algorithm>
#include <cstdlib>
#include <functional>

namespace armrehab::test {

/// The factor of ARMREHAB_TEST_TIMEOUT_SCALE (1 when unset or not a number ≥ 1).
inline double timeoutScale() {
    const char* v = std::getenv("ARMREHAB_TEST_TIMEOUT_SCALE");
    const double f = v != nullptr ? std::atof(v) : 1.0;
    return f >= 1.0 ? f : 1.0;
}

/// `timeoutMs` stretched by timeoutScale(): for waits that go through Qt's own
/// helpers (QTRY_VERIFY_WITH_TIMEOUT, QTest::qWaitFor) instead of waitFor().
inline int scaledTimeoutMs(int timeoutMs) {
    return static_cast<int>(std::min(2.0e9, timeoutMs * timeoutScale()));
}

inline bool waitFor(const std::function<bool()>& done, int timeoutMs, int pollMs = 0) {
    timeoutMs = scaledTimeoutMs(timeoutMs);
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > timeoutMs) return false;
        if (QCoreApplication::instance() != nullptr) QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        if (pollMs > 0) {
            QThread::msleep(static_cast<unsigned long>(pollMs));
        } else {
            QThread::usleep(200);
        }
    }
    return true;
}

}  // namespace armrehab::test
