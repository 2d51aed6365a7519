// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-shimmer-emu: a Shimmer3 on a pseudo-terminal (docs/devices.md).
#include "devices/tools/shimmer_emu_app.h"

int main(int argc, char** argv) { return armrehab::devices::runShimmerEmuApp(argc, argv); }
