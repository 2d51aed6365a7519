// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Command-line front end of the robot simulator (armrehab-robot-sim).

namespace armrehab::devices {

int runRobotSimApp(int argc, char** argv);

}  // namespace armrehab::devices
