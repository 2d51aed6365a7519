// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A patient's progress over a period, as the history view shows it and the
// printed report prints it (issue 14): one table row per session, the ROM of
// each joint per session (free and trunk-restrained trials as separate
// series, the unaffected side where recorded) against the age group's
// normative band, the change since the baseline session against the minimal
// detectable change (MDC), compensation per session and per target
// direction, and the Fugl-Meyer scores. Qt Core only: the CLI builds the same
// data without a GUI.
//
// Angles here are degrees (the clinical unit; the database stores radians).
// ROM is the whole-trial range (max − min) of each model joint q1..q5
// (docs/conventions.md); a session's value is the mean over its trials of
// one kind. Dates are the session's UTC start date, like sessions.session_date.

#include "db/history_queries.h"
#include "db/repository.h"

#include <QDate>
#include <QDateTime>
#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace armrehab::ui {

inline constexpr int kJointCount = 5;

/// Age groups of the normative tables (clinical-reference.md): Boone & Azen
/// (18 months–54 y) and AAOS for adults under 65, Walker et al. (65–85 y)
/// and the community cohort of Gill et al. from 65 on.
enum class AgeGroup { Unknown, Adult, Older };

/// Age in whole years on `onDate`, or empty when the birth date is unknown.
std::optional<int> ageInYears(const QDate& dateOfBirth, const QDate& onDate);
/// Adult below 65, Older from 65; Unknown without an age (the band then is Adult's).
AgeGroup ageGroupFor(std::optional<int> ageYears);

/// The normative ROM arc of one joint for an age group, degrees: from the
/// lowest to the highest mean of the sources for that group (equal when one
/// source only). Arcs: shoulder abduction and flexion from 0; shoulder
/// rotation = internal + external; elbow = flexion − extension deficit;
/// forearm = pronation + supination.
struct NormativeBand {
    double lowDeg = 0.0;
    double highDeg = 0.0;
    const char* sources = "";  ///< e.g. "AAOS; Boone & Azen 1979"
};
NormativeBand normativeBand(db::Joint joint, AgeGroup group);

struct ProgressParams {
    /// A compensation event whose peak displacement is ≥ this counts as an
    /// alert, otherwise as a caution (clinical reference: 10 cm), m.
    double alertM = 0.10;
    /// Fixed ROM MDC (degrees) for every joint; empty = measure it (below).
    std::optional<double> romMdcDeg;
    /// When not fixed, a joint's MDC95 is measured from the patient's repeated
    /// trials (consecutive trials of one kind in one session on the affected
    /// side): MDC95 = 1.96·√2·SEM with SEM = SD of the differences / √2, i.e.
    /// 1.96 × RMS difference. With fewer than `minRepeatPairs` pairs this
    /// default is used instead, degrees.
    double defaultRomMdcDeg = 10.0;
    int minRepeatPairs = 3;
    /// FMA-UE MDC (acute moderate-to-severe, SEM 2.46; clinical-reference.md [S51]), points.
    double fuglMeyerMdcPoints = 6.82;
    /// Target directions of the polar map (the roulette's 8; more when a stored target index needs it).
    int directions = 8;
};

/// One session's ROM of one joint.
struct RomSessionPoint {
    qint64 sessionId = 0;
    QDateTime startedAt;
    double rangeDeg = 0.0;  ///< mean over the session's trials of that kind
    int trials = 0;         ///< how many trials the mean is over
};

/// Change from the baseline (first) session to the latest one of one series.
struct RomChange {
    qint64 baselineSessionId = 0;
    qint64 latestSessionId = 0;
    double baselineDeg = 0.0;
    double latestDeg = 0.0;
    double changeDeg = 0.0;  ///< latest − baseline
    bool beyondMdc = false;  ///< |change| ≥ MDC: a real change
};

enum class TrialKind { Free, Restrained };

struct JointProgress {
    db::Joint joint = db::Joint::ShoulderAbduction;
    std::vector<RomSessionPoint> free;        ///< affected side, no trunk restraint
    std::vector<RomSessionPoint> restrained;  ///< affected side, trunk restrained
    std::vector<RomSessionPoint> unaffected;  ///< the other arm, every trial kind
    NormativeBand band;
    double mdcDeg = 0.0;
    int mdcPairs = 0;          ///< repeated-trial pairs the MDC was measured from (0 = not measured)
    bool mdcMeasured = false;  ///< false: ProgressParams' fixed or default value
    std::optional<RomChange> freeChange;        ///< needs two sessions
    std::optional<RomChange> restrainedChange;

    const std::vector<RomSessionPoint>& series(TrialKind kind) const {
        return kind == TrialKind::Free ? free : restrained;
    }
    const std::optional<RomChange>& change(TrialKind kind) const {
        return kind == TrialKind::Free ? freeChange : restrainedChange;
    }
};

/// One row of the report's session table.
struct SessionProgress {
    qint64 id = 0;
    QDateTime startedAt;
    QString therapist;
    QString armSide;          ///< left, right, unknown
    bool affectedSide = true; ///< false: the patient's other arm (reference)
    int trials = 0;
    int restrainedTrials = 0;
    int movements = 0;
    int compensationEvents = 0;
    int compensationAlerts = 0;  ///< events with peak ≥ alertM
    std::optional<double> maxShoulderDisplacementM;
    /// ROM per joint of the session's free trials (else restrained), degrees.
    std::array<std::optional<double>, kJointCount> romDeg{};
    /// Events per detected movement; empty without movements.
    std::optional<double> compensationPerMovement() const;
};

struct DirectionCounts {
    std::vector<int> caution;  ///< per target direction
    std::vector<int> alert;
    int unassigned = 0;        ///< events without a known target
    int directions() const { return static_cast<int>(caution.size()); }
    int total(int k) const;
    int maxTotal() const;
    int grandTotal() const;
};

struct ProgressData {
    db::Patient patient;
    QDate from;  ///< first day of the period (inclusive)
    QDate to;    ///< last day (inclusive)
    std::optional<int> ageYears;  ///< on the period's last day
    AgeGroup ageGroup = AgeGroup::Unknown;
    ProgressParams params;
    std::vector<SessionProgress> sessions;  ///< oldest first, in the period
    std::array<JointProgress, kJointCount> joints;
    DirectionCounts directions;  ///< the period's affected-side events
    std::vector<db::FuglMeyerScore> fuglMeyer;  ///< in the period, oldest first
    /// Change of the FMA-UE motor score first → last in the period, if two exist.
    std::optional<int> fuglMeyerChange;

    const SessionProgress* session(qint64 id) const;
};

/// Loads everything about `patientId` between `from` and `to` (inclusive
/// dates; an invalid date leaves that end open) through `repository` (each
/// read audited). @throws db::NotFoundError for an unknown patient,
/// std::invalid_argument when `from` is after `to`.
ProgressData loadProgressData(db::Repository& repository, qint64 patientId, const QDate& from, const QDate& to,
                              const ProgressParams& params = {});

/// The same computation on rows already read (used by loadProgressData; tests
/// feed it directly). `sessions` in any order; `rom[j]` the rows of joint j.
ProgressData buildProgressData(const db::Patient& patient, const QDate& from, const QDate& to,
                               const std::vector<db::SessionSummary>& sessions,
                               const std::array<std::vector<db::RomPoint>, kJointCount>& rom,
                               const std::vector<db::TrialOverview>& trials,
                               const std::vector<db::CompensationRecord>& compensation,
                               const std::vector<db::FuglMeyerScore>& fuglMeyer, const ProgressParams& params);

/// Radians → degrees.
double degrees(double rad);

}  // namespace armrehab::ui
