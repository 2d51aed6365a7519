// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/reconstruction/session_reconstructor.h"

#include "core/reconstruction/arm_solver.h"
#include "core/reconstruction/local_fit.h"
#include "core/reconstruction/session_mirror.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <span>
#include <sstream>
#include <stdexcept>

namespace armrehab::core {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double medianStep(const std::vector<double>& t) {
    if (t.size() < 2) return 0.01;
    std::vector<double> d(t.size() - 1);
    for (std::size_t i = 1; i < t.size(); ++i) d[i - 1] = t[i] - t[i - 1];
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
    return d[d.size() / 2];
}

/// Where t falls in a sorted time vector, for interpolation.
struct Bracket {
    std::size_t lo = 0;
    std::size_t hi = 0;
    double alpha = 0.0;  ///< weight of hi
    bool valid = false;
};

/// Monotone cursor over a sorted time vector (queries in increasing t).
class Cursor {
public:
    explicit Cursor(const std::vector<double>& times) : m_t(times) {}
    Bracket at(double t, double maxGapS) {
        Bracket b;
        if (m_t.empty() || t < m_t.front() || t > m_t.back()) return b;
        while (m_i + 1 < m_t.size() && m_t[m_i + 1] <= t) ++m_i;
        b.lo = m_i;
        b.hi = std::min(m_i + 1, m_t.size() - 1);
        const double span = m_t[b.hi] - m_t[b.lo];
        if (b.hi == b.lo || span <= 0.0) {
            b.valid = true;
            return b;
        }
        b.alpha = (t - m_t[b.lo]) / span;
        b.valid = span <= maxGapS;
        return b;
    }

private:
    const std::vector<double>& m_t;
    std::size_t m_i = 0;
};

struct MargTrack {
    std::vector<double> t;
    std::vector<Eigen::Quaterniond> q_E_m;
};

MargTrack runMargFilter(const std::vector<MargSample>& samples, const ReconstructionParams& params) {
    MargTrack track;
    track.t.reserve(samples.size());
    for (const auto& s : samples) track.t.push_back(s.t);
    track.q_E_m.reserve(samples.size());
    const double nominalDt = medianStep(track.t);
    ShoulderMargFilter defaultFilter(params.defaultFilter);
    MadgwickFilter::Params mp;
    mp.beta = params.madgwickBeta;
    MadgwickFilter madgwick(mp);
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const double dt = i == 0 ? nominalDt : samples[i].t - samples[i - 1].t;
        const MargSample& s = samples[i];
        if (params.filter == MargFilterKind::Madgwick) {
            madgwick.update(s.gyrRadPerS, s.accMPerS2, s.magUT, dt);
            track.q_E_m.push_back(madgwick.quaternion());
        } else {
            defaultFilter.update(s.gyrRadPerS, s.accMPerS2, s.magUT, dt);
            track.q_E_m.push_back(defaultFilter.quaternion());
        }
    }
    return track;
}

template <typename T, typename Get>
std::vector<T> samplesIn(const std::vector<double>& times, const TimeInterval& interval, Get get) {
    std::vector<T> out;
    for (std::size_t i = 0; i < times.size(); ++i) {
        if (interval.contains(times[i])) out.push_back(get(i));
    }
    return out;
}

[[noreturn]] void missing(const char* what, const TimeInterval& interval) {
    std::ostringstream msg;
    msg << "expected " << what << " samples during [" << interval.tStartS << ", " << interval.tEndS
        << "] s, got none";
    throw std::invalid_argument(msg.str());
}

