// SPDX-License-Identifier: GPL-3.0-or-later
// The session runner on paired devices (issues 10 and 13): two Shimmer3
// emulators on pseudo-terminals and the robot simulator over UDP replay a
// simulated session whose shoulder MARG carries a known hard/soft-iron
// distortion and gyroscope bias. The runner opens the calibration wizard:
// pairing by serial port with the blink test answered by the emulators and
// the robot's link check, then the self-checks, dock, placement, lengths and
// reference pose on the devices' live session (devices::LiveSession). The
// "therapist" script moves every emulator's replay to the part of the session
// each step needs. Checked against the simulator's truth: the recording's
// meta.json carries the wizard's calibration, the pairing is remembered and
// offered first next time, an aborted trial is stored as aborted.

#include "core/session/session_io.h"
#include "core/simulation/virtual_patient.h"
#include "db/database.h"
#include "db/repository.h"
#include "db/schema.h"
#include "db/sensor_store.h"
#include "devices/live_session.h"
#include "devices/robot/replay_path.h"
#include "devices/robot/robot_simulator.h"
#include "devices/shimmer/session_motion.h"
#include "devices/shimmer/shimmer_emulator.h"
#include "devices/shimmer/shimmer_emulator_pty.h"
#include "ui/calibration/calibration_wizard_logic.h"
#include "ui/session/session_page.h"
#include "ui/session/session_runner.h"
#include "widget_test_support.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QHostInfo>
#include <QLineEdit>
#include <QPushButton>
#include <QWizard>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

using namespace armrehab;
using armrehab::ui::SessionPhase;
using armrehab::ui::calibration::WizardStep;
using devices::ShimmerRole;

namespace {

constexpr double kSpeed = 10.0;  // emulated seconds per wall second

/// Which part of the session the emulators and the robot replay: from session
/// time `from` on, looping over [loopStart, loopEnd) when loopEnd > loopStart.
struct Script {
    double base = 0.0;  // emulator true time when this part began
    double from = 0.0, loopStart = 0.0, loopEnd = 0.0;
    [[nodiscard]] double sessionTime(double tau) const {
        double t = from + std::max(0.0, tau - base);
        if (loopEnd > loopStart && t >= loopEnd) t = loopStart + std::fmod(t - loopEnd, loopEnd - loopStart);
        return t;
    }
};

}  // namespace

class SessionDevicesTest : public QObject {
    Q_OBJECT
private slots:
    void calibratedSessionOnTheEmulatorsWithTheWizard();
};

