// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/io/csv_writer.h"

#include <cstdint>

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace armrehab::core::io {

namespace {

constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};

/// Fixed notation with `precision` ≤ 15 decimals in integer arithmetic, the
/// bytes std::to_chars writes, at a fraction of its cost; false (the caller
/// uses to_chars) when it cannot be sure of the rounding. v·10^p is one
/// multiplication of exact doubles, off the exact product by at most half an
/// ulp; rounded to an integer it is exact unless the product lies within that
/// distance of a half-integer (a tie), which is left to to_chars.
bool appendFixedFast(std::string& out, double value, int precision) {
    if (precision < 0 || precision > 15) return false;
    const double scaled = std::abs(value) * kPow10[precision];
    if (!(scaled < 4.0e15)) return false;  // integers exact below 2^53; NaN falls out here too
    const double floorScaled = std::floor(scaled);
    const double frac = scaled - floorScaled;  // exact (Sterbenz)
    const double ulp = std::nextafter(scaled, 1e300) - scaled;
    if (std::abs(frac - 0.5) <= ulp) return false;
    auto n = static_cast<std::uint64_t>(floorScaled) + (frac > 0.5 ? 1U : 0U);
    char buf[40];
    char* end = buf + sizeof buf;
    char* p = end;
    for (int i = 0; i < precision; ++i) {
        *--p = static_cast<char>('0' + n % 10);
        n /= 10;
    }
    if (precision > 0) *--p = '.';
    do {
        *--p = static_cast<char>('0' + n % 10);
        n /= 10;
    } while (n != 0);
    if (std::signbit(value)) *--p = '-';
    std::string_view text(p, static_cast<std::size_t>(end - p));
    // "-0" and "-0.000" read back fine but look odd in files meant for people.
    if (text.size() > 1 && text.front() == '-' && text.find_first_not_of("-0.") == std::string_view::npos) {
        text.remove_prefix(1);
    }
    out.append(text);
    return true;
}

}  // namespace

void appendNumber(std::string& out, double value, const CsvNumberFormat& format) {
    if (std::isnan(value)) {
        out += "nan";
        return;
    }
    if (format.fixed && std::isfinite(value) && appendFixedFast(out, value, format.precision)) return;
    if (std::isinf(value)) throw std::invalid_argument("appendNumber: expected a finite value, got infinity");
    char buf[400];  // fixed notation of 1e308 with digits still fits
    std::to_chars_result r;
    if (format.precision < 0) {
        r = std::to_chars(buf, buf + sizeof buf, value);
    } else if (format.fixed) {
        r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, format.precision);
    } else {
        r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, format.precision);
    }
    if (r.ec != std::errc()) throw std::invalid_argument("appendNumber: value does not fit the format");
    // "-0" and "-0.000" read back fine but look odd in files meant for people.
    std::string_view text(buf, static_cast<std::size_t>(r.ptr - buf));
    if (text.size() > 1 && text.front() == '-' && text.find_first_not_of("-0.") == std::string_view::npos) {
        text.remove_prefix(1);
    }
    out.append(text);
}

CsvWriter::CsvWriter(const std::filesystem::path& file, const std::vector<std::string>& header,
                     CsvNumberFormat format)
    : m_path(file), m_columns(header.size()), m_formats(header.size(), format) {
    if (header.empty()) throw std::invalid_argument("CsvWriter: expected at least one column, got none");
    m_out.open(file, std::ios::binary | std::ios::trunc);
    if (!m_out) throw std::runtime_error(file.string() + ": cannot create file");
    for (std::size_t i = 0; i < header.size(); ++i) {
        if (i) m_buffer += ',';
        m_buffer += header[i];
    }
    m_buffer += '\n';
}

CsvWriter::~CsvWriter() {
    try {
        close();
    } catch (...) {
        // Destructors must not throw; close() reports errors to callers who ask.
    }
}

void CsvWriter::setColumnFormats(std::vector<CsvNumberFormat> formats) {
    if (formats.size() != m_columns) {
        throw std::invalid_argument("CsvWriter::setColumnFormats: expected " + std::to_string(m_columns) +
                                    " formats, got " + std::to_string(formats.size()));
    }
    m_formats = std::move(formats);
}

void CsvWriter::writeRow(std::span<const double> values) {
    if (values.size() != m_columns) {
        throw std::invalid_argument("CsvWriter::writeRow: expected " + std::to_string(m_columns) + " values, got " +
                                    std::to_string(values.size()));
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) m_buffer += ',';
        appendNumber(m_buffer, values[i], m_formats[i]);
    }
    m_buffer += '\n';
    ++m_rows;
    if (m_buffer.size() > (1u << 16)) flushBuffer();
}

void CsvWriter::flushBuffer() {
    if (m_buffer.empty()) return;
    m_out.write(m_buffer.data(), static_cast<std::streamsize>(m_buffer.size()));
    m_buffer.clear();
    if (!m_out) throw std::runtime_error(m_path.string() + ": write failed");
}

void CsvWriter::close() {
    if (m_closed) return;
    m_closed = true;
    flushBuffer();
    m_out.close();
    if (!m_out) throw std::runtime_error(m_path.string() + ": write failed on close");
}

}  // namespace armrehab::core::io
