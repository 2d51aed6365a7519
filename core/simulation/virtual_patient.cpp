// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/simulation/virtual_patient.h"

#include "core/io/csv_writer.h"
#include "core/kinematics/arm_side.h"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace armrehab::core::sim {

namespace {

constexpr double kPi = EIGEN_PI;
const Eigen::Vector3d kGravity_r(0.0, 0.0, -9.81);

std::string fmt(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6);
    return std::string(buf, r.ptr);
}

// ---------------------------------------------------------------- random numbers
// Own generator and normal deviates (SplitMix64 + Box–Muller), so that the
// output is identical on every standard library, and one independent stream
// per purpose, so that changing e.g. the drop rate leaves the noise unchanged.
class Rng {
public:
    Rng(std::uint64_t seed, std::uint64_t stream) : m_state(seed * 0x9E3779B97F4A7C15ULL + stream * 0xD1B54A32D192ED03ULL) {
        for (int i = 0; i < 4; ++i) (void)next();
    }
    std::uint64_t next() {
        std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31);
    }
    /// Uniform in [0, 1).
    double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    double normal() {
        if (m_hasSpare) {
            m_hasSpare = false;
            return m_spare;
        }
        double u1 = uniform();
        while (u1 <= 0.0) u1 = uniform();
        const double u2 = uniform();
        const double r = std::sqrt(-2.0 * std::log(u1));
        m_spare = r * std::sin(2.0 * kPi * u2);
        m_hasSpare = true;
        return r * std::cos(2.0 * kPi * u2);
    }
    Eigen::Vector3d normal3() {
        const double a = normal();
        const double b = normal();
        const double c = normal();
        return {a, b, c};
    }

private:
    std::uint64_t m_state;
    bool m_hasSpare = false;
    double m_spare = 0.0;
};

enum RngStream : std::uint64_t {
    kRobotTiming = 1,
    kRobotNoise,
    kAccTiming,
    kAccNoise,
    kMargTiming,
    kMargNoise,
    kSchedule,
    kMounting,
    kWobble,
};

// ---------------------------------------------------------------- helpers

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d S;
    S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return S;
}

