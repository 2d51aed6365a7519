// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Offline reconstruction of a whole recorded session: the paper's algorithm
// (sections 2.2–2.6) with multi-rate alignment, gap flagging, calibration
// from the dock and the reference pose, and two refinements the paper's
// "slow movements" assumption needs in practice:
//
//  * the upper-arm accelerometer's own linear acceleration is removed before
//    its reading is taken as gravity: the elbow's acceleration comes from the
//    robot's path (smoothed second derivative), the shoulder's from a first
//    pass, and a rigid segment interpolates between them;
//  * the shoulder position is smoothed (zero-phase local quadratic fit), and
//    the joints follow from the closed-loop IK of Eqs. 1–2 on the 6-D hand
//    task relative to that shoulder pose, started from the closed form
//    (Section 2.6) and re-started from it after every flagged stretch.
//
// Multi-rate input: the three streams have their own clocks' samples (all on
// the session clock). Output is one sample per robot sample; accelerometer
// values are interpolated linearly and MARG orientations by slerp between
// neighbours. Where a sensor has no sample within maxSensorGapS around an
// output time the sample is flagged invalid (NaN on output) — never invented.
//
// Left arms are mirrored into a right arm first; joint angles keep their
// clinical meaning, shoulder positions are mirrored back.

#include "core/analysis/movement_analysis.h"
#include "core/orientation/madgwick_filter.h"
#include "core/orientation/shoulder_marg_filter.h"
#include "core/reconstruction/calibration.h"
#include "core/reconstruction/ik_integrator.h"
#include "core/session/session_data.h"

#include <cstdint>
#include <vector>

namespace armrehab::core {

enum class MargFilterKind { Default, Madgwick };

struct ReconstructionParams {
    MargFilterKind filter = MargFilterKind::Default;
    ShoulderMargFilter::Params defaultFilter;  ///< the product's shoulder filter
    double madgwickBeta = 0.1;                 ///< β when filter == Madgwick (rad/s)

    /// Longest time without a sample of a sensor that is still bridged by
    /// interpolation, s. Longer: the output is flagged invalid.
    double maxSensorGapS = 0.25;
    /// Half window of the accelerometer's noise smoothing, s (0: none).
    double accSmoothingHalfWindowS = 0.06;
    /// Half window for the elbow acceleration from the robot path, s.
    double elbowAccHalfWindowS = 0.12;
    /// Half window of the shoulder-position smoothing, s (0: none).
    double shoulderSmoothingHalfWindowS = 0.20;
    /// Remove the sensor's linear acceleration from the accelerometer reading.
    bool compensateSensorAcceleration = true;
    /// Where the upper-arm sensor sits between elbow (0) and shoulder (1).
    double accSensorFraction = 0.5;
    /// Refine the accelerometer mounting from gravity in the reference pose.
    bool refineAccMounting = true;
    /// Joints from the CLIK integration (Eqs. 1–2); false: plain closed form.
    bool integrate = true;
    ArmIkIntegrator::Params ik;
};

using ReconstructionFlags = std::uint32_t;
enum ReconstructionFlag : ReconstructionFlags {
    kReconOk = 0,
    kReconAccMissing = 1U << 0,    ///< upper-arm accelerometer gap longer than the limit
    kReconMargMissing = 1U << 1,   ///< MARG gap longer than the limit
    kReconIllConditioned = 1U << 2,///< elbow orientation poorly determined
    kReconOutsideLimits = 1U << 3, ///< closed-form joints outside the model limits
};

struct ReconstructedSample {
    double tS = 0.0;
    JointVector qRad = JointVector::Zero();
    Eigen::Vector3d p_s_r = Eigen::Vector3d::Zero();  ///< shoulder position in r, m
    Eigen::Quaterniond q_r_s0 = Eigen::Quaterniond::Identity();  ///< shoulder orientation
    Eigen::Vector3d p_hand_r = Eigen::Vector3d::Zero();          ///< handle position in r, m
    ReconstructionFlags flags = kReconOk;
    bool valid() const { return (flags & (kReconAccMissing | kReconMargMissing)) == 0; }
};

struct ReconstructionResult {
    /// One sample per robot sample from the end of the reference pose on.
    std::vector<ReconstructedSample> samples;
    Calibration calibration;
    std::size_t invalidSamples = 0;
};

/// @throws std::invalid_argument when the session cannot be calibrated (e.g. no
///         samples in the dock or reference-pose interval), naming what is missing.
ReconstructionResult reconstructSession(const SessionData& session, const ReconstructionParams& params = {});

/// The track the analysis needs, from a reconstruction.
std::vector<ArmTrackPoint> toTrack(const ReconstructionResult& result);

/// Roulette layout from meta.json (empty optionals when there is no exercise).
RouletteLayout rouletteLayout(const SessionMeta& meta);

}  // namespace armrehab::core
