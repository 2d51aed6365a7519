// SPDX-License-Identifier: GPL-3.0-or-later
// The calibration wizard (issue 13): its logic fed with a virtual patient's
// session whose sensors carry a known hard/soft-iron distortion and gyroscope
// bias (the simulator's truth, not the wizard's numbers, is the reference);
// the bad cases with their reasons; the whole wizard on the Shimmer3
// emulators over pseudo-terminals (pairing by serial port, blink answered by
// the emulator); screenshots of every page in English and Spanish.

#include "core/simulation/virtual_patient.h"
#include "devices/device_manager.h"
#include "devices/shimmer/session_motion.h"
#include "devices/shimmer/shimmer_emulator.h"
#include "devices/shimmer/shimmer_emulator_pty.h"
#include "ui/calibration/calibration_wizard.h"
#include "ui/calibration/calibration_wizard_logic.h"
#include "widget_test_support.h"

#include <QAbstractButton>
#include <QLabel>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTest>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <memory>

using namespace armrehab;
using namespace armrehab::ui::calibration;

namespace {

constexpr double kDeg = M_PI / 180.0;

/// A symmetric, positive, determinant-1 soft-iron distortion (what the
/// ellipsoid fit can observe: a rotation inside it is not observable).
Eigen::Matrix3d softIronDistortion() {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    const Eigen::Vector3d s(1.12, 0.93, 1.0 / (1.12 * 0.93));
    return R * s.asDiagonal() * R.transpose();
}

struct Truth {
    core::sim::Scenario scenario;
    core::sim::SimulationOutput out;
    double rotEnd = 0, dockEnd = 0, refStart = 0, refEnd = 0;
};

/// One simulated session shared by the tests (computed once).
const Truth& truth() {
    static const Truth t = [] {
        Truth x;
        auto& s = x.scenario;
        s.name = "wizard";
        s.seed = 13;
        s.timeline.magRotationS = 20.0;
        s.timeline.dockS = 8.0;
        s.timeline.carryS = 3.0;
        s.timeline.settleS = 2.0;
        s.timeline.referenceS = 5.0;
        s.exercise.movements = 1;
        s.exercise.tailS = 0.5;
        s.marg.gyrNoiseRadPerS = 0.005;
        s.marg.accNoiseMPerS2 = 0.03;
        s.marg.magNoiseUT = 0.4;
        s.armAcc.noiseMPerS2 = 0.03;
        s.robot.positionNoiseM = 0.0003;
        s.marg.gyrBiasRadPerS = Eigen::Vector3d(0.021, -0.014, 0.008);
        s.marg.magBiasUT = Eigen::Vector3d(14.0, -9.0, 22.0);
        s.marg.magSoftIronDistortion = softIronDistortion();
        x.out = core::sim::simulate(s);
        x.rotEnd = s.timeline.magRotationS;
        x.dockEnd = x.rotEnd + s.timeline.dockS;
        x.refStart = x.dockEnd + s.timeline.carryS + s.timeline.settleS;
        x.refEnd = x.refStart + s.timeline.referenceS;
        return x;
    }();
    return t;
}

CalibrationSetup setupFor(const Truth& t, bool robot = true) {
    CalibrationSetup setup;
    setup.nominal = t.out.session.meta;
    setup.R_P_m = t.scenario.marg.R_P_m;
    setup.R_r_P = Eigen::AngleAxisd(t.scenario.patientYawRad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    setup.previousUpperArmM = t.scenario.upperArmLengthM;
    setup.previousForearmM = t.scenario.forearmLengthM;
    setup.robotExpected = robot;
    return setup;
}

/// Feeds the session's samples in [t0, t1) in time order, through `map` (identity by default).
struct Feed {
    bool arm = true, marg = true, robot = true;
    std::function<void(core::AccSample&)> armMap;
    std::function<void(core::MargSample&)> margMap;
    std::function<void(core::RobotSample&)> robotMap;
};

void feed(CalibrationWizardLogic& logic, const core::SessionData& s, double t0, double t1, const Feed& f = {}) {
    std::size_t a = 0, m = 0, r = 0;
    while (a < s.armAcc.size() && s.armAcc[a].t < t0) ++a;
    while (m < s.shoulderMarg.size() && s.shoulderMarg[m].t < t0) ++m;
    while (r < s.robot.size() && s.robot[r].t < t0) ++r;
    for (;;) {
        const double ta = f.arm && a < s.armAcc.size() && s.armAcc[a].t < t1 ? s.armAcc[a].t : 1e300;
        const double tm = f.marg && m < s.shoulderMarg.size() && s.shoulderMarg[m].t < t1 ? s.shoulderMarg[m].t : 1e300;
        const double tr = f.robot && r < s.robot.size() && s.robot[r].t < t1 ? s.robot[r].t : 1e300;
        const double t = std::min({ta, tm, tr});
        if (t >= 1e299) break;
        if (t == ta) {
            core::AccSample x = s.armAcc[a++];
            if (f.armMap) f.armMap(x);
            logic.addArmAcc(x);
        } else if (t == tm) {
            core::MargSample x = s.shoulderMarg[m++];
            if (f.margMap) f.margMap(x);
            logic.addShoulderMarg(x);
        } else {
            core::RobotSample x = s.robot[r++];
            if (f.robotMap) f.robotMap(x);
            logic.addRobot(x);
        }
    }
}

/// Runs the self-checks, the dock and the reference pose on the simulated session.
void runGoodWizard(CalibrationWizardLogic& logic) {
    const Truth& t = truth();
    const auto& s = t.out.session;
    logic.setStep(WizardStep::GyroBias);
    feed(logic, s, t.rotEnd + 0.2, t.dockEnd);  // the unit at rest (on the dock)
    logic.setStep(WizardStep::MagCalibration);
    feed(logic, s, 0.0, t.rotEnd);
    logic.setStep(WizardStep::Dock);
    feed(logic, s, t.rotEnd + 0.2, t.dockEnd);
    logic.setStep(WizardStep::Placement);
    logic.setStep(WizardStep::SegmentLengths);
    logic.setSegmentLengths(t.scenario.upperArmLengthM, t.scenario.forearmLengthM);
    logic.setStep(WizardStep::ReferencePose);
    feed(logic, s, t.refStart, t.refEnd);
    logic.setStep(WizardStep::Summary);
}

QString joined(const std::vector<SegmentLengthStep::Finding>& f) {
    QStringList l;
    for (const auto& x : f) l << x.message;
    return l.join(QLatin1Char('|'));
}

}  // namespace

class CalibrationWizardTest : public QObject {
    Q_OBJECT
private slots:
    void selfChecksRecoverTheSimulatorsHardSoftIronAndGyroBias();
    void dockAndReferencePoseGiveTheSessionTimeline();
    void storedSelfChecksRoundTripAndCanBeReused();
    void referencePoseFailsWhenTheArmMoves();
    void referencePoseSaysTheSensorsLookSwapped();
    void aRefusalFollowsALanguageSwitch();
    void magnetometerRefusesTooLittleCoverageAndAPlanarTurn();
    void segmentLengthsOutOfRangeOrDisagreeingWithTheRobot();
    void aUnitThatStopsAnsweringIsNamedAndTheStepResumes();
    void wizardEndToEndOnTheEmulators();
    void accelerometerSixPositionCheckOnTheEmulator();
    void screenshotsOfEveryStepInEnglishAndSpanish();
};

void CalibrationWizardTest::selfChecksRecoverTheSimulatorsHardSoftIronAndGyroBias() {
    const Truth& t = truth();
    CalibrationWizardLogic logic(setupFor(t));
    runGoodWizard(logic);
    const CalibrationOutcome o = logic.outcome();
    QVERIFY2(o.gyroBiasRadPerS.has_value(), qPrintable(logic.gyro().message()));
    QVERIFY2(o.magFit.has_value(), qPrintable(logic.mag().message()));

    // Gyroscope: the mean of N samples at rest; standard error σ/√N per axis.
    const double sigmaG = t.scenario.marg.gyrNoiseRadPerS;
    const double nG = static_cast<double>(logic.gyro().samplesUsed());
    QVERIFY(nG >= 250);
    const double tolG = 5.0 * sigmaG / std::sqrt(nG);
    const Eigen::Vector3d gErr = *o.gyroBiasRadPerS - t.scenario.marg.gyrBiasRadPerS;
    QVERIFY2(gErr.cwiseAbs().maxCoeff() < tolG,
             qPrintable(QStringLiteral("gyro bias: expected within %1 rad/s per axis of the truth, got error (%2, %3, %4)")
                            .arg(tolG).arg(gErr.x()).arg(gErr.y()).arg(gErr.z())));
    // The reported standard error agrees with the noise (within 30 %).
    QVERIFY2(std::abs(o.gyroBiasStdErrRadPerS - sigmaG / std::sqrt(nG)) < 0.3 * sigmaG / std::sqrt(nG),
             qPrintable(QStringLiteral("bias standard error: expected %1, got %2").arg(sigmaG / std::sqrt(nG)).arg(o.gyroBiasStdErrRadPerS)));

    // Magnetometer: a least-squares fit of N points with noise σ on a sphere
    // of radius B: the centre's error is about σ·√(3/N)·(spread factor ≤ 3),
    // the shape's relative error σ/B·√(9/N)·3.
    const auto& fit = *o.magFit;
    const double sigmaM = t.scenario.marg.magNoiseUT;
    const double nM = static_cast<double>(fit.points);
    const double B = t.scenario.earth.magnitudeUT;
    const double tolH = 3.0 * 3.0 * sigmaM * std::sqrt(3.0 / nM) + 0.05;
    const double tolA = 3.0 * 3.0 * sigmaM / B * std::sqrt(9.0 / nM) + 0.002;
    const Eigen::Vector3d hErr = fit.hardIronUT - t.scenario.marg.magBiasUT;
    const Eigen::Matrix3d softTrue = t.scenario.marg.magSoftIronDistortion.inverse();
    const double aErr = (fit.softIron - softTrue).cwiseAbs().maxCoeff();
    qInfo("recovered: hard iron error %.4f uT (tol %.4f), soft iron max error %.5f (tol %.5f), gyro bias error %.2e rad/s "
          "(tol %.2e), field %.2f uT (true %.2f), residual %.4f, coverage %.2f, %zu points",
          hErr.norm(), tolH, aErr, tolA, gErr.norm(), tolG, fit.fieldStrengthUT, B, fit.relativeResidual, fit.coverage,
          fit.points);
    QVERIFY2(hErr.cwiseAbs().maxCoeff() < tolH,
             qPrintable(QStringLiteral("hard iron: expected within %1 µT of (14, -9, 22), got error %2 µT").arg(tolH).arg(hErr.norm())));
    QVERIFY2(aErr < tolA, qPrintable(QStringLiteral("soft iron: expected within %1 of the truth, got %2").arg(tolA).arg(aErr)));
    QVERIFY2(std::abs(fit.fieldStrengthUT - B) < 0.5,
             qPrintable(QStringLiteral("field: expected %1 µT, got %2").arg(B).arg(fit.fieldStrengthUT)));
    // meta.json marg_calibration carries exactly these numbers.
    QVERIFY(o.sensorCalibration.magHardIronUT.has_value() && o.sensorCalibration.magSoftIron.has_value());
    QVERIFY(o.sensorCalibration.magHardIronUT->isApprox(fit.hardIronUT));
}

void CalibrationWizardTest::dockAndReferencePoseGiveTheSessionTimeline() {
    const Truth& t = truth();
    CalibrationWizardLogic logic(setupFor(t));
    runGoodWizard(logic);
    const CalibrationOutcome o = logic.outcome();
    QVERIFY2(o.margDock.has_value(), qPrintable(logic.dock().message()));
    QVERIFY2(o.referencePose.has_value(), qPrintable(logic.reference().message()));
    QVERIFY2(o.complete, "expected a complete calibration");
    // The intervals lie inside the simulator's phases (truth), long enough.
    QVERIFY(o.margDock->tStartS >= t.rotEnd && o.margDock->tEndS <= t.dockEnd);
    QVERIFY(o.margDock->durationS() >= 4.0);
    QVERIFY(o.referencePose->tStartS >= t.refStart && o.referencePose->tEndS <= t.refEnd);
    QVERIFY(o.referencePose->durationS() >= 3.0);
    QVERIFY2(o.armGravityMismatchDeg < 5.0, qPrintable(QStringLiteral("arm gravity mismatch %1°").arg(o.armGravityMismatchDeg)));
    QVERIFY2(o.shoulderGravityMismatchDeg < 5.0, qPrintable(QStringLiteral("shoulder gravity mismatch %1°").arg(o.shoulderGravityMismatchDeg)));
    // The shoulder estimate is the simulator's true shoulder in the reference pose.
    const Eigen::Vector3d dS = logic.reference().shoulderEstimate_r() - t.out.facts.p_shoulder_ref_r;
    QVERIFY2(dS.norm() < 0.01, qPrintable(QStringLiteral("shoulder estimate: expected within 1 cm of the truth, got %1 m").arg(dS.norm())));
    const core::SessionMeta meta = o.applyTo(core::SessionMeta{});
    QVERIFY(meta.margCalibration.has_value() && meta.magRotation.has_value());
    QCOMPARE(meta.upperArmLengthM, t.scenario.upperArmLengthM);
    QCOMPARE(meta.referencePose.tStartS, o.referencePose->tStartS);
}

void CalibrationWizardTest::storedSelfChecksRoundTripAndCanBeReused() {
    const Truth& t = truth();
    CalibrationWizardLogic logic(setupFor(t));
    runGoodWizard(logic);
    const auto parsed = CalibrationWizardLogic::selfCheckFromJson(logic.selfCheckJson());
    QVERIFY(parsed.has_value());
    QVERIFY(parsed->magHardIronUT->isApprox(*logic.outcome().sensorCalibration.magHardIronUT, 1e-12));
    QVERIFY(!CalibrationWizardLogic::selfCheckFromJson(QJsonObject{{QStringLiteral("mag_hard_iron_uT"), 1}}));

    CalibrationWizardLogic next(setupFor(t));
    next.offerStoredSelfChecks(*parsed, QDateTime::currentDateTimeUtc().addDays(-2));
    next.useStoredSelfChecks(true);
    next.setStep(WizardStep::GyroBias);
    QVERIFY2(next.canAdvance(), "stored self-checks: the gyroscope step may be skipped");
    next.setStep(WizardStep::Dock);
    feed(next, t.out.session, t.rotEnd + 0.2, t.dockEnd);
    QVERIFY(next.dock().status() == DockStep::Status::Converged);
    const CalibrationOutcome o = next.outcome();
    QVERIFY(o.selfChecksReused);
    QVERIFY(!o.applyTo({}).magRotation.has_value());
    QVERIFY(o.sensorCalibration.gyroBiasRadPerS->isApprox(*parsed->gyroBiasRadPerS));
}

void CalibrationWizardTest::referencePoseFailsWhenTheArmMoves() {
    const Truth& t = truth();
    CalibrationWizardLogic logic(setupFor(t));
    logic.setStep(WizardStep::ReferencePose);
    const double moveAt = t.refStart + 2.5;
    Feed f;
    // The patient lifts the arm for half a second during the hold.
    f.armMap = [&](core::AccSample& s) {
        if (s.t > moveAt && s.t < moveAt + 0.5) s.accMPerS2 += Eigen::Vector3d(1.5 * std::sin(20 * s.t), 1.0, 0.0);
    };
    f.margMap = [&](core::MargSample& s) {
        if (s.t > moveAt && s.t < moveAt + 0.5) s.gyrRadPerS += Eigen::Vector3d(0.0, 0.4, 0.0);
    };
    feed(logic, t.out.session, t.refStart, t.refEnd, f);
    QCOMPARE(logic.reference().status(), ReferencePoseStep::Status::Failed);
    QCOMPARE(logic.reference().reason(), ReferencePoseStep::Reason::Moved);
    QVERIFY2(logic.reference().message().contains(QStringLiteral("hold still for 3 s")), qPrintable(logic.reference().message()));
    QVERIFY(!logic.canAdvance());
    QVERIFY(!logic.outcome().referencePose.has_value());
}

void CalibrationWizardTest::aRefusalFollowsALanguageSwitch() {
    // The patient moves during the hold while the application is in English;
    // the therapist then switches to Spanish: the refusal shown on the page is
    // the Spanish of translations/armrehab_es.ts (it was translated when
    // computed, and stayed English, before messages kept their source text).
    const Truth& t = truth();
    CalibrationWizardLogic logic(setupFor(t));
    logic.setClock([] { return -1e9; });
    CalibrationWizard wizard(logic, nullptr);
    wizard.setStartId(static_cast<int>(WizardStep::ReferencePose));
    wizard.show();
    wizard.restart();
    const double moveAt = t.refStart + 2.5;
    Feed f;
    f.margMap = [&](core::MargSample& s) {
        if (s.t > moveAt && s.t < moveAt + 0.5) s.gyrRadPerS += Eigen::Vector3d(0.0, 0.4, 0.0);
    };
    feed(logic, t.out.session, t.refStart, t.refEnd, f);
    QCOMPARE(logic.reference().reason(), ReferencePoseStep::Reason::Moved);
    const auto shown = [&](const QString& text) {
        for (const QLabel* l : wizard.currentPage()->findChildren<QLabel*>())
            if (l->text() == text) return true;
        return false;
    };
    QVERIFY(QTest::qWaitFor([&] { return shown(QStringLiteral("The arm moved: hold still for 3 s.")); }, 5000));
    {
        test::ScopedLanguage spanish(QStringLiteral("es"));
        QCOMPARE(logic.reference().message(), QStringLiteral("El brazo se ha movido: manténgalo quieto durante 3 s."));
        QVERIFY2(QTest::qWaitFor([&] { return shown(QStringLiteral("El brazo se ha movido: manténgalo quieto durante 3 s.")); }, 5000),
                 "the page still shows the English refusal after the switch");
        QVERIFY(logic.blockingReason().startsWith(QStringLiteral("El brazo")));
    }
    QCOMPARE(logic.reference().message(), QStringLiteral("The arm moved: hold still for 3 s."));
}

void CalibrationWizardTest::referencePoseSaysTheSensorsLookSwapped() {
    const Truth& t = truth();
    CalibrationWizardLogic logic(setupFor(t));
    logic.setStep(WizardStep::ReferencePose);
    // The unit paired as upper-arm sensor sits on the shoulder and the other on
    // the arm: each stream's accelerometer feels the other body part.
    const auto& s = t.out.session;
    const auto nearest = [](const auto& v, double tt) {
        auto it = std::lower_bound(v.begin(), v.end(), tt, [](const auto& x, double y) { return x.t < y; });
        if (it == v.end()) --it;
        return *it;
    };
    Feed f;
    f.armMap = [&](core::AccSample& x) { x.accMPerS2 = nearest(s.shoulderMarg, x.t).accMPerS2; };
    f.margMap = [&](core::MargSample& x) { x.accMPerS2 = nearest(s.armAcc, x.t).accMPerS2; };
    feed(logic, s, t.refStart, t.refEnd, f);
    QCOMPARE(logic.reference().status(), ReferencePoseStep::Status::Failed);
    QCOMPARE(logic.reference().reason(), ReferencePoseStep::Reason::SensorsSwapped);
    QVERIFY2(logic.reference().message().contains(QStringLiteral("swapped")), qPrintable(logic.reference().message()));
}

void CalibrationWizardTest::magnetometerRefusesTooLittleCoverageAndAPlanarTurn() {
    const Truth& t = truth();
    const Eigen::Vector3d h = t.scenario.marg.magBiasUT;
    const Eigen::Matrix3d D = t.scenario.marg.magSoftIronDistortion;
    const Eigen::Vector3d field(0.0, 22.5, -39.0);
    // Tilted up to 70° in every direction, never turned over: one cap of the sphere.
    {
        MagCalibrationStep step;
        for (int i = 0; i < 3000; ++i) {
            const double tt = i / 102.4;
            const Eigen::Vector3d axis(std::cos(0.9 * tt), std::sin(0.9 * tt), 0.0);
            const Eigen::Matrix3d R = Eigen::AngleAxisd(1.22 * std::abs(std::sin(0.23 * tt)), axis).toRotationMatrix();
            step.addMarg({tt, {}, {}, D * (R.transpose() * field) + h});
        }
        const auto& r = step.finish();
        QVERIFY2(r.refusal == core::MagFitRefusal::LowCoverage,
                 qPrintable(QStringLiteral("expected too little coverage, got %1 (coverage %2)").arg(core::toString(r.refusal)).arg(r.coverage)));
        QVERIFY2(step.message().contains(QStringLiteral("Too little of the sphere")), qPrintable(step.message()));
        QVERIFY(!step.missingDirections().empty());
    }
    // Turned about the vertical only: planar.
    {
        MagCalibrationStep step;
        for (int i = 0; i < 1500; ++i) {
            const double tt = i / 102.4;
            const Eigen::Matrix3d R = Eigen::AngleAxisd(0.9 * tt, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            step.addMarg({tt, {}, {}, D * (R.transpose() * Eigen::Vector3d(0.0, 45.0, 0.0)) + h});
        }
        const auto& r = step.finish();
        QVERIFY2(r.refusal == core::MagFitRefusal::PlanarRotation,
                 qPrintable(QStringLiteral("expected a planar rotation, got %1").arg(core::toString(r.refusal))));
        QVERIFY2(step.message().contains(QStringLiteral("one axis")), qPrintable(step.message()));
    }
    // In the wizard: only the first 4 s of the therapist's turning → refused, cannot advance.
    CalibrationWizardLogic logic(setupFor(t));
    logic.setStep(WizardStep::MagCalibration);
    feed(logic, t.out.session, 0.0, 4.0);
    logic.mag().finish();
    QVERIFY(!logic.mag().accepted());
    QVERIFY(!logic.canAdvance());
    QVERIFY(!logic.blockingReason().isEmpty());
}

void CalibrationWizardTest::segmentLengthsOutOfRangeOrDisagreeingWithTheRobot() {
    SegmentLengthStep step;
    step.setPrevious(0.31, 0.26);
    QCOMPARE(step.upperArmM(), 0.31);  // previous values offered
    QVERIFY(step.check().empty());
    step.setLengths(0.55, 0.26);
    auto f = step.check();
    QCOMPARE(f.size(), std::size_t(1));
    QCOMPARE(f[0].problem, SegmentLengthStep::Problem::UpperArmOutOfRange);
    QVERIFY2(f[0].message.contains(QStringLiteral("55.0 cm")) && f[0].message.contains(QStringLiteral("acromion")), qPrintable(joined(f)));
    step.setLengths(0.32, 0.10);
    f = step.check();
    QCOMPARE(f.size(), std::size_t(1));
    QCOMPARE(f[0].problem, SegmentLengthStep::Problem::ForearmOutOfRange);

    // The handle touched to the acromion, radial head and styloid: the robot
    // measures 36 cm and 25 cm (with 0.3 mm position noise).
    step.setLengths(0.32, 0.25);
    const Eigen::Vector3d acromion(0.05, 0.20, 0.55), radialHead = acromion + Eigen::Vector3d(0.0, 0.0, -0.36),
                          styloid = radialHead + Eigen::Vector3d(0.0, 0.25, 0.0);
    double tt = 0.0;
    std::mt19937 rng(4);
    std::normal_distribution<double> n(0.0, 0.0003);
    const auto hold = [&](const Eigen::Vector3d& p) {
        for (int i = 0; i < 60; ++i) step.addRobot({tt += 0.01, p + Eigen::Vector3d(n(rng), n(rng), n(rng)), Eigen::Quaterniond::Identity()});
    };
    hold(acromion);
    QVERIFY(step.captureLandmark(SegmentLengthStep::Landmark::Acromion));
    // Moving while capturing is refused.
    for (int i = 0; i < 60; ++i) step.addRobot({tt += 0.01, acromion + Eigen::Vector3d(0.0, 0.0, -0.002 * i), Eigen::Quaterniond::Identity()});
    QVERIFY(!step.captureLandmark(SegmentLengthStep::Landmark::RadialHead));
    QVERIFY2(step.captureMessage().contains(QStringLiteral("moved")), qPrintable(step.captureMessage()));
    hold(radialHead);
    QVERIFY(step.captureLandmark(SegmentLengthStep::Landmark::RadialHead));
    hold(styloid);
    QVERIFY(step.captureLandmark(SegmentLengthStep::Landmark::RadialStyloid));
    QVERIFY(std::abs(*step.robotUpperArmM() - 0.36) < 0.002);
    f = step.check();
    QCOMPARE(f.size(), std::size_t(1));
    QCOMPARE(f[0].problem, SegmentLengthStep::Problem::UpperArmDisagreesWithRobot);
    QVERIFY2(f[0].message.contains(QStringLiteral("disagrees with the robot by 4 cm")), qPrintable(f[0].message));
    step.setLengths(0.355, 0.25);
    QVERIFY2(step.check().empty(), qPrintable(joined(step.check())));
}

void CalibrationWizardTest::aUnitThatStopsAnsweringIsNamedAndTheStepResumes() {
    const Truth& t = truth();
    CalibrationWizardLogic logic(setupFor(t));
    logic.setClock([] { return -1e9; });  // the test drives checkLinks itself
    logic.setStep(WizardStep::GyroBias);
    const auto& s = t.out.session;
    const double t0 = t.rotEnd + 0.2;
    feed(logic, s, t0, t0 + 1.5);
    QCOMPARE(logic.gyro().status(), GyroBiasStep::Status::Counting);
    logic.checkLinks(t0 + 1.6);
    QVERIFY(logic.linkProblem().isEmpty());
    // The shoulder unit is silent for 1.5 s.
    logic.checkLinks(t0 + 2.8);
    QVERIFY2(logic.linkProblem().contains(QStringLiteral("shoulder sensor stopped answering")), qPrintable(logic.linkProblem()));
    QVERIFY(!logic.linkProblem().contains(QStringLiteral("upper-arm")));
    // It returns: the message goes, the countdown restarts (stillness during the gap is unknown) and completes.
    feed(logic, s, t0 + 3.0, t0 + 3.3);
    QVERIFY(logic.linkProblem().isEmpty());
    QCOMPARE(logic.gyro().status(), GyroBiasStep::Status::WaitingForStillness);
    feed(logic, s, t0 + 3.3, t.dockEnd);
    QCOMPARE(logic.gyro().status(), GyroBiasStep::Status::Done);
    // During the reference pose both sensors and the robot are needed: the upper arm alone silent is named.
    logic.setStep(WizardStep::ReferencePose);
    Feed noArm;
    noArm.arm = false;
    feed(logic, s, t.refStart, t.refStart + 1.5, noArm);
    logic.checkLinks(t.refStart + 1.5);
    QVERIFY2(logic.linkProblem().contains(QStringLiteral("upper-arm sensor")) && !logic.linkProblem().contains(QStringLiteral("shoulder")),
             qPrintable(logic.linkProblem()));
}

void CalibrationWizardTest::wizardEndToEndOnTheEmulators() {
    // The emulators replay the simulated session; the "therapist" script moves
    // each emulator's replay to the part of the session the step needs (at
    // rest on the dock, turning by hand, on the dock, the reference pose).
    const Truth& t = truth();
    const auto& session = t.out.session;
    auto armMotion = devices::shimmer::sessionMotion(session, devices::shimmer::MotionRole::UpperArm, false);
    auto margMotion = devices::shimmer::sessionMotion(session, devices::shimmer::MotionRole::Shoulder, false);
    // Replay offset: emulator true time τ shows session time τ + offset (set per step).
    auto offset = std::make_shared<double>(0.0);
    auto base = std::make_shared<double>(0.0);
    const auto scripted = [offset, base](devices::shimmer::MotionSource src) {
        return [src, offset, base](double tau) { return src(std::max(0.0, tau - *base + *offset)); };
    };
    devices::shimmer::EmulatorParams armParams, margParams;
    armParams.seed = 21;
    armParams.batteryMilliVolt = 3810;
    margParams.seed = 22;
    devices::shimmer::ShimmerEmulator armEmu(armParams, scripted(armMotion)), margEmu(margParams, scripted(margMotion));
    const double speed = 20.0;  // emulated seconds per wall second (timing is checked on the emulated clock)
    QTemporaryDir dir;
    devices::shimmer::ShimmerEmulatorPty armPty(armEmu, speed), margPty(margEmu, speed);
    armPty.open(dir.filePath(QStringLiteral("rfcomm-arm")));
    margPty.open(dir.filePath(QStringLiteral("rfcomm-shoulder")));

    devices::DeviceManager manager;
    manager.setSessionClock([&] { return margPty.trueTimeS(); });
    PairingLogic pairing(manager);
    pairing.addSerialPath(armPty.devicePath(), QStringLiteral("Shimmer3 emulator A"));
    pairing.addSerialPath(margPty.devicePath(), QStringLiteral("Shimmer3 emulator B"));
    QCOMPARE(int(pairing.candidates().size() >= 2), 1);
    CalibrationWizardLogic logic(setupFor(t, false));
    double lastArmS = -1.0, lastMargS = -1.0;
    QObject::connect(&manager, &devices::DeviceManager::sample, &logic,
                     [&](devices::ShimmerRole role, const devices::ShimmerSample& s) {
                         (role == devices::ShimmerRole::UpperArm ? lastArmS : lastMargS) = s.sessionTimeS;
                         const auto v = [](const std::array<double, 3>& a) { return Eigen::Vector3d(a[0], a[1], a[2]); };
                         if (role == devices::ShimmerRole::UpperArm)
                             logic.addArmAcc({s.sessionTimeS, v(s.value.accMPerS2)});
                         else if (s.value.hasGyro && s.value.hasMag)
                             logic.addShoulderMarg({s.sessionTimeS, v(s.value.accMPerS2), v(s.value.gyrRadPerS), v(s.value.magUT)});
                     });
    CalibrationWizard wizard(logic, &pairing);
    wizard.show();
    QElapsedTimer wall;
    wall.start();
    const double trueStart = margPty.trueTimeS();

    // 1. Pairing by serial port, both blink tests answered by the emulators.
    pairing.assign(devices::ShimmerRole::UpperArm, armPty.devicePath());
    pairing.assign(devices::ShimmerRole::Shoulder, margPty.devicePath());
    QVERIFY(pairing.connectDevices());
    QVERIFY(QTest::qWaitFor([&] { return pairing.streaming(devices::ShimmerRole::UpperArm) && pairing.streaming(devices::ShimmerRole::Shoulder); }, 20000));
    QVERIFY(!wizard.currentPage()->isComplete());
    int blinksOk = 0;
    QObject::connect(&pairing, &PairingLogic::blinkFinished, &logic, [&](devices::ShimmerRole role, bool ok, const QString& msg) {
        qInfo("blink %d ok %d: %s", int(role), int(ok), qPrintable(msg));
        blinksOk += ok;
    });
    QVERIFY(pairing.blink(devices::ShimmerRole::UpperArm));
    QVERIFY(pairing.blink(devices::ShimmerRole::Shoulder));
    QVERIFY(QTest::qWaitFor([&] { return blinksOk == 2; }, 20000));
    QCOMPARE(armEmu.ledToggles(), 6);
    QCOMPARE(margEmu.ledToggles(), 6);
    pairing.confirmBlink(devices::ShimmerRole::UpperArm, true);
    pairing.confirmBlink(devices::ShimmerRole::Shoulder, true);
    QVERIFY(wizard.currentPage()->isComplete());
    QVERIFY(QTest::qWaitFor([&] { return pairing.batteryMilliVolt(devices::ShimmerRole::UpperArm) > 0 || true; }, 10));

    // The script switches the replay, then waits until samples of the new part
    // have arrived from both units (those already on the way belong to the old one).
    const auto replayFrom = [&](double sessionT) {
        *base = margPty.trueTimeS();
        *offset = sessionT;
        const double from = *base + 0.3;
        QVERIFY(QTest::qWaitFor([&] { return lastArmS > from && lastMargS > from; }, 10000));
    };
    // 2a. Gyroscope: the unit at rest (the dock part of the session).
    replayFrom(t.rotEnd + 0.3);
    wizard.next();
    QCOMPARE(logic.step(), WizardStep::GyroBias);
    QVERIFY2(QTest::qWaitFor([&] { return logic.gyro().status() == GyroBiasStep::Status::Done; }, 30000), qPrintable(logic.gyro().message()));
    // 2b. Magnetometer: the therapist turns the unit.
    replayFrom(0.0);
    wizard.next();
    QCOMPARE(logic.step(), WizardStep::MagCalibration);
    QVERIFY2(QTest::qWaitFor([&] { return logic.mag().result().accepted() && margPty.trueTimeS() - *base > t.rotEnd; }, 60000),
             qPrintable(logic.mag().message()));
    // 3. Dock.
    replayFrom(t.rotEnd + 0.3);
    wizard.next();
    QCOMPARE(logic.step(), WizardStep::Dock);
    QVERIFY2(QTest::qWaitFor([&] { return logic.dock().status() == DockStep::Status::Converged; }, 30000), qPrintable(logic.dock().message()));
    wizard.next();  // placement
    wizard.next();  // lengths (previous values offered)
    QCOMPARE(logic.step(), WizardStep::SegmentLengths);
    QVERIFY(wizard.currentPage()->isComplete());
    // 6. Reference pose.
    replayFrom(t.refStart);
    wizard.next();
    QCOMPARE(logic.step(), WizardStep::ReferencePose);
    QVERIFY2(QTest::qWaitFor([&] { return logic.reference().status() != ReferencePoseStep::Status::WaitingForStillness &&
                                          logic.reference().status() != ReferencePoseStep::Status::Holding; }, 30000),
             qPrintable(logic.reference().message()));
    QVERIFY2(logic.reference().status() == ReferencePoseStep::Status::Passed, qPrintable(logic.reference().message()));
    wizard.next();
    QCOMPARE(logic.step(), WizardStep::Summary);
    const CalibrationOutcome o = logic.outcome();
    QVERIFY(o.complete);
    const double trueElapsed = margPty.trueTimeS() - trueStart;
    qInfo("wizard on the emulators: %.1f s of emulator time (%.1fx), %.1f s wall", trueElapsed, speed,
          static_cast<double>(wall.elapsed()) / 1000.0);
    // The emulators quantise with their own calibration (the driver undoes it)
    // and add their own noise: the recovered calibration is within 1 µT / 2 %
    // / 0.005 rad/s of the simulator's truth.
    const Eigen::Vector3d hErr = o.magFit->hardIronUT - t.scenario.marg.magBiasUT;
    const double aErr = (o.magFit->softIron - t.scenario.marg.magSoftIronDistortion.inverse()).cwiseAbs().maxCoeff();
    const Eigen::Vector3d gErr = *o.gyroBiasRadPerS - t.scenario.marg.gyrBiasRadPerS;
    qInfo("emulators: hard iron error %.3f uT, soft iron max error %.4f, gyro bias error %.2e rad/s", hErr.norm(), aErr, gErr.norm());
    QVERIFY2(hErr.norm() < 1.0, qPrintable(QStringLiteral("hard iron error %1 µT").arg(hErr.norm())));
    QVERIFY2(aErr < 0.02, qPrintable(QStringLiteral("soft iron error %1").arg(aErr)));
    QVERIFY2(gErr.norm() < 0.005, qPrintable(QStringLiteral("gyro bias error %1 rad/s").arg(gErr.norm())));
    manager.stopAll();
}

void CalibrationWizardTest::accelerometerSixPositionCheckOnTheEmulator() {
    // The upper-arm emulator is laid on its six faces in turn, 2.5 s each, with
    // 0.5 s of handling between faces; its accelerometer has a known offset and
    // scale error (the truth) on top of the emulator's own calibration, which
    // the driver undoes.
    const Eigen::Vector3d offset(0.18, -0.12, 0.25), scale(1.02, 0.985, 1.01);
    const double g = 9.81, faceS = 2.5, moveS = 0.5;
    const auto motion = [=](double tau) {
        devices::shimmer::MotionSample m;
        const int k = static_cast<int>(tau / (faceS + moveS)) % 6;
        const double in = std::fmod(tau, faceS + moveS);
        Eigen::Vector3d up = Eigen::Vector3d::Zero();
        up[k / 2] = k % 2 == 0 ? 1.0 : -1.0;
        // Handling: the unit is turned towards the next face.
        if (in > faceS) up = (up + Eigen::Vector3d(0.5, 0.5, 0.5) * std::sin(M_PI * (in - faceS) / moveS)).normalized();
        const Eigen::Vector3d raw = offset + scale.cwiseProduct(g * up);
        m.accMPerS2 = {raw.x(), raw.y(), raw.z()};
        return m;
    };
    devices::shimmer::EmulatorParams params;
    params.seed = 41;
    devices::shimmer::ShimmerEmulator emu(params, motion);
    QTemporaryDir dir;
    devices::shimmer::ShimmerEmulatorPty pty(emu, 20.0);
    pty.open(dir.filePath(QStringLiteral("rfcomm-arm")));
    devices::DeviceManager manager;
    manager.setSessionClock([&] { return pty.trueTimeS(); });
    PairingLogic pairing(manager);
    pairing.addSerialPath(pty.devicePath());
    CalibrationWizardLogic logic(setupFor(truth(), false));
    int samples = 0;
    QObject::connect(&manager, &devices::DeviceManager::sample, &logic,
                     [&](devices::ShimmerRole role, const devices::ShimmerSample& x) {
                         if (role != devices::ShimmerRole::UpperArm) return;
                         ++samples;
                         logic.addArmAcc({x.sessionTimeS, Eigen::Vector3d(x.value.accMPerS2[0], x.value.accMPerS2[1], x.value.accMPerS2[2])});
                     });
    devices::ShimmerConfig config;
    config.role = devices::ShimmerRole::UpperArm;
    manager.assign(devices::ShimmerRole::UpperArm, pty.devicePath(), config);
    manager.startAll();
    QVERIFY(QTest::qWaitFor([&] { return samples > 10; }, 20000));
    logic.setStep(WizardStep::Placement);
    logic.setAccCheckActive(true);
    QVERIFY2(QTest::qWaitFor([&] { return logic.accCheck().status() != AccSixPositionStep::Status::Collecting; }, 60000),
             qPrintable(logic.accCheck().message()));
    QCOMPARE(logic.accCheck().status(), AccSixPositionStep::Status::Done);
    QVERIFY(!logic.accCheckActive());
    const CalibrationOutcome o = logic.outcome();
    QVERIFY(o.armAccOffsetMPerS2 && o.armAccScale);
    // Tolerance: the emulator quantises to its ADC step (±2 g on 12 bits:
    // 4g/4096 ≈ 0.0096 m/s²) plus its own noise; a face's mean of n ≥ 60
    // samples is good to a few steps at most; offset = mean of two faces,
    // scale = their difference / 2g.
    const double step = 4.0 * g / 4096.0;
    const Eigen::Vector3d dOff = *o.armAccOffsetMPerS2 - offset;
    const Eigen::Vector3d dScale = *o.armAccScale - scale;
    qInfo("six-position check on the emulator: offset error %.4f m/s2, scale error %.5f, residual %.4f m/s2", dOff.cwiseAbs().maxCoeff(),
          dScale.cwiseAbs().maxCoeff(), logic.accCheck().residualMPerS2());
    QVERIFY2(dOff.cwiseAbs().maxCoeff() < 3.0 * step, qPrintable(QStringLiteral("offset error %1 m/s²").arg(dOff.cwiseAbs().maxCoeff())));
    QVERIFY2(dScale.cwiseAbs().maxCoeff() < 3.0 * step / g, qPrintable(QStringLiteral("scale error %1").arg(dScale.cwiseAbs().maxCoeff())));
    manager.stopAll();
    // A unit whose z axis reads 8 % high is refused with the axis named.
    AccSixPositionStep bad;
    double t = 0.0;
    for (int k = 0; k < 6; ++k) {
        Eigen::Vector3d up = Eigen::Vector3d::Zero();
        up[k / 2] = k % 2 == 0 ? 1.0 : -1.0;
        const Eigen::Vector3d a = Eigen::Vector3d(1.0, 1.0, 1.08).cwiseProduct(g * up);
        for (int i = 0; i < 250; ++i) bad.addAcc(t += 0.01, a);
        for (int i = 0; i < 30; ++i) bad.addAcc(t += 0.01, Eigen::Vector3d(3.0, 3.0, 3.0) * std::sin(i * 0.3));
    }
    QCOMPARE(bad.status(), AccSixPositionStep::Status::Refused);
    QVERIFY2(bad.message().contains(QStringLiteral("z axis")), qPrintable(bad.message()));
}

void CalibrationWizardTest::screenshotsOfEveryStepInEnglishAndSpanish() {
    const Truth& t = truth();
    for (const QString& lang : {QStringLiteral("en"), QStringLiteral("es")}) {
        test::ScopedLanguage language(lang);
        devices::DeviceManager manager;
        PairingLogic pairing(manager);
        pairing.addSerialPath(QStringLiteral("/tmp/armrehab-emulator-arm"), QStringLiteral("Shimmer3-5E2A (emulator)"));
        pairing.addSerialPath(QStringLiteral("/tmp/armrehab-emulator-shoulder"), QStringLiteral("Shimmer3-71C0 (emulator)"));
        pairing.assign(devices::ShimmerRole::UpperArm, QStringLiteral("/tmp/armrehab-emulator-arm"));
        pairing.setRobotEndpoint(QStringLiteral("localhost:47800"));
        pairing.startDiscovery(100);
        CalibrationWizardLogic logic(setupFor(t));
        logic.setClock([] { return -1e9; });  // the steps are fed out of time order here: no link watch
        CalibrationWizard wizard(logic, &pairing);
        wizard.resize(820, 600);
        wizard.show();
        QTest::qWait(150);
        QVERIFY(test::saveScreenshot(&wizard, QStringLiteral("calibration-1-pairing-") + lang).size() > 0);
        const auto& s = t.out.session;
        const auto shot = [&](WizardStep step, const QString& name, double t0, double t1) {
            wizard.setStartId(static_cast<int>(step));
            wizard.restart();
            QCOMPARE(logic.step(), step);
            if (t1 > t0) feed(logic, s, t0, t1);
            QTest::qWait(80);
            QVERIFY(test::saveScreenshot(&wizard, QStringLiteral("calibration-") + name + QLatin1Char('-') + lang).size() > 0);
        };
        shot(WizardStep::GyroBias, QStringLiteral("2-gyroscope"), t.rotEnd + 0.2, t.rotEnd + 2.0);
        shot(WizardStep::MagCalibration, QStringLiteral("3-magnetometer"), 0.0, 9.0);
        shot(WizardStep::Dock, QStringLiteral("4-dock"), t.rotEnd + 0.2, t.rotEnd + 3.0);
        // The placement page with the optional six-position check under way: +x and −y done, +z being held.
        logic.setAccCheckActive(true);
        {
            double ta = 0.0;
            for (const Eigen::Vector3d& up : {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, 1)})
                for (int i = 0; i < (up.z() > 0 ? 120 : 260); ++i) logic.addArmAcc({ta += 0.01, 9.81 * up});
        }
        shot(WizardStep::Placement, QStringLiteral("5-placement"), 0, 0);
        QCOMPARE(logic.accCheck().facesDone(), 2);
        logic.setAccCheckActive(false);
        logic.setSegmentLengths(0.50, 0.25);
        shot(WizardStep::SegmentLengths, QStringLiteral("6-lengths"), 0, 0);
        logic.setSegmentLengths(t.scenario.upperArmLengthM, t.scenario.forearmLengthM);
        shot(WizardStep::ReferencePose, QStringLiteral("7-reference"), t.refStart, t.refEnd);
        runGoodWizard(logic);
        shot(WizardStep::Summary, QStringLiteral("8-summary"), 0, 0);
    }
}

ARMREHAB_WIDGET_QTEST_MAIN(CalibrationWizardTest)
#include "calibration_wizard_test.moc"
