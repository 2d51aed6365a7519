// SPDX-License-Identifier: GPL-3.0-or-later
// The roulette's logic on its own: target sequence, reach/pick/deliver
// detection on synthetic cursor paths (whose zone entries the test computes
// from the geometry), pause mid-movement, events on the session clock, and a
// whole trial of 24 movements played by a simple closed-loop patient.
#include "ui/game/roulette_game.h"

#include "core/analysis/event_segmentation.h"
#include "core/session/session_events.h"

#include "widget_test_support.h"

#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <functional>
#include <numbers>
#include <set>

using namespace armrehab;
using armrehab::core::SessionEvent;
using K = armrehab::core::SessionEventKind;

namespace {

constexpr double kDt = 0.01;  // 100 Hz robot stream

core::ExerciseInfo paperExercise() {
    core::ExerciseInfo e;
    e.center_r = Eigen::Vector3d(0.0, 0.45, 0.10);
    e.radiusM = 0.18;
    e.targets = 8;
    e.movements = 24;
    e.startS = 17.0;
    return e;
}

/// Piecewise-linear cursor path through key points (time, position).
struct Key {
    double tS;
    Eigen::Vector3d p;
};
Eigen::Vector3d pathAt(const std::vector<Key>& keys, double t) {
    if (t <= keys.front().tS) return keys.front().p;
    for (std::size_t i = 1; i < keys.size(); ++i) {
        if (t <= keys[i].tS) {
            const double f = (t - keys[i - 1].tS) / (keys[i].tS - keys[i - 1].tS);
            return keys[i - 1].p + f * (keys[i].p - keys[i - 1].p);
        }
    }
    return keys.back().p;
}

/// Samples at t0, t0 + dt, … (integer steps, so times are exact multiples).
std::vector<double> sampleTimes(double t0, double t1) {
    std::vector<double> ts;
    for (long i = 0;; ++i) {
        const double t = t0 + static_cast<double>(i) * kDt;
        if (t > t1 + 1e-9) break;
        ts.push_back(t);
    }
    return ts;
}

/// Feeds the path; returns every event emitted and, per event, the time of
/// the sample whose update() emitted it.
struct Played {
    std::vector<SessionEvent> events;
    std::vector<double> causeS;
};
Played play(ui::RouletteGame& game, const std::vector<Key>& keys, double t0, double t1) {
    Played out;
    for (double t : sampleTimes(t0, t1)) {
        for (const SessionEvent& e : game.update(t, pathAt(keys, t))) {
            out.events.push_back(e);
            out.causeS.push_back(t);
        }
    }
    return out;
}

/// First sample time in [t0, t1] where pred(position) holds, NaN if none.
double firstSampleWhere(const std::vector<Key>& keys, double t0, double t1,
                        const std::function<bool(const Eigen::Vector3d&)>& pred) {
    for (double t : sampleTimes(t0, t1)) {
        if (pred(pathAt(keys, t))) return t;
    }
    return std::nan("");
}

double horizontal(const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return (a - b).head<2>().norm(); }

const SessionEvent* findEvent(const std::vector<SessionEvent>& ev, K kind, int nth = 0) {
    for (const SessionEvent& e : ev) {
        if (e.kind == kind && nth-- == 0) return &e;
    }
    return nullptr;
}

int countEvents(const std::vector<SessionEvent>& ev, K kind) {
    int n = 0;
    for (const SessionEvent& e : ev) n += e.kind == kind ? 1 : 0;
    return n;
}

}  // namespace

class RouletteGameTest : public QObject {
    Q_OBJECT

private slots:
    void targetOrderInTurnGoesRoundTheCircle() {
        const std::vector<int> order = ui::RouletteGame::makeTargetOrder(8, 24, ui::TargetOrderMode::InTurn, 1);
        QCOMPARE(order.size(), std::size_t(24));
        for (int m = 0; m < 24; ++m) QCOMPARE(order[static_cast<std::size_t>(m)], m % 8);
        const ui::RouletteGame game(paperExercise());
        QVERIFY(game.targetOrder() == order);
    }

