// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/io/csv_reader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <system_error>

namespace armrehab::core::io {

namespace {

std::string composeMessage(const std::string& file, std::size_t line, std::size_t column, const std::string& problem) {
    if (line == 0) return file + ": " + problem;
    if (column == 0) return file + ":" + std::to_string(line) + ": " + problem;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + problem;
}

std::string_view trim(std::string_view s) noexcept {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

/// Shortened, printable copy of a cell for an error message.
std::string quoteCell(std::string_view cell) {
    constexpr std::size_t kMax = 40;
    std::string out = "'";
    for (std::size_t i = 0; i < cell.size() && i < kMax; ++i) {
        const unsigned char c = static_cast<unsigned char>(cell[i]);
        out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
    }
    if (cell.size() > kMax) out += "...";
    out += "'";
    return out;
}

bool isNanToken(std::string_view s) noexcept {
    return s.size() == 3 && (s[0] == 'n' || s[0] == 'N') && (s[1] == 'a' || s[1] == 'A') &&
           (s[2] == 'n' || s[2] == 'N');
}

/// Parses one numeric cell. Returns false if it is not a (finite, or allowed NaN) number.
bool parseNumber(std::string_view cell, bool allowNan, double& value) noexcept {
    cell = trim(cell);
    if (cell.empty()) return false;
    if (isNanToken(cell)) {
        if (!allowNan) return false;
        value = std::numeric_limits<double>::quiet_NaN();
        return true;
    }
    const char* first = cell.data();
    const char* last = cell.data() + cell.size();
    if (*first == '+') {
        ++first;
        // "+-1" or "+" alone are not numbers.
        if (first == last || *first == '-' || *first == '+') return false;
    }
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec != std::errc() || ptr != last) return false;
    // from_chars accepts "inf", "infinity" and "nan(...)": a finite sample is required.
    return std::isfinite(value);
}

struct Line {
    std::string_view text;  ///< without the line end
    bool terminated;        ///< ended with '\n'
};

/// Splits off the next line starting at `pos`; advances `pos`.
Line nextLine(std::string_view text, std::size_t& pos) noexcept {
    const std::size_t start = pos;
    const void* nl = std::memchr(text.data() + start, '\n', text.size() - start);
    std::size_t end;
    bool terminated;
    if (nl == nullptr) {
        end = text.size();
        pos = text.size();
        terminated = false;
    } else {
        end = static_cast<std::size_t>(static_cast<const char*>(nl) - text.data());
        pos = end + 1;
        terminated = true;
    }
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    return {line, terminated};
}

bool isBlank(std::string_view s) noexcept { return trim(s).empty(); }

}  // namespace

FileFormatError::FileFormatError(std::string file, std::size_t line, std::string problem, std::size_t column)
    : std::runtime_error(composeMessage(file, line, column, problem)),
      m_file(std::move(file)),
      m_line(line),
      m_column(column),
      m_problem(std::move(problem)) {}

std::size_t CsvTable::columnIndex(std::string_view name) const {
    const auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) throw std::out_of_range("CsvTable: no column '" + std::string(name) + "'");
    return static_cast<std::size_t>(it - columns.begin());
}

std::vector<double> CsvTable::column(std::string_view name) const {
    const std::size_t c = columnIndex(name);
    std::vector<double> out(rows());
    for (std::size_t r = 0; r < rows(); ++r) out[r] = at(r, c);
    return out;
}

std::string readTextFile(const std::filesystem::path& file) {
    const std::string name = file.string();
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) {
        throw FileFormatError(name, 0, "expected a file, got a directory");
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        const int err = errno;
        throw FileFormatError(name, 0, std::string("cannot open file (") + std::strerror(err) + ")");
    }
    in.seekg(0, std::ios::end);
    const std::streamoff size = in.tellg();
    if (size < 0) throw FileFormatError(name, 0, "cannot determine the file size");
    in.seekg(0, std::ios::beg);
    std::string text(static_cast<std::size_t>(size), '\0');
    if (size > 0 && !in.read(text.data(), size)) throw FileFormatError(name, 0, "cannot read file");
    return text;
}

