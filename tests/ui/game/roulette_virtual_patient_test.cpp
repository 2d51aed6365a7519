// SPDX-License-Identifier: GPL-3.0-or-later
// The game on the virtual patient: the simulation is generated for the order
// the game chose, its noisy robot stream is fed to the game, and the events
// must fall inside the simulator's own movement timing (its truth); the
// events then segment the truth track into the simulator's 24 movements with
// each movement's range of motion.
#include "ui/game/roulette_game.h"

#include "core/analysis/event_segmentation.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include "widget_test_support.h"

#include <QTest>

#include <cmath>

using namespace armrehab;
using K = core::SessionEventKind;

class RouletteVirtualPatientTest : public QObject {
    Q_OBJECT

private slots:
    void gameDetectsEveryMovementOfTheVirtualPatient_data() {
        QTest::addColumn<QString>("scenarioFile");
        QTest::addColumn<quint64>("gameSeed");
        QTest::newRow("still trunk") << QStringLiteral("still_trunk.json") << quint64(3);
        QTest::newRow("strong compensation") << QStringLiteral("strong_compensation.json") << quint64(11);
        QTest::newRow("left arm") << QStringLiteral("left_arm.json") << quint64(5);
    }
    void gameDetectsEveryMovementOfTheVirtualPatient() {
        QFETCH(QString, scenarioFile);
        QFETCH(quint64, gameSeed);
        core::sim::Scenario scenario =
            core::sim::readScenarioFile(std::filesystem::path(ARMREHAB_SCENARIO_DIR) / scenarioFile.toStdString());
        scenario.exercise.movements = 24;
        core::ExerciseInfo ex;
        ex.center_r = scenario.exercise.center_r;
        ex.radiusM = scenario.exercise.radiusM;
        ex.targets = scenario.exercise.targets;
        ex.movements = scenario.exercise.movements;
        // events.csv's target 0 is at angle 0 of the circle (the contract); the
        // game places its boxes so, and the patient reaches for those boxes.
        scenario.exercise.firstTargetRad = 0.0;
        ui::RouletteGameParams params;
        params.orderMode = ui::TargetOrderMode::Random;
        params.seed = gameSeed;
        ui::RouletteGame game(ex, params);
        scenario.exercise.targetOrder = game.targetOrder();  // the virtual patient follows the game
        const core::sim::SimulationOutput sim = core::sim::simulate(scenario);
        QVERIFY(sim.session.meta.exercise.has_value());
        const double startS = sim.session.meta.exercise->startS;
        QCOMPARE(sim.movements.size(), std::size_t(24));

        bool started = false;
        for (const core::RobotSample& s : sim.session.robot) {
            if (!started && s.t >= startS) {
                game.start(s.t);
                started = true;
            }
            game.update(s.t, s.p_r_ee);
        }
        QCOMPARE(game.phase(), ui::GamePhase::Complete);
        QCOMPARE(game.completedMovements(), 24);
        for (std::size_t i = 0; i < 24; ++i) {
            const core::sim::MovementTruth& truth = sim.movements[i];
            const ui::GameMovement& m = game.movements()[i];
            QCOMPARE(m.target, truth.target);
            const QString where = QStringLiteral("movement %1").arg(i + 1);
            // Lit before the hand left the centre; reached while arriving; picked
            // while the hand held the box; delivered on the way back or in the centre hold.
            QVERIFY2(m.shownS <= truth.tStartS + 0.05, qPrintable(where));
            QVERIFY2(m.reachedS > truth.tStartS && m.reachedS <= truth.tAtTargetS + 0.05, qPrintable(where));
            QVERIFY2(m.pickedS >= m.reachedS + 0.3 - 1e-6 && m.pickedS <= truth.tLeaveTargetS + 0.3, qPrintable(where));
            QVERIFY2(m.deliveredS > truth.tLeaveTargetS && m.deliveredS <= truth.tAtCenterS + 0.05, qPrintable(where));
        }

        // The events segment the truth track into the same movements.
        std::vector<core::ArmTrackPoint> track;
        for (const auto& tr : sim.truth) {
            core::ArmTrackPoint p;
            p.tS = tr.t;
            p.qRad = tr.qRad;
            p.p_s_r = tr.T_r_s0.translation();
            p.p_hand_r = tr.T_r_ee.translation();
            track.push_back(p);
        }
        core::RouletteLayout layout;
        layout.center_r = ex.center_r.head<2>();
        layout.radiusM = ex.radiusM;
        layout.startS = startS;
        const auto movements = core::segmentMovementsFromEvents(track, game.events(), layout);
        QCOMPARE(movements.size(), std::size_t(24));
        for (std::size_t i = 0; i < 24; ++i) {
            const double angle = 2.0 * M_PI * sim.movements[i].target / ex.targets;
            QVERIFY2(std::abs(std::remainder(movements[i].directionRad - angle, 2.0 * M_PI)) < 0.1,
                     qPrintable(QStringLiteral("movement %1 direction").arg(i + 1)));
            QVERIFY(std::abs(movements[i].peakDistanceM - ex.radiusM) < 0.01);
            // The movement's range of q2 over its span is the truth's over the
            // simulator's own movement interval (the holds at the centre are still).
            double lo = 1e9, hi = -1e9, tlo = 1e9, thi = -1e9;
            for (std::size_t j = movements[i].firstIndex; j <= movements[i].lastIndex; ++j) {
                lo = std::min(lo, track[j].qRad[1]);
                hi = std::max(hi, track[j].qRad[1]);
            }
            for (const auto& tr : sim.truth) {
                if (tr.t >= sim.movements[i].tStartS && tr.t <= sim.movements[i].tAtCenterS) {
                    tlo = std::min(tlo, tr.qRad[1]);
                    thi = std::max(thi, tr.qRad[1]);
                }
            }
            QVERIFY2(std::abs((hi - lo) - (thi - tlo)) < 0.02,
                     qPrintable(QStringLiteral("movement %1: q2 range %2 vs truth %3").arg(i + 1).arg(hi - lo).arg(thi - tlo)));
        }
    }
};

ARMREHAB_WIDGET_QTEST_MAIN(RouletteVirtualPatientTest)
#include "roulette_virtual_patient_test.moc"
