// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The emulator's motion taken from a session (a recording or the virtual
// patient): what the upper-arm accelerometer or the shoulder MARG of that
// session felt, as a MotionSource for ShimmerEmulator.
//
// Time base: the emulator's true time 0 is the session's first robot sample,
// exactly as replayRobotCsv() does for the robot simulator, so an emulator and
// armrehab-robot-sim started at the same instant (or given the same epoch)
// replay one physically consistent session. Between samples the streams are
// interpolated linearly; with `loop` the session repeats with the period of
// robot.csv (as the robot simulator loops), otherwise the first and last
// samples are held.

#include "core/session/session_data.h"
#include "devices/shimmer/shimmer_emulator.h"

namespace armrehab::devices::shimmer {

enum class MotionRole : std::uint8_t {
    UpperArm,  ///< arm_acc.csv (gyroscope and magnetometer read zero)
    Shoulder   ///< shoulder_marg.csv
};

/// @throws std::invalid_argument when the session has no robot samples or no
///         samples of the role's stream ("expected ≥ 2 samples in arm_acc, got 0").
MotionSource sessionMotion(const core::SessionData& session, MotionRole role, bool loop);

/// Duration of the loop period used by sessionMotion(): last − first robot time, s.
double sessionMotionPeriodS(const core::SessionData& session);

}  // namespace armrehab::devices::shimmer
