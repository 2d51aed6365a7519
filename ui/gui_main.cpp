// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/gui_main.h"

#include "core/version.h"
#include "db/database.h"
#include "db/schema.h"
#include "core/session/session_io.h"
#include "devices/recording/session_recorder.h"
#include "ui/app_environment.h"
#include "ui/live/device_session_player.h"
#include "ui/main_window.h"
#include "ui/view3d/gl_support.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QLoggingCategory>
#include <QSettings>
#include <QTimer>

#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

namespace armrehab::ui {
namespace {

Q_LOGGING_CATEGORY(lcApp, "armrehab.app")

struct Options {
    QCommandLineOption platform{QStringLiteral("platform"),
                                QCoreApplication::translate("main", "Qt platform plug-in (xcb, wayland, offscreen)."),
                                QStringLiteral("name")};
    QCommandLineOption database{QStringLiteral("database"),
                                QCoreApplication::translate("main", "SQLite database file (default: %1).")
                                    .arg(QStringLiteral("<data dir>/armrehab.sqlite")),
                                QStringLiteral("file")};
    QCommandLineOption pg{QStringLiteral("pg"),
                          QCoreApplication::translate(
                              "main", "PostgreSQL connection of a clinic server, e.g. \"host=db port=5432 dbname=armrehab "
                                      "user=ws1\" (default: $ARMREHAB_DB_PG, else the embedded SQLite file)."),
                          QStringLiteral("conninfo")};
    QCommandLineOption language{QStringLiteral("language"),
                                QCoreApplication::translate("main", "User-interface language: en or es."),
                                QStringLiteral("code")};
    QCommandLineOption quitAfter{QStringLiteral("quit-after"),
                                 QCoreApplication::translate("main", "Close the window after this many milliseconds."),
                                 QStringLiteral("ms")};
    QCommandLineOption screenshotAfter{QStringLiteral("screenshot-after"),
                                       QCoreApplication::translate("main", "Delay before --screenshot, ms (default 500)."),
                                       QStringLiteral("ms"), QStringLiteral("500")};
    QCommandLineOption screenshot{QStringLiteral("screenshot"),
                                  QCoreApplication::translate("main", "Save a PNG of the window once it is shown, then quit."),
                                  QStringLiteral("file")};

    QCommandLineOption upperArm{QStringLiteral("upper-arm"),
                                QCoreApplication::translate("main", "Upper-arm Shimmer3 of a live session: Bluetooth MAC or serial device."),
                                QStringLiteral("device")};
    QCommandLineOption shoulder{QStringLiteral("shoulder"),
                                QCoreApplication::translate("main", "Shoulder Shimmer3 (MARG) of a live session: Bluetooth MAC or serial device."),
                                QStringLiteral("device")};
    QCommandLineOption robot{QStringLiteral("robot"),
                             QCoreApplication::translate("main", "Robot link of a live session, HOST[:PORT] (default port 47800)."),
                             QStringLiteral("host")};
    QCommandLineOption meta{QStringLiteral("meta"),
                            QCoreApplication::translate("main", "meta.json of a live session: subject, mounting, calibration timeline."),
                            QStringLiteral("file")};

    void addTo(QCommandLineParser& parser) const {
        parser.setApplicationDescription(QCoreApplication::translate(
            "main", "ArmRehab: robot-aided upper-limb rehabilitation with live arm reconstruction."));
        parser.addHelpOption();
        parser.addVersionOption();
        parser.addOptions({platform, database, pg, language, quitAfter, screenshot, screenshotAfter, upperArm, shoulder, robot, meta});
    }
};

bool hasArgument(int argc, char** argv, std::initializer_list<const char*> names) {
    for (int i = 1; i < argc; ++i) {
        for (const char* name : names) {
            if (std::strcmp(argv[i], name) == 0) return true;
        }
    }
    return false;
}

/// Value of `--name value` or `--name=value` before QApplication exists.
std::optional<std::string> earlyValue(int argc, char** argv, const char* name) {
    const std::string flag = std::string("--") + name;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == flag && i + 1 < argc) return std::string(argv[i + 1]);
        if (arg.rfind(flag + "=", 0) == 0) return arg.substr(flag.size() + 1);
    }
    return std::nullopt;
}

