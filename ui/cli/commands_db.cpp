// SPDX-License-Identifier: GPL-3.0-or-later
// Command group `db`: create, migrate, back up and check the clinic database,
// add patients, register recorded sessions, export a patient (docs/database.md).
//
// Database selection, for every db command:
//   --database FILE     an SQLite file (default: db::defaultSqlitePath())
//   --pg CONNINFO       a PostgreSQL server, libpq-style "host=... port=...
//                       dbname=... user=... [password=...] [schema=...]"
//   ARMREHAB_DB_PG      environment variable with a CONNINFO, used when
//                       neither option is given. Passwords can also come from
//                       PGPASSWORD or ~/.pgpass (libpq).
#include "db/audit.h"
#include "db/database.h"
#include "db/repository.h"
#include "db/schema.h"
#include "db/session_import.h"
#include "db/users.h"
#include "ui/app_environment.h"
#include "ui/cli/command.h"

#include <QCommandLineParser>
#include <QDate>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcessEnvironment>
#include <QTextStream>

#include <cstdio>
#include <unistd.h>
#include <optional>

namespace armrehab::cli {
namespace {

const QString kPasswordVariable = QStringLiteral("ARMREHAB_PASSWORD");

struct DbOptions {
    QCommandLineOption database{QStringLiteral("database"), QStringLiteral("SQLite database FILE."),
                                QStringLiteral("FILE")};
    QCommandLineOption pg{QStringLiteral("pg"), QStringLiteral("PostgreSQL connection string (libpq key=value)."),
                          QStringLiteral("CONNINFO")};
    QCommandLineOption backupDir{QStringLiteral("backup-dir"),
                                 QStringLiteral("Folder for backups (default: beside the SQLite file, or the data "
                                                "folder for PostgreSQL)."),
                                 QStringLiteral("DIR")};

    void addTo(QCommandLineParser& parser) const { parser.addOptions({database, pg, backupDir}); }

    db::ConnectionSpec spec(const QCommandLineParser& parser, const QString& command) const {
        if (parser.isSet(database) && parser.isSet(pg)) {
            throw UsageError((command + QStringLiteral(": expected --database or --pg, got both")).toStdString());
        }
        if (parser.isSet(pg)) return db::ConnectionSpec::postgres(db::PgParams::parse(parser.value(pg)));
        if (parser.isSet(database)) {
            if (parser.value(database).isEmpty()) {
                throw UsageError((command + QStringLiteral(": --database expects a file name")).toStdString());
            }
            return db::ConnectionSpec::sqlite(parser.value(database));
        }
        const QString env = qEnvironmentVariable("ARMREHAB_DB_PG");
        if (!env.isEmpty()) return db::ConnectionSpec::postgres(db::PgParams::parse(env));
        return db::ConnectionSpec::sqlite(db::defaultSqlitePath());
    }

