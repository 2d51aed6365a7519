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

#include <algorithm>

#include <cstdio>

#if defined(Q_OS_UNIX)
#include <sys/stat.h>
#endif

namespace armrehab::ui {
namespace {

QMutex g_logMutex;
QFile* g_logFile = nullptr;
QStringList g_redactions;  ///< guarded by g_logMutex

constexpr QFileDevice::Permissions kOwnerFolder =
    QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner | QFileDevice::ReadUser |
    QFileDevice::WriteUser | QFileDevice::ExeUser;
constexpr QFileDevice::Permissions kOwnerFile =
    QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ReadUser | QFileDevice::WriteUser;
constexpr QFileDevice::Permissions kGroupOrOther =
    QFileDevice::ReadGroup | QFileDevice::WriteGroup | QFileDevice::ExeGroup | QFileDevice::ReadOther |
    QFileDevice::WriteOther | QFileDevice::ExeOther;

/// Removes group and other access from `path` and, for a folder, from
/// everything below it (an installation from before private files).
void makePrivate(const QString& path) {
    const QFileInfo info(path);
    if (!info.exists() || info.isSymLink()) return;
    if (info.isDir()) {
        QFile::setPermissions(path, kOwnerFolder);
        const QDir dir(path);
        for (const QFileInfo& child : dir.entryInfoList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden | QDir::System)) {
            if ((child.permissions() & kGroupOrOther) != 0 || child.isDir()) makePrivate(child.absoluteFilePath());
        }
    } else if ((info.permissions() & kGroupOrOther) != 0) {
        QFile::setPermissions(path, (info.permissions() & ~kGroupOrOther) | kOwnerFile);
    }
}

QString dataDirectory() { return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation); }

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
    QString text = QStringLiteral("%1 [%2] %3: %4\n")
                       .arg(QDateTime::currentDateTime().toString(Qt::ISODateWithMs),
                            QString::fromLatin1(severityName(type)),
                            QString::fromLatin1(context.category ? context.category : "default"), message);
    QByteArray line;
    {
        const QMutexLocker lock(&g_logMutex);
        for (const QString& secret : g_redactions) text.replace(secret, QStringLiteral("[redacted]"), Qt::CaseInsensitive);
        line = text.toUtf8();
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
    makeFilesPrivate();
}

void makeFilesPrivate() {
#if defined(Q_OS_UNIX)
    ::umask(S_IRWXG | S_IRWXO);  // 077: whatever the shell's umask, nothing is group- or world-readable
#endif
    const QString data = dataDirectory();
    if (data.isEmpty() || !QFileInfo(data).isDir()) return;
    if ((QFileInfo(data).permissions() & kGroupOrOther) != 0) QFile::setPermissions(data, kOwnerFolder);
    for (const QString& sub : {logDirectory(), sessionsDirectory()}) {
        // Only a folder that is not private yet is walked (older installations):
        // a private folder's contents were created under umask 077.
        if (QFileInfo(sub).isDir() && (QFileInfo(sub).permissions() & kGroupOrOther) != 0) makePrivate(sub);
    }
}

void makeTreePrivate(const QString& path) { makePrivate(path); }

void addLogRedaction(const QStringList& texts) {
    const QMutexLocker lock(&g_logMutex);
    for (const QString& t : texts) {
        const QString trimmed = t.trimmed();
        if (trimmed.size() >= 2 && !g_redactions.contains(trimmed)) g_redactions << trimmed;
    }
    // Longest first: a name containing another is redacted whole.
    std::sort(g_redactions.begin(), g_redactions.end(),
              [](const QString& a, const QString& b) { return a.size() > b.size(); });
}

void clearLogRedactions() {
    const QMutexLocker lock(&g_logMutex);
    g_redactions.clear();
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
    makePrivate(dir.path());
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
    file->setPermissions(kOwnerFile);  // also a log written before private files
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
