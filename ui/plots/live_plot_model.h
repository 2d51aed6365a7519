// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The live plots' logic, without widgets: the last `windowS` seconds of joint
// angles and shoulder displacement in bounded ring buffers, the range of
// motion (ROM) so far per joint in the current trial, the patient's previous
// session ROM to compare with, and the caution/alert displacement levels.
// The chart widgets (live_plots_widget.h) only show what this object holds.
//
// Units: seconds on the session clock, radians and metres inside; the point
// lists for the charts are in degrees and centimetres (the UI's units).
// GUI thread; addFrame() is cheap (O(1), no allocation) so it can take every
// display tick (~50 Hz).

#include "ui/live/arm_frame.h"
#include "ui/plots/ring_buffer.h"

#include "core/kinematics/arm_model.h"

#include <QDateTime>
#include <QList>
#include <QPointF>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace armrehab::ui {

/// A joint's range in one trial, radians.
struct JointRangeRad {
    double minRad = 0.0;
    double maxRad = 0.0;
    [[nodiscard]] double rangeRad() const { return maxRad - minRad; }
};

/// One range per joint q1..q5; empty where the joint was not observed.
using RomByJoint = std::array<std::optional<JointRangeRad>, core::kArmDof>;

/// The patient's previous session, as the ROM chart compares with it.
struct PreviousSessionRom {
    RomByJoint joints{};
    QDateTime startedAt;  ///< when that session started (UTC), for the legend
};

class LivePlotModel {
public:
    struct Params {
        /// Length of the time plots' history, s (> 0).
        double windowS = 10.0;
        /// Highest frame rate kept, Hz (> 0): frames closer than 1/maxRateHz to
        /// the last kept one are dropped from the plots (ROM still takes them),
        /// so the buffers' capacity ceil(windowS·maxRateHz)+2 always holds the
        /// whole window. The live feed's 50 Hz passes untouched.
        double maxRateHz = 100.0;
        /// ROM robustness: each joint's extremes are taken over the running
        /// median of this many consecutive valid frames (odd, ≥ 1). A median
        /// of 5 ignores any burst of up to 2 bad frames; a real extreme held
        /// for 3 frames (60 ms at 50 Hz) still counts, and at a smooth turning
        /// point the median differs from the true extreme by the change over
        /// one or two frames (< 0.1° for a reach).
        int romMedianFrames = 5;
        /// Joint angles beyond ±this from the reference posture are not a
        /// human arm: such a frame is treated as invalid, rad.
        double maxAbsJointRad = 3.2;
        /// Shoulder displacements beyond this are a reconstruction failure, m.
        double maxDisplacementM = 1.0;
    };

    /// @throws std::invalid_argument for a non-positive window or rate, or an
    ///   even / non-positive median length ("expected ..., got ...").
    LivePlotModel();
    explicit LivePlotModel(const Params& params);

    /// Takes one display frame. Ignored (counted in invalidFrames()) when
    /// `frame.valid` is false, when any angle or the displacement is not
    /// finite or out of the plausible range above. A frame earlier than the
    /// last one (a new session, a replay sought backwards) clears the time
    /// history first; the trial's ROM is kept (resetTrial() clears it).
    void addFrame(const ArmFrame& frame);

    /// Starts a new trial: clears the ROM so far (the time history goes on).
    void resetTrial();
    /// Clears everything taken from frames (history and ROM).
    void clear();

    /// The patient's previous session, or empty for none (a first session).
    void setPreviousSession(std::optional<PreviousSessionRom> previous);
    [[nodiscard]] const std::optional<PreviousSessionRom>& previousSession() const { return m_previous; }

    /// Displacement levels drawn as horizontal lines, m (the alert monitor's
    /// settings; defaults 5 cm caution and 10 cm alert, clinical reference).
    void setDisplacementLevels(double cautionM, double alertM);
    [[nodiscard]] double cautionLevelM() const { return m_cautionM; }
    [[nodiscard]] double alertLevelM() const { return m_alertM; }

    // --- what the charts show ------------------------------------------------------------
    /// Frames in the time history, oldest first; all within windowS of the newest.
    [[nodiscard]] std::size_t historySize() const { return m_history.size(); }
    [[nodiscard]] std::size_t historyCapacity() const { return m_history.capacity(); }
    /// Session time of the oldest / newest frame in the history (NaN when empty).
    [[nodiscard]] double historyStartS() const;
    [[nodiscard]] double latestS() const;
    /// Replaces `out` with (t − latest, angle in degrees) of `joint` (0..4) for
    /// every frame of the history: x in [−windowS, 0] s.
    void jointPointsDeg(int joint, QList<QPointF>& out) const;
    /// Replaces `out` with (t − latest, displacement in cm).
    void displacementPointsCm(QList<QPointF>& out) const;
    /// Largest displacement in the history, m (0 when empty).
    [[nodiscard]] double historyMaxDisplacementM() const;
    /// Smallest and largest angle of any joint in the history, rad (empty when none).
    [[nodiscard]] std::optional<JointRangeRad> historyAngleSpanRad() const;

    /// The range of joint `joint` (0..4) so far in this trial (robust, see
    /// Params::romMedianFrames); empty until romMedianFrames valid frames came.
    [[nodiscard]] std::optional<JointRangeRad> romSoFar(int joint) const;
    [[nodiscard]] RomByJoint romSoFarAll() const { return m_rom; }

    [[nodiscard]] std::uint64_t framesTaken() const { return m_taken; }
    [[nodiscard]] std::uint64_t invalidFrames() const { return m_invalid; }
    /// Changes whenever anything shown changes: a widget redraws only then.
    [[nodiscard]] std::uint64_t revision() const { return m_revision; }
    [[nodiscard]] const Params& params() const { return m_params; }

private:
    struct Sample {
        double tS = 0.0;
        std::array<double, core::kArmDof> qRad{};
        double displacementM = 0.0;
    };
    bool plausible(const ArmFrame& frame) const;
    void updateRom(const Sample& sample);

    Params m_params;
    RingBuffer<Sample> m_history;
    RingBuffer<Sample> m_recent;  ///< the last romMedianFrames valid frames, for the median
    std::vector<double> m_scratch;  ///< median workspace
    RomByJoint m_rom{};
    std::optional<PreviousSessionRom> m_previous;
    double m_cautionM = 0.05;
    double m_alertM = 0.10;
    double m_lastTakenS = 0.0;
    std::uint64_t m_taken = 0;
    std::uint64_t m_invalid = 0;
    std::uint64_t m_revision = 0;
};

}  // namespace armrehab::ui
