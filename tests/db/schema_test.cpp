// SPDX-License-Identifier: GPL-3.0-or-later
// Migrations: from every earlier version, with data in it, to the latest;
// backups before migrating and on demand; both engines.
#include "db/repository.h"
#include "db/schema.h"

#include "test_support.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlQuery>

using namespace armrehab::db;
using armrehab::test::EngineTest;

namespace {

class SchemaTest : public EngineTest {
protected:
    /// A second private database (own file or schema) named by `tag`.
    ConnectionSpec extraSpec(const QString& tag) {
        if (engine() == Engine::Sqlite) return ConnectionSpec::sqlite(tempPath(tag + QStringLiteral(".sqlite")));
        PgParams p = spec().pg;
        p.schema += QLatin1Char('_') + tag;
        m_extraSchemas << p.schema;
        return ConnectionSpec::postgres(p);
    }
    void TearDown() override {
        // Nothing to drop when the PostgreSQL case was skipped (no server configured).
        if (engine() == Engine::Postgres && !spec().pg.schema.isEmpty()) {
            PgParams plain = spec().pg;
            plain.schema.clear();
            const Database admin = Database::openPostgres(plain);
            for (const QString& s : m_extraSchemas) admin.exec(QStringLiteral("DROP SCHEMA IF EXISTS \"%1\" CASCADE").arg(s));
        }
        EngineTest::TearDown();
    }
    QStringList m_extraSchemas;
};

const QString kT0 = QStringLiteral("2026-01-05T10:00:00.000Z");

/// Rows a database of schema version `version` can hold, written with plain
/// SQL of that version (the repository only speaks the latest schema).
void seed(const Database& db, int version) {
    if (version == 1) {
        db.exec("INSERT INTO users (id, username, display_name, role, password_hash, created_at) "
                "VALUES (1, 'admin', 'Admin', 'administrator', 'pbkdf2-sha256$1$c2FsdA==$a2V5', ?)",
                {kT0});
        db.exec("INSERT INTO patients (id, record_number, family_name, given_name, date_of_birth, sex, affected_side, "
                "dominant_side, diagnosis, onset_date, notes, upper_arm_length_m, forearm_length_m, created_at, "
                "updated_at) VALUES (1, 'MRN-1', 'O''Brien', 'José', '1950-05-01', 'male', 'left', 'right', "
                "'ischaemic stroke', '2025-11-02', 'notes 🙂', 0.31, 0.26, ?, ?)",
                {kT0, kT0});
        db.exec("INSERT INTO patients (id, record_number, family_name, given_name, created_at, updated_at) "
                "VALUES (2, 'MRN-2', '李', '小龙', ?, ?)",
                {kT0, kT0});
        db.exec("INSERT INTO audit_log (at, actor, action, entity, entity_id, patient_id) "
                "VALUES (?, 'admin', 'create', 'patient', 1, 1)",
                {kT0});
    } else if (version == 2) {
        db.exec("INSERT INTO sensors (id, kind, serial, created_at) VALUES (1, 'shimmer3', '00:06:66:AA:BB:CC', ?)", {kT0});
        db.exec("INSERT INTO sensor_pairings (sensor_id, workstation, body_site, paired_at) VALUES (1, 'ws1', 'shoulder', ?)",
                {kT0});
        db.exec("INSERT INTO calibrations (sensor_id, kind, performed_at, performed_by, data_json) "
                "VALUES (1, 'gyro_bias', ?, 1, '{\"bias\":[0,0,0]}')",
                {kT0});
        db.exec("INSERT INTO sessions (id, patient_id, therapist_id, started_at, session_date, arm_side, "
                "recording_folder, created_at) VALUES (1, 1, 1, ?, '2026-01-05', 'left', '/data/s1', ?)",
                {kT0, kT0});
        db.exec("INSERT INTO session_devices (session_id, sensor_id, role) VALUES (1, 1, 'shoulder_marg')");
        db.exec("INSERT INTO trials (id, session_id, trial_index, trunk_restraint, exercise_kind, planned_movements) "
                "VALUES (1, 1, 0, 1, 'roulette', 24)");
    } else if (version == 3) {
        db.exec("INSERT INTO trial_results (trial_id, movements_detected, max_shoulder_displacement_m, source, "
                "imported_at) VALUES (1, 24, 0.12, 'rom.json', ?)",
                {kT0});
        db.exec("INSERT INTO movements (trial_id, movement_index, t_start_s, t_end_s) VALUES (1, 0, 17.0, 19.5)");
        db.exec("INSERT INTO joint_rom (trial_id, movement_index, joint, min_rad, max_rad, range_rad) "
                "VALUES (1, NULL, 'elbow_flexion', 0.25, 1.75, 1.5)");
        db.exec("INSERT INTO compensation_events (trial_id, t_start_s, t_end_s, peak_displacement_m) "
                "VALUES (1, 18.0, 18.5, 0.13)");
    } else if (version == 4) {
        db.exec("INSERT INTO fugl_meyer_ue (patient_id, assessed_on, motor_score, assessor_id) "
                "VALUES (1, '2026-01-04', 31, 1)");
    } else if (version == 5) {
        // From version 5 on the application writes each patient's search key
        // (record number, family and given name, normalised) with the row; the
        // rows seeded above by raw SQL get it as the application would have.
        db.exec("UPDATE patients SET search_key = ? WHERE id = 1", {normaliseForSearch(QString::fromUtf8("MRN-1 O'Brien José"))});
        db.exec("UPDATE patients SET search_key = ? WHERE id = 2", {normaliseForSearch(QString::fromUtf8("MRN-2 李 小龙"))});
    } else if (version == 6) {
        db.exec("INSERT INTO trials (id, session_id, trial_index, trunk_restraint, exercise_kind, planned_movements, "
                "status) VALUES (2, 1, 1, 0, 'roulette', 24, 'aborted')");
    } else if (version == 7) {
        db.exec("UPDATE patients SET caution_displacement_m = 0.04, alert_displacement_m = 0.08, alert_fraction = 0.3 "
                "WHERE id = 1");
        db.exec("UPDATE patients SET active = 0 WHERE id = 2");
    }
}

int count(const Database& db, const char* table) {
    return db.scalar(QStringLiteral("SELECT COUNT(*) FROM %1").arg(QLatin1String(table))).toInt();
}

void expectSeededRows(const Database& db, int seededUpTo) {
    EXPECT_EQ(count(db, "users"), seededUpTo >= 1 ? 1 : 0);
    EXPECT_EQ(count(db, "patients"), seededUpTo >= 1 ? 2 : 0);
    EXPECT_EQ(count(db, "sessions"), seededUpTo >= 2 ? 1 : 0);
    EXPECT_EQ(count(db, "sensor_pairings"), seededUpTo >= 2 ? 1 : 0);
    EXPECT_EQ(count(db, "calibrations"), seededUpTo >= 2 ? 1 : 0);
    EXPECT_EQ(count(db, "trials"), seededUpTo >= 6 ? 2 : (seededUpTo >= 2 ? 1 : 0));
    EXPECT_EQ(count(db, "joint_rom"), seededUpTo >= 3 ? 1 : 0);
    EXPECT_EQ(count(db, "compensation_events"), seededUpTo >= 3 ? 1 : 0);
    EXPECT_EQ(count(db, "fugl_meyer_ue"), seededUpTo >= 4 ? 1 : 0);
    if (seededUpTo < 1) return;
    Repository repo(db, {1, QStringLiteral("admin"), Role::Administrator});
    const Patient p = repo.patient(1);
    EXPECT_EQ(p.familyName, QStringLiteral("O'Brien"));
    EXPECT_EQ(p.givenName, QStringLiteral("José"));
    EXPECT_EQ(p.notes, QStringLiteral("notes 🙂"));
    EXPECT_EQ(p.dateOfBirth, QDate(1950, 5, 1));
    ASSERT_TRUE(p.upperArmLengthM.has_value());
    EXPECT_DOUBLE_EQ(*p.upperArmLengthM, 0.31);
    // Version 7: rows from before it are active and use the workstation's levels.
    EXPECT_TRUE(p.active);
    EXPECT_TRUE(repo.patient(2).active);
    EXPECT_FALSE(p.cautionDisplacementM.has_value());
    EXPECT_FALSE(p.alertDisplacementM.has_value());
    EXPECT_FALSE(p.alertFraction.has_value());
    if (seededUpTo >= 6) {
        const auto trials = repo.sessionTrials(1);
        ASSERT_EQ(trials.size(), 2u);
        EXPECT_EQ(trials[0].status, QStringLiteral("complete"));
        EXPECT_EQ(trials[1].status, QStringLiteral("aborted"));
    }
    // The version-5 data step filled the search key of rows that existed before it.
    const auto found = repo.searchPatients({QStringLiteral("jose obrien"), {}, 10});
    EXPECT_TRUE(found.empty()) << "the apostrophe is part of the name";
    const auto found2 = repo.searchPatients({QStringLiteral("JOSE o'brien"), {}, 10});
    ASSERT_EQ(found2.size(), 1u);
    EXPECT_EQ(found2[0].recordNumber, QStringLiteral("MRN-1"));
    ASSERT_EQ(repo.searchPatients({QStringLiteral("李"), {}, 10}).size(), 1u);
    if (seededUpTo >= 3) {
        const auto rom = repo.romHistory(1, Joint::ElbowFlexion);
        ASSERT_EQ(rom.size(), 1u);
        EXPECT_DOUBLE_EQ(rom[0].rangeRad, 1.5);
        EXPECT_TRUE(rom[0].trunkRestraint);
        EXPECT_EQ(rom[0].startedAt, QDateTime(QDate(2026, 1, 5), QTime(10, 0), Qt::UTC));
    }
    if (seededUpTo >= 4) {
        const auto fm = repo.fuglMeyerHistory(1);
        ASSERT_EQ(fm.size(), 1u);
        EXPECT_EQ(fm[0].motorScore, 31);
        EXPECT_EQ(fm[0].assessedOn, QDate(2026, 1, 4));
    }
}

}  // namespace

