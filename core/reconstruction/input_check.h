// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Input sanity at the boundary (issue 9): do the streams read in the units of
// the contract (m/s², rad/s, µT)? A wrong unit passes every format check and
// gives joint errors of tens of degrees with exit 0, so it is caught here,
// from physics that holds in every session:
//  * an accelerometer's mean magnitude is gravity, 9.81 m/s² (the arm moves
//    slowly): ≈ 1 means g, ≈ 1000 means mg;
//  * a shoulder MARG turns at most a few rad/s (hand carry, turning it by
//    hand): readings above 12 for more than 0.3 s in total, or any above 35
//    (the 2000 °/s range of the sensor), mean °/s;
//  * the Earth's field is 20–70 µT: ≈ 0.2–0.7 means gauss, ≈ 20 000–70 000 nT.
//
// StreamInputChecker takes samples one by one in constant memory and time
// (the live path feeds it; it never throws); checkSessionInput() runs it over
// a recorded session. Problems that name a likely unit are "refusals" (the CLI
// stops unless --force); an implausible magnitude without a likely unit is a
// warning.

#include "core/session/session_data.h"

#include <cstdint>
#include <string>
#include <vector>

namespace armrehab::core {

using InputFlags = std::uint32_t;
enum InputFlag : InputFlags {
    kInputOk = 0,
    kInputArmAccUnit = 1U << 0,       ///< arm_acc.csv in g or mg
    kInputMargAccUnit = 1U << 1,      ///< shoulder MARG accelerometer in g or mg
    kInputGyroUnit = 1U << 2,         ///< gyroscope in °/s
    kInputMagUnit = 1U << 3,          ///< magnetometer in gauss or nT
    kInputArmAccImplausible = 1U << 4,  ///< mean magnitude far from gravity, no likely unit
    kInputMargAccImplausible = 1U << 5,
    kInputMagImplausible = 1U << 6,     ///< field outside 20–70 µT, no likely unit (a magnet?)
};
/// Flags that make a recording unusable as it stands (a wrong unit).
inline constexpr InputFlags kInputRefusalFlags = kInputArmAccUnit | kInputMargAccUnit | kInputGyroUnit | kInputMagUnit;

struct InputProblem {
    InputFlag flag = kInputOk;
    std::string file;        ///< "arm_acc.csv" or "shoulder_marg.csv"
    std::string quantity;    ///< "accelerometer", "gyroscope", "magnetometer"
    double observed = 0.0;   ///< the statistic that decided (mean magnitude, peak rate)
    std::string likelyUnit;  ///< "g", "mg", "deg/s", "gauss", "nT"; empty for a warning
    std::string message;     ///< "arm_acc.csv: expected …, got …: likely …; fix: …"
    [[nodiscard]] bool refusal() const { return (flag & kInputRefusalFlags) != 0; }
};

class StreamInputChecker {
public:
    void addArmAcc(const AccSample& s);
    void addShoulderMarg(const MargSample& s);

    /// Problems found so far (each is decided once enough samples have arrived:
    /// 1 s worth for magnitudes; rates as soon as they are seen).
    [[nodiscard]] InputFlags flags() const;
    [[nodiscard]] std::vector<InputProblem> problems() const;

private:
    struct Magnitude {
        double sum = 0.0;
        std::size_t n = 0;
        double tFirst = 0.0;
        double tLast = 0.0;
        void add(double t, double v);
        [[nodiscard]] bool decided() const { return n >= 50 && tLast - tFirst >= 1.0; }
        [[nodiscard]] double mean() const { return n > 0 ? sum / static_cast<double>(n) : 0.0; }
    };
    Magnitude m_armAcc, m_margAcc, m_mag;
    double m_gyroFastS = 0.0;   ///< time with |ω| > 12
    double m_gyroPeak = 0.0;
    double m_lastMargT = 0.0;
    bool m_haveMarg = false;
};

struct InputCheckResult {
    InputFlags flags = kInputOk;
    std::vector<InputProblem> problems;
    [[nodiscard]] bool refused() const { return (flags & kInputRefusalFlags) != 0; }
};

/// Runs StreamInputChecker over a whole session.
InputCheckResult checkSessionInput(const SessionData& session);

}  // namespace armrehab::core
