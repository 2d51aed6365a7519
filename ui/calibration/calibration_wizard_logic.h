// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The calibration wizard's logic (issue 13): pairing and the calibration
// steps as one state machine, without widgets. The wizard's pages only show
// it (ui/calibration/calibration_wizard.h).
//
//   Pairing → GyroBias → MagCalibration → Dock → Placement → SegmentLengths
//           → ReferencePose → Summary
//
// Input: the session's samples (feed them with addArmAcc/addShoulderMarg/
// addRobot, or attach a devices::SampleSource, e.g. the running LiveSession or
// a LiveDeviceSource), in the units and frames of session-format.md, on the
// session clock: the dock and reference-pose intervals of the outcome are on
// the clock of these samples.
// Output: CalibrationOutcome — the core::SessionMeta parts (marg_dock,
// reference_pose with R_r_s0 and optional q_rad, mag_rotation, lengths,
// mounting, marg_calibration) and the quality figures; applyTo(meta).
//
// A unit that stops answering: checkLinks() (called by a 250 ms timer, or by
// tests with their own clock) finds a stream the current step needs that has
// been silent for more than linkTimeoutS and reports which unit
// (linkProblem()); the step resumes by itself when samples return.

#include "db/sensor_store.h"
#include "devices/device_manager.h"
#include "devices/sources/sample_source.h"
#include "ui/calibration/calibration_steps.h"
#include "ui/calibration/tr_message.h"

#include <QElapsedTimer>
#include <QObject>
#include <QPointer>
#include <QSet>
#include <QStringList>
#include <QTimer>

#include <functional>
#include <optional>

namespace armrehab::ui::calibration {

enum class WizardStep { Pairing = 0, GyroBias, MagCalibration, Dock, Placement, SegmentLengths, ReferencePose, Summary };
inline constexpr int kWizardStepCount = 8;

/// What the wizard needs to know before it starts.
struct CalibrationSetup {
    /// Nominal session facts: side, T_ee_w, R_e_acc (nominal mounting),
    /// marg_dock.R_r_m (the dock's orientation), reference_pose.R_r_s0 (the
    /// expected reference posture), lengths (defaults).
    core::SessionMeta nominal;
    /// The MARG's placement on the shoulder relative to the patient frame P and P in r.
    Eigen::Matrix3d R_P_m = Eigen::Matrix3d::Identity();
    Eigen::Matrix3d R_r_P = Eigen::Matrix3d::Identity();
    /// The patient's previous segment lengths (from the record).
    std::optional<double> previousUpperArmM, previousForearmM;
    bool robotExpected = true;
    double linkTimeoutS = 1.0;
    GyroBiasStep::Params gyro;
    MagCalibrationStep::Params mag;
    DockStep::Params dock;            ///< R_r_m_dock is taken from nominal.R_r_m_dock
    SegmentLengthStep::Params lengths;
    ReferencePoseStep::Params reference;  ///< geometry, R_r_s0_ref, R_P_m, R_r_P from the above
};

/// What the wizard produces.
struct CalibrationOutcome {
    bool complete = false;  ///< every required step passed
    core::MargCalibrationInfo sensorCalibration;  ///< marg_calibration
    std::optional<core::MagCalibrationResult> magFit;
    std::optional<Eigen::Vector3d> gyroBiasRadPerS;
    double gyroBiasStdErrRadPerS = 0.0;
    bool selfChecksReused = false;
    std::optional<core::TimeInterval> magRotation;
    std::optional<core::TimeInterval> margDock;
    double dockResidualDegPerS = 0.0;
    std::optional<core::TimeInterval> referencePose;
    std::optional<core::JointVector> referenceQRad;
    double armGravityMismatchDeg = 0.0, shoulderGravityMismatchDeg = 0.0;
    double upperArmLengthM = 0.0, forearmLengthM = 0.0;
    /// The optional six-position check of the upper-arm accelerometer, when done
    /// (stored per sensor as "acc_six_position"; meta.json has no field for it).
    std::optional<Eigen::Vector3d> armAccOffsetMPerS2, armAccScale;
    /// meta with the wizard's parts applied (the rest kept).
    [[nodiscard]] core::SessionMeta applyTo(core::SessionMeta meta) const;
};

/// One candidate unit or port in the pairing list.
struct PairingCandidate {
    QString address;     ///< serial path or Bluetooth MAC
    QString label;       ///< name shown
    bool bluetooth = false;
    bool remembered = false;  ///< from the database's pairings (listed first)
    QString rememberedSite;   ///< "upper_arm" / "shoulder" when remembered
};

/// Pairing: candidates (remembered first, then serial ports, then Bluetooth),
/// the two roles, the blink test and the robot endpoint.
class PairingLogic : public QObject {
    Q_OBJECT
public:
    explicit PairingLogic(devices::DeviceManager& manager, QObject* parent = nullptr);

