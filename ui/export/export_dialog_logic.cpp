// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/export/export_dialog_logic.h"

#include <QDir>
#include <QFileInfo>

namespace armrehab::ui {

ExportDialogLogic::ExportDialogLogic(Scope scope, QObject* parent) : QObject(parent), m_scope(scope) {}

ExportDialogLogic* ExportDialogLogic::forFolder(const QString& sessionDir, QObject* parent) {
    auto* l = new ExportDialogLogic(Scope::SessionFolder, parent);
    l->m_folder = sessionDir;
    const QString name = QFileInfo(sessionDir).fileName();
    l->m_subject = tr("Recorded session %1").arg(name);
    l->m_fileStem = fhirSafeId(name);
    l->m_hasRecording = QFileInfo(sessionDir).isDir();
    return l;
}

ExportDialogLogic* ExportDialogLogic::forStoredSession(db::Repository& repo, qint64 patientId, qint64 sessionId,
                                                       QObject* parent) {
    auto* l = new ExportDialogLogic(Scope::StoredSession, parent);
    l->m_repo = &repo;
    l->m_patientId = patientId;
    l->m_sessionId = sessionId;
    const db::Patient p = repo.patient(patientId);
    l->m_hasRecording = false;
    QDateTime started;
    for (const db::SessionSummary& s : repo.sessionHistory(patientId)) {
        if (s.id != sessionId) continue;
        started = s.startedAt;
        l->m_hasRecording = !s.recordingFolder.isEmpty() && QFileInfo(s.recordingFolder).isDir();
    }
    l->m_subject = tr("Session of %1 %2 (%3)")
                       .arg(p.givenName, p.familyName, QLocale().toString(started.toLocalTime(), QLocale::ShortFormat));
    l->m_fileStem = fhirSafeId(p.recordNumber) + QStringLiteral("-session-%1").arg(sessionId);
    return l;
}

ExportDialogLogic* ExportDialogLogic::forPatient(db::Repository& repo, qint64 patientId, QObject* parent) {
    auto* l = new ExportDialogLogic(Scope::Patient, parent);
    l->m_repo = &repo;
    l->m_patientId = patientId;
    const db::Patient p = repo.patient(patientId);
    l->m_subject = tr("All sessions of %1 %2 (record %3)").arg(p.givenName, p.familyName, p.recordNumber);
    l->m_fileStem = fhirSafeId(p.recordNumber);
    return l;
}

void ExportDialogLogic::setFormat(ExportFormat format) {
    if (m_request.format == format) return;
    m_request.format = format;
    emit changed();
}

void ExportDialogLogic::setDestination(const QString& path) {
    if (m_request.outPath == path) return;
    m_request.outPath = path;
    emit changed();
}

bool ExportDialogLogic::destinationIsFolder() const {
    if (m_request.format == ExportFormat::Csv) return true;
    return exportNeedsRecording(m_request.format) && m_scope == Scope::Patient;
}

QString ExportDialogLogic::suggestedDestination(const QString& baseDir) const {
    QString name = m_fileStem;
    if (m_request.pseudonymise) name = QStringLiteral("export");
    switch (m_request.format) {
        case ExportFormat::Csv: name += QStringLiteral("-csv"); break;
        case ExportFormat::Fhir: name += QStringLiteral("-fhir.json"); break;
        default:
            name += destinationIsFolder() ? QStringLiteral("-") + exportFormatName(m_request.format)
                                          : QStringLiteral(".") + exportFormatName(m_request.format);
    }
    return QDir(baseDir).filePath(name);
}

void ExportDialogLogic::setPseudonymise(bool on) {
    if (m_request.pseudonymise == on) return;
    m_request.pseudonymise = on;
    emit changed();
}

void ExportDialogLogic::setPseudonym(const QString& text) {
    if (m_request.pseudonym == text) return;
    m_request.pseudonym = text;
    emit changed();
}

void ExportDialogLogic::setPeriod(const QDate& from, const QDate& to) {
    if (m_from == from && m_to == to) return;
    m_from = from;
    m_to = to;
    emit changed();
}

QString ExportDialogLogic::formatLabel(ExportFormat format) {
    switch (format) {
        case ExportFormat::Csv: return tr("CSV tables (trials and movements)");
        case ExportFormat::Mot: return tr("OpenSim joint angles (.mot)");
        case ExportFormat::Sto: return tr("OpenSense sensor orientations (.sto)");
        case ExportFormat::Trc: return tr("OpenSim joint centres (.trc)");
        case ExportFormat::Fhir: return tr("HL7 FHIR R4 bundle (.json)");
    }
    return {};
}

QString ExportDialogLogic::formatDescription(ExportFormat format) {
    switch (format) {
        case ExportFormat::Csv:
            return tr("Range of motion, durations and compensation per trial and per movement, for spreadsheets "
                      "and statistics.");
        case ExportFormat::Mot:
            return tr("Joint angles in degrees over time, named as in OpenSim's Rajagopal model. Needs the "
                      "session's recording.");
        case ExportFormat::Sto:
            return tr("Orientations of the shoulder and upper-arm sensors as quaternions, with a calibration "
                      "file for OpenSense. Needs the session's recording.");
        case ExportFormat::Trc:
            return tr("Shoulder, elbow and wrist centres in millimetres over time. Needs the session's "
                      "recording.");
        case ExportFormat::Fhir:
            return tr("Range-of-motion results as FHIR Observations (LOINC, degrees) for the electronic health "
                      "record.");
    }
    return {};
}

QString ExportDialogLogic::validationMessage() const {
    if (m_request.outPath.trimmed().isEmpty()) return tr("Choose where to save the export.");
    if (exportNeedsRecording(m_request.format) && !m_hasRecording && m_scope != Scope::Patient) {
        return tr("This session's recording is not available, so only CSV and FHIR can be exported.");
    }
    if (m_scope == Scope::Patient && m_from.isValid() && m_to.isValid() && m_from > m_to) {
        return tr("The first day of the period is after the last one.");
    }
    const QFileInfo out(m_request.outPath);
    if (!destinationIsFolder() && out.isDir()) return tr("The destination is a folder; choose a file name.");
    if (destinationIsFolder() && out.exists() && !out.isDir()) {
        return tr("The destination is a file; choose a folder.");
    }
    return {};
}

ExportResult ExportDialogLogic::run(const ExportProgress& progress) {
    if (const QString why = validationMessage(); !why.isEmpty()) throw std::invalid_argument(why.toStdString());
    switch (m_scope) {
        case Scope::SessionFolder: return exportSessionFolder(m_folder, m_request);
        case Scope::StoredSession: {
            StoredExportScope s;
            s.patientId = m_patientId;
            s.sessionId = m_sessionId;
            return exportStored(*m_repo, s, m_request, progress);
        }
        case Scope::Patient: {
            StoredExportScope s;
            s.patientId = m_patientId;
            s.from = m_from;
            s.to = m_to;
            return exportStored(*m_repo, s, m_request, progress);
        }
    }
    return {};
}

}  // namespace armrehab::ui
