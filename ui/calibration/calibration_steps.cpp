// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/calibration/calibration_steps.h"

#include "core/kinematics/arm_model.h"

#include <QCoreApplication>
#include <QLocale>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace armrehab::ui::calibration {
namespace {

constexpr const char* kRefCtx = "armrehab::ui::calibration::ReferencePoseStep";
constexpr const char* kLenCtx = "armrehab::ui::calibration::SegmentLengthStep";

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const double na = a.norm(), nb = b.norm();
    if (na <= 0.0 || nb <= 0.0) return std::numbers::pi;
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

void requirePositive(double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v))
        throw std::invalid_argument(std::string("calibration step: expected ") + name + " > 0, got " + std::to_string(v));
}

}  // namespace

QString GyroBiasStep::tr(const char* t) { return QCoreApplication::translate("armrehab::ui::calibration::GyroBiasStep", t); }
QString MagCalibrationStep::tr(const char* t) { return QCoreApplication::translate("armrehab::ui::calibration::MagCalibrationStep", t); }
QString DockStep::tr(const char* t) { return QCoreApplication::translate("armrehab::ui::calibration::DockStep", t); }
QString SegmentLengthStep::tr(const char* t) { return QCoreApplication::translate(kLenCtx, t); }
QString AccSixPositionStep::tr(const char* t) { return QCoreApplication::translate("armrehab::ui::calibration::AccSixPositionStep", t); }
QString ReferencePoseStep::tr(const char* t) { return QCoreApplication::translate(kRefCtx, t); }

// --- StillnessMeter -------------------------------------------------------------------
void StillnessMeter::add(double t, const Eigen::Vector3d& v) {
    if (!finite(v) || !std::isfinite(t)) return;
    m_samples.emplace_back(t, v);
    while (!m_samples.empty() && m_samples.front().first < t - m_windowS) m_samples.pop_front();
}

double StillnessMeter::rmsDeviation() const {
    if (m_samples.size() < 2) return 0.0;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& s : m_samples) mean += s.second;
    mean /= static_cast<double>(m_samples.size());
    double sq = 0.0;
    for (const auto& s : m_samples) sq += (s.second - mean).squaredNorm();
    return std::sqrt(sq / static_cast<double>(m_samples.size()));
}

double StillnessMeter::level() const { return m_tol > 0.0 ? rmsDeviation() / m_tol : 0.0; }

bool StillnessMeter::full() const {
    return m_samples.size() >= 2 && m_samples.back().first - m_samples.front().first >= 0.8 * m_windowS;
}

bool StillnessMeter::still() const { return full() && level() <= 1.0; }

// --- GyroBiasStep ---------------------------------------------------------------------
GyroBiasStep::GyroBiasStep(const Params& p)
    : m_p(p), m_gyr(p.still.windowS, p.still.gyrTolRadPerS), m_acc(p.still.windowS, p.still.accTolMPerS2) {
    requirePositive(p.holdS, "holdS");
    requirePositive(p.still.windowS, "still.windowS");
}

void GyroBiasStep::reset() {
    m_gyr.clear();
    m_acc.clear();
    m_status = Status::WaitingForStillness;
    m_reason = Reason::None;
    m_rates.clear();
    m_lastT = -1e300;
    m_movedOnce = false;
    m_used = 0;
}

void GyroBiasStep::restartCount() {
    m_rates.clear();
    m_status = Status::WaitingForStillness;
}

void GyroBiasStep::addMarg(const core::MargSample& s) {
    if (m_status == Status::Done || m_status == Status::Refused) return;
    if (!finite(s.gyrRadPerS) || !finite(s.accMPerS2) || !std::isfinite(s.t)) return;
    if (s.t - m_lastT > m_p.maxGapS && m_lastT > -1e299) {
        // A gap (the unit stopped answering): the stillness since is unknown.
        m_gyr.clear();
        m_acc.clear();
        restartCount();
    }
    m_lastT = s.t;
    m_gyr.add(s.t, s.gyrRadPerS);
    m_acc.add(s.t, s.accMPerS2);
    const bool still = m_gyr.still() && m_acc.still();
    if (!still) {
        if (m_status == Status::Counting && (m_gyr.level() > 1.0 || m_acc.level() > 1.0)) {
            m_movedOnce = true;
            m_reason = Reason::Moved;
        }
        restartCount();
        return;
    }
    if (m_status == Status::WaitingForStillness) {
        m_status = Status::Counting;
        m_countStartS = s.t;
        m_rates.clear();
    }
    m_rates.push_back(s.gyrRadPerS);
    if (s.t - m_countStartS >= m_p.holdS) {
        m_bias = core::gyroBiasAtRest(m_rates);
        double sq = 0.0;
        for (const auto& r : m_rates) sq += (r - m_bias).squaredNorm();
        const double n = static_cast<double>(m_rates.size());
        m_stdErr = std::sqrt(sq / (3.0 * std::max(1.0, n - 1.0))) / std::sqrt(n);
        m_used = m_rates.size();
        if (m_bias.norm() > m_p.maxBiasRadPerS) {
            m_status = Status::Refused;
            m_reason = Reason::BiasImplausible;
        } else {
            m_status = Status::Done;
            m_reason = Reason::None;
        }
    }
}

