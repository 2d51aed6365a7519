// SPDX-License-Identifier: GPL-3.0-or-later
// Command group: orient (none registered yet).
#include "ui/cli/command.h"

namespace armrehab::cli {

std::vector<Command> orientCommands() { return {}; }

}  // namespace armrehab::cli
