// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Strict, fast reader for numeric CSV files with a header line (the session
// streams of ../shared/spec/session-format.md, BROAD IMU files, truth files).
//
// Format accepted:
//  - first line: comma-separated column names (a UTF-8 BOM is skipped);
//  - then one row per line, each with exactly as many fields as the header;
//  - line ends "\n" or "\r\n"; empty lines at the very end are ignored, an
//    empty line anywhere else is an error;
//  - numbers in the C locale as std::from_chars reads them (an optional
//    leading '+' is accepted), surrounding spaces/tabs are ignored;
//  - `nan`/`NaN` (any case) only in columns that allow it; infinities never.
// Only the requested columns are parsed: extra columns are ignored (their
// cells are not checked, but the field count is).
//
// Every problem throws FileFormatError naming the file, the 1-based line and
// the problem, e.g. "robot.csv:17: expected 8 fields, got 7".

#include <cstddef>
#include <filesystem>
#include <memory>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace armrehab::core::io {

/// Malformed or unreadable input file. what() is "FILE:LINE: PROBLEM",
/// "FILE:LINE:COLUMN: PROBLEM" when a column is known (JSON), or
/// "FILE: PROBLEM" when the problem concerns the whole file (line() == 0).
class FileFormatError : public std::runtime_error {
public:
    /// @param file  file name as it should appear in the message
    /// @param line  1-based line number, 0 for the whole file
    /// @param problem  what is wrong, e.g. "expected 10 fields, got 7"
    /// @param column  1-based character column, 0 if not meaningful
    FileFormatError(std::string file, std::size_t line, std::string problem, std::size_t column = 0);

    [[nodiscard]] const std::string& file() const noexcept { return m_file; }
    [[nodiscard]] std::size_t line() const noexcept { return m_line; }
    [[nodiscard]] std::size_t column() const noexcept { return m_column; }
    [[nodiscard]] const std::string& problem() const noexcept { return m_problem; }

private:
    std::string m_file;
    std::size_t m_line;
    std::size_t m_column;
    std::string m_problem;
};

/// One column the caller needs.
struct CsvColumn {
    std::string name;       ///< header name, matched exactly (case-sensitive)
    bool allowNan = false;  ///< accept `nan`/`NaN` cells (stored as quiet NaN)
};

/// What to read and which checks to apply.
struct CsvReadOptions {
    /// Required columns, in the order they are stored in CsvTable. Empty: all
    /// header columns, none allowing NaN.
    std::vector<CsvColumn> columns;
    /// Name of a required column whose values must be strictly increasing
    /// (e.g. "t"); empty for no check. NaN is never allowed in it. With
    /// `columns` empty, a header without it is a FileFormatError ("missing
    /// column"); otherwise it must be one of `columns` (std::invalid_argument:
    /// a caller bug).
    std::string strictlyIncreasing;
    /// Minimum number of data rows; fewer is an error.
    std::size_t minRows = 0;
};

/// The parsed values of the requested columns, row-major.
struct CsvTable {
    std::vector<std::string> columns;    ///< names, in requested order
    std::vector<double> values;          ///< rows() × columns.size(), row-major
    std::vector<std::size_t> lineOfRow;  ///< 1-based file line of each row

    [[nodiscard]] std::size_t rows() const noexcept { return lineOfRow.size(); }
    [[nodiscard]] std::size_t cols() const noexcept { return columns.size(); }
    /// Value of row `r`, column `c` (unchecked).
    [[nodiscard]] double at(std::size_t r, std::size_t c) const noexcept { return values[r * columns.size() + c]; }
    /// Row `r` as a span of cols() values (unchecked).
    [[nodiscard]] std::span<const double> row(std::size_t r) const noexcept {
        return {values.data() + r * columns.size(), columns.size()};
    }
    /// Index of column `name`. @throws std::out_of_range if it was not requested.
    [[nodiscard]] std::size_t columnIndex(std::string_view name) const;
    /// A copy of one column. @throws std::out_of_range if it was not requested.
    [[nodiscard]] std::vector<double> column(std::string_view name) const;
};

/// Parses CSV text. `fileName` is used in error messages only.
/// @throws FileFormatError on any problem.
CsvTable parseCsv(std::string_view text, const std::string& fileName, const CsvReadOptions& options);

/// Reads and parses a file (the whole file is read at once).
/// @throws FileFormatError if the file cannot be read or is malformed; the
///         message names the path as given.
CsvTable readCsv(const std::filesystem::path& file, const CsvReadOptions& options);

/// Reads a CSV file row by row in constant memory (blocks of kBlockBytes): the
/// same format, checks and messages as readCsv (a blank line is an error only
/// when a row follows it; `minRows` is checked when next() reaches the end).
/// For session streams of any length (an hour-long recording is ~90 MB).
class CsvRowReader {
public:
    static constexpr std::size_t kBlockBytes = std::size_t{1} << 18;

    /// Opens `file` and reads its header.
    /// @throws FileFormatError if it cannot be read, is empty or lacks a column.
    CsvRowReader(const std::filesystem::path& file, const CsvReadOptions& options);
    ~CsvRowReader();
    CsvRowReader(CsvRowReader&&) noexcept;
    CsvRowReader& operator=(CsvRowReader&&) noexcept;

    /// Reads the next row; false at the end of the file.
    /// @throws FileFormatError on a malformed row (or too few rows at the end).
    bool next();
    /// The last row read: cols() values in the order of `columns()`.
    [[nodiscard]] std::span<const double> row() const noexcept;
    /// 1-based file line of the last row read.
    [[nodiscard]] std::size_t line() const noexcept;
    [[nodiscard]] std::size_t rowsRead() const noexcept;
    [[nodiscard]] const std::vector<std::string>& columns() const noexcept;
    /// The path as given (for messages).
    [[nodiscard]] const std::string& fileName() const noexcept;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

/// Reads a whole file into a string.
/// @throws FileFormatError (line 0) if it cannot be opened or read.
std::string readTextFile(const std::filesystem::path& file);

}  // namespace armrehab::core::io
