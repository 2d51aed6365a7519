// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Support captures of a Shimmer3 link: every byte in both directions, timed.
//
// File format (docs/devices.md, "Capture format"), all integers little-endian:
//   header  : 8 bytes "ARSHCAP1", u32 version (= 1), u32 reserved (= 0)
//   records : u8 direction (0 = device → host, 1 = host → device),
//             u64 host time in ns since the capture started,
//             u32 length N, then N bytes.
// A file without the magic is read as raw device → host bytes (e.g. `cat /dev/rfcomm0 > x.bin`).

#include <cstdint>
#include <fstream>
#include <span>
#include <string>
#include <vector>

namespace armrehab::devices::shimmer {

inline constexpr char kCaptureMagic[9] = "ARSHCAP1";

struct CaptureRecord {
    enum class Direction : std::uint8_t { DeviceToHost = 0, HostToDevice = 1 };
    Direction direction = Direction::DeviceToHost;
    std::uint64_t timeNs = 0;
    std::vector<std::uint8_t> bytes;
};

/// Parses a capture held in memory (either format).
/// @throws std::invalid_argument "capture: at byte N: expected ..., got ..." on a malformed file.
std::vector<CaptureRecord> parseCapture(std::span<const std::uint8_t> file);
/// Reads and parses a capture file. @throws std::runtime_error naming the file.
std::vector<CaptureRecord> readCaptureFile(const std::string& path);

/// Appends records to a capture file; the header is written on open.
class CaptureWriter {
public:
    /// @throws std::runtime_error when the file cannot be created.
    explicit CaptureWriter(const std::string& path);
    void write(CaptureRecord::Direction direction, std::uint64_t timeNs, std::span<const std::uint8_t> bytes);
    void flush() { m_out.flush(); }

private:
    std::ofstream m_out;
};

}  // namespace armrehab::devices::shimmer
