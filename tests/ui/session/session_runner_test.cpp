// SPDX-License-Identifier: GPL-3.0-or-later
// The session runner without widgets: a virtual patient's session of trials
// is recorded, reconstructed offline and stored; the stored results are
// checked against the simulator's own ground truth (not against the runner's
// numbers), pause/resume loses nothing, abort is never stored as complete.

#include "core/session/session_io.h"
#include "core/simulation/scenario.h"
#include "db/database.h"
#include "db/repository.h"
#include "db/schema.h"
#include "ui/calibration/calibration_wizard_logic.h"
#include "ui/session/session_runner.h"
#include "ui/session/virtual_session.h"
#include "widget_test_support.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <optional>

using namespace armrehab;
using armrehab::ui::SessionPhase;

namespace {

constexpr double kDeg = M_PI / 180.0;

/// Waits (event loop running) until `done()`; QTRY-style bound in iterations
/// of the event loop with a generous cap, never a tight wall-clock limit.
template <typename F>
bool waitFor(F done, int maxMs = 240000) {
    return QTest::qWaitFor(done, maxMs);
}

struct Clinic {
    QTemporaryDir dir;
    std::optional<db::Database> database;
    std::optional<db::Repository> repo;
    qint64 patientId = 0;

    Clinic() {
        database.emplace(db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath("clinic.sqlite"))));
        db::Actor actor;
        actor.name = QStringLiteral("test-therapist");
        repo.emplace(*database, actor);
        db::Patient p;
        p.recordNumber = QStringLiteral("MRN-1");
        p.familyName = QStringLiteral("Muñoz");
        p.givenName = QStringLiteral("José");
        p.upperArmLengthM = 0.31;
        p.forearmLengthM = 0.26;
        patientId = repo->addPatient(p);
    }
};

ui::SessionPlan shortPlan(const Clinic& clinic, int movements) {
    ui::SessionPlan plan;
    plan.patientId = clinic.patientId;
    plan.upperArmLengthM = 0.31;
    plan.forearmLengthM = 0.26;
    plan.movementsPerTrial = movements;
    plan.speed = 100.0;  // counts bound the test (samples, steps), not the wall clock
    plan.sessionsDirectory = clinic.dir.filePath("sessions");
    plan.seed = 7;
    return plan;
}

/// What the therapist does in the wizard on the virtual patient: every step in
/// order, left as soon as it may be (the magnetometer after one whole turn of
/// the unit, the placement after the carry to the shoulder), then accepted.
/// `reuse`: the stored self-checks are used (gyroscope and magnetometer skipped).
bool completeWizard(ui::SessionRunner& runner, bool reuse = false) {
    using ui::calibration::WizardStep;
    if (!waitFor([&] { return runner.phase() == SessionPhase::Calibrating || runner.phase() == SessionPhase::Failed; }) ||
        runner.calibration() == nullptr) {
        qWarning("no calibration: %s %s", ui::phaseName(runner.phase()), qPrintable(runner.lastProblem()));
        return false;
    }
    auto* w = runner.calibration();
    if (reuse) w->useStoredSelfChecks(true);
    for (WizardStep step : {WizardStep::GyroBias, WizardStep::MagCalibration, WizardStep::Dock, WizardStep::Placement,
                            WizardStep::SegmentLengths, WizardStep::ReferencePose, WizardStep::Summary}) {
        w->setStep(step);
        const double t0 = runner.progress().sessionTimeS;
        const double dwell = step == WizardStep::MagCalibration && !reuse ? 20.0 : step == WizardStep::Placement ? 4.5 : 0.0;
        if (!waitFor([&] { return w->canAdvance() && runner.progress().sessionTimeS >= t0 + dwell; }, 60000)) {
            qWarning("step %s: %s", qPrintable(ui::calibration::stepTitle(step)), qPrintable(w->blockingReason()));
            return false;
        }
    }
    QString why;
    if (!runner.acceptCalibration(&why)) {
        qWarning("calibration refused: %s", qPrintable(why));
        return false;
    }
    return runner.phase() == SessionPhase::ReadyForTrial;
}

}  // namespace

