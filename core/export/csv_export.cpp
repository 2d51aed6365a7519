// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/export/csv_export.h"

#include "core/export/text_file.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace armrehab::core {
namespace {

constexpr double kRadToDeg = 180.0 / EIGEN_PI;
const char* const kJointNames[kArmDof] = {"shoulder_abduction", "shoulder_flexion", "shoulder_rotation",
                                          "elbow_flexion", "forearm_pronation"};

std::string num(double v, int decimals) {
    if (!std::isfinite(v)) return {};
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}
std::string num(const std::optional<double>& v, int decimals) { return v ? num(*v, decimals) : std::string(); }

void appendRom(std::vector<std::string>& row, const ExportRom& rom) {
    for (const auto& r : rom) {
        if (r) {
            row.push_back(num(r->minRad * kRadToDeg, 3));
            row.push_back(num(r->maxRad * kRadToDeg, 3));
            row.push_back(num(r->rangeRad() * kRadToDeg, 3));
        } else {
            row.insert(row.end(), 3, std::string());
        }
    }
}

void appendRomHeader(std::vector<std::string>& h) {
    for (const char* j : kJointNames) {
        h.push_back(std::string(j) + "_min_deg");
        h.push_back(std::string(j) + "_max_deg");
        h.push_back(std::string(j) + "_rom_deg");
    }
}

/// One CSV file: the header at creation, then a row per write() (RFC 4180, CRLF).
class CsvFile {
public:
    CsvFile(const std::filesystem::path& file, const std::vector<std::string>& header) : m_file(file) { write(header); }
    void write(const std::vector<std::string>& fields) {
        std::string& buf = m_file.buffer();
        for (std::size_t i = 0; i < fields.size(); ++i) {
            if (i > 0) buf += ',';
            buf += csvField(fields[i]);
        }
        buf += "\r\n";
        m_file.flushIfLarge();
    }
    void close() { m_file.close(); }

private:
    BufferedTextFile m_file;
};

}  // namespace

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
    std::string out = "\"";
    for (char c : text) {
        if (c == '"') out += '"';
        out += c;
    }
    out += '"';
    return out;
}

std::vector<std::string> trialsCsvHeader() {
    std::vector<std::string> h{"patient_id", "session_id", "session_start_utc", "arm_side", "trial",
                               "trunk_restraint", "status", "start_s", "end_s", "duration_s", "movements",
                               "valid_samples", "total_samples"};
    appendRomHeader(h);
    h.insert(h.end(), {"max_shoulder_displacement_m", "compensation_events", "compensation_alerts",
                       "compensation_cautions"});
    return h;
}

std::vector<std::string> movementsCsvHeader() {
    std::vector<std::string> h{"patient_id", "session_id", "session_start_utc", "trial", "trunk_restraint",
                               "movement", "target", "start_s", "end_s", "duration_s"};
    appendRomHeader(h);
    h.insert(h.end(), {"max_shoulder_displacement_m", "compensation"});
    return h;
}

CsvExportCounts writeSummaryCsv(const std::filesystem::path& dir, const ExportDataset& data) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error(dir.string() + ": cannot create the folder: " + ec.message());
    CsvFile trials(dir / "trials.csv", trialsCsvHeader());
    CsvFile movements(dir / "movements.csv", movementsCsvHeader());
    CsvExportCounts counts;
    for (const ExportSession& s : data.sessions) {
        for (const ExportTrial& t : s.trials) {
            std::vector<std::string> row{data.patient.id,
                                         s.id,
                                         s.startedAtUtc,
                                         std::string(toString(s.side)),
                                         std::to_string(t.trialIndex),
                                         t.trunkRestraint ? "1" : "0",
                                         t.status,
                                         num(t.startS, 3),
                                         num(t.endS, 3),
                                         (t.startS && t.endS) ? num(*t.endS - *t.startS, 3) : std::string(),
                                         std::to_string(t.movementsDetected),
                                         t.validSamples ? std::to_string(*t.validSamples) : std::string(),
                                         t.totalSamples ? std::to_string(*t.totalSamples) : std::string()};
            appendRom(row, t.rom);
            std::size_t alerts = 0;
            std::size_t cautions = 0;
            for (const auto& e : t.compensationEvents) {
                alerts += e.level == "alert" ? 1 : 0;
                cautions += e.level == "caution" ? 1 : 0;
            }
            row.push_back(num(t.maxShoulderDisplacementM, 4));
            row.push_back(std::to_string(t.compensationEvents.size()));
            row.push_back(std::to_string(alerts));
            row.push_back(std::to_string(cautions));
            trials.write(row);
            ++counts.trials;
            for (const ExportMovement& m : t.movements) {
                std::vector<std::string> mr{data.patient.id,
                                            s.id,
                                            s.startedAtUtc,
                                            std::to_string(t.trialIndex),
                                            t.trunkRestraint ? "1" : "0",
                                            std::to_string(m.index + 1),
                                            m.target ? std::to_string(*m.target) : std::string(),
                                            num(m.startS, 3),
                                            num(m.endS, 3),
                                            (m.startS && m.endS) ? num(*m.endS - *m.startS, 3) : std::string()};
                appendRom(mr, m.rom);
                mr.push_back(num(m.maxShoulderDisplacementM, 4));
                mr.push_back(m.compensation.empty() ? "none" : m.compensation);
                movements.write(mr);
                ++counts.movements;
            }
        }
    }
    trials.close();
    movements.close();
    return counts;
}

}  // namespace armrehab::core
