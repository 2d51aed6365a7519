// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The virtual patient's truth at any instant, and the one joint-RMSE-against-
// truth measure of the tests that reconstruct a session recorded from it (the
// live session, the soak, the main window's live view). Header-only and Qt-free
// (core only), so core, devices, CLI and UI tests can all include it.
//
// Truth between two truth samples is interpolated linearly (joint angles and
// joint centres; the truth is sampled at the robot's 100 Hz, so the error of
// the interpolation is far below the reconstruction's).

#include "core/reconstruction/session_reconstructor.h"
#include "core/simulation/virtual_patient.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <vector>

namespace armrehab::test {

/// What the virtual patient truly did at one instant (robot frame r, metres, radians).
struct TruthAt {
    core::JointVector qRad = core::JointVector::Zero();
    Eigen::Vector3d shoulder_r = Eigen::Vector3d::Zero();  ///< origin of s0 (the shoulder joint centre)
    Eigen::Vector3d elbow_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d wrist_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d hand_r = Eigen::Vector3d::Zero();      ///< the end effector (robot handle)
};

/// The truth at time `t` (s, the simulation's clock); std::nullopt outside the truth's span.
inline std::optional<TruthAt> truthAt(const std::vector<core::sim::TruthSample>& truth, double t) {
    if (truth.empty() || t < truth.front().t || t > truth.back().t) return std::nullopt;
    if (truth.size() == 1) {
        const core::sim::TruthSample& only = truth.front();
        return TruthAt{only.qRad, only.T_r_s0.translation(), only.p_elbow_r, only.p_wrist_r, only.T_r_ee.translation()};
    }
    auto b = std::lower_bound(truth.begin(), truth.end(), t, [](const core::sim::TruthSample& s, double x) { return s.t < x; });
    if (b == truth.begin()) ++b;
    const core::sim::TruthSample& hi = *b;
    const core::sim::TruthSample& lo = *std::prev(b);
    const double w = hi.t > lo.t ? (t - lo.t) / (hi.t - lo.t) : 0.0;
    auto mix = [w](const auto& a, const auto& c) { return ((1.0 - w) * a + w * c).eval(); };
    TruthAt out;
    out.qRad = mix(lo.qRad, hi.qRad);
    out.shoulder_r = mix(lo.T_r_s0.translation(), hi.T_r_s0.translation());
    out.elbow_r = mix(lo.p_elbow_r, hi.p_elbow_r);
    out.wrist_r = mix(lo.p_wrist_r, hi.p_wrist_r);
    out.hand_r = mix(lo.T_r_ee.translation(), hi.T_r_ee.translation());
    return out;
}

struct JointRmse {
    double rmseRad = -1.0;     ///< RMS over every joint of every compared sample (−1: none compared)
    std::size_t compared = 0;  ///< samples compared
    std::size_t skipped = 0;   ///< valid samples without a truth time (outside the truth, or left out by the map)
};

/// Maps a reconstructed sample's time to the simulation's time, or says "leave it out".
using TruthTimeMap = std::function<std::optional<double>(double reconstructedTimeS)>;

/// Joint RMSE of the fully valid samples (valid() and flags == kReconOk) against
/// the truth at `toTruthTime(sample.tS)`: sqrt(mean over samples and joints of
/// (q − q_true)²), radians.
inline JointRmse jointRmse(const std::vector<core::ReconstructedSample>& samples,
                           const std::vector<core::sim::TruthSample>& truth, const TruthTimeMap& toTruthTime) {
    JointRmse r;
    double sq = 0.0;
    for (const auto& s : samples) {
        if (!s.valid() || s.flags != core::kReconOk) continue;
        const std::optional<double> t = toTruthTime(s.tS);
        const std::optional<TruthAt> at = t ? truthAt(truth, *t) : std::nullopt;
        if (!at) {
            ++r.skipped;
            continue;
        }
        sq += (s.qRad - at->qRad).squaredNorm() / core::kArmDof;
        ++r.compared;
    }
    if (r.compared > 0) r.rmseRad = std::sqrt(sq / static_cast<double>(r.compared));
    return r;
}

/// The common case: truth time = reconstructed time + `shiftS`.
inline JointRmse jointRmse(const std::vector<core::ReconstructedSample>& samples,
                           const std::vector<core::sim::TruthSample>& truth, double shiftS = 0.0) {
    return jointRmse(samples, truth, [shiftS](double t) { return std::optional<double>(t + shiftS); });
}

}  // namespace armrehab::test