class SessionRunnerTest : public QObject {
    Q_OBJECT

private slots:
    void virtualSessionJoinsTrialsOnOneClock() {
        core::sim::Scenario base;
        base.seed = 3;
        base.exercise.movements = 3;
        const ui::VirtualSession v =
            ui::simulateVirtualSession(base, {{{0, 1, 2}, 0.0, 0.0}, {{5, 6, 7}, 0.10, 0.0}}, 2.0);
        QCOMPARE(v.trials.size(), std::size_t(2));
        // One calibration, then trial 2 starts 2 s of rest after trial 1 ended.
        QCOMPARE(v.trials[1].interval.tStartS, v.trials[0].interval.tEndS + 2.0);
        for (std::size_t i = 1; i < v.session.robot.size(); ++i) QVERIFY(v.session.robot[i].t > v.session.robot[i - 1].t);
        for (std::size_t i = 1; i < v.session.shoulderMarg.size(); ++i)
            QVERIFY(v.session.shoulderMarg[i].t > v.session.shoulderMarg[i - 1].t);
        // The streams go on through the rest, as real units do between trials
        // (a gap would make the shoulder filter re-converge through trial 2's
        // first movement): no gap over 1.5 sample periods, and no jump of the
        // handle or of the shoulder's gravity reading at the seams.
        const auto maxGap = [](const auto& samples) {
            double g = 0.0;
            for (std::size_t i = 1; i < samples.size(); ++i) g = std::max(g, samples[i].t - samples[i - 1].t);
            return g;
        };
        QVERIFY2(maxGap(v.session.robot) < 1.5 / 100.0, qPrintable(QString::number(maxGap(v.session.robot))));
        QVERIFY2(maxGap(v.session.shoulderMarg) < 1.5 / 102.4, qPrintable(QString::number(maxGap(v.session.shoulderMarg))));
        QVERIFY2(maxGap(v.session.armAcc) < 1.5 / 102.4, qPrintable(QString::number(maxGap(v.session.armAcc))));
        double worstStepM = 0.0, worstAccStep = 0.0;
        for (std::size_t i = 1; i < v.session.robot.size(); ++i) {
            if (v.session.robot[i].t < v.trials[0].interval.tEndS || v.session.robot[i - 1].t > v.trials[1].interval.tStartS)
                continue;
            worstStepM = std::max(worstStepM, (v.session.robot[i].p_r_ee - v.session.robot[i - 1].p_r_ee).norm());
        }
        for (std::size_t i = 1; i < v.session.shoulderMarg.size(); ++i) {
            const auto& a = v.session.shoulderMarg[i - 1];
            const auto& b = v.session.shoulderMarg[i];
            if (b.t < v.trials[0].interval.tEndS || a.t > v.trials[1].interval.tStartS) continue;
            worstAccStep = std::max(worstAccStep, (b.accMPerS2 - a.accMPerS2).norm());
        }
        QVERIFY2(worstStepM < 0.001, qPrintable(QStringLiteral("handle jumps %1 m in the rest").arg(worstStepM)));
        QVERIFY2(worstAccStep < 0.5, qPrintable(QStringLiteral("shoulder acc jumps %1 m/s2 in the rest").arg(worstAccStep)));
        // Each trial went to the targets asked for, in that order.
        QCOMPARE(v.trials[1].movements.size(), std::size_t(3));
        QCOMPARE(v.trials[1].movements[0].target, 5);
        QCOMPARE(v.trials[1].movements[2].target, 7);
        QVERIFY(v.trials[1].movements[0].tStartS >= v.trials[1].interval.tStartS);
        // The handle really is at target 5 (angle 5·45° on the circle) when the truth says so.
        const auto& m = v.trials[1].movements[0];
        const auto at = std::find_if(v.session.robot.begin(), v.session.robot.end(),
                                     [&](const core::RobotSample& s) { return s.t >= m.tAtTargetS + 0.1; });
        QVERIFY(at != v.session.robot.end());
        const Eigen::Vector2d d = at->p_r_ee.head<2>() - base.exercise.center_r.head<2>();
        QVERIFY(std::abs(std::atan2(d.y(), d.x()) - (5.0 * 45.0 - 360.0) * kDeg) < 3.0 * kDeg);
        // Trial 2 compensates: its truth shoulder moves several cm, trial 1's does not.
        const auto shoulderTravel = [](const ui::VirtualTrial& t) {
            double lo = 1e9, hi = -1e9;
            for (const auto& s : t.truth) {
                lo = std::min(lo, s.T_r_s0.translation().y());
                hi = std::max(hi, s.T_r_s0.translation().y());
            }
            return hi - lo;
        };
        QVERIFY(shoulderTravel(v.trials[0]) < 0.01);
        QVERIFY(shoulderTravel(v.trials[1]) > 0.05);
    }

