// SPDX-License-Identifier: GPL-3.0-or-later
// `armrehab-cli export`: research exports (CSV, OpenSim .mot/.sto/.trc, FHIR R4).
#include "ui/cli/command.h"

namespace armrehab::cli {

std::vector<Command> exportCommands() {
    return {};
}

}  // namespace armrehab::cli
