// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A seeded patient for the report and history tests (issue 14): weekly
// sessions on the affected (left) arm with one free and one trunk-restrained
// trial each, one session on the unaffected arm, compensation events with
// known targets and peaks, and three Fugl-Meyer scores. Every stored value
// follows from the formulas below, so tests compute what the report must show.

#include "db/repository.h"
#include "db/results.h"
#include "db/schema.h"

#include <QDate>
#include <QDateTime>
#include <QString>
#include <array>

#include <cmath>
#include <numbers>

namespace armrehab::test {

struct ReportSeed {
    static constexpr int kAffectedSessions = 6;
    static constexpr int kMovements = 24;
    static constexpr int kTargets = 8;
    static QString recordNumber() { return QStringLiteral("HR-0042"); }
    static QString familyName() { return QStringLiteral("Pérez García"); }
    static QString givenName() { return QStringLiteral("María José"); }
    static QDate firstDay() { return {2026, 3, 2}; }  // a Monday; sessions weekly at 10:00 UTC
    static QDate sessionDay(int i) { return firstDay().addDays(7 * i); }
    /// The unaffected-arm session: between sessions 2 and 3.
    static QDate unaffectedDay() { return firstDay().addDays(17); }
    /// Whole-trial range of joint j (0..4) in affected session i, radians.
    static double rangeRad(int i, int j, bool restrained) {
        const double base[5] = {1.10, 1.20, 0.90, 1.40, 1.00};
        // Restrained trials move less (no trunk help) and improve faster.
        return restrained ? base[j] - 0.15 + 0.06 * i : base[j] + 0.035 * i;
    }
    static double unaffectedRangeRad(int j) {
        const double v[5] = {2.70, 2.80, 2.30, 2.40, 2.50};
        return v[j];
    }
    /// Compensation events of trial (i, restrained): movement m → target m % 8.
    static int eventsIn(int i, bool restrained) { return restrained ? 1 : kAffectedSessions - i; }
    /// Peak of event e: every second one an alert (≥ 10 cm).
    static double peakM(int e) { return e % 2 == 0 ? 0.12 : 0.07; }
    static int eventMovement(int e) { return (3 * e + 1) % kMovements; }
    static int fmaScore(int k) { return k == 0 ? 28 : (k == 1 ? 33 : 41); }
    static QDate fmaDay(int k) { return firstDay().addDays(1 + 18 * k); }
};

inline db::TrialResults seedResults(const std::array<double, 5>& rangesRad, int events, double maxDispM) {
    db::TrialResults r;
    for (int j = 0; j < 5; ++j) {
        r.rom.push_back({db::kAllJoints[j], 0.1, 0.1 + rangesRad[static_cast<std::size_t>(j)],
                         rangesRad[static_cast<std::size_t>(j)]});
    }
    r.movementsDetected = ReportSeed::kMovements;
    r.maxShoulderDisplacementM = maxDispM;
    for (int m = 0; m < ReportSeed::kMovements; ++m) {
        db::MovementResult mv;
        mv.index = m;
        mv.tStartS = 20.0 + 4.0 * m;
        mv.tEndS = 23.0 + 4.0 * m;
        mv.targetIndex = m % ReportSeed::kTargets;
        r.movements.push_back(mv);
    }
    for (int e = 0; e < events; ++e) {
        const int m = ReportSeed::eventMovement(e);
        r.compensationEvents.push_back({20.5 + 4.0 * m, 21.5 + 4.0 * m, ReportSeed::peakM(e), m});
    }
    r.source = QStringLiteral("report_seed");
    return r;
}

/// Adds the seeded patient to `repo` and returns its id.
inline qint64 seedReportPatient(db::Repository& repo) {
    db::Patient p;
    p.recordNumber = ReportSeed::recordNumber();
    p.familyName = ReportSeed::familyName();
    p.givenName = ReportSeed::givenName();
    p.dateOfBirth = QDate(1958, 3, 14);
    p.sex = QStringLiteral("female");
    p.affectedSide = QStringLiteral("left");
    p.dominantSide = QStringLiteral("right");
    p.diagnosis = QStringLiteral("Ischaemic stroke");
    const qint64 patientId = repo.addPatient(p);
    auto addSession = [&](const QDate& day, const QString& arm) {
        db::Session s;
        s.patientId = patientId;
        s.startedAt = QDateTime(day, QTime(10, 0), Qt::UTC);
        s.armSide = arm;
        return repo.addSession(s);
    };
    for (int i = 0; i < ReportSeed::kAffectedSessions; ++i) {
        const qint64 sid = addSession(ReportSeed::sessionDay(i), QStringLiteral("left"));
        for (int k = 0; k < 2; ++k) {
            const bool restrained = k == 1;
            db::Trial t;
            t.sessionId = sid;
            t.trialIndex = k;
            t.trunkRestraint = restrained;
            t.exerciseKind = QStringLiteral("roulette");
            t.plannedMovements = ReportSeed::kMovements;
            const qint64 tid = repo.addTrial(t);
            std::array<double, 5> ranges{};
            for (int j = 0; j < 5; ++j) ranges[static_cast<std::size_t>(j)] = ReportSeed::rangeRad(i, j, restrained);
            repo.storeTrialResults(tid, seedResults(ranges, ReportSeed::eventsIn(i, restrained), 0.05 + 0.01 * i));
        }
    }
    {
        const qint64 sid = addSession(ReportSeed::unaffectedDay(), QStringLiteral("right"));
        db::Trial t;
        t.sessionId = sid;
        t.trialIndex = 0;
        t.exerciseKind = QStringLiteral("roulette");
        const qint64 tid = repo.addTrial(t);
        std::array<double, 5> ranges{};
        for (int j = 0; j < 5; ++j) ranges[static_cast<std::size_t>(j)] = ReportSeed::unaffectedRangeRad(j);
        repo.storeTrialResults(tid, seedResults(ranges, 0, 0.02));
    }
    for (int k = 0; k < 3; ++k) {
        db::FuglMeyerScore f;
        f.patientId = patientId;
        f.assessedOn = ReportSeed::fmaDay(k);
        f.motorScore = ReportSeed::fmaScore(k);
        repo.addFuglMeyer(f);
    }
    return patientId;
}

inline double toDeg(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace armrehab::test