    void twoTrialsAreStoredWithResultsCloseToTheTruth() {
        Clinic clinic;
        ui::SessionRunner runner(&*clinic.repo);
        QSignalSpy stored(&runner, &ui::SessionRunner::trialStored);
        runner.start(shortPlan(clinic, 6));
        QVERIFY(completeWizard(runner));
        QCOMPARE(runner.phase(), SessionPhase::ReadyForTrial);
        QVERIFY(runner.calibratedByWizard());
        QVERIFY(runner.virtualSession() != nullptr);
        for (int trial = 1; trial <= 2; ++trial) {
            QCOMPARE(runner.currentTrial(), trial);
            runner.startTrial();
            QCOMPARE(runner.phase(), SessionPhase::TrialRunning);
            QVERIFY2(waitFor([&] { return runner.phase() == SessionPhase::TrialSummary ||
                                          runner.phase() == SessionPhase::Failed; }),
                     ui::phaseName(runner.phase()));
            QVERIFY2(runner.lastProblem().isEmpty(), qPrintable(runner.lastProblem()));
            runner.nextTrial();
        }
        QCOMPARE(runner.phase(), SessionPhase::Finished);
        QCOMPARE(stored.count(), 2);

        const std::vector<db::Trial> trials = clinic.repo->sessionTrials(runner.sessionId());
        QCOMPARE(trials.size(), std::size_t(2));
        for (std::size_t k = 0; k < 2; ++k) {
            QCOMPARE(trials[k].status, QStringLiteral("complete"));
            QCOMPARE(trials[k].trunkRestraint, k == 0);
            const db::TrialResults r = clinic.repo->trialResults(trials[k].id);
            QCOMPARE(r.movementsDetected, 6);
            const core::JointVector truth = ui::truthRangeOfMotion(runner.virtualSession()->trials[k]);
            QCOMPARE(r.rom.size(), std::size_t(5));
            for (const db::JointRange& j : r.rom) {
                const double err = std::abs(j.rangeRad - truth[static_cast<int>(j.joint)]);
                QVERIFY2(err < 2.0 * kDeg, qPrintable(QStringLiteral("trial %1 joint %2: ROM %3° vs truth %4°")
                                                          .arg(k + 1)
                                                          .arg(static_cast<int>(j.joint) + 1)
                                                          .arg(j.rangeRad / kDeg)
                                                          .arg(truth[static_cast<int>(j.joint)] / kDeg)));
            }
            // Every movement has its ROM for every joint and its shoulder
            // displacement (trial 2's first one too: nothing is left out as
            // re-convergence after the rest).
            QCOMPARE(r.movements.size(), std::size_t(6));
            for (const db::MovementResult& m : r.movements) {
                QVERIFY2(m.rom.size() == 5, qPrintable(QStringLiteral("trial %1 movement %2: %3 joint ranges")
                                                           .arg(k + 1).arg(m.index + 1).arg(m.rom.size())));
                QVERIFY2(m.maxShoulderDisplacementM.has_value(),
                         qPrintable(QStringLiteral("trial %1 movement %2: no displacement").arg(k + 1).arg(m.index + 1)));
            }
            // Trial 1 is restrained (no compensation), trial 2 compensates.
            if (k == 0) QVERIFY(r.compensationEvents.empty());
            else QVERIFY(!r.compensationEvents.empty());
        }
        // The recording is complete and readable by the contract's reader.
        const core::SessionData s = core::readSession(std::filesystem::path(runner.sessionFolder().toStdString()));
        QVERIFY(s.robot.size() > 1000);
    }

