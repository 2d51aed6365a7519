// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The repository API the UI and the CLI use: patients, sessions, trials,
// results, Fugl-Meyer scores, privacy export and erasure. One instance works
// for one actor on one connection (one thread). Every read and write of a
// patient record is audited with the actor and the time; writes are audited in
// the same transaction as the change. Every value is a bound parameter.

#include "db/audit.h"
#include "db/database.h"
#include "db/results.h"

#include <QDate>
#include <QDateTime>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace armrehab::db {

/// A requested row does not exist.
class NotFoundError : public DatabaseError {
public:
    using DatabaseError::DatabaseError;
};

struct Patient {
    qint64 id = 0;  ///< 0 for a patient not yet stored
    QString recordNumber;  ///< the clinic's medical record number, unique
    QString familyName;
    QString givenName;
    QDate dateOfBirth;     ///< invalid = unknown
    QString sex = QStringLiteral("unknown");           ///< female, male, other, unknown
    QString affectedSide = QStringLiteral("unknown");  ///< left, right, both, none, unknown
    QString dominantSide = QStringLiteral("unknown");  ///< left, right, ambidextrous, unknown
    QString diagnosis;
    QDate onsetDate;  ///< invalid = unknown
    QString notes;
    std::optional<double> upperArmLengthM;  ///< shoulder to elbow, m
    std::optional<double> forearmLengthM;   ///< elbow to wrist, m
    /// Listed among the active patients. Inactive records (discharged, moved)
    /// are kept with their history; only setPatientActive() changes this
    /// (addPatient stores it, updatePatient leaves it as stored).
    bool active = true;
    // Trunk-compensation levels of this patient (clinical-reference.md:
    // "all configurable per patient"); empty = the workstation's setting.
    // Stored as given; the repository checks 0 < caution < alert ≤ 0.5 m and
    // 0 < fraction ≤ 1 for the values that are set.
    std::optional<double> cautionDisplacementM;  ///< shoulder displacement of the caution tier, m
    std::optional<double> alertDisplacementM;    ///< displacement of the alert (Passon 2020: 0.10 m)
    std::optional<double> alertFraction;         ///< share of a movement above the alert level (0.20), 0..1
};

struct PatientSummary {
    qint64 id = 0;
    QString recordNumber;
    QString familyName;
    QString givenName;
    QDate dateOfBirth;
    QString affectedSide;
    QString diagnosis;
    bool active = true;
};

struct PatientFilter {
    /// Words matched anywhere in record number, family and given name,
    /// ignoring case and accents ("jose" finds "José"); all words must match.
    QString text;
    QString affectedSide;  ///< empty = any
    int limit = 500;       ///< at most this many rows, ordered by family then given name
    /// Only active (true) or only inactive (false) patients; empty = both.
    /// Last, so that the older {text, side, limit} initialisers keep their meaning.
    std::optional<bool> active = std::nullopt;
};

struct SessionDevice {
    std::optional<qint64> sensorId;
    QString role;  ///< e.g. robot, upper_arm_acc, shoulder_marg
    QString description;
};

struct Session {
    qint64 id = 0;
    qint64 patientId = 0;
    std::optional<qint64> therapistId;
    QDateTime startedAt;  ///< UTC
    QString armSide = QStringLiteral("unknown");  ///< left, right, unknown
    QString recordingFolder;  ///< absolute path of the session folder, or empty
    QString notes;
    std::vector<SessionDevice> devices;
};

struct Trial {
    qint64 id = 0;
    qint64 sessionId = 0;
    int trialIndex = 0;
    bool trunkRestraint = false;
    QString exerciseKind;
    std::optional<int> plannedMovements;
    /// "complete", or "aborted" for a trial stopped before its end (its
    /// results, if stored, cover only what was done).
    QString status = QStringLiteral("complete");
};

/// One row of a patient's session history.
struct SessionSummary {
    qint64 id = 0;
    QDateTime startedAt;
    QString therapist;  ///< display name, or empty
    QString armSide;
    int trials = 0;
    int movements = 0;  ///< detected, over all trials with results
    bool anyTrunkRestraint = false;
    std::optional<double> maxShoulderDisplacementM;
    int compensationEvents = 0;
    QString recordingFolder;
};

