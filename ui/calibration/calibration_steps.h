// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The calibration wizard's steps as logic objects without widgets (issue 13):
// each step is a small state machine fed with the session's samples (times in
// seconds on the clock of the samples, units and frames of
// ../shared/spec/session-format.md) that says what it is doing, how far it is
// and, when it refuses, why — in words a therapist can act on.
//
// The steps never throw per sample (a non-finite sample is ignored); invalid
// parameters throw std::invalid_argument ("expected X, got Y") at set-up.
//
// Messages are translated when they are read (message(), captureMessage(),
// Finding::text()), in each class's context ("armrehab::ui::calibration::
// ReferencePoseStep", …), so they follow a language switch; the reason codes
// are stable for tests.

#include "core/orientation/marg_calibration.h"
#include "core/orientation/shoulder_marg_filter.h"
#include "core/reconstruction/arm_solver.h"
#include "core/session/session_data.h"

#include <QString>

#include "ui/calibration/tr_message.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <deque>
#include <optional>
#include <vector>

namespace armrehab::ui::calibration {

/// Thresholds of "holding still" over a sliding window.
struct StillnessParams {
    double windowS = 1.0;               ///< sliding window, s (> 0)
    double gyrTolRadPerS = 0.03;        ///< RMS deviation of the rate from its window mean
    double accTolMPerS2 = 0.15;         ///< RMS deviation of the specific force from its window mean
    double posTolM = 0.004;             ///< RMS deviation of the handle position (robot)
};

/// Stillness of one stream: the RMS deviation of its vectors from their mean
/// over the last windowS, relative to the tolerance (≤ 1: still). A constant
/// gyroscope bias does not count as motion (deviation from the mean).
class StillnessMeter {
public:
    explicit StillnessMeter(double windowS = 1.0, double tolerance = 0.15) : m_windowS(windowS), m_tol(tolerance) {}
    void add(double t, const Eigen::Vector3d& v);
    void clear() { m_samples.clear(); }
    /// RMS deviation / tolerance over the window; 0 with fewer than 2 samples.
    [[nodiscard]] double level() const;
    /// Enough of the window seen (≥ 80 %) and level ≤ 1.
    [[nodiscard]] bool still() const;
    [[nodiscard]] bool full() const;
    [[nodiscard]] double rmsDeviation() const;

private:
    double m_windowS;
    double m_tol;
    std::deque<std::pair<double, Eigen::Vector3d>> m_samples;
};

// ---------------------------------------------------------------------------
/// Step 2a: gyroscope bias. The unit lies still; after holdS of uninterrupted
/// stillness the mean rate is the bias (core::gyroBiasAtRest). Motion restarts
/// the countdown. A gap in the stream longer than maxGapS restarts it too.
class GyroBiasStep {
public:
    /// Translated in this class's context (as lupdate files its strings).
    static QString tr(const char* text);
    struct Params {
        double holdS = 3.0;                 ///< countdown, s
        double maxBiasRadPerS = 0.1;        ///< larger: the unit was turning slowly, or is faulty
        double maxGapS = 0.2;
        StillnessParams still;
    };
    enum class Status { WaitingForStillness, Counting, Done, Refused };
    enum class Reason { None, Moved, BiasImplausible };

    GyroBiasStep() : GyroBiasStep(Params{}) {}
    explicit GyroBiasStep(const Params& p);
    void reset();
    void addMarg(const core::MargSample& s);