    /// Database of remembered pairings (optional); `workstation` defaults to the host name.
    void setStore(db::SensorStore* store, const QString& workstation = {});
    /// Re-lists serial ports (QSerialPortInfo, /dev/rfcomm*, extra paths) and remembered pairings.
    void refresh();
    /// A port the user typed or a test's emulator pty.
    void addSerialPath(const QString& path, const QString& label = {});
    /// Bluetooth discovery through the DeviceManager; without an adapter
    /// bluetoothMessage() says so and the serial ports stay offered.
    void startDiscovery(int timeoutMs = 10000);
    [[nodiscard]] const std::vector<PairingCandidate>& candidates() const { return m_candidates; }
    [[nodiscard]] QString bluetoothMessage() const { return m_btMessage.text(); }
    [[nodiscard]] bool discovering() const { return m_discovering; }

    void assign(devices::ShimmerRole role, const QString& address);
    [[nodiscard]] QString assigned(devices::ShimmerRole role) const;
    void setRobotEndpoint(const QString& hostPort);  ///< "HOST[:PORT]", empty: no robot
    [[nodiscard]] QString robotEndpoint() const { return m_robot; }

    /// Assigns the roles and the robot on the manager and connects them.
    /// @return false with problems() when a role is missing or both roles name one unit.
    bool connectDevices();
    [[nodiscard]] QStringList problems() const {
        QStringList out;
        for (const auto& p : m_problems) out << p.text();
        return out;
    }
    /// Link facts for the list: battery (mV, 0 unknown), firmware text, streaming.
    [[nodiscard]] double batteryMilliVolt(devices::ShimmerRole role) const;
    [[nodiscard]] QString firmware(devices::ShimmerRole role) const;
    [[nodiscard]] bool streaming(devices::ShimmerRole role) const;
    [[nodiscard]] bool robotAnswers() const;

    /// Blinks the unit of `role`; blinkFinished(role, ok, message) follows.
    bool blink(devices::ShimmerRole role);
    /// The therapist confirmed that the blinking unit is on the role's body part.
    void confirmBlink(devices::ShimmerRole role, bool onTheRightBodyPart);
    [[nodiscard]] bool blinkConfirmed(devices::ShimmerRole role) const;
    /// Both roles streaming and confirmed, the robot answering when one is set.
    [[nodiscard]] bool complete() const;

    /// Stores the sensors and the pairings (called when the wizard moves on).
    void remember();
    [[nodiscard]] std::optional<qint64> sensorId(devices::ShimmerRole role) const;

signals:
    void changed();
    void blinkFinished(armrehab::devices::ShimmerRole role, bool ok, const QString& message);

private:
    static std::size_t idx(devices::ShimmerRole r) { return r == devices::ShimmerRole::UpperArm ? 0 : 1; }
    devices::DeviceManager& m_manager;
    db::SensorStore* m_store = nullptr;
    QString m_workstation;
    std::vector<PairingCandidate> m_candidates;
    QStringList m_extraPaths, m_extraLabels;
    std::vector<devices::DiscoveredShimmer> m_bt;
    TrMessage m_btMessage;
    bool m_discovering = false;
    std::array<QString, 2> m_assigned;
    std::array<bool, 2> m_confirmed{false, false};
    QString m_robot;
    std::vector<TrMessage> m_problems;
    QSet<QObject*> m_watched;  // drivers whose blink and state signals are connected
};

class CalibrationWizardLogic : public QObject {
    Q_OBJECT
public:
    explicit CalibrationWizardLogic(CalibrationSetup setup, QObject* parent = nullptr);

    /// Takes samples from `source` (its signals; queued across threads).
    void attach(devices::SampleSource* source);
    void addArmAcc(const core::AccSample& s);
    void addShoulderMarg(const core::MargSample& s);
    void addRobot(const core::RobotSample& s);

    [[nodiscard]] WizardStep step() const { return m_step; }
    /// Enters a step (restarting it). Steps may be entered in any order; the
    /// outcome takes what each has produced.
    void setStep(WizardStep step);
    /// Restarts the current step's measurement.
    void restartStep();
    /// The current step may be left (its result is there or it is skippable).
    [[nodiscard]] bool canAdvance() const;
    /// Why the current step cannot be left (empty when it can).
    [[nodiscard]] QString blockingReason() const;

