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
#include "core/reconstruction/input_check.h"
#include "core/session/session_data.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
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
    /// After a MARG gap longer than maxSensorGapS, samples within this time are
    /// flagged kReconMargRecovering and left out of ROM statistics, s ≥ 0.
    double margRecoveryS = 3.0;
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
    /// Default filter: calibrate the MARG's sensors (marg_calibration, else a
    /// fit of mag_rotation and the dock's gyroscope rate) and start the filter
    /// settled at the reference pose, the dock bridged by the gyroscope
    /// (docs/reconstruction.md, "Clinic conditions"). false: the issue-3
    /// behaviour (filter from the first sample, heading taken on the dock, no
    /// sensor calibration), kept to measure the difference.
    bool settledStart = true;
    /// Offline only (the default filter, settledStart; default on): a forward–backward pass
    /// of the shoulder MARG filter. The filter also runs backwards in time
    /// (from the forward state at the end of what is held, gyroscope negated),
    /// and the orientation used is slerp(forward, backward, w(t)) with
    /// w = ½ (1 − exp(−(t − end of reference pose) / margSmoothingRampS)): the
    /// forward estimate alone at the reference pose, where the mountings are
    /// fixed from it, an even mix later. The backward pass starts
    /// margSmoothingLeadS after the last MARG sample a window needs (a transient
    /// that decays with the filter's own time constants, so a windowed result
    /// equals one pass to ≈ 1e-4 rad, not to rounding). Better than the
    /// forward filter alone on every clinic and shipped scenario
    /// (docs/reconstruction.md). The live reconstruction ignores it (it cannot
    /// look ahead).
    bool margForwardBackward = true;
    double margSmoothingRampS = 9.0;   ///< s, > 0
    double margSmoothingLeadS = 30.0;  ///< s, ≥ 0
    /// Joints from the CLIK integration (Eqs. 1–2); false: plain closed form.
    bool integrate = true;
    ArmIkIntegrator::Params ik;
    /// Offline sessions are processed in windows of this much output, s (plus
    /// margins of offlineWindowMarginS() on both sides), so that memory stays
    /// bounded whatever the session's length; the result equals one pass over
    /// the whole session. ≤ 0 or infinite: one window (the whole session held).
    double offlineWindowS = 60.0;
};

using ReconstructionFlags = std::uint32_t;
enum ReconstructionFlag : ReconstructionFlags {
    kReconOk = 0,
    kReconAccMissing = 1U << 0,    ///< upper-arm accelerometer gap longer than the limit
    kReconMargMissing = 1U << 1,   ///< MARG gap longer than the limit
    kReconIllConditioned = 1U << 2,///< elbow orientation poorly determined
    kReconOutsideLimits = 1U << 3, ///< closed-form joints outside the model limits
    /// Within margRecoveryS after a MARG gap: output, but the orientation filter is
    /// still re-converging, so ROM and compensation statistics leave it out.
    kReconMargRecovering = 1U << 4,
};