    [[nodiscard]] Status status() const { return m_status; }
    [[nodiscard]] Reason reason() const { return m_reason; }
    /// Seconds still to hold (holdS while waiting).
    [[nodiscard]] double remainingS() const;
    /// Stillness level of the window (≤ 1 still), for the meter.
    [[nodiscard]] double stillnessLevel() const;
    [[nodiscard]] const Eigen::Vector3d& biasRadPerS() const { return m_bias; }
    /// Standard error of the bias per axis from the scatter of the samples, rad/s.
    [[nodiscard]] double biasStdErrRadPerS() const { return m_stdErr; }
    [[nodiscard]] std::size_t samplesUsed() const { return m_used; }
    [[nodiscard]] QString message() const;
    [[nodiscard]] const Params& params() const { return m_p; }

private:
    void restartCount();
    Params m_p;
    StillnessMeter m_gyr, m_acc;
    Status m_status = Status::WaitingForStillness;
    Reason m_reason = Reason::None;
    double m_countStartS = 0.0, m_lastT = -1e300;
    std::vector<Eigen::Vector3d> m_rates;
    Eigen::Vector3d m_bias = Eigen::Vector3d::Zero();
    double m_stdErr = 0.0;
    std::size_t m_used = 0;
    bool m_movedOnce = false;
};

// ---------------------------------------------------------------------------
/// Step 2b: magnetometer hard and soft iron. The therapist turns the unit
/// through all orientations; core::MagEllipsoidFit accumulates the readings,
/// reports the coverage and the directions still missing, and accepts or
/// refuses the fit (too little coverage, planar rotation, residual too large,
/// field implausible for the Earth).
class MagCalibrationStep {
public:
    /// Translated in this class's context (as lupdate files its strings).
    static QString tr(const char* text);
    struct Params {
        core::MagEllipsoidFit::Params fit;
        double refreshS = 0.25;  ///< the fit is re-evaluated at most this often (sample time)
    };
    MagCalibrationStep() : MagCalibrationStep(Params{}) {}
    explicit MagCalibrationStep(const Params& p);
    void reset();
    void addMarg(const core::MargSample& s);

    [[nodiscard]] double coverage() const { return m_fit.coverage(); }
    [[nodiscard]] std::vector<Eigen::Vector3d> missingDirections() const { return m_fit.missingDirections(); }
    /// Unit directions of a bounded sample of the readings about the fit's
    /// centre (sensor frame), for the sphere display.
    [[nodiscard]] std::vector<Eigen::Vector3d> visitedDirections() const;
    /// The latest evaluated fit (refreshed every refreshS of sample time and by finish()).
    [[nodiscard]] const core::MagCalibrationResult& result() const { return m_result; }
    /// Evaluates now and returns the fit.
    const core::MagCalibrationResult& finish();
    [[nodiscard]] bool accepted() const { return m_result.accepted(); }
    /// The interval the readings came from (meta.json mag_rotation).
    [[nodiscard]] std::optional<core::TimeInterval> interval() const;
    /// Actionable text for a refusal (empty when accepted).
    [[nodiscard]] QString message() const;
    [[nodiscard]] std::size_t points() const { return m_fit.points(); }

private:
    Params m_p;
    core::MagEllipsoidFit m_fit;
    core::MagCalibrationResult m_result;
    double m_firstT = -1.0, m_lastT = -1.0, m_lastEvalT = -1e300;
    std::vector<Eigen::Vector3d> m_display;  // raw readings, every few
    std::size_t m_seen = 0;
};

// ---------------------------------------------------------------------------
/// Step 2c (optional): the accelerometer six-position check. The unit is laid
/// still on each of its six faces in turn (+x, −x, +y, −y, +z, −z up, in any
/// order); a face counts after holdS of stillness with gravity within
/// maxTiltDeg of that axis. From the six means, per axis i:
///   offset_i = (a_i(+i up) + a_i(−i up)) / 2,   scale_i = (a_i(+i up) − a_i(−i up)) / (2 g)
/// (calibrated a = (raw − offset) / scale). Refused with the reason when an
/// axis' scale is more than maxScaleError from 1 or an offset exceeds
/// maxOffsetMPerS2: the unit needs service.
class AccSixPositionStep {
public:
    /// Translated in this class's context (as lupdate files its strings).
    static QString tr(const char* text);
    struct Params {
        double holdS = 1.5;
        double gravityMPerS2 = 9.81;
        double maxTiltDeg = 15.0;
        double maxScaleError = 0.05;
        double maxOffsetMPerS2 = 1.0;
        StillnessParams still;
    };
    enum class Status { Collecting, Done, Refused };

