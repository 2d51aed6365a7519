// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/calibration/calibration_wizard_logic.h"

#include "devices/robot/robot_link.h"

#include <QCoreApplication>
#include <QDir>
#include <QHostInfo>
#include <QJsonArray>
#include <QSerialPortInfo>

#include <algorithm>
#include <cmath>

namespace armrehab::ui::calibration {
namespace {

constexpr const char* kLogicCtx = "armrehab::ui::calibration::CalibrationWizardLogic";
constexpr const char* kPairCtx = "armrehab::ui::calibration::PairingLogic";

QString siteOf(devices::ShimmerRole r) {
    return r == devices::ShimmerRole::UpperArm ? QStringLiteral("upper_arm") : QStringLiteral("shoulder");
}

TrMessage unitName(devices::ShimmerRole r) {
    return r == devices::ShimmerRole::UpperArm
               ? TrMessage(kLogicCtx, QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizardLogic", "upper-arm sensor"))
               : TrMessage(kLogicCtx, QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizardLogic", "shoulder sensor"));
}

QJsonArray vecJson(const Eigen::Vector3d& v) { return QJsonArray{v.x(), v.y(), v.z()}; }
QJsonArray matJson(const Eigen::Matrix3d& m) {
    QJsonArray rows;
    for (int r = 0; r < 3; ++r) rows.append(QJsonArray{m(r, 0), m(r, 1), m(r, 2)});
    return rows;
}
std::optional<Eigen::Vector3d> vecFrom(const QJsonValue& v) {
    const QJsonArray a = v.toArray();
    if (a.size() != 3) return std::nullopt;
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i) {
        if (!a[i].isDouble()) return std::nullopt;
        out[i] = a[i].toDouble();
    }
    return out;
}
std::optional<Eigen::Matrix3d> matFrom(const QJsonValue& v) {
    const QJsonArray rows = v.toArray();
    if (rows.size() != 3) return std::nullopt;
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r) {
        const auto row = vecFrom(rows[r]);
        if (!row) return std::nullopt;
        m.row(r) = row->transpose();
    }
    return m;
}

}  // namespace

QString stepTitle(WizardStep step) {
    switch (step) {
    case WizardStep::Pairing: return QCoreApplication::translate(kLogicCtx, QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizardLogic", "Pairing"));
    case WizardStep::GyroBias: return QCoreApplication::translate(kLogicCtx, QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizardLogic", "Gyroscope"));
    case WizardStep::MagCalibration: return QCoreApplication::translate(kLogicCtx, QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizardLogic", "Magnetometer"));
    case WizardStep::Dock: return QCoreApplication::translate(kLogicCtx, QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizardLogic", "Dock"));
    case WizardStep::Placement: return QCoreApplication::translate(kLogicCtx, QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizardLogic", "Placement"));
    case WizardStep::SegmentLengths: return QCoreApplication::translate(kLogicCtx, QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizardLogic", "Segment lengths"));
    case WizardStep::ReferencePose: return QCoreApplication::translate(kLogicCtx, QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizardLogic", "Reference pose"));
    case WizardStep::Summary: return QCoreApplication::translate(kLogicCtx, QT_TRANSLATE_NOOP("armrehab::ui::calibration::CalibrationWizardLogic", "Summary"));
    }
    return {};
}

core::SessionMeta CalibrationOutcome::applyTo(core::SessionMeta meta) const {
    if (upperArmLengthM > 0.0) meta.upperArmLengthM = upperArmLengthM;
    if (forearmLengthM > 0.0) meta.forearmLengthM = forearmLengthM;
    if (margDock) meta.margDock = *margDock;
    if (referencePose) meta.referencePose = *referencePose;
    meta.referenceQRad = referenceQRad;
    meta.magRotation = selfChecksReused ? std::nullopt : magRotation;
    if (sensorCalibration.magHardIronUT || sensorCalibration.gyroBiasRadPerS) meta.margCalibration = sensorCalibration;
    return meta;
}

// --- PairingLogic ----------------------------------------------------------------------------
PairingLogic::PairingLogic(devices::DeviceManager& manager, QObject* parent) : QObject(parent), m_manager(manager) {
    m_workstation = QHostInfo::localHostName();
    connect(&m_manager, &devices::DeviceManager::deviceFound, this, [this](const devices::DiscoveredShimmer& d) {
        if (std::none_of(m_bt.begin(), m_bt.end(), [&](const auto& x) { return x.address == d.address; })) m_bt.push_back(d);
        refresh();
    });
    connect(&m_manager, &devices::DeviceManager::discoveryFinished, this, [this] {
        m_discovering = false;
        m_btMessage = m_bt.empty() ? TrMessage(kPairCtx, QT_TR_NOOP("No Shimmer3 unit found over Bluetooth: switch the units on, or use a serial port."))
                                   : TrMessage(kPairCtx, QT_TR_NOOP("Shimmer3 units found over Bluetooth: %1.")).arg(static_cast<long long>(m_bt.size()));
        emit changed();
    });
    connect(&m_manager, &devices::DeviceManager::discoveryFailed, this, [this](const QString& message) {
        m_discovering = false;
        m_btMessage = TrMessage(kPairCtx, QT_TR_NOOP("No Bluetooth discovery (%1): use the serial ports below (bound /dev/rfcomm* devices "
                         "or emulators)."))
                          .arg(message);
        emit changed();
    });
    connect(&m_manager, &devices::DeviceManager::linkQualityChanged, this, [this] { emit changed(); });
    connect(&m_manager, &devices::DeviceManager::robotQualityChanged, this, [this] { emit changed(); });
}

void PairingLogic::setStore(db::SensorStore* store, const QString& workstation) {
    m_store = store;
    if (!workstation.isEmpty()) m_workstation = workstation;
    refresh();
}

void PairingLogic::addSerialPath(const QString& path, const QString& label) {
    if (path.isEmpty() || m_extraPaths.contains(path)) return;
    m_extraPaths << path;
    m_extraLabels << (label.isEmpty() ? path : label);
    refresh();
}

void PairingLogic::refresh() {
    std::vector<PairingCandidate> list;
    const auto have = [&](const QString& a) {
        return std::any_of(list.begin(), list.end(), [&](const auto& c) { return c.address == a; });
    };
    if (m_store) {
        try {
            for (const auto& p : m_store->pairings(m_workstation)) {
                if (p.bodySite != QLatin1String("upper_arm") && p.bodySite != QLatin1String("shoulder")) continue;
                if (have(p.sensor.serial)) continue;
                PairingCandidate c;
                c.address = p.sensor.serial;
                c.label = p.sensor.label.isEmpty() ? p.sensor.serial : p.sensor.label;
                c.bluetooth = !p.sensor.serial.startsWith(QLatin1Char('/'));
                c.remembered = true;
                c.rememberedSite = p.bodySite;
                list.push_back(c);
            }
        } catch (const std::exception&) {
            // The database is optional for pairing: a failure only loses the suggestions.
        }
    }
    for (int i = 0; i < m_extraPaths.size(); ++i)
        if (!have(m_extraPaths[i])) list.push_back({m_extraPaths[i], m_extraLabels[i], false, false, {}});
    for (const QString& name : QDir(QStringLiteral("/dev")).entryList({QStringLiteral("rfcomm*")}, QDir::System)) {
        const QString path = QStringLiteral("/dev/") + name;
        if (!have(path)) list.push_back({path, path, false, false, {}});
    }
    for (const auto& info : QSerialPortInfo::availablePorts()) {
        const QString path = info.systemLocation();
        if (have(path)) continue;
        // Only ports a Shimmer can be behind: RFCOMM and USB/ACM serial adapters.
        if (!path.contains(QLatin1String("rfcomm")) && !path.contains(QLatin1String("USB")) &&
            !path.contains(QLatin1String("ACM")))
            continue;
        list.push_back({path, info.description().isEmpty() ? path : path + QStringLiteral(" — ") + info.description(),
                        false, false, {}});
    }
    for (const auto& d : m_bt)
        if (!have(d.address)) list.push_back({d.address, d.name + QStringLiteral(" (") + d.address + QLatin1Char(')'), true, false, {}});
    m_candidates = std::move(list);
    // Remembered pairings pre-assign their roles when nothing is chosen yet.
    for (const auto& c : m_candidates) {
        if (!c.remembered) continue;
        const std::size_t i = c.rememberedSite == QLatin1String("upper_arm") ? 0 : 1;
        if (m_assigned[i].isEmpty()) m_assigned[i] = c.address;
    }
    emit changed();
}

void PairingLogic::startDiscovery(int timeoutMs) {
    m_discovering = true;
    m_btMessage = TrMessage(kPairCtx, QT_TR_NOOP("Searching for Shimmer3 units over Bluetooth…"));
    emit changed();
    m_manager.startDiscovery(timeoutMs);
}

void PairingLogic::assign(devices::ShimmerRole role, const QString& address) {
    m_assigned[idx(role)] = address;
    m_confirmed[idx(role)] = false;
    emit changed();
}

QString PairingLogic::assigned(devices::ShimmerRole role) const { return m_assigned[idx(role)]; }

void PairingLogic::setRobotEndpoint(const QString& hostPort) {
    m_robot = hostPort.trimmed();
    emit changed();
}

bool PairingLogic::connectDevices() {
    m_problems.clear();
    if (m_assigned[0].isEmpty()) m_problems.push_back(TrMessage(kPairCtx, QT_TR_NOOP("Choose the unit for the upper arm.")));
    if (m_assigned[1].isEmpty()) m_problems.push_back(TrMessage(kPairCtx, QT_TR_NOOP("Choose the unit for the shoulder.")));
    if (!m_assigned[0].isEmpty() && m_assigned[0] == m_assigned[1])
        m_problems.push_back(TrMessage(kPairCtx, QT_TR_NOOP("The same unit cannot be on the upper arm and on the shoulder: choose two units.")));
    std::optional<devices::RobotLinkParams> robot;
    if (!m_robot.isEmpty()) {
        try {
            robot = devices::robotLinkParamsFor(m_robot);
        } catch (const std::exception& e) {
            m_problems.push_back(TrMessage(kPairCtx, QT_TR_NOOP("Robot endpoint: %1")).arg(QString::fromUtf8(e.what())));
        }
    }
    if (!m_problems.empty()) {
        emit changed();
        return false;
    }
    m_manager.stopAll();
    devices::ShimmerConfig arm;
    arm.role = devices::ShimmerRole::UpperArm;
    devices::ShimmerConfig shoulder;
    shoulder.role = devices::ShimmerRole::Shoulder;
    m_manager.assign(devices::ShimmerRole::UpperArm, m_assigned[0], arm);
    m_manager.assign(devices::ShimmerRole::Shoulder, m_assigned[1], shoulder);
    if (robot) m_manager.assignRobot(*robot);
    for (auto role : {devices::ShimmerRole::UpperArm, devices::ShimmerRole::Shoulder}) {
        auto* d = m_manager.driver(role);
        if (d && !m_watched.contains(d)) {
            m_watched.insert(d);
            connect(d, &QObject::destroyed, this, [this, d] { m_watched.remove(d); });
            connect(d, &devices::ShimmerDriver::ledBlinkFinished, this, [this, role](bool ok, const QString& msg) {
                emit blinkFinished(role, ok, msg);
                emit changed();
            });
            connect(d, &devices::ShimmerDriver::stateChanged, this, [this] { emit changed(); });
        }
    }
    m_confirmed = {false, false};
    m_manager.startAll();
    emit changed();
    return true;
}

double PairingLogic::batteryMilliVolt(devices::ShimmerRole role) const { return m_manager.quality(role).batteryMilliVolt; }

QString PairingLogic::firmware(devices::ShimmerRole role) const {
    const auto* d = m_manager.driver(role);
    if (!d || d->firmware().code() == 0) return {};
    return QString::fromStdString(d->firmware().toString());
}

bool PairingLogic::streaming(devices::ShimmerRole role) const {
    const auto* d = m_manager.driver(role);
    return d && d->state() == devices::ShimmerDriver::State::Streaming;
}

bool PairingLogic::robotAnswers() const { return m_manager.robotQuality().connected; }

bool PairingLogic::blink(devices::ShimmerRole role) {
    auto* d = m_manager.driver(role);
    return d && d->blinkLed(6, 250);
}

void PairingLogic::confirmBlink(devices::ShimmerRole role, bool onTheRightBodyPart) {
    m_confirmed[idx(role)] = onTheRightBodyPart;
    emit changed();
}

bool PairingLogic::blinkConfirmed(devices::ShimmerRole role) const { return m_confirmed[idx(role)]; }

bool PairingLogic::complete() const {
    const bool units = streaming(devices::ShimmerRole::UpperArm) && streaming(devices::ShimmerRole::Shoulder) &&
                       m_confirmed[0] && m_confirmed[1];
    return units && (m_robot.isEmpty() || robotAnswers());
}

void PairingLogic::remember() {
    if (!m_store) return;
    for (auto role : {devices::ShimmerRole::UpperArm, devices::ShimmerRole::Shoulder}) {
        const QString a = m_assigned[idx(role)];
        if (a.isEmpty()) continue;
        QString label = a;
        for (const auto& c : m_candidates)
            if (c.address == a) label = c.label;
        const qint64 id = m_store->upsertSensor(QStringLiteral("shimmer3"), a, label, firmware(role));
        m_store->pair(id, m_workstation, siteOf(role));
    }
    if (!m_robot.isEmpty()) {
        const qint64 id = m_store->upsertSensor(QStringLiteral("robot"), m_robot, m_robot);
        m_store->pair(id, m_workstation, QStringLiteral("robot"));
    }
}

std::optional<qint64> PairingLogic::sensorId(devices::ShimmerRole role) const {
    if (!m_store || m_assigned[idx(role)].isEmpty()) return std::nullopt;
    const auto s = m_store->sensorBySerial(m_assigned[idx(role)]);
    return s ? std::optional<qint64>(s->id) : std::nullopt;
}

// --- CalibrationWizardLogic ----------------------------------------------------------------
CalibrationWizardLogic::CalibrationWizardLogic(CalibrationSetup setup, QObject* parent)
    : QObject(parent), m_setup(std::move(setup)), m_gyro(m_setup.gyro), m_mag(m_setup.mag),
      m_dock([&] {
          DockStep::Params p = m_setup.dock;
          p.R_r_m_dock = m_setup.nominal.R_r_m_dock;
          return p;
      }()),
      m_lengths(m_setup.lengths) {
    m_lengths.setLengths(m_setup.previousUpperArmM.value_or(m_setup.nominal.upperArmLengthM),
                         m_setup.previousForearmM.value_or(m_setup.nominal.forearmLengthM));
    m_lengths.setPrevious(m_setup.previousUpperArmM, m_setup.previousForearmM);
    setSegmentLengths(m_lengths.upperArmM(), m_lengths.forearmM());
    m_linkTimer.setInterval(250);
    connect(&m_linkTimer, &QTimer::timeout, this, [this] {
        checkLinks(m_clock ? m_clock() : m_newestT + (m_sinceNewest.isValid() ? static_cast<double>(m_sinceNewest.elapsed()) * 1e-3 : 0.0));
    });
    m_linkTimer.start();
    m_emitThrottle.start();
}

void CalibrationWizardLogic::attach(devices::SampleSource* source) {
    connect(source, &devices::SampleSource::armAccSample, this, &CalibrationWizardLogic::addArmAcc);
    connect(source, &devices::SampleSource::shoulderMargSample, this, &CalibrationWizardLogic::addShoulderMarg);
    connect(source, &devices::SampleSource::robotSample, this, &CalibrationWizardLogic::addRobot);
}

void CalibrationWizardLogic::setSegmentLengths(double upperArmM, double forearmM) {
    m_lengths.setLengths(upperArmM, forearmM);
    ReferencePoseStep::Params p = m_setup.reference;
    p.R_r_s0_ref = m_setup.nominal.R_r_s0_ref;
    p.geometry.model.upperArmLengthM = std::clamp(upperArmM, 0.16, 0.59);
    p.geometry.model.forearmLengthM = std::clamp(forearmM, 0.13, 0.49);
    p.geometry.T_ee_w = m_setup.nominal.T_ee_w;
    p.geometry.R_e_acc = m_setup.nominal.R_e_acc;
    p.qRef = m_qRef.value_or(core::JointVector::Zero());
    p.R_P_m = m_setup.R_P_m;
    p.R_r_P = m_setup.R_r_P;
    p.requireRobot = m_setup.robotExpected;
    m_reference.setParams(p);
    m_reference.setSensorCalibration(currentSensorCalibration());
    touch();
}

void CalibrationWizardLogic::setRobotExpected(bool expected) {
    m_setup.robotExpected = expected;
    setSegmentLengths(m_lengths.upperArmM(), m_lengths.forearmM());
}

void CalibrationWizardLogic::setReferencePosture(std::optional<core::JointVector> qRad) {
    m_qRef = qRad;
    setSegmentLengths(m_lengths.upperArmM(), m_lengths.forearmM());
}

void CalibrationWizardLogic::offerStoredSelfChecks(const core::MargCalibrationInfo& info, const QDateTime& performedAt) {
    m_stored = info;
    m_storedAt = performedAt;
    touch();
}

void CalibrationWizardLogic::useStoredSelfChecks(bool use) {
    m_useStored = use && m_stored.has_value();
    m_dock.setSensorCalibration(currentSensorCalibration());
    m_reference.setSensorCalibration(currentSensorCalibration());
    touch();
}

core::MargCalibrationInfo CalibrationWizardLogic::currentSensorCalibration() const {
    if (m_useStored && m_stored) return *m_stored;
    return toMargCalibrationInfo(m_magResult, m_gyroBias);
}

void CalibrationWizardLogic::setStep(WizardStep step) {
    // Leaving a step keeps its result.
    if (m_step == WizardStep::GyroBias && m_gyro.status() == GyroBiasStep::Status::Done) {
        m_gyroBias = m_gyro.biasRadPerS();
        m_gyroStdErr = m_gyro.biasStdErrRadPerS();
    }
    if (m_step == WizardStep::MagCalibration) {
        const auto& r = m_mag.finish();
        if (r.accepted()) {
            m_magResult = r;
            m_magInterval = m_mag.interval();
        }
    }
    m_step = step;
    m_linkProblem = {};
    switch (step) {
    case WizardStep::GyroBias: m_gyro.reset(); break;
    case WizardStep::MagCalibration: m_mag.reset(); break;
    case WizardStep::Dock:
        m_dock.reset();
        m_dock.setSensorCalibration(currentSensorCalibration());
        break;
    case WizardStep::ReferencePose:
        m_reference.reset();
        m_reference.setSensorCalibration(currentSensorCalibration());
        break;
    default: break;
    }
    emit stepChanged(step);
    emit changed();
}

void CalibrationWizardLogic::restartStep() { setStep(m_step); }

void CalibrationWizardLogic::touch() {
    emit changed();
}

void CalibrationWizardLogic::setAccCheckActive(bool on) {
    m_accCheckOn = on;
    if (on) m_accCheck.reset();
    touch();
}

void CalibrationWizardLogic::addArmAcc(const core::AccSample& s) {
    m_lastArmT = s.t;
    if (m_accCheckOn) {
        const auto before = m_accCheck.facesDone();
        m_accCheck.addAcc(s.t, s.accMPerS2);
        if (m_accCheck.facesDone() != before || m_accCheck.status() != AccSixPositionStep::Status::Collecting) {
            if (m_accCheck.status() != AccSixPositionStep::Status::Collecting) m_accCheckOn = false;
            touch();
        }
    }
    if (s.t > m_newestT) {
        m_newestT = s.t;
        m_sinceNewest.restart();
    }
    if (m_step == WizardStep::ReferencePose) {
        m_reference.addArmAcc(s);
        if (m_reference.status() == ReferencePoseStep::Status::Passed) m_refInterval = m_reference.interval();
    }
}

void CalibrationWizardLogic::addRobot(const core::RobotSample& s) {
    m_lastRobotT = s.t;
    if (s.t > m_newestT) {
        m_newestT = s.t;
        m_sinceNewest.restart();
    }
    m_lengths.addRobot(s);
    if (m_step == WizardStep::ReferencePose) m_reference.addRobot(s);
}

void CalibrationWizardLogic::addShoulderMarg(const core::MargSample& s) {
    m_lastMargT = s.t;
    if (s.t > m_newestT) {
        m_newestT = s.t;
        m_sinceNewest.restart();
    }
    if (!m_linkProblem.isEmpty()) checkLinks(s.t);
    switch (m_step) {
    case WizardStep::GyroBias: {
        m_gyro.addMarg(s);
        if (m_gyro.status() == GyroBiasStep::Status::Done) {
            m_gyroBias = m_gyro.biasRadPerS();
            m_gyroStdErr = m_gyro.biasStdErrRadPerS();
        }
        break;
    }
    case WizardStep::MagCalibration: m_mag.addMarg(s); break;
    case WizardStep::Dock:
        m_dock.addMarg(s);
        if (m_dock.status() == DockStep::Status::Converged) {
            m_dockInterval = m_dock.interval();
            m_dockResidual = m_dock.residualDegPerS();
        }
        break;
    case WizardStep::ReferencePose:
        m_reference.addMarg(s);
        if (m_reference.status() == ReferencePoseStep::Status::Passed) {
            m_refInterval = m_reference.interval();
            m_armMismatch = m_reference.armGravityMismatchDeg();
            m_margMismatch = m_reference.shoulderGravityMismatchDeg();
        }
        break;
    default: break;
    }
    // The pages repaint at most 20 times a second, not at every sample.
    // (a burst of samples ends with one deferred repaint, so the last state is shown).
    if (m_emitThrottle.elapsed() >= 50) {
        m_emitThrottle.restart();
        emit changed();
    } else if (!m_emitPending) {
        m_emitPending = true;
        QTimer::singleShot(50, this, [this] {
            m_emitPending = false;
            m_emitThrottle.restart();
            emit changed();
        });
    }
}

void CalibrationWizardLogic::checkLinks(double nowS) {
    std::vector<TrMessage> silent;
    const double limit = m_setup.linkTimeoutS;
    const bool needMarg = m_step == WizardStep::GyroBias || m_step == WizardStep::MagCalibration ||
                          m_step == WizardStep::Dock || m_step == WizardStep::ReferencePose;
    const bool needArm = m_step == WizardStep::ReferencePose;
    const bool needRobot = m_setup.robotExpected && m_step == WizardStep::ReferencePose;
    if (needMarg && nowS - m_lastMargT > limit) silent.push_back(unitName(devices::ShimmerRole::Shoulder));
    if (needArm && nowS - m_lastArmT > limit) silent.push_back(unitName(devices::ShimmerRole::UpperArm));
    if (needRobot && nowS - m_lastRobotT > limit) silent.push_back(TrMessage(kLogicCtx, QT_TR_NOOP("robot")));
    TrMessage msg;
    if (!silent.empty())
        msg = TrMessage(kLogicCtx, QT_TR_NOOP("The %1 stopped answering: check that it is switched on and in range; the step goes on when it "
                                              "returns."))
                  .argJoined(silent, TrMessage(kLogicCtx, QT_TR_NOOP(" and the ")));
    if (msg.text() != m_linkProblem.text()) {
        m_linkProblem = msg;
        emit linkProblemChanged(msg.text());
        emit changed();
    }
}

bool CalibrationWizardLogic::canAdvance() const { return blockingReason().isEmpty(); }

QString CalibrationWizardLogic::blockingReason() const {
    // A step without its result always blocks, with its own words or these
    // (a step's message is empty before its first sample or fit).
    const auto notYet = [](const QString& m) { return m.isEmpty() ? tr("This step has no result yet: wait for it.") : m; };
    switch (m_step) {
    case WizardStep::GyroBias:
        if (m_useStored) return {};
        if (m_gyro.status() != GyroBiasStep::Status::Done) return notYet(m_gyro.message());
        return {};
    case WizardStep::MagCalibration:
        if (m_useStored) return {};
        if (!m_mag.result().accepted()) return notYet(m_mag.message());
        return {};
    case WizardStep::Dock:
        if (m_dock.status() != DockStep::Status::Converged) return notYet(m_dock.message());
        return {};
    case WizardStep::SegmentLengths: {
        const auto f = m_lengths.check();
        return f.empty() ? QString() : f.front().message;
    }
    case WizardStep::ReferencePose:
        if (m_reference.status() != ReferencePoseStep::Status::Passed) return notYet(m_reference.message());
        return {};
    default: return {};
    }
}

CalibrationOutcome CalibrationWizardLogic::outcome() const {
    CalibrationOutcome o;
    o.selfChecksReused = m_useStored && m_stored.has_value();
    o.sensorCalibration = currentSensorCalibration();
    if (!o.selfChecksReused) {
        o.magFit = m_magResult;
        o.gyroBiasRadPerS = m_gyroBias;
        o.gyroBiasStdErrRadPerS = m_gyroStdErr;
        o.magRotation = m_magInterval;
    } else {
        o.gyroBiasRadPerS = m_stored->gyroBiasRadPerS;
    }
    o.margDock = m_dockInterval;
    o.dockResidualDegPerS = m_dockResidual;
    o.referencePose = m_refInterval;
    o.referenceQRad = m_qRef;
    o.armGravityMismatchDeg = m_armMismatch;
    o.shoulderGravityMismatchDeg = m_margMismatch;
    o.upperArmLengthM = m_lengths.upperArmM();
    o.forearmLengthM = m_lengths.forearmM();
    if (m_accCheck.status() == AccSixPositionStep::Status::Done) {
        o.armAccOffsetMPerS2 = m_accCheck.offsetMPerS2();
        o.armAccScale = m_accCheck.scale();
    }
    const bool selfChecks = o.selfChecksReused || (m_gyroBias && m_magResult);
    o.complete = selfChecks && o.margDock && o.referencePose && m_lengths.check().empty();
    return o;
}

QJsonObject CalibrationWizardLogic::selfCheckJson() const {
    QJsonObject o;
    if (m_magResult) {
        o[QStringLiteral("mag_hard_iron_uT")] = vecJson(m_magResult->hardIronUT);
        o[QStringLiteral("mag_soft_iron")] = matJson(m_magResult->softIron);
        o[QStringLiteral("mag_field_uT")] = m_magResult->fieldStrengthUT;
        o[QStringLiteral("mag_relative_residual")] = m_magResult->relativeResidual;
        o[QStringLiteral("mag_coverage")] = m_magResult->coverage;
    }
    if (m_gyroBias) {
        o[QStringLiteral("gyro_bias_rad_per_s")] = vecJson(*m_gyroBias);
        o[QStringLiteral("gyro_bias_std_err_rad_per_s")] = m_gyroStdErr;
    }
    return o;
}

std::optional<core::MargCalibrationInfo> CalibrationWizardLogic::selfCheckFromJson(const QJsonObject& json) {
    core::MargCalibrationInfo info;
    info.magHardIronUT = vecFrom(json.value(QStringLiteral("mag_hard_iron_uT")));
    info.magSoftIron = matFrom(json.value(QStringLiteral("mag_soft_iron")));
    info.gyroBiasRadPerS = vecFrom(json.value(QStringLiteral("gyro_bias_rad_per_s")));
    if (!info.magHardIronUT || !info.magSoftIron || !info.gyroBiasRadPerS) return std::nullopt;
    return info;
}

}  // namespace armrehab::ui::calibration
