// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/reconstruction/session_reconstructor.h"

#include "core/orientation/marg_calibration.h"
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
constexpr double kInf = std::numeric_limits<double>::infinity();
/// The first MARG sample has no predecessor; it lies on the dock at rest, so
/// its integration step hardly matters. Offline and online use the same value.
constexpr double kFirstMargDtS = 0.01;
/// The CLIK integration restarts from the closed form when any joint differs
/// from it by more than this (rad): far above the noise of either (~0.01 rad),
/// well below a jump to another IK branch.
constexpr double kClikReinitRad = 0.25;
/// Half window of the first-pass shoulder fit whose second derivative is the
/// shoulder's acceleration, s.
constexpr double kShoulderAccHalfWindowS = 0.25;
/// Upper bound of a plausible upper-arm sensor acceleration, m/s².
constexpr double kMaxSensorAccMPerS2 = 3.0;

/// Where t falls in a sorted time vector, for interpolation.
struct Bracket {
    std::size_t lo = 0;
    std::size_t hi = 0;
    double alpha = 0.0;  ///< weight of hi
    bool valid = false;
};

/// The bracket of t (inside [times.front(), times.back()]) whose lower end is
/// `lo` (the last index with times[lo] ≤ t): valid when its span is ≤ maxGapS.
Bracket bracketFrom(std::span<const double> times, std::size_t lo, double t, double maxGapS) {
    Bracket b;
    b.lo = lo;
    b.hi = std::min(lo + 1, times.size() - 1);
    const double span = times[b.hi] - times[b.lo];
    if (b.hi == b.lo || span <= 0.0) {
        b.valid = true;
        return b;
    }
    b.alpha = (t - times[b.lo]) / span;
    b.valid = span <= maxGapS;
    return b;
}

/// Monotone cursor over a sorted time vector (queries in increasing t).
class Cursor {
public:
    explicit Cursor(std::span<const double> times) : m_t(times) {}
    Bracket at(double t, double maxGapS) {
        if (m_t.empty() || t < m_t.front() || t > m_t.back()) return {};
        while (m_i + 1 < m_t.size() && m_t[m_i + 1] <= t) ++m_i;
        return bracketFrom(m_t, m_i, t, maxGapS);
    }

private:
    std::span<const double> m_t;
    std::size_t m_i = 0;
};

struct MargTrack {
    std::vector<double> t;
    std::vector<Eigen::Quaterniond> q_E_m;
};

/// Feeds MARG samples to the chosen filter. A sample that follows a gap (more
/// than 2.5 typical sampling periods) is fed in sub-steps with the angular rate
/// interpolated between the samples around the gap and without accelerometer
/// and magnetometer corrections until the last sub-step: integrating one
/// sample's rate over the whole gap would turn the estimate by the wrong angle.
class MargFeeder {
public:
    explicit MargFeeder(const ReconstructionParams& params)
        : m_kind(params.filter), m_default(params.defaultFilter), m_madgwick(madgwickParams(params.madgwickBeta)) {}

    /// Starts the default filter settled (see ShoulderMargFilter::startSettled);
    /// the next sample is the feeder's first.
    void startSettled(const Eigen::Quaterniond& q_E_m, const Eigen::Vector3d& acc, const Eigen::Vector3d& mag,
                      double dtS) {
        m_default.startSettled(q_E_m, acc, mag, dtS);
        m_havePrev = false;
        m_typicalDt = 0.0;
        m_settledDt = dtS;
    }

    Eigen::Quaterniond feed(const MargSample& s) {
        double dt = m_havePrev ? s.t - m_prev.t : (m_settledDt > 0.0 ? m_settledDt : kFirstMargDtS);
        if (m_havePrev && m_typicalDt > 0.0 && dt > 2.5 * m_typicalDt) {
            const int steps = static_cast<int>(std::ceil(dt / m_typicalDt));
            const double h = dt / steps;
            for (int j = 1; j < steps; ++j) {
                const double a = static_cast<double>(j) / steps;
                update((1.0 - a) * m_prev.gyrRadPerS + a * s.gyrRadPerS, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), h);
            }
            dt = h;
        } else if (m_havePrev) {
            m_typicalDt = m_typicalDt > 0.0 ? 0.95 * m_typicalDt + 0.05 * dt : dt;
        }
        update(s.gyrRadPerS, s.accMPerS2, s.magUT, dt);
        m_prev = s;
        m_havePrev = true;
        return m_kind == MargFilterKind::Madgwick ? m_madgwick.quaternion() : m_default.quaternion();
    }

    /// A copy of this feeder that runs backwards in time from its current
    /// state (the forward–backward pass): the gyroscope bias and the rest
    /// detector's mean rate change sign with time; feed it reversed samples
    /// (reversed()).
    MargFeeder reversedFromHere() const {
        MargFeeder back = *this;
        ShoulderMargFilter::State st = back.m_default.state();
        st.biasRadPerS = -st.biasRadPerS;
        st.gyrMean = -st.gyrMean;
        back.m_default.setState(st);
        back.m_prev = reversed(m_prev, m_prev);
        return back;
    }
    /// Sample `s` for the backward pass, its rate that of `next` (the one fed
    /// before it): the step from t(next) back to t(s) turns by −ω(next)·Δt, as
    /// the forward step to t(next) turned by ω(next)·Δt.
    static MargSample reversed(const MargSample& s, const MargSample& next) {
        MargSample r = s;
        r.t = -s.t;
        r.gyrRadPerS = -next.gyrRadPerS;
        return r;
    }

