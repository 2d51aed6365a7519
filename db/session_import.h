// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Registers a recorded session folder (shared/spec/session-format.md) in the
// database: one session and one trial, and the trial's results when a `rom`
// JSON (`armrehab-cli rom SESSION_DIR > SESSION_DIR/rom.json`) is present.

#include "db/repository.h"

#include <QString>

#include <optional>

namespace armrehab::db {

struct SessionImportOptions {
    std::optional<qint64> therapistId;
    /// Overrides meta.json's optional "trunk_restraint" (default false).
    std::optional<bool> trunkRestraint;
    /// Name of the results file inside the folder.
    QString resultsFileName = QStringLiteral("rom.json");
};

struct SessionImportResult {
    qint64 patientId = 0;
    qint64 sessionId = 0;
    qint64 trialId = 0;
    bool resultsImported = false;
    QString metaFile;
    QString resultsFile;  ///< empty when none was found
};

/// What import needs from meta.json, validated.
struct SessionMeta {
    QString side;  ///< "left" / "right"
    double upperArmLengthM = 0.0;
    double forearmLengthM = 0.0;
    QString exerciseKind;               ///< empty without "exercise"
    std::optional<int> plannedMovements;
    std::optional<bool> trunkRestraint;  ///< optional extra key "trunk_restraint"
    QDateTime recordedAt;                ///< optional extra key "recorded_at" (ISO 8601); invalid if absent
};

/// Reads and validates SESSION_DIR/meta.json against the contract (format,
/// version 1, subject lengths > 0 and side, 4×4 T_ee_w, 3×3 R_e_acc,
/// marg_dock and reference_pose intervals with t_start < t_end).
/// @throws DatabaseError naming the file, the key and the problem.
SessionMeta readSessionMeta(const QString& metaFile);

/// Registers `sessionDir` for the patient with `recordNumber`. The session
/// time is meta.json's "recorded_at" if present, else the time meta.json was
/// last modified. The three stream files must exist. A folder can be
/// registered once; importing it again only adds results, when the folder now
/// has a results file and the session has none yet. Everything happens in one
/// transaction.
/// @throws NotFoundError (no such patient), DatabaseError (bad folder,
///   meta.json or results; already imported).
SessionImportResult importSessionFolder(Repository& repository, const QString& sessionDir, const QString& recordNumber,
                                        const SessionImportOptions& options = {});

}  // namespace armrehab::db
