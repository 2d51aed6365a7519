// SPDX-License-Identifier: GPL-3.0-or-later
// Input sanity (issue 9): a simulated session in the contract's units passes;
// the same session with one stream in g, mg, °/s, gauss or nT is refused with
// a message that names the file, the likely unit and the fix; the streaming
// checker of the live path sees the same, sample by sample.
#include "core/reconstruction/input_check.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include <gtest/gtest.h>

namespace armrehab::core {
namespace {

const SessionData& session() {
    static const SessionData s = [] {
        sim::Scenario sc = sim::parseScenario(io::parseJson(R"({
          "seed": 4,
          "timeline": { "dock_s": 2, "carry_s": 3, "settle_s": 1, "reference_s": 2 },
          "exercise": { "movements": 3, "tail_s": 0.5 },
          "arm_acc": { "noise_mps2": 0.02 },
          "shoulder_marg": { "gyr_noise_radps": 0.002, "mag_noise_uT": 0.3, "gyr_bias_radps": [0.01, 0, -0.005] }
        })", "units.json"));
        return sim::simulate(sc).session;
    }();
    return s;
}

bool mentions(const InputCheckResult& r, const std::string& a, const std::string& b, const std::string& c) {
    for (const auto& p : r.problems) {
        if (p.message.find(a) != std::string::npos && p.message.find(b) != std::string::npos &&
            p.message.find(c) != std::string::npos) {
            return true;
        }
    }
    return false;
}

TEST(InputCheck, a_session_in_the_contract_units_passes) {
    const InputCheckResult r = checkSessionInput(session());
    EXPECT_EQ(r.flags, kInputOk);
    EXPECT_TRUE(r.problems.empty()) << r.problems.front().message;
}

TEST(InputCheck, each_wrong_unit_is_refused_with_file_unit_and_fix) {
    {
        SessionData s = session();
        for (auto& a : s.armAcc) a.accMPerS2 /= 9.81;
        const auto r = checkSessionInput(s);
        EXPECT_EQ(r.flags, kInputArmAccUnit);
        EXPECT_TRUE(r.refused());
        EXPECT_TRUE(mentions(r, "arm_acc.csv: expected the accelerometer in m/s^2", "likely in g", "multiply ax, ay, az by 9.81"))
            << r.problems.front().message;
    }
    {
        SessionData s = session();
        for (auto& a : s.shoulderMarg) a.accMPerS2 *= 1000.0 / 9.81;
        const auto r = checkSessionInput(s);
        EXPECT_EQ(r.flags, kInputMargAccUnit);
        EXPECT_TRUE(mentions(r, "shoulder_marg.csv", "likely in mg", "0.00981"));
    }
    {
        SessionData s = session();
        for (auto& a : s.shoulderMarg) a.gyrRadPerS *= 180.0 / M_PI;
        const auto r = checkSessionInput(s);
        EXPECT_EQ(r.flags, kInputGyroUnit);
        EXPECT_TRUE(mentions(r, "shoulder_marg.csv: expected the gyroscope in rad/s", "likely in deg/s", "pi/180"))
            << (r.problems.empty() ? "" : r.problems.front().message);
    }
    {
        SessionData s = session();
        for (auto& a : s.shoulderMarg) a.magUT *= 0.01;
        const auto r = checkSessionInput(s);
        EXPECT_EQ(r.flags, kInputMagUnit);
        EXPECT_TRUE(mentions(r, "shoulder_marg.csv: expected the magnetometer in uT", "likely in gauss", "by 100"));
    }
    {
        SessionData s = session();
        for (auto& a : s.shoulderMarg) a.magUT *= 1000.0;
        const auto r = checkSessionInput(s);
        EXPECT_EQ(r.flags, kInputMagUnit);
        EXPECT_TRUE(mentions(r, "shoulder_marg.csv", "likely in nT", "by 0.001"));
    }
    {
        // A field of 120 µT (a magnet on the strap) is a warning, not a unit.
        SessionData s = session();
        for (auto& a : s.shoulderMarg) a.magUT *= 2.7;
        const auto r = checkSessionInput(s);
        EXPECT_EQ(r.flags, kInputMagImplausible);
        EXPECT_FALSE(r.refused());
    }
}

TEST(InputCheck, the_live_reconstructor_reports_a_wrong_unit_as_flags_without_throwing) {
    SessionData s = session();
    for (auto& a : s.shoulderMarg) a.gyrRadPerS *= 180.0 / M_PI;
    OnlineReconstructor online(s.meta);
    EXPECT_EQ(online.inputFlags(), kInputOk);
    std::size_t im = 0, ia = 0, ir = 0;
    for (double t = 0.1; t < s.robot.back().t; t += 0.1) {
        while (ir < s.robot.size() && s.robot[ir].t <= t) online.addRobot(s.robot[ir++]);
        while (ia < s.armAcc.size() && s.armAcc[ia].t <= t) online.addArmAcc(s.armAcc[ia++]);
        while (im < s.shoulderMarg.size() && s.shoulderMarg[im].t <= t) online.addShoulderMarg(s.shoulderMarg[im++]);
        EXPECT_NO_THROW((void)online.update());
    }
    EXPECT_NE(online.inputFlags() & kInputGyroUnit, 0U);
    ASSERT_FALSE(online.inputProblems().empty());
    EXPECT_EQ(online.inputProblems().front().likelyUnit, "deg/s");
}

}  // namespace
}  // namespace armrehab::core
