// SPDX-License-Identifier: GPL-3.0-or-later
// Command group: reconstruct, rom (none registered yet).
#include "ui/cli/command.h"

namespace armrehab::cli {

std::vector<Command> reconstructCommands() { return {}; }

}  // namespace armrehab::cli