Calibration calibrateSession(const SessionData& s, const ArmGeometry& nominal, const MargTrack& marg,
                             const std::vector<double>& robotT, const std::vector<double>& accT,
                             bool refineAccMounting) {
    const SessionMeta& m = s.meta;
    CalibrationInputs in;
    // The filter needs time to converge: use the last second of the dock (or all of it).
    TimeInterval dockTail = m.margDock;
    dockTail.tStartS = std::max(m.margDock.tStartS, m.margDock.tEndS - 1.0);
    const auto dockQ =
        samplesIn<Eigen::Quaterniond>(marg.t, dockTail, [&](std::size_t i) { return marg.q_E_m[i]; });
    if (dockQ.empty()) missing("shoulder MARG (dock)", m.margDock);
    in.q_E_m_dock = meanQuaternion(dockQ);
    in.R_r_m_dock = m.R_r_m_dock;

    const auto refQ =
        samplesIn<Eigen::Quaterniond>(marg.t, m.referencePose, [&](std::size_t i) { return marg.q_E_m[i]; });
    if (refQ.empty()) missing("shoulder MARG (reference pose)", m.referencePose);
    in.q_E_m_ref = meanQuaternion(refQ);
    in.R_r_s0_ref = m.R_r_s0_ref;

    const auto refAcc =
        samplesIn<Eigen::Vector3d>(accT, m.referencePose, [&](std::size_t i) { return s.armAcc[i].accMPerS2; });
    if (refAcc.empty()) missing("upper-arm accelerometer (reference pose)", m.referencePose);
    Eigen::Vector3d accSum = Eigen::Vector3d::Zero();
    for (const auto& a : refAcc) accSum += a;
    in.accMeanRef = accSum / static_cast<double>(refAcc.size());

    const auto refRobot =
        samplesIn<const RobotSample*>(robotT, m.referencePose, [&](std::size_t i) { return &s.robot[i]; });
    if (refRobot.empty()) missing("robot (reference pose)", m.referencePose);
    Eigen::Vector3d pSum = Eigen::Vector3d::Zero();
    std::vector<Eigen::Quaterniond> qs;
    for (const RobotSample* r : refRobot) {
        pSum += r->p_r_ee;
        qs.push_back(r->q_r_ee);
    }
    in.T_r_ee_ref.linear() = meanQuaternion(qs).toRotationMatrix();
    in.T_r_ee_ref.translation() = pSum / static_cast<double>(refRobot.size());
    in.refineAccMounting = refineAccMounting;
    return calibrate(nominal, in);
}

/// Per-robot-sample inputs of the closed form.
struct Instant {
    double t = 0.0;
    Eigen::Isometry3d T_r_ee = Eigen::Isometry3d::Identity();
    Eigen::Vector3d spec = Eigen::Vector3d::Zero();    ///< interpolated accelerometer reading
    Eigen::Vector3d a_elbow = Eigen::Vector3d::Zero(); ///< elbow acceleration from the robot path
    Eigen::Matrix3d R_r_s0 = Eigen::Matrix3d::Identity();
    ReconstructionFlags flags = kReconOk;
};

struct Pass {
    std::vector<ArmPoseEstimate> est;
    std::vector<bool> ok;
};

Pass closedFormPass(const std::vector<Instant>& in, const ArmGeometry& geometry, const Calibration& cal,
                    const ReconstructionParams& params, const Pass* previous,
                    const std::vector<LocalFit>* shoulderFit) {
    Pass pass;
    pass.est.resize(in.size());
    pass.ok.assign(in.size(), false);
    Eigen::Vector3d predicted = cal.p_s_ref_r;
    Eigen::Matrix3d R_r_e_prev = Eigen::Matrix3d::Identity();
    bool havePrev = false;
    const double lambda = std::clamp(params.accSensorFraction, 0.0, 1.0);
    ArmGeometry g = geometry;
    g.R_e_acc = cal.R_e_acc;
    for (std::size_t k = 0; k < in.size(); ++k) {
        const Instant& x = in[k];
        if (x.flags & (kReconAccMissing | kReconMargMissing)) continue;
        Eigen::Vector3d spec = x.spec;
        if (params.compensateSensorAcceleration) {
            Eigen::Vector3d a_sensor = (1.0 - lambda) * x.a_elbow;
            if (shoulderFit != nullptr && (*shoulderFit)[k].valid) a_sensor += lambda * (*shoulderFit)[k].secondDerivative;
            // The sensor's orientation: this instant's from the previous pass, or the last one.
            const bool fromPrevious = previous != nullptr && previous->ok[k];
            if (fromPrevious || havePrev) {
                const Eigen::Matrix3d R_r_acc = (fromPrevious ? previous->est[k].R_r_e : R_r_e_prev) * cal.R_e_acc;
                spec -= R_r_acc.transpose() * a_sensor;
            }
        }
        pass.est[k] = solveArmClosedForm(g, x.T_r_ee, spec, x.R_r_s0, predicted);
        if (pass.est[k].flags & kArmSolveNoGravity) continue;
        pass.ok[k] = true;
        predicted = pass.est[k].p_s_r;
        R_r_e_prev = pass.est[k].R_r_e;
        havePrev = true;
    }
    return pass;
}