    void pauseLosesNothingAndAbortIsStoredAsAborted() {
        Clinic clinic;
        ui::SessionRunner runner(&*clinic.repo);
        runner.start(shortPlan(clinic, 6));
        runner.calibrateAutomatically();  // the runner walks the wizard itself (benchmarks, demos)
        QVERIFY2(waitFor([&] { return runner.phase() == SessionPhase::ReadyForTrial || runner.phase() == SessionPhase::Failed; }),
                 qPrintable(runner.lastProblem()));
        QVERIFY(runner.calibratedByWizard());
        runner.startTrial();
        const double trialStart = runner.trials()[0].interval.tStartS;
        QVERIFY(waitFor([&] { return runner.progress().sessionTimeS > trialStart + 5.0; }));
        runner.pause();
        QCOMPARE(runner.phase(), SessionPhase::TrialPaused);
        const double pausedAt = runner.progress().sessionTimeS;
        QTest::qWait(300);  // the replay stays paused: no session time passes
        QVERIFY(runner.progress().sessionTimeS <= pausedAt + 0.05 * runner.plan().speed);
        runner.resume();
        QVERIFY(waitFor([&] { return runner.progress().sessionTimeS > pausedAt + 3.0; }));
        runner.abort();
        QVERIFY(waitFor([&] { return runner.phase() == SessionPhase::Aborted; }));
        const std::vector<db::Trial> trials = clinic.repo->sessionTrials(runner.sessionId());
        QCOMPARE(trials.size(), std::size_t(1));
        QCOMPARE(trials[0].status, QStringLiteral("aborted"));
        // Every robot sample of the trial up to the abort is in the recording, in
        // order, none lost in the pause: the simulator's samples moved onto the
        // session clock by the runner's offset.
        const core::SessionData s = core::readSession(std::filesystem::path(runner.sessionFolder().toStdString()));
        const ui::VirtualSession* v = runner.virtualSession();
        QVERIFY(v != nullptr);
        const double off = runner.virtualClockOffsetS();
        const double end = runner.trials()[0].interval.tEndS;
        std::vector<double> expected, recorded;
        // (Half a sample period off the ends: the CSV rounds the times.)
        const double from = trialStart + 0.055, to = end - 0.055;  // between two 100 Hz samples
        for (const auto& r : v->session.robot)
            if (r.t + off >= from && r.t + off <= to) expected.push_back(r.t + off);
        for (const auto& r : s.robot)
            if (r.t >= from && r.t <= to) recorded.push_back(r.t);
        QVERIFY(expected.size() > 500);
        QVERIFY2(recorded.size() == expected.size(),
                 qPrintable(QStringLiteral("recorded %1 robot samples in the trial, the simulator has %2 (first %3 vs %4)")
                                .arg(recorded.size()).arg(expected.size()).arg(recorded.empty() ? 0.0 : recorded.front(), 0, 'f', 4)
                                .arg(expected.front(), 0, 'f', 4)));
        for (std::size_t i = 0; i < expected.size(); ++i) QVERIFY(std::abs(recorded[i] - expected[i]) < 1e-5);
    }

    void theWizardsOutcomeIsTheSessionsMetaAndItsSelfChecksAreOfferedNextTime() {
        Clinic clinic;
        ui::SessionRunner runner(&*clinic.repo);
        runner.start(shortPlan(clinic, 2));
        QVERIFY(completeWizard(runner));
        QVERIFY(runner.calibration() == nullptr);
        const std::filesystem::path folder(runner.sessionFolder().toStdString());
        runner.abort();
        QCOMPARE(runner.phase(), SessionPhase::Aborted);
        const core::SessionData s = core::readSession(folder);
        const core::SessionMeta& m = s.meta;
        // The simulator's sensor errors (truth), recovered by the wizard, are in meta.json.
        const ui::VirtualSensorErrors truth = ui::virtualSensorErrors();
        QVERIFY(m.margCalibration && m.margCalibration->magHardIronUT && m.margCalibration->magSoftIron &&
                m.margCalibration->gyroBiasRadPerS);
        const double hErr = (*m.margCalibration->magHardIronUT - truth.magHardIronUT).norm();
        const double aErr = (*m.margCalibration->magSoftIron - truth.magSoftIronDistortion.inverse()).cwiseAbs().maxCoeff();
        const double gErr = (*m.margCalibration->gyroBiasRadPerS - truth.gyroBiasRadPerS).norm();
        qInfo("meta.json marg_calibration vs the simulator: hard iron %.3f uT, soft iron %.4f, gyro bias %.2e rad/s", hErr, aErr, gErr);
        // Tolerances of the wizard's own test (derived there from the sensor noise).
        QVERIFY2(hErr < 1.0, qPrintable(QStringLiteral("hard iron error %1 µT").arg(hErr)));
        QVERIFY2(aErr < 0.02, qPrintable(QStringLiteral("soft iron error %1").arg(aErr)));
        QVERIFY2(gErr < 0.005, qPrintable(QStringLiteral("gyro bias error %1 rad/s").arg(gErr)));
        // The intervals are on the recording's clock, in the wizard's order, inside the streams.
        QVERIFY(m.magRotation.has_value());
        QVERIFY(m.magRotation->tEndS <= m.margDock.tStartS);
        QVERIFY(m.margDock.durationS() >= 4.0 && m.referencePose.durationS() >= 3.0);
        QVERIFY(m.margDock.tEndS <= m.referencePose.tStartS);
        QVERIFY(m.margDock.tStartS >= s.shoulderMarg.front().t && m.referencePose.tEndS <= s.shoulderMarg.back().t);
        // On the dock the recorded unit rests: the rate is the bias alone (within noise).
        for (const auto& x : s.shoulderMarg)
            if (x.t >= m.margDock.tStartS && x.t <= m.margDock.tEndS)
                QVERIFY2((x.gyrRadPerS - truth.gyroBiasRadPerS).norm() < 0.05, "the dock interval holds motion");
        QCOMPARE(m.upperArmLengthM, 0.31);
        // The self-checks are stored with the (virtual) shoulder unit, and offered next time.
        ui::SessionRunner next(&*clinic.repo);
        next.start(shortPlan(clinic, 2));
        QVERIFY(waitFor([&] { return next.phase() == SessionPhase::Calibrating || next.phase() == SessionPhase::Failed; }));
        QVERIFY2(next.calibration() && next.calibration()->storedSelfChecksDate().has_value(), "no stored self-check offered");
        QVERIFY(completeWizard(next, true));
        const std::filesystem::path folder2(next.sessionFolder().toStdString());
        next.abort();
        const core::SessionMeta m2 = core::readSession(folder2).meta;
        QVERIFY(!m2.magRotation.has_value());  // no turning this time
        QVERIFY(m2.margCalibration && m2.margCalibration->magHardIronUT);
        QVERIFY(m2.margCalibration->magHardIronUT->isApprox(*m.margCalibration->magHardIronUT, 1e-9));
        QVERIFY(m2.margDock.tStartS != m.margDock.tStartS || m2.referencePose.tStartS != m.referencePose.tStartS ||
                folder2 != folder);  // dock and reference pose were taken again
    }

