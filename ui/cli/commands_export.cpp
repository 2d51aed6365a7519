// SPDX-License-Identifier: GPL-3.0-or-later
// `armrehab-cli export`: research exports (CSV, OpenSim .mot/.sto/.trc,
// HL7 FHIR R4) of a session folder or of a patient's stored sessions — the
// same jobs as the GUI's export dialog (ui/export/export_job.h,
// docs/exports.md).
//
//   armrehab-cli export SESSION_DIR --format F --out PATH [--patient-id ID]
//   armrehab-cli export --patient RECORD [--session ID] [--from DATE] [--to DATE]
//                       --format F --out PATH [--database FILE | --pg CONNINFO]
//   either with [--pseudonymise [--pseudonym ID]]
#include "db/database.h"
#include "db/repository.h"
#include "db/schema.h"
#include "ui/cli/command.h"
#include "ui/export/export_job.h"

#include <QDate>
#include <QFileInfo>

namespace armrehab::cli {
namespace {

struct ExportOptions {
    QCommandLineOption format{QStringLiteral("format"), QStringLiteral("Export format."), QStringLiteral("NAME")};
    QCommandLineOption out{QStringLiteral("out"),
                           QStringLiteral("Output file, or folder for csv and for a patient's OpenSim files."),
                           QStringLiteral("PATH")};
    QCommandLineOption patient{QStringLiteral("patient"),
                               QStringLiteral("Export the stored sessions of the patient with this record number."),
                               QStringLiteral("RECORD")};
    QCommandLineOption session{QStringLiteral("session"),
                               QStringLiteral("With --patient: only the stored session with this id."),
                               QStringLiteral("ID")};
    QCommandLineOption from{QStringLiteral("from"), QStringLiteral("With --patient: first day (YYYY-MM-DD)."),
                            QStringLiteral("DATE")};
    QCommandLineOption to{QStringLiteral("to"), QStringLiteral("With --patient: last day (YYYY-MM-DD)."),
                          QStringLiteral("DATE")};
    QCommandLineOption patientId{QStringLiteral("patient-id"),
                                 QStringLiteral("For a session folder: the patient's id in CSV and FHIR "
                                                "(default: unknown)."),
                                 QStringLiteral("ID")};
    QCommandLineOption pseudonymise{QStringLiteral("pseudonymise"),
                                    QStringLiteral("Leave out name, record number and birth date (year only); "
                                                   "the patient gets a pseudonym.")};
    QCommandLineOption pseudonym{QStringLiteral("pseudonym"),
                                 QStringLiteral("The pseudonym to use (default: a random one)."),
                                 QStringLiteral("ID")};
    QCommandLineOption database{QStringLiteral("database"), QStringLiteral("SQLite database FILE."),
                                QStringLiteral("FILE")};
    QCommandLineOption pg{QStringLiteral("pg"), QStringLiteral("PostgreSQL connection string (libpq key=value)."),
                          QStringLiteral("CONNINFO")};
    OptionTable table() const {
        QStringList formats;
        for (ui::ExportFormat f : ui::allExportFormats()) formats << ui::exportFormatName(f);
        return {{format, out, patient, session, from, to, patientId, pseudonymise, pseudonym, database, pg},
                {{QStringLiteral("SESSION_DIR"),
                  QStringLiteral("Recorded session folder (leave out with --patient).")}},
                {{QStringLiteral("format"), formats}}};
    }
};

QDate parseDay(const QCommandLineParser& parser, const QCommandLineOption& option) {
    if (!parser.isSet(option)) return {};
    const QString text = parser.value(option);
    const QDate d = QDate::fromString(text, Qt::ISODate);
    if (!d.isValid()) {
        throw UsageError(QStringLiteral("export: --%1: expected a date YYYY-MM-DD, got '%2'")
                             .arg(option.names().first(), text)
                             .toStdString());
    }
    return d;
}

db::Database openDatabase(const QCommandLineParser& parser, const ExportOptions& o) {
    if (parser.isSet(o.database) && parser.isSet(o.pg)) {
        throw UsageError("export: expected --database or --pg, got both");
    }
    db::ConnectionSpec spec = db::ConnectionSpec::sqlite(db::defaultSqlitePath());
    if (parser.isSet(o.pg)) {
        spec = db::ConnectionSpec::postgres(db::PgParams::parse(parser.value(o.pg)));
    } else {
        if (parser.isSet(o.database)) spec = db::ConnectionSpec::sqlite(parser.value(o.database));
        if (!QFileInfo::exists(spec.sqlitePath)) {
            throw RunError(QStringLiteral("export: %1: no such database").arg(spec.sqlitePath).toStdString());
        }
    }
    db::Database database = db::Database::open(spec);
    if (db::schemaVersion(database) != db::latestSchemaVersion()) {
        throw RunError(QStringLiteral("export: expected schema version %1, got %2 (run `armrehab-cli db migrate`)")
                           .arg(db::latestSchemaVersion())
                           .arg(db::schemaVersion(database))
                           .toStdString());
    }
    return database;
}

int runExport(const QStringList& args, CliIo& io) {
    QCommandLineParser parser;
    const ExportOptions o;
    o.table().addTo(parser);
    parseOrThrow(parser, QStringLiteral("export"), args, 0, 1);
    const bool stored = parser.isSet(o.patient);
    const QStringList positional = parser.positionalArguments();
    if (stored == !positional.isEmpty()) {
        throw UsageError(stored ? "export: expected SESSION_DIR or --patient RECORD, got both"
                                : "export: expected SESSION_DIR or --patient RECORD, got neither");
    }
    if (!parser.isSet(o.format)) throw UsageError("export: expected --format csv|mot|sto|trc|fhir, got none");
    const auto format = ui::exportFormatFromName(parser.value(o.format));
    if (!format) {
        throw UsageError(QStringLiteral("export: --format: expected csv, mot, sto, trc or fhir, got '%1'")
                             .arg(parser.value(o.format))
                             .toStdString());
    }
    if (!parser.isSet(o.out) || parser.value(o.out).isEmpty()) throw UsageError("export: expected --out PATH, got none");
    if (!stored) {
        for (const QCommandLineOption* opt : {&o.session, &o.from, &o.to, &o.database, &o.pg}) {
            if (parser.isSet(*opt)) {
                throw UsageError(QStringLiteral("export: --%1 needs --patient (it selects stored sessions)")
                                     .arg(opt->names().first())
                                     .toStdString());
            }
        }
    } else if (parser.isSet(o.patientId)) {
        throw UsageError("export: --patient-id is for a session folder; a stored patient is named by --patient");
    }
    if (parser.isSet(o.pseudonym) && !parser.isSet(o.pseudonymise)) {
        throw UsageError("export: --pseudonym needs --pseudonymise");
    }
    ui::ExportRequest request;
    request.format = *format;
    request.outPath = parser.value(o.out);
    request.pseudonymise = parser.isSet(o.pseudonymise);
    request.pseudonym = parser.value(o.pseudonym);

    ui::ExportResult result;
    try {
        if (!stored) {
            result = ui::exportSessionFolder(positional.first(), request,
                                             parser.isSet(o.patientId) ? parser.value(o.patientId)
                                                                       : QStringLiteral("unknown"));
        } else {
            const QDate from = parseDay(parser, o.from);
            const QDate to = parseDay(parser, o.to);
            if (from.isValid() && to.isValid() && from > to) {
                throw UsageError(QStringLiteral("export: expected --from on or before --to, got %1 after %2")
                                     .arg(from.toString(Qt::ISODate), to.toString(Qt::ISODate))
                                     .toStdString());
            }
            const db::Database database = openDatabase(parser, o);
            QString user = qEnvironmentVariable("USER");
            if (user.isEmpty()) user = qEnvironmentVariable("LOGNAME", QStringLiteral("unknown"));
            db::Repository repo(database, db::Actor::tool(user));
            const QString record = parser.value(o.patient);
            const auto patient = repo.findPatientByRecordNumber(record);
            if (!patient) {
                throw RunError(QStringLiteral("export: no patient with record number '%1'").arg(record).toStdString());
            }
            ui::StoredExportScope scope;
            scope.patientId = patient->id;
            scope.from = from;
            scope.to = to;
            if (parser.isSet(o.session)) {
                bool ok = false;
                const qint64 id = parser.value(o.session).toLongLong(&ok);
                if (!ok || id <= 0) {
                    throw UsageError(QStringLiteral("export: --session: expected a session id, got '%1'")
                                         .arg(parser.value(o.session))
                                         .toStdString());
                }
                scope.sessionId = id;
            }
            result = ui::exportStored(repo, scope, request);
        }
    } catch (const UsageError&) {
        throw;
    } catch (const RunError&) {
        throw;
    } catch (const std::exception& e) {
        throw RunError(std::string(e.what()));
    }
    for (const QString& w : result.warnings) io.err << "warning: " << w << '\n';
    io.out << "export: " << ui::exportFormatName(*format) << ", " << result.sessions << " session(s), " << result.rows
           << (request.format == ui::ExportFormat::Fhir ? " observation(s)" : " row(s)") << ", patient "
           << result.patientId << '\n';
    for (const QString& f : result.files) io.out << "wrote " << f << '\n';
    return 0;
}

}  // namespace

std::vector<Command> exportCommands() {
    Command c;
    c.name = QStringLiteral("export");
    c.synopsis = QStringLiteral("SESSION_DIR|--patient RECORD --format NAME --out PATH");
    c.summary = QStringLiteral("Export a session or a patient's sessions for research (CSV, OpenSim, FHIR).");
    c.description = QStringLiteral(
        "csv writes trials.csv and movements.csv into the folder PATH; mot, sto and trc write one file for a "
        "session and a folder of session files for a patient; fhir writes one FHIR R4 Bundle. "
        "docs/exports.md describes every format.");
    c.run = runExport;
    c.options = [] { return ExportOptions().table(); };
    return {c};
}

}  // namespace armrehab::cli