/// One point of a joint's ROM history: one trial's whole-trial ROM.
struct RomPoint {
    qint64 sessionId = 0;
    qint64 trialId = 0;
    QDateTime startedAt;
    bool trunkRestraint = false;
    double minRad = 0.0;
    double maxRad = 0.0;
    double rangeRad = 0.0;
};

struct FuglMeyerScore {
    qint64 id = 0;
    qint64 patientId = 0;
    QDate assessedOn;
    int motorScore = 0;  ///< FMA-UE motor, 0..66
    std::optional<qint64> assessorId;
    QString notes;
};

struct ExportReport {
    QString jsonFile;
    QStringList copiedRecordings;   ///< destination folders
    QStringList missingRecordings;  ///< registered folders not found on disk
};

struct EraseReport {
    int sessionsDeleted = 0;
    QStringList recordingsDeleted;
    QStringList recordingsMissing;
};

class Repository {
public:
    Repository(const Database& db, Actor actor);

    const Actor& actor() const { return m_actor; }
    const Database& database() const { return m_db; }

    // --- patients ------------------------------------------------------------------
    /// @throws DatabaseError for a duplicate record number or an invalid field.
    qint64 addPatient(const Patient& patient);
    /// @throws NotFoundError.
    Patient patient(qint64 id);
    std::optional<Patient> findPatientByRecordNumber(const QString& recordNumber);
    void updatePatient(const Patient& patient);
    std::vector<PatientSummary> searchPatients(const PatientFilter& filter);
    /// Deactivates (false) or reactivates (true) a patient: audited as
    /// "deactivate" / "reactivate". Therapists and administrators may (it
    /// hides nothing for good and deletes nothing; erasure stays with
    /// administrators). Setting the current state again changes and audits
    /// nothing. @return whether the state changed. @throws NotFoundError.
    bool setPatientActive(qint64 id, bool active);

    // --- sessions and trials ----------------------------------------------------------
    qint64 addSession(const Session& session);
    qint64 addTrial(const Trial& trial);
    /// The trials of a session in trial order (audited read). @throws NotFoundError.
    std::vector<Trial> sessionTrials(qint64 sessionId);
    /// The session of `folder` (absolute path), if registered.
    std::optional<qint64> findSessionByFolder(const QString& folder);
    /// Newest first.
    std::vector<SessionSummary> sessionHistory(qint64 patientId);
    /// Oldest first: the whole-trial ROM of `joint` in every trial with results.
    std::vector<RomPoint> romHistory(qint64 patientId, Joint joint);

    /// Stores (replacing any earlier) analysis results of one trial. The only
    /// writer of results: the session import and, later, core's live analysis
    /// call it. @throws DatabaseError when the results are invalid.
    void storeTrialResults(qint64 trialId, const TrialResults& results);
    /// @throws NotFoundError when the trial has no results.
    TrialResults trialResults(qint64 trialId);

    // --- clinical scores ----------------------------------------------------------------
    qint64 addFuglMeyer(const FuglMeyerScore& score);
    /// Oldest first.
    std::vector<FuglMeyerScore> fuglMeyerHistory(qint64 patientId);

    // --- privacy (administrators only) ---------------------------------------------------
    /// Everything stored about one patient, audit entries included.
    /// @throws PermissionError for a non-administrator.
    QJsonObject exportPatientJson(qint64 patientId);
    /// Writes `outDir/patient.json` and copies the recording folders into
    /// `outDir/recordings/session-<id>/`. `outDir` must be empty or missing.
    ExportReport exportPatient(qint64 patientId, const QString& outDir);
    /// Deletes the patient and every row that belongs to them (sessions,
    /// trials, results, scores) and, with `deleteRecordings`, their recording
    /// folders. The audit log keeps the (name-free) entries. SQLite overwrites
    /// the freed pages (secure_delete) and truncates the WAL.
    EraseReport erasePatient(qint64 patientId, bool deleteRecordings = true);
    /// The audit entries of one patient. Administrators only.
    std::vector<AuditEntry> auditTrail(qint64 patientId);

private:
    void requireAdministrator(const QString& what) const;
    void audit(const QString& action, const QString& entity, std::optional<qint64> entityId,
               std::optional<qint64> patientId, const QString& details = {});
    qint64 patientOfTrial(qint64 trialId);

    const Database& m_db;
    Actor m_actor;
};

}  // namespace armrehab::db
