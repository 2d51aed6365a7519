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
#include "db/database.h"
#include "db/repository.h"
#include "db/schema.h"
#include "db/session_import.h"
#include "db/users.h"
#include "ui/cli/command.h"

#include <QCommandLineParser>
#include <QDate>
#include <QDir>
#include <QFileInfo>
#include <QProcessEnvironment>
#include <QTextStream>

#include <cstdio>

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

/// The password of `username`: $ARMREHAB_PASSWORD, else one line of standard input.
QString readPassword(const QString& username, CliIo& io) {
    const QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    if (env.contains(kPasswordVariable)) return env.value(kPasswordVariable);
    io.err << "Password for " << username << ": " << Qt::flush;
    QTextStream in(stdin);
    const QString line = in.readLine();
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

// --- commands ------------------------------------------------------------------------

int runInit(const QStringList& args, CliIo& io) {
    const QString name = QStringLiteral("db init");
    QCommandLineParser parser;
    DbOptions db;
    db.addTo(parser);
    const QCommandLineOption admin(QStringLiteral("admin"),
                                   QStringLiteral("Create the first administrator account NAME (password from "
                                                  "ARMREHAB_PASSWORD or standard input)."),
                                   QStringLiteral("NAME"));
    const QCommandLineOption adminName(QStringLiteral("admin-display-name"),
                                       QStringLiteral("Display name of that administrator."), QStringLiteral("TEXT"));
    parser.addOptions({admin, adminName});
    parseOrThrow(parser, name, args, 0, 0);
    const db::ConnectionSpec spec = db.spec(parser, name);
    db::MigrationReport report;
    const db::Database database = db::openClinicDatabase(spec, db.migration(parser), &report);
    io.out << "database: " << describe(spec) << '\n';
    reportMigration(report, io);
    if (parser.isSet(admin)) {
        db::UserStore users(database);
        if (users.userCount() > 0) {
            throw RunError(QStringLiteral("%1 already has user accounts; add more from the application as an "
                                          "administrator")
                               .arg(describe(spec))
                               .toStdString());
        }
        const QString user = parser.value(admin);
        const QString display = parser.isSet(adminName) ? parser.value(adminName) : user;
        const qint64 id = users.createUser(std::nullopt, user, display, db::Role::Administrator, readPassword(user, io));
        io.out << "administrator '" << user << "' created (user id " << id << ")\n";
    }
    return 0;
}

int runMigrate(const QStringList& args, CliIo& io) {
    const QString name = QStringLiteral("db migrate");
    QCommandLineParser parser;
    DbOptions db;
    db.addTo(parser);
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
    DbOptions db;
    db.addTo(parser);
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("Write the backup to FILE (must not exist)."),
                                 QStringLiteral("FILE"));
    parser.addOption(out);
    parseOrThrow(parser, name, args, 0, 0);
    const db::ConnectionSpec spec = db.spec(parser, name);
    if (spec.engine == db::Engine::Sqlite && !QFileInfo::exists(spec.sqlitePath)) {
        throw RunError(QStringLiteral("%1: no such database").arg(spec.sqlitePath).toStdString());
    }
    const db::Database database = db::Database::open(spec);
    QString file;
    if (parser.isSet(out)) {
        file = parser.value(out);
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
    DbOptions db;
    db.addTo(parser);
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
    DbOptions db;
    db.addTo(parser);
    const QCommandLineOption family(QStringLiteral("family-name"), QStringLiteral("Family name (required)."),
                                    QStringLiteral("TEXT"));
    const QCommandLineOption given(QStringLiteral("given-name"), QStringLiteral("Given name."), QStringLiteral("TEXT"));
    const QCommandLineOption dob(QStringLiteral("dob"), QStringLiteral("Date of birth."), QStringLiteral("YYYY-MM-DD"));
    const QCommandLineOption sex(QStringLiteral("sex"), QStringLiteral("female, male, other, unknown."),
                                 QStringLiteral("SEX"));
    const QCommandLineOption affected(QStringLiteral("affected-side"),
                                      QStringLiteral("left, right, both, none, unknown."), QStringLiteral("SIDE"));
    const QCommandLineOption dominant(QStringLiteral("dominant-side"),
                                      QStringLiteral("left, right, ambidextrous, unknown."), QStringLiteral("SIDE"));
    const QCommandLineOption diagnosis(QStringLiteral("diagnosis"), QStringLiteral("Diagnosis."), QStringLiteral("TEXT"));
    const QCommandLineOption onset(QStringLiteral("onset"), QStringLiteral("Onset date."), QStringLiteral("YYYY-MM-DD"));
    const QCommandLineOption upperArm(QStringLiteral("upper-arm-m"), QStringLiteral("Upper-arm length, metres."),
                                      QStringLiteral("M"));
    const QCommandLineOption forearm(QStringLiteral("forearm-m"), QStringLiteral("Forearm length, metres."),
                                     QStringLiteral("M"));
    parser.addOptions({family, given, dob, sex, affected, dominant, diagnosis, onset, upperArm, forearm});
    parseOrThrow(parser, name, args, 1, 1);
    if (!parser.isSet(family)) throw UsageError((name + QStringLiteral(": expected --family-name")).toStdString());
    db::Patient p;
    p.recordNumber = parser.positionalArguments().at(0);
    p.familyName = parser.value(family);
    p.givenName = parser.value(given);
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
    p.dateOfBirth = date(dob, "--dob");
    p.onsetDate = date(onset, "--onset");
    if (parser.isSet(sex)) p.sex = parser.value(sex);
    if (parser.isSet(affected)) p.affectedSide = parser.value(affected);
    if (parser.isSet(dominant)) p.dominantSide = parser.value(dominant);
    p.diagnosis = parser.value(diagnosis);
    p.upperArmLengthM = metres(upperArm, "--upper-arm-m");
    p.forearmLengthM = metres(forearm, "--forearm-m");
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
    DbOptions db;
    db.addTo(parser);
    const QCommandLineOption patient(QStringLiteral("patient"), QStringLiteral("Record number of the patient."),
                                     QStringLiteral("ID"));
    const QCommandLineOption restraint(QStringLiteral("trunk-restraint"),
                                       QStringLiteral("yes or no (default: meta.json's trunk_restraint, else no)."),
                                       QStringLiteral("yes|no"));
    const QCommandLineOption therapist(QStringLiteral("therapist"), QStringLiteral("User name of the therapist."),
                                       QStringLiteral("USER"));
    parser.addOptions({patient, restraint, therapist});
    parseOrThrow(parser, name, args, 1, 1);
    if (!parser.isSet(patient)) throw UsageError((name + QStringLiteral(": expected --patient ID")).toStdString());
    db::SessionImportOptions options;
    if (parser.isSet(restraint)) {
        const QString v = parser.value(restraint);
        if (v != QLatin1String("yes") && v != QLatin1String("no")) {
            throw UsageError((name + QStringLiteral(": --trunk-restraint: expected yes or no, got '%1'").arg(v)).toStdString());
        }
        options.trunkRestraint = v == QLatin1String("yes");
    }
    const db::ConnectionSpec spec = db.spec(parser, name);
    const db::Database database = db::openClinicDatabase(spec, db.migration(parser));
    if (parser.isSet(therapist)) {
        const auto user = db::UserStore(database).findUser(parser.value(therapist));
        if (!user) {
            throw RunError(QStringLiteral("no user named '%1'").arg(parser.value(therapist)).toStdString());
        }
        options.therapistId = user->id;
    }
    db::Repository repo(database, cliActor());
    const db::SessionImportResult r =
        db::importSessionFolder(repo, parser.positionalArguments().at(0), parser.value(patient), options);
    io.out << "session " << r.sessionId << " registered for patient " << parser.value(patient) << " (trial "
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
    DbOptions db;
    db.addTo(parser);
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("Empty or new folder for the export."),
                                 QStringLiteral("DIR"));
    const QCommandLineOption user(QStringLiteral("user"),
                                  QStringLiteral("Administrator account (password from ARMREHAB_PASSWORD or "
                                                 "standard input)."),
                                  QStringLiteral("NAME"));
    parser.addOptions({out, user});
    parseOrThrow(parser, name, args, 1, 1);
    if (!parser.isSet(out)) throw UsageError((name + QStringLiteral(": expected --out DIR")).toStdString());
    if (!parser.isSet(user)) {
        throw UsageError((name + QStringLiteral(": expected --user NAME of an administrator")).toStdString());
    }
    const db::ConnectionSpec spec = db.spec(parser, name);
    const db::Database database = db::openClinicDatabase(spec, db.migration(parser));
    db::UserStore users(database);
    const db::Actor actor = users.authenticate(parser.value(user), readPassword(parser.value(user), io));
    db::Repository repo(database, actor);
    const QString record = parser.positionalArguments().at(0);
    const auto patient = repo.findPatientByRecordNumber(record);
    if (!patient) throw RunError(QStringLiteral("no patient with record number '%1'").arg(record).toStdString());
    const db::ExportReport report = repo.exportPatient(patient->id, parser.value(out));
    io.out << "exported " << report.jsonFile << '\n';
    for (const QString& r : report.copiedRecordings) io.out << "recording copied: " << r << '\n';
    for (const QString& r : report.missingRecordings) io.err << "warning: recording folder not found: " << r << '\n';
    return 0;
}

}  // namespace

