// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/io/csv_reader.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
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

/// Exact powers of ten as doubles (10^22 is the largest one that is exact).
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/// The common case of a decimal number — at most 15 significant digits and a
/// power of ten within ±22 — in one exactly rounded multiplication or
/// division of two exact doubles (Clinger's fast path): the same double
/// std::from_chars gives, at a fraction of its cost. Returns false for
/// anything else (more digits, large exponents, malformed text), which the
/// caller leaves to std::from_chars.
/// Scans one decimal number from `p` as far as it goes (`stop`: the first
/// character after it); false when it is not a fast-path number.
bool scanDecimalFast(const char* p, const char* last, double& value, const char*& stop) noexcept {
    bool negative = false;
    if (p != last && *p == '-') {
        negative = true;
        ++p;
    }
    std::uint64_t mantissa = 0;
    int digits = 0;      // significant digits in mantissa
    int exponent = 0;    // power of ten to apply to mantissa
    bool anyDigit = false;
    for (; p != last && *p >= '0' && *p <= '9'; ++p) {
        anyDigit = true;
        if (mantissa == 0 && *p == '0') continue;  // leading zeros
        if (++digits > 15) return false;
        mantissa = mantissa * 10 + static_cast<std::uint64_t>(*p - '0');
    }
    if (p != last && *p == '.') {
        ++p;
        for (; p != last && *p >= '0' && *p <= '9'; ++p) {
            anyDigit = true;
            --exponent;
            if (mantissa == 0 && *p == '0') continue;
            if (++digits > 15) return false;
            mantissa = mantissa * 10 + static_cast<std::uint64_t>(*p - '0');
        }
    }
    if (!anyDigit) return false;
    if (p != last && (*p == 'e' || *p == 'E')) {
        ++p;
        bool negExp = false;
        if (p != last && (*p == '+' || *p == '-')) {
            negExp = *p == '-';
            ++p;
        }
        if (p == last) return false;
        int e = 0;
        for (; p != last && *p >= '0' && *p <= '9'; ++p) {
            if (e > 1000) return false;
            e = e * 10 + (*p - '0');
        }
        exponent += negExp ? -e : e;
    }
    stop = p;
    double v = static_cast<double>(mantissa);  // exact: < 10^15 < 2^53
    if (mantissa != 0) {
        if (exponent < -22 || exponent > 22) return false;
        v = exponent < 0 ? v / kPow10[-exponent] : v * kPow10[exponent];
    }
    value = negative ? -v : v;
    return true;
}

