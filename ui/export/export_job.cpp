// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/export/export_job.h"

#include "core/export/csv_export.h"
#include "core/export/fhir_export.h"
#include "core/export/opensim_export.h"
#include "core/export/session_export.h"
#include "db/results.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QTimeZone>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

namespace armrehab::ui {
namespace {

std::filesystem::path fsPath(const QString& p) { return std::filesystem::path(p.toStdString()); }

core::ArmSide sideFrom(const QString& side) {
    return side == QLatin1String("left") ? core::ArmSide::Left : core::ArmSide::Right;
}

core::ExportRom romFrom(const std::vector<db::JointRange>& rom) {
    core::ExportRom out;
    for (const db::JointRange& r : rom) {
        const auto index = static_cast<std::size_t>(static_cast<int>(r.joint));
        if (index < out.size()) out[index] = core::JointRange{r.minRad, r.maxRad};
    }
    return out;
}

core::ExportTrial trialFrom(const db::Trial& trial, const std::optional<db::TrialResults>& results) {
    core::ExportTrial t;
    t.trialIndex = trial.trialIndex;
    t.trunkRestraint = trial.trunkRestraint;
    t.status = trial.status.toStdString();
    if (!results) return t;
    t.rom = romFrom(results->rom);
    t.movementsDetected = results->movementsDetected;
    t.maxShoulderDisplacementM = results->maxShoulderDisplacementM;
    for (const db::MovementResult& m : results->movements) {
        core::ExportMovement em;
        em.index = m.index;
        em.startS = m.tStartS;
        em.endS = m.tEndS;
        em.target = m.targetIndex;
        em.maxShoulderDisplacementM = m.maxShoulderDisplacementM;
        em.rom = romFrom(m.rom);
        t.movements.push_back(em);
    }
    for (const db::CompensationEvent& e : results->compensationEvents) {
        core::ExportCompensationEvent c;
        c.startS = e.tStartS;
        c.endS = e.tEndS;
        c.peakDisplacementM = e.peakDisplacementM;
        c.movement = e.movementIndex;
        t.compensationEvents.push_back(c);
        // The database keeps the event, not its level.
        if (e.movementIndex) {
            for (auto& m : t.movements) {
                if (m.index == *e.movementIndex) m.compensation = "event";
            }
        }
    }
    if (!t.movements.empty()) {
        if (t.movements.front().startS) t.startS = t.movements.front().startS;
        if (t.movements.back().endS) t.endS = t.movements.back().endS;
    }
    return t;
}

std::string isoUtc(const QDateTime& t) {
    return t.isValid() ? t.toUTC().toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss'Z'")).toStdString() : std::string();
}

std::filesystem::path sessionFile(const ExportRequest& request, const core::ExportSession& s, bool several) {
    const QString ext = exportFormatName(request.format);
    if (!several) return fsPath(request.outPath);
    return fsPath(request.outPath) / ("session-" + s.id + "." + ext.toStdString());
}

std::filesystem::path calibrationFileFor(const std::filesystem::path& sto) {
    return sto.parent_path() / (sto.stem().string() + "_calibration.sto");
}

}  // namespace

QString exportFormatName(ExportFormat format) {
    switch (format) {
        case ExportFormat::Csv: return QStringLiteral("csv");
        case ExportFormat::Mot: return QStringLiteral("mot");
        case ExportFormat::Sto: return QStringLiteral("sto");
        case ExportFormat::Trc: return QStringLiteral("trc");
        case ExportFormat::Fhir: return QStringLiteral("fhir");
    }
    return {};
}

std::optional<ExportFormat> exportFormatFromName(const QString& name) {
    for (ExportFormat f : allExportFormats()) {
        if (exportFormatName(f) == name) return f;
    }
    return std::nullopt;
}

bool exportNeedsRecording(ExportFormat format) {
    return format == ExportFormat::Mot || format == ExportFormat::Sto || format == ExportFormat::Trc;
}

QList<ExportFormat> allExportFormats() {
    return {ExportFormat::Csv, ExportFormat::Mot, ExportFormat::Sto, ExportFormat::Trc, ExportFormat::Fhir};
}

QString randomPseudonym() {
    const quint64 v = QRandomGenerator::system()->generate64();
    return QStringLiteral("pseudo-%1").arg(v, 16, 16, QLatin1Char('0'));
}

QString fhirSafeId(const QString& text) {
    QString out;
    for (const QChar c : text) {
        const bool ok = (c >= QLatin1Char('A') && c <= QLatin1Char('Z')) ||
                        (c >= QLatin1Char('a') && c <= QLatin1Char('z')) ||
                        (c >= QLatin1Char('0') && c <= QLatin1Char('9')) || c == QLatin1Char('-') ||
                        c == QLatin1Char('.');
        out += ok ? c : QLatin1Char('-');
    }
    if (out.isEmpty()) out = QStringLiteral("unknown");
    return out.left(64);
}

void pseudonymiseDataset(core::ExportDataset& data, const QString& pseudonym) {
    core::ExportPatient& p = data.patient;
    p.id = fhirSafeId(pseudonym.isEmpty() ? randomPseudonym() : pseudonym).toStdString();
    p.recordNumber.clear();
    p.familyName.clear();
    p.givenName.clear();
    if (p.birthDate.size() > 4) p.birthDate = p.birthDate.substr(0, 4);
    p.pseudonymised = true;
}

ExportResult writeDataset(const core::ExportDataset& data, const ExportRequest& request, bool filePerSession) {
    if (request.outPath.isEmpty()) throw std::invalid_argument("export: expected an output path, got none");
    ExportResult result;
    result.patientId = QString::fromStdString(data.patient.id);
    result.sessions = static_cast<int>(data.sessions.size());
    const std::filesystem::path out = fsPath(request.outPath);
    switch (request.format) {
        case ExportFormat::Csv: {
            const core::CsvExportCounts c = core::writeSummaryCsv(out, data);
            result.files << QString::fromStdString((out / "trials.csv").string())
                         << QString::fromStdString((out / "movements.csv").string());
            result.rows = c.trials + c.movements;
            break;
        }
        case ExportFormat::Fhir: {
            if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
            result.rows = core::writeFhirBundle(out, data,
                                                {core::FhirExportOptions().baseUrl, isoUtc(QDateTime::currentDateTimeUtc())});
            result.files << request.outPath;
            break;
        }
        case ExportFormat::Mot:
        case ExportFormat::Sto:
        case ExportFormat::Trc: {
            std::vector<const core::ExportSession*> withSeries;
            for (const auto& s : data.sessions) {
                if (s.series) withSeries.push_back(&s);
            }
            if (withSeries.empty()) {
                throw std::runtime_error("export: expected at least one session with a readable recording for ." +
                                         exportFormatName(request.format).toStdString() + ", got none");
            }
            const bool several = filePerSession;
            if (several) std::filesystem::create_directories(out);
            else if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
            for (const core::ExportSession* s : withSeries) {
                const std::filesystem::path file = sessionFile(request, *s, several);
                if (request.format == ExportFormat::Mot) {
                    result.rows += core::writeOpenSimMot(file, *s);
                } else if (request.format == ExportFormat::Trc) {
                    result.rows += core::writeOpenSimTrc(file, *s);
                } else {
                    result.rows += core::writeOpenSimSto(file, *s, calibrationFileFor(file));
                }
                result.files << QString::fromStdString(file.string());
                if (request.format == ExportFormat::Sto) {
                    result.files << QString::fromStdString(calibrationFileFor(file).string());
                }
            }
            break;
        }
    }
    return result;
}

ExportResult exportSessionFolder(const QString& sessionDir, const ExportRequest& request, const QString& patientId) {
    const QFileInfo info(sessionDir);
    if (!info.isDir()) {
        throw std::runtime_error(sessionDir.toStdString() + ": expected a session folder, got " +
                                 (info.exists() ? "a file" : "nothing (no such folder)"));
    }
    const QString name = info.fileName();
    std::string started;
    static const QRegularExpression appFolder(QStringLiteral("^(\\d{8}-\\d{6})-p\\d+$"));
    if (const auto m = appFolder.match(name); m.hasMatch()) {
        QDateTime t = QDateTime::fromString(m.captured(1), QStringLiteral("yyyyMMdd-HHmmss"));
        t.setTimeSpec(Qt::UTC);
        started = isoUtc(t);
    }
    core::ExportDataset data;
    data.patient.id = fhirSafeId(patientId).toStdString();
    data.sessions.push_back(core::exportSessionFromFolder(fsPath(sessionDir), fhirSafeId(name).toStdString(), started));
    if (request.pseudonymise) {
        pseudonymiseDataset(data, request.pseudonym);
        data.sessions.front().id = "S1";  // the folder name holds the patient's database id
    }
    return writeDataset(data, request, false);
}

core::ExportDataset storedDataset(db::Repository& repo, const StoredExportScope& scope, bool withSeries,
                                  QStringList* warnings, const ExportProgress& progress) {
    const db::Patient patient = repo.patient(scope.patientId);
    core::ExportDataset data;
    data.patient.id = QStringLiteral("p%1").arg(patient.id).toStdString();
    data.patient.recordNumber = patient.recordNumber.toStdString();
    data.patient.familyName = patient.familyName.toStdString();
    data.patient.givenName = patient.givenName.toStdString();
    if (patient.dateOfBirth.isValid()) data.patient.birthDate = patient.dateOfBirth.toString(Qt::ISODate).toStdString();
    data.patient.sex = patient.sex.toStdString();

    std::vector<db::SessionSummary> sessions = repo.sessionHistory(scope.patientId);
    std::reverse(sessions.begin(), sessions.end());  // oldest first
    std::erase_if(sessions, [&](const db::SessionSummary& s) {
        if (scope.sessionId && s.id != *scope.sessionId) return true;
        const QDate day = s.startedAt.toLocalTime().date();
        return (scope.from.isValid() && day < scope.from) || (scope.to.isValid() && day > scope.to);
    });
    if (scope.sessionId && sessions.empty()) {
        throw db::NotFoundError(QStringLiteral("session %1 of patient %2 not found")
                                    .arg(*scope.sessionId)
                                    .arg(scope.patientId)
                                    .toStdString());
    }
    const int total = static_cast<int>(sessions.size());
    int done = 0;
    for (const db::SessionSummary& summary : sessions) {
        if (progress && !progress(done, total)) throw std::runtime_error("export cancelled");
        core::ExportSession s;
        s.id = std::to_string(summary.id);
        s.startedAtUtc = isoUtc(summary.startedAt);
        s.side = sideFrom(summary.armSide);
        for (const db::Trial& trial : repo.sessionTrials(summary.id)) {
            std::optional<db::TrialResults> results;
            try {
                results = repo.trialResults(trial.id);
            } catch (const db::NotFoundError&) {
            }
            s.trials.push_back(trialFrom(trial, results));
        }
        if (withSeries) {
            if (summary.recordingFolder.isEmpty() || !QFileInfo(summary.recordingFolder).isDir()) {
                if (warnings) {
                    *warnings << QStringLiteral("session %1: recording folder %2; left out of the time series")
                                     .arg(summary.id)
                                     .arg(summary.recordingFolder.isEmpty()
                                              ? QStringLiteral("not registered")
                                              : QStringLiteral("'%1' not found").arg(summary.recordingFolder));
                }
            } else {
                try {
                    core::ExportSession rec =
                        core::exportSessionFromFolder(fsPath(summary.recordingFolder), s.id, s.startedAtUtc);
                    s.series = std::move(rec.series);
                    if (summary.armSide == QLatin1String("unknown")) s.side = rec.side;
                } catch (const std::exception& e) {
                    if (warnings) {
                        *warnings << QStringLiteral("session %1: %2; left out of the time series")
                                         .arg(summary.id)
                                         .arg(QString::fromStdString(e.what()));
                    }
                }
            }
        }
        data.sessions.push_back(std::move(s));
        ++done;
    }
    if (progress && !progress(done, total)) throw std::runtime_error("export cancelled");
    return data;
}

ExportResult exportStored(db::Repository& repo, const StoredExportScope& scope, const ExportRequest& request,
                          const ExportProgress& progress) {
    QStringList warnings;
    core::ExportDataset data = storedDataset(repo, scope, exportNeedsRecording(request.format), &warnings, progress);
    if (data.sessions.empty()) {
        throw std::runtime_error("export: expected at least one stored session in the period, got none");
    }
    if (request.pseudonymise) pseudonymiseDataset(data, request.pseudonym);
    ExportResult result = writeDataset(data, request, !scope.sessionId.has_value());
    result.warnings = warnings + result.warnings;
    return result;
}

}  // namespace armrehab::ui
