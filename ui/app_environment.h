// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Process-wide set-up shared by the GUI and the command-line tool: application
// identity (QSettings and QStandardPaths locations follow from it), the log
// file and the translations.

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace armrehab::ui {

/// Sets organisation/application name and version on the QCoreApplication
/// class; call before the application object is created. Also makes the
/// process's files private (makeFilesPrivate()).
void setApplicationIdentity(const char* applicationName);

/// Health data stays private on disk whatever the umask the process was
/// started with: sets the umask to 077, so every folder this process creates
/// (data folder, sessions, exports, logs, backups) is 0700 and every file
/// 0600, and brings the data folder, `sessions/` and `logs/` of an older
/// installation back to 0700 (their files to 0600) when they are not. Called
/// by setApplicationIdentity(); idempotent.
void makeFilesPrivate();

/// Removes group and other access from `path` and everything below it
/// (folders 0700, files lose their group/other bits), e.g. an export whose
/// copied recordings kept their source's mode. Symbolic links are not followed.
void makeTreePrivate(const QString& path);

/// Folder for logs: `AppDataLocation/logs`.
QString logDirectory();

/// Folder of the session recordings the application writes: `AppDataLocation/sessions`
/// (one contract folder per session, named by its start time).
QString sessionsDirectory();

/// Installs a Qt message handler that appends every message, with an ISO
/// timestamp, category and severity, to `logDirectory()/<base>.log` as well as
/// stderr. The previous log is rotated to `<base>.1.log` when it exceeds 5 MiB.
/// Returns the log file path, or an empty string if the file cannot be opened
/// (messages still go to stderr). The folder is 0700, the file 0600.
/// Patient names and record numbers never belong in a message; as a second
/// line of defence every text given to addLogRedaction() is replaced by
/// "[redacted]" in the log and on stderr.
QString installLogFile(const QString& baseName);

/// Adds texts (a patient's record number, family and given names) that the
/// log handler must never write; empty and 1-character texts are ignored.
/// Thread-safe. The GUI registers the patient it opens.
void addLogRedaction(const QStringList& texts);
/// Forgets the texts added by addLogRedaction() (e.g. at log-out).
void clearLogRedactions();

/// Loads the ArmRehab and Qt translations for `languageCode` ("en", "es"), or
/// for the system locale when empty. English needs no translation file.
void installTranslations(QCoreApplication& app, const QString& languageCode);

}  // namespace armrehab::ui
