// SPDX-License-Identifier: GPL-3.0-or-later
// Command group: shimmer-decode (none registered yet).
#include "ui/cli/command.h"

namespace armrehab::cli {

std::vector<Command> deviceCommands() { return {}; }

}  // namespace armrehab::cli
