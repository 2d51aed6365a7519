// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/session/session_events.h"

#include "core/io/csv_writer.h"

#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <utility>

namespace armrehab::core {

namespace {

using io::FileFormatError;

constexpr std::array<std::pair<SessionEventKind, std::string_view>, 11> kKindNames{{
    {SessionEventKind::TrialStart, "trial_start"},
    {SessionEventKind::TargetShown, "target_shown"},
    {SessionEventKind::TargetReached, "target_reached"},
    {SessionEventKind::TargetPicked, "target_picked"},
    {SessionEventKind::TargetDelivered, "target_delivered"},
    {SessionEventKind::TrialPause, "trial_pause"},
    {SessionEventKind::TrialResume, "trial_resume"},
    {SessionEventKind::TrialEnd, "trial_end"},
    {SessionEventKind::TrialAbort, "trial_abort"},
    {SessionEventKind::CalibrationStart, "calibration_start"},
    {SessionEventKind::CalibrationEnd, "calibration_end"},
}};

constexpr std::array<std::string_view, 4> kColumns{"t", "kind", "target", "trial"};

std::string_view trim(std::string_view s) noexcept {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
}

std::string quoteCell(std::string_view cell) {
    constexpr std::size_t kMax = 40;
    std::string out = "'";
    for (std::size_t i = 0; i < cell.size() && i < kMax; ++i) {
        const auto c = static_cast<unsigned char>(cell[i]);
        out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
    }
    if (cell.size() > kMax) out += "...";
    out += "'";
    return out;
}

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    while (true) {
        const std::size_t comma = line.find(',');
        fields.push_back(trim(line.substr(0, comma)));
        if (comma == std::string_view::npos) break;
        line.remove_prefix(comma + 1);
    }
    return fields;
}

bool parseDouble(std::string_view cell, double& value) noexcept {
    if (cell.empty()) return false;
    const char* first = cell.data();
    const char* last = cell.data() + cell.size();
    if (*first == '+') {
        ++first;
        if (first == last || *first == '-' || *first == '+') return false;
    }
    const auto [ptr, ec] = std::from_chars(first, last, value);
    return ec == std::errc() && ptr == last && std::isfinite(value);
}

bool parseInt(std::string_view cell, int& value) noexcept {
    if (cell.empty()) return false;
    const char* first = cell.data();
    const char* last = cell.data() + cell.size();
    if (*first == '+') {
        ++first;
        if (first == last || *first == '-' || *first == '+') return false;
    }
    const auto [ptr, ec] = std::from_chars(first, last, value);
    return ec == std::errc() && ptr == last;
}

std::string numberText(double v) {
    std::string s;
    io::appendNumber(s, v, io::CsvNumberFormat{});
    return s;
}

}  // namespace

std::string_view eventKindName(SessionEventKind kind) noexcept {
    for (const auto& [k, name] : kKindNames) {
        if (k == kind) return name;
    }
    return "unknown";
}

std::optional<SessionEventKind> parseEventKind(std::string_view name) noexcept {
    for (const auto& [k, n] : kKindNames) {
        if (n == name) return k;
    }
    return std::nullopt;
}

EventsReadResult parseEventsCsv(std::string_view text, const std::string& fileName) {
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
        throw FileFormatError(fileName, 1, "expected a header line, got an empty file");
    }

    // Lines without their ends; trailing blank lines are dropped, a blank line
    // anywhere else is an error (as in the numeric stream reader).
    std::vector<std::string_view> lines;
    for (std::size_t pos = 0; pos <= text.size();) {
        const std::size_t nl = text.find('\n', pos);
        std::string_view line = text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        lines.push_back(line);
        if (nl == std::string_view::npos) break;
        pos = nl + 1;
    }
    while (!lines.empty() && trim(lines.back()).empty()) lines.pop_back();

    const std::vector<std::string_view> header = splitFields(lines.front());
    std::array<std::size_t, kColumns.size()> fieldOf{};
    for (std::size_t c = 0; c < kColumns.size(); ++c) {
        std::size_t found = header.size();
        for (std::size_t f = 0; f < header.size(); ++f) {
            if (header[f] != kColumns[c]) continue;
            if (found != header.size()) {
                throw FileFormatError(fileName, 1, "expected column '" + std::string(kColumns[c]) +
                                                       "' once, got it more than once in the header");
            }
            found = f;
        }
        if (found == header.size()) {
            throw FileFormatError(fileName, 1, "missing column '" + std::string(kColumns[c]) + "' (expected header " +
                                                   "t,kind,target,trial, got " +
                                                   quoteCell(lines.front()) + ")");
        }
        fieldOf[c] = found;
    }

    EventsReadResult result;
    bool haveT = false;
    double lastT = 0.0;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const std::size_t lineNo = i + 1;
        if (trim(lines[i]).empty()) throw FileFormatError(fileName, lineNo, "expected an event row, got an empty line");
        const std::vector<std::string_view> fields = splitFields(lines[i]);
        if (fields.size() != header.size()) {
            throw FileFormatError(fileName, lineNo, "expected " + std::to_string(header.size()) + " fields, got " +
                                                        std::to_string(fields.size()));
        }
        const std::optional<SessionEventKind> kind = parseEventKind(fields[fieldOf[1]]);
        if (!kind) {
            ++result.ignoredRows;  // a kind of a newer writer: ignored (contract)
            continue;
        }
        SessionEvent ev;
        ev.kind = *kind;
        if (!parseDouble(fields[fieldOf[0]], ev.tS)) {
            throw FileFormatError(fileName, lineNo, "expected a finite time t in seconds, got " +
                                                        quoteCell(fields[fieldOf[0]]));
        }
        if (haveT && ev.tS < lastT) {
            throw FileFormatError(fileName, lineNo, "expected t non-decreasing (≥ " + numberText(lastT) + " s), got " +
                                                        numberText(ev.tS) + " s");
        }
        if (!parseInt(fields[fieldOf[2]], ev.target) || ev.target < -1) {
            throw FileFormatError(fileName, lineNo, "expected a target index ≥ -1 (integer), got " +
                                                        quoteCell(fields[fieldOf[2]]));
        }
        if (!parseInt(fields[fieldOf[3]], ev.trial) || ev.trial < 1) {
            throw FileFormatError(fileName, lineNo, "expected a trial index ≥ 1 (integer), got " +
                                                        quoteCell(fields[fieldOf[3]]));
        }
        haveT = true;
        lastT = ev.tS;
        result.events.push_back(ev);
        result.lines.push_back(lineNo);
    }
    return result;
}

