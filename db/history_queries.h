// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Read queries of a patient's progress history (the history view and the
// printed report, issue 14) and the edits of Fugl-Meyer scores that the
// history view's editor undoes. They run on a Repository's connection and
// write the audit log as its actor, like the Repository's own calls; they
// live here so the shared repository.* stays as it is.

#include "db/repository.h"

#include <QString>

#include <optional>
#include <vector>

namespace armrehab::db {

/// One trial of a patient, with what its results say about it.
struct TrialOverview {
    qint64 sessionId = 0;
    qint64 trialId = 0;
    int trialIndex = 0;
    bool trunkRestraint = false;
    QString status;                         ///< complete, aborted
    std::optional<int> movementsDetected;   ///< empty when the trial has no results
};

/// One stored compensation event with the target of its movement.
struct CompensationRecord {
    qint64 sessionId = 0;
    qint64 trialId = 0;
    bool trunkRestraint = false;
    std::optional<int> movementIndex;  ///< 0-based within the trial
    std::optional<int> targetIndex;    ///< 0-based target of that movement, if known
    double peakDisplacementM = 0.0;    ///< shoulder displacement at the peak, m
};

/// Every trial of `patientId`, oldest session first, then trial order (audited read).
std::vector<TrialOverview> trialOverview(Repository& repository, qint64 patientId);

/// Every compensation event of `patientId`'s trials, oldest session first
/// (audited read).
std::vector<CompensationRecord> compensationHistory(Repository& repository, qint64 patientId);

/// One stored Fugl-Meyer score. @throws NotFoundError.
FuglMeyerScore fuglMeyerScore(Repository& repository, qint64 scoreId);

/// Changes date, score and notes of the stored score `score.id` (audited in
/// the same transaction). @throws DatabaseError "expected 0..66, got N" for a
/// bad score, for a missing date or for a date that already has a score;
/// NotFoundError for an unknown id.
void updateFuglMeyer(Repository& repository, const FuglMeyerScore& score);

/// Deletes the stored score `scoreId` (audited). @throws NotFoundError.
void deleteFuglMeyer(Repository& repository, qint64 scoreId);

}  // namespace armrehab::db
