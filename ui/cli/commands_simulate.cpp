// SPDX-License-Identifier: GPL-3.0-or-later
// Command group: simulate (none registered yet).
#include "ui/cli/command.h"

namespace armrehab::cli {

std::vector<Command> simulateCommands() { return {}; }

}  // namespace armrehab::cli