    void aGyroscopeInDegreesPerSecondIsShownAsADeviceProblem() {
        // A recording whose shoulder gyroscope streams in °/s (a unit set up
        // wrongly): the live checks must say so, naming the sensor and the unit.
        Clinic clinic;
        core::sim::Scenario base;
        base.exercise.movements = 3;
        const ui::VirtualSession v = ui::simulateVirtualSession(base, {ui::VirtualTrialSpec{}}, 3.0);
        core::SessionData wrong = v.session;
        for (auto& m : wrong.shoulderMarg) m.gyrRadPerS *= 180.0 / M_PI;
        const QString folder = clinic.dir.filePath(QStringLiteral("deg-per-s"));
        core::writeSession(std::filesystem::path(folder.toStdString()), wrong);
        ui::SessionRunner runner(&*clinic.repo);
        QSignalSpy problems(&runner, &ui::SessionRunner::problem);
        ui::SessionPlan plan = shortPlan(clinic, 3);
        plan.source = ui::SessionSourceKind::Replay;
        plan.replayFolder = folder;
        runner.start(plan);
        auto said = [&] {
            for (const auto& args : problems)
                if (args.at(0).toString().contains(QStringLiteral("degrees per second"))) return true;
            return false;
        };
        QVERIFY(waitFor(said, 120000));
        for (const auto& args : problems) {
            const QString text = args.at(0).toString();
            // Only the gyroscope is wrong: no false alarm on the other streams.
            QVERIFY2(!text.contains(QStringLiteral("streams in g")) && !text.contains(QStringLiteral("gauss")), qPrintable(text));
            if (text.contains(QStringLiteral("degrees per second")))
                QVERIFY2(text.startsWith(QStringLiteral("Shoulder sensor")), qPrintable(text));
        }
        runner.abort();
    }

    void aPlanWithoutPatientFailsWithAReason() {
        Clinic clinic;
        ui::SessionRunner runner(&*clinic.repo);
        ui::SessionPlan plan = shortPlan(clinic, 3);
        plan.patientId = 0;
        runner.start(plan);
        QCOMPARE(runner.phase(), SessionPhase::Failed);
        QVERIFY(runner.lastProblem().contains(QStringLiteral("patient")));
    }
};

ARMREHAB_WIDGET_QTEST_MAIN(SessionRunnerTest)
#include "session_runner_test.moc"
