// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Command-line front end of the Shimmer3 emulator (armrehab-shimmer-emu).

namespace armrehab::devices {

/// Parses the options, serves the emulator until --duration elapses or a signal; returns the exit code.
int runShimmerEmuApp(int argc, char** argv);

}  // namespace armrehab::devices
