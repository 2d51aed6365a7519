// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/shimmer/shimmer_capture.h"

#include <cstring>
#include <iterator>
#include <stdexcept>

namespace armrehab::devices::shimmer {
namespace {

std::uint64_t readLe(const std::uint8_t* p, int bytes) {
    std::uint64_t v = 0;
    for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | p[i];
    return v;
}

void writeLe(std::ofstream& out, std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out.put(static_cast<char>((v >> (8 * i)) & 0xFF));
}

}  // namespace

std::vector<CaptureRecord> parseCapture(std::span<const std::uint8_t> file) {
    std::vector<CaptureRecord> records;
    if (file.size() < 8 || std::memcmp(file.data(), kCaptureMagic, 8) != 0) {
        CaptureRecord raw;
        raw.bytes.assign(file.begin(), file.end());
        records.push_back(std::move(raw));
        return records;
    }
    auto fail = [](std::size_t at, const std::string& what) {
        throw std::invalid_argument("capture: at byte " + std::to_string(at) + ": " + what);
    };
    if (file.size() < 16) fail(8, "expected a 16-byte header, got " + std::to_string(file.size()) + " bytes");
    const std::uint64_t version = readLe(file.data() + 8, 4);
    if (version != 1) fail(8, "expected version 1, got " + std::to_string(version));
    std::size_t pos = 16;
    while (pos < file.size()) {
        if (file.size() - pos < 13) fail(pos, "expected a 13-byte record header, got " + std::to_string(file.size() - pos) + " bytes");
        const std::uint8_t dir = file[pos];
        if (dir > 1) fail(pos, "expected direction 0 or 1, got " + std::to_string(dir));
        CaptureRecord r;
        r.direction = static_cast<CaptureRecord::Direction>(dir);
        r.timeNs = readLe(file.data() + pos + 1, 8);
        const std::uint64_t len = readLe(file.data() + pos + 9, 4);
        pos += 13;
        if (len > file.size() - pos) {
            fail(pos, "expected " + std::to_string(len) + " record bytes, got " + std::to_string(file.size() - pos));
        }
        r.bytes.assign(file.begin() + static_cast<std::ptrdiff_t>(pos), file.begin() + static_cast<std::ptrdiff_t>(pos + len));
        pos += len;
        records.push_back(std::move(r));
    }
    return records;
}

std::vector<CaptureRecord> readCaptureFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error(path + ": cannot open for reading");
    const std::vector<std::uint8_t> data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
        return parseCapture(data);
    } catch (const std::invalid_argument& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

CaptureWriter::CaptureWriter(const std::string& path) : m_out(path, std::ios::binary | std::ios::trunc) {
    if (!m_out) throw std::runtime_error(path + ": cannot create the capture file");
    m_out.write(kCaptureMagic, 8);
    writeLe(m_out, 1, 4);
    writeLe(m_out, 0, 4);
}

void CaptureWriter::write(CaptureRecord::Direction direction, std::uint64_t timeNs, std::span<const std::uint8_t> bytes) {
    m_out.put(static_cast<char>(direction));
    writeLe(m_out, timeNs, 8);
    writeLe(m_out, bytes.size(), 4);
    m_out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace armrehab::devices::shimmer