TEST_P(SchemaTest, a_new_database_gets_the_latest_schema_without_a_backup) {
    MigrationReport report;
    MigrationOptions options;
    options.backupDir = tempPath("backups");
    const Database db = openClinicDatabase(spec(), options, &report);
    EXPECT_EQ(report.fromVersion, 0);
    EXPECT_EQ(report.toVersion, latestSchemaVersion());
    EXPECT_TRUE(report.backupFile.isEmpty());
    EXPECT_EQ(schemaVersion(db), latestSchemaVersion());
    EXPECT_TRUE(db.integrityProblems().isEmpty());
    const MigrationReport again = migrate(db, options);
    EXPECT_EQ(again.fromVersion, again.toVersion);
    EXPECT_TRUE(again.backupFile.isEmpty());
}

TEST_P(SchemaTest, every_earlier_version_with_data_migrates_to_the_latest_keeping_every_row) {
    for (int from = 0; from < latestSchemaVersion(); ++from) {
        SCOPED_TRACE("from schema version " + std::to_string(from));
        const ConnectionSpec s = extraSpec(QStringLiteral("v%1").arg(from));
        MigrationReport report;
        {
            const Database db = Database::open(s);
            MigrationOptions to;
            to.targetVersion = from;
            migrate(db, to);
            ASSERT_EQ(schemaVersion(db), from);
            for (int v = 1; v <= from; ++v) seed(db, v);
            MigrationOptions latest;
            latest.backupDir = tempPath(QStringLiteral("backups-v%1").arg(from));
            report = migrate(db, latest);
            EXPECT_EQ(report.fromVersion, from);
            EXPECT_EQ(report.toVersion, latestSchemaVersion());
            EXPECT_EQ(schemaVersion(db), latestSchemaVersion());
            EXPECT_TRUE(db.integrityProblems().isEmpty()) << db.integrityProblems().join("; ").toStdString();
            expectSeededRows(db, from);
        }
        if (from == 0) {
            EXPECT_TRUE(report.backupFile.isEmpty());
            continue;
        }
        ASSERT_FALSE(report.backupFile.isEmpty()) << "a migration of a non-empty database must back it up first";
        EXPECT_TRUE(QFileInfo(report.backupFile).fileName().contains(QStringLiteral("-v%1-").arg(from)));
        EXPECT_EQ(QFile::permissions(report.backupFile) & (QFileDevice::ReadOther | QFileDevice::ReadGroup),
                  QFileDevice::Permissions());
        if (engine() == Engine::Sqlite) {
            const Database backup = Database::openSqlite(report.backupFile);
            EXPECT_EQ(schemaVersion(backup), from) << "the backup holds the database as it was before migrating";
            EXPECT_EQ(count(backup, "patients"), 2);
        } else {
            QFile f(report.backupFile);
            ASSERT_TRUE(f.open(QIODevice::ReadOnly));
            EXPECT_EQ(f.read(5), QByteArray("PGDMP")) << "pg_dump custom format";
        }
    }
}