    AccSixPositionStep() : AccSixPositionStep(Params{}) {}
    explicit AccSixPositionStep(const Params& p);
    void reset();
    void addAcc(double tS, const Eigen::Vector3d& accMPerS2);

    [[nodiscard]] Status status() const { return m_status; }
    /// Face k (0 +x, 1 −x, 2 +y, 3 −y, 4 +z, 5 −z up) has its mean.
    [[nodiscard]] bool faceDone(int k) const { return m_faces[static_cast<std::size_t>(k)].has_value(); }
    [[nodiscard]] int facesDone() const;
    /// The face being held now (−1: none, or moving).
    [[nodiscard]] int holdingFace() const { return m_holdFace; }
    [[nodiscard]] double holdRemainingS() const;
    [[nodiscard]] const Eigen::Vector3d& offsetMPerS2() const { return m_offset; }
    [[nodiscard]] const Eigen::Vector3d& scale() const { return m_scale; }
    /// RMS over the six faces of |calibrated mean| − g, m/s² (the fit's quality).
    [[nodiscard]] double residualMPerS2() const { return m_residual; }
    [[nodiscard]] QString message() const;
    /// "+x", "−y", … for face k.
    static QString faceName(int k);

private:
    void finish();
    Params m_p;
    StillnessMeter m_meter;
    Status m_status = Status::Collecting;
    std::array<std::optional<Eigen::Vector3d>, 6> m_faces;
    int m_holdFace = -1;
    double m_holdStartS = 0.0, m_lastT = -1e300;
    Eigen::Vector3d m_sum = Eigen::Vector3d::Zero();
    std::size_t m_n = 0;
    Eigen::Vector3d m_offset = Eigen::Vector3d::Zero(), m_scale = Eigen::Vector3d::Ones();
    double m_residual = 0.0;
    int m_badAxis = -1;
};

/// The unit's sensor calibration from the two self-checks (either may be absent).
core::MargCalibrationInfo toMargCalibrationInfo(const std::optional<core::MagCalibrationResult>& mag,
                                                const std::optional<Eigen::Vector3d>& gyroBias);
/// Applies a MargCalibrationInfo to one raw sample.
core::MargSample applyCalibration(const core::MargCalibrationInfo& cal, const core::MargSample& raw);

// ---------------------------------------------------------------------------
/// Step 3: the shoulder MARG on the robot's dock until the orientation filter
/// (core's default, fed with the calibrated samples) has converged: its
/// orientation drifts less than maxDriftDegPerS over the last second, after at
/// least minS of stillness. Motion restarts the dock.
class DockStep {
public:
    /// Translated in this class's context (as lupdate files its strings).
    static QString tr(const char* text);
    struct Params {
        double minS = 4.0;                ///< the filter's running means need a few seconds
        double maxDriftDegPerS = 0.3;     ///< converged residual
        double maxGapS = 0.3;
        StillnessParams still;
        Eigen::Matrix3d R_r_m_dock = Eigen::Matrix3d::Identity();  ///< the dock's known orientation
    };
    enum class Status { WaitingForStillness, Converging, Converged };

    DockStep() : DockStep(Params{}) {}
    explicit DockStep(const Params& p);
    void reset();
    void setSensorCalibration(const core::MargCalibrationInfo& cal) { m_cal = cal; }
    void addMarg(const core::MargSample& rawSample);