CsvTable parseCsv(std::string_view text, const std::string& fileName, const CsvReadOptions& options) {
    // UTF-8 byte-order mark (spreadsheet exports).
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    if (isBlank(text) || text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
        throw FileFormatError(fileName, 1, "expected a header line, got an empty file");
    }

    std::size_t pos = 0;
    const Line header = nextLine(text, pos);
    if (isBlank(header.text)) throw FileFormatError(fileName, 1, "expected a header line, got an empty line");

    // Header names.
    std::vector<std::string_view> names;
    {
        std::string_view rest = header.text;
        while (true) {
            const std::size_t comma = rest.find(',');
            names.push_back(trim(rest.substr(0, comma)));
            if (comma == std::string_view::npos) break;
            rest.remove_prefix(comma + 1);
        }
    }
    const std::size_t fieldCount = names.size();

    std::vector<CsvColumn> wanted = options.columns;
    if (wanted.empty()) {
        for (const auto& n : names) {
            if (n.empty()) throw FileFormatError(fileName, 1, "expected a column name, got an empty header field");
            wanted.push_back({std::string(n), false});
        }
    }

    // Map requested columns to field positions; a duplicated requested name is ambiguous.
    std::vector<std::size_t> fieldOfCol(wanted.size());
    for (std::size_t c = 0; c < wanted.size(); ++c) {
        std::size_t found = fieldCount;
        for (std::size_t f = 0; f < fieldCount; ++f) {
            if (names[f] == wanted[c].name) {
                if (found != fieldCount) {
                    throw FileFormatError(fileName, 1, "expected column '" + wanted[c].name +
                                                           "' once, got it more than once in the header");
                }
                found = f;
            }
        }
        if (found == fieldCount) {
            std::string headerCopy = std::string(header.text.substr(0, 200));
            throw FileFormatError(fileName, 1, "missing column '" + wanted[c].name + "' (header: " + headerCopy + ")");
        }
        fieldOfCol[c] = found;
    }
    std::size_t increasingCol = wanted.size();
    if (!options.strictlyIncreasing.empty()) {
        for (std::size_t c = 0; c < wanted.size(); ++c) {
            if (wanted[c].name == options.strictlyIncreasing) increasingCol = c;
        }
        if (increasingCol == wanted.size() && options.columns.empty()) {
            // Reading all header columns, the required one is missing from the file: a
            // problem of the input, not of the caller.
            throw FileFormatError(fileName, 1, "missing column '" + options.strictlyIncreasing +
                                                   "' (header: " + std::string(header.text.substr(0, 200)) + ")");
        }
        if (increasingCol == wanted.size()) {
            throw std::invalid_argument("parseCsv: strictlyIncreasing column '" + options.strictlyIncreasing +
                                        "' is not among the requested columns");
        }
    }

    // Per field: which requested column it feeds (or none), so each line is one pass.
    constexpr std::size_t kSkip = std::numeric_limits<std::size_t>::max();
    std::vector<std::size_t> colOfField(fieldCount, kSkip);
    for (std::size_t c = 0; c < wanted.size(); ++c) colOfField[fieldOfCol[c]] = c;

    CsvTable table;
    table.columns.reserve(wanted.size());
    for (const auto& w : wanted) table.columns.push_back(w.name);
    // Counting line ends (memchr, a fraction of the parse time) gives an upper
    // bound on the rows, so the output is allocated once and never moved.
    std::size_t estimate = 1;
    for (const char* p = text.data() + pos; (p = static_cast<const char*>(std::memchr(
                                                 p, '\n', static_cast<std::size_t>(text.data() + text.size() - p)))) != nullptr;
         ++p) {
        ++estimate;
    }
    table.values.reserve(estimate * wanted.size());
    table.lineOfRow.reserve(estimate);

    const std::size_t nCols = wanted.size();
    std::vector<double> rowValues(nCols);
    std::size_t lineNo = 1;
    double previous = 0.0;
    std::size_t previousLine = 0;
    while (pos < text.size()) {
        ++lineNo;
        const Line line = nextLine(text, pos);
        if (isBlank(line.text)) {
            // Tolerated only if everything after it is blank too (trailing empty lines).
            if (text.find_first_not_of(" \t\r\n", pos) == std::string_view::npos) break;
            throw FileFormatError(fileName, lineNo, "expected " + std::to_string(fieldCount) +
                                                        " fields, got an empty line");
        }
        // Split and parse in one pass.
        std::size_t field = 0;
        std::size_t start = 0;
        const std::string_view s = line.text;
        bool tooMany = false;
        while (true) {
            const void* commaPtr = std::memchr(s.data() + start, ',', s.size() - start);
            const std::size_t end =
                commaPtr == nullptr ? s.size() : static_cast<std::size_t>(static_cast<const char*>(commaPtr) - s.data());
            if (field >= fieldCount) {
                tooMany = true;
            } else if (const std::size_t c = colOfField[field]; c != kSkip) {
                const std::string_view cell = s.substr(start, end - start);
                if (!parseNumber(cell, wanted[c].allowNan, rowValues[c])) {
                    // A short last line is reported as truncation rather than as a bad cell.
                    if (!line.terminated) {
                        std::size_t fields = 1 + static_cast<std::size_t>(std::count(s.begin(), s.end(), ','));
                        if (fields != fieldCount) {
                            throw FileFormatError(fileName, lineNo, "truncated last line: expected " +
                                                                        std::to_string(fieldCount) + " fields, got " +
                                                                        std::to_string(fields));
                        }
                    }
                    const std::string expected = wanted[c].allowNan ? "a number or nan" : "a number";
                    throw FileFormatError(fileName, lineNo, "column '" + wanted[c].name + "': expected " + expected +
                                                                ", got " + quoteCell(trim(cell)));
                }
            }
            ++field;
            if (commaPtr == nullptr) break;
            start = end + 1;
        }
        if (tooMany || field != fieldCount) {
            const std::string prefix = (!line.terminated && field < fieldCount) ? "truncated last line: " : "";
            throw FileFormatError(fileName, lineNo, prefix + "expected " + std::to_string(fieldCount) +
                                                        " fields, got " + std::to_string(field));
        }
        if (increasingCol != nCols) {
            const double t = rowValues[increasingCol];
            if (std::isnan(t)) {
                throw FileFormatError(fileName, lineNo, "column '" + wanted[increasingCol].name +
                                                            "': expected a number, got nan");
            }
            if (previousLine != 0 && !(t > previous)) {
                char buf[64];
                const auto r1 = std::to_chars(buf, buf + sizeof buf, previous);
                const std::string prevText(buf, r1.ptr);
                const auto r2 = std::to_chars(buf, buf + sizeof buf, t);
                const std::string curText(buf, r2.ptr);
                throw FileFormatError(fileName, lineNo, "column '" + wanted[increasingCol].name +
                                                            "': expected a value greater than " + prevText +
                                                            " (line " + std::to_string(previousLine) + "), got " +
                                                            curText);
            }
            previous = t;
            previousLine = lineNo;
        }
        table.values.insert(table.values.end(), rowValues.begin(), rowValues.end());
        table.lineOfRow.push_back(lineNo);
    }
    if (table.rows() < options.minRows) {
        throw FileFormatError(fileName, 0, "expected at least " + std::to_string(options.minRows) +
                                               " data row(s), got " + std::to_string(table.rows()));
    }
    return table;
}

CsvTable readCsv(const std::filesystem::path& file, const CsvReadOptions& options) {
    const std::string text = readTextFile(file);
    return parseCsv(text, file.string(), options);
}

}  // namespace armrehab::core::io