TEST_P(SchemaTest, a_database_from_a_newer_program_is_refused_and_left_alone) {
    const Database db = openMigrated();
    db.exec("INSERT INTO schema_migrations (version, description, applied_at) VALUES (?, 'future', ?)",
            {latestSchemaVersion() + 1, nowUtcText()});
    try {
        migrate(db);
        FAIL() << "expected DatabaseError";
    } catch (const DatabaseError& e) {
        EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos) << e.what();
    }
    EXPECT_EQ(schemaVersion(db), latestSchemaVersion() + 1);
}

/// The rows seed(1) and seed(2) wrote, read with version-2 SQL.
void expectVersion2Rows(const Database& db) {
    EXPECT_EQ(count(db, "users"), 1);
    EXPECT_EQ(count(db, "patients"), 2);
    EXPECT_EQ(count(db, "sessions"), 1);
    EXPECT_EQ(count(db, "trials"), 1);
    EXPECT_EQ(count(db, "calibrations"), 1);
    EXPECT_EQ(db.scalar("SELECT family_name FROM patients WHERE id = 1").toString(), QStringLiteral("O'Brien"));
}

bool tableExists(const Database& db, const char* table) {
    const QString sql = db.engine() == Engine::Sqlite
                            ? QStringLiteral("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = ?")
                            : QStringLiteral("SELECT COUNT(*) FROM information_schema.tables WHERE table_schema = "
                                             "current_schema() AND table_name = ?");
    return db.scalar(sql, {QString::fromLatin1(table)}).toInt() > 0;
}