std::vector<LocalFit> smoothShoulder(const std::vector<Instant>& in, const Pass& pass, double halfWindowS,
                                     double maxGapS) {
    std::vector<double> t(in.size());
    std::vector<Eigen::Vector3d> p(in.size(), Eigen::Vector3d::Zero());
    std::vector<bool> usable(in.size());
    for (std::size_t k = 0; k < in.size(); ++k) {
        t[k] = in[k].t;
        usable[k] = pass.ok[k];
        if (pass.ok[k]) p[k] = pass.est[k].p_s_r;
    }
    if (halfWindowS <= 0.0) {
        std::vector<LocalFit> raw(in.size());
        for (std::size_t k = 0; k < in.size(); ++k) {
            raw[k].value = p[k];
            raw[k].valid = usable[k];
        }
        return raw;
    }
    // std::vector<bool> has no contiguous storage: copy into a plain array.
    const std::unique_ptr<bool[]> flags(new bool[in.size()]);
    for (std::size_t k = 0; k < in.size(); ++k) flags[k] = usable[k];
    return localQuadraticFit(t, p, halfWindowS, maxGapS, std::span<const bool>(flags.get(), in.size()));
}

}  // namespace

RouletteLayout rouletteLayout(const SessionMeta& meta) {
    RouletteLayout layout;
    if (meta.exercise) {
        layout.center_r = meta.exercise->center_r.head<2>();
        if (meta.exercise->radiusM > 0.0) layout.radiusM = meta.exercise->radiusM;
        layout.startS = meta.exercise->startS;
    } else {
        layout.startS = meta.referencePose.tEndS;
    }
    return layout;
}