struct ReconstructedSample {
    double tS = 0.0;
    JointVector qRad = JointVector::Zero();
    Eigen::Vector3d p_s_r = Eigen::Vector3d::Zero();  ///< shoulder position in r, m
    Eigen::Quaterniond q_r_s0 = Eigen::Quaterniond::Identity();  ///< shoulder orientation
    Eigen::Vector3d p_hand_r = Eigen::Vector3d::Zero();          ///< handle position in r, m
    /// Elbow and wrist in r, m: forward kinematics of qRad from the shoulder pose
    /// (what a 3D view draws; NaN where the sample is not valid).
    Eigen::Vector3d p_elbow_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d p_wrist_r = Eigen::Vector3d::Zero();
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
/// Runs reconstructStreamed() over the session in memory (windows included).
ReconstructionResult reconstructSession(const SessionData& session, const ReconstructionParams& params = {});

/// Pull sources of a session's three streams, each in increasing time:
/// `next(sample)` fills the next sample and returns true, or false at the end.
/// An empty function is an empty stream.
struct SessionStreams {
    std::function<bool(RobotSample&)> robot;
    std::function<bool(AccSample&)> armAcc;
    std::function<bool(MargSample&)> shoulderMarg;
};

/// Streams over a session in memory (which must outlive them).
SessionStreams memoryStreams(const SessionData& session);

/// What a streamed reconstruction reports besides its samples.
struct StreamedReconstruction {
    Calibration calibration;
    std::size_t samples = 0;         ///< samples given to the sink
    std::size_t invalidSamples = 0;  ///< of which not valid()
    std::size_t windows = 0;         ///< windows processed
    /// Most samples of each stream held at once (the calibration prefix — the
    /// session up to the end of its reference pose — and then one window with
    /// its margins): bounded by the window, whatever the session's length.
    std::size_t maxRobotHeld = 0;
    std::size_t maxAccHeld = 0;
    std::size_t maxMargHeld = 0;
};

using ReconstructedSampleSink = std::function<void(const ReconstructedSample&)>;

/// Margin processed on each side of an offline window, s: twice the reach of
/// the smoothing windows an output sample depends on, plus 0.5 s (≈ 2.5 s
/// with the default params).
double offlineWindowMarginS(const ReconstructionParams& params);

/// The offline reconstruction in windows (params.offlineWindowS): reads the
/// streams as it goes, calibrates from the prefix up to the end of the
/// reference pose, then gives every output sample (the same samples, in the
/// same order, as reconstructSession) to `sink` as soon as it is final. Holds
/// at most the calibration prefix and one window with its margins.
/// `onCalibrated`, when given, is called once with the calibration (the
/// StreamedReconstruction's, as returned at the end) as soon as it is known,
/// before the first sample: a consumer that needs it per sample (e.g. the
/// shoulder's displacement from its reference, StreamingExerciseAnalyser)
/// can then stream too.
/// @throws std::invalid_argument as reconstructSession; whatever the streams
///         or the sink throw (e.g. io::FileFormatError) passes through.
using CalibrationSink = std::function<void(const Calibration&)>;
StreamedReconstruction reconstructStreamed(const SessionMeta& meta, const SessionStreams& streams,
                                           const ReconstructedSampleSink& sink,
                                           const ReconstructionParams& params = {},
                                           const CalibrationSink& onCalibrated = {});

/// Live reconstruction, sample by sample (the application's path).
///
/// Samples are added per stream in increasing time as they arrive; update()
/// returns the output samples that became available. The session must start
/// with the dock and the reference pose of `meta`: calibration runs as soon as
/// every stream has passed the end of the reference pose. Each update emits
/// the robot samples older than the newest one by `latencyS`, computed by the
/// offline algorithm over the samples held at that moment; the smoothing
/// windows look ahead by up to about 0.5 s, so a latency of 0.6 s reproduces
/// the offline result exactly, and a shorter one trades a little accuracy for
/// responsiveness. By default (Params::incremental) every stage's results are
/// kept and only what later samples can still change is recomputed (≈ 22 µs
/// per robot sample at 0.15 s latency and 15 ms updates, ≈ 3 µs at 0.6 s;
/// docs/performance.md); the window path re-processes the last `windowS`
/// instead (≈ 290 µs). The CLIK integrator's state carries over between
/// updates. Never throws per sample: out-of-order samples are dropped and
/// counted.
class OnlineReconstructor {
public:
    struct Params {
        ReconstructionParams reconstruction;
        double latencyS = 0.15;  ///< output delay behind the newest robot sample, s, ≥ 0
        double windowS = 2.5;    ///< history re-processed per update, s, ≥ 1 (window path only)
        /// true (default): the incremental path (issue 9) — every stage's
        /// results are kept and only the provisional tail (what samples that
        /// have not arrived yet can still change: ≈ 0.4 s with the default
        /// fits) is recomputed per update, so a robot sample costs ≈ 20
        /// closed forms at 15 ms updates instead of ≈ 330. Its output equals the
        /// window path's to rounding (tests/core/reconstruction/online_incremental_test.cpp).
        /// false: the window path — each update re-processes the last windowS
        /// of history with the offline algorithm; kept as the reference.
        bool incremental = true;
    };

