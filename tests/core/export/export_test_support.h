// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Small independent readers of the exported formats (written from the format
// descriptions in docs/exports.md and OpenSim's documentation, not from the
// writers' code) and a short simulated session shared by the export tests.
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace armrehab::core::exporttest {

inline std::string readText(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open " + file);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::string cur;
    for (char c : text) {
        if (c == '\n') {
            if (!cur.empty() && cur.back() == '\r') cur.pop_back();
            lines.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) lines.push_back(cur);
    return lines;
}

inline std::vector<std::string> split(const std::string& line, char sep) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : line) {
        if (c == sep) {
            out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    out.push_back(cur);
    return out;
}

/// A number as OpenSim's readers take it ("NaN" and "nan" included); NaN for an empty field.
inline double toNumber(const std::string& s) {
    if (s.empty() || s == "NaN" || s == "nan") return std::nan("");
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size()) throw std::runtime_error("not a number: '" + s + "'");
    return v;
}

/// OpenSim storage file (.mot version 1, .sto version 3): header lines up to
/// "endheader", key=value pairs among them, then a tab-separated label row
/// and data rows.
struct StorageFile {
    std::vector<std::string> headerLines;
    std::map<std::string, std::string> keys;
    std::vector<std::string> labels;
    std::vector<std::vector<std::string>> rows;
};

inline StorageFile readStorage(const std::string& file) {
    const auto lines = splitLines(readText(file));
    StorageFile f;
    std::size_t i = 0;
    for (; i < lines.size() && lines[i] != "endheader"; ++i) {
        f.headerLines.push_back(lines[i]);
        const auto eq = lines[i].find('=');
        if (eq != std::string::npos) f.keys[lines[i].substr(0, eq)] = lines[i].substr(eq + 1);
    }
    if (i == lines.size()) throw std::runtime_error(file + ": no endheader");
    ++i;
    f.labels = split(lines.at(i++), '\t');
    for (; i < lines.size(); ++i) {
        auto fields = split(lines[i], '\t');
        if (fields.size() != f.labels.size()) {
            throw std::runtime_error(file + ": row with " + std::to_string(fields.size()) + " fields, expected " +
                                     std::to_string(f.labels.size()));
        }
        f.rows.push_back(std::move(fields));
    }
    return f;
}

/// OpenSim .trc (PathFileType 4): 5 header lines, an optional blank line, rows
/// "frame time x1 y1 z1 ...", blank fields for a missing marker.
struct TrcFile {
    std::vector<std::string> lines;  ///< the first five lines
    std::map<std::string, std::string> keys;
    std::vector<std::string> markers;
    std::vector<std::vector<std::string>> rows;
};

inline TrcFile readTrc(const std::string& file) {
    const auto lines = splitLines(readText(file));
    if (lines.size() < 5) throw std::runtime_error(file + ": fewer than 5 header lines");
    TrcFile f;
    f.lines.assign(lines.begin(), lines.begin() + 5);
    const auto names = split(lines[1], '\t');
    const auto values = split(lines[2], '\t');
    for (std::size_t k = 0; k < names.size() && k < values.size(); ++k) f.keys[names[k]] = values[k];
    const auto labels = split(lines[3], '\t');
    for (std::size_t k = 2; k < labels.size(); ++k) {
        if (!labels[k].empty()) f.markers.push_back(labels[k]);
    }
    for (std::size_t i = 5; i < lines.size(); ++i) {
        if (lines[i].empty()) continue;
        f.rows.push_back(split(lines[i], '\t'));
    }
    return f;
}

/// RFC 4180 reader: quoted fields with doubled quotes, CRLF records.
inline std::vector<std::vector<std::string>> readCsv(const std::string& file) {
    const std::string text = readText(file);
    std::vector<std::vector<std::string>> records;
    std::vector<std::string> rec;
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            rec.push_back(field);
            field.clear();
        } else if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') {
            rec.push_back(field);
            field.clear();
            records.push_back(rec);
            rec.clear();
            ++i;
        } else if (c == '\n') {
            throw std::runtime_error(file + ": bare LF line end (RFC 4180 wants CRLF)");
        } else {
            field += c;
        }
    }
    if (!field.empty() || !rec.empty()) throw std::runtime_error(file + ": last record without CRLF");
    return records;
}

}  // namespace armrehab::core::exporttest