ReconstructionResult reconstructSession(const SessionData& original, const ReconstructionParams& params) {
    const bool left = original.meta.side == ArmSide::Left;
    const SessionData mirrored = left ? mirroredSession(original) : SessionData();
    const SessionData& s = left ? mirrored : original;
    const SessionMeta& meta = s.meta;

    ArmGeometry nominal;
    nominal.model.upperArmLengthM = meta.upperArmLengthM;
    nominal.model.forearmLengthM = meta.forearmLengthM;
    nominal.model.validate();
    nominal.T_ee_w = meta.T_ee_w;
    nominal.R_e_acc = meta.R_e_acc;

    std::vector<double> robotT, accT;
    robotT.reserve(s.robot.size());
    for (const auto& r : s.robot) robotT.push_back(r.t);
    accT.reserve(s.armAcc.size());
    for (const auto& a : s.armAcc) accT.push_back(a.t);

    const MargTrack marg = runMargFilter(s.shoulderMarg, params);
    ReconstructionResult result;
    result.calibration = calibrateSession(s, nominal, marg, robotT, accT, params.refineAccMounting);
    const Calibration& cal = result.calibration;

    // Work from the start of the reference pose: the integration starts there, at q ≈ 0.
    const std::size_t first = static_cast<std::size_t>(
        std::lower_bound(robotT.begin(), robotT.end(), meta.referencePose.tStartS) - robotT.begin());
    const std::size_t n = s.robot.size() - first;

    // Smoothed accelerometer at its own sample times.
    std::vector<Eigen::Vector3d> accValues(s.armAcc.size());
    for (std::size_t i = 0; i < s.armAcc.size(); ++i) accValues[i] = s.armAcc[i].accMPerS2;
    if (params.accSmoothingHalfWindowS > 0.0) {
        const auto fits = localQuadraticFit(accT, accValues, params.accSmoothingHalfWindowS, params.maxSensorGapS);
        for (std::size_t i = 0; i < fits.size(); ++i) {
            if (fits[i].valid) accValues[i] = fits[i].value;
        }
    }
    // Elbow path and its acceleration (Eq. 13 at every robot sample).
    std::vector<double> tOut(n);
    std::vector<Eigen::Vector3d> elbow(n);
    std::vector<Instant> inst(n);
    for (std::size_t k = 0; k < n; ++k) {
        const RobotSample& r = s.robot[first + k];
        tOut[k] = r.t;
        inst[k].t = r.t;
        inst[k].T_r_ee = r.T_r_ee();
        elbow[k] = inst[k].T_r_ee * nominal.T_ee_w * Eigen::Vector3d(0.0, 0.0, -nominal.model.forearmLengthM);
    }
    const auto elbowFit = localQuadraticFit(tOut, elbow, params.elbowAccHalfWindowS, params.maxSensorGapS);

    Cursor accCursor(accT), margCursor(marg.t);
    for (std::size_t k = 0; k < n; ++k) {
        Instant& x = inst[k];
        if (elbowFit[k].valid) x.a_elbow = elbowFit[k].secondDerivative;
        const Bracket a = accCursor.at(x.t, params.maxSensorGapS);
        if (a.valid) {
            x.spec = (1.0 - a.alpha) * accValues[a.lo] + a.alpha * accValues[a.hi];
        } else {
            x.flags |= kReconAccMissing;
        }
        const Bracket g = margCursor.at(x.t, params.maxSensorGapS);
        if (g.valid) {
            const Eigen::Quaterniond q = marg.q_E_m[g.lo].slerp(g.alpha, marg.q_E_m[g.hi]);
            x.R_r_s0 = cal.shoulderOrientation(q);
        } else {
            x.flags |= kReconMargMissing;
        }
    }

    // Two closed-form passes: the second knows the shoulder's acceleration
    // and each instant's sensor orientation from the first.
    const Pass pass1 = closedFormPass(inst, nominal, cal, params, nullptr, nullptr);
    const auto shoulder1 = smoothShoulder(inst, pass1, std::max(params.shoulderSmoothingHalfWindowS, 0.2),
                                          params.maxSensorGapS);
    const Pass pass2 = closedFormPass(inst, nominal, cal, params, &pass1, &shoulder1);
    const auto shoulder =
        smoothShoulder(inst, pass2, params.shoulderSmoothingHalfWindowS, params.maxSensorGapS);

    // Desired wrist pose in s0 at each instant.
    std::vector<Eigen::Isometry3d> T_s0_w(n, Eigen::Isometry3d::Identity());
    std::vector<bool> usable(n, false);
    for (std::size_t k = 0; k < n; ++k) {
        if (!pass2.ok[k] || !shoulder[k].valid) continue;
        Eigen::Isometry3d T_r_s0 = Eigen::Isometry3d::Identity();
        T_r_s0.linear() = inst[k].R_r_s0;
        T_r_s0.translation() = shoulder[k].value;
        T_s0_w[k] = T_r_s0.inverse() * pass2.est[k].T_r_w;
        usable[k] = true;
    }

    ArmIkIntegrator ik(nominal.model, params.ik);
    bool running = false;
    const double tFrom = meta.referencePose.tEndS;
    for (std::size_t k = 0; k < n; ++k) {
        ReconstructedSample out;
        out.tS = inst[k].t;
        out.flags = inst[k].flags;
        out.p_hand_r = inst[k].T_r_ee.translation();
        if (pass2.ok[k]) {
            if (pass2.est[k].flags & kArmSolveIllConditioned) out.flags |= kReconIllConditioned;
            if (pass2.est[k].flags & kArmSolveOutsideLimits) out.flags |= kReconOutsideLimits;
        }
        if (usable[k]) {
            if (!params.integrate) {
                out.qRad = inverseKinematics(nominal.model, inst[k].R_r_s0.transpose() * pass2.est[k].R_r_e, T_s0_w[k]).qRad;
            } else {
                if (!running) {
                    // Initial conditions by the spherical-joint method (Section 2.6).
                    ik.reset(pass2.est[k].qRad);
                    running = true;
                }
                out.qRad = ik.joints();
                if (k + 1 < n && usable[k + 1]) {
                    const double dt = inst[k + 1].t - inst[k].t;
                    Twist twist;
                    twist.head<3>() = (T_s0_w[k + 1].translation() - T_s0_w[k].translation()) / dt;
                    twist.tail<3>() = orientationError(T_s0_w[k + 1].linear(), T_s0_w[k].linear()) / dt;
                    ik.step(T_s0_w[k], twist, dt);
                } else {
                    running = false;
                }
            }
            out.p_s_r = shoulder[k].value;
            out.q_r_s0 = Eigen::Quaterniond(inst[k].R_r_s0);
        } else {
            running = false;
            // Unusable without a sensor gap: the accelerometer read zero or NaN.
            if ((out.flags & (kReconAccMissing | kReconMargMissing)) == 0) out.flags |= kReconAccMissing;
            out.qRad.setConstant(kNaN);
            out.p_s_r.setConstant(kNaN);
        }
        if (out.tS < tFrom) continue;
        if (left) {
            out.p_s_r = mirrorVector(out.p_s_r);
            out.q_r_s0 = mirrorQuaternion(out.q_r_s0);
            out.p_hand_r = mirrorVector(out.p_hand_r);
        }
        if (!out.valid()) ++result.invalidSamples;
        result.samples.push_back(out);
    }
    if (left) result.calibration.p_s_ref_r = mirrorVector(result.calibration.p_s_ref_r);
    return result;
}

std::vector<ArmTrackPoint> toTrack(const ReconstructionResult& result) {
    std::vector<ArmTrackPoint> track;
    track.reserve(result.samples.size());
    for (const auto& s : result.samples) {
        ArmTrackPoint p;
        p.tS = s.tS;
        p.qRad = s.qRad;
        p.p_s_r = s.p_s_r;
        p.p_hand_r = s.p_hand_r;
        p.valid = s.valid();
        track.push_back(p);
    }
    return track;
}

}  // namespace armrehab::core