double GyroBiasStep::remainingS() const {
    if (m_status == Status::Done || m_status == Status::Refused) return 0.0;
    if (m_status == Status::WaitingForStillness) return m_p.holdS;
    return std::max(0.0, m_p.holdS - (m_lastT - m_countStartS));
}

double GyroBiasStep::stillnessLevel() const { return std::max(m_gyr.level(), m_acc.level()); }

QString GyroBiasStep::message() const {
    switch (m_status) {
    case Status::Done: return tr("Gyroscope bias measured.");
    case Status::Refused:
        return tr("The gyroscope reads %1 °/s at rest (at most %2 °/s expected): the unit was turning "
                  "slowly or is faulty. Put it flat on the table and try again.")
            .arg(QLocale().toString(deg(m_bias.norm()), 'f', 2))
            .arg(QLocale().toString(deg(m_p.maxBiasRadPerS), 'f', 1));
    case Status::Counting: return tr("Hold still…");
    case Status::WaitingForStillness:
        if (m_reason == Reason::Moved)
            return tr("The unit moved: put it down and leave it still for %1 s.").arg(QLocale().toString(m_p.holdS, 'f', 0));
        return tr("Put the shoulder sensor flat on the table and do not touch it.");
    }
    return {};
}

// --- MagCalibrationStep -----------------------------------------------------------------
MagCalibrationStep::MagCalibrationStep(const Params& p) : m_p(p), m_fit(p.fit) {}

void MagCalibrationStep::reset() {
    m_fit.clear();
    m_result = {};
    m_firstT = m_lastT = -1.0;
    m_lastEvalT = -1e300;
    m_display.clear();
    m_seen = 0;
}

void MagCalibrationStep::addMarg(const core::MargSample& s) {
    if (!finite(s.magUT) || s.magUT.squaredNorm() <= 0.0 || !std::isfinite(s.t)) return;
    m_fit.add(s.magUT);
    if (m_firstT < 0.0) m_firstT = s.t;
    m_lastT = s.t;
    // A bounded display sample: every 4th reading, at most 1500 (thinned by half when full).
    if (m_seen++ % 4 == 0) {
        m_display.push_back(s.magUT);
        if (m_display.size() > 1500) {
            std::vector<Eigen::Vector3d> half;
            half.reserve(m_display.size() / 2 + 1);
            for (std::size_t i = 0; i < m_display.size(); i += 2) half.push_back(m_display[i]);
            m_display.swap(half);
        }
    }
    if (s.t - m_lastEvalT >= m_p.refreshS) {
        m_result = m_fit.result();
        m_lastEvalT = s.t;
    }
}

const core::MagCalibrationResult& MagCalibrationStep::finish() {
    m_result = m_fit.result();
    return m_result;
}

std::vector<Eigen::Vector3d> MagCalibrationStep::visitedDirections() const {
    std::vector<Eigen::Vector3d> out;
    out.reserve(m_display.size());
    const Eigen::Vector3d centre = m_result.points > 0 && m_result.refusal != core::MagFitRefusal::TooFewPoints &&
                                           m_result.refusal != core::MagFitRefusal::NotAnEllipsoid
                                       ? m_result.hardIronUT
                                       : Eigen::Vector3d::Zero();
    for (const auto& m : m_display) {
        const Eigen::Vector3d d = m - centre;
        if (d.norm() > 0.0) out.push_back(d.normalized());
    }
    return out;
}

std::optional<core::TimeInterval> MagCalibrationStep::interval() const {
    if (m_firstT < 0.0 || m_lastT <= m_firstT) return std::nullopt;
    return core::TimeInterval{m_firstT, m_lastT};
}