    void targetOrderRandomIsBalancedSeededAndNeverRepeats() {
        const auto a = ui::RouletteGame::makeTargetOrder(8, 24, ui::TargetOrderMode::Random, 7);
        const auto b = ui::RouletteGame::makeTargetOrder(8, 24, ui::TargetOrderMode::Random, 7);
        const auto c = ui::RouletteGame::makeTargetOrder(8, 24, ui::TargetOrderMode::Random, 8);
        QVERIFY(a == b);
        QVERIFY(a != c);
        for (const auto& order : {a, c}) {
            std::vector<int> count(8, 0);
            for (std::size_t i = 0; i < order.size(); ++i) {
                QVERIFY(order[i] >= 0 && order[i] < 8);
                ++count[static_cast<std::size_t>(order[i])];
                if (i > 0) QVERIFY2(order[i] != order[i - 1], "the same box twice in a row");
            }
            for (int n : count) QCOMPARE(n, 3);
        }
        QVERIFY(a != ui::RouletteGame::makeTargetOrder(8, 24, ui::TargetOrderMode::InTurn, 7));
        ui::RouletteGameParams p;
        p.orderMode = ui::TargetOrderMode::Random;
        p.seed = 7;
        QVERIFY(ui::RouletteGame(paperExercise(), p).targetOrder() == a);
        // An explicit order is used as given.
        p.explicitOrder = std::vector<int>(24, 0);
        for (int i = 0; i < 24; ++i) p.explicitOrder[static_cast<std::size_t>(i)] = (5 * i) % 8;
        QVERIFY(ui::RouletteGame(paperExercise(), p).targetOrder() == p.explicitOrder);
    }

    void geometryAndThresholdsFollowTheExercise() {
        const ui::RouletteGame game(paperExercise());
        // Target k at angle 2πk/8, counter-clockwise from +x of r.
        QVERIFY((game.targetPosition_r(0) - Eigen::Vector3d(0.18, 0.45, 0.10)).norm() < 1e-12);
        QVERIFY((game.targetPosition_r(2) - Eigen::Vector3d(0.0, 0.63, 0.10)).norm() < 1e-12);
        QVERIFY((game.targetPosition_r(5) - Eigen::Vector3d(-0.18 / std::sqrt(2.0), 0.45 - 0.18 / std::sqrt(2.0), 0.10))
                    .norm() < 1e-12);
        QCOMPARE(game.centreZoneRadiusM(), 0.25 * 0.18);
        QCOMPARE(game.targetZoneRadiusM(), 0.25 * 0.18);
        // Many targets: zones capped by the spacing so they never overlap.
        core::ExerciseInfo dense = paperExercise();
        dense.targets = 16;
        const ui::RouletteGame g16(dense);
        const double spacing = (g16.targetPosition_r(1) - g16.targetPosition_r(0)).norm();
        QVERIFY(std::abs(g16.targetZoneRadiusM() - 0.4 * spacing) < 1e-12);
        QVERIFY(2.0 * g16.targetZoneRadiusM() * 1.2 < spacing);
    }

