// SPDX-License-Identifier: GPL-3.0-or-later
#include "cli_runner.h"

#include "../common/process_runner.h"

#include <QDir>
#include <QTemporaryDir>

namespace armrehab::test {

CliResult runCli(const QStringList& args, const QProcessEnvironment& env, int timeoutMs) {
    const ProcessResult r = runProcess(QStringLiteral(ARMREHAB_CLI_PATH), args, env, timeoutMs);
    return {r.exitCode, r.crashed, r.out, r.err};
}

QProcessEnvironment isolatedEnvironment() {
    static QTemporaryDir home;  // one private tree per test process
    return armrehab::test::isolatedEnvironment(home.path());
}

CliResult runCli(const QStringList& args, int timeoutMs) { return runCli(args, isolatedEnvironment(), timeoutMs); }

QString cliPath() { return QStringLiteral(ARMREHAB_CLI_PATH); }

QString sharedDir() { return QStringLiteral(ARMREHAB_SHARED_DIR); }

QString cliTestDataDir() { return QStringLiteral(ARMREHAB_CLI_TEST_DATA_DIR); }

}  // namespace armrehab::test