/// --help and --version must work without a display, so they are answered by
/// a QCoreApplication before any GUI object exists.
int answerWithoutGui(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    const Options options;
    options.addTo(parser);
    parser.process(app);  // prints help/version and exits, or reports bad options (exit 1)
    return 0;
}

/// Sessions left "running" by a crash or power loss are repaired (torn last
/// rows cut) and marked interrupted before anything else can touch them.
void recoverInterruptedSessions() {
    const QDir dir(sessionsDirectory());
    int recovered = 0;
    for (const QString& name : dir.entryList(QDir::Dirs | QDir::NoDotAndDotDot, QDir::Name)) {
        try {
            if (devices::recoverSession(dir.filePath(name).toStdString()) == devices::RecoveryResult::Recovered) {
                ++recovered;
                qCWarning(lcApp) << "recovered interrupted session" << dir.filePath(name);
            }
        } catch (const std::exception& e) {
            qCCritical(lcApp) << "could not recover session" << dir.filePath(name) << ":" << e.what();
        }
    }
    if (recovered > 0) qCInfo(lcApp) << recovered << "interrupted session(s) recovered in" << dir.path();
}

/// A new, unused recording folder named by the start time.
QString newSessionFolder() {
    const QDir dir(sessionsDirectory());
    const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
    QString path = dir.filePath(stamp);
    for (int i = 2; QFileInfo::exists(path); ++i) path = dir.filePath(stamp + QStringLiteral("-%1").arg(i));
    return path;
}

}  // namespace

int runGuiApplication(int argc, char** argv) {
    setApplicationIdentity("armrehab");
    if (hasArgument(argc, argv, {"--help", "-h", "--help-all", "--version", "-v"})) {
        return answerWithoutGui(argc, argv);
    }
    if (const auto platform = earlyValue(argc, argv, "platform")) {
        qputenv("QT_QPA_PLATFORM", QByteArray::fromStdString(*platform));
    }
#if defined(Q_OS_LINUX)
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY") &&
        qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY")) {
        std::fputs("armrehab: no display found (DISPLAY and WAYLAND_DISPLAY are unset).\n"
                   "Run it in a desktop session, or headless with --platform offscreen.\n",
                   stderr);
        return 1;
    }