Eigen::Matrix3d expSo3(const Eigen::Vector3d& w) {
    const double a = w.norm();
    if (a < 1e-300) return Eigen::Matrix3d::Identity();
    return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

Eigen::Vector3d logSo3(const Eigen::Matrix3d& R) {
    const Eigen::AngleAxisd aa(R);
    return aa.angle() * aa.axis();
}

/// Minimum-jerk profile σ(s) = 10s³ − 15s⁴ + 6s⁵ on [0, 1] and its derivative.
double minJerk(double s) {
    s = std::clamp(s, 0.0, 1.0);
    return s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
}
double minJerkRate(double s) {
    if (s <= 0.0 || s >= 1.0) return 0.0;
    return 30.0 * s * s * (1.0 - s) * (1.0 - s);
}

/// Shoulder frame in the patient frame P (x right, y forward, z up): upper arm
/// (−y of s0) down, forearm (−z of s0) forward at q = 0.
Eigen::Matrix3d R_P_s0() {
    Eigen::Matrix3d R;
    R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    return R;
}

Eigen::Vector3d mirrorIfLeft(bool left, const Eigen::Vector3d& v) { return left ? mirrorVector(v) : v; }

// ---------------------------------------------------------------- the world

/// A segment of the hand path.
struct PathSegment {
    double t0 = 0.0;
    double t1 = 0.0;
    Eigen::Vector3d from = Eigen::Vector3d::Zero();
    Eigen::Vector3d to = Eigen::Vector3d::Zero();
    bool moving = false;
    int movement = 0;                                   ///< 1-based, 0 = approach / none
    int target = -1;
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();  ///< horizontal unit vector centre → target
    enum class Trunk { None, Rising, Full, Falling } trunk = Trunk::None;
};

/// Kinematic state of the (right-arm twin) world at one instant.
struct WorldState {
    Eigen::Isometry3d T_r_s0 = Eigen::Isometry3d::Identity();
    JointVector q = JointVector::Zero();
    ArmKinematics kin;
    Eigen::Isometry3d T_r_ee = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d T_r_acc = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d T_r_m = Eigen::Isometry3d::Identity();
    Phase phase = Phase::Dock;
    int movement = 0;
    int target = -1;
};

class World {
public:
    /// `s` is the right-arm twin scenario (already mirrored for a left arm).
    explicit World(const Scenario& s);

    WorldState at(double t) const;

    [[nodiscard]] double sessionEnd() const { return m_tEnd; }
    [[nodiscard]] double exerciseStart() const { return m_tExercise; }
    [[nodiscard]] double referenceStart() const { return m_tRefStart; }
    [[nodiscard]] double dockStart() const { return m_tRotEnd; }
    [[nodiscard]] double dockEnd() const { return m_tDockEnd; }
    /// The turning part of the magnetometer-calibration phase (lift and set-down excluded).
    [[nodiscard]] TimeInterval magRotationInterval() const {
        const double lift = std::min(1.5, 0.2 * m_tRotEnd);
        return {lift, m_tRotEnd - lift};
    }
    [[nodiscard]] const std::vector<MovementTruth>& movements() const { return m_movements; }
    [[nodiscard]] const Eigen::Isometry3d& T_ee_w() const { return m_T_ee_w; }
    [[nodiscard]] const Eigen::Matrix3d& R_r_s0_ref() const { return m_R_r_s0_ref; }
    [[nodiscard]] const Eigen::Vector3d& shoulderRef() const { return m_p_s0_ref; }
    [[nodiscard]] const Eigen::Matrix3d& R_e_acc_true() const { return m_R_e_acc_true; }
    [[nodiscard]] const Eigen::Vector3d& p_e_acc() const { return m_p_e_acc; }
    [[nodiscard]] const Eigen::Matrix3d& R_s0_m() const { return m_R_s0_m; }
    [[nodiscard]] const Eigen::Vector3d& p_s0_m() const { return m_p_s0_m; }

private:
    void buildSchedule(Rng& rng);
    const PathSegment* segmentAt(double t) const;
    void handleAt(double t, Eigen::Vector3d& handle, double& speedFraction, double& trunkFraction,
                  const PathSegment*& seg) const;
    Eigen::Isometry3d shoulderAt(double trunkFraction, const PathSegment* seg) const;
    JointVector solveIk(const Eigen::Isometry3d& T_r_s0, const Eigen::Vector3d& handle, JointVector q,
                        double t) const;
    JointVector warmStart(double t) const;

    const Scenario& m_s;
    ArmModel m_model;
    double m_tRotEnd, m_tDockEnd, m_tCarryEnd, m_tRefStart, m_tExercise, m_tEnd;
    Eigen::Matrix3d m_R_r_P;
    Eigen::Matrix3d m_R_r_s0_ref;
    Eigen::Vector3d m_p_s0_ref;
    Eigen::Vector3d m_handleRef;
    Eigen::Isometry3d m_T_ee_w;
    Eigen::Isometry3d m_T_w_ee;
    Eigen::Matrix3d m_R_e_acc_true;
    Eigen::Vector3d m_p_e_acc;
    Eigen::Matrix3d m_R_s0_m;
    Eigen::Vector3d m_p_s0_m;
    std::array<double, 6> m_wobblePhase{};
    std::vector<PathSegment> m_segments;
    std::vector<MovementTruth> m_movements;
    // Joint angles along the exercise on a 10 ms grid: warm starts that keep
    // Newton's method on the one continuous branch wherever it is evaluated.
    double m_gridStep = 0.01;
    std::vector<JointVector> m_grid;
};

World::World(const Scenario& s) : m_s(s) {
    m_model.upperArmLengthM = s.upperArmLengthM;
    m_model.forearmLengthM = s.forearmLengthM;
    m_model.validate();
    const Timeline& tl = s.timeline;
    m_tRotEnd = tl.magRotationS;
    m_tDockEnd = m_tRotEnd + tl.dockS;
    m_tCarryEnd = m_tDockEnd + tl.carryS;
    m_tRefStart = m_tCarryEnd + tl.settleS;
    m_tExercise = m_tRefStart + tl.referenceS;

    // Reference posture: handle at its reference pose (yaw only), q = 0.
    m_R_r_P = Eigen::AngleAxisd(s.patientYawRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    m_R_r_s0_ref = m_R_r_P * Eigen::AngleAxisd(-s.referenceAbductionRad, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                   Eigen::AngleAxisd(s.referenceFlexionRad, Eigen::Vector3d::UnitX()).toRotationMatrix() * R_P_s0();
    m_handleRef = std::isnan(s.referenceHandle_r.x()) ? s.exercise.center_r : s.referenceHandle_r;
    if (std::abs(m_handleRef.z() - s.exercise.center_r.z()) > 1e-9) {
        throw std::invalid_argument("scenario: expected the reference handle at the exercise plane height z = " +
                                    fmt(s.exercise.center_r.z()) + " m (planar robot), got z = " +
                                    fmt(m_handleRef.z()) + " m");
    }
    const ArmKinematics k0 = forwardKinematics(m_model, JointVector::Zero());
    const Eigen::Matrix3d R_r_ee_ref = Eigen::AngleAxisd(s.handleYawRefRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    m_T_ee_w = Eigen::Isometry3d::Identity();
    m_T_ee_w.linear() = R_r_ee_ref.transpose() * m_R_r_s0_ref * k0.T_s0_w().linear();
    m_T_ee_w.translation() = s.p_ee_w;
    m_T_w_ee = m_T_ee_w.inverse();
    const Eigen::Vector3d p_r_w_ref = m_handleRef + R_r_ee_ref * s.p_ee_w;
    m_p_s0_ref = p_r_w_ref - m_R_r_s0_ref * k0.T_s0_w().translation();

    // Sensors' true mountings.
    Rng mountRng(s.seed, kMounting);
    Eigen::Vector3d axis = s.armAcc.mountingErrorAxis;
    if (axis.norm() < 1e-12) {
        // Random tilt axis in the sensor's x–z plane (a tilt changes how gravity is seen).
        const double a = mountRng.uniform(0.0, 2.0 * kPi);
        axis = Eigen::Vector3d(std::cos(a), 0.0, std::sin(a));
    }
    m_R_e_acc_true = s.armAcc.R_e_acc * Eigen::AngleAxisd(s.armAcc.mountingErrorRad, axis.normalized()).toRotationMatrix();
    if (std::isnan(s.armAcc.p_e_acc.x())) {
        // Middle of the upper arm, 4 cm to the lateral side (x of P at q = 0).
        const Eigen::Vector3d lateral_e = (m_R_r_s0_ref * k0.T_s0_e().linear()).transpose() * m_R_r_P.col(0);
        m_p_e_acc = Eigen::Vector3d(0.0, 0.5 * s.upperArmLengthM, 0.0) + 0.04 * lateral_e;
    } else {
        m_p_e_acc = s.armAcc.p_e_acc;
    }
    m_R_s0_m = m_R_r_s0_ref.transpose() * m_R_r_P * s.marg.R_P_m;
    m_p_s0_m = m_R_r_s0_ref.transpose() * m_R_r_P * s.marg.offsetP;

    Rng wobbleRng(s.seed, kWobble);
    for (double& p : m_wobblePhase) p = wobbleRng.uniform(0.0, 2.0 * kPi);

    Rng scheduleRng(s.seed, kSchedule);
    buildSchedule(scheduleRng);

    // Track the joints along the exercise from q = 0.
    const auto n = static_cast<std::size_t>(std::ceil((m_tEnd - m_tExercise) / m_gridStep)) + 2;
    m_grid.resize(n);
    JointVector q = JointVector::Zero();
    for (std::size_t i = 0; i < n; ++i) {
        const double t = m_tExercise + static_cast<double>(i) * m_gridStep;
        Eigen::Vector3d h;
        double speed = 0.0;
        double trunk = 0.0;
        const PathSegment* seg = nullptr;
        handleAt(t, h, speed, trunk, seg);
        q = solveIk(shoulderAt(trunk, seg), h, q, t);
        m_grid[i] = q;
    }
}

void World::buildSchedule(Rng& rng) {
    const ExerciseParams& e = m_s.exercise;
    const bool left = m_s.side == ArmSide::Left;  // twin geometry: targets are mirrored
    auto vary = [&](double d) { return d * (1.0 + e.durationVariation * rng.uniform(-1.0, 1.0)); };
    double t = m_tExercise;
    if ((m_handleRef - e.center_r).norm() > 1e-9) {
        PathSegment a;
        a.t0 = t;
        a.t1 = t + e.approachS;
        a.from = m_handleRef;
        a.to = e.center_r;
        a.moving = true;
        m_segments.push_back(a);
        t = a.t1;
        PathSegment hold;
        hold.t0 = t;
        hold.t1 = t + e.holdCenterS;
        hold.from = hold.to = e.center_r;
        m_segments.push_back(hold);
        t = hold.t1;
    }
    std::vector<int> order;
    for (std::size_t i = 0; i < e.targetOrder.size(); ++i) {
        const int k = e.targetOrder[i];
        if (k < 0 || k >= e.targets) {
            throw std::invalid_argument("scenario: exercise.target_order[" + std::to_string(i) + "]: expected a target index in [0, " +
                                        std::to_string(e.targets - 1) + "], got " + std::to_string(k));
        }
    }
    for (int m = 0; m < e.movements; ++m) {
        if (!e.targetOrder.empty()) {
            order.push_back(e.targetOrder[static_cast<std::size_t>(m) % e.targetOrder.size()]);
        } else {
            order.push_back(e.randomOrder ? static_cast<int>(rng.next() % static_cast<std::uint64_t>(e.targets))
                                          : m % e.targets);
        }
    }
    for (int m = 0; m < e.movements; ++m) {
        const int k = order[static_cast<std::size_t>(m)];
        // Target angle in the real robot frame; the twin sees its mirror image.
        const double angle = e.firstTargetRad + 2.0 * kPi * k / e.targets;
        Eigen::Vector3d offset(e.radiusM * std::cos(angle), e.radiusM * std::sin(angle), 0.0);
        offset = mirrorIfLeft(left, offset);
        const Eigen::Vector3d target = e.center_r + offset;
        const Eigen::Vector3d dir = offset.normalized();
        MovementTruth mv;
        mv.index = m + 1;
        mv.target = k;
        mv.target_r = target;
        mv.tStartS = t;
        PathSegment out;
        out.t0 = t;
        out.t1 = t + vary(e.outS);
        out.from = e.center_r;
        out.to = target;
        out.moving = true;
        out.trunk = PathSegment::Trunk::Rising;
        PathSegment holdT;
        holdT.t0 = out.t1;
        holdT.t1 = out.t1 + vary(e.holdTargetS);
        holdT.from = holdT.to = target;
        holdT.trunk = PathSegment::Trunk::Full;
        PathSegment back;
        back.t0 = holdT.t1;
        back.t1 = holdT.t1 + vary(e.backS);
        back.from = target;
        back.to = e.center_r;
        back.moving = true;
        back.trunk = PathSegment::Trunk::Falling;
        PathSegment holdC;
        holdC.t0 = back.t1;
        holdC.t1 = back.t1 + vary(e.holdCenterS);
        holdC.from = holdC.to = e.center_r;
        for (PathSegment* p : {&out, &holdT, &back, &holdC}) {
            p->movement = m + 1;
            p->target = k;
            p->direction = dir;
            m_segments.push_back(*p);
        }
        mv.tAtTargetS = out.t1;
        mv.tLeaveTargetS = holdT.t1;
        mv.tAtCenterS = back.t1;
        mv.tEndS = holdC.t1;
        m_movements.push_back(mv);
        t = holdC.t1;
    }
    m_tEnd = t + e.tailS;
}

const PathSegment* World::segmentAt(double t) const {
    if (m_segments.empty() || t < m_segments.front().t0 || t >= m_segments.back().t1) return nullptr;
    const auto it = std::upper_bound(m_segments.begin(), m_segments.end(), t,
                                     [](double v, const PathSegment& s) { return v < s.t0; });
    return &*(it - 1);
}

void World::handleAt(double t, Eigen::Vector3d& handle, double& speedFraction, double& trunkFraction,
                     const PathSegment*& seg) const {
    seg = segmentAt(t);
    speedFraction = 0.0;
    trunkFraction = 0.0;
    if (seg == nullptr) {
        handle = t < m_tExercise ? m_handleRef : m_s.exercise.center_r;
        return;
    }
    const double duration = seg->t1 - seg->t0;
    const double s = (t - seg->t0) / duration;
    const double sigma = seg->moving ? minJerk(s) : 0.0;
    handle = seg->from + (seg->to - seg->from) * sigma;
    if (seg->moving) speedFraction = minJerkRate(s) / 1.875;  // peak of σ' is 1.875
    switch (seg->trunk) {
        case PathSegment::Trunk::None: trunkFraction = 0.0; break;
        case PathSegment::Trunk::Rising: trunkFraction = sigma; break;
        case PathSegment::Trunk::Full: trunkFraction = 1.0; break;
        case PathSegment::Trunk::Falling: trunkFraction = 1.0 - sigma; break;
    }
}

Eigen::Isometry3d World::shoulderAt(double c, const PathSegment* seg) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = m_R_r_s0_ref;
    T.translation() = m_p_s0_ref;
    if (seg == nullptr || c <= 0.0) return T;
    const TrunkParams& tr = m_s.trunk;
    const Eigen::Vector3d d = seg->direction;
    const Eigen::Vector3d lateral = m_R_r_P.col(0);
    const Eigen::Vector3d leanAxis = Eigen::Vector3d::UnitZ().cross(d).normalized();
    // Leaning towards d tilts z towards d; a target on the far side of the body
    // twists the trunk towards it (counter-clockwise for a target on the left).
    const Eigen::Matrix3d R_trunk =
        (Eigen::AngleAxisd(-tr.twistPeakRad * c * d.dot(lateral), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(tr.leanPeakRad * c, leanAxis))
            .toRotationMatrix();
    T.linear() = R_trunk * m_R_r_s0_ref;
    T.translation() = m_p_s0_ref + tr.translationPeakM * c * d;
    return T;
}

JointVector World::solveIk(const Eigen::Isometry3d& T_r_s0, const Eigen::Vector3d& handle, JointVector q,
                           double t) const {
    // Hard constraint: handle position = path point (3 equations). The two
    // remaining degrees of freedom minimise the posture cost
    //   f(q) = ½ (|z_ee,xy| / σ_tilt)² + ½ |q / σ_q|²,
    // which keeps the handle as vertical as the rigid wrist allows and the
    // joints near the reference posture (docs/simulation.md, "Arm motion").
    // Newton's method on the KKT conditions ∇f + J1ᵀλ = 0, r1 = 0; the
    // Hessian of the Lagrangian by central differences of its gradient.
    const double wTilt = 1.0 / (m_s.handleTiltSigmaRad * m_s.handleTiltSigmaRad);
    const double wQ = 1.0 / (m_s.postureSigmaRad * m_s.postureSigmaRad);
    const Eigen::Vector3d p_w_ee = m_T_w_ee.translation();
    const Eigen::Matrix3d R_w_ee = m_T_w_ee.linear();
    const Eigen::Matrix3d R = T_r_s0.linear();
    using Vec5 = Eigen::Matrix<double, 5, 1>;
    struct Eval {
        Eigen::Vector3d r1;
        Eigen::Matrix<double, 3, 5> J1;
        Vec5 gradF;
    };
    ArmKinematics k;
    const auto evaluate = [&](const JointVector& qq) {
        forwardKinematics(m_model, qq, k);
        const Eigen::Isometry3d T_r_w = T_r_s0 * k.T_s0_w();
        const Eigen::Vector3d lever = T_r_w.linear() * p_w_ee;
        const Eigen::Vector3d z = T_r_w.linear() * R_w_ee.col(2);
        const ArmJacobian J = geometricJacobian(k);
        const Eigen::Matrix<double, 3, 5> Jv = R * J.topRows<3>();
        const Eigen::Matrix<double, 3, 5> Jw = R * J.bottomRows<3>();
        Eval e;
        e.r1 = T_r_w.translation() + lever - handle;
        e.J1 = Jv - skew(lever) * Jw;
        const Eigen::Matrix<double, 2, 5> J2 = (-skew(z) * Jw).topRows<2>();
        e.gradF = wTilt * J2.transpose() * Eigen::Vector2d(z.x(), z.y()) + wQ * qq;
        return e;
    };
    Eval e = evaluate(q);
    Eigen::Vector3d lambda = -(e.J1 * e.J1.transpose()).ldlt().solve(e.J1 * e.gradF);
    double residual = 0.0;
    double step = 0.0;
    for (int it = 0; it < 60; ++it) {
        Eigen::Matrix<double, 8, 1> F;
        F.head<5>() = e.gradF + e.J1.transpose() * lambda;
        F.tail<3>() = e.r1;
        residual = e.r1.norm();
        Eigen::Matrix<double, 8, 8> M = Eigen::Matrix<double, 8, 8>::Zero();
        constexpr double h = 1e-6;
        for (int i = 0; i < kArmDof; ++i) {
            JointVector qp = q;
            JointVector qm = q;
            qp[i] += h;
            qm[i] -= h;
            const Eval ep = evaluate(qp);
            const Eval em = evaluate(qm);
            M.block<5, 1>(0, i) =
                ((ep.gradF + ep.J1.transpose() * lambda) - (em.gradF + em.J1.transpose() * lambda)) / (2.0 * h);
        }
        M.topRightCorner<5, 3>() = e.J1.transpose();
        M.bottomLeftCorner<3, 5>() = e.J1;
        const Eigen::Matrix<double, 8, 1> dx = -M.partialPivLu().solve(F);
        Vec5 dq = dx.head<5>();
        step = dq.norm();
        // Limit the step so a poor warm start cannot jump branches.
        const double scale = step > 0.2 ? 0.2 / step : 1.0;
        q += scale * dq;
        lambda += scale * dx.tail<3>();
        e = evaluate(q);
        residual = e.r1.norm();
        if (step < 1e-13 && residual < 1e-13) break;
    }
    if (residual > 1e-10 || step > 1e-10 || !std::isfinite(residual)) {
        throw std::invalid_argument("scenario: the arm cannot hold the handle at t = " + fmt(t) + " s (handle " +
                                    fmt(handle.x()) + ", " + fmt(handle.y()) + ", " + fmt(handle.z()) +
                                    "; residual " + fmt(residual) + " m): expected a reachable target");
    }
    if (!m_model.limits.contains(q, 1e-9)) {
        int worst = 0;
        for (int i = 1; i < kArmDof; ++i) {
            if (std::abs(q[i]) > std::abs(q[worst])) worst = i;
        }
        throw std::invalid_argument("scenario: at t = " + fmt(t) + " s the handle needs q" + std::to_string(worst + 1) +
                                    " = " + fmt(q[worst] * 180.0 / kPi) +
                                    " deg: expected every joint within [-90, 90] deg (move the targets closer or "
                                    "change the arm lengths)");
    }
    return q;
}

JointVector World::warmStart(double t) const {
    const double x = (t - m_tExercise) / m_gridStep;
    const auto i = static_cast<std::size_t>(std::clamp(std::round(x), 0.0, static_cast<double>(m_grid.size() - 1)));
    return m_grid[i];
}

WorldState World::at(double t) const {
    WorldState w;
    Eigen::Vector3d handle;
    double speed = 0.0;
    double trunk = 0.0;
    const PathSegment* seg = nullptr;
    handleAt(t, handle, speed, trunk, seg);
    w.T_r_s0 = shoulderAt(trunk, seg);
    if (t < m_tExercise) {
        w.q = m_s.referenceQRad;
    } else {
        w.q = m_grid.empty() ? JointVector::Zero().eval() : solveIk(w.T_r_s0, handle, warmStart(t), t);
        if (!m_s.referenceQRad.isZero(0.0) && !m_grid.empty() && t < m_tExercise + m_s.referenceReleaseS) {
            // Leaving the held posture: the offset from the exercise's posture fades out.
            w.q += (m_s.referenceQRad - m_grid.front()) * (1.0 - minJerk((t - m_tExercise) / m_s.referenceReleaseS));
        }
    }
    forwardKinematics(m_model, w.q, w.kin);
    w.T_r_ee = w.T_r_s0 * w.kin.T_s0_w() * m_T_w_ee;
    w.phase = t < m_tRotEnd    ? Phase::MagRotation
              : t < m_tDockEnd   ? Phase::Dock
              : t < m_tCarryEnd ? Phase::Carry
              : t < m_tRefStart ? Phase::Settle
              : t < m_tExercise ? Phase::Reference
              : (m_movements.empty() || t >= m_movements.back().tEndS) ? Phase::Tail
                                                                       : Phase::Exercise;
    if (seg != nullptr) {
        w.movement = seg->movement;
        w.target = seg->movement > 0 ? seg->target : -1;
    }

    // Accelerometer on the upper arm, with soft-tissue wobble.
    Eigen::Isometry3d T_e_acc = Eigen::Isometry3d::Identity();
    const ArmAccParams& a = m_s.armAcc;
    Eigen::Matrix3d R_e_acc = m_R_e_acc_true;
    Eigen::Vector3d p_e_acc = m_p_e_acc;
    if (speed > 0.0 && (a.wobbleAngleRad > 0.0 || a.wobbleTranslationM > 0.0)) {
        const double ph = 2.0 * kPi * a.wobbleFrequencyHz * t;
        const Eigen::Vector3d rot(std::sin(ph + m_wobblePhase[0]), std::sin(ph + m_wobblePhase[1]),
                                  std::sin(ph + m_wobblePhase[2]));
        const Eigen::Vector3d tra(std::sin(ph + m_wobblePhase[3]), std::sin(ph + m_wobblePhase[4]),
                                  std::sin(ph + m_wobblePhase[5]));
        R_e_acc = R_e_acc * expSo3(a.wobbleAngleRad * speed * rot);
        p_e_acc = p_e_acc + a.wobbleTranslationM * speed * tra;
    }
    T_e_acc.linear() = R_e_acc;
    T_e_acc.translation() = p_e_acc;
    w.T_r_acc = w.T_r_s0 * w.kin.T_s0_e() * T_e_acc;

    // MARG: dock, hand carry, shoulder.
    Eigen::Isometry3d T_s0_m = Eigen::Isometry3d::Identity();
    T_s0_m.linear() = m_R_s0_m;
    T_s0_m.translation() = m_p_s0_m;
    if (t <= m_tDockEnd || t < m_tCarryEnd) {
        Eigen::Isometry3d dock = Eigen::Isometry3d::Identity();
        dock.linear() = m_s.marg.R_r_m_dock;
        dock.translation() = m_s.marg.dockPosition_r;
        if (t < m_tRotEnd) {
            // Magnetometer calibration by hand: lifted 0.5 m above the dock
            // (out of its distorted field), turned through Z–Y–Z angles of
            // 5, 2 and 7 full turns (about 95 % of the directions of the field in the
            // sensor), and set down on the dock again.
            const TimeInterval turning = magRotationInterval();
            const double lift = turning.tStartS;
            const double up = minJerk(t / lift) - minJerk((t - turning.tEndS) / lift);
            const double sigma = minJerk((t - turning.tStartS) / turning.durationS());
            const Eigen::Matrix3d turn = (Eigen::AngleAxisd(5.0 * 2.0 * kPi * sigma, Eigen::Vector3d::UnitZ()) *
                                          Eigen::AngleAxisd(2.0 * 2.0 * kPi * sigma, Eigen::Vector3d::UnitY()) *
                                          Eigen::AngleAxisd(7.0 * 2.0 * kPi * sigma, Eigen::Vector3d::UnitZ()))
                                             .toRotationMatrix();
            w.T_r_m.linear() = dock.linear() * turn;
            w.T_r_m.translation() = dock.translation() + 0.5 * up * Eigen::Vector3d::UnitZ();
        } else if (t <= m_tDockEnd) {
            w.T_r_m = dock;
        } else {
            Eigen::Isometry3d shoulderRef = Eigen::Isometry3d::Identity();
            shoulderRef.linear() = m_R_r_s0_ref;
            shoulderRef.translation() = m_p_s0_ref;
            const Eigen::Isometry3d onShoulder = shoulderRef * T_s0_m;
            const double s = (t - m_tDockEnd) / (m_tCarryEnd - m_tDockEnd);
            const double sigma = minJerk(s);
            // Carried in an arc 15 cm high, turned over the way.
            const Eigen::Vector3d p = dock.translation() + (onShoulder.translation() - dock.translation()) * sigma +
                                      0.15 * std::sin(kPi * sigma) * Eigen::Vector3d::UnitZ();
            const Eigen::Vector3d wiggleAxis = Eigen::Vector3d(1.0, 1.0, 0.3).normalized();
            const Eigen::Matrix3d R = dock.linear() * expSo3(sigma * logSo3(dock.linear().transpose() * onShoulder.linear())) *
                                      expSo3(0.35 * std::sin(kPi * sigma) * std::sin(2.0 * kPi * sigma) * wiggleAxis);
            w.T_r_m.linear() = R;
            w.T_r_m.translation() = p;
        }
    } else {
        w.T_r_m = w.T_r_s0 * T_s0_m;
    }
    return w;
}

// ---------------------------------------------------------------- sampling

/// Sampling instants of one stream on [0, tEnd], after jitter, drops and gaps.
std::vector<double> sampleTimes(const StreamTiming& tm, double tEnd, double exerciseStart, Rng& rng,
                                bool randomPhase, std::vector<TimeInterval>& gapsOut) {
    gapsOut = tm.gaps;
    for (int g = 0; g < tm.randomGaps; ++g) {
        const double latest = std::max(exerciseStart, tEnd - tm.randomGapDurationS - 1.0);
        const double start = rng.uniform(exerciseStart, latest);
        gapsOut.push_back({start, start + tm.randomGapDurationS});
    }
    const double period = 1.0 / tm.rateHz;
    const double phase = randomPhase ? rng.uniform(0.0, period) : 0.0;
    const double maxJitter = 0.45 * period;
    std::vector<double> times;
    times.reserve(static_cast<std::size_t>(tEnd * tm.rateHz) + 2);
    for (std::size_t k = 0;; ++k) {
        const double nominal = phase + static_cast<double>(k) * period;
        if (nominal > tEnd) break;
        double t = nominal;
        if (tm.jitterS > 0.0) t += std::clamp(tm.jitterS * rng.normal(), -maxJitter, maxJitter);
        const bool dropped = tm.dropProbability > 0.0 && rng.uniform() < tm.dropProbability;
        if (dropped || t < 0.0 || t > tEnd) continue;
        bool inGap = false;
        for (const TimeInterval& g : gapsOut) inGap = inGap || (t >= g.tStartS && t < g.tEndS);
        if (inGap) continue;
        times.push_back(t);
    }
    return times;
}

/// Specific force at the origin of a frame given its pose function: R_r_sᵀ (p̈ − g),
/// p̈ by the fourth-order central difference (step h).
template <typename PoseFn>
Eigen::Vector3d specificForce(const PoseFn& pose, double t, const Eigen::Matrix3d& R_r_s) {
    constexpr double h = 2e-3;
    const Eigen::Vector3d pm2 = pose(t - 2 * h).translation();
    const Eigen::Vector3d pm1 = pose(t - h).translation();
    const Eigen::Vector3d p0 = pose(t).translation();
    const Eigen::Vector3d pp1 = pose(t + h).translation();
    const Eigen::Vector3d pp2 = pose(t + 2 * h).translation();
    const Eigen::Vector3d acc = (-pm2 + 16.0 * pm1 - 30.0 * p0 + 16.0 * pp1 - pp2) / (12.0 * h * h);
    return R_r_s.transpose() * (acc - kGravity_r);
}

}  // namespace

// ---------------------------------------------------------------- simulate

SimulationOutput simulate(const Scenario& scenario) {
    const bool left = scenario.side == ArmSide::Left;
    // Right-arm twin: inputs given in the real robot frame are mirrored.
    Scenario twin = scenario;
    if (left) {
        twin.exercise.center_r = mirrorVector(scenario.exercise.center_r);
        if (!std::isnan(scenario.referenceHandle_r.x())) twin.referenceHandle_r = mirrorVector(scenario.referenceHandle_r);
        twin.patientYawRad = -scenario.patientYawRad;
        twin.handleYawRefRad = -scenario.handleYawRefRad;
        twin.marg.dockPosition_r = mirrorVector(scenario.marg.dockPosition_r);
        twin.marg.R_r_m_dock = mirrorRotation(scenario.marg.R_r_m_dock);
        for (MagneticDisturbance& d : twin.disturbances) d.field_r_UT = mirrorVector(d.field_r_UT);
        twin.dockDistortion.direction_r = mirrorVector(scenario.dockDistortion.direction_r);
        twin.marg.magSoftIronDistortion = mirrorRotation(scenario.marg.magSoftIronDistortion);
    }
    const World world(twin);
    const double tEnd = world.sessionEnd();

    // Earth field in the real r, then as the twin sees it.
    const EarthField& ef = scenario.earth;
    const Eigen::Vector3d B_enu(0.0, ef.magnitudeUT * std::cos(ef.inclinationRad), -ef.magnitudeUT * std::sin(ef.inclinationRad));
    const Eigen::Vector3d B_r_real =
        Eigen::AngleAxisd(ef.yawRobotToEnuRad, Eigen::Vector3d::UnitZ()).toRotationMatrix().transpose() * B_enu;
    const Eigen::Vector3d B_r = mirrorIfLeft(left, B_r_real);

    SimulationOutput out;
    SessionMeta& meta = out.session.meta;
    meta.upperArmLengthM = scenario.upperArmLengthM;
    meta.forearmLengthM = scenario.forearmLengthM;
    meta.side = scenario.side;
    meta.T_ee_w = world.T_ee_w();
    meta.R_e_acc = twin.armAcc.R_e_acc;
    meta.margDock = {world.dockStart(), world.dockEnd()};
    if (scenario.timeline.magRotationS > 0.0) meta.magRotation = world.magRotationInterval();
    if (scenario.marg.writeCalibration) {
        // As the real (left or right) sensor needs it: the twin's sensor reads M·(real).
        MargCalibrationInfo cal;
        cal.magHardIronUT = left ? mirrorVector(scenario.marg.magBiasUT) : scenario.marg.magBiasUT;
        cal.magSoftIron = scenario.marg.magSoftIronDistortion.inverse();
        cal.gyroBiasRadPerS = left ? mirrorAxialVector(scenario.marg.gyrBiasRadPerS) : scenario.marg.gyrBiasRadPerS;
        meta.margCalibration = cal;
    }
    meta.R_r_m_dock = twin.marg.R_r_m_dock;
    meta.referencePose = {world.referenceStart(), world.exerciseStart()};
    meta.R_r_s0_ref = world.R_r_s0_ref();
    if (!scenario.referenceQRad.isZero(0.0)) meta.referenceQRad = scenario.referenceQRad;
    ExerciseInfo ex;
    ex.kind = "roulette";
    ex.center_r = twin.exercise.center_r;
    ex.radiusM = scenario.exercise.radiusM;
    ex.targets = scenario.exercise.targets;
    ex.movements = scenario.exercise.movements;
    ex.startS = world.exerciseStart();
    meta.exercise = ex;

    // Robot stream and truth.
    {
        Rng timing(scenario.seed, kRobotTiming);
        Rng noise(scenario.seed, kRobotNoise);
        const auto times = sampleTimes(scenario.robot.timing, tEnd, world.exerciseStart(), timing, false, out.facts.gapsRobot);
        out.session.robot.reserve(times.size());
        out.truth.reserve(times.size());
        Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
        for (const double t : times) {
            const WorldState w = world.at(t);
            Eigen::Matrix3d R = w.T_r_ee.linear();
            Eigen::Vector3d p = w.T_r_ee.translation();
            if (scenario.robot.positionNoiseM > 0.0) p += scenario.robot.positionNoiseM * noise.normal3();
            if (scenario.robot.yawNoiseRad > 0.0) {
                R = Eigen::AngleAxisd(scenario.robot.yawNoiseRad * noise.normal(), Eigen::Vector3d::UnitZ()) * R;
            }
            Eigen::Quaterniond q(R);
            if (q.dot(previous) < 0.0) q.coeffs() = -q.coeffs();  // continuous sign, easier to read
            previous = q;
            RobotSample s;
            s.t = t;
            s.p_r_ee = p;
            s.q_r_ee = q;
            out.session.robot.push_back(s);

            TruthSample tr;
            tr.t = t;
            tr.qRad = w.q;
            tr.T_r_s0 = w.T_r_s0;
            tr.p_elbow_r = (w.T_r_s0 * w.kin.T_s0_e()).translation();
            tr.p_wrist_r = (w.T_r_s0 * w.kin.T_s0_w()).translation();
            tr.T_r_ee = w.T_r_ee;
            tr.phase = w.phase;
            tr.movement = w.movement;
            tr.target = w.target;
            out.truth.push_back(tr);
        }
    }

    // Upper-arm accelerometer.
    {
        Rng timing(scenario.seed, kAccTiming);
        Rng noise(scenario.seed, kAccNoise);
        const auto times = sampleTimes(scenario.armAcc.timing, tEnd, world.exerciseStart(), timing, true, out.facts.gapsArmAcc);
        out.session.armAcc.reserve(times.size());
        const auto pose = [&](double t) { return world.at(t).T_r_acc; };
        for (const double t : times) {
            const Eigen::Matrix3d R_r_acc = world.at(t).T_r_acc.linear();
            Eigen::Vector3d f = specificForce(pose, t, R_r_acc) + scenario.armAcc.biasMPerS2;
            if (scenario.armAcc.noiseMPerS2 > 0.0) f += scenario.armAcc.noiseMPerS2 * noise.normal3();
            out.session.armAcc.push_back({t, f});
        }
    }

    // Shoulder MARG.
    {
        Rng timing(scenario.seed, kMargTiming);
        Rng noise(scenario.seed, kMargNoise);
        const MargParams& mp = scenario.marg;
        const auto times = sampleTimes(mp.timing, tEnd, world.exerciseStart(), timing, true, out.facts.gapsMarg);
        out.session.shoulderMarg.reserve(times.size());
        const auto pose = [&](double t) { return world.at(t).T_r_m; };
        Eigen::Vector3d bias = mp.gyrBiasRadPerS;
        double lastT = times.empty() ? 0.0 : times.front();
        for (const double t : times) {
            const Eigen::Isometry3d T_r_m = world.at(t).T_r_m;
            const Eigen::Matrix3d R = T_r_m.linear();
            MargSample s;
            s.t = t;
            s.accMPerS2 = specificForce(pose, t, R) + mp.accBiasMPerS2;
            constexpr double h = 1e-3;
            const Eigen::Vector3d omega =
                logSo3(world.at(t - h).T_r_m.linear().transpose() * world.at(t + h).T_r_m.linear()) / (2.0 * h);
            if (mp.gyrBiasWalkRadPerSSqrtS > 0.0) bias += mp.gyrBiasWalkRadPerSSqrtS * std::sqrt(t - lastT) * noise.normal3();
            lastT = t;
            s.gyrRadPerS = omega + bias;
            Eigen::Vector3d field = B_r + twin.dockDistortion.fieldAt(T_r_m.translation(), twin.marg.dockPosition_r);
            for (const MagneticDisturbance& d : twin.disturbances) {
                if (!d.window.contains(t)) continue;
                double g = 1.0;
                if (d.rampS > 0.0) g = std::min({1.0, (t - d.window.tStartS) / d.rampS, (d.window.tEndS - t) / d.rampS});
                field += g * d.field_r_UT;
            }
            s.magUT = twin.marg.magSoftIronDistortion * (R.transpose() * field) + mp.magBiasUT;
            if (mp.accNoiseMPerS2 > 0.0) s.accMPerS2 += mp.accNoiseMPerS2 * noise.normal3();
            if (mp.gyrNoiseRadPerS > 0.0) s.gyrRadPerS += mp.gyrNoiseRadPerS * noise.normal3();
            if (mp.magNoiseUT > 0.0) s.magUT += mp.magNoiseUT * noise.normal3();
            out.session.shoulderMarg.push_back(s);
        }
    }

    out.movements = world.movements();
    SimulationFacts& f = out.facts;
    f.R_e_acc_true = world.R_e_acc_true();
    f.p_e_acc = world.p_e_acc();
    f.R_s0_m = world.R_s0_m();
    f.p_s0_m = world.p_s0_m();
    f.earthField_r_UT = B_r;
    f.p_shoulder_ref_r = world.shoulderRef();
    f.sessionEndS = tEnd;

    if (left) {
        // Mirror every output back into the real (left-arm) world.
        SessionMeta& m = out.session.meta;
        m.T_ee_w = mirrorTransform(m.T_ee_w);
        m.R_e_acc = mirrorRotation(m.R_e_acc);
        m.R_r_m_dock = mirrorRotation(m.R_r_m_dock);
        m.R_r_s0_ref = mirrorRotation(m.R_r_s0_ref);
        m.exercise->center_r = mirrorVector(m.exercise->center_r);
        for (RobotSample& s : out.session.robot) {
            s.p_r_ee = mirrorVector(s.p_r_ee);
            s.q_r_ee = mirrorQuaternion(s.q_r_ee);
        }
        for (AccSample& s : out.session.armAcc) s.accMPerS2 = mirrorVector(s.accMPerS2);
        for (MargSample& s : out.session.shoulderMarg) {
            s.accMPerS2 = mirrorVector(s.accMPerS2);
            s.gyrRadPerS = mirrorAxialVector(s.gyrRadPerS);
            s.magUT = mirrorVector(s.magUT);
        }
        for (TruthSample& t : out.truth) {
            t.T_r_s0 = mirrorTransform(t.T_r_s0);
            t.p_elbow_r = mirrorVector(t.p_elbow_r);
            t.p_wrist_r = mirrorVector(t.p_wrist_r);
            t.T_r_ee = mirrorTransform(t.T_r_ee);
        }
        for (MovementTruth& mv : out.movements) mv.target_r = mirrorVector(mv.target_r);
        f.R_e_acc_true = mirrorRotation(f.R_e_acc_true);
        f.p_e_acc = mirrorVector(f.p_e_acc);
        f.R_s0_m = mirrorRotation(f.R_s0_m);
        f.p_s0_m = mirrorVector(f.p_s0_m);
        f.earthField_r_UT = B_r_real;
        f.p_shoulder_ref_r = mirrorVector(f.p_shoulder_ref_r);
    }
    return out;
}

std::vector<std::string> truthCsvColumns() {
    return {"t",   "q1",  "q2", "q3", "q4", "q5", "sx", "sy", "sz", "sqw",   "sqx",      "sqy",
            "sqz", "ex",  "ey", "ez", "wx", "wy", "wz", "phase", "movement", "target"};
}

void writeTruthCsv(const std::filesystem::path& file, const std::vector<TruthSample>& truth, int significantDigits) {
    io::CsvWriter w(file, truthCsvColumns(), {significantDigits, false});
    std::vector<double> row(truthCsvColumns().size());
    Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
    for (const TruthSample& s : truth) {
        Eigen::Quaterniond q(s.T_r_s0.linear());
        if (q.dot(previous) < 0.0) q.coeffs() = -q.coeffs();
        previous = q;
        const Eigen::Vector3d& p = s.T_r_s0.translation();
        row = {s.t,        s.qRad[0],       s.qRad[1],       s.qRad[2],       s.qRad[3],       s.qRad[4],
               p.x(),      p.y(),           p.z(),           q.w(),           q.x(),           q.y(),
               q.z(),      s.p_elbow_r.x(), s.p_elbow_r.y(), s.p_elbow_r.z(), s.p_wrist_r.x(), s.p_wrist_r.y(),
               s.p_wrist_r.z(), static_cast<double>(static_cast<int>(s.phase)), static_cast<double>(s.movement),
               static_cast<double>(s.target)};
        w.writeRow(row);
    }
    w.close();
}

}  // namespace armrehab::core::sim
