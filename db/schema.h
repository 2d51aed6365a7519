// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The clinic schema and its versioned, forward-only migrations. Every open
// through openClinicDatabase() brings the schema to the latest version,
// taking a backup first when an existing database changes
// (docs/database.md, "Migrations").

#include "db/database.h"

#include <QString>

namespace armrehab::db {

/// The schema version this program writes (the number of migrations).
int latestSchemaVersion();

/// Version of the schema in `db`: 0 for an empty database (no migrations table).
int schemaVersion(const Database& db);

struct MigrationOptions {
    /// Stop at this version (tests step through every version); -1 = latest.
    int targetVersion = -1;
    /// Back up before changing a database that already has a schema (version > 0).
    bool backupBeforeMigration = true;
    /// Where backups go. Empty: `<folder of the SQLite file>/backups`, or for
    /// PostgreSQL `AppDataLocation/backups`.
    QString backupDir;
};

struct MigrationReport {
    int fromVersion = 0;
    int toVersion = 0;
    QString backupFile;  ///< empty when no backup was needed
};

/// Applies the missing migrations, each in its own transaction (SQLite:
/// BEGIN IMMEDIATE; PostgreSQL: a transaction holding an advisory lock, so
/// two workstations starting at once migrate once).
/// @throws DatabaseError when the database is newer than this program, the
///   backup fails (nothing is changed then) or a migration fails (that
///   migration is rolled back; earlier ones stay).
MigrationReport migrate(const Database& db, const MigrationOptions& options = {});

/// Opens and migrates: the way the application and the CLI open a database.
Database openClinicDatabase(const ConnectionSpec& spec, const MigrationOptions& options = {},
                            MigrationReport* report = nullptr);

/// An online backup into `dir` with a time-stamped name
/// (`<name>-v<version>-<yyyyMMdd-HHmmss-zzz>.sqlite` or `.pgdump`).
/// @return the file written. @throws DatabaseError as Database::backupTo.
QString backupToFolder(const Database& db, const QString& dir);

/// The default backup folder for `db` (see MigrationOptions::backupDir).
QString defaultBackupDir(const Database& db);

/// The normalised text patient search runs on: decomposed (NFKD), combining
/// marks removed, case-folded; "José O'Brien" → "jose o'brien".
QString normaliseForSearch(const QString& text);

}  // namespace armrehab::db