    /// @throws std::invalid_argument for an implausible arm model or bad params.
    explicit OnlineReconstructor(const SessionMeta& meta, Params params);
    explicit OnlineReconstructor(const SessionMeta& meta) : OnlineReconstructor(meta, Params()) {}

    void addRobot(const RobotSample& sample);
    void addArmAcc(const AccSample& sample);
    void addShoulderMarg(const MargSample& sample);

    /// Output samples that became available since the last call, in time order
    /// (from the end of the reference pose on, as the offline reconstruction).
    std::vector<ReconstructedSample> update();

    bool calibrated() const { return m_calibrated; }
    /// The calibration, once calibrated() (robot frame of the real arm).
    const Calibration& calibration() const { return m_calibrationOut; }
    std::size_t droppedSamples() const { return m_dropped; }
    /// Why calibration has not happened yet, or failed (empty when calibrated).
    const std::string& calibrationStatus() const { return m_calibrationStatus; }
    /// Input sanity of the streams so far (input_check.h): kInputOk, or flags
    /// of a wrong unit (kInputRefusalFlags: the device problem to show) or of
    /// an implausible magnitude. Never throws; cheap to poll.
    InputFlags inputFlags() const { return m_input.flags(); }
    /// The same with one message per problem ("shoulder_marg.csv: expected …").
    std::vector<InputProblem> inputProblems() const { return m_input.problems(); }
    /// Samples of all streams held now (the memory of the live path; bounded
    /// by a few seconds of every stream whatever the session's length).
    std::size_t heldSamples() const;
    /// Closed forms solved so far by the incremental path (both passes; 0 on
    /// the window path): the work per robot sample, for tests and benches.
    std::size_t closedFormsSolved() const;

private:
    std::vector<ReconstructedSample> updateIncremental();
    void tryCalibrate();
    void trim(double beforeS);

    SessionMeta m_meta;  ///< mirrored into a right arm when the patient's side is left
    bool m_left = false;
    Params m_params;
    ArmGeometry m_nominal;
    struct Feeder;
    std::shared_ptr<Feeder> m_feeder;
    std::vector<RobotSample> m_robot;
    std::vector<AccSample> m_acc;
    std::vector<MargSample> m_marg;
    std::vector<double> m_margT;
    std::vector<Eigen::Quaterniond> m_margQ;
    bool m_calibrated = false;
    Calibration m_calibration;     ///< in the (possibly mirrored) processing frame
    Calibration m_calibrationOut;  ///< as reported
    std::string m_calibrationStatus = "waiting for the end of the reference pose";
    struct Emitter;
    std::shared_ptr<Emitter> m_emitter;  ///< CLIK state and MARG-gap time, carried between updates
    struct Buffers;
    std::shared_ptr<Buffers> m_buffers;  ///< the window's storage, reused by every update
    struct Incremental;
    std::shared_ptr<Incremental> m_inc;  ///< the incremental path's history, from calibration on
    double m_lastEmittedS = -1e300;
    std::size_t m_dropped = 0;
    StreamInputChecker m_input;
};

/// The track the analysis needs, from a reconstruction.
std::vector<ArmTrackPoint> toTrack(const ReconstructionResult& result);
/// One point of it (valid: a valid sample whose MARG is not re-converging).
ArmTrackPoint toTrackPoint(const ReconstructedSample& sample);

/// Roulette layout from meta.json (empty optionals when there is no exercise).
RouletteLayout rouletteLayout(const SessionMeta& meta);

}  // namespace armrehab::core
