// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_runner.h"

#include <QDir>
#include <QProcess>
#include <QTemporaryDir>

namespace armrehab::test {

CliResult runCli(const QStringList& args, const QProcessEnvironment& env, int timeoutMs) {
    QProcess process;
    process.setProcessEnvironment(env);
    process.start(QStringLiteral(ARMREHAB_CLI_PATH), args);
    CliResult result;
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

QProcessEnvironment isolatedEnvironment() {
    static QTemporaryDir home;  // one private tree per test process
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("HOME"), home.path());
    env.insert(QStringLiteral("XDG_DATA_HOME"), home.filePath(QStringLiteral("data")));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), home.filePath(QStringLiteral("config")));
    return env;
}

CliResult runCli(const QStringList& args, int timeoutMs) { return runCli(args, isolatedEnvironment(), timeoutMs); }

QString cliPath() { return QStringLiteral(ARMREHAB_CLI_PATH); }

QString sharedDir() { return QStringLiteral(ARMREHAB_SHARED_DIR); }

QString cliTestDataDir() { return QStringLiteral(ARMREHAB_CLI_TEST_DATA_DIR); }

}  // namespace armrehab::test
