// SPDX-License-Identifier: GPL-3.0-or-later
// What the wizard's calibration is worth (issue 13, "a session reconstructed
// with it is as accurate as one with the true calibration"): the virtual
// patient of the session runner, whose shoulder MARG has a hard/soft-iron
// distortion and a gyroscope bias (ui::virtualSensorErrors), is calibrated by
// the wizard's logic; the session is then reconstructed offline three times,
// with the wizard's stored calibration, with the simulator's TRUE calibration
// and with none, and compared with the simulator's ground truth (joint angles,
// the shoulder's heading). Also measured: the heading error of the shoulder
// estimate with and without the wizard's calibration (printed; the report
// quotes it).

#include "core/orientation/orientation_error.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/simulation/virtual_patient.h"
#include "ui/calibration/calibration_wizard_logic.h"
#include "ui/session/session_runner.h"
#include "widget_test_support.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace armrehab;
using namespace armrehab::ui::calibration;

namespace {

constexpr double kDeg = M_PI / 180.0;

void feed(CalibrationWizardLogic& logic, const core::SessionData& s, double t0, double t1) {
    std::size_t a = 0, m = 0, r = 0;
    while (a < s.armAcc.size() && s.armAcc[a].t < t0) ++a;
    while (m < s.shoulderMarg.size() && s.shoulderMarg[m].t < t0) ++m;
    while (r < s.robot.size() && s.robot[r].t < t0) ++r;
    for (;;) {
        const double ta = a < s.armAcc.size() && s.armAcc[a].t < t1 ? s.armAcc[a].t : 1e300;
        const double tm = m < s.shoulderMarg.size() && s.shoulderMarg[m].t < t1 ? s.shoulderMarg[m].t : 1e300;
        const double tr = r < s.robot.size() && s.robot[r].t < t1 ? s.robot[r].t : 1e300;
        const double t = std::min({ta, tm, tr});
        if (t >= 1e299) break;
        if (t == ta) logic.addArmAcc(s.armAcc[a++]);
        else if (t == tm) logic.addShoulderMarg(s.shoulderMarg[m++]);
        else logic.addRobot(s.robot[r++]);
    }
}

struct Accuracy {
    core::JointVector rmseRad = core::JointVector::Zero();
    double headingRmseDeg = 0.0;
    double headingMaxDeg = 0.0;
    std::size_t n = 0;
};

/// The session reconstructed with `meta` against the simulator's truth over the exercise.
Accuracy accuracy(const core::sim::SimulationOutput& sim, const core::SessionMeta& meta) {
    core::SessionData s = sim.session;
    s.meta = meta;
    const core::ReconstructionResult rec = core::reconstructSession(s);
    Accuracy out;
    core::OrientationRmse heading;
    core::JointVector sum2 = core::JointVector::Zero();
    for (const auto& x : rec.samples) {
        if (!x.valid()) continue;
        const auto it = std::lower_bound(sim.truth.begin(), sim.truth.end(), x.tS - 1e-9,
                                         [](const core::sim::TruthSample& t, double v) { return t.t < v; });
        if (it == sim.truth.end() || std::abs(it->t - x.tS) > 1e-6 || it->phase != core::sim::Phase::Exercise) continue;
        const core::JointVector e = x.qRad - it->qRad;
        sum2 += e.cwiseProduct(e);
        const core::OrientationErrorRad oe = core::orientationError(x.q_r_s0, Eigen::Quaterniond(it->T_r_s0.linear()));
        heading.add(oe);
        out.headingMaxDeg = std::max(out.headingMaxDeg, oe.headingRad / kDeg);
        ++out.n;
    }
    if (out.n > 0) out.rmseRad = (sum2 / static_cast<double>(out.n)).cwiseSqrt();
    out.headingRmseDeg = heading.headingDeg();
    return out;
}

}  // namespace

class WizardAccuracyTest : public QObject {
    Q_OBJECT
private slots:
    void aSessionWithTheWizardsCalibrationIsAsAccurateAsWithTheTrueOne();
};

