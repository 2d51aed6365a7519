// SPDX-License-Identifier: GPL-3.0-or-later
// Command group: db ... (none registered yet).
#include "ui/cli/command.h"

namespace armrehab::cli {

std::vector<Command> dbCommands() { return {}; }

}  // namespace armrehab::cli
