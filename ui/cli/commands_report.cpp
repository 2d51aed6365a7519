// SPDX-License-Identifier: GPL-3.0-or-later
// `armrehab-cli report`: the printed progress report (PDF).
#include "ui/cli/command.h"

namespace armrehab::cli {

std::vector<Command> reportCommands() {
    return {};
}

}  // namespace armrehab::cli