void WizardAccuracyTest::aSessionWithTheWizardsCalibrationIsAsAccurateAsWithTheTrueOne() {
    ui::SessionPlan plan;
    plan.upperArmLengthM = 0.31;
    plan.forearmLengthM = 0.26;
    plan.movementsPerTrial = 8;
    plan.seed = 11;
    core::sim::Scenario sc = ui::virtualPatientScenario(plan);
    // The trunk twists and leans towards each target: the shoulder unit turns,
    // so an uncorrected hard/soft iron turns its heading estimate with it.
    sc.trunk.twistPeakRad = 25.0 * kDeg;
    sc.trunk.leanPeakRad = 10.0 * kDeg;
    const core::sim::SimulationOutput sim = core::sim::simulate(sc);
    const core::SessionMeta& m = sim.session.meta;

    // The wizard on the simulated calibration (each step on its part of the session).
    CalibrationSetup setup;
    setup.nominal = m;
    setup.R_P_m = sc.marg.R_P_m;
    setup.previousUpperArmM = sc.upperArmLengthM;
    setup.previousForearmM = sc.forearmLengthM;
    CalibrationWizardLogic w(setup);
    w.setClock([] { return -1e9; });  // fed out of time order: no link watch
    w.setStep(WizardStep::GyroBias);
    feed(w, sim.session, m.margDock.tStartS + 0.2, m.margDock.tEndS);
    w.setStep(WizardStep::MagCalibration);
    feed(w, sim.session, m.magRotation->tStartS, m.magRotation->tEndS);
    w.setStep(WizardStep::Dock);
    QVERIFY2(w.outcome().magFit.has_value(), qPrintable(w.mag().message()));
    QVERIFY2(w.outcome().gyroBiasRadPerS.has_value(), qPrintable(w.gyro().message()));
    const core::MargCalibrationInfo wizard = w.outcome().sensorCalibration;
    const std::size_t nMag = w.outcome().magFit->points;
    const std::size_t nGyro = w.gyro().samplesUsed();

    const ui::VirtualSensorErrors e = ui::virtualSensorErrors();
    core::MargCalibrationInfo trueCal;
    trueCal.magHardIronUT = e.magHardIronUT;
    trueCal.magSoftIron = e.magSoftIronDistortion.inverse();
    trueCal.gyroBiasRadPerS = e.gyroBiasRadPerS;

    core::SessionMeta withWizard = m, withTruth = m, without = m;
    withWizard.margCalibration = wizard;
    withWizard.magRotation.reset();  // the reconstruction must use the wizard's numbers, not its own fit
    withTruth.margCalibration = trueCal;
    withTruth.magRotation.reset();
    without.margCalibration.reset();
    without.magRotation.reset();  // raw magnetometer; gyroscope bias from the dock (the reconstruction's own)
    const Accuracy a = accuracy(sim, withWizard), b = accuracy(sim, withTruth), c = accuracy(sim, without);
    QVERIFY(a.n > 1000 && a.n == b.n);

    // Tolerance from the noise. The wizard's hard-iron centre of N readings
    // with noise σ_m has a standard error ≈ σ_m·√(3/N), its soft-iron shape ≈
    // σ_m/B·√(9/N) (relative); a field error δ in the horizontal plane turns
    // the heading by δ/B_h. The gyroscope bias of N_g samples at rest has a
    // standard error σ_g/√N_g; integrated over the bridge from the dock to the
    // end of the reference pose it tilts the calibration by that × T. No joint
    // angle moves more than the shoulder frame does: 3 standard errors of both.
    const double sigmaM = sc.marg.magNoiseUT, B = sc.earth.magnitudeUT;
    const double Bh = B * std::cos(sc.earth.inclinationRad);
    const double nM = static_cast<double>(nMag);
    const double magRad = (sigmaM * std::sqrt(3.0 / nM) + sigmaM * std::sqrt(9.0 / nM)) / Bh;
    const double bridgeS = m.referencePose.tEndS - m.margDock.tEndS;
    const double gyroRad = sc.marg.gyrNoiseRadPerS / std::sqrt(static_cast<double>(nGyro)) * bridgeS;
    const double tolDeg = 3.0 * (magRad + gyroRad) / kDeg;
    for (int j = 0; j < 5; ++j) {
        qInfo("q%d RMSE: wizard %.3f deg, true calibration %.3f deg, none %.3f deg (tolerance %.3f deg)", j + 1,
              a.rmseRad[j] / kDeg, b.rmseRad[j] / kDeg, c.rmseRad[j] / kDeg, tolDeg);
        QVERIFY2(std::abs(a.rmseRad[j] - b.rmseRad[j]) / kDeg < tolDeg,
                 qPrintable(QStringLiteral("q%1: RMSE %2° with the wizard's calibration, %3° with the true one (tolerance %4°)")
                                .arg(j + 1).arg(a.rmseRad[j] / kDeg).arg(b.rmseRad[j] / kDeg).arg(tolDeg)));
    }
    qInfo("shoulder heading error (RMSE / max over the exercise, %zu samples): wizard %.3f / %.3f deg, true calibration "
          "%.3f / %.3f deg, no calibration %.3f / %.3f deg",
          a.n, a.headingRmseDeg, a.headingMaxDeg, b.headingRmseDeg, b.headingMaxDeg, c.headingRmseDeg, c.headingMaxDeg);
    // The test can see a calibration that is not applied: without one the
    // distortion costs more than the tolerance.
    QVERIFY2(c.headingRmseDeg > b.headingRmseDeg + tolDeg,
             qPrintable(QStringLiteral("without calibration the heading RMSE is %1°, with the truth %2°").arg(c.headingRmseDeg).arg(b.headingRmseDeg)));
    QVERIFY2(std::abs(a.headingRmseDeg - b.headingRmseDeg) < tolDeg,
             qPrintable(QStringLiteral("heading RMSE %1° with the wizard, %2° with the truth").arg(a.headingRmseDeg).arg(b.headingRmseDeg)));
}

ARMREHAB_WIDGET_QTEST_MAIN(WizardAccuracyTest)
#include "wizard_accuracy_test.moc"