bool parseDecimalFast(const char* p, const char* last, double& value) noexcept {
    const char* stop = nullptr;
    return scanDecimalFast(p, last, value, stop) && stop == last;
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
    if (parseDecimalFast(first, last, value)) return true;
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

namespace {

/// The header of a CSV file and the per-row checks, shared by parseCsv and
/// CsvRowReader so that both read exactly the same format.
class RowSchema {
public:
    RowSchema(std::string_view headerText, const std::string& fileName, const CsvReadOptions& options)
        : m_file(fileName) {
        std::string_view rest = headerText;
        while (true) {
            const std::size_t comma = rest.find(',');
            m_names.emplace_back(trim(rest.substr(0, comma)));
            if (comma == std::string_view::npos) break;
            rest.remove_prefix(comma + 1);
        }
        m_fieldCount = m_names.size();
        m_wanted = options.columns;
        if (m_wanted.empty()) {
            for (const auto& n : m_names) {
                if (n.empty()) throw FileFormatError(fileName, 1, "expected a column name, got an empty header field");
                m_wanted.push_back({n, false});
            }
        }
        // Map requested columns to field positions; a duplicated requested name is ambiguous.
        std::vector<std::size_t> fieldOfCol(m_wanted.size());
        for (std::size_t c = 0; c < m_wanted.size(); ++c) {
            std::size_t found = m_fieldCount;
            for (std::size_t f = 0; f < m_fieldCount; ++f) {
                if (m_names[f] == m_wanted[c].name) {
                    if (found != m_fieldCount) {
                        throw FileFormatError(fileName, 1, "expected column '" + m_wanted[c].name +
                                                               "' once, got it more than once in the header");
                    }
                    found = f;
                }
            }
            if (found == m_fieldCount) {
                std::string headerCopy = std::string(headerText.substr(0, 200));
                throw FileFormatError(fileName, 1,
                                      "missing column '" + m_wanted[c].name + "' (header: " + headerCopy + ")");
            }
            fieldOfCol[c] = found;
        }
        m_increasingCol = m_wanted.size();
        if (!options.strictlyIncreasing.empty()) {
            for (std::size_t c = 0; c < m_wanted.size(); ++c) {
                if (m_wanted[c].name == options.strictlyIncreasing) m_increasingCol = c;
            }
            if (m_increasingCol == m_wanted.size() && options.columns.empty()) {
                // Reading all header columns, the required one is missing from the file: a
                // problem of the input, not of the caller.
                throw FileFormatError(fileName, 1, "missing column '" + options.strictlyIncreasing + "' (header: " +
                                                       std::string(headerText.substr(0, 200)) + ")");
            }
            if (m_increasingCol == m_wanted.size()) {
                throw std::invalid_argument("parseCsv: strictlyIncreasing column '" + options.strictlyIncreasing +
                                            "' is not among the requested columns");
            }
        }
        // Per field: which requested column it feeds (or none), so each line is one pass.
        m_colOfField.assign(m_fieldCount, kSkip);
        for (std::size_t c = 0; c < m_wanted.size(); ++c) m_colOfField[fieldOfCol[c]] = c;
    }

    [[nodiscard]] std::size_t cols() const noexcept { return m_wanted.size(); }
    [[nodiscard]] std::size_t fieldCount() const noexcept { return m_fieldCount; }
    [[nodiscard]] const std::vector<CsvColumn>& wanted() const noexcept { return m_wanted; }

    /// Parses one non-blank data line into `rowValues` (cols() values) and
    /// checks the strictly increasing column. @throws FileFormatError.
    void parse(const Line& line, std::size_t lineNo, double* rowValues) {
        std::size_t field = 0;
        std::size_t start = 0;
        const std::string_view s = line.text;
        bool tooMany = false;
        while (true) {
            // Fast path (issue 9: reading was a fifth of `reconstruct`): a plain
            // decimal cell, read in one pass up to its comma or the line's end.
            // Anything else (spaces, '+', nan, long or malformed numbers) takes
            // the general path below, which gives the same value or message.
            if (field < m_fieldCount && m_colOfField[field] != kSkip) {
                const char* lineEnd = s.data() + s.size();
                const char* stop = nullptr;
                double v = 0.0;
                if (scanDecimalFast(s.data() + start, lineEnd, v, stop) && (stop == lineEnd || *stop == ',')) {
                    rowValues[m_colOfField[field]] = v;
                    ++field;
                    if (stop == lineEnd) break;
                    start = static_cast<std::size_t>(stop - s.data()) + 1;
                    continue;
                }
            }
            const void* commaPtr = std::memchr(s.data() + start, ',', s.size() - start);
            const std::size_t end =
                commaPtr == nullptr ? s.size() : static_cast<std::size_t>(static_cast<const char*>(commaPtr) - s.data());
            if (field >= m_fieldCount) {
                tooMany = true;
            } else if (const std::size_t c = m_colOfField[field]; c != kSkip) {
                const std::string_view cell = s.substr(start, end - start);
                if (!parseNumber(cell, m_wanted[c].allowNan, rowValues[c])) {
                    // A short last line is reported as truncation rather than as a bad cell.
                    if (!line.terminated) {
                        std::size_t fields = 1 + static_cast<std::size_t>(std::count(s.begin(), s.end(), ','));
                        if (fields != m_fieldCount) {
                            throw FileFormatError(m_file, lineNo, "truncated last line: expected " +
                                                                      std::to_string(m_fieldCount) + " fields, got " +
                                                                      std::to_string(fields));
                        }
                    }
                    const std::string expected = m_wanted[c].allowNan ? "a number or nan" : "a number";
                    throw FileFormatError(m_file, lineNo, "column '" + m_wanted[c].name + "': expected " + expected +
                                                              ", got " + quoteCell(trim(cell)));
                }
            }
            ++field;
            if (commaPtr == nullptr) break;
            start = end + 1;
        }
        if (tooMany || field != m_fieldCount) {
            const std::string prefix = (!line.terminated && field < m_fieldCount) ? "truncated last line: " : "";
            throw FileFormatError(m_file, lineNo, prefix + "expected " + std::to_string(m_fieldCount) +
                                                      " fields, got " + std::to_string(field));
        }
        if (m_increasingCol != m_wanted.size()) {
            const double t = rowValues[m_increasingCol];
            if (std::isnan(t)) {
                throw FileFormatError(m_file, lineNo, "column '" + m_wanted[m_increasingCol].name +
                                                          "': expected a number, got nan");
            }
            if (m_previousLine != 0 && !(t > m_previous)) {
                char buf[64];
                const auto r1 = std::to_chars(buf, buf + sizeof buf, m_previous);
                const std::string prevText(buf, r1.ptr);
                const auto r2 = std::to_chars(buf, buf + sizeof buf, t);
                const std::string curText(buf, r2.ptr);
                throw FileFormatError(m_file, lineNo, "column '" + m_wanted[m_increasingCol].name +
                                                          "': expected a value greater than " + prevText + " (line " +
                                                          std::to_string(m_previousLine) + "), got " + curText);
            }
            m_previous = t;
            m_previousLine = lineNo;
        }
    }

    [[noreturn]] void emptyLine(std::size_t lineNo) const {
        throw FileFormatError(m_file, lineNo, "expected " + std::to_string(m_fieldCount) + " fields, got an empty line");
    }

private:
    static constexpr std::size_t kSkip = std::numeric_limits<std::size_t>::max();
    std::string m_file;
    std::vector<std::string> m_names;
    std::size_t m_fieldCount = 0;
    std::vector<CsvColumn> m_wanted;
    std::vector<std::size_t> m_colOfField;
    std::size_t m_increasingCol = 0;
    double m_previous = 0.0;
    std::size_t m_previousLine = 0;
};

[[noreturn]] void tooFewRows(const std::string& fileName, std::size_t minRows, std::size_t rows) {
    throw FileFormatError(fileName, 0, "expected at least " + std::to_string(minRows) + " data row(s), got " +
                                           std::to_string(rows));
}

}  // namespace

CsvTable parseCsv(std::string_view text, const std::string& fileName, const CsvReadOptions& options) {
    // UTF-8 byte-order mark (spreadsheet exports).
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    if (isBlank(text) || text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
        throw FileFormatError(fileName, 1, "expected a header line, got an empty file");
    }

    std::size_t pos = 0;
    const Line header = nextLine(text, pos);
    if (isBlank(header.text)) throw FileFormatError(fileName, 1, "expected a header line, got an empty line");
    RowSchema schema(header.text, fileName, options);

    CsvTable table;
    table.columns.reserve(schema.cols());
    for (const auto& w : schema.wanted()) table.columns.push_back(w.name);
    // Counting line ends (memchr, a fraction of the parse time) gives an upper
    // bound on the rows, so the output is allocated once and never moved.
    std::size_t estimate = 1;
    for (const char* p = text.data() + pos; (p = static_cast<const char*>(std::memchr(
                                                 p, '\n', static_cast<std::size_t>(text.data() + text.size() - p)))) != nullptr;
         ++p) {
        ++estimate;
    }
    table.values.reserve(estimate * schema.cols());
    table.lineOfRow.reserve(estimate);

    std::vector<double> rowValues(schema.cols());
    std::size_t lineNo = 1;
    while (pos < text.size()) {
        ++lineNo;
        const Line line = nextLine(text, pos);
        if (isBlank(line.text)) {
            // Tolerated only if everything after it is blank too (trailing empty lines).
            if (text.find_first_not_of(" \t\r\n", pos) == std::string_view::npos) break;
            schema.emptyLine(lineNo);
        }
        schema.parse(line, lineNo, rowValues.data());
        table.values.insert(table.values.end(), rowValues.begin(), rowValues.end());
        table.lineOfRow.push_back(lineNo);
    }
    if (table.rows() < options.minRows) tooFewRows(fileName, options.minRows, table.rows());
    return table;
}

// ---------------------------------------------------------------- CsvRowReader

struct CsvRowReader::Impl {
    std::string file;
    CsvReadOptions options;
    std::ifstream in;
    std::string buf;
    std::size_t pos = 0;
    bool eof = false;
    std::size_t lineNo = 0;
    std::size_t rows = 0;
    std::size_t pendingBlank = 0;  ///< line of a blank line not yet known to be trailing
    std::optional<RowSchema> schema;
    std::vector<std::string> columns;
    std::vector<double> row;

    /// Makes sure a whole line (or the end of the file) lies in buf from pos.
    void fill() {
        while (!eof && std::memchr(buf.data() + pos, '\n', buf.size() - pos) == nullptr) {
            buf.erase(0, pos);
            pos = 0;
            const std::size_t old = buf.size();
            buf.resize(old + kBlockBytes);
            in.read(buf.data() + old, static_cast<std::streamsize>(kBlockBytes));
            const auto got = static_cast<std::size_t>(in.gcount());
            buf.resize(old + got);
            if (got < kBlockBytes) {
                if (in.bad()) throw FileFormatError(file, 0, "cannot read file");
                eof = true;
            }
        }
    }
    bool atEnd() {
        fill();
        return pos >= buf.size();
    }
    Line next() {
        fill();
        return nextLine(buf, pos);
    }
};

CsvRowReader::CsvRowReader(const std::filesystem::path& file, const CsvReadOptions& options)
    : m_impl(std::make_unique<Impl>()) {
    Impl& d = *m_impl;
    d.file = file.string();
    d.options = options;
    std::error_code ec;
    if (std::filesystem::is_directory(file, ec)) throw FileFormatError(d.file, 0, "expected a file, got a directory");
    d.in.open(file, std::ios::binary);
    if (!d.in) {
        const int err = errno;
        throw FileFormatError(d.file, 0, std::string("cannot open file (") + std::strerror(err) + ")");
    }
    d.fill();
    if (d.buf.size() >= 3 && std::string_view(d.buf).substr(0, 3) == "\xEF\xBB\xBF") d.pos = 3;
    if (d.atEnd()) throw FileFormatError(d.file, 1, "expected a header line, got an empty file");
    const Line header = d.next();
    d.lineNo = 1;
    if (isBlank(header.text)) {
        // An empty file (blank lines only) or an empty first line.
        while (!d.atEnd()) {
            if (!isBlank(d.next().text)) throw FileFormatError(d.file, 1, "expected a header line, got an empty line");
        }
        throw FileFormatError(d.file, 1, "expected a header line, got an empty file");
    }
    d.schema.emplace(header.text, d.file, options);
    for (const auto& w : d.schema->wanted()) d.columns.push_back(w.name);
    d.row.assign(d.schema->cols(), 0.0);
}

CsvRowReader::~CsvRowReader() = default;
CsvRowReader::CsvRowReader(CsvRowReader&&) noexcept = default;
CsvRowReader& CsvRowReader::operator=(CsvRowReader&&) noexcept = default;

bool CsvRowReader::next() {
    Impl& d = *m_impl;
    while (!d.atEnd()) {
        const Line line = d.next();
        ++d.lineNo;
        if (isBlank(line.text)) {
            // Tolerated only if everything after it is blank too (trailing empty lines).
            if (d.pendingBlank == 0) d.pendingBlank = d.lineNo;
            continue;
        }
        if (d.pendingBlank != 0) d.schema->emptyLine(d.pendingBlank);
        d.schema->parse(line, d.lineNo, d.row.data());
        ++d.rows;
        return true;
    }
    if (d.rows < d.options.minRows) tooFewRows(d.file, d.options.minRows, d.rows);
    return false;
}

std::span<const double> CsvRowReader::row() const noexcept { return m_impl->row; }
std::size_t CsvRowReader::line() const noexcept { return m_impl->lineNo; }
std::size_t CsvRowReader::rowsRead() const noexcept { return m_impl->rows; }
const std::vector<std::string>& CsvRowReader::columns() const noexcept { return m_impl->columns; }
const std::string& CsvRowReader::fileName() const noexcept { return m_impl->file; }

CsvTable readCsv(const std::filesystem::path& file, const CsvReadOptions& options) {
    const std::string text = readTextFile(file);
    return parseCsv(text, file.string(), options);
}

}  // namespace armrehab::core::io