QString MagCalibrationStep::message() const {
    const auto& r = m_result;
    switch (r.refusal) {
    case core::MagFitRefusal::None: return {};
    case core::MagFitRefusal::TooFewPoints:
        return tr("Too few readings yet (%1 of %2): keep turning the unit.").arg(r.points).arg(m_p.fit.minPoints);
    case core::MagFitRefusal::PlanarRotation:
        return tr("The unit was turned about one axis only: also tilt it forwards, backwards and onto its sides.");
    case core::MagFitRefusal::LowCoverage:
        return tr("Too little of the sphere covered (%1 %, at least %2 % needed): point the unit's faces "
                  "towards the directions still shown in grey.")
            .arg(QLocale().toString(100.0 * r.coverage, 'f', 0))
            .arg(QLocale().toString(100.0 * m_p.fit.minCoverage, 'f', 0));
    case core::MagFitRefusal::NotAnEllipsoid:
    case core::MagFitRefusal::ResidualTooLarge:
        return tr("The readings do not fit one field (residual %1 %, at most %2 %): move away from metal "
                  "and magnets (robot base, phones, bed) and start again.")
            .arg(QLocale().toString(100.0 * r.relativeResidual, 'f', 1))
            .arg(QLocale().toString(100.0 * m_p.fit.maxRelativeResidual, 'f', 1));
    case core::MagFitRefusal::FieldImplausible:
        return tr("The field strength is %1 µT, not the Earth's %2–%3 µT: a magnet or metal is close; "
                  "move away from it and start again.")
            .arg(QLocale().toString(r.fieldStrengthUT, 'f', 0))
            .arg(QLocale().toString(m_p.fit.minFieldUT, 'f', 0))
            .arg(QLocale().toString(m_p.fit.maxFieldUT, 'f', 0));
    }
    return {};
}

core::MargCalibrationInfo toMargCalibrationInfo(const std::optional<core::MagCalibrationResult>& mag,
                                                const std::optional<Eigen::Vector3d>& gyroBias) {
    core::MargCalibrationInfo info;
    if (mag && mag->accepted()) {
        info.magHardIronUT = mag->hardIronUT;
        info.magSoftIron = mag->softIron;
    }
    if (gyroBias) info.gyroBiasRadPerS = *gyroBias;
    return info;
}

core::MargSample applyCalibration(const core::MargCalibrationInfo& cal, const core::MargSample& raw) {
    core::MargSample s = raw;
    const Eigen::Vector3d h = cal.magHardIronUT.value_or(Eigen::Vector3d::Zero());
    const Eigen::Matrix3d A = cal.magSoftIron.value_or(Eigen::Matrix3d::Identity());
    s.magUT = A * (raw.magUT - h);
    s.gyrRadPerS = raw.gyrRadPerS - cal.gyroBiasRadPerS.value_or(Eigen::Vector3d::Zero());
    return s;
}

// --- DockStep ---------------------------------------------------------------------------
DockStep::DockStep(const Params& p)
    : m_p(p), m_gyr(p.still.windowS, p.still.gyrTolRadPerS), m_acc(p.still.windowS, p.still.accTolMPerS2) {
    requirePositive(p.minS, "minS");
    requirePositive(p.maxDriftDegPerS, "maxDriftDegPerS");
}

void DockStep::reset() {
    m_filter.reset();
    m_gyr.clear();
    m_acc.clear();
    m_history.clear();
    m_status = Status::WaitingForStillness;
    m_lastT = -1e300;
    m_haveResidual = false;
    m_residual = 0.0;
    m_moved = false;
}

