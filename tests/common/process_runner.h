// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One way for every test to run an executable as a user does (armrehab,
// armrehab-cli, the device tools): a real process, its exit code and output,
// and an environment whose HOME and XDG folders live in a private temporary
// tree, so a test never reads or writes the user's data. Header-only: any test
// target with Qt Core can include it (tests/cli, tests/ui, tests/db).

#include "wait_for.h"

#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

namespace armrehab::test {

struct ProcessResult {
    int exitCode = -1;     ///< -1 when the process crashed or did not finish
    bool crashed = false;  ///< crashed, was killed or did not finish within the timeout
    QString out;
    QString err;
};

/// This process's environment with HOME, XDG_DATA_HOME and XDG_CONFIG_HOME
/// under `home` (a folder the caller owns, e.g. a QTemporaryDir's path).
inline QProcessEnvironment isolatedEnvironment(const QString& home) {
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("HOME"), home);
    env.insert(QStringLiteral("XDG_DATA_HOME"), home + QStringLiteral("/data"));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), home + QStringLiteral("/config"));
    return env;
}

/// Runs `program args...` with `env` to completion. `timeoutMs` is a hang
/// detector (the process is killed and reported crashed), not a speed bound.
inline ProcessResult runProcess(const QString& program, const QStringList& args, const QProcessEnvironment& env,
                                int timeoutMs = 120000) {
    QProcess process;
    process.setProcessEnvironment(env);
    process.start(program, args);
    ProcessResult result;
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished();
        result.crashed = true;
    }
    result.crashed = result.crashed || process.exitStatus() != QProcess::NormalExit;
    result.exitCode = result.crashed ? -1 : process.exitCode();
    result.out = QString::fromUtf8(process.readAllStandardOutput());
    result.err = QString::fromUtf8(process.readAllStandardError());
    return result;
}

/// runProcess() that keeps this process's event loop running while the child
/// runs, so that devices emulated in this process (tests/common/emulated_devices.h)
/// keep serving it. `timeoutMs` is a hang detector.
inline ProcessResult runProcessServing(const QString& program, const QStringList& args, const QProcessEnvironment& env,
                                       int timeoutMs = 120000) {
    QProcess process;
    process.setProcessEnvironment(env);
    process.start(program, args);
    ProcessResult result;
    const bool done = waitFor([&] { return process.state() == QProcess::NotRunning; }, timeoutMs, 5);
    if (!done) {
        process.kill();
        process.waitForFinished();
        result.crashed = true;
    }
    result.crashed = result.crashed || process.exitStatus() != QProcess::NormalExit || process.error() == QProcess::FailedToStart;
    result.exitCode = result.crashed ? -1 : process.exitCode();
    result.out = QString::fromUtf8(process.readAllStandardOutput());
    result.err = QString::fromUtf8(process.readAllStandardError());
    return result;
}

}  // namespace armrehab::test