    db::MigrationOptions migration(const QCommandLineParser& parser) const {
        db::MigrationOptions m;
        if (parser.isSet(backupDir)) m.backupDir = parser.value(backupDir);
        return m;
    }
};

QString describe(const db::ConnectionSpec& spec) {
    return spec.engine == db::Engine::Sqlite ? spec.sqlitePath : spec.pg.describe();
}

db::Actor cliActor() {
    QString user = qEnvironmentVariable("USER");
    if (user.isEmpty()) user = qEnvironmentVariable("LOGNAME", QStringLiteral("unknown"));
    return db::Actor::tool(user);
}

/// One line of standard input (null at its end). One stream for the whole
/// process: a second QTextStream would miss what the first one buffered.
/// After a prompt answered from a pipe (no echo of the typed line) the output
/// still ends its line.
QString readStdinLine(CliIo& io) {
    static QTextStream in(stdin);
    const QString line = in.readLine();
    if (::isatty(STDIN_FILENO) == 0) io.err << '\n' << Qt::flush;
    return line;
}

/// The password of `username`: $ARMREHAB_PASSWORD, else one line of standard input.
QString readPassword(const QString& username, CliIo& io) {
    const QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    if (env.contains(kPasswordVariable)) return env.value(kPasswordVariable);
    io.err << "Password for " << username << ": " << Qt::flush;
    const QString line = readStdinLine(io);
    if (line.isNull()) {
        throw RunError(QStringLiteral("no password for %1: expected %2 or a line on standard input, got none")
                           .arg(username, kPasswordVariable)
                           .toStdString());
    }
    return line;
}

void reportMigration(const db::MigrationReport& r, CliIo& io) {
    if (r.fromVersion == r.toVersion) {
        io.out << "schema version " << r.toVersion << " (up to date)\n";
        return;
    }
    io.out << "schema version " << r.fromVersion << " -> " << r.toVersion << '\n';
    if (!r.backupFile.isEmpty()) io.out << "backup before migrating: " << r.backupFile << '\n';
}

// --- option tables (one per command: parsed by run(), printed by help/man/completion) --

QCommandLineOption userOption(const QString& what) {
    return {QStringLiteral("user"),
            QStringLiteral("Administrator account that %1 (password from ARMREHAB_PASSWORD or standard input).")
                .arg(what),
            QStringLiteral("NAME")};
}

QCommandLineOption yesOption(const QString& instead) {
    return {QStringLiteral("yes"), QStringLiteral("Do not ask; without it the command asks to type %1.").arg(instead)};
}

struct InitOptions : DbOptions {
    QCommandLineOption admin{QStringLiteral("admin"),
                             QStringLiteral("Create the first administrator account NAME (password from "
                                            "ARMREHAB_PASSWORD or standard input)."),
                             QStringLiteral("NAME")};
    QCommandLineOption adminName{QStringLiteral("admin-display-name"),
                                 QStringLiteral("Display name of that administrator."), QStringLiteral("TEXT")};
    OptionTable table() const { return {{database, pg, backupDir, admin, adminName}}; }
};

struct SelectOptions : DbOptions {
    OptionTable table() const { return {{database, pg, backupDir}}; }
};

struct BackupOptions : DbOptions {
    QCommandLineOption out{QStringLiteral("out"), QStringLiteral("Write the backup to FILE (must not exist)."),
                           QStringLiteral("FILE")};
    OptionTable table() const { return {{database, pg, backupDir, out}}; }
};

struct AddPatientOptions : DbOptions {
    QCommandLineOption family{QStringLiteral("family-name"), QStringLiteral("Family name (required)."),
                              QStringLiteral("TEXT")};
    QCommandLineOption given{QStringLiteral("given-name"), QStringLiteral("Given name."), QStringLiteral("TEXT")};
    QCommandLineOption dob{QStringLiteral("dob"), QStringLiteral("Date of birth."), QStringLiteral("YYYY-MM-DD")};
    QCommandLineOption sex{QStringLiteral("sex"), QStringLiteral("Sex."), QStringLiteral("SEX")};
    QCommandLineOption affected{QStringLiteral("affected-side"), QStringLiteral("Affected side."),
                                QStringLiteral("SIDE")};
    QCommandLineOption dominant{QStringLiteral("dominant-side"), QStringLiteral("Dominant side."),
                                QStringLiteral("SIDE")};
    QCommandLineOption diagnosis{QStringLiteral("diagnosis"), QStringLiteral("Diagnosis."), QStringLiteral("TEXT")};
    QCommandLineOption onset{QStringLiteral("onset"), QStringLiteral("Onset date."), QStringLiteral("YYYY-MM-DD")};
    QCommandLineOption upperArm{QStringLiteral("upper-arm-m"), QStringLiteral("Upper-arm length, metres."),
                                QStringLiteral("M")};
    QCommandLineOption forearm{QStringLiteral("forearm-m"), QStringLiteral("Forearm length, metres."),
                               QStringLiteral("M")};
    OptionTable table() const {
        return {{database, pg, backupDir, family, given, dob, sex, affected, dominant, diagnosis, onset, upperArm,
                 forearm},
                {{QStringLiteral("RECORD_NUMBER"), QStringLiteral("The clinic's record number of the patient.")}},
                {{QStringLiteral("sex"), {"female", "male", "other", "unknown"}},
                 {QStringLiteral("affected-side"), {"left", "right", "both", "none", "unknown"}},
                 {QStringLiteral("dominant-side"), {"left", "right", "ambidextrous", "unknown"}}}};
    }
};

struct ImportSessionOptions : DbOptions {
    QCommandLineOption patient{QStringLiteral("patient"), QStringLiteral("Record number of the patient."),
                               QStringLiteral("ID")};
    QCommandLineOption restraint{QStringLiteral("trunk-restraint"),
                                 QStringLiteral("Whether the trunk was restrained (default: meta.json's "
                                                "trunk_restraint, else no)."),
                                 QStringLiteral("yes|no")};
    QCommandLineOption therapist{QStringLiteral("therapist"), QStringLiteral("User name of the therapist."),
                                 QStringLiteral("USER")};
    OptionTable table() const {
        return {{database, pg, backupDir, patient, restraint, therapist},
                {{QStringLiteral("SESSION_DIR"), QStringLiteral("A recorded session folder (with rom.json to "
                                                                "import its results).")}},
                {{QStringLiteral("trunk-restraint"), {"yes", "no"}}}};
    }
};

struct ExportPatientOptions : DbOptions {
    QCommandLineOption out{QStringLiteral("out"), QStringLiteral("Empty or new folder for the export."),
                           QStringLiteral("DIR")};
    QCommandLineOption user = userOption(QStringLiteral("exports"));
    OptionTable table() const {
        return {{database, pg, backupDir, out, user},
                {{QStringLiteral("RECORD_NUMBER"), QStringLiteral("Record number of the patient.")}}};
    }
};

struct EraseOptions : DbOptions {
    QCommandLineOption user = userOption(QStringLiteral("erases"));
    QCommandLineOption keep{QStringLiteral("keep-recordings"),
                            QStringLiteral("Keep the patient's recording folders on disk (deleted by default).")};
    QCommandLineOption yes = yesOption(QStringLiteral("the record number"));
    OptionTable table() const {
        return {{database, pg, backupDir, user, keep, yes},
                {{QStringLiteral("RECORD_NUMBER"), QStringLiteral("Record number of the patient to erase.")}}};
    }
};

struct RestoreOptions : DbOptions {
    QCommandLineOption user = userOption(QStringLiteral("restores (an account of the backup)"));
    QCommandLineOption yes = yesOption(QStringLiteral("'restore'"));
    OptionTable table() const {
        return {{database, pg, user, yes},
                {{QStringLiteral("BACKUP_FILE"), QStringLiteral("A backup written by 'db backup' or before a "
                                                                "migration.")}}};
    }
};

/// Asks to type `expected` on standard input unless `yes`. The prompt goes to
/// stderr; anything else typed cancels (exit 1, nothing changed).
void confirm(bool yes, const QString& question, const QString& expected, const QString& command, CliIo& io) {
    if (yes) return;
    io.err << question << "\nType '" << expected << "' to go on: " << Qt::flush;
    const QString line = readStdinLine(io);
    if (line.isNull() || line.trimmed() != expected) {
        throw RunError(QStringLiteral("%1: not confirmed (expected '%2', got '%3'); nothing was changed")
                           .arg(command, expected, line.isNull() ? QStringLiteral("end of input") : line.trimmed())
                           .toStdString());
    }
}

/// Logs in an administrator for `command`. @throws RunError for a wrong
/// password or a therapist account.
db::Actor administrator(const db::Database& database, const QString& user, const QString& command, CliIo& io) {
    db::UserStore users(database);
    const db::Actor actor = users.authenticate(user, readPassword(user, io));
    if (!actor.isAdministrator()) {
        throw RunError(QStringLiteral("%1: '%2' is not an administrator; expected an administrator account")
                           .arg(command, user)
                           .toStdString());
    }
    return actor;
}

// --- commands ------------------------------------------------------------------------

int runInit(const QStringList& args, CliIo& io) {
    const QString name = QStringLiteral("db init");
    QCommandLineParser parser;
    InitOptions db;
    db.table().addTo(parser);
    parseOrThrow(parser, name, args, 0, 0);
    const db::ConnectionSpec spec = db.spec(parser, name);
    db::MigrationReport report;
    const db::Database database = db::openClinicDatabase(spec, db.migration(parser), &report);
    io.out << "database: " << describe(spec) << '\n';
    reportMigration(report, io);
    if (parser.isSet(db.admin)) {
        db::UserStore users(database);
        if (users.userCount() > 0) {
            throw RunError(QStringLiteral("%1 already has user accounts; add more from the application as an "
                                          "administrator")
                               .arg(describe(spec))
                               .toStdString());
        }
        const QString user = parser.value(db.admin);
        const QString display = parser.isSet(db.adminName) ? parser.value(db.adminName) : user;
        const qint64 id = users.createUser(std::nullopt, user, display, db::Role::Administrator, readPassword(user, io));
        io.out << "administrator '" << user << "' created (user id " << id << ")\n";
    }
    return 0;
}

int runMigrate(const QStringList& args, CliIo& io) {
    const QString name = QStringLiteral("db migrate");
    QCommandLineParser parser;
    SelectOptions db;
    db.table().addTo(parser);
    parseOrThrow(parser, name, args, 0, 0);
    const db::ConnectionSpec spec = db.spec(parser, name);
    const db::Database database = db::Database::open(spec);
    io.out << "database: " << describe(spec) << '\n';
    reportMigration(db::migrate(database, db.migration(parser)), io);
    return 0;
}

int runBackup(const QStringList& args, CliIo& io) {
    const QString name = QStringLiteral("db backup");
    QCommandLineParser parser;
    BackupOptions db;
    db.table().addTo(parser);
    parseOrThrow(parser, name, args, 0, 0);
    const db::ConnectionSpec spec = db.spec(parser, name);
    if (spec.engine == db::Engine::Sqlite && !QFileInfo::exists(spec.sqlitePath)) {
        throw RunError(QStringLiteral("%1: no such database").arg(spec.sqlitePath).toStdString());
    }
    const db::Database database = db::Database::open(spec);
    QString file;
    if (parser.isSet(db.out)) {
        file = parser.value(db.out);
        database.backupTo(file);
    } else {
        file = db::backupToFolder(database, parser.isSet(db.backupDir) ? parser.value(db.backupDir)
                                                                       : db::defaultBackupDir(database));
    }
    io.out << "backup written: " << QFileInfo(file).absoluteFilePath() << '\n';
    return 0;
}

int runCheck(const QStringList& args, CliIo& io) {
    const QString name = QStringLiteral("db check");
    QCommandLineParser parser;
    SelectOptions db;
    db.table().addTo(parser);
    parseOrThrow(parser, name, args, 0, 0);
    const db::ConnectionSpec spec = db.spec(parser, name);
    if (spec.engine == db::Engine::Sqlite && !QFileInfo::exists(spec.sqlitePath)) {
        throw RunError(QStringLiteral("%1: no such database").arg(spec.sqlitePath).toStdString());
    }
    const db::Database database = db::Database::open(spec);
    const QStringList problems = database.integrityProblems();
    const int version = db::schemaVersion(database);
    io.out << "database: " << describe(spec) << '\n'
           << "schema version " << version << " (this program: " << db::latestSchemaVersion() << ")\n";
    for (const QString& p : problems) io.err << "problem: " << p << '\n';
    if (!problems.isEmpty()) {
        throw RunError(QStringLiteral("%1: %2 integrity problem(s); restore from a backup")
                           .arg(describe(spec))
                           .arg(problems.size())
                           .toStdString());
    }
    if (version != db::latestSchemaVersion()) {
        throw RunError(QStringLiteral("%1: schema version %2, expected %3; run 'armrehab-cli db migrate'")
                           .arg(describe(spec))
                           .arg(version)
                           .arg(db::latestSchemaVersion())
                           .toStdString());
    }
    io.out << "integrity: ok\n";
    return 0;
}

int runAddPatient(const QStringList& args, CliIo& io) {
    const QString name = QStringLiteral("db add-patient");
    QCommandLineParser parser;
    AddPatientOptions db;
    db.table().addTo(parser);
    parseOrThrow(parser, name, args, 1, 1);
    if (!parser.isSet(db.family)) throw UsageError((name + QStringLiteral(": expected --family-name")).toStdString());
    db::Patient p;
    p.recordNumber = parser.positionalArguments().at(0);
    p.familyName = parser.value(db.family);
    p.givenName = parser.value(db.given);
    auto date = [&](const QCommandLineOption& o, const char* what) {
        if (!parser.isSet(o)) return QDate();
        const QDate d = QDate::fromString(parser.value(o), Qt::ISODate);
        if (!d.isValid()) {
            throw UsageError(
                QStringLiteral("%1: %2: expected YYYY-MM-DD, got '%3'").arg(name, QLatin1String(what), parser.value(o)).toStdString());
        }
        return d;
    };
    auto metres = [&](const QCommandLineOption& o, const char* what) -> std::optional<double> {
        if (!parser.isSet(o)) return std::nullopt;
        bool ok = false;
        const double v = parser.value(o).toDouble(&ok);
        if (!ok) {
            throw UsageError(
                QStringLiteral("%1: %2: expected metres, got '%3'").arg(name, QLatin1String(what), parser.value(o)).toStdString());
        }
        return v;
    };
    p.dateOfBirth = date(db.dob, "--dob");
    p.onsetDate = date(db.onset, "--onset");
    if (parser.isSet(db.sex)) p.sex = parser.value(db.sex);
    if (parser.isSet(db.affected)) p.affectedSide = parser.value(db.affected);
    if (parser.isSet(db.dominant)) p.dominantSide = parser.value(db.dominant);
    p.diagnosis = parser.value(db.diagnosis);
    p.upperArmLengthM = metres(db.upperArm, "--upper-arm-m");
    p.forearmLengthM = metres(db.forearm, "--forearm-m");
    const db::ConnectionSpec spec = db.spec(parser, name);
    const db::Database database = db::openClinicDatabase(spec, db.migration(parser));
    db::Repository repo(database, cliActor());
    const qint64 id = repo.addPatient(p);
    io.out << "patient " << p.recordNumber << " added (id " << id << ")\n";
    return 0;
}

int runImportSession(const QStringList& args, CliIo& io) {
    const QString name = QStringLiteral("db import-session");
    QCommandLineParser parser;
    ImportSessionOptions db;
    db.table().addTo(parser);
    parseOrThrow(parser, name, args, 1, 1);
    if (!parser.isSet(db.patient)) throw UsageError((name + QStringLiteral(": expected --patient ID")).toStdString());
    db::SessionImportOptions options;
    if (parser.isSet(db.restraint)) {
        const QString v = parser.value(db.restraint);
        if (v != QLatin1String("yes") && v != QLatin1String("no")) {
            throw UsageError((name + QStringLiteral(": --trunk-restraint: expected yes or no, got '%1'").arg(v)).toStdString());
        }
        options.trunkRestraint = v == QLatin1String("yes");
    }
    const db::ConnectionSpec spec = db.spec(parser, name);
    const db::Database database = db::openClinicDatabase(spec, db.migration(parser));
    if (parser.isSet(db.therapist)) {
        const auto user = db::UserStore(database).findUser(parser.value(db.therapist));
        if (!user) {
            throw RunError(QStringLiteral("no user named '%1'").arg(parser.value(db.therapist)).toStdString());
        }
        options.therapistId = user->id;
    }
    db::Repository repo(database, cliActor());
    const db::SessionImportResult r =
        db::importSessionFolder(repo, parser.positionalArguments().at(0), parser.value(db.patient), options);
    io.out << "session " << r.sessionId << " registered for patient " << parser.value(db.patient) << " (trial "
           << r.trialId << ")\n";
    if (r.resultsImported) {
        io.out << "results imported from " << r.resultsFile << '\n';
    } else {
        io.out << "no results file (" << options.resultsFileName << "): registered without results; run "
               << "'armrehab-cli rom SESSION_DIR > SESSION_DIR/" << options.resultsFileName
               << "' and import again to add them\n";
    }
    return 0;
}

int runExportPatient(const QStringList& args, CliIo& io) {
    const QString name = QStringLiteral("db export-patient");
    QCommandLineParser parser;
    ExportPatientOptions db;
    db.table().addTo(parser);
    parseOrThrow(parser, name, args, 1, 1);
    if (!parser.isSet(db.out)) throw UsageError((name + QStringLiteral(": expected --out DIR")).toStdString());
    if (!parser.isSet(db.user)) {
        throw UsageError((name + QStringLiteral(": expected --user NAME of an administrator")).toStdString());
    }
    const db::ConnectionSpec spec = db.spec(parser, name);
    const db::Database database = db::openClinicDatabase(spec, db.migration(parser));
    db::UserStore users(database);
    const db::Actor actor = users.authenticate(parser.value(db.user), readPassword(parser.value(db.user), io));
    db::Repository repo(database, actor);
    const QString record = parser.positionalArguments().at(0);
    const auto patient = repo.findPatientByRecordNumber(record);
    if (!patient) throw RunError(QStringLiteral("no patient with record number '%1'").arg(record).toStdString());
    const db::ExportReport report = repo.exportPatient(patient->id, parser.value(db.out));
    // Copied recordings keep their source's mode: the export is health data, owner-only.
    ui::makeTreePrivate(parser.value(db.out));
    io.out << "exported " << report.jsonFile << '\n';
    for (const QString& r : report.copiedRecordings) io.out << "recording copied: " << r << '\n';
    for (const QString& r : report.missingRecordings) io.err << "warning: recording folder not found: " << r << '\n';
    return 0;
}

int runErasePatient(const QStringList& args, CliIo& io) {
    const QString name = QStringLiteral("db erase-patient");
    QCommandLineParser parser;
    EraseOptions db;
    db.table().addTo(parser);
    parseOrThrow(parser, name, args, 1, 1);
    if (!parser.isSet(db.user)) {
        throw UsageError((name + QStringLiteral(": expected --user NAME of an administrator")).toStdString());
    }
    const db::ConnectionSpec spec = db.spec(parser, name);
    if (spec.engine == db::Engine::Sqlite && !QFileInfo::exists(spec.sqlitePath)) {
        throw RunError(QStringLiteral("%1: no such database").arg(spec.sqlitePath).toStdString());
    }
    const db::Database database = db::openClinicDatabase(spec, db.migration(parser));
    const db::Actor actor = administrator(database, parser.value(db.user), name, io);
    db::Repository repo(database, actor);
    const QString record = parser.positionalArguments().at(0);
    const auto patient = repo.findPatientByRecordNumber(record);
    if (!patient) throw RunError(QStringLiteral("no patient with record number '%1'").arg(record).toStdString());
    const auto sessions = repo.sessionHistory(patient->id);
    const bool keep = parser.isSet(db.keep);
    confirm(parser.isSet(db.yes),
            QStringLiteral("This erases patient %1 and %2 session(s)%3 from %4 for good (older backups keep them).")
                .arg(record)
                .arg(sessions.size())
                .arg(keep ? QStringLiteral(" (recording folders kept)") : QStringLiteral(" with their recordings"))
                .arg(describe(spec)),
            record, name, io);
    const db::EraseReport report = repo.erasePatient(patient->id, !keep);
    io.out << "patient " << record << " erased: " << report.sessionsDeleted << " session(s)";
    if (!keep) io.out << ", " << report.recordingsDeleted.size() << " recording folder(s) deleted";
    io.out << '\n';
    for (const QString& r : report.recordingsMissing) io.err << "warning: recording folder not found: " << r << '\n';
    return 0;
}

/// Moves `file` and its -wal/-shm companions to `aside` (+ the same suffixes).
void moveAside(const QString& file, const QString& aside) {
    for (const QString& suffix : {QString(), QStringLiteral("-wal"), QStringLiteral("-shm")}) {
        if (!QFileInfo::exists(file + suffix)) continue;
        if (!QFile::rename(file + suffix, aside + suffix)) {
            throw RunError(QStringLiteral("cannot move %1 aside to %2; nothing was restored")
                               .arg(file + suffix, aside + suffix)
                               .toStdString());
        }
    }
}

int runRestore(const QStringList& args, CliIo& io) {
    const QString name = QStringLiteral("db restore");
    QCommandLineParser parser;
    RestoreOptions db;
    db.table().addTo(parser);
    parseOrThrow(parser, name, args, 1, 1);
    if (!parser.isSet(db.user)) {
        throw UsageError((name + QStringLiteral(": expected --user NAME of an administrator")).toStdString());
    }
    const db::ConnectionSpec spec = db.spec(parser, name);
    const QString backup = QFileInfo(parser.positionalArguments().first()).absoluteFilePath();
    if (spec.engine == db::Engine::Postgres) {
        throw RunError(QStringLiteral("%1: PostgreSQL backups are restored by the server's tools: "
                                      "pg_restore --clean --if-exists -d \"CONNINFO\" %2 (docs/database.md)")
                           .arg(name, backup)
                           .toStdString());
    }
    if (!QFileInfo(backup).isFile()) {
        throw RunError(QStringLiteral("%1: no such backup file").arg(backup).toStdString());
    }
    const QString target = QFileInfo(spec.sqlitePath).absoluteFilePath();
    if (backup == target) throw UsageError((name + QStringLiteral(": the backup is the database itself")).toStdString());
    QDir().mkpath(QFileInfo(target).absolutePath());
    // Work on a copy next to the target: the backup itself is never changed,
    // and the final step is one rename on the same file system.
    const QString stamp = QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz"));
    const QString staged = target + QStringLiteral(".restoring-") + stamp;
    if (!QFile::copy(backup, staged)) {
        throw RunError(QStringLiteral("cannot copy %1 to %2; nothing was restored").arg(backup, staged).toStdString());
    }
    QFile::setPermissions(staged, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    auto discardStaged = [&] {
        for (const QString& suffix : {QString(), QStringLiteral("-wal"), QStringLiteral("-shm")}) QFile::remove(staged + suffix);
    };
    try {
        int patients = 0;
        {
            std::optional<db::Database> opened;
            try {
                opened.emplace(db::Database::openSqlite(staged));  // quick_check must pass
            } catch (const db::DatabaseError& e) {
                throw RunError(QStringLiteral("%1: expected a healthy ArmRehab SQLite backup, got: %2")
                                   .arg(backup, QString::fromUtf8(e.what()))
                                   .toStdString());
            }
            const db::Database& copy = *opened;
            const QStringList problems = copy.integrityProblems();
            if (!problems.isEmpty()) {
                throw RunError(QStringLiteral("%1: %2 integrity problem(s) (%3); expected a healthy backup")
                                   .arg(backup)
                                   .arg(problems.size())
                                   .arg(problems.first())
                                   .toStdString());
            }
            const int version = db::schemaVersion(copy);
            if (version > db::latestSchemaVersion()) {
                throw RunError(QStringLiteral("%1: schema version %2, newer than this program's %3")
                                   .arg(backup)
                                   .arg(version)
                                   .arg(db::latestSchemaVersion())
                                   .toStdString());
            }
            if (version < 1) {
                throw RunError(QStringLiteral("%1: expected an ArmRehab database backup, got a file without the "
                                              "clinic schema")
                                   .arg(backup)
                                   .toStdString());
            }
            db::MigrationOptions migration;
            migration.backupBeforeMigration = false;  // the backup file itself stays as it was
            db::migrate(copy, migration);
            // The accounts of the backup are the ones in force after the restore.
            const db::Actor actor = administrator(copy, parser.value(db.user), name, io);
            patients = copy.scalar(QStringLiteral("SELECT COUNT(*) FROM patients")).toInt();
            const bool replacing = QFileInfo::exists(target);
            confirm(parser.isSet(db.yes),
                    replacing ? QStringLiteral("This replaces %1 with the backup %2 (%3 patient(s)). The current "
                                               "database is kept as %1.before-restore-%4. Close ArmRehab on every "
                                               "workstation first.")
                                    .arg(target, backup)
                                    .arg(patients)
                                    .arg(stamp)
                              : QStringLiteral("This creates %1 from the backup %2 (%3 patient(s)).")
                                    .arg(target, backup)
                                    .arg(patients),
                    QStringLiteral("restore"), name, io);
            db::writeAudit(copy, actor, QStringLiteral("restore"), QStringLiteral("database"), std::nullopt,
                           std::nullopt,
                           QStringLiteral("from %1%2")
                               .arg(QFileInfo(backup).fileName(),
                                    replacing ? QStringLiteral("; previous database kept as %1.before-restore-%2")
                                                    .arg(QFileInfo(target).fileName(), stamp)
                                              : QString()));
            (void)copy.exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"));
        }
        if (QFileInfo::exists(target)) moveAside(target, target + QStringLiteral(".before-restore-") + stamp);
        for (const QString& suffix : {QStringLiteral("-wal"), QStringLiteral("-shm")}) QFile::remove(staged + suffix);
        if (!QFile::rename(staged, target)) {
            throw RunError(QStringLiteral("cannot move %1 to %2; the previous database is %2.before-restore-%3")
                               .arg(staged, target, stamp)
                               .toStdString());
        }
        const db::Database restored = db::Database::openSqlite(target);
        if (!restored.integrityProblems().isEmpty()) {
            throw RunError(QStringLiteral("%1: the restored database fails its integrity check").arg(target).toStdString());
        }
        io.out << "restored " << target << " from " << backup << " (" << patients << " patient(s), schema version "
               << db::schemaVersion(restored) << ")\n";
        if (QFileInfo::exists(target + QStringLiteral(".before-restore-") + stamp)) {
            io.out << "previous database kept as " << target << ".before-restore-" << stamp << '\n';
        }
    } catch (...) {
        discardStaged();
        throw;
    }
    return 0;
}

}  // namespace

std::vector<Command> dbCommands() {
    const QString select = QStringLiteral("[--database FILE | --pg CONNINFO]");
    return {
        {QStringLiteral("db init"), select + QStringLiteral(" [--admin NAME]"),
         QStringLiteral("Create or update the clinic database; optionally its first administrator."), runInit, false,
         [] { return InitOptions().table(); }},
        {QStringLiteral("db migrate"), select + QStringLiteral(" [--backup-dir DIR]"),
         QStringLiteral("Bring the schema to this version (backs up first)."), runMigrate, false,
         [] { return SelectOptions().table(); }},
        {QStringLiteral("db backup"), select + QStringLiteral(" [--out FILE | --backup-dir DIR]"),
         QStringLiteral("Online backup of the database."), runBackup, false, [] { return BackupOptions().table(); }},
        {QStringLiteral("db check"), select, QStringLiteral("Full integrity check and schema version."), runCheck, false,
         [] { return SelectOptions().table(); }},
        {QStringLiteral("db restore"), QStringLiteral("BACKUP_FILE --user ADMIN [--database FILE] [--yes]"),
         QStringLiteral("Replace the SQLite database by a backup (the current one is kept aside)."), runRestore, false,
         [] { return RestoreOptions().table(); },
         QStringLiteral("The backup must pass the integrity check; it is copied, migrated to this version and "
                        "becomes the database, while the file it replaces is renamed to "
                        "FILE.before-restore-TIME. ADMIN is an administrator of the backup. The restore is "
                        "audited. Close ArmRehab on every workstation first. PostgreSQL: pg_restore "
                        "(docs/database.md).")},
        {QStringLiteral("db add-patient"), QStringLiteral("RECORD_NUMBER --family-name TEXT [...]"),
         QStringLiteral("Add a patient."), runAddPatient, false, [] { return AddPatientOptions().table(); }},
        {QStringLiteral("db import-session"), QStringLiteral("SESSION_DIR --patient ID"),
         QStringLiteral("Register a recorded session folder and its rom.json results."), runImportSession, false,
         [] { return ImportSessionOptions().table(); }},
        {QStringLiteral("db export-patient"), QStringLiteral("RECORD_NUMBER --out DIR --user ADMIN"),
         QStringLiteral("Export one patient's data and recordings (administrator)."), runExportPatient, false,
         [] { return ExportPatientOptions().table(); }},
        {QStringLiteral("db erase-patient"), QStringLiteral("RECORD_NUMBER --user ADMIN [--keep-recordings] [--yes]"),
         QStringLiteral("Erase one patient, their sessions and recordings (administrator)."), runErasePatient, false,
         [] { return EraseOptions().table(); },
         QStringLiteral("Asks to type the record number unless --yes. The audit log keeps the name-free entries, "
                        "the erase among them; older backups still hold the patient.")},
    };
}

}  // namespace armrehab::cli