void DockStep::addMarg(const core::MargSample& raw) {
    if (m_status == Status::Converged) return;
    if (!finite(raw.gyrRadPerS) || !finite(raw.accMPerS2) || !finite(raw.magUT) || !std::isfinite(raw.t)) return;
    const core::MargSample s = applyCalibration(m_cal, raw);
    const bool gap = m_lastT > -1e299 && s.t - m_lastT > m_p.maxGapS;
    const double dt = m_lastT > -1e299 && !gap ? s.t - m_lastT : 0.0;
    m_lastT = s.t;
    m_gyr.add(s.t, s.gyrRadPerS);
    m_acc.add(s.t, s.accMPerS2);
    if (gap) {
        m_gyr.clear();
        m_acc.clear();
    }
    const bool still = m_gyr.still() && m_acc.still();
    if (!still) {
        if (m_status == Status::Converging && (m_gyr.level() > 1.0 || m_acc.level() > 1.0)) m_moved = true;
        if (m_status == Status::Converging || gap) {
            m_filter.reset();
            m_history.clear();
            m_haveResidual = false;
        }
        m_status = Status::WaitingForStillness;
        return;
    }
    if (m_status == Status::WaitingForStillness) {
        m_status = Status::Converging;
        m_startS = s.t;
        m_filter.reset();
        m_history.clear();
        m_haveResidual = false;
        m_filter.update(s.gyrRadPerS, s.accMPerS2, s.magUT, 1.0 / 102.4);
    } else if (dt > 0.0) {
        m_filter.update(s.gyrRadPerS, s.accMPerS2, s.magUT, dt);
    }
    const Eigen::Quaterniond q = m_filter.quaternion();
    m_history.emplace_back(s.t, q);
    while (m_history.size() > 2 && m_history[1].first <= s.t - 1.0) m_history.pop_front();
    const double span = s.t - m_history.front().first;
    if (span >= 0.9) {
        m_residual = deg(q.angularDistance(m_history.front().second)) / span;
        m_haveResidual = true;
    }
    if (s.t - m_startS >= m_p.minS && m_haveResidual && m_residual <= m_p.maxDriftDegPerS) {
        m_status = Status::Converged;
        m_endS = s.t;
    }
}

double DockStep::timeLeftS() const {
    if (m_status == Status::Converged) return 0.0;
    if (m_status == Status::WaitingForStillness) return m_p.minS;
    return std::max(0.0, m_p.minS - (m_lastT - m_startS));
}

double DockStep::stillnessLevel() const { return std::max(m_gyr.level(), m_acc.level()); }

std::optional<core::TimeInterval> DockStep::interval() const {
    if (m_status != Status::Converged) return std::nullopt;
    return core::TimeInterval{m_startS, m_endS};
}

QString DockStep::message() const {
    switch (m_status) {
    case Status::Converged: return tr("The orientation filter has converged on the dock.");
    case Status::Converging:
        if (m_haveResidual && m_residual > m_p.maxDriftDegPerS && m_lastT - m_startS >= m_p.minS)
            return tr("Waiting for the filter to settle (drift %1 °/s, at most %2 °/s).")
                .arg(QLocale().toString(m_residual, 'f', 2))
                .arg(QLocale().toString(m_p.maxDriftDegPerS, 'f', 2));
        return tr("Leave the sensor on the dock…");
    case Status::WaitingForStillness:
        if (m_moved) return tr("The sensor moved on the dock: seat it in the dock and let go; the dock starts again.");
        return tr("Seat the shoulder sensor in the robot's dock and let go.");
    }
    return {};
}

// --- AccSixPositionStep -----------------------------------------------------------------
AccSixPositionStep::AccSixPositionStep(const Params& p) : m_p(p), m_meter(p.still.windowS * 0.5, p.still.accTolMPerS2) {
    requirePositive(p.holdS, "holdS");
    requirePositive(p.gravityMPerS2, "gravityMPerS2");
    reset();
}

void AccSixPositionStep::reset() {
    m_meter.clear();
    m_status = Status::Collecting;
    m_faces = {};
    m_holdFace = -1;
    m_lastT = -1e300;
    m_sum = Eigen::Vector3d::Zero();
    m_n = 0;
    m_offset = Eigen::Vector3d::Zero();
    m_scale = Eigen::Vector3d::Ones();
    m_residual = 0.0;
    m_badAxis = -1;
}

int AccSixPositionStep::facesDone() const {
    return static_cast<int>(std::count_if(m_faces.begin(), m_faces.end(), [](const auto& f) { return f.has_value(); }));
}

double AccSixPositionStep::holdRemainingS() const {
    return m_holdFace < 0 ? m_p.holdS : std::max(0.0, m_p.holdS - (m_lastT - m_holdStartS));
}

QString AccSixPositionStep::faceName(int k) {
    static const char* names[] = {"+x", "\u2212x", "+y", "\u2212y", "+z", "\u2212z"};
    return k >= 0 && k < 6 ? QString::fromUtf8(names[k]) : QString();
}

