// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Runs armrehab-cli as a child process for the CLI test fragments.

#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

namespace armrehab::test {

struct CliResult {
    int exitCode = -1;  ///< -1 when the process crashed or timed out
    bool crashed = false;
    QString out;
    QString err;
};

/// Runs `armrehab-cli args...` with `env` (default: a copy of this process's
/// environment with HOME and XDG folders moved to a private temporary tree, so
/// a test never touches the user's data), waiting at most `timeoutMs`.
CliResult runCli(const QStringList& args, int timeoutMs = 120000);
CliResult runCli(const QStringList& args, const QProcessEnvironment& env, int timeoutMs = 120000);

/// This process's environment with HOME and the XDG folders in a private temporary tree.
QProcessEnvironment isolatedEnvironment();
/// Path of the armrehab-cli executable under test.
QString cliPath();

/// Path of the shared materials folder (paper, specs, BROAD data).
QString sharedDir();
/// Path of tests/cli/data.
QString cliTestDataDir();

}  // namespace armrehab::test