// docs/database.md: "a failed backup means no migration". The backup folder
// cannot be created (its parent is a regular file), so the backup fails:
// migrate() must throw naming the problem and leave the version-2 database
// exactly as it was (no table of migration 3, every row kept).
TEST_P(SchemaTest, a_failed_backup_means_no_migration) {
    const ConnectionSpec s = extraSpec(QStringLiteral("nobackup"));
    const Database db = Database::open(s);
    MigrationOptions to2;
    to2.targetVersion = 2;
    migrate(db, to2);
    seed(db, 1);
    seed(db, 2);
    QFile blocker(tempPath(QStringLiteral("not-a-folder")));
    ASSERT_TRUE(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    MigrationOptions latest;
    latest.backupDir = tempPath(QStringLiteral("not-a-folder/backups"));
    try {
        migrate(db, latest);
        FAIL() << "expected DatabaseError: the backup cannot be written";
    } catch (const DatabaseError& e) {
        EXPECT_NE(std::string(e.what()).find("not-a-folder"), std::string::npos) << "the error must name the target: " << e.what();
    }
    EXPECT_EQ(schemaVersion(db), 2) << "a failed backup must leave the schema version unchanged";
    EXPECT_FALSE(tableExists(db, "trial_results")) << "migration 3 ran although its backup failed";
    expectVersion2Rows(db);
}

// docs/database.md: "a failed migration leaves the old version". Migration 3
// creates trial_results, movements, joint_rom, … in one transaction; a
// pre-existing, foreign `joint_rom` table makes its third statement fail after
// two tables were already created. Both must be rolled back, the version
// stays 2 with every row, and once the obstacle is gone the migration succeeds.
TEST_P(SchemaTest, a_failed_migration_leaves_the_old_version) {
    const ConnectionSpec s = extraSpec(QStringLiteral("badmigration"));
    const Database db = Database::open(s);
    MigrationOptions to2;
    to2.targetVersion = 2;
    migrate(db, to2);
    seed(db, 1);
    seed(db, 2);
    db.exec("CREATE TABLE joint_rom (foreign_column INTEGER)");
    MigrationOptions latest;
    latest.backupDir = tempPath(QStringLiteral("backups-bad"));
    try {
        migrate(db, latest);
        FAIL() << "expected DatabaseError from migration 3";
    } catch (const DatabaseError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("migration to schema version 3"), std::string::npos) << what;
        EXPECT_NE(what.find("rolled back"), std::string::npos) << what;
    }
    EXPECT_EQ(schemaVersion(db), 2);
    EXPECT_FALSE(tableExists(db, "trial_results")) << "the failed migration's first statement was not rolled back";
    EXPECT_FALSE(tableExists(db, "movements")) << "the failed migration's second statement was not rolled back";
    expectVersion2Rows(db);
    db.exec("DROP TABLE joint_rom");
    const MigrationReport report = migrate(db, latest);
    EXPECT_EQ(report.fromVersion, 2);
    EXPECT_EQ(schemaVersion(db), latestSchemaVersion());
    expectSeededRows(db, 2);
}

