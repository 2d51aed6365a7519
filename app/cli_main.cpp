// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-cli: batch tools (reconstruct, rom, simulate, db ...).
#include "ui/cli/cli_app.h"

int main(int argc, char** argv) { return armrehab::cli::runCli(argc, argv); }
