// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The research exports of the GUI's export dialog and `armrehab-cli export`
// (docs/exports.md), one code path for both: a session folder, one stored
// session, or a patient's stored sessions in a date range, written as CSV,
// OpenSim .mot/.sto/.trc or an HL7 FHIR R4 Bundle. No widgets (Qt Core and
// the database only).
//
// Where the values come from:
//  - CSV and FHIR of stored sessions: the results in the database (the ones
//    the therapist saw), no reconstruction;
//  - .mot/.sto/.trc: the time series, from each session's recording folder,
//    reconstructed offline (the same code as `armrehab-cli rom`);
//  - a session folder: reconstructed and analysed per trial (events.csv).
//
// Output (`ExportRequest::outPath`):
//  - csv: a folder with trials.csv and movements.csv;
//  - fhir: one JSON file (the Bundle);
//  - mot/sto/trc of one session (a folder, a stored session): that file
//    (.sto also writes <stem>_calibration.sto); of a patient: a folder with
//    session-<id>.<ext> per session that has a recording.
#include "core/export/export_data.h"
#include "db/repository.h"

#include <QDate>
#include <QString>
#include <QStringList>

#include <functional>
#include <optional>

namespace armrehab::ui {

enum class ExportFormat { Csv, Mot, Sto, Trc, Fhir };

/// "csv", "mot", "sto", "trc", "fhir".
QString exportFormatName(ExportFormat format);
/// The format named `name` (exact, lower case), or nullopt.
std::optional<ExportFormat> exportFormatFromName(const QString& name);
/// true for mot/sto/trc (they need a recording).
bool exportNeedsRecording(ExportFormat format);
/// All formats in menu order.
QList<ExportFormat> allExportFormats();

struct ExportRequest {
    ExportFormat format = ExportFormat::Csv;
    QString outPath;            ///< file or folder (see above)
    bool pseudonymise = false;  ///< no name, record number or birth date (year only); patient id = pseudonym
    QString pseudonym;          ///< pseudonymised id; empty: a random one ("pseudo-" + 16 hex digits)
};

struct ExportResult {
    QStringList files;      ///< written, in order
    int sessions = 0;       ///< sessions exported
    std::size_t rows = 0;   ///< data rows (time-series rows, CSV trial + movement rows, or Observations)
    QStringList warnings;   ///< e.g. a session whose recording folder is missing (left out)
    QString patientId;      ///< the id written (the pseudonym when pseudonymised)
};

/// Progress: (done, total) sessions; return false to cancel (a RunError-like
/// std::runtime_error "export cancelled" is thrown then; files already written stay).
using ExportProgress = std::function<bool(int done, int total)>;

/// Which stored sessions: one patient, optionally one session, optionally a
/// period of days [from, to] (inclusive; invalid date = open).
struct StoredExportScope {
    qint64 patientId = 0;
    std::optional<qint64> sessionId;
    QDate from;
    QDate to;
};

/// A random pseudonym "pseudo-" + 16 lower-case hex digits.
QString randomPseudonym();

/// A FHIR-id-safe text of `text` ([A-Za-z0-9-.], at most 64): other characters become '-'.
QString fhirSafeId(const QString& text);

/// Exports a recorded session folder. `patientId` names the patient in CSV
/// and FHIR (default "unknown"); the session id and start come from a folder
/// named "<yyyyMMddTHHmmssZ>-p<n>" (the application's), else the folder name.
/// @throws std::runtime_error / std::invalid_argument naming the file and problem.
ExportResult exportSessionFolder(const QString& sessionDir, const ExportRequest& request,
                                 const QString& patientId = QStringLiteral("unknown"));

/// Exports stored sessions from the clinic database (reads are audited
/// through `repo`). @throws db::NotFoundError for an unknown patient or
/// session, std::runtime_error naming the file on a write failure or when no
/// session of the scope can be exported.
ExportResult exportStored(db::Repository& repo, const StoredExportScope& scope, const ExportRequest& request,
                          const ExportProgress& progress = {});

/// The dataset exportStored writes (for tests and the dialog's preview):
/// sessions oldest first; series only when `withSeries` (each recording is
/// reconstructed — slow); warnings for recordings that cannot be read.
core::ExportDataset storedDataset(db::Repository& repo, const StoredExportScope& scope, bool withSeries,
                                  QStringList* warnings, const ExportProgress& progress = {});

/// Applies pseudonymisation to a dataset (patient fields, id).
void pseudonymiseDataset(core::ExportDataset& data, const QString& pseudonym);

/// Writes a dataset in `request.format` to `request.outPath`; for
/// mot/sto/trc with `filePerSession` outPath is a folder with one file per
/// session, else the one session's file.
ExportResult writeDataset(const core::ExportDataset& data, const ExportRequest& request, bool filePerSession);

}  // namespace armrehab::ui