std::vector<Command> dbCommands() {
    const QString select = QStringLiteral("[--database FILE | --pg CONNINFO]");
    return {
        {QStringLiteral("db init"), select + QStringLiteral(" [--admin NAME]"),
         QStringLiteral("Create or update the clinic database; optionally its first administrator"), runInit},
        {QStringLiteral("db migrate"), select + QStringLiteral(" [--backup-dir DIR]"),
         QStringLiteral("Bring the schema to this version (backs up first)"), runMigrate},
        {QStringLiteral("db backup"), select + QStringLiteral(" [--out FILE | --backup-dir DIR]"),
         QStringLiteral("Online backup of the database"), runBackup},
        {QStringLiteral("db check"), select, QStringLiteral("Full integrity check and schema version"), runCheck},
        {QStringLiteral("db add-patient"), QStringLiteral("RECORD_NUMBER --family-name TEXT [...]"),
         QStringLiteral("Add a patient"), runAddPatient},
        {QStringLiteral("db import-session"), QStringLiteral("SESSION_DIR --patient ID"),
         QStringLiteral("Register a recorded session folder and its rom.json results"), runImportSession},
        {QStringLiteral("db export-patient"), QStringLiteral("ID --out DIR --user ADMIN"),
         QStringLiteral("Export one patient's data and recordings (administrator)"), runExportPatient},
    };
}

}  // namespace armrehab::cli