    [[nodiscard]] Status status() const { return m_status; }
    /// Orientation drift over the last second, °/s (NaN before a second of data).
    [[nodiscard]] double residualDegPerS() const { return m_residual; }
    /// Seconds left at least (minS − elapsed, ≥ 0).
    [[nodiscard]] double timeLeftS() const;
    [[nodiscard]] double stillnessLevel() const;
    /// meta.json marg_dock, once converged.
    [[nodiscard]] std::optional<core::TimeInterval> interval() const;
    [[nodiscard]] const Params& params() const { return m_p; }
    [[nodiscard]] QString message() const;
    [[nodiscard]] bool movedOnce() const { return m_moved; }

private:
    Params m_p;
    core::MargCalibrationInfo m_cal;
    core::ShoulderMargFilter m_filter;
    StillnessMeter m_gyr, m_acc;
    Status m_status = Status::WaitingForStillness;
    double m_startS = 0.0, m_lastT = -1e300, m_residual = 0.0, m_endS = 0.0;
    bool m_haveResidual = false;
    std::deque<std::pair<double, Eigen::Quaterniond>> m_history;
    bool m_moved = false;
};

// ---------------------------------------------------------------------------
/// Step 5: segment lengths (paper, section 3.1): upper arm from the lateral
/// acromion to the radial head, forearm from the radial head to the radial
/// styloid. Checked against plausibility limits and, when measured, against
/// the robot: the handle's tip touched to the three landmarks in turn.
class SegmentLengthStep {
public:
    /// Translated in this class's context (as lupdate files its strings).
    static QString tr(const char* text);
    struct Params {
        double upperArmMinM = 0.20, upperArmMaxM = 0.42;
        double forearmMinM = 0.16, forearmMaxM = 0.34;
        double maxRobotDisagreementM = 0.02;
        double captureWindowS = 0.5;  ///< robot samples averaged per landmark
        double captureMaxSpreadM = 0.004;
    };
    enum class Landmark { Acromion = 0, RadialHead = 1, RadialStyloid = 2 };
    enum class Problem { UpperArmOutOfRange, ForearmOutOfRange, UpperArmDisagreesWithRobot, ForearmDisagreesWithRobot };
    struct Finding {
        Problem problem;
        QString message;
    };

    SegmentLengthStep() : SegmentLengthStep(Params{}) {}
    explicit SegmentLengthStep(const Params& p) : m_p(p) {}

    void setLengths(double upperArmM, double forearmM) { m_upper = upperArmM; m_fore = forearmM; }
    /// The patient's previous values (offered as defaults).
    void setPrevious(std::optional<double> upperArmM, std::optional<double> forearmM);
    [[nodiscard]] std::optional<double> previousUpperArmM() const { return m_prevUpper; }
    [[nodiscard]] std::optional<double> previousForearmM() const { return m_prevFore; }
    [[nodiscard]] double upperArmM() const { return m_upper; }
    [[nodiscard]] double forearmM() const { return m_fore; }

    void addRobot(const core::RobotSample& s);
    /// Takes the handle position now as a landmark: false (with a message)
    /// when the handle moved over the capture window or no sample arrived.
    bool captureLandmark(Landmark which);
    void clearLandmarks() { m_landmarks = {}; }
    [[nodiscard]] std::optional<Eigen::Vector3d> landmark(Landmark which) const { return m_landmarks[static_cast<std::size_t>(which)]; }
    [[nodiscard]] std::optional<double> robotUpperArmM() const;
    [[nodiscard]] std::optional<double> robotForearmM() const;
    [[nodiscard]] QString captureMessage() const { return m_captureMessage.text(); }