void AccSixPositionStep::addAcc(double t, const Eigen::Vector3d& a) {
    if (m_status != Status::Collecting || !finite(a) || !std::isfinite(t)) return;
    m_lastT = t;
    m_meter.add(t, a);
    // The face up: the axis gravity lies along, if within the tilt limit.
    Eigen::Index axis = 0;
    a.cwiseAbs().maxCoeff(&axis);
    const int face = static_cast<int>(2 * axis + (a[axis] >= 0.0 ? 0 : 1));
    const double tilt = deg(angleBetween(a, (a[axis] >= 0.0 ? 1.0 : -1.0) * Eigen::Vector3d::Unit(axis)));
    if (!m_meter.still() || tilt > m_p.maxTiltDeg) {
        m_holdFace = -1;
        return;
    }
    if (face != m_holdFace) {
        m_holdFace = face;
        m_holdStartS = t;
        m_sum = Eigen::Vector3d::Zero();
        m_n = 0;
    }
    m_sum += a;
    ++m_n;
    if (t - m_holdStartS >= m_p.holdS && !m_faces[static_cast<std::size_t>(face)]) {
        m_faces[static_cast<std::size_t>(face)] = m_sum / static_cast<double>(m_n);
        if (facesDone() == 6) finish();
    }
}

void AccSixPositionStep::finish() {
    const double g = m_p.gravityMPerS2;
    for (int i = 0; i < 3; ++i) {
        const double up = (*m_faces[static_cast<std::size_t>(2 * i)])[i], down = (*m_faces[static_cast<std::size_t>(2 * i + 1)])[i];
        m_offset[i] = 0.5 * (up + down);
        m_scale[i] = (up - down) / (2.0 * g);
    }
    double sq = 0.0;
    for (const auto& f : m_faces) {
        const Eigen::Vector3d c = (*f - m_offset).cwiseQuotient(m_scale);
        sq += (c.norm() - g) * (c.norm() - g);
    }
    m_residual = std::sqrt(sq / 6.0);
    m_status = Status::Done;
    for (int i = 0; i < 3; ++i)
        if (std::abs(m_scale[i] - 1.0) > m_p.maxScaleError || std::abs(m_offset[i]) > m_p.maxOffsetMPerS2) {
            m_status = Status::Refused;
            m_badAxis = i;
            break;
        }
}

QString AccSixPositionStep::message() const {
    switch (m_status) {
    case Status::Done:
        return tr("Accelerometer checked: offsets %1, %2, %3 m/s², scales %4, %5, %6.")
            .arg(QLocale().toString(m_offset.x(), 'f', 3)).arg(QLocale().toString(m_offset.y(), 'f', 3)).arg(QLocale().toString(m_offset.z(), 'f', 3))
            .arg(QLocale().toString(m_scale.x(), 'f', 3)).arg(QLocale().toString(m_scale.y(), 'f', 3)).arg(QLocale().toString(m_scale.z(), 'f', 3));
    case Status::Refused:
        return tr("The accelerometer's %1 axis is off (offset %2 m/s², scale %3): the unit needs service; use another unit.")
            .arg(QString(QChar(u'x' + m_badAxis)))
            .arg(QLocale().toString(m_offset[m_badAxis], 'f', 2))
            .arg(QLocale().toString(m_scale[m_badAxis], 'f', 3));
    case Status::Collecting: break;
    }
    QStringList missing;
    for (int k = 0; k < 6; ++k)
        if (!faceDone(k)) missing << faceName(k);
    if (m_holdFace >= 0 && !faceDone(m_holdFace))
        return tr("Hold still with %1 up… (%2 s)").arg(faceName(m_holdFace)).arg(QLocale().toString(holdRemainingS(), 'f', 1));
    return tr("Lay the unit still on each face in turn; still to do: %1.").arg(missing.join(QStringLiteral(", ")));
}

// --- SegmentLengthStep -----------------------------------------------------------------
void SegmentLengthStep::setPrevious(std::optional<double> upperArmM, std::optional<double> forearmM) {
    m_prevUpper = upperArmM;
    m_prevFore = forearmM;
    if (m_upper <= 0.0 && upperArmM) m_upper = *upperArmM;
    if (m_fore <= 0.0 && forearmM) m_fore = *forearmM;
}

void SegmentLengthStep::addRobot(const core::RobotSample& s) {
    if (!finite(s.p_r_ee)) return;
    m_robot.push_back(s);
    while (!m_robot.empty() && m_robot.front().t < s.t - m_p.captureWindowS) m_robot.pop_front();
}