private:
    static MadgwickFilter::Params madgwickParams(double beta) {
        MadgwickFilter::Params p;
        p.beta = beta;
        return p;
    }
    void update(const Eigen::Vector3d& gyr, const Eigen::Vector3d& acc, const Eigen::Vector3d& mag, double dt) {
        if (m_kind == MargFilterKind::Madgwick) {
            m_madgwick.update(gyr, acc, mag, dt);
        } else {
            m_default.update(gyr, acc, mag, dt);
        }
    }
    MargFilterKind m_kind;
    ShoulderMargFilter m_default;
    MadgwickFilter m_madgwick;
    MargSample m_prev;
    bool m_havePrev = false;
    double m_typicalDt = 0.0;
    double m_settledDt = 0.0;
};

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
                             bool refineAccMounting, const Eigen::Matrix3d* settled_R_r_E = nullptr) {
    const SessionMeta& m = s.meta;
    CalibrationInputs in;
    in.R_r_m_dock = m.R_r_m_dock;
    if (settled_R_r_E != nullptr) {
        // R_r_E is known already (dock bridged to the reference pose by the
        // gyroscope): the dock "filter output" that gives it through Eq. 11.
        in.q_E_m_dock = Eigen::Quaterniond(settled_R_r_E->transpose() * m.R_r_m_dock);
    } else {
        // The filter needs time to converge: use the last second of the dock (or all of it).
        TimeInterval dockTail = m.margDock;
        dockTail.tStartS = std::max(m.margDock.tStartS, m.margDock.tEndS - 1.0);
        const auto dockQ =
            samplesIn<Eigen::Quaterniond>(marg.t, dockTail, [&](std::size_t i) { return marg.q_E_m[i]; });
        if (dockQ.empty()) missing("shoulder MARG (dock)", m.margDock);
        in.q_E_m_dock = meanQuaternion(dockQ);
    }
    if (m.referenceQRad) in.qRef = *m.referenceQRad;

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

/// The MARG's sensor calibration, each part in the order of issue 9:
/// meta.json marg_calibration, else a fit of the mag_rotation interval (the
/// gyroscope: the mean rate at rest on the dock), else none (the filter's own
/// bias estimate).
MargSensorCalibration chooseSensorCalibration(const SessionMeta& m, const std::vector<MargSample>& raw) {
    MargSensorCalibration c;
    const MargCalibrationInfo* given = m.margCalibration ? &*m.margCalibration : nullptr;
    if (given != nullptr && (given->magHardIronUT || given->magSoftIron)) {
        if (given->magHardIronUT) c.magHardIronUT = *given->magHardIronUT;
        if (given->magSoftIron) c.magSoftIron = *given->magSoftIron;
        c.magSource = "marg_calibration";
    } else if (m.magRotation) {
        MagEllipsoidFit fit;
        for (const MargSample& x : raw) {
            if (x.t > m.magRotation->tEndS) break;
            if (x.t >= m.magRotation->tStartS) fit.add(x.magUT);
        }
        const MagCalibrationResult r = fit.result();
        c.magFitResidual = r.relativeResidual;
        c.magFitCoverage = r.coverage;
        c.magFieldStrengthUT = r.fieldStrengthUT;
        if (r.accepted()) {
            c.magHardIronUT = r.hardIronUT;
            c.magSoftIron = r.softIron;
            c.magSource = "mag_rotation";
        } else {
            c.magFitRefusal = std::string(toString(r.refusal)) + ": " + r.message;
        }
    }
    if (given != nullptr && given->gyroBiasRadPerS) {
        c.gyroBiasRadPerS = *given->gyroBiasRadPerS;
        c.gyroSource = "marg_calibration";
    } else {
        std::vector<Eigen::Vector3d> rest;
        for (const MargSample& x : raw) {
            if (x.t > m.margDock.tEndS) break;
            if (x.t >= m.margDock.tStartS) rest.push_back(x.gyrRadPerS);
        }
        if (!rest.empty()) {
            c.gyroBiasRadPerS = gyroBiasAtRest(rest);
            c.gyroSource = "dock";
        }
    }
    return c;
}

/// Where the default filter starts: at the reference pose, settled.
///
/// The heading the filter has on the dock is that of the dock's field, which a
/// ferrous robot base bends; carried to the shoulder the filter would need
/// tens of seconds to turn to the clean field, and the mounting fixed during
/// that time would carry the difference into the whole exercise. Instead:
///  * the sensor is still during the reference pose, so its orientation in
///    the Earth frame (east, north, up) follows from the mean specific force
///    and the mean (calibrated) field there by TRIAD — already settled;
///  * the dock's known orientation is carried to the reference pose by the
///    integrated (bias-corrected) gyroscope, which the field does not affect:
///    R_r_m(ref) = R_r_m(dock) · ΔR_gyro;
///  * R_r_E = R_r_m(ref) · R_E_m(ref)ᵀ, kept as its rotation about the
///    vertical (both frames have z up; the tilt comes from gravity).
/// The filter then starts at R_E_m(ref) with the reference field learned.
struct SettledStart {
    Eigen::Matrix3d R_r_E = Eigen::Matrix3d::Identity();
    Eigen::Quaterniond q_E_m_ref = Eigen::Quaterniond::Identity();
    Eigen::Vector3d accMean = Eigen::Vector3d::Zero();
    Eigen::Vector3d magMean = Eigen::Vector3d::Zero();
    double dtS = kFirstMargDtS;
    std::size_t firstRef = 0;  ///< first sample at or after the reference pose's start
};

SettledStart settledStart(const SessionMeta& m, const std::vector<MargSample>& cal) {
    SettledStart st;
    std::size_t iDock = cal.size();
    for (std::size_t i = 0; i < cal.size() && cal[i].t <= m.margDock.tEndS; ++i) {
        if (cal[i].t >= m.margDock.tStartS) iDock = i;
    }
    if (iDock == cal.size()) missing("shoulder MARG (dock)", m.margDock);
    st.firstRef = static_cast<std::size_t>(
        std::lower_bound(cal.begin(), cal.end(), m.referencePose.tStartS,
                         [](const MargSample& x, double t) { return x.t < t; }) -
        cal.begin());
    std::size_t endRef = st.firstRef;
    while (endRef < cal.size() && cal[endRef].t <= m.referencePose.tEndS) ++endRef;
    if (endRef == st.firstRef) missing("shoulder MARG (reference pose)", m.referencePose);

    Eigen::Quaterniond dq = Eigen::Quaterniond::Identity();  // dock sensor frame → current
    std::vector<Eigen::Quaterniond> bridged;
    std::vector<double> dts;
    for (std::size_t i = iDock + 1; i < endRef; ++i) {
        const double dt = cal[i].t - cal[i - 1].t;
        const Eigen::Vector3d w = 0.5 * (cal[i].gyrRadPerS + cal[i - 1].gyrRadPerS) * dt;
        const double a = w.norm();
        if (a > 1e-15) dq = (dq * Eigen::Quaterniond(Eigen::AngleAxisd(a, w / a))).normalized();
        if (i >= st.firstRef) {
            bridged.push_back(dq);
            if (i > st.firstRef) dts.push_back(dt);
        }
    }
    for (std::size_t i = st.firstRef; i < endRef; ++i) {
        st.accMean += cal[i].accMPerS2;
        st.magMean += cal[i].magUT;
    }
    st.accMean /= static_cast<double>(endRef - st.firstRef);
    st.magMean /= static_cast<double>(endRef - st.firstRef);
    const Eigen::Matrix3d R_r_m_ref =
        m.R_r_m_dock * (bridged.empty() ? Eigen::Matrix3d::Identity() : meanQuaternion(bridged).toRotationMatrix());

    const Eigen::Vector3d up = st.accMean.normalized();
    const Eigen::Vector3d horizontal = st.magMean - st.magMean.dot(up) * up;
    if (!up.allFinite() || !(horizontal.norm() > 1e-6 * std::max(1e-300, st.magMean.norm()))) {
        throw std::invalid_argument(
            "expected a shoulder MARG at rest with a horizontal field component during the reference pose, got "
            "none (magnetometer or accelerometer reads zero)");
    }
    const Eigen::Vector3d north = horizontal.normalized();
    const Eigen::Vector3d east = north.cross(up);
    Eigen::Matrix3d R_E_m;
    R_E_m.row(0) = east.transpose();
    R_E_m.row(1) = north.transpose();
    R_E_m.row(2) = up.transpose();
    st.q_E_m_ref = Eigen::Quaterniond(R_E_m);
    const Eigen::Matrix3d R = R_r_m_ref * R_E_m.transpose();
    const double beta = std::atan2(R(1, 0) - R(0, 1), R(0, 0) + R(1, 1));
    st.R_r_E = Eigen::AngleAxisd(beta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    if (!dts.empty()) {
        std::nth_element(dts.begin(), dts.begin() + static_cast<std::ptrdiff_t>(dts.size() / 2), dts.end());
        st.dtS = dts[dts.size() / 2];
    }
    return st;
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

/// What one closed-form pass carries from one instant to the next: the
/// shoulder position predicted for the branch choice and the last elbow
/// orientation (the sensor's orientation where the previous pass has none).
struct ClosedFormChain {
    Eigen::Vector3d predicted = Eigen::Vector3d::Zero();
    Eigen::Matrix3d R_r_e_prev = Eigen::Matrix3d::Identity();
    bool havePrev = false;
};

ClosedFormChain startChain(const Calibration& cal) {
    ClosedFormChain chain;
    chain.predicted = cal.p_s_ref_r;
    return chain;
}

/// The closed form of one instant (the body of closedFormPass, shared with the
/// incremental live path). `previous`: the first pass's estimate of the same
/// instant when that pass solved it (else nullptr); `shoulderFit`: the first
/// pass's shoulder fit there (nullptr in the first pass). `g` is the geometry
/// with the calibrated accelerometer mounting.
void closedFormStep(const Instant& x, const ArmGeometry& g, const Calibration& cal, const ReconstructionParams& params,
                    const ArmPoseEstimate* previous, const LocalFit* shoulderFit, ClosedFormChain& chain,
                    ArmPoseEstimate& est, bool& ok) {
    est = ArmPoseEstimate();
    ok = false;
    if (x.flags & (kReconAccMissing | kReconMargMissing)) return;
    const double lambda = std::clamp(params.accSensorFraction, 0.0, 1.0);
    Eigen::Vector3d spec = x.spec;
    if (params.compensateSensorAcceleration) {
        Eigen::Vector3d a_sensor = (1.0 - lambda) * x.a_elbow;
        // Only a two-sided fit's second derivative is trusted (see LocalFit).
        if (shoulderFit != nullptr && shoulderFit->balanced(kShoulderAccHalfWindowS)) {
            a_sensor += lambda * shoulderFit->secondDerivative;
        }
        // A sensor strapped to a patient's upper arm in slow therapy
        // reaching does not accelerate by more than this; a larger
        // estimate is a numerical artefact and is clipped.
        const double aNorm = a_sensor.norm();
        if (aNorm > kMaxSensorAccMPerS2) a_sensor *= kMaxSensorAccMPerS2 / aNorm;
        // The sensor's orientation: this instant's from the previous pass, or the last one.
        if (previous != nullptr || chain.havePrev) {
            const Eigen::Matrix3d R_r_acc = (previous != nullptr ? previous->R_r_e : chain.R_r_e_prev) * cal.R_e_acc;
            spec -= R_r_acc.transpose() * a_sensor;
        }
    }
    est = solveArmClosedForm(g, x.T_r_ee, spec, x.R_r_s0, chain.predicted);
    if (est.flags & kArmSolveNoGravity) return;
    ok = true;
    chain.predicted = est.p_s_r;
    chain.R_r_e_prev = est.R_r_e;
    chain.havePrev = true;
}

ArmGeometry calibratedGeometry(const ArmGeometry& geometry, const Calibration& cal) {
    ArmGeometry g = geometry;
    g.R_e_acc = cal.R_e_acc;
    return g;
}

/// One closed-form pass over the window into `pass` (its storage reused).
void closedFormPass(const std::vector<Instant>& in, const ArmGeometry& geometry, const Calibration& cal,
                    const ReconstructionParams& params, const Pass* previous,
                    const std::vector<LocalFit>* shoulderFit, Pass& pass) {
    pass.est.assign(in.size(), ArmPoseEstimate());
    pass.ok.assign(in.size(), false);
    ClosedFormChain chain = startChain(cal);
    const ArmGeometry g = calibratedGeometry(geometry, cal);
    for (std::size_t k = 0; k < in.size(); ++k) {
        const ArmPoseEstimate* prev = previous != nullptr && previous->ok[k] ? &previous->est[k] : nullptr;
        bool ok = false;
        closedFormStep(in[k], g, cal, params, prev, shoulderFit != nullptr ? &(*shoulderFit)[k] : nullptr, chain,
                       pass.est[k], ok);
        pass.ok[k] = ok;
    }
}

/// Buffers of one window, kept from one window to the next: an offline
/// session processes windows of the same length again and again, and memory
/// freed and taken again each time costs a page fault per 4 KiB (issue 9:
/// a third of the process's CPU time was the kernel's).
struct WindowWorkspace {
    std::vector<double> accT, tOut, fitT;
    std::vector<Eigen::Vector3d> accValues, elbow, fitP;
    std::vector<LocalFit> accFit, elbowFit, shoulder1;
    Pass pass1;
};

void smoothShoulder(const std::vector<Instant>& in, const Pass& pass, double halfWindowS, double maxGapS,
                    WindowWorkspace& ws, std::vector<LocalFit>& out) {
    const std::size_t n = in.size();
    ws.fitT.resize(n);
    ws.fitP.assign(n, Eigen::Vector3d::Zero());
    for (std::size_t k = 0; k < n; ++k) {
        ws.fitT[k] = in[k].t;
        if (pass.ok[k]) ws.fitP[k] = pass.est[k].p_s_r;
    }
    if (halfWindowS <= 0.0) {
        out.assign(n, LocalFit());
        for (std::size_t k = 0; k < n; ++k) {
            out[k].value = ws.fitP[k];
            out[k].valid = pass.ok[k];
        }
        return;
    }
    // std::vector<bool> has no contiguous storage: copy into a plain array.
    const std::unique_ptr<bool[]> flags(new bool[n]);
    for (std::size_t k = 0; k < n; ++k) flags[k] = pass.ok[k];
    localQuadraticFit(ws.fitT, ws.fitP, halfWindowS, maxGapS, std::span<const bool>(flags.get(), n), out);
}

/// Everything computed over a window of robot samples.
struct WindowResult {
    std::vector<Instant> inst;
    Pass pass;
    std::vector<LocalFit> shoulder;
    std::vector<Eigen::Isometry3d> T_s0_w;
    std::vector<bool> usable;
};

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

namespace {

ArmGeometry nominalGeometry(const SessionMeta& meta) {
    ArmGeometry nominal;
    nominal.model.upperArmLengthM = meta.upperArmLengthM;
    nominal.model.forearmLengthM = meta.forearmLengthM;
    nominal.model.validate();
    nominal.T_ee_w = meta.T_ee_w;
    nominal.R_e_acc = meta.R_e_acc;
    return nominal;
}

/// Everything of one window into `w`, with the buffers of `ws` (both reused
/// from window to window).
void processWindow(std::span<const RobotSample> robot, std::span<const AccSample> acc, std::span<const double> margT,
                   std::span<const Eigen::Quaterniond> marg_q_E_m, const ArmGeometry& nominal, const Calibration& cal,
                   const ReconstructionParams& params, WindowResult& w, WindowWorkspace& ws) {
    const std::size_t n = robot.size();
    std::vector<double>& accT = ws.accT;
    std::vector<Eigen::Vector3d>& accValues = ws.accValues;
    accT.resize(acc.size());
    accValues.resize(acc.size());
    for (std::size_t i = 0; i < acc.size(); ++i) {
        accT[i] = acc[i].t;
        accValues[i] = acc[i].accMPerS2;
    }
    if (params.accSmoothingHalfWindowS > 0.0) {
        std::vector<LocalFit>& fits = ws.accFit;
        localQuadraticFit(accT, accValues, params.accSmoothingHalfWindowS, params.maxSensorGapS, {}, fits);
        for (std::size_t i = 0; i < fits.size(); ++i) {
            if (fits[i].valid) accValues[i] = fits[i].value;
        }
    }
    // Elbow path and its acceleration (Eq. 13 at every robot sample).
    std::vector<double>& tOut = ws.tOut;
    std::vector<Eigen::Vector3d>& elbow = ws.elbow;
    tOut.resize(n);
    elbow.resize(n);
    w.inst.assign(n, Instant());
    for (std::size_t k = 0; k < n; ++k) {
        tOut[k] = robot[k].t;
        w.inst[k].t = robot[k].t;
        w.inst[k].T_r_ee = robot[k].T_r_ee();
        elbow[k] = w.inst[k].T_r_ee * nominal.T_ee_w * Eigen::Vector3d(0.0, 0.0, -nominal.model.forearmLengthM);
    }
    std::vector<LocalFit>& elbowFit = ws.elbowFit;
    localQuadraticFit(tOut, elbow, params.elbowAccHalfWindowS, params.maxSensorGapS, {}, elbowFit);

    Cursor accCursor(accT), margCursor(margT);
    for (std::size_t k = 0; k < n; ++k) {
        Instant& x = w.inst[k];
        if (elbowFit[k].balanced(params.elbowAccHalfWindowS)) x.a_elbow = elbowFit[k].secondDerivative;
        const Bracket a = accCursor.at(x.t, params.maxSensorGapS);
        if (a.valid) {
            x.spec = (1.0 - a.alpha) * accValues[a.lo] + a.alpha * accValues[a.hi];
        } else {
            x.flags |= kReconAccMissing;
        }
        const Bracket g = margCursor.at(x.t, params.maxSensorGapS);
        if (g.valid) {
            const Eigen::Quaterniond q = marg_q_E_m[g.lo].slerp(g.alpha, marg_q_E_m[g.hi]);
            x.R_r_s0 = cal.shoulderOrientation(q);
        } else {
            x.flags |= kReconMargMissing;
        }
    }
    // Samples shortly after a MARG gap are flagged when they are emitted
    // (emitSample, in time order with the state carried over): a window may
    // begin less than margRecoveryS after a gap.

    // Two closed-form passes: the second knows the shoulder's acceleration
    // and each instant's sensor orientation from the first.
    closedFormPass(w.inst, nominal, cal, params, nullptr, nullptr, ws.pass1);
    smoothShoulder(w.inst, ws.pass1, kShoulderAccHalfWindowS, params.maxSensorGapS, ws, ws.shoulder1);
    closedFormPass(w.inst, nominal, cal, params, &ws.pass1, &ws.shoulder1, w.pass);
    smoothShoulder(w.inst, w.pass, params.shoulderSmoothingHalfWindowS, params.maxSensorGapS, ws, w.shoulder);

    // Desired wrist pose in s0 at each instant.
    w.T_s0_w.assign(n, Eigen::Isometry3d::Identity());
    w.usable.assign(n, false);
    for (std::size_t k = 0; k < n; ++k) {
        if (!w.pass.ok[k] || !w.shoulder[k].valid) continue;
        Eigen::Isometry3d T_r_s0 = Eigen::Isometry3d::Identity();
        T_r_s0.linear() = w.inst[k].R_r_s0;
        T_r_s0.translation() = w.shoulder[k].value;
        w.T_s0_w[k] = T_r_s0.inverse() * w.pass.est[k].T_r_w;
        w.usable[k] = true;
    }
}

/// What carries over from one emitted sample to the next (offline windows
/// and live updates alike): the CLIK integrator and the time of the last
/// MARG gap.
struct EmitState {
    ArmIkIntegrator ik;
    bool running = false;
    double lastMargGapEndS = -1e300;
};

/// The output sample of instant k; call for every instant in time order.
ReconstructedSample emitSample(const WindowResult& w, std::size_t k, const ArmGeometry& nominal,
                               const ReconstructionParams& params, EmitState& state) {
    const std::size_t n = w.inst.size();
    ArmIkIntegrator& ik = state.ik;
    bool& running = state.running;
    ReconstructedSample out;
    out.tS = w.inst[k].t;
    out.flags = w.inst[k].flags;
    // Samples shortly after a MARG gap: the filter is re-converging.
    if (out.flags & kReconMargMissing) {
        state.lastMargGapEndS = out.tS;
    } else if (out.tS - state.lastMargGapEndS < params.margRecoveryS) {
        out.flags |= kReconMargRecovering;
    }
    out.p_hand_r = w.inst[k].T_r_ee.translation();
    if (w.pass.ok[k]) {
        if (w.pass.est[k].flags & kArmSolveIllConditioned) out.flags |= kReconIllConditioned;
        if (w.pass.est[k].flags & kArmSolveOutsideLimits) out.flags |= kReconOutsideLimits;
    }
    if (!w.usable[k]) {
        running = false;
        // Unusable without a sensor gap: the accelerometer read zero or NaN.
        if ((out.flags & (kReconAccMissing | kReconMargMissing)) == 0) out.flags |= kReconAccMissing;
        out.qRad.setConstant(kNaN);
        out.p_s_r.setConstant(kNaN);
        out.p_elbow_r.setConstant(kNaN);
        out.p_wrist_r.setConstant(kNaN);
        return out;
    }
    out.p_s_r = w.shoulder[k].value;
    out.q_r_s0 = Eigen::Quaterniond(w.inst[k].R_r_s0);
    // Elbow and wrist from the output joints (before the CLIK step moves them).
    const auto segmentPositions = [&](const ArmKinematics& kin) {
        out.p_elbow_r = out.p_s_r + w.inst[k].R_r_s0 * kin.T_s0_e().translation();
        out.p_wrist_r = out.p_s_r + w.inst[k].R_r_s0 * kin.T_s0_w().translation();
    };
    if (!params.integrate) {
        out.qRad = inverseKinematics(nominal.model, w.inst[k].R_r_s0.transpose() * w.pass.est[k].R_r_e, w.T_s0_w[k]).qRad;
        segmentPositions(forwardKinematics(nominal.model, out.qRad));
    } else {
        if (!running) {
            // Initial conditions by the spherical-joint method (Section 2.6).
            ik.reset(w.pass.est[k].qRad);
            running = true;
        }
        if ((ik.joints() - w.pass.est[k].qRad).cwiseAbs().maxCoeff() > kClikReinitRad) {
            // The integration has left the closed form's branch (e.g. after a
            // stretch of bad input): start again from the closed form.
            ik.reset(w.pass.est[k].qRad);
        }
        out.qRad = ik.joints();
        segmentPositions(ik.kinematics());  // the FK the step uses too
        const double dtNext = k + 1 < n ? w.inst[k + 1].t - w.inst[k].t : 0.0;
        if (k + 1 < n && w.usable[k + 1] && dtNext <= params.maxSensorGapS) {
            const double dt = dtNext;
            Twist twist;
            twist.head<3>() = (w.T_s0_w[k + 1].translation() - w.T_s0_w[k].translation()) / dt;
            twist.tail<3>() = orientationError(w.T_s0_w[k + 1].linear(), w.T_s0_w[k].linear()) / dt;
            ik.step(w.T_s0_w[k], twist, dt);
        } else {
            // A gap (or, live, the next sample has not arrived): restart from
            // the closed form at the next usable sample rather than step blind.
            running = false;
        }
    }
    return out;
}

void mirrorOutput(ReconstructedSample& out) {
    out.p_s_r = mirrorVector(out.p_s_r);
    out.q_r_s0 = mirrorQuaternion(out.q_r_s0);
    out.p_hand_r = mirrorVector(out.p_hand_r);
    out.p_elbow_r = mirrorVector(out.p_elbow_r);
    out.p_wrist_r = mirrorVector(out.p_wrist_r);
}

}  // namespace

namespace {

/// The meta of the right arm the reconstruction works on (a left arm is its mirror image).
SessionMeta rightArmMeta(const SessionMeta& meta) {
    if (meta.side != ArmSide::Left) return meta;
    SessionData tmp;
    tmp.meta = meta;
    return mirroredSession(tmp).meta;
}

void mirrorSample(RobotSample& s) {
    s.p_r_ee = mirrorVector(s.p_r_ee);
    s.q_r_ee = mirrorQuaternion(s.q_r_ee);
}
void mirrorSample(AccSample& s) { s.accMPerS2 = mirrorVector(s.accMPerS2); }
void mirrorSample(MargSample& s) {
    s.accMPerS2 = mirrorVector(s.accMPerS2);
    s.gyrRadPerS = mirrorAxialVector(s.gyrRadPerS);
    s.magUT = mirrorVector(s.magUT);
}

/// One stream pulled sample by sample (mirrored for a left arm).
template <typename S>
class Pull {
public:
    Pull(const std::function<bool(S&)>& source, bool mirror) : m_source(source), m_mirror(mirror) {}
    bool next(S& s) {
        if (m_done) return false;
        if (!m_source || !m_source(s)) {
            m_done = true;
            return false;
        }
        if (m_mirror) mirrorSample(s);
        return true;
    }
    bool done() const { return m_done; }

private:
    const std::function<bool(S&)>& m_source;
    bool m_mirror;
    bool m_done = false;
};

/// Drops the samples of `v` before index `k` (the buffer's consumed front).
template <typename V>
void dropFront(V& v, std::size_t k) {
    if (k > 0) v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(std::min(k, v.size())));
}

template <typename S>
std::size_t firstAtOrAfter(const std::vector<S>& v, double t) {
    return static_cast<std::size_t>(
        std::lower_bound(v.begin(), v.end(), t, [](const S& x, double tt) { return x.t < tt; }) - v.begin());
}

std::size_t firstAtOrAfter(const std::vector<double>& v, double t) {
    return static_cast<std::size_t>(std::lower_bound(v.begin(), v.end(), t) - v.begin());
}

}  // namespace

double offlineWindowMarginS(const ReconstructionParams& p) {
    // An output sample depends on the final shoulder fit (±shoulderSmoothing)
    // of the second pass, whose instants use the first pass's shoulder
    // acceleration fit (±kShoulderAccHalfWindowS) of instants that use the
    // elbow fit (±elbowAcc) and the accelerometer interpolated between
    // samples up to maxSensorGap apart, each smoothed (±accSmoothing); the
    // CLIK step uses the next sample (≤ maxSensorGap). Twice that reach (the
    // closed form's branch choice also starts afresh in a window) and 0.5 s.
    const double reach = std::max(0.0, p.shoulderSmoothingHalfWindowS) + kShoulderAccHalfWindowS +
                         std::max(std::max(0.0, p.elbowAccHalfWindowS),
                                  std::max(0.0, p.accSmoothingHalfWindowS) + p.maxSensorGapS) +
                         p.maxSensorGapS;
    return 2.0 * reach + 0.5;
}

SessionStreams memoryStreams(const SessionData& session) {
    SessionStreams s;
    auto pull = [](const auto& v) {
        using Sample = typename std::decay_t<decltype(v)>::value_type;
        return [&v, i = std::size_t{0}](Sample& out) mutable {
            if (i >= v.size()) return false;
            out = v[i++];
            return true;
        };
    };
    s.robot = pull(session.robot);
    s.armAcc = pull(session.armAcc);
    s.shoulderMarg = pull(session.shoulderMarg);
    return s;
}

StreamedReconstruction reconstructStreamed(const SessionMeta& originalMeta, const SessionStreams& streams,
                                           const ReconstructedSampleSink& sink, const ReconstructionParams& params,
                                           const CalibrationSink& onCalibrated) {
    const bool left = originalMeta.side == ArmSide::Left;
    const SessionMeta meta = rightArmMeta(originalMeta);
    const ArmGeometry nominal = nominalGeometry(meta);
    Pull<RobotSample> robotIn(streams.robot, left);
    Pull<AccSample> accIn(streams.armAcc, left);
    Pull<MargSample> margIn(streams.shoulderMarg, left);
    StreamedReconstruction stats;
    const auto noteHeld = [&](std::size_t robot, std::size_t acc, std::size_t marg) {
        stats.maxRobotHeld = std::max(stats.maxRobotHeld, robot);
        stats.maxAccHeld = std::max(stats.maxAccHeld, acc);
        stats.maxMargHeld = std::max(stats.maxMargHeld, marg);
    };

    // 1. The calibration prefix: every stream up to its first sample after the
    //    reference pose (and the dock and mag_rotation intervals).
    double tPrefix = std::max(meta.referencePose.tEndS, meta.margDock.tEndS);
    if (meta.magRotation) tPrefix = std::max(tPrefix, meta.magRotation->tEndS);
    SessionData prefix;
    prefix.meta = meta;
    {
        RobotSample r;
        while ((prefix.robot.empty() || prefix.robot.back().t <= tPrefix) && robotIn.next(r)) prefix.robot.push_back(r);
        AccSample a;
        while ((prefix.armAcc.empty() || prefix.armAcc.back().t <= tPrefix) && accIn.next(a)) prefix.armAcc.push_back(a);
        MargSample m;
        while ((prefix.shoulderMarg.empty() || prefix.shoulderMarg.back().t <= tPrefix) && margIn.next(m)) {
            prefix.shoulderMarg.push_back(m);
        }
    }
    noteHeld(prefix.robot.size(), prefix.armAcc.size(), prefix.shoulderMarg.size());
    std::vector<double> robotT, accT;
    robotT.reserve(prefix.robot.size());
    for (const auto& r : prefix.robot) robotT.push_back(r.t);
    accT.reserve(prefix.armAcc.size());
    for (const auto& a : prefix.armAcc) accT.push_back(a.t);

    // 2. Sensor calibration, the MARG filter up to the end of the prefix, and
    //    the calibration (as one pass over the whole session would).
    MargFeeder feeder(params);
    MargSensorCalibration sensor;
    const bool settled = params.filter == MargFilterKind::Default && params.settledStart;
    MargTrack marg;
    const bool forwardBackward = settled && params.margForwardBackward;
    std::vector<MargSample> margRaw;  // the calibrated samples, for the backward pass
    if (settled) {
        sensor = chooseSensorCalibration(meta, prefix.shoulderMarg);
        std::vector<MargSample> cal;
        cal.reserve(prefix.shoulderMarg.size());
        for (const MargSample& x : prefix.shoulderMarg) cal.push_back(sensor.apply(x));
        const SettledStart st = settledStart(meta, cal);
        feeder.startSettled(st.q_E_m_ref, st.accMean, st.magMean, st.dtS);
        for (std::size_t i = st.firstRef; i < cal.size(); ++i) {
            marg.t.push_back(cal[i].t);
            marg.q_E_m.push_back(feeder.feed(cal[i]));
            if (forwardBackward) margRaw.push_back(cal[i]);
        }
        stats.calibration = calibrateSession(prefix, nominal, marg, robotT, accT, params.refineAccMounting, &st.R_r_E);
        stats.calibration.sensor = sensor;
        stats.calibration.sensor.referenceFieldUT = st.magMean.norm();
    } else {
        for (const MargSample& x : prefix.shoulderMarg) {
            marg.t.push_back(x.t);
            marg.q_E_m.push_back(feeder.feed(x));
        }
        stats.calibration = calibrateSession(prefix, nominal, marg, robotT, accT, params.refineAccMounting);
    }
    const Calibration& cal = stats.calibration;
    if (onCalibrated) {
        Calibration reported = cal;  // as returned at the end (the arm's side undone)
        if (left) reported.p_s_ref_r = mirrorVector(reported.p_s_ref_r);
        onCalibrated(reported);
    }
    std::vector<RobotSample> robot = std::move(prefix.robot);
    std::vector<AccSample> acc = std::move(prefix.armAcc);
    std::vector<double> margT = std::move(marg.t);
    std::vector<Eigen::Quaterniond> margQ = std::move(marg.q_E_m);
    prefix = SessionData();
    robotT = {};
    accT = {};

    // 3. Windows of output from the start of the reference pose on (the
    //    integration starts there, at the reference posture). Each window
    //    emits [its first unemitted sample, + windowS) and processes a margin
    //    on both sides that covers every smoothing window the emitted samples
    //    depend on, so the result equals one pass over the whole session.
    const double windowS =
        params.offlineWindowS > 0.0 && std::isfinite(params.offlineWindowS) ? params.offlineWindowS : kInf;
    const double margin = windowS == kInf ? kInf : offlineWindowMarginS(params);
    const double accReach = std::max(0.0, params.accSmoothingHalfWindowS) + params.maxSensorGapS + 0.05;
    const double margReach = params.maxSensorGapS + 0.05;
    const double margLead = forwardBackward ? std::max(0.0, params.margSmoothingLeadS) : 0.0;
    const double rampS = params.margSmoothingRampS > 0.0 ? params.margSmoothingRampS : 1.0;
    const auto dropMarg = [&](std::size_t k) {
        dropFront(margT, k);
        dropFront(margQ, k);
        dropFront(margRaw, k);
    };
    dropFront(robot, firstAtOrAfter(robot, meta.referencePose.tStartS));
    if (windowS != kInf) {
        dropFront(acc, firstAtOrAfter(acc, meta.referencePose.tStartS - margin - accReach));
        dropMarg(firstAtOrAfter(margT, meta.referencePose.tStartS - margin - margReach));
    }
    EmitState emit{ArmIkIntegrator(nominal.model, params.ik)};
    double lastEmittedS = -kInf;
    WindowResult w;
    WindowWorkspace ws;
    const auto emitFrom = [&](const WindowResult& win, double tUntil) {
        for (std::size_t k = 0; k < win.inst.size(); ++k) {
            const double t = win.inst[k].t;
            if (t <= lastEmittedS || t >= tUntil) continue;
            ReconstructedSample out = emitSample(win, k, nominal, params, emit);
            lastEmittedS = t;
            if (out.tS < meta.referencePose.tEndS) continue;
            if (left) mirrorOutput(out);
            if (!out.valid()) ++stats.invalidSamples;
            ++stats.samples;
            if (sink) sink(out);
        }
    };
    while (true) {
        // Pull robot samples until the window's end plus its margin is covered.
        const std::size_t firstNew =
            static_cast<std::size_t>(std::upper_bound(robot.begin(), robot.end(), lastEmittedS,
                                                      [](double t, const RobotSample& r) { return t < r.t; }) -
                                     robot.begin());
        RobotSample r;
        while ((firstNew >= robot.size() || robot.back().t < robot[firstNew].t + windowS + margin) && robotIn.next(r)) {
            robot.push_back(r);
        }
        if (firstNew >= robot.size()) break;  // everything emitted
        const double tUntil = robot[firstNew].t + windowS;
        const double tLast = robot.back().t;
        AccSample a;
        while ((acc.empty() || acc.back().t <= tLast + accReach) && accIn.next(a)) acc.push_back(a);
        MargSample m;
        while ((margT.empty() || margT.back() <= tLast + margReach + margLead) && margIn.next(m)) {
            const MargSample x = settled ? sensor.apply(m) : m;
            margT.push_back(x.t);
            margQ.push_back(feeder.feed(x));
            if (forwardBackward) margRaw.push_back(x);
        }
        noteHeld(robot.size(), acc.size(), margT.size());
        // The window: the margin before its first unemitted sample, up to what was pulled.
        const double tStart = robot[firstNew].t - margin;
        const std::size_t r0 = firstAtOrAfter(robot, tStart);
        const std::size_t a0 = firstAtOrAfter(acc, tStart - accReach);
        const std::size_t m0 = firstAtOrAfter(margT, tStart - margReach);
        std::span<const Eigen::Quaterniond> windowQ = std::span<const Eigen::Quaterniond>(margQ).subspan(m0);
        std::vector<Eigen::Quaterniond> smoothedQ;
        if (forwardBackward && margQ.size() > m0) {
            // The backward pass from the forward state at the last sample held
            // down to the window's first, mixed in as it goes.
            smoothedQ.assign(windowQ.begin(), windowQ.end());
            MargFeeder back = feeder.reversedFromHere();
            for (std::size_t i = margQ.size() - 1; i-- > m0;) {
                const Eigen::Quaterniond qBack = back.feed(MargFeeder::reversed(margRaw[i], margRaw[i + 1]));
                const double since = margT[i] - meta.referencePose.tEndS;
                const double wBack = since > 0.0 ? 0.5 * (1.0 - std::exp(-since / rampS)) : 0.0;
                smoothedQ[i - m0] = margQ[i].slerp(wBack, qBack);
            }
            windowQ = smoothedQ;
        }
        processWindow(std::span<const RobotSample>(robot).subspan(r0), std::span<const AccSample>(acc).subspan(a0),
                      std::span<const double>(margT).subspan(m0), windowQ, nominal, cal, params, w, ws);
        ++stats.windows;
        const bool last = robotIn.done() && tLast < tUntil;
        emitFrom(w, last ? kInf : tUntil);
        if (last) break;
        // Keep what the next window's margin needs.
        const double keepFrom = tUntil - margin;
        dropFront(robot, firstAtOrAfter(robot, keepFrom));
        dropFront(acc, firstAtOrAfter(acc, keepFrom - accReach));
        dropMarg(firstAtOrAfter(margT, keepFrom - margReach));
    }
    if (left) stats.calibration.p_s_ref_r = mirrorVector(stats.calibration.p_s_ref_r);
    return stats;
}

ReconstructionResult reconstructSession(const SessionData& session, const ReconstructionParams& params) {
    ReconstructionResult result;
    const StreamedReconstruction st = reconstructStreamed(
        session.meta, memoryStreams(session), [&](const ReconstructedSample& s) { result.samples.push_back(s); },
        params);
    result.calibration = st.calibration;
    result.invalidSamples = st.invalidSamples;
    return result;
}

// --- OnlineReconstructor -----------------------------------------------------

struct OnlineReconstructor::Feeder : MargFeeder {
    using MargFeeder::MargFeeder;
};

struct OnlineReconstructor::Emitter : EmitState {
    explicit Emitter(ArmIkIntegrator integrator) : EmitState{std::move(integrator)} {}
};

struct OnlineReconstructor::Buffers {
    WindowResult window;
    WindowWorkspace workspace;
};

namespace {

/// Where t falls in `times` (sorted), as Cursor::at gives it, by bisection.
Bracket bracketAt(std::span<const double> times, double t, double maxGapS) {
    if (times.empty() || t < times.front() || t > times.back()) return {};
    const auto lo = static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
    return bracketFrom(times, lo, t, maxGapS);
}

/// First index of `times` (sorted) whose time is greater than t.
std::size_t firstAfter(const std::vector<double>& times, double t) {
    return static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
}

}  // namespace

/// The incremental live path (issue 9). It computes what processWindow
/// computes, stage by stage, over one growing history instead of a window
/// re-processed at every update: each stage's results are kept from the first
/// sample on and recomputed only from the first one that can still change
/// (the provisional tail: a result whose inputs are all final and whose fit
/// window has closed — a sample past it has arrived — is final). Per update
/// every stage refits or re-solves only its tail, and only as far as the
/// samples emitted by this update need it (the final shoulder fit of those
/// samples and of the next one, for the CLIK step).
///
/// Dependencies (every one looks back or ahead in time, never further):
///  * the accelerometer fit of an acc sample: acc samples within ±accSmoothing;
///  * an instant (robot sample k): the elbow fit (robot samples within
///    ±elbowAcc), the smoothed acc samples around t_k and the MARG samples
///    around t_k (the interpolation and the gap flags need the sample after);
///  * the first closed form at k: instant k and the first pass at k − 1 (the
///    predicted shoulder and the last elbow orientation);
///  * the first shoulder fit at k: first-pass shoulders within ±0.25 s;
///  * the second closed form at k: instant k, the first pass and its shoulder
///    fit at k, and the second pass at k − 1;
///  * the final shoulder fit at k: second-pass shoulders within
///    ±shoulderSmoothing.
/// The closed-form chains run from the reference pose on instead of from each
/// window's start: the chained state (predicted shoulder, last elbow
/// orientation) forgets its start within a few samples, so the emitted samples
/// equal the window path's to rounding (the test bounds it).
struct OnlineReconstructor::Incremental {
    // Robot instants from the start of the reference pose on (front dropped in chunks).
    std::vector<double> robotT;
    std::vector<Eigen::Vector3d> elbowPos;  ///< Eq. 13 from the robot alone
    std::vector<LocalFit> elbowFit, shoulder1;
    Pass pass1;
    std::vector<Eigen::Vector3d> p1Pos, p2Pos;  ///< shoulders of the passes (0 where not solved)
    WindowResult w;                             ///< inst, pass (the second), shoulder, T_s0_w, usable
    // Sensor streams.
    std::vector<double> accT;
    std::vector<Eigen::Vector3d> accRaw, accSmoothed;
    std::vector<LocalFit> accFit;
    std::vector<double> margT;
    std::vector<Eigen::Quaterniond> margQ;
    // How many leading results of each stage are final.
    std::size_t nAcc = 0, nInst = 0, nP1 = 0, nS1 = 0, nP2 = 0, nS = 0;
    ClosedFormChain chain1, chain2;  ///< each pass's chain after its last final result
    std::unique_ptr<bool[]> flagBuf;
    std::size_t flagCap = 0;
    std::size_t recomputed = 0;  ///< closed forms solved (both passes), for the tests' bound

    const bool* flags(const Pass& pass, std::size_t n) {
        if (flagCap < n) {
            flagCap = std::max<std::size_t>(2 * n, 256);
            flagBuf.reset(new bool[flagCap]);
        }
        for (std::size_t k = 0; k < n; ++k) flagBuf[k] = pass.ok[k];
        return flagBuf.get();
    }

    void addRobot(const RobotSample& r, const ArmGeometry& nominal) {
        robotT.push_back(r.t);
        Instant x;
        x.t = r.t;
        x.T_r_ee = r.T_r_ee();
        elbowPos.push_back(x.T_r_ee * nominal.T_ee_w * Eigen::Vector3d(0.0, 0.0, -nominal.model.forearmLengthM));
        w.inst.push_back(x);
        elbowFit.emplace_back();
        shoulder1.emplace_back();
        pass1.est.emplace_back();
        pass1.ok.push_back(false);
        p1Pos.emplace_back(Eigen::Vector3d::Zero());
        p2Pos.emplace_back(Eigen::Vector3d::Zero());
        w.pass.est.emplace_back();
        w.pass.ok.push_back(false);
        w.shoulder.emplace_back();
        w.T_s0_w.emplace_back(Eigen::Isometry3d::Identity());
        w.usable.push_back(false);
    }
    void addAcc(const AccSample& a) {
        accT.push_back(a.t);
        accRaw.push_back(a.accMPerS2);
        accSmoothed.push_back(a.accMPerS2);
        accFit.emplace_back();
    }
    void addMarg(double t, const Eigen::Quaterniond& q) {
        margT.push_back(t);
        margQ.push_back(q);
    }

    /// Brings the final shoulder fit and the wrist poses of instants
    /// [sFrom, sEnd) up to date with the samples held (what processWindow over
    /// them gives), and every earlier stage as far as those need it.
    void process(std::size_t sFrom, std::size_t sEnd, const ArmGeometry& nominal, const Calibration& cal,
                 const ReconstructionParams& p) {
        const std::size_t n = robotT.size();
        if (sEnd == 0 || n == 0) return;
        const double hS = std::max(0.0, p.shoulderSmoothingHalfWindowS);
        const double h1 = kShoulderAccHalfWindowS;
        // What the fits of [0, sEnd) reach: the second pass up to e2, the first up to e1.
        const std::size_t e2 = std::max(sEnd, firstAfter(robotT, robotT[sEnd - 1] + hS));
        const std::size_t e1 = std::max(e2, firstAfter(robotT, robotT[e2 - 1] + h1));
        const std::size_t nA = accT.size();

        // Accelerometer smoothing of the acc samples the instants < e1 interpolate.
        const std::size_t aNeed = std::min(nA, firstAfter(accT, robotT[e1 - 1]) + 1);
        const bool accFits = p.accSmoothingHalfWindowS > 0.0;
        if (accFits && nAcc < aNeed) {
            localQuadraticFitRange(accT, accRaw, p.accSmoothingHalfWindowS, p.maxSensorGapS, {}, nAcc, aNeed, accFit);
            for (std::size_t i = nAcc; i < aNeed; ++i) accSmoothed[i] = accFit[i].valid ? accFit[i].value : accRaw[i];
        }
        std::size_t nAccNew = nAcc;
        if (!accFits) {
            nAccNew = nA;
        } else {
            while (nAccNew < aNeed && accT.back() > accT[nAccNew] + p.accSmoothingHalfWindowS) ++nAccNew;
        }

        // Instants [nInst, e1).
        if (nInst < e1) {
            localQuadraticFitRange(robotT, elbowPos, p.elbowAccHalfWindowS, p.maxSensorGapS, {}, nInst, e1, elbowFit);
        }
        for (std::size_t k = nInst; k < e1; ++k) {
            Instant& x = w.inst[k];
            x.spec.setZero();
            x.a_elbow.setZero();
            x.R_r_s0.setIdentity();
            x.flags = kReconOk;
            if (elbowFit[k].balanced(p.elbowAccHalfWindowS)) x.a_elbow = elbowFit[k].secondDerivative;
            const Bracket a = bracketAt(accT, x.t, p.maxSensorGapS);
            if (a.valid) {
                x.spec = (1.0 - a.alpha) * accSmoothed[a.lo] + a.alpha * accSmoothed[a.hi];
            } else {
                x.flags |= kReconAccMissing;
            }
            const Bracket g = bracketAt(margT, x.t, p.maxSensorGapS);
            if (g.valid) {
                const Eigen::Quaterniond q = margQ[g.lo].slerp(g.alpha, margQ[g.hi]);
                x.R_r_s0 = cal.shoulderOrientation(q);
            } else {
                x.flags |= kReconMargMissing;
            }
        }
        // An instant is final when its elbow fit has closed, and the acc and
        // MARG samples after it have arrived (the acc one's fit closed too).
        const double hE = std::max(0.0, p.elbowAccHalfWindowS);
        std::size_t nInstNew = nInst;
        while (nInstNew < e1) {
            const double t = robotT[nInstNew];
            if (!(robotT.back() > t + hE) || margT.empty() || !(margT.back() > t)) break;
            const std::size_t hiA = firstAfter(accT, t);
            if (hiA >= nA || hiA >= nAccNew) break;
            ++nInstNew;
        }

        const ArmGeometry g = calibratedGeometry(nominal, cal);
        // First pass [nP1, e1), chained from its last final result.
        const std::size_t nP1New = std::min(nInstNew, e1);
        {
            ClosedFormChain chain = chain1;
            for (std::size_t k = nP1; k < e1; ++k) {
                bool ok = false;
                closedFormStep(w.inst[k], g, cal, p, nullptr, nullptr, chain, pass1.est[k], ok);
                pass1.ok[k] = ok;
                p1Pos[k] = ok ? pass1.est[k].p_s_r : Eigen::Vector3d::Zero();
                ++recomputed;
                if (k + 1 == nP1New) chain1 = chain;
            }
        }
        // First shoulder fit [nS1, e2).
        if (nS1 < e2) {
            localQuadraticFitRange(std::span<const double>(robotT).first(e1),
                                   std::span<const Eigen::Vector3d>(p1Pos).first(e1), h1, p.maxSensorGapS,
                                   std::span<const bool>(flags(pass1, e1), e1), nS1, e2, shoulder1);
        }
        const auto closedFit = [&](std::size_t k, double h, std::size_t nFinalValues) {
            const double t = robotT[k];
            return robotT.back() > t + h && (nFinalValues >= n || robotT[nFinalValues] > t + h);
        };
        std::size_t nS1New = nS1;
        while (nS1New < e2 && closedFit(nS1New, h1, nP1New)) ++nS1New;
        // Second pass [nP2, e2).
        const std::size_t nP2New = std::min(nP1New, nS1New);
        {
            ClosedFormChain chain = chain2;
            for (std::size_t k = nP2; k < e2; ++k) {
                bool ok = false;
                closedFormStep(w.inst[k], g, cal, p, pass1.ok[k] ? &pass1.est[k] : nullptr, &shoulder1[k], chain,
                               w.pass.est[k], ok);
                w.pass.ok[k] = ok;
                p2Pos[k] = ok ? w.pass.est[k].p_s_r : Eigen::Vector3d::Zero();
                ++recomputed;
                if (k + 1 == nP2New) chain2 = chain;
            }
        }
        // Final shoulder fit and wrist poses [max(nS, sFrom), sEnd): the
        // samples before sFrom are emitted and read no more.
        const std::size_t s0 = std::max(nS, sFrom);
        if (s0 < sEnd) {
            if (p.shoulderSmoothingHalfWindowS > 0.0) {
                localQuadraticFitRange(std::span<const double>(robotT).first(e2),
                                       std::span<const Eigen::Vector3d>(p2Pos).first(e2),
                                       p.shoulderSmoothingHalfWindowS, p.maxSensorGapS,
                                       std::span<const bool>(flags(w.pass, e2), e2), s0, sEnd, w.shoulder);
            } else {
                for (std::size_t k = s0; k < sEnd; ++k) {
                    w.shoulder[k] = LocalFit();
                    w.shoulder[k].value = p2Pos[k];
                    w.shoulder[k].valid = w.pass.ok[k];
                }
            }
        }
        for (std::size_t k = s0; k < sEnd; ++k) {
            w.T_s0_w[k] = Eigen::Isometry3d::Identity();
            w.usable[k] = false;
            if (!w.pass.ok[k] || !w.shoulder[k].valid) continue;
            Eigen::Isometry3d T_r_s0 = Eigen::Isometry3d::Identity();
            T_r_s0.linear() = w.inst[k].R_r_s0;
            T_r_s0.translation() = w.shoulder[k].value;
            w.T_s0_w[k] = T_r_s0.inverse() * w.pass.est[k].T_r_w;
            w.usable[k] = true;
        }
        std::size_t nSNew = nS;
        while (nSNew < sEnd && closedFit(nSNew, hS, nP2New)) ++nSNew;
        nAcc = nAccNew;
        nInst = nInstNew;
        nP1 = nP1New;
        nS1 = nS1New;
        nP2 = nP2New;
        nS = nSNew;
    }

    /// Drops what no later update reads: everything more than a second
    /// before the oldest result that can still change or be emitted
    /// (`nextEmit`), in chunks (an erase moves the whole buffer).
    void trim(std::size_t nextEmit) {
        constexpr std::size_t kChunk = 256;
        constexpr double kKeepS = 1.0;
        if (robotT.empty()) return;
        const std::size_t kMin = std::min({nS, nextEmit, robotT.size() - 1});
        const double tKeep = robotT[kMin] - kKeepS;
        const std::size_t dropR = firstAtOrAfterT(robotT, tKeep);
        if (dropR >= kChunk) {
            const auto cut = [dropR](auto& v) { v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(dropR)); };
            cut(robotT);
            cut(elbowPos);
            cut(elbowFit);
            cut(shoulder1);
            cut(pass1.est);
            cut(pass1.ok);
            cut(p1Pos);
            cut(p2Pos);
            cut(w.inst);
            cut(w.pass.est);
            cut(w.pass.ok);
            cut(w.shoulder);
            cut(w.T_s0_w);
            cut(w.usable);
            nInst -= dropR;
            nP1 -= dropR;
            nS1 -= dropR;
            nP2 -= dropR;
            nS -= dropR;
        }
        const double tKeepAcc = nAcc < accT.size() ? std::min(tKeep, accT[nAcc] - kKeepS) : tKeep;
        const std::size_t dropA = firstAtOrAfterT(accT, tKeepAcc);
        if (dropA >= kChunk) {
            const auto cut = [dropA](auto& v) { v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(dropA)); };
            cut(accT);
            cut(accRaw);
            cut(accSmoothed);
            cut(accFit);
            nAcc -= dropA;
        }
        const std::size_t dropM = firstAtOrAfterT(margT, tKeep);
        if (dropM >= kChunk) {
            margT.erase(margT.begin(), margT.begin() + static_cast<std::ptrdiff_t>(dropM));
            margQ.erase(margQ.begin(), margQ.begin() + static_cast<std::ptrdiff_t>(dropM));
        }
    }
    static std::size_t firstAtOrAfterT(const std::vector<double>& v, double t) {
        return static_cast<std::size_t>(std::lower_bound(v.begin(), v.end(), t) - v.begin());
    }
    std::size_t held() const { return robotT.size() + accT.size() + margT.size(); }
};

