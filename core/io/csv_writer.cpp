// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/io/csv_writer.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace armrehab::core::io {

void appendNumber(std::string& out, double value, const CsvNumberFormat& format) {
    if (std::isnan(value)) {
        out += "nan";
        return;
    }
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