bool SegmentLengthStep::captureLandmark(Landmark which) {
    if (m_robot.size() < 3) {
        m_captureMessage = TrMessage(kLenCtx, QT_TR_NOOP("No handle position from the robot: check that the robot is connected."));
        return false;
    }
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto& s : m_robot) mean += s.p_r_ee;
    mean /= static_cast<double>(m_robot.size());
    double sq = 0.0;
    for (const auto& s : m_robot) sq += (s.p_r_ee - mean).squaredNorm();
    const double spread = std::sqrt(sq / static_cast<double>(m_robot.size()));
    if (spread > m_p.captureMaxSpreadM) {
        m_captureMessage = TrMessage(kLenCtx, QT_TR_NOOP("The handle moved (%1 mm): hold its tip on the landmark and press again."))
                               .arg(1000.0 * spread, 0);
        return false;
    }
    m_landmarks[static_cast<std::size_t>(which)] = mean;
    m_captureMessage = {};
    return true;
}

std::optional<double> SegmentLengthStep::robotUpperArmM() const {
    if (!m_landmarks[0] || !m_landmarks[1]) return std::nullopt;
    return (*m_landmarks[0] - *m_landmarks[1]).norm();
}

std::optional<double> SegmentLengthStep::robotForearmM() const {
    if (!m_landmarks[1] || !m_landmarks[2]) return std::nullopt;
    return (*m_landmarks[1] - *m_landmarks[2]).norm();
}

std::vector<SegmentLengthStep::Finding> SegmentLengthStep::check() const {
    std::vector<Finding> out;
    const auto cm = [](double m) { return 100.0 * m; };
    if (!(m_upper >= m_p.upperArmMinM && m_upper <= m_p.upperArmMaxM))
        out.push_back({Problem::UpperArmOutOfRange,
                       tr("The upper-arm length %1 cm is outside %2–%3 cm: measure from the lateral acromion "
                          "to the radial head.")
                           .arg(QLocale().toString(cm(m_upper), 'f', 1))
                           .arg(QLocale().toString(cm(m_p.upperArmMinM), 'f', 0))
                           .arg(QLocale().toString(cm(m_p.upperArmMaxM), 'f', 0))});
    if (!(m_fore >= m_p.forearmMinM && m_fore <= m_p.forearmMaxM))
        out.push_back({Problem::ForearmOutOfRange,
                       tr("The forearm length %1 cm is outside %2–%3 cm: measure from the radial head to the "
                          "radial styloid.")
                           .arg(QLocale().toString(cm(m_fore), 'f', 1))
                           .arg(QLocale().toString(cm(m_p.forearmMinM), 'f', 0))
                           .arg(QLocale().toString(cm(m_p.forearmMaxM), 'f', 0))});
    if (const auto r = robotUpperArmM(); r && std::abs(*r - m_upper) > m_p.maxRobotDisagreementM)
        out.push_back({Problem::UpperArmDisagreesWithRobot,
                       tr("The upper-arm length disagrees with the robot by %1 cm (entered %2 cm, robot %3 cm): "
                          "measure again.")
                           .arg(QLocale().toString(cm(std::abs(*r - m_upper)), 'f', 0))
                           .arg(QLocale().toString(cm(m_upper), 'f', 1))
                           .arg(QLocale().toString(cm(*r), 'f', 1))});
    if (const auto r = robotForearmM(); r && std::abs(*r - m_fore) > m_p.maxRobotDisagreementM)
        out.push_back({Problem::ForearmDisagreesWithRobot,
                       tr("The forearm length disagrees with the robot by %1 cm (entered %2 cm, robot %3 cm): "
                          "measure again.")
                           .arg(QLocale().toString(cm(std::abs(*r - m_fore)), 'f', 0))
                           .arg(QLocale().toString(cm(m_fore), 'f', 1))
                           .arg(QLocale().toString(cm(*r), 'f', 1))});
    return out;
}

// --- ReferencePoseStep -----------------------------------------------------------------
ReferencePoseStep::ReferencePoseStep(const Params& p) { setParams(p); }

void ReferencePoseStep::setParams(const Params& p) {
    requirePositive(p.holdS, "holdS");
    p.geometry.model.validate();
    m_p = p;
    m_arm = StillnessMeter(p.still.windowS, p.still.accTolMPerS2);
    m_margAcc = StillnessMeter(p.still.windowS, p.still.accTolMPerS2);
    m_margGyr = StillnessMeter(p.still.windowS, p.still.gyrTolRadPerS);
    m_handle = StillnessMeter(p.still.windowS, p.still.posTolM);
    reset();
}

