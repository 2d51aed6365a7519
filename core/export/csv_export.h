// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Summary CSV files (RFC 4180: CRLF line ends, fields with a comma, quote or
// line break quoted; UTF-8; '.' decimal separator; one header row whose names
// carry the unit):
//  - trials.csv     one row per trial: times, movements, samples, ROM per joint
//                   (min, max, range; degrees of Table 1's joints), the
//                   largest shoulder displacement and the compensation events;
//  - movements.csv  one row per movement: trial, target, times, ROM per joint,
//                   displacement and the compensation level in it.
// A value that is not known (a joint never observed, no target) is an empty
// field; docs/exports.md lists the columns.
#include "core/export/export_data.h"

#include <filesystem>
#include <string>
#include <vector>

namespace armrehab::core {

/// Column names of the two files (the tests and docs use them).
std::vector<std::string> trialsCsvHeader();
std::vector<std::string> movementsCsvHeader();

/// RFC 4180 quoting of one field.
std::string csvField(const std::string& text);

struct CsvExportCounts {
    std::size_t trials = 0;
    std::size_t movements = 0;
};

/// Writes `dir`/trials.csv and `dir`/movements.csv (the folder is created).
/// @throws std::runtime_error naming the file on a write failure.
CsvExportCounts writeSummaryCsv(const std::filesystem::path& dir, const ExportDataset& data);

}  // namespace armrehab::core
