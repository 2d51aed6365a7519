// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The export dialog's logic (no widgets; ui/export/export_dialog.h shows it):
// what is exported (a session folder, one stored session, or a patient's
// stored sessions in a period), the format, the destination, pseudonymisation;
// validation with a message for the therapist, and the run.
#include "ui/export/export_job.h"

#include <QObject>

namespace armrehab::ui {

class ExportDialogLogic : public QObject {
    Q_OBJECT
public:
    enum class Scope { SessionFolder, StoredSession, Patient };

    /// A recording folder (no database).
    static ExportDialogLogic* forFolder(const QString& sessionDir, QObject* parent = nullptr);
    /// One stored session of a patient; `repo` must outlive the logic.
    static ExportDialogLogic* forStoredSession(db::Repository& repo, qint64 patientId, qint64 sessionId,
                                               QObject* parent = nullptr);
    /// All stored sessions of a patient, optionally in a period.
    static ExportDialogLogic* forPatient(db::Repository& repo, qint64 patientId, QObject* parent = nullptr);

    Scope scope() const { return m_scope; }
    /// What is exported, for the dialog's heading (translated).
    QString subject() const { return m_subject; }

    ExportFormat format() const { return m_request.format; }
    void setFormat(ExportFormat format);
    /// The destination: a file, or a folder for CSV and several sessions' OpenSim files.
    QString destination() const { return m_request.outPath; }
    void setDestination(const QString& path);
    /// Whether the destination is a folder for the current format and scope.
    bool destinationIsFolder() const;
    /// A default destination in `baseDir` for the current format (file or folder name from the subject).
    QString suggestedDestination(const QString& baseDir) const;
    bool pseudonymise() const { return m_request.pseudonymise; }
    void setPseudonymise(bool on);
    QString pseudonym() const { return m_request.pseudonym; }
    void setPseudonym(const QString& text);
    /// The period (Scope::Patient only; invalid dates = open).
    QDate from() const { return m_from; }
    QDate to() const { return m_to; }
    void setPeriod(const QDate& from, const QDate& to);

    /// One sentence about the chosen format (translated).
    static QString formatDescription(ExportFormat format);
    /// The format's name as shown in the list (translated).
    static QString formatLabel(ExportFormat format);

    /// Empty when the export can run, else why not (translated).
    QString validationMessage() const;
    /// Runs the export. @throws std::exception with the problem (shown as is).
    ExportResult run(const ExportProgress& progress = {});

signals:
    void changed();

private:
    ExportDialogLogic(Scope scope, QObject* parent);

    Scope m_scope;
    QString m_folder;
    db::Repository* m_repo = nullptr;
    qint64 m_patientId = 0;
    qint64 m_sessionId = 0;
    bool m_hasRecording = true;
    QString m_subject;
    QString m_fileStem;
    ExportRequest m_request;
    QDate m_from;
    QDate m_to;
};

}  // namespace armrehab::ui
