// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace armrehab::cli {

/// Entry point of `armrehab-cli` (app/cli_main.cpp only calls this).
/// Returns the process exit code (0 ok, 1 input/runtime error, 2 usage error).
int runCli(int argc, char** argv);

}  // namespace armrehab::cli