    GyroBiasStep& gyro() { return m_gyro; }
    MagCalibrationStep& mag() { return m_mag; }
    DockStep& dock() { return m_dock; }
    SegmentLengthStep& lengths() { return m_lengths; }
    ReferencePoseStep& reference() { return m_reference; }
    AccSixPositionStep& accCheck() { return m_accCheck; }
    /// Starts (restarting it) or stops the optional six-position check of the
    /// upper-arm accelerometer; while on, that unit's samples feed it.
    void setAccCheckActive(bool on);
    [[nodiscard]] bool accCheckActive() const { return m_accCheckOn; }
    [[nodiscard]] const CalibrationSetup& setup() const { return m_setup; }

    /// A goniometer posture for a patient who cannot hold q = 0 (rad); empty: q = 0.
    void setReferencePosture(std::optional<core::JointVector> qRad);
    /// Whether the robot takes part (known once the pairing is done): without it
    /// the reference pose skips the handle checks and no robot link is watched.
    void setRobotExpected(bool expected);
    /// Segment lengths entered (applied to the reference pose's geometry).
    void setSegmentLengths(double upperArmM, double forearmM);

    /// Offers a stored self-check (mag + gyro) of this shoulder unit: when
    /// used, the gyroscope and magnetometer steps may be skipped.
    void offerStoredSelfChecks(const core::MargCalibrationInfo& info, const QDateTime& performedAt);
    [[nodiscard]] std::optional<QDateTime> storedSelfChecksDate() const { return m_storedAt; }
    void useStoredSelfChecks(bool use);
    [[nodiscard]] bool usingStoredSelfChecks() const { return m_useStored; }

    /// Checks that the streams the current step needs are alive at time `nowS`
    /// (same clock as the samples). Called by the internal timer.
    void checkLinks(double nowS);
    /// "The shoulder sensor stopped answering …" or empty.
    [[nodiscard]] QString linkProblem() const { return m_linkProblem.text(); }
    /// The clock checkLinks() uses from the timer: default, the newest sample
    /// time plus the wall time since it arrived.
    void setClock(std::function<double()> clock) { m_clock = std::move(clock); }

    [[nodiscard]] CalibrationOutcome outcome() const;
    /// The self-check as stored per sensor (calibrations.data_json).
    [[nodiscard]] QJsonObject selfCheckJson() const;
    /// Parses selfCheckJson() back (nullopt when malformed).
    static std::optional<core::MargCalibrationInfo> selfCheckFromJson(const QJsonObject& json);

signals:
    void changed();
    void stepChanged(armrehab::ui::calibration::WizardStep step);
    void linkProblemChanged(const QString& message);

private:
    [[nodiscard]] core::MargCalibrationInfo currentSensorCalibration() const;
    void touch();
    CalibrationSetup m_setup;
    WizardStep m_step = WizardStep::Pairing;
    GyroBiasStep m_gyro;
    MagCalibrationStep m_mag;
    DockStep m_dock;
    SegmentLengthStep m_lengths;
    ReferencePoseStep m_reference;
    AccSixPositionStep m_accCheck;
    bool m_accCheckOn = false;
    std::optional<core::JointVector> m_qRef;
    std::optional<core::MargCalibrationInfo> m_stored;
    std::optional<QDateTime> m_storedAt;
    bool m_useStored = false;
    // Results kept when a step is left (a step re-entered starts again).
    std::optional<core::MagCalibrationResult> m_magResult;
    std::optional<core::TimeInterval> m_magInterval;
    std::optional<Eigen::Vector3d> m_gyroBias;
    double m_gyroStdErr = 0.0;
    std::optional<core::TimeInterval> m_dockInterval;
    double m_dockResidual = 0.0;
    std::optional<core::TimeInterval> m_refInterval;
    double m_armMismatch = 0.0, m_margMismatch = 0.0;
    double m_lastArmT = -1e300, m_lastMargT = -1e300, m_lastRobotT = -1e300, m_newestT = -1e300;
    QElapsedTimer m_sinceNewest;
    TrMessage m_linkProblem;
    QTimer m_linkTimer;
    std::function<double()> m_clock;
    QElapsedTimer m_emitThrottle;
    bool m_emitPending = false;
};

/// Translated step title ("Pairing", "Gyroscope", …).
QString stepTitle(WizardStep step);

}  // namespace armrehab::ui::calibration