EventsReadResult readEventsCsv(const std::filesystem::path& file) {
    return parseEventsCsv(io::readTextFile(file), file.string());
}

std::optional<EventsReadResult> readSessionEvents(const std::filesystem::path& sessionDir) {
    const std::filesystem::path file = sessionDir / "events.csv";
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return std::nullopt;
    return readEventsCsv(file);
}

void validateEvents(const std::vector<SessionEvent>& events) {
    for (std::size_t i = 0; i < events.size(); ++i) {
        const SessionEvent& e = events[i];
        const std::string where = "event " + std::to_string(i) + ": ";
        if (!std::isfinite(e.tS)) throw std::invalid_argument(where + "expected a finite time, got " + std::to_string(e.tS));
        if (i > 0 && e.tS < events[i - 1].tS) {
            throw std::invalid_argument(where + "expected t non-decreasing (≥ " + numberText(events[i - 1].tS) +
                                        " s), got " + numberText(e.tS) + " s");
        }
        if (e.target < -1) throw std::invalid_argument(where + "expected target ≥ -1, got " + std::to_string(e.target));
        if (e.trial < 1) throw std::invalid_argument(where + "expected trial ≥ 1, got " + std::to_string(e.trial));
        if (!parseEventKind(eventKindName(e.kind))) {
            throw std::invalid_argument(where + "expected a known kind, got value " +
                                        std::to_string(static_cast<int>(e.kind)));
        }
    }
}

EventsCsvWriter::EventsCsvWriter(const std::filesystem::path& file)
    : m_path(file), m_out(file, std::ios::binary | std::ios::trunc) {
    if (!m_out) {
        const int err = errno;
        throw std::runtime_error(m_path.string() + ": cannot create file (" + std::strerror(err) + ")");
    }
    m_out << "t,kind,target,trial\n";
    m_out.flush();
    if (!m_out) throw std::runtime_error(m_path.string() + ": write failed");
}

EventsCsvWriter::~EventsCsvWriter() {
    try {
        close();
    } catch (...) {  // NOLINT(bugprone-empty-catch): destructors must not throw; call close() to see errors
    }
}

void EventsCsvWriter::append(const SessionEvent& event) {
    if (m_closed) throw std::runtime_error(m_path.string() + ": append after close");
    if (m_rows > 0 && event.tS < m_lastT) {
        throw std::invalid_argument(m_path.string() + ": expected t non-decreasing (≥ " + numberText(m_lastT) +
                                    " s), got " + numberText(event.tS) + " s");
    }
    try {
        validateEvents({event});
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(m_path.string() + ": row " + std::to_string(m_rows + 1) + ": " + e.what());
    }
    std::string row;
    io::appendNumber(row, event.tS, io::CsvNumberFormat{});
    row += ',';
    row += eventKindName(event.kind);
    row += ',';
    row += std::to_string(event.target);
    row += ',';
    row += std::to_string(event.trial);
    row += '\n';
    m_out << row;
    m_out.flush();
    if (!m_out) throw std::runtime_error(m_path.string() + ": write failed at row " + std::to_string(m_rows + 1));
    m_lastT = event.tS;
    ++m_rows;
}

void EventsCsvWriter::close() {
    if (m_closed) return;
    m_closed = true;
    m_out.flush();
    const bool ok = static_cast<bool>(m_out);
    m_out.close();
    if (!ok || m_out.fail()) throw std::runtime_error(m_path.string() + ": write failed while closing");
}

void writeEventsCsv(const std::filesystem::path& file, const std::vector<SessionEvent>& events) {
    validateEvents(events);
    EventsCsvWriter writer(file);
    for (const SessionEvent& e : events) writer.append(e);
    writer.close();
}

}  // namespace armrehab::core