    void invalidExerciseIsRefusedWithTheReason() {
        core::ExerciseInfo e = paperExercise();
        e.radiusM = 0.0;
        try {
            ui::RouletteGame g(e);
            QFAIL("expected std::invalid_argument");
        } catch (const std::invalid_argument& ex) {
            QVERIFY2(std::string(ex.what()).find("expected exercise radius_m > 0, got 0") != std::string::npos, ex.what());
        }
        e = paperExercise();
        e.targets = 1;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, ui::RouletteGame{e});
        ui::RouletteGameParams p;
        p.explicitOrder = {0, 1, 8};
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, (ui::RouletteGame{paperExercise(), p}));
    }

    void oneCleanMovementEmitsItsEventsAtTheCausingSamples() {
        ui::RouletteGame game(paperExercise());
        const Eigen::Vector3d c = game.exercise().center_r;
        const Eigen::Vector3d target = game.targetPosition_r(0);
        // Hand at the centre, out to target 0 in 1 s, 0.6 s there, back in 1 s.
        const std::vector<Key> keys{{17.0, c}, {18.0, c}, {19.0, target}, {19.6, target}, {20.6, c}, {22.0, c}};
        QVERIFY(game.update(16.99, c).empty());
        QCOMPARE(game.phase(), ui::GamePhase::NotStarted);
        const auto started = game.start(17.0);
        // The wrench is already at the centre: trial_start, then box 0 lights.
        QCOMPARE(started.size(), std::size_t(2));
        QCOMPARE(started[0], (SessionEvent{17.0, K::TrialStart, -1, 1}));
        QCOMPARE(started[1], (SessionEvent{17.0, K::TargetShown, 0, 1}));
        QCOMPARE(game.litTarget(), 0);
        const double zone = game.targetZoneRadiusM();
        const double tReach = firstSampleWhere(keys, 17.0, 22.0, [&](const auto& x) { return horizontal(x, target) < zone; });
        const double tBack = firstSampleWhere(keys, tReach + 0.3, 22.0,
                                              [&](const auto& x) { return horizontal(x, c) < game.centreZoneRadiusM(); });
        QVERIFY(std::isfinite(tReach) && std::isfinite(tBack));
        const Played p = play(game, keys, 17.0, tBack);
        QCOMPARE(p.events.size(), std::size_t(3));
        QCOMPARE(p.events[0], (SessionEvent{tReach, K::TargetReached, 0, 1}));
        // Dwell: the first sample 0.3 s or more after the entry (still inside).
        const double tPick = sampleTimes(tReach, 22.0)[30];
        QVERIFY(std::abs(tPick - tReach - 0.3) < 1e-9);
        QCOMPARE(p.events[1], (SessionEvent{tPick, K::TargetPicked, 0, 1}));
        QCOMPARE(p.events[2], (SessionEvent{tBack, K::TargetDelivered, 0, 1}));
        for (std::size_t i = 0; i < p.events.size(); ++i) QCOMPARE(p.events[i].tS, p.causeS[i]);
        QCOMPARE(game.completedMovements(), 1);
        QCOMPARE(game.phase(), ui::GamePhase::Resting);
        QCOMPARE(game.litTarget(), -1);
        QCOMPARE(game.movements().size(), std::size_t(1));
        const double duration = tBack - 17.0;
        QCOMPARE(game.movements()[0].durationS(), duration);
        const int bonus = static_cast<int>(std::lround(10.0 * std::clamp((8.0 - duration) / 5.0, 0.0, 1.0)));
        QCOMPARE(game.score(), 10 + bonus);
        QCOMPARE(game.feedback(), bonus >= 8 ? ui::GameFeedback::Quick : ui::GameFeedback::WellDone);

        // After the rest (0.5 s at the centre) box 1 lights at the first sample ≥ 0.5 s later.
        const Played later = play(game, keys, tBack + kDt, 22.0);
        QCOMPARE(later.events.size(), std::size_t(1));
        const double tNext = firstSampleWhere(keys, tBack + kDt, 22.0, [&](const auto&) { return true; });
        const double tExpected = sampleTimes(tNext, 22.0)[static_cast<std::size_t>(std::ceil((tBack + 0.5 - tNext) / kDt - 1e-6))];
        QCOMPARE(later.events[0], (SessionEvent{tExpected, K::TargetShown, 1, 1}));
        QCOMPARE(game.litTarget(), 1);
    }

    void nextBoxLightsAfterTheRestOnlyWithTheWrenchAtTheCentre() {
        ui::RouletteGame game(paperExercise());
        const Eigen::Vector3d c = game.exercise().center_r;
        const Eigen::Vector3d t0 = game.targetPosition_r(0);
        game.update(10.0, c);
        game.start(10.0);
        // Movement 0, then the hand leaves the centre at once (towards target 4) before the rest ends.
        const Eigen::Vector3d away = c + (game.targetPosition_r(4) - c) * 0.6;
        const std::vector<Key> keys{{10.0, c}, {11.0, t0}, {11.5, t0}, {12.5, c}, {12.6, away}, {14.0, away}, {15.0, c}, {16.0, c}};
        const Played p = play(game, keys, 10.01, 16.0);
        const SessionEvent* delivered = findEvent(p.events, K::TargetDelivered);
        const SessionEvent* shown = findEvent(p.events, K::TargetShown);
        QVERIFY(delivered && shown);
        // Not shown while away: only once back in the centre zone.
        const double tBack = firstSampleWhere(keys, 14.0, 16.0,
                                              [&](const auto& x) { return horizontal(x, c) < game.centreZoneRadiusM(); });
        QCOMPARE(shown->tS, tBack);
        QCOMPARE(shown->target, 1);
        QVERIFY(shown->tS - delivered->tS > 0.5);
    }

    void overshootReachesOnceAndPicksAfterAHoldOnTheWayBack() {
        const ui::RouletteGame layout(paperExercise());
        const Eigen::Vector3d c = layout.exercise().center_r;
        const Eigen::Vector3d target = layout.targetPosition_r(3);
        const Eigen::Vector3d beyond = c + 1.6 * (target - c);  // 11 cm past the box
        // Straight through the box and beyond in 0.8 s, back onto it, hold 1 s, home.
        const std::vector<Key> keys{{5.0, c}, {5.8, beyond}, {6.4, target}, {7.4, target}, {8.4, c}, {9.0, c}};
        ui::RouletteGame g(paperExercise(), [] {
            ui::RouletteGameParams pp;
            pp.explicitOrder = std::vector<int>(24, 3);
            return pp;
        }());
        g.update(5.0, c);
        g.start(5.0);
        const Played p = play(g, keys, 5.01, 9.0);
        const double zone = g.targetZoneRadiusM();
        const double tFirstIn = firstSampleWhere(keys, 5.0, 9.0, [&](const auto& x) { return horizontal(x, target) < zone; });
        const double tOut = firstSampleWhere(keys, tFirstIn, 9.0, [&](const auto& x) { return horizontal(x, target) > 1.2 * zone; });
        const double tReIn = firstSampleWhere(keys, tOut, 9.0, [&](const auto& x) { return horizontal(x, target) < zone; });
        QVERIFY(tOut - tFirstIn < 0.3);  // the pass-through is shorter than the dwell
        QCOMPARE(countEvents(p.events, K::TargetReached), 1);
        QCOMPARE(findEvent(p.events, K::TargetReached)->tS, tFirstIn);
        const SessionEvent* picked = findEvent(p.events, K::TargetPicked);
        QVERIFY(picked);
        QVERIFY2(std::abs(picked->tS - (tReIn + 0.3)) < 0.5 * kDt, "picked 0.3 s after re-entering, not on the pass");
        QCOMPARE(countEvents(p.events, K::TargetDelivered), 1);
    }

    void leavingBeforeTheDwellPicksNothingAndBorderJitterKeepsTheDwell() {
        ui::RouletteGameParams pp;
        pp.explicitOrder = std::vector<int>(24, 2);
        ui::RouletteGame g(paperExercise(), pp);
        const Eigen::Vector3d c = g.exercise().center_r;
        const Eigen::Vector3d target = g.targetPosition_r(2);
        const Eigen::Vector3d halfway = c + 0.5 * (target - c);
        g.update(0.0, c);
        g.start(0.0);
        // In the box for less than the dwell, back to halfway, again in the box but hovering on its border
        // (between the entry radius and 1.2×) for 0.5 s: that must still pick.
        const double zone = g.targetZoneRadiusM();
        const Eigen::Vector3d dir = (target - c).normalized();
        const Eigen::Vector3d borderIn = target - 0.9 * zone * dir;
        const Eigen::Vector3d borderOut = target - 1.1 * zone * dir;
        const std::vector<Key> keys{{0.0, c},        {0.4, target},   {0.45, target},   {0.65, halfway},
                                    {2.4, borderIn}, {2.5, borderOut}, {2.6, borderIn}, {2.7, borderOut},
                                    {2.8, borderIn}, {2.9, borderOut}, {3.0, borderIn}, {4.0, c}};
        const double tIn = firstSampleWhere(keys, 0.0, 2.0, [&](const auto& x) { return horizontal(x, target) < zone; });
        const double tOut = firstSampleWhere(keys, tIn, 2.0, [&](const auto& x) { return horizontal(x, target) > 1.2 * zone; });
        QVERIFY(tOut - tIn < 0.3);
        const Played first = play(g, keys, 0.01, 2.0);
        QCOMPARE(countEvents(first.events, K::TargetReached), 1);
        QCOMPARE(countEvents(first.events, K::TargetPicked), 0);
        QCOMPARE(g.phase(), ui::GamePhase::Reaching);
        QCOMPARE(g.dwellFraction(), 0.0);
        std::vector<SessionEvent> rest;
        for (double t : sampleTimes(2.01, 4.0)) {
            for (const auto& e : g.update(t, pathAt(keys, t))) rest.push_back(e);
        }
        const double tEnter = firstSampleWhere(keys, 2.01, 4.0, [&](const auto& x) { return horizontal(x, target) < zone; });
        const SessionEvent* picked = findEvent(rest, K::TargetPicked);
        QVERIFY(picked);
        QVERIFY(std::abs(picked->tS - (tEnter + 0.3)) < 0.5 * kDt);
        QCOMPARE(countEvents(rest, K::TargetReached), 0);  // reached is once per movement
    }

    void pauseMidMovementFreezesDetectionAndIsExcludedFromTiming() {
        ui::RouletteGame g(paperExercise());
        const Eigen::Vector3d c = g.exercise().center_r;
        const Eigen::Vector3d target = g.targetPosition_r(0);
        const std::vector<Key> keys{{0.0, c}, {1.0, target}, {1.6, target}, {2.0, target}, {3.0, c}, {10.0, c}};
        g.update(0.0, c);
        g.start(0.0);
        play(g, keys, 0.01, 1.8);
        QVERIFY(g.carrying());
        // Pause while carrying; the hand comes to the centre while paused.
        const auto paused = g.pause(1.8);
        QCOMPARE(paused.size(), std::size_t(1));
        QCOMPARE(paused[0], (SessionEvent{1.8, K::TrialPause, -1, 1}));
        QCOMPARE(g.feedback(), ui::GameFeedback::Paused);
        QVERIFY(g.carrying());
        QCOMPARE(g.litTarget(), 0);
        const Played during = play(g, keys, 1.81, 5.0);
        QVERIFY(during.events.empty());
        QVERIFY(g.pause(5.0).empty());  // already paused
        const auto resumed = g.resume(5.0);
        QCOMPARE(resumed.size(), std::size_t(1));
        QCOMPARE(resumed[0], (SessionEvent{5.0, K::TrialResume, -1, 1}));
        const auto ev = g.update(5.01, c);
        QCOMPARE(ev.size(), std::size_t(1));
        QCOMPARE(ev[0], (SessionEvent{5.01, K::TargetDelivered, 0, 1}));
        QCOMPARE(g.movements()[0].pausedS, 5.0 - 1.8);
        QVERIFY(std::abs(g.movements()[0].durationS() - (5.01 - 3.2)) < 1e-9);
    }

    void pauseWhileHoldingRestartsTheDwell() {
        ui::RouletteGame g(paperExercise());
        const Eigen::Vector3d c = g.exercise().center_r;
        const Eigen::Vector3d target = g.targetPosition_r(0);
        g.update(0.0, c);
        g.start(0.0);
        QCOMPARE(g.update(0.5, target).size(), std::size_t(1));  // reached
        g.update(0.7, target);                                     // 0.2 s of dwell
        QCOMPARE(g.phase(), ui::GamePhase::Holding);
        g.pause(0.7);
        QVERIFY(g.update(3.0, target).empty());
        g.resume(3.0);
        QVERIFY(g.update(3.05, target).empty());  // dwell restarts here...
        QVERIFY(g.update(3.30, target).empty());  // ...0.25 s is not enough
        const auto ev = g.update(3.35, target);   // 0.30 s after the restart
        QCOMPARE(ev.size(), std::size_t(1));
        QCOMPARE(ev[0], (SessionEvent{3.35, K::TargetPicked, 0, 1}));
    }

    void eventsAreOnTheSessionClockAndNonDecreasing() {
        ui::RouletteGame g(paperExercise());
        const Eigen::Vector3d c = g.exercise().center_r;
        g.update(100.0, c);
        g.start(100.0);
        QVERIFY(g.update(99.0, g.targetPosition_r(0)).empty());  // older sample: ignored
        QVERIFY(g.update(std::nan(""), g.targetPosition_r(0)).empty());
        QCOMPARE(g.cursor_r(), c);
        g.update(100.5, g.targetPosition_r(0));
        // A pause stamped before the last event is raised to it (events.csv stays valid).
        const auto p = g.pause(99.5);
        QCOMPARE(p[0].tS, 100.5);
        g.resume(101.0);
        const auto a = g.abort(101.2);
        QCOMPARE(a.size(), std::size_t(1));
        QCOMPARE(a[0], (SessionEvent{101.2, K::TrialAbort, -1, 1}));
        QVERIFY(g.over());
        QCOMPARE(g.feedback(), ui::GameFeedback::Aborted);
        QVERIFY(g.abort(102.0).empty());
        QVERIFY(g.update(102.0, c).empty());
        QVERIFY(g.start(103.0).empty());
        const auto& all = g.events();
        for (std::size_t i = 1; i < all.size(); ++i) QVERIFY(all[i].tS >= all[i - 1].tS);
        QCOMPARE(all.front().kind, K::TrialStart);
        QCOMPARE(all.back().kind, K::TrialAbort);
    }

    void twentyFourMovementsCompleteATrial() {
        // A closed-loop patient: goes to the lit box at 0.3 m/s, waits there
        // until the box is on the wrench, returns to the centre; trial 2, random order.
        ui::RouletteGameParams pp;
        pp.orderMode = ui::TargetOrderMode::Random;
        pp.seed = 42;
        pp.trial = 2;
        ui::RouletteGame g(paperExercise(), pp);
        const Eigen::Vector3d c = g.exercise().center_r;
        Eigen::Vector3d hand = c + Eigen::Vector3d(0.10, -0.05, 0.0);  // starts off-centre
        double t = 200.0;
        g.update(t, hand);
        std::vector<SessionEvent> all = g.start(t);
        QCOMPARE(g.feedback(), ui::GameFeedback::GoToCentre);
        std::vector<int> shownOrder;
        bool sawHalfway = false, sawLast = false;
        for (int step = 0; step < 40000 && !g.over(); ++step) {
            t += kDt;
            const Eigen::Vector3d goal = (g.litTarget() >= 0 && !g.carrying()) ? g.targetPosition_r(g.litTarget()) : c;
            const Eigen::Vector3d d = goal - hand;
            const double stepM = 0.3 * kDt;
            hand = d.norm() <= stepM ? goal : Eigen::Vector3d(hand + stepM * d.normalized());
            for (const auto& e : g.update(t, hand)) {
                all.push_back(e);
                QCOMPARE(e.tS, t);
                QCOMPARE(e.trial, 2);
                if (e.kind == K::TargetShown) shownOrder.push_back(e.target);
            }
            sawHalfway |= g.feedback() == ui::GameFeedback::Halfway;
            sawLast |= g.feedback() == ui::GameFeedback::LastBox;
        }
        QCOMPARE(g.phase(), ui::GamePhase::Complete);
        QCOMPARE(g.feedback(), ui::GameFeedback::TrialComplete);
        QCOMPARE(g.completedMovements(), 24);
        QVERIFY(shownOrder == g.targetOrder());
        for (K k : {K::TargetShown, K::TargetReached, K::TargetPicked, K::TargetDelivered}) QCOMPARE(countEvents(all, k), 24);
        QCOMPARE(all.back().kind, K::TrialEnd);
        QVERIFY(sawHalfway && sawLast);
        int sum = 0;
        for (std::size_t i = 0; i < g.movements().size(); ++i) {
            const ui::GameMovement& m = g.movements()[i];
            QVERIFY(m.shownS <= m.reachedS && m.reachedS <= m.pickedS && m.pickedS <= m.deliveredS);
            // From the centre (the first starts where the hand entered the centre
            // zone): out 0.18 − 0.045 m and back 0.18 − 0.045 m at 0.3 m/s, plus
            // the 0.3 s dwell (the hand waits on the box from 0.15 s after entry).
            if (i > 0) {
                QVERIFY2(std::abs(m.durationS() - (2.0 * 0.135 / 0.3 + 0.3)) < 2.5 * kDt,  // each leg ends on a sample
                         std::to_string(m.durationS()).c_str());
            }
            sum += m.points;
        }
        QCOMPARE(g.score(), sum);
        QCOMPARE(g.score(), g.maxScore());  // every movement faster than 3 s
        QVERIFY(g.update(t + 1.0, c).empty());

        // Through events.csv and the event segmentation: 24 movements on the same clock.
        QTemporaryDir dir;
        const std::filesystem::path file = std::filesystem::path(dir.path().toStdString()) / "events.csv";
        core::writeEventsCsv(file, g.events());
        const auto back = core::readEventsCsv(file);
        QVERIFY(back.events == g.events());
        const auto movements = core::movementsFromEvents(back.events);
        QCOMPARE(movements.size(), std::size_t(24));
        for (std::size_t i = 0; i < 24; ++i) {
            QCOMPARE(movements[i].target, g.targetOrder()[i]);
            QCOMPARE(movements[i].deliveredS, g.movements()[i].deliveredS);
        }
    }

    void compensationCueIsSetByTheApplication() {
        ui::RouletteGame g(paperExercise());
        QVERIFY(!g.compensationCue());
        g.setCompensationCue(true);
        QVERIFY(g.compensationCue());
        QVERIFY(g.events().empty());  // a cue is not an event of the game
    }
};

ARMREHAB_WIDGET_QTEST_MAIN(RouletteGameTest)
#include "roulette_game_test.moc"
