// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Waiting for a condition in a test, shared by every test folder: runs the Qt
// event loop (when there is one) until `done()` holds. The timeout is a hang
// detector, never a bound on the behaviour: a test asserts on what happened
// (counts, values), and a slow machine only makes it take longer.
// `pollMs` spaces the checks when `done` is costly (e.g. reads files another
// process writes); 0 checks as often as the event loop allows.

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

#include <functional>

namespace armrehab::test {

inline bool waitFor(const std::function<bool()>& done, int timeoutMs, int pollMs = 0) {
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
