// SPDX-License-Identifier: GPL-3.0-or-later
// `armrehab-cli report`: the printed progress report (PDF), from the same
// renderer as the GUI's print preview (ui/report/report_renderer.h).
//
//   armrehab-cli report PATIENT --from DATE --to DATE --out FILE.pdf
//                [--language en|es] [--page a4|letter] [--clinic NAME]
//                [--notes TEXT] [--database FILE | --pg CONNINFO]
#include "ui/cli/command.h"

#include "db/database.h"
#include "db/repository.h"
#include "db/schema.h"
#include "ui/app_environment.h"
#include "ui/history/progress_data.h"
#include "ui/report/report_renderer.h"

#include <QCoreApplication>
#include <QDate>
#include <QFileInfo>

namespace armrehab::cli {
namespace {

struct ReportOptions {
    QCommandLineOption from{QStringLiteral("from"), QStringLiteral("First day of the period (YYYY-MM-DD; default: the first session)."),
                            QStringLiteral("DATE")};
    QCommandLineOption to{QStringLiteral("to"), QStringLiteral("Last day of the period (YYYY-MM-DD; default: the last session)."),
                          QStringLiteral("DATE")};
    QCommandLineOption out{QStringLiteral("out"), QStringLiteral("The PDF file to write."), QStringLiteral("FILE.pdf")};
    QCommandLineOption language{QStringLiteral("language"),
                                QStringLiteral("Language of texts, dates and numbers (default: en)."),
                                QStringLiteral("LANG")};
    QCommandLineOption page{QStringLiteral("page"), QStringLiteral("Paper size (default: a4)."), QStringLiteral("SIZE")};
    QCommandLineOption clinic{QStringLiteral("clinic"), QStringLiteral("Clinic name printed in the header."),
                              QStringLiteral("NAME")};
    QCommandLineOption notes{QStringLiteral("notes"), QStringLiteral("The therapist's notes printed above the signature."),
                             QStringLiteral("TEXT")};
    QCommandLineOption database{QStringLiteral("database"), QStringLiteral("SQLite database FILE."),
                                QStringLiteral("FILE")};
    QCommandLineOption pg{QStringLiteral("pg"), QStringLiteral("PostgreSQL connection string (libpq key=value)."),
                          QStringLiteral("CONNINFO")};

    OptionTable table() const {
        return {{from, to, out, language, page, clinic, notes, database, pg},
                {{QStringLiteral("PATIENT"), QStringLiteral("The patient's record number.")}},
                {{QStringLiteral("language"), {QStringLiteral("en"), QStringLiteral("es")}},
                 {QStringLiteral("page"), {QStringLiteral("a4"), QStringLiteral("letter")}}}};
    }
};

QDate parseDay(const QCommandLineParser& parser, const QCommandLineOption& option) {
    if (!parser.isSet(option)) return {};
    const QString text = parser.value(option);
    const QDate d = QDate::fromString(text, Qt::ISODate);
    if (!d.isValid()) {
        throw UsageError(QStringLiteral("report: --%1: expected a date YYYY-MM-DD, got '%2'")
                             .arg(option.names().first(), text)
                             .toStdString());
    }
    return d;
}

int runReport(const QStringList& args, CliIo& io) {
    QCommandLineParser parser;
    const ReportOptions o;
    o.table().addTo(parser);
    parseOrThrow(parser, QStringLiteral("report"), args, 1, 1);
    const QString record = parser.positionalArguments().first();
    if (!parser.isSet(o.out) || parser.value(o.out).isEmpty())
        throw UsageError("report: expected --out FILE.pdf, got none");
    const QDate from = parseDay(parser, o.from);
    const QDate to = parseDay(parser, o.to);
    if (from.isValid() && to.isValid() && from > to) {
        throw UsageError(QStringLiteral("report: expected --from on or before --to, got %1 after %2")
                             .arg(from.toString(Qt::ISODate), to.toString(Qt::ISODate))
                             .toStdString());
    }
    const QString language = parser.isSet(o.language) ? parser.value(o.language) : QStringLiteral("en");
    if (language != QLatin1String("en") && language != QLatin1String("es"))
        throw UsageError(QStringLiteral("report: --language: expected en or es, got '%1'").arg(language).toStdString());
    QPageSize pageSize(QPageSize::A4);
    try {
        if (parser.isSet(o.page)) pageSize = ui::reportPageSize(parser.value(o.page));
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("report: --page: ") + e.what());
    }
    if (parser.isSet(o.database) && parser.isSet(o.pg))
        throw UsageError("report: expected --database or --pg, got both");

    db::ConnectionSpec spec = db::ConnectionSpec::sqlite(db::defaultSqlitePath());
    if (parser.isSet(o.pg)) {
        spec = db::ConnectionSpec::postgres(db::PgParams::parse(parser.value(o.pg)));
    } else {
        if (parser.isSet(o.database)) spec = db::ConnectionSpec::sqlite(parser.value(o.database));
        if (!QFileInfo::exists(spec.sqlitePath))
            throw RunError(QStringLiteral("%1: no such database").arg(spec.sqlitePath).toStdString());
    }
    const db::Database database = db::Database::open(spec);
    if (db::schemaVersion(database) != db::latestSchemaVersion()) {
        throw RunError(QStringLiteral("report: expected schema version %1, got %2 (run `armrehab-cli db migrate`)")
                           .arg(db::latestSchemaVersion())
                           .arg(db::schemaVersion(database))
                           .toStdString());
    }
    QString user = qEnvironmentVariable("USER");
    if (user.isEmpty()) user = qEnvironmentVariable("LOGNAME", QStringLiteral("unknown"));
    db::Repository repo(database, db::Actor::tool(user));
    const auto patient = repo.findPatientByRecordNumber(record);
    if (!patient) throw RunError(QStringLiteral("report: no patient with record number '%1'").arg(record).toStdString());

    if (language != QLatin1String("en")) ui::installTranslations(*QCoreApplication::instance(), language);
    ui::ReportOptions options;
    options.locale = QLocale(language);
    options.pageSize = pageSize;
    options.clinicName = parser.value(o.clinic);
    options.therapistNotes = parser.value(o.notes);
    const QString file = parser.value(o.out);
    try {
        const ui::ReportRenderer report(ui::loadProgressData(repo, patient->id, from, to), options);
        report.writePdf(file);
        io.out << "report: " << file << " (" << report.layout().pageCount << " pages, "
               << report.data().sessions.size() << " sessions)\n";
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("report: ") + e.what());
    } catch (const std::runtime_error& e) {
        throw RunError(std::string("report: ") + e.what());
    }
    return 0;
}

}  // namespace

std::vector<Command> reportCommands() {
    return {{QStringLiteral("report"), QStringLiteral("PATIENT --from DATE --to DATE --out FILE.pdf"),
             QStringLiteral("Print a patient's progress report as PDF."), runReport, true,
             [] { return ReportOptions().table(); },
             QStringLiteral("The same report as the application's print preview: patient and period, the "
                            "sessions, ROM charts against the normative band, the change against baseline "
                            "with the minimal detectable change, trunk compensation per session and per "
                            "target direction, Fugl-Meyer scores, notes and a signature line.")}};
}

}  // namespace armrehab::cli