OnlineReconstructor::OnlineReconstructor(const SessionMeta& meta, Params params)
    : m_meta(rightArmMeta(meta)),
      m_left(meta.side == ArmSide::Left),
      m_params(params),
      m_nominal(nominalGeometry(m_meta)),
      m_feeder(std::make_shared<Feeder>(params.reconstruction)),
      m_emitter(std::make_shared<Emitter>(ArmIkIntegrator(m_nominal.model, params.reconstruction.ik))),
      m_buffers(std::make_shared<Buffers>()) {
    if (!(params.latencyS >= 0.0) || !(params.windowS >= 1.0)) {
        throw std::invalid_argument("OnlineReconstructor: expected latencyS >= 0 and windowS >= 1 s");
    }
}

void OnlineReconstructor::addRobot(const RobotSample& sample) {
    if (!m_robot.empty() && !(sample.t > m_robot.back().t)) {
        ++m_dropped;
        return;
    }
    RobotSample s = sample;
    if (m_left) {
        s.p_r_ee = mirrorVector(s.p_r_ee);
        s.q_r_ee = mirrorQuaternion(s.q_r_ee);
    }
    m_robot.push_back(s);
}

void OnlineReconstructor::addArmAcc(const AccSample& sample) {
    if (!m_acc.empty() && !(sample.t > m_acc.back().t)) {
        ++m_dropped;
        return;
    }
    m_input.addArmAcc(sample);
    AccSample s = sample;
    if (m_left) s.accMPerS2 = mirrorVector(s.accMPerS2);
    m_acc.push_back(s);
}