bool columnExists(const Database& db, const char* table, const char* column) {
    try {
        (void)db.exec(QStringLiteral("SELECT %1 FROM %2 WHERE 1 = 0").arg(QLatin1String(column), QLatin1String(table)));
        return true;
    } catch (const DatabaseError&) {
        return false;
    }
}

// Migration 7 (active patients, per-patient compensation levels) adds four
// columns and then an index. An index of that name already there (a foreign
// one) makes the last statement fail after the four columns were added: all
// of it must be rolled back (version 6, no new column, every row), the
// backup taken before holds version 6, and the migration succeeds once the
// obstacle is gone, with the old rows active and on the global levels.
TEST_P(SchemaTest, a_failed_migration_7_rolls_back_its_columns_and_then_succeeds) {
    const ConnectionSpec s = extraSpec(QStringLiteral("bad7"));
    const Database db = Database::open(s);
    MigrationOptions to6;
    to6.targetVersion = 6;
    migrate(db, to6);
    for (int v = 1; v <= 6; ++v) seed(db, v);
    db.exec("CREATE INDEX idx_patients_active ON patients (record_number)");
    MigrationOptions latest;
    latest.backupDir = tempPath(QStringLiteral("backups-bad7"));
    try {
        migrate(db, latest);
        FAIL() << "expected DatabaseError from migration 7";
    } catch (const DatabaseError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("migration to schema version 7"), std::string::npos) << what;
        EXPECT_NE(what.find("rolled back"), std::string::npos) << what;
    }
    EXPECT_EQ(schemaVersion(db), 6);
    for (const char* column : {"active", "caution_displacement_m", "alert_displacement_m", "alert_fraction"}) {
        EXPECT_FALSE(columnExists(db, "patients", column)) << column << " survived the rolled-back migration";
    }
    EXPECT_EQ(count(db, "patients"), 2);
    const QDir backups(latest.backupDir);
    const QStringList files = backups.entryList(QDir::Files);
    ASSERT_EQ(files.size(), 1) << "one backup, taken before the failed attempt";
    EXPECT_TRUE(files[0].contains(QStringLiteral("-v6-"))) << files[0].toStdString();
    if (engine() == Engine::Sqlite) {
        const Database backup = Database::openSqlite(backups.absoluteFilePath(files[0]));
        EXPECT_EQ(schemaVersion(backup), 6);
        EXPECT_FALSE(columnExists(backup, "patients", "active"));
    }

    db.exec("DROP INDEX idx_patients_active");
    const MigrationReport report = migrate(db, latest);
    EXPECT_EQ(report.fromVersion, 6);
    EXPECT_EQ(schemaVersion(db), latestSchemaVersion());
    expectSeededRows(db, 6);
    // Version 7's own data: stored and read back through the repository.
    seed(db, 7);
    Repository repo(db, admin());
    const Patient p = repo.patient(1);
    ASSERT_TRUE(p.cautionDisplacementM && p.alertDisplacementM && p.alertFraction);
    EXPECT_DOUBLE_EQ(*p.cautionDisplacementM, 0.04);
    EXPECT_DOUBLE_EQ(*p.alertDisplacementM, 0.08);
    EXPECT_DOUBLE_EQ(*p.alertFraction, 0.3);
    EXPECT_FALSE(repo.patient(2).active);
}