#endif

    preInitializeGraphics();
    QApplication app(argc, argv);
    QCommandLineParser parser;
    const Options options;
    options.addTo(parser);
    if (!parser.parse(QCoreApplication::arguments())) {
        std::fprintf(stderr, "armrehab: %s\nTry 'armrehab --help'.\n", qPrintable(parser.errorText()));
        return 2;
    }
    if (!parser.positionalArguments().isEmpty()) {
        std::fprintf(stderr, "armrehab: unexpected argument '%s'\nTry 'armrehab --help'.\n",
                     qPrintable(parser.positionalArguments().first()));
        return 2;
    }

    const QString logPath = installLogFile(QStringLiteral("armrehab"));
    QSettings settings;
    const QString language = parser.isSet(options.language)
                                 ? parser.value(options.language)
                                 : settings.value(QStringLiteral("ui/language")).toString();
    installTranslations(app, language);
    qCInfo(lcApp) << "ArmRehab" << core::versionString() << "starting on platform"
                  << QGuiApplication::platformName() << "log" << logPath;

    // The clinic database: a PostgreSQL server shared by several workstations
    // when configured, else the embedded SQLite file. Opening migrates the
    // schema to this program's version (with a backup first).
    const QString pgConnInfo =
        parser.isSet(options.pg) ? parser.value(options.pg) : qEnvironmentVariable("ARMREHAB_DB_PG");
    const QString databasePath =
        parser.isSet(options.database) ? parser.value(options.database) : db::defaultSqlitePath();
    std::optional<db::Database> database;
    try {
        const db::ConnectionSpec spec = pgConnInfo.isEmpty() ? db::ConnectionSpec::sqlite(databasePath)
                                                             : db::ConnectionSpec::postgres(db::PgParams::parse(pgConnInfo));
        db::MigrationReport report;
        database.emplace(db::openClinicDatabase(spec, {}, &report));
        if (report.fromVersion != report.toVersion) {
            qCInfo(lcApp) << "database schema migrated from" << report.fromVersion << "to" << report.toVersion
                          << "backup" << report.backupFile;
        }
    } catch (const db::DatabaseError& error) {
        qCCritical(lcApp) << "database:" << error.what();
        std::fprintf(stderr, "armrehab: %s\n", error.what());
        return 1;
    }
    qCInfo(lcApp) << "database" << database->location();

    recoverInterruptedSessions();
    std::optional<DeviceSetup> live;
    if (parser.isSet(options.upperArm) || parser.isSet(options.shoulder) || parser.isSet(options.robot)) {
        if (!parser.isSet(options.meta)) {
            std::fputs("armrehab: a live session (--upper-arm, --shoulder, --robot) needs --meta FILE "
                       "(subject, mounting, calibration timeline)\n",
                       stderr);
            return 2;
        }
        DeviceSetup setup;
        setup.upperArm = parser.value(options.upperArm);
        setup.shoulder = parser.value(options.shoulder);
        setup.robot = parser.value(options.robot);
        try {
            setup.meta = core::readSessionMeta(parser.value(options.meta).toStdString());
        } catch (const std::exception& e) {
            std::fprintf(stderr, "armrehab: %s\n", e.what());
            return 1;
        }
        setup.recordingDir = newSessionFolder();
        live = setup;
    }

    MainWindow window(*database);
    if (live) window.startLiveSession(*live);  // before show(): the demo never starts
    window.show();

    // Automation (--screenshot, --quit-after) also ends a log-in dialog that is
    // open: QCoreApplication::exit() leaves every event loop.
    int automationExit = -1;
    if (parser.isSet(options.screenshot)) {
        const QString file = parser.value(options.screenshot);
        bool ok = false;
        const int delayMs = parser.value(options.screenshotAfter).toInt(&ok);
        if (!ok || delayMs < 0) {
            std::fprintf(stderr, "armrehab: --screenshot-after expects milliseconds >= 0, got '%s'\n",
                         qPrintable(parser.value(options.screenshotAfter)));
            return 2;
        }
        // After the layout is done and the first GL frame painted.
        QTimer::singleShot(delayMs, &window, [&window, &automationExit, file]() {
            const bool saved = window.grab().save(file, "PNG");
            if (!saved) qCCritical(lcApp) << "could not save screenshot" << file;
            automationExit = saved ? 0 : 1;
            QCoreApplication::exit(automationExit);
        });
    }
    if (parser.isSet(options.quitAfter)) {
        bool ok = false;
        const int ms = parser.value(options.quitAfter).toInt(&ok);
        if (!ok || ms < 0) {
            std::fprintf(stderr, "armrehab: --quit-after expects milliseconds >= 0, got '%s'\n",
                         qPrintable(parser.value(options.quitAfter)));
            return 2;
        }
        QTimer::singleShot(ms, &window, [&window, &automationExit]() {
            window.close();
            automationExit = 0;
            QCoreApplication::exit(0);
        });
    }
    // Nothing of a patient is shown before someone logs in (first run: the
    // administrator is created).
    if (!window.logInAtStart()) {
        qCInfo(lcApp) << "exit without log-in";
        return automationExit >= 0 ? automationExit : 0;
    }
    const int code = QApplication::exec();
    qCInfo(lcApp) << "exit" << code;
    return code;
}

}  // namespace armrehab::ui