void OnlineReconstructor::addShoulderMarg(const MargSample& sample) {
    if (!m_marg.empty() && !(sample.t > m_marg.back().t)) {
        ++m_dropped;
        return;
    }
    m_input.addShoulderMarg(sample);
    MargSample s = sample;
    if (m_left) {
        s.accMPerS2 = mirrorVector(s.accMPerS2);
        s.gyrRadPerS = mirrorAxialVector(s.gyrRadPerS);
        s.magUT = mirrorVector(s.magUT);
    }
    if (m_params.reconstruction.filter == MargFilterKind::Default && m_params.reconstruction.settledStart) {
        // Until calibration the raw samples are kept (the sensor calibration and
        // the filter's settled start need the dock and the reference pose);
        // afterwards the filter runs at the MARG's own rate as samples arrive.
        if (!m_calibrated) {
            m_marg.push_back(s);
            return;
        }
        s = m_calibration.sensor.apply(s);
    }
    // The filter runs at the MARG's own rate as samples arrive (as offline).
    m_margQ.push_back(m_feeder->feed(s));
    m_marg.push_back(s);
    m_margT.push_back(s.t);
}

void OnlineReconstructor::tryCalibrate() {
    const double tEnd = m_meta.referencePose.tEndS;
    if (m_robot.empty() || m_acc.empty() || m_marg.empty() || m_robot.back().t <= tEnd || m_acc.back().t <= tEnd ||
        m_marg.back().t <= tEnd) {
        return;
    }
    SessionData s;
    s.meta = m_meta;
    s.robot = m_robot;
    s.armAcc = m_acc;
    std::vector<double> robotT, accT;
    for (const auto& r : m_robot) robotT.push_back(r.t);
    for (const auto& a : m_acc) accT.push_back(a.t);
    try {
        if (m_params.reconstruction.filter == MargFilterKind::Default && m_params.reconstruction.settledStart) {
            // As offline: sensor calibration, settled start at the reference pose,
            // the filter over what has arrived since.
            const MargSensorCalibration sensor = chooseSensorCalibration(m_meta, m_marg);
            std::vector<MargSample> cal;
            cal.reserve(m_marg.size());
            for (const MargSample& x : m_marg) cal.push_back(sensor.apply(x));
            const SettledStart st = settledStart(m_meta, cal);
            m_feeder->startSettled(st.q_E_m_ref, st.accMean, st.magMean, st.dtS);
            m_margT.clear();
            m_margQ.clear();
            for (std::size_t i = st.firstRef; i < cal.size(); ++i) {
                m_margT.push_back(cal[i].t);
                m_margQ.push_back(m_feeder->feed(cal[i]));
            }
            m_marg.assign(cal.begin() + static_cast<std::ptrdiff_t>(st.firstRef), cal.end());
            MargTrack marg{m_margT, m_margQ};
            m_calibration = calibrateSession(s, m_nominal, marg, robotT, accT, m_params.reconstruction.refineAccMounting,
                                             &st.R_r_E);
            m_calibration.sensor = sensor;
            m_calibration.sensor.referenceFieldUT = st.magMean.norm();
        } else {
            MargTrack marg{m_margT, m_margQ};
            m_calibration = calibrateSession(s, m_nominal, marg, robotT, accT, m_params.reconstruction.refineAccMounting);
        }
    } catch (const std::invalid_argument& e) {
        m_calibrationStatus = e.what();
        return;
    }
    m_calibrationOut = m_calibration;
    if (m_left) m_calibrationOut.p_s_ref_r = mirrorVector(m_calibration.p_s_ref_r);
    m_calibrated = true;
    m_calibrationStatus.clear();
    // The integration starts at the reference pose, as offline.
    m_lastEmittedS = m_meta.referencePose.tStartS - 1e-9;
    trim(m_meta.referencePose.tStartS - 1.0);
}

