// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Process-wide set-up shared by the GUI and the command-line tool: application
// identity (QSettings and QStandardPaths locations follow from it), the log
// file and the translations.

#include <QString>

class QCoreApplication;

namespace armrehab::ui {

/// Sets organisation/application name and version on the QCoreApplication
/// class; call before the application object is created.
void setApplicationIdentity(const char* applicationName);

/// Folder for logs: `AppDataLocation/logs`.
QString logDirectory();

/// Folder of the session recordings the application writes: `AppDataLocation/sessions`
/// (one contract folder per session, named by its start time).
QString sessionsDirectory();

/// Installs a Qt message handler that appends every message, with an ISO
/// timestamp, category and severity, to `logDirectory()/<base>.log` as well as
/// stderr. The previous log is rotated to `<base>.1.log` when it exceeds 5 MiB.
/// Returns the log file path, or an empty string if the file cannot be opened
/// (messages still go to stderr).
QString installLogFile(const QString& baseName);

/// Loads the ArmRehab and Qt translations for `languageCode` ("en", "es"), or
/// for the system locale when empty. English needs no translation file.
void installTranslations(QCoreApplication& app, const QString& languageCode);

}  // namespace armrehab::ui