void ReferencePoseStep::reset() {
    m_arm.clear();
    m_margAcc.clear();
    m_margGyr.clear();
    m_handle.clear();
    m_status = Status::WaitingForStillness;
    m_reason = Reason::None;
    m_message = TrMessage(kRefCtx, QT_TR_NOOP("Bring the arm into the reference posture and keep still."));
    m_firstT = -1.0;
    m_lastT = -1e300;
    m_armSum = m_margSum = m_handleSum = Eigen::Vector3d::Zero();
    m_armN = m_margN = m_handleN = 0;
}

Eigen::Vector3d ReferencePoseStep::expectedArmUp_acc() const {
    const core::ArmKinematics k = core::forwardKinematics(m_p.geometry.model, m_p.qRef);
    const Eigen::Matrix3d R_r_acc = m_p.R_r_s0_ref * k.T_s0_e().linear() * m_p.geometry.R_e_acc;
    return R_r_acc.transpose() * Eigen::Vector3d::UnitZ();
}

Eigen::Vector3d ReferencePoseStep::expectedMargUp_m() const {
    return (m_p.R_r_P * m_p.R_P_m).transpose() * Eigen::Vector3d::UnitZ();
}

bool ReferencePoseStep::allStill() const {
    const bool handle = !m_p.requireRobot || m_handle.still();
    return m_arm.still() && m_margAcc.still() && m_margGyr.still() && handle;
}

double ReferencePoseStep::stillnessLevel() const {
    double l = std::max({m_arm.level(), m_margAcc.level(), m_margGyr.level()});
    if (m_p.requireRobot) l = std::max(l, m_handle.level());
    return l;
}

double ReferencePoseStep::remainingS() const {
    if (m_status == Status::Holding) return std::max(0.0, m_p.holdS - (m_lastT - m_holdStartS));
    if (m_status == Status::WaitingForStillness) return m_p.holdS;
    return 0.0;
}

std::optional<core::TimeInterval> ReferencePoseStep::interval() const {
    if (m_status != Status::Passed) return std::nullopt;
    return core::TimeInterval{m_holdStartS, m_endS};
}

void ReferencePoseStep::fail(Reason r, TrMessage msg) {
    m_status = Status::Failed;
    m_reason = r;
    m_message = std::move(msg);
}

void ReferencePoseStep::addArmAcc(const core::AccSample& s) {
    if (m_status == Status::Passed || m_status == Status::Failed || !finite(s.accMPerS2)) return;
    m_arm.add(s.t, s.accMPerS2);
    if (m_status == Status::Holding) {
        m_armSum += s.accMPerS2;
        ++m_armN;
    }
}

void ReferencePoseStep::addRobot(const core::RobotSample& s) {
    if (m_status == Status::Passed || m_status == Status::Failed || !finite(s.p_r_ee)) return;
    m_handle.add(s.t, s.p_r_ee);
    if (m_status == Status::Holding) {
        m_handleSum += s.p_r_ee;
        m_handleQ = s.q_r_ee;
        ++m_handleN;
    }
}

void ReferencePoseStep::addMarg(const core::MargSample& raw) {
    // The MARG (100 Hz) paces the step: stillness, the countdown and the end.
    if (m_status == Status::Passed || m_status == Status::Failed) return;
    if (!finite(raw.accMPerS2) || !finite(raw.gyrRadPerS)) return;
    const core::MargSample s = applyCalibration(m_cal, raw);
    if (m_firstT < 0.0) m_firstT = s.t;
    m_lastT = s.t;
    m_margAcc.add(s.t, s.accMPerS2);
    m_margGyr.add(s.t, s.gyrRadPerS);
    const bool still = allStill();
    if (m_status == Status::WaitingForStillness) {
        if (still) {
            m_status = Status::Holding;
            m_holdStartS = s.t;
            m_armSum = m_margSum = m_handleSum = Eigen::Vector3d::Zero();
            m_armN = m_margN = m_handleN = 0;
            m_message = TrMessage(kRefCtx, QT_TR_NOOP("Hold still…"));
        } else if (s.t - m_firstT > m_p.settleMaxS) {
            fail(Reason::NeverStill,
                 TrMessage(kRefCtx, QT_TR_NOOP("The patient did not keep still: support the arm in the reference posture, wait until the "
                    "meter is green and start again.")));
        } else {
            m_message = TrMessage(kRefCtx, QT_TR_NOOP("Bring the arm into the reference posture and keep still."));
        }
        return;
    }
    // Holding.
    if (!still && stillnessLevel() > 1.0) {
        fail(Reason::Moved, TrMessage(kRefCtx, QT_TR_NOOP("The arm moved: hold still for %1 s.")).arg(m_p.holdS, 0));
        return;
    }
    m_margSum += s.accMPerS2;
    ++m_margN;
    if (s.t - m_holdStartS >= m_p.holdS) {
        m_endS = s.t;
        evaluate();
    }
}

