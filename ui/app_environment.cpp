// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/app_environment.h"

#include "core/version.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QLocale>
#include <QMutex>
#include <QStandardPaths>
#include <QTranslator>

#include <cstdio>

namespace armrehab::ui {
namespace {

QMutex g_logMutex;
QFile* g_logFile = nullptr;

const char* severityName(QtMsgType type) {
    switch (type) {
        case QtDebugMsg: return "debug";
        case QtInfoMsg: return "info";
        case QtWarningMsg: return "warning";
        case QtCriticalMsg: return "critical";
        case QtFatalMsg: return "fatal";
    }
    return "unknown";
}

void messageHandler(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    const QByteArray line = QStringLiteral("%1 [%2] %3: %4\n")
                                .arg(QDateTime::currentDateTime().toString(Qt::ISODateWithMs),
                                     QString::fromLatin1(severityName(type)),
                                     QString::fromLatin1(context.category ? context.category : "default"),
                                     message)
                                .toUtf8();
    {
        const QMutexLocker lock(&g_logMutex);
        if (g_logFile != nullptr) {
            g_logFile->write(line);
            g_logFile->flush();
        }
    }
    if (type != QtDebugMsg) {
        std::fputs(line.constData(), stderr);
    }
    if (type == QtFatalMsg) std::abort();
}

}  // namespace

void setApplicationIdentity(const char* applicationName) {
    QCoreApplication::setOrganizationName(QStringLiteral("ArmRehab"));
    QCoreApplication::setOrganizationDomain(QStringLiteral("armrehab.invalid"));
    QCoreApplication::setApplicationName(QString::fromLatin1(applicationName));
    QCoreApplication::setApplicationVersion(QString::fromLatin1(core::versionString()));
}

QString logDirectory() {
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("logs"));
}

QString sessionsDirectory() {
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("sessions"));
}

QString installLogFile(const QString& baseName) {
    const QDir dir(logDirectory());
    if (!QDir().mkpath(dir.path())) return {};
    const QString path = dir.filePath(baseName + QStringLiteral(".log"));
    constexpr qint64 kRotateBytes = 5 * 1024 * 1024;
    if (QFileInfo(path).size() > kRotateBytes) {
        const QString previous = dir.filePath(baseName + QStringLiteral(".1.log"));
        QFile::remove(previous);
        QFile::rename(path, previous);
    }
    auto* file = new QFile(path);
    if (!file->open(QIODevice::Append | QIODevice::Text)) {
        delete file;
        return {};
    }
    {
        const QMutexLocker lock(&g_logMutex);
        delete g_logFile;
        g_logFile = file;  // lives until exit: messages can arrive during teardown
    }
    qInstallMessageHandler(messageHandler);
    return path;
}

void installTranslations(QCoreApplication& app, const QString& languageCode) {
    const QLocale locale = languageCode.isEmpty() ? QLocale::system() : QLocale(languageCode);
    if (locale.language() == QLocale::English) return;
    auto* own = new QTranslator(&app);
    if (own->load(locale, QStringLiteral("armrehab"), QStringLiteral("_"), QStringLiteral(":/i18n"))) {
        QCoreApplication::installTranslator(own);
    } else {
        delete own;
    }
    auto* qt = new QTranslator(&app);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt);
    } else {
        delete qt;
    }
}

}  // namespace armrehab::ui
