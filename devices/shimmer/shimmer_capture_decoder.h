// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Offline decoding of a Shimmer3 capture (`armrehab-cli shimmer-decode`).
//
// Replays the device → host bytes through a StreamDecoder. Replies found on the
// way configure it: firmware version (timestamp width), daughter-card id
// (generation, mag byte order), config bytes and inquiry (layout, ranges), the
// calibration replies (all or single blocks). Host → device records, when the
// capture has them, switch CRC mode where the host sent SET_CRC. Without any
// calibration reply the datasheet defaults of the generation are used.

#include "devices/shimmer/shimmer_capture.h"
#include "devices/shimmer/shimmer_protocol.h"

#include <optional>
#include <vector>

namespace armrehab::devices::shimmer {

struct CaptureDecodeOptions {
    std::optional<int> crcBytes;        ///< force CRC mode from the start (raw captures); default: detected
    std::optional<int> timestampBytes;  ///< force 2 or 3; default: the firmware reply, else detected
};

struct CaptureDecodeResult {
    std::vector<CalibratedSample> samples;  ///< deviceTimeS starts at 0 at the first packet
    StreamStats stats;
    std::optional<InquiryInfo> inquiry;
    std::optional<FirmwareVersion> firmware;
    Generation generation = Generation::Unknown;
    bool calibrationFound = false;
    /// For a capture without host → device records (a raw `cat /dev/rfcomm0`):
    /// the CRC mode and timestamp width that made the stream decode (the
    /// combination under which the fewest bytes were skipped and no checksum
    /// failed), unless forced by the options.
    std::optional<int> detectedCrcBytes;
    std::optional<int> detectedTimestampBytes;
    std::uint64_t deviceBytes = 0;  ///< device → host bytes in the capture
};

/// Never throws on content; malformed bytes are counted as skipped.
CaptureDecodeResult decodeCapture(const std::vector<CaptureRecord>& records, const CaptureDecodeOptions& options = {});

}  // namespace armrehab::devices::shimmer
