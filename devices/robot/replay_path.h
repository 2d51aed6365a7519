// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A robot path that replays robot.csv of a recorded session (linear position,
// spherical-linear orientation between samples), for armrehab-robot-sim.

#include "core/session/session_data.h"
#include "devices/robot/robot_simulator.h"

#include <filesystem>
#include <vector>

namespace armrehab::devices {

/// Reads SESSION_DIR/robot.csv (core's strict reader) and returns a path over
/// t − t_first; after the end it holds the last pose, or loops when `loop`.
/// @throws core::io::FileFormatError naming file, line and problem.
RobotPath replayRobotCsv(const std::filesystem::path& robotCsv, bool loop, double* durationS = nullptr);

/// The same over samples already in memory (a simulated session).
/// @throws std::invalid_argument when `robot` is empty.
RobotPath replayRobotSamples(std::vector<core::RobotSample> robot, bool loop, double* durationS = nullptr);

}  // namespace armrehab::devices
