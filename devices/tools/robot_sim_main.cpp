// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-robot-sim: streams a hand path over the robot link protocol (docs/robot-protocol.md).
#include "devices/tools/robot_sim_app.h"

int main(int argc, char** argv) { return armrehab::devices::runRobotSimApp(argc, argv); }