void OnlineReconstructor::trim(double beforeS) {
    const auto cut = [beforeS](auto& v) {
        std::size_t k = 0;
        while (k < v.size() && v[k].t < beforeS) ++k;
        if (k > 0) v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k));
        return k;
    };
    cut(m_robot);
    cut(m_acc);
    const std::size_t k = cut(m_marg);
    m_margT.erase(m_margT.begin(), m_margT.begin() + static_cast<std::ptrdiff_t>(k));
    m_margQ.erase(m_margQ.begin(), m_margQ.begin() + static_cast<std::ptrdiff_t>(k));
}

std::vector<ReconstructedSample> OnlineReconstructor::update() {
    if (m_params.incremental) return updateIncremental();
    std::vector<ReconstructedSample> out;
    if (!m_calibrated) tryCalibrate();
    if (!m_calibrated || m_robot.size() < 2) return out;
    const double tEmitUntil = m_robot.back().t - m_params.latencyS;
    if (tEmitUntil <= m_lastEmittedS) return out;
    const double windowStart = std::max(m_meta.referencePose.tStartS, tEmitUntil - m_params.windowS);
    const auto firstRobot = static_cast<std::size_t>(
        std::lower_bound(m_robot.begin(), m_robot.end(), windowStart,
                         [](const RobotSample& r, double t) { return r.t < t; }) -
        m_robot.begin());
    WindowResult& w = m_buffers->window;
    processWindow(std::span<const RobotSample>(m_robot).subspan(firstRobot), m_acc, m_margT, m_margQ, m_nominal,
                  m_calibration, m_params.reconstruction, w, m_buffers->workspace);
    for (std::size_t k = 0; k < w.inst.size(); ++k) {
        const double t = w.inst[k].t;
        if (t <= m_lastEmittedS || t > tEmitUntil) continue;
        ReconstructedSample s = emitSample(w, k, m_nominal, m_params.reconstruction, *m_emitter);
        m_lastEmittedS = t;
        if (t < m_meta.referencePose.tEndS) continue;
        if (m_left) mirrorOutput(s);
        out.push_back(s);
    }
    trim(tEmitUntil - m_params.windowS - 1.0);
    return out;
}

