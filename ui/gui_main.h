// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace armrehab::ui {

/// The whole start-up of the `armrehab` application (app/main.cpp only calls
/// this). Options: --help, --version, --platform NAME (Qt platform plug-in,
/// e.g. "offscreen" for headless runs), --database FILE, --language en|es,
/// --quit-after MS and --screenshot FILE (automation). Returns the exit code:
/// 0 normal, 1 start-up failure (message on stderr and in the log), 2 bad arguments.
int runGuiApplication(int argc, char** argv);

}  // namespace armrehab::ui
