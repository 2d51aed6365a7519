// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/reconstruction/input_check.h"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace armrehab::core {
namespace {

constexpr double kGravity = 9.81;
constexpr double kFastRate = 12.0;     ///< rad/s: no hand turns a sensor this fast for long
constexpr double kFastLimitS = 0.3;
constexpr double kRangeLimit = 35.0;   ///< rad/s: 2000 °/s, the sensor's largest range

std::string fmt(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 4);
    return std::string(buf, r.ptr);
}

void accProblem(std::vector<InputProblem>& out, double mean, const char* file, InputFlag unitFlag,
                InputFlag implausibleFlag) {
    if (mean >= 7.5 && mean <= 12.5) return;
    InputProblem p;
    p.file = file;
    p.quantity = "accelerometer";
    p.observed = mean;
    const std::string head = std::string(file) + ": expected the accelerometer in m/s^2 (mean magnitude about 9.81), got " +
                             fmt(mean);
    if (mean >= 0.75 && mean <= 1.3) {
        p.flag = unitFlag;
        p.likelyUnit = "g";
        p.message = head + ": likely in g; fix: multiply ax, ay, az by 9.81 (or pass --force to go on)";
    } else if (mean >= 750.0 && mean <= 1300.0) {
        p.flag = unitFlag;
        p.likelyUnit = "mg";
        p.message = head + ": likely in mg; fix: multiply ax, ay, az by 0.00981 (or pass --force to go on)";
    } else {
        p.flag = implausibleFlag;
        p.message = head + ": not gravity in any usual unit (sensor fault or wrong columns?)";
    }
    out.push_back(p);
}

}  // namespace

void StreamInputChecker::Magnitude::add(double t, double v) {
    if (!std::isfinite(v)) return;
    if (n == 0) tFirst = t;
    tLast = t;
    sum += v;
    ++n;
}

void StreamInputChecker::addArmAcc(const AccSample& s) { m_armAcc.add(s.t, s.accMPerS2.norm()); }

void StreamInputChecker::addShoulderMarg(const MargSample& s) {
    m_margAcc.add(s.t, s.accMPerS2.norm());
    m_mag.add(s.t, s.magUT.norm());
    const double rate = s.gyrRadPerS.norm();
    if (std::isfinite(rate)) {
        const double dt = m_haveMarg ? std::clamp(s.t - m_lastMargT, 0.0, 0.1) : 0.0;
        if (rate > kFastRate) m_gyroFastS += dt;
        m_gyroPeak = std::max(m_gyroPeak, rate);
    }
    m_lastMargT = s.t;
    m_haveMarg = true;
}

std::vector<InputProblem> StreamInputChecker::problems() const {
    std::vector<InputProblem> out;
    if (m_armAcc.decided()) accProblem(out, m_armAcc.mean(), "arm_acc.csv", kInputArmAccUnit, kInputArmAccImplausible);
    if (m_margAcc.decided()) {
        accProblem(out, m_margAcc.mean(), "shoulder_marg.csv", kInputMargAccUnit, kInputMargAccImplausible);
    }
    if (m_gyroFastS >= kFastLimitS || m_gyroPeak > kRangeLimit) {
        InputProblem p;
        p.flag = kInputGyroUnit;
        p.file = "shoulder_marg.csv";
        p.quantity = "gyroscope";
        p.observed = m_gyroPeak;
        p.likelyUnit = "deg/s";
        p.message = "shoulder_marg.csv: expected the gyroscope in rad/s (a hand turns a sensor at a few rad/s), got " +
                    fmt(m_gyroFastS) + " s above " + fmt(kFastRate) + " and a peak of " + fmt(m_gyroPeak) +
                    ": likely in deg/s; fix: multiply gx, gy, gz by 0.0174533 (pi/180) (or pass --force to go on)";
        out.push_back(p);
    }
    if (m_mag.decided()) {
        const double mean = m_mag.mean();
        if (!(mean >= 20.0 && mean <= 70.0)) {
            InputProblem p;
            p.file = "shoulder_marg.csv";
            p.quantity = "magnetometer";
            p.observed = mean;
            const std::string head =
                "shoulder_marg.csv: expected the magnetometer in uT (the Earth's field is 20-70 uT), got a mean of " +
                fmt(mean);
            if (mean >= 0.15 && mean <= 0.8) {
                p.flag = kInputMagUnit;
                p.likelyUnit = "gauss";
                p.message = head + ": likely in gauss; fix: multiply mx, my, mz by 100 (or pass --force to go on)";
            } else if (mean >= 15000.0 && mean <= 80000.0) {
                p.flag = kInputMagUnit;
                p.likelyUnit = "nT";
                p.message = head + ": likely in nT; fix: multiply mx, my, mz by 0.001 (or pass --force to go on)";
            } else {
                p.flag = kInputMagImplausible;
                p.message = head + ": not the Earth's field in any usual unit (a magnet or metal near the sensor?)";
            }
            out.push_back(p);
        }
    }
    return out;
}

InputFlags StreamInputChecker::flags() const {
    InputFlags f = kInputOk;
    for (const InputProblem& p : problems()) f |= p.flag;
    return f;
}

InputCheckResult checkSessionInput(const SessionData& session) {
    StreamInputChecker c;
    for (const AccSample& s : session.armAcc) c.addArmAcc(s);
    for (const MargSample& s : session.shoulderMarg) c.addShoulderMarg(s);
    InputCheckResult r;
    r.problems = c.problems();
    for (const InputProblem& p : r.problems) r.flags |= p.flag;
    return r;
}

}  // namespace armrehab::core