void ReferencePoseStep::evaluate() {
    if (m_armN < 10 || m_margN < 10 || (m_p.requireRobot && m_handleN < 10)) {
        const TrMessage which = m_armN < 10   ? TrMessage(kRefCtx, QT_TR_NOOP("upper-arm sensor"))
                                : m_margN < 10 ? TrMessage(kRefCtx, QT_TR_NOOP("shoulder sensor"))
                                               : TrMessage(kRefCtx, QT_TR_NOOP("robot"));
        fail(Reason::MissingStream,
             TrMessage(kRefCtx, QT_TR_NOOP("No data from the %1 during the hold: check its link and start again.")).arg(which));
        return;
    }
    const Eigen::Vector3d arm = m_armSum / static_cast<double>(m_armN);
    const Eigen::Vector3d marg = m_margSum / static_cast<double>(m_margN);
    const Eigen::Vector3d armUp = expectedArmUp_acc(), margUp = expectedMargUp_m();
    m_armMismatchDeg = deg(angleBetween(arm, armUp));
    m_margMismatchDeg = deg(angleBetween(marg, margUp));
    const double tol = m_p.maxGravityMismatchDeg;
    const bool armBad = m_armMismatchDeg > tol, margBad = m_margMismatchDeg > tol;
    if (armBad || margBad) {
        const double armAsMarg = deg(angleBetween(arm, margUp)), margAsArm = deg(angleBetween(marg, armUp));
        if (armAsMarg <= tol && margAsArm <= tol) {
            fail(Reason::SensorsSwapped,
                 TrMessage(kRefCtx, QT_TR_NOOP("The sensors look swapped: the unit paired as upper-arm sensor is on the shoulder. Swap the "
                    "two units (use the blink test) and start again.")));
            return;
        }
        if (armBad) {
            fail(Reason::ArmSensorMounting,
                 TrMessage(kRefCtx, QT_TR_NOOP("The upper-arm sensor's gravity is %1° from the expected direction (at most %2°): strap it as "
                    "in the picture, or the arm is not in the reference posture."))
                     .arg(m_armMismatchDeg, 0)
                     .arg(tol, 0));
            return;
        }
        fail(Reason::ShoulderSensorMounting,
             TrMessage(kRefCtx, QT_TR_NOOP("The shoulder sensor's gravity is %1° from the expected direction (at most %2°): place it flat on "
                "the acromion as in the picture and sit the patient upright."))
                 .arg(m_margMismatchDeg, 0)
                 .arg(tol, 0));
        return;
    }
    if (m_p.requireRobot) {
        Eigen::Isometry3d T_r_ee = Eigen::Isometry3d::Identity();
        T_r_ee.linear() = m_handleQ.normalized().toRotationMatrix();
        T_r_ee.translation() = m_handleSum / static_cast<double>(m_handleN);
        const Eigen::Vector3d p_w = (T_r_ee * m_p.geometry.T_ee_w).translation();
        const core::ArmKinematics k = core::forwardKinematics(m_p.geometry.model, m_p.qRef);
        m_shoulder_r = p_w - m_p.R_r_s0_ref * k.T_s0_w().translation();
        const double above = m_shoulder_r.z() - T_r_ee.translation().z();
        if (above < m_p.minShoulderAboveHandleM || above > m_p.maxShoulderAboveHandleM) {
            fail(Reason::ShoulderImplausible,
                 TrMessage(kRefCtx, QT_TR_NOOP("With these segment lengths the shoulder would be %1 cm above the handle (expected %2–%3 cm): "
                    "check the lengths and the posture."))
                     .arg(100.0 * above, 0)
                     .arg(100.0 * m_p.minShoulderAboveHandleM, 0)
                     .arg(100.0 * m_p.maxShoulderAboveHandleM, 0));
            return;
        }
    }
    m_status = Status::Passed;
    m_reason = Reason::None;
    m_message = TrMessage(kRefCtx, QT_TR_NOOP("Reference pose accepted."));
}

}  // namespace armrehab::ui::calibration