TEST_P(SchemaTest, on_demand_backup_is_a_private_consistent_copy) {
    const Database db = openMigrated();
    Repository repo(db, admin());
    Patient p;
    p.recordNumber = "B-1";
    p.familyName = "Backup";
    repo.addPatient(p);
    const QString file = backupToFolder(db, tempPath("on-demand"));
    EXPECT_TRUE(QFileInfo(file).size() > 0);
    EXPECT_EQ(QFile::permissions(file) & (QFileDevice::ReadOther | QFileDevice::ReadGroup), QFileDevice::Permissions());
    EXPECT_THROW(db.backupTo(file), DatabaseError) << "an existing file is never overwritten";
    if (engine() == Engine::Sqlite) {
        const Database copy = Database::openSqlite(file);
        EXPECT_EQ(copy.scalar("SELECT family_name FROM patients WHERE record_number = ?", {"B-1"}).toString(),
                  QStringLiteral("Backup"));
        EXPECT_EQ(schemaVersion(copy), latestSchemaVersion());
    }
}

TEST_P(SchemaTest, sqlite_specific_settings_or_postgres_session_settings_hold) {
    const Database db = openMigrated();
    if (engine() == Engine::Sqlite) {
        EXPECT_EQ(db.scalar("PRAGMA journal_mode").toString(), QStringLiteral("wal"));
        EXPECT_EQ(db.scalar("PRAGMA foreign_keys").toInt(), 1);
        EXPECT_EQ(db.scalar("PRAGMA synchronous").toInt(), 2) << "FULL";
        EXPECT_EQ(db.scalar("PRAGMA secure_delete").toInt(), 1);
        EXPECT_EQ(db.scalar("PRAGMA busy_timeout").toInt(), 5000);
    } else {
        EXPECT_EQ(db.scalar("SHOW TIME ZONE").toString(), QStringLiteral("UTC"));
        EXPECT_EQ(db.scalar("SELECT current_schema()").toString(), spec().pg.schema);
    }
    // Foreign keys are enforced on both.
    EXPECT_THROW(db.exec("INSERT INTO sessions (patient_id, started_at, session_date, created_at) VALUES (999, ?, "
                         "'2026-01-01', ?)",
                         {kT0, kT0}),
                 DatabaseError);
}

ARMREHAB_ON_BOTH_ENGINES(SchemaTest);