    /// Every problem found (empty: accepted).
    [[nodiscard]] std::vector<Finding> check() const;
    [[nodiscard]] const Params& params() const { return m_p; }

private:
    Params m_p;
    double m_upper = 0.0, m_fore = 0.0;
    std::optional<double> m_prevUpper, m_prevFore;
    std::deque<core::RobotSample> m_robot;
    std::array<std::optional<Eigen::Vector3d>, 3> m_landmarks;
    TrMessage m_captureMessage;
};

// ---------------------------------------------------------------------------
/// Step 6: reference pose. The patient holds the reference posture (q = 0,
/// or the posture q_ref measured with a goniometer) for holdS; then
///  * every stream must have been still (arm accelerometer, shoulder MARG, handle);
///  * the upper-arm accelerometer's gravity must point where the posture and
///    the nominal mounting R_e_acc put it, and the MARG's where its placement
///    puts it (patient upright) — both crossed means the sensors are swapped;
///  * the shoulder estimated from the handle and the lengths (paper Eq. 17
///    side, p_s = p_w − R_r_s0·p_w_s0(q_ref)) must lie above the handle by a
///    plausible height and within reach.
class ReferencePoseStep {
public:
    /// Translated in this class's context (as lupdate files its strings).
    static QString tr(const char* text);
    struct Params {
        double holdS = 3.0;
        double settleMaxS = 10.0;          ///< time allowed to become still before the hold
        double maxGravityMismatchDeg = 25.0;
        StillnessParams still;
        /// The expected posture: shoulder frame orientation and the arm's geometry.
        Eigen::Matrix3d R_r_s0_ref = Eigen::Matrix3d::Identity();
        core::ArmGeometry geometry;
        core::JointVector qRef = core::JointVector::Zero();
        /// The MARG's mounting relative to the patient frame P (x right, y forward, z up).
        Eigen::Matrix3d R_P_m = Eigen::Matrix3d::Identity();
        Eigen::Matrix3d R_r_P = Eigen::Matrix3d::Identity();  ///< patient frame in r
        double minShoulderAboveHandleM = 0.05;
        double maxShoulderAboveHandleM = 0.70;
        /// Without a robot the handle checks (stillness, shoulder) are skipped.
        bool requireRobot = true;
    };
    enum class Status { WaitingForStillness, Holding, Passed, Failed };
    enum class Reason { None, Moved, NeverStill, SensorsSwapped, ArmSensorMounting, ShoulderSensorMounting,
                        ShoulderImplausible, MissingStream };

    ReferencePoseStep() : ReferencePoseStep(Params{}) {}
    explicit ReferencePoseStep(const Params& p);
    void setParams(const Params& p);
    [[nodiscard]] const Params& params() const { return m_p; }
    void reset();
    void setSensorCalibration(const core::MargCalibrationInfo& cal) { m_cal = cal; }
    void addArmAcc(const core::AccSample& s);
    void addMarg(const core::MargSample& raw);
    void addRobot(const core::RobotSample& s);

    [[nodiscard]] Status status() const { return m_status; }
    [[nodiscard]] Reason reason() const { return m_reason; }
    [[nodiscard]] QString message() const { return m_message.text(); }
    [[nodiscard]] double remainingS() const;
    [[nodiscard]] double stillnessLevel() const;  ///< worst of the three streams
    [[nodiscard]] std::optional<core::TimeInterval> interval() const;
    /// Quality figures of the last evaluation.
    [[nodiscard]] double armGravityMismatchDeg() const { return m_armMismatchDeg; }
    [[nodiscard]] double shoulderGravityMismatchDeg() const { return m_margMismatchDeg; }
    [[nodiscard]] const Eigen::Vector3d& shoulderEstimate_r() const { return m_shoulder_r; }
    /// Expected specific-force directions (unit) in acc and in m.
    [[nodiscard]] Eigen::Vector3d expectedArmUp_acc() const;
    [[nodiscard]] Eigen::Vector3d expectedMargUp_m() const;

private:
    void evaluate();
    void fail(Reason r, TrMessage msg);
    [[nodiscard]] bool allStill() const;
    Params m_p;
    core::MargCalibrationInfo m_cal;
    StillnessMeter m_arm, m_margAcc, m_margGyr, m_handle;
    Status m_status = Status::WaitingForStillness;
    Reason m_reason = Reason::None;
    TrMessage m_message;
    double m_firstT = -1.0, m_holdStartS = 0.0, m_endS = 0.0, m_lastT = -1e300;
    Eigen::Vector3d m_armSum = Eigen::Vector3d::Zero(), m_margSum = Eigen::Vector3d::Zero(),
                    m_handleSum = Eigen::Vector3d::Zero();
    std::size_t m_armN = 0, m_margN = 0, m_handleN = 0;
    Eigen::Quaterniond m_handleQ = Eigen::Quaterniond::Identity();
    double m_armMismatchDeg = 0.0, m_margMismatchDeg = 0.0;
    Eigen::Vector3d m_shoulder_r = Eigen::Vector3d::Zero();
};

}  // namespace armrehab::ui::calibration