void SessionDevicesTest::calibratedSessionOnTheEmulatorsWithTheWizard() {
    // The session the devices replay: the virtual patient with its sensor errors.
    ui::SessionPlan simPlan;
    simPlan.upperArmLengthM = 0.31;
    simPlan.forearmLengthM = 0.26;
    simPlan.movementsPerTrial = 1;
    simPlan.seed = 5;
    const core::sim::Scenario scenario = ui::virtualPatientScenario(simPlan);
    const core::sim::SimulationOutput sim = core::sim::simulate(scenario);
    const core::SessionData& session = sim.session;
    const core::SessionMeta& m = session.meta;
    const double t0 = session.robot.front().t;  // the replays' time 0 (session_motion.h)

    auto script = std::make_shared<Script>();
    const auto scripted = [script, t0](devices::shimmer::MotionSource src) {
        return [src, script, t0](double tau) { return src(script->sessionTime(tau) - t0); };
    };
    devices::shimmer::EmulatorParams armParams, margParams;
    armParams.seed = 31;
    armParams.batteryMilliVolt = 3810;
    margParams.seed = 32;
    margParams.batteryMilliVolt = 3920;
    devices::shimmer::ShimmerEmulator armEmu(
        armParams, scripted(devices::shimmer::sessionMotion(session, devices::shimmer::MotionRole::UpperArm, false)));
    devices::shimmer::ShimmerEmulator margEmu(
        margParams, scripted(devices::shimmer::sessionMotion(session, devices::shimmer::MotionRole::Shoulder, false)));
    QTemporaryDir dir;
    devices::shimmer::ShimmerEmulatorPty armPty(armEmu, kSpeed), margPty(margEmu, kSpeed);
    armPty.open(dir.filePath(QStringLiteral("rfcomm-arm")));
    margPty.open(dir.filePath(QStringLiteral("rfcomm-shoulder")));
    devices::RobotSimParams robotParams;
    robotParams.speed = kSpeed;
    const devices::RobotPath robotPath = devices::replayRobotSamples(session.robot, false);
    devices::RobotSimulator robot(robotParams, [robotPath, script, t0](double tau) {
        return robotPath(script->sessionTime(tau) - t0);
    });
    robot.listen();
    // One emulated clock for the script (the emulators and the robot started together).
    const auto now = [&] { return margPty.trueTimeS(); };

    // The clinic.
    std::optional<db::Database> database;
    database.emplace(db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath("clinic.sqlite"))));
    db::Actor actor;
    actor.name = QStringLiteral("test-therapist");
    db::Repository repo(*database, actor);
    db::Patient p;
    p.recordNumber = QStringLiteral("MRN-7");
    p.familyName = QStringLiteral("Núñez");
    p.givenName = QStringLiteral("Ana");
    p.upperArmLengthM = 0.31;
    p.forearmLengthM = 0.26;
    const qint64 patientId = repo.addPatient(p);

    ui::SessionPlan plan;
    plan.patientId = patientId;
    plan.upperArmLengthM = 0.31;
    plan.forearmLengthM = 0.26;
    plan.source = ui::SessionSourceKind::Devices;
    plan.trunkRestraint = {true};
    plan.movementsPerTrial = 1;
    plan.sessionsDirectory = dir.filePath(QStringLiteral("sessions"));
    plan.serialPorts = {armPty.devicePath(), margPty.devicePath()};
    plan.robotEndpoint = QStringLiteral("127.0.0.1:%1").arg(robot.port());
    plan.nominalMeta = m;
    plan.workstation = QStringLiteral("ws-test");
    const auto wallStart = std::chrono::steady_clock::now();
    plan.deviceClock = [wallStart] {
        return kSpeed * std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    };

    ui::SessionRunner runner(&repo);
    QElapsedTimer wall;
    wall.start();
    const double emuStart = now();
    runner.start(plan);
    QCOMPARE(runner.phase(), SessionPhase::Calibrating);
    ui::calibration::PairingLogic* pairing = runner.pairing();
    ui::calibration::CalibrationWizardLogic* w = runner.calibration();
    QVERIFY(pairing != nullptr && w != nullptr);
    QCOMPARE(pairing->robotEndpoint(), plan.robotEndpoint);

    // 1. Pairing by serial port; the blink test answered by each emulator; the robot's link check.
    script->base = now();
    script->from = m.margDock.tStartS + 0.3;
    script->loopStart = script->from;
    script->loopEnd = m.margDock.tEndS - 0.05;
    pairing->assign(ShimmerRole::UpperArm, armPty.devicePath());
    pairing->assign(ShimmerRole::Shoulder, margPty.devicePath());
    QVERIFY2(pairing->connectDevices(), qPrintable(pairing->problems().join(QLatin1Char(' '))));
    QVERIFY(QTest::qWaitFor([&] { return pairing->streaming(ShimmerRole::UpperArm) && pairing->streaming(ShimmerRole::Shoulder) &&
                                         pairing->robotAnswers(); }, 30000));
    int blinksOk = 0;
    QObject::connect(pairing, &ui::calibration::PairingLogic::blinkFinished, this,
                     [&](ShimmerRole, bool ok, const QString&) { blinksOk += ok ? 1 : 0; });
    QVERIFY(pairing->blink(ShimmerRole::UpperArm));
    QVERIFY(pairing->blink(ShimmerRole::Shoulder));
    QVERIFY(QTest::qWaitFor([&] { return blinksOk == 2; }, 30000));
    QCOMPARE(armEmu.ledToggles(), 6);
    QCOMPARE(margEmu.ledToggles(), 6);
    QVERIFY(!pairing->complete());  // not before the therapist has seen each unit blink on its body part
    pairing->confirmBlink(ShimmerRole::UpperArm, true);
    pairing->confirmBlink(ShimmerRole::Shoulder, true);
    QVERIFY(pairing->complete());

    // The script: the replays switch, then the step restarts once the new part
    // has reached the session (samples already on their way belong to the old one).
    const auto part = [&](WizardStep step, double from, double loopStart, double loopEnd) {
        script->base = now();
        script->from = from;
        script->loopStart = loopStart;
        script->loopEnd = loopEnd;
        w->setStep(step);
        const double base = script->base;
        QVERIFY(QTest::qWaitFor([&] { return now() > base + 0.5; }, 20000));
        w->restartStep();
    };
    const double dock0 = m.margDock.tStartS + 0.3, dock1 = m.margDock.tEndS - 0.05;
    // 2a. Gyroscope: the unit at rest. Leaving the pairing page starts the live session.
    part(WizardStep::GyroBias, dock0, dock0, dock1);
    QVERIFY(runner.liveSession() != nullptr);
    QVERIFY2(QTest::qWaitFor([&] { return w->gyro().status() == ui::calibration::GyroBiasStep::Status::Done; }, 60000),
             qPrintable(w->gyro().message() + QLatin1Char(' ') + w->linkProblem()));
    // 2b. Magnetometer: one whole turn of the unit by hand.
    const core::TimeInterval rot = *m.magRotation;
    part(WizardStep::MagCalibration, rot.tStartS, rot.tStartS, rot.tEndS);
    const double turnBase = script->base;
    QVERIFY2(QTest::qWaitFor([&] { return w->mag().result().accepted() && now() > turnBase + rot.durationS() + 0.5; }, 60000),
             qPrintable(w->mag().message()));
    // 3. Dock.
    part(WizardStep::Dock, dock0, dock0, dock1);
    QVERIFY2(QTest::qWaitFor([&] { return w->dock().status() == ui::calibration::DockStep::Status::Converged; }, 60000),
             qPrintable(w->dock().message()));
    // 4.–6. Carried to the shoulder, sitting still, the reference pose (held).
    part(WizardStep::Placement, m.margDock.tEndS, m.referencePose.tStartS, m.referencePose.tEndS - 0.05);
    w->setStep(WizardStep::SegmentLengths);
    QVERIFY2(w->canAdvance(), qPrintable(w->blockingReason()));
    w->setStep(WizardStep::ReferencePose);
    QVERIFY2(QTest::qWaitFor([&] { return w->reference().status() == ui::calibration::ReferencePoseStep::Status::Passed ||
                                          w->reference().status() == ui::calibration::ReferencePoseStep::Status::Failed; }, 60000),
             qPrintable(w->reference().message()));
    QVERIFY2(w->reference().status() == ui::calibration::ReferencePoseStep::Status::Passed, qPrintable(w->reference().message()));
    w->setStep(WizardStep::Summary);
    QString why;
    QVERIFY2(runner.acceptCalibration(&why), qPrintable(why));
    QCOMPARE(runner.phase(), SessionPhase::ReadyForTrial);
    qInfo("wizard on the emulators and the robot simulator: %.1f s emulated (%.0fx), %.1f s wall", now() - emuStart, kSpeed,
          static_cast<double>(wall.elapsed()) * 1e-3);

    // A trial, aborted after a few emulated seconds: stored as aborted, the recording readable.
    runner.startTrial();
    QCOMPARE(runner.phase(), SessionPhase::TrialRunning);
    const double trialBase = now();
    QVERIFY(QTest::qWaitFor([&] { return now() > trialBase + 2.0; }, 20000));
    runner.abort();
    QCOMPARE(runner.phase(), SessionPhase::Aborted);
    const std::vector<db::Trial> trials = repo.sessionTrials(runner.sessionId());
    QCOMPARE(trials.size(), std::size_t(1));
    QCOMPARE(trials[0].status, QStringLiteral("aborted"));

    // meta.json of the devices' recording is the wizard's: its calibration
    // reproduces the simulator's truth (emulator quantisation and noise: the
    // tolerances of the wizard's emulator test), its intervals are on the recording's clock.
    const core::SessionData rec = core::readSession(std::filesystem::path(runner.sessionFolder().toStdString()));
    const ui::VirtualSensorErrors truth = ui::virtualSensorErrors();
    QVERIFY(rec.meta.margCalibration && rec.meta.margCalibration->magHardIronUT && rec.meta.margCalibration->gyroBiasRadPerS);
    const double hErr = (*rec.meta.margCalibration->magHardIronUT - truth.magHardIronUT).norm();
    const double aErr = (*rec.meta.margCalibration->magSoftIron - truth.magSoftIronDistortion.inverse()).cwiseAbs().maxCoeff();
    const double gErr = (*rec.meta.margCalibration->gyroBiasRadPerS - truth.gyroBiasRadPerS).norm();
    qInfo("devices' meta.json vs the simulator: hard iron %.3f uT, soft iron %.4f, gyro bias %.2e rad/s", hErr, aErr, gErr);
    QVERIFY2(hErr < 1.0, qPrintable(QStringLiteral("hard iron error %1 µT").arg(hErr)));
    QVERIFY2(aErr < 0.02, qPrintable(QStringLiteral("soft iron error %1").arg(aErr)));
    QVERIFY2(gErr < 0.005, qPrintable(QStringLiteral("gyro bias error %1 rad/s").arg(gErr)));
    QVERIFY(rec.meta.margDock.tStartS >= rec.shoulderMarg.front().t);
    QVERIFY(rec.meta.margDock.tEndS <= rec.meta.referencePose.tStartS);
    QVERIFY(rec.meta.referencePose.tEndS <= rec.shoulderMarg.back().t);
    QVERIFY(rec.robot.size() > 100 && rec.armAcc.size() > 100);
    // The robot's handle was still during the recorded reference pose (it replays the simulator's).
    double maxDev = 0.0;
    std::optional<Eigen::Vector3d> first;
    for (const auto& r : rec.robot) {
        if (r.t < rec.meta.referencePose.tStartS || r.t > rec.meta.referencePose.tEndS) continue;
        if (!first) first = r.p_r_ee;
        maxDev = std::max(maxDev, (r.p_r_ee - *first).norm());
    }
    QVERIFY2(first && maxDev < 0.01, qPrintable(QStringLiteral("handle moved %1 m in the reference pose").arg(maxDev)));

    // The pairing is remembered and offered first next time, with the robot;
    // the shoulder unit's self-checks are stored with it.
    const db::SensorStore store(*database, actor);
    QStringList sites;
    for (const auto& pr : store.pairings(QStringLiteral("ws-test"))) sites << pr.bodySite + QLatin1Char('=') + pr.sensor.serial;
    QVERIFY2(sites.contains(QStringLiteral("shoulder=") + margPty.devicePath()), qPrintable(sites.join(QLatin1Char(' '))));
    QVERIFY2(sites.contains(QStringLiteral("robot=") + plan.robotEndpoint), qPrintable(sites.join(QLatin1Char(' '))));
    const auto shoulder = store.sensorBySerial(margPty.devicePath());
    QVERIFY(shoulder && store.latestCalibration(shoulder->id, QStringLiteral("marg_self_check"), 1.0));
    ui::SessionPlan again = plan;
    again.robotEndpoint.clear();
    ui::SessionRunner next(&repo);
    next.start(again);
    QCOMPARE(next.phase(), SessionPhase::Calibrating);
    QCOMPARE(next.pairing()->assigned(ShimmerRole::UpperArm), armPty.devicePath());
    QCOMPARE(next.pairing()->assigned(ShimmerRole::Shoulder), margPty.devicePath());
    QCOMPARE(next.pairing()->robotEndpoint(), plan.robotEndpoint);
    QVERIFY(next.pairing()->candidates().front().remembered);
    next.abort();
    QCOMPARE(next.phase(), SessionPhase::Aborted);

    // The session page on paired devices: the remembered pairing of this
    // workstation shown on the form, the robot endpoint proposed, and the
    // wizard opened on its pairing page (English and Spanish screenshots).
    db::SensorStore here(*database, actor);
    for (const auto& pr : store.pairings(QStringLiteral("ws-test"))) here.pair(pr.sensor.id, QHostInfo::localHostName(), pr.bodySite);
    for (const QString& lang : {QStringLiteral("en"), QStringLiteral("es")}) {
        test::ScopedLanguage language(lang);
        ui::SessionRunner shown(&repo);
        ui::SessionPage page(shown);
        page.setSessionsDirectory(plan.sessionsDirectory);
        page.setPatient(patientId, QStringLiteral("Ana Núñez"), 0.31, 0.26, QStringLiteral("right"));
        page.resize(900, 520);
        page.show();
        auto* source = page.findChild<QComboBox*>(QStringLiteral("setupSource"));
        QVERIFY(source != nullptr);
        source->setCurrentIndex(source->findData(static_cast<int>(ui::SessionSourceKind::Devices)));
        auto* robotField = page.findChild<QLineEdit*>(QStringLiteral("setupRobot"));
        QVERIFY(robotField && robotField->isVisible());
        QCOMPARE(robotField->text(), plan.robotEndpoint);  // the remembered robot
        QVERIFY(test::saveScreenshot(&page, QStringLiteral("session-setup-devices-") + lang).size() > 0);
        QTest::mouseClick(page.findChild<QPushButton*>(QStringLiteral("setupStart")), Qt::LeftButton);
        QCOMPARE(shown.phase(), SessionPhase::Calibrating);
        auto* wizard = qobject_cast<QWizard*>(page.calibrationWizard());
        QVERIFY(wizard != nullptr && wizard->isVisible());
        QCOMPARE(shown.pairing()->assigned(ShimmerRole::Shoulder), margPty.devicePath());
        QTest::qWait(50);
        QVERIFY(test::saveScreenshot(wizard, QStringLiteral("session-devices-wizard-pairing-") + lang).size() > 0);
        wizard->reject();  // Cancel: the session is aborted
        QCOMPARE(shown.phase(), SessionPhase::Aborted);
    }
}

ARMREHAB_WIDGET_QTEST_MAIN(SessionDevicesTest)
#include "session_devices_test.moc"
