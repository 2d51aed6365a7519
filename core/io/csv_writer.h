// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Minimal numeric CSV writer: a header line, then rows of doubles, '\n' line
// ends, C locale, NaN written as `nan`. Output is what csv_reader.h reads.

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

namespace armrehab::core::io {

/// How numbers are formatted.
struct CsvNumberFormat {
    /// Digits: with `fixed`, digits after the decimal point; otherwise
    /// significant digits. A negative value means the shortest text that reads
    /// back to the identical double (exact round trip).
    int precision = -1;
    bool fixed = false;  ///< fixed-point notation (never exponents)
};

/// Appends `value` formatted with `format` to `out` (NaN → "nan").
/// @throws std::invalid_argument for an infinite value.
void appendNumber(std::string& out, double value, const CsvNumberFormat& format);

/// Writes a CSV file row by row. Throws std::runtime_error naming the file if
/// it cannot be created or written; the file is complete after close() (or
/// destruction, which swallows errors: call close() to see them).
class CsvWriter {
public:
    /// Creates (truncates) `file` and writes the header.
    /// @throws std::runtime_error if the file cannot be created.
    CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& header,
              CsvNumberFormat format = {});
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;
    ~CsvWriter();

    /// Per-column formats (size must equal the header's); overrides the default.
    void setColumnFormats(std::vector<CsvNumberFormat> formats);
    /// One row. @throws std::invalid_argument if values.size() != header size.
    void writeRow(std::span<const double> values);
    void writeRow(std::initializer_list<double> values) { writeRow(std::span<const double>(values.begin(), values.size())); }
    /// Flushes and closes. @throws std::runtime_error on a write failure.
    void close();

    [[nodiscard]] std::size_t rowsWritten() const noexcept { return m_rows; }

private:
    void flushBuffer();

    std::filesystem::path m_path;
    std::ofstream m_out;
    std::size_t m_columns;
    std::vector<CsvNumberFormat> m_formats;
    std::string m_buffer;
    std::size_t m_rows = 0;
    bool m_closed = false;
};

}  // namespace armrehab::core::io
