// SPDX-License-Identifier: GPL-3.0-or-later
// sessionMotion(): the emulator replays exactly what a session's sensors felt,
// on the robot replay's time base.
#include "devices/robot/replay_path.h"
#include "devices/shimmer/session_motion.h"

#include <gtest/gtest.h>

namespace armrehab::devices::shimmer {
namespace {

core::SessionData tinySession() {
    core::SessionData s;
    for (int i = 0; i <= 100; ++i) {
        const double t = 10.0 + 0.01 * i;  // robot: 10.00 … 11.00 s
        core::RobotSample r;
        r.t = t;
        r.p_r_ee = Eigen::Vector3d(0.1 * i, 0, 0);
        s.robot.push_back(r);
    }
    for (int i = 0; i < 120; ++i) {
        const double t = 9.995 + 0.0097 * i;
        s.armAcc.push_back({t, Eigen::Vector3d(t, 2 * t, -t)});
        s.shoulderMarg.push_back({t + 0.001, Eigen::Vector3d(0, 0, 9.81), Eigen::Vector3d(t, 0, 0), Eigen::Vector3d(0, 20 + t, -40)});
    }
    return s;
}

TEST(SessionMotion, ReplaysTheStreamsOnTheRobotTimeBase) {
    const auto s = tinySession();
    const auto arm = sessionMotion(s, MotionRole::UpperArm, false);
    const auto marg = sessionMotion(s, MotionRole::Shoulder, false);
    // Emulator time 0 is the first robot sample (t = 10 s), as for the robot replay.
    const RobotPath path = replayRobotSamples(s.robot, false);
    for (const double tt : {0.0, 0.123, 0.5, 0.987}) {
        const MotionSample a = arm(tt);
        EXPECT_NEAR(a.accMPerS2[0], 10.0 + tt, 1e-12);  // the streams are linear in t: interpolation is exact
        EXPECT_NEAR(a.accMPerS2[1], 2 * (10.0 + tt), 1e-12);
        EXPECT_EQ(a.gyrRadPerS[0], 0.0);
        const MotionSample m = marg(tt);
        EXPECT_NEAR(m.gyrRadPerS[0], 10.0 + tt - 0.001, 1e-12);  // the MARG's samples are 1 ms later
        EXPECT_NEAR(m.magUT[1], 20.0 + 10.0 + tt - 0.001, 1e-12);
        EXPECT_NEAR(path(tt).p_r_ee[0], 10.0 * tt, 1e-9);
    }
    // Before time 0 the motion holds its time-0 value (as the robot path does), after the streams their last sample.
    EXPECT_NEAR(arm(-5.0).accMPerS2[0], 10.0, 1e-12);
    EXPECT_NEAR(arm(99.0).accMPerS2[0], s.armAcc.back().accMPerS2.x(), 1e-12);
}

TEST(SessionMotion, LoopsWithThePeriodOfTheRobotStream) {
    const auto s = tinySession();
    EXPECT_NEAR(sessionMotionPeriodS(s), 1.0, 1e-12);
    const auto marg = sessionMotion(s, MotionRole::Shoulder, true);
    const RobotPath path = replayRobotSamples(s.robot, true);
    EXPECT_NEAR(marg(2.25).gyrRadPerS[0], marg(0.25).gyrRadPerS[0], 1e-12);
    EXPECT_NEAR(path(2.25).p_r_ee[0], path(0.25).p_r_ee[0], 1e-9);
}

TEST(SessionMotion, RejectsSessionsWithoutTheStream) {
    auto s = tinySession();
    s.armAcc.resize(1);
    try {
        (void)sessionMotion(s, MotionRole::UpperArm, false);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_STREQ(e.what(), "sessionMotion: expected >= 2 samples in arm_acc, got 1");
    }
    s.robot.clear();
    EXPECT_THROW((void)sessionMotion(s, MotionRole::Shoulder, false), std::invalid_argument);
    EXPECT_THROW((void)replayRobotSamples({}, false), std::invalid_argument);
}

}  // namespace
}  // namespace armrehab::devices::shimmer