std::vector<ReconstructedSample> OnlineReconstructor::updateIncremental() {
    std::vector<ReconstructedSample> out;
    if (!m_calibrated) {
        tryCalibrate();
        if (!m_calibrated) return out;
        m_inc = std::make_shared<Incremental>();
    }
    Incremental& inc = *m_inc;
    // Take over what arrived since the last update; the owner's buffers keep
    // only their last sample (the order check of add*()).
    const double robotFrom = inc.robotT.empty() ? m_meta.referencePose.tStartS : inc.robotT.back();
    for (const RobotSample& r : m_robot) {
        if (inc.robotT.empty() ? r.t >= robotFrom : r.t > robotFrom) inc.addRobot(r, m_nominal);
    }
    for (const AccSample& a : m_acc) {
        if (inc.accT.empty() || a.t > inc.accT.back()) inc.addAcc(a);
    }
    for (std::size_t i = 0; i < m_margT.size(); ++i) {
        if (inc.margT.empty() || m_margT[i] > inc.margT.back()) inc.addMarg(m_margT[i], m_margQ[i]);
    }
    const auto keepLast = [](auto& v) {
        if (v.size() > 1) v.erase(v.begin(), v.end() - 1);
    };
    keepLast(m_robot);
    keepLast(m_acc);
    keepLast(m_marg);
    keepLast(m_margT);
    keepLast(m_margQ);
    const std::size_t n = inc.robotT.size();
    if (n < 2) return out;
    const double tEmitUntil = inc.robotT.back() - m_params.latencyS;
    if (tEmitUntil <= m_lastEmittedS) return out;
    const std::size_t nextEmit = firstAfter(inc.robotT, m_lastEmittedS);
    const std::size_t kEnd = firstAfter(inc.robotT, tEmitUntil);
    if (kEnd > nextEmit) {
        inc.process(nextEmit, std::min(n, kEnd + 1), m_nominal, m_calibration, m_params.reconstruction);
        for (std::size_t k = nextEmit; k < kEnd; ++k) {
            ReconstructedSample s = emitSample(inc.w, k, m_nominal, m_params.reconstruction, *m_emitter);
            m_lastEmittedS = inc.robotT[k];
            if (s.tS < m_meta.referencePose.tEndS) continue;
            if (m_left) mirrorOutput(s);
            out.push_back(s);
        }
    }
    inc.trim(firstAfter(inc.robotT, m_lastEmittedS));
    return out;
}

std::size_t OnlineReconstructor::heldSamples() const {
    std::size_t held = m_robot.size() + m_acc.size() + m_marg.size();
    if (m_inc) held += m_inc->held();
    return held;
}

std::size_t OnlineReconstructor::closedFormsSolved() const { return m_inc ? m_inc->recomputed : 0; }

ArmTrackPoint toTrackPoint(const ReconstructedSample& s) {
    ArmTrackPoint p;
    p.tS = s.tS;
    p.qRad = s.qRad;
    p.p_s_r = s.p_s_r;
    p.p_hand_r = s.p_hand_r;
    // Statistics (ROM, compensation) use only settled samples.
    p.valid = s.valid() && (s.flags & kReconMargRecovering) == 0;
    return p;
}

std::vector<ArmTrackPoint> toTrack(const ReconstructionResult& result) {
    std::vector<ArmTrackPoint> track;
    track.reserve(result.samples.size());
    for (const auto& s : result.samples) track.push_back(toTrackPoint(s));
    return track;
}

}  // namespace armrehab::core
