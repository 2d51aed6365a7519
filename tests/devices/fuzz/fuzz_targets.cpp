// SPDX-License-Identifier: GPL-3.0-or-later
#include "fuzz_targets.h"

#include "devices/robot/robot_protocol.h"
#include "devices/shimmer/shimmer_capture.h"
#include "devices/shimmer/shimmer_capture_decoder.h"
#include "devices/shimmer/shimmer_protocol.h"

#include <cstdio>
#include <cstdlib>
#include <span>
#include <stdexcept>

namespace armrehab::devices::fuzz {
namespace {

void checkAt(bool ok, int line) {
    if (ok) return;
    std::fprintf(stderr, "fuzz_targets.cpp:%d: invariant violated\n", line);
    std::abort();
}
#define check(cond) checkAt((cond), __LINE__)

}  // namespace

int shimmerParserOne(const std::uint8_t* data, std::size_t size) {
    using namespace shimmer;
    if (size < 1) return 0;
    const std::uint8_t mode = data[0];
    const std::span<const std::uint8_t> body(data + 1, size - 1);

    // 1. The stream decoder with the §8 layout (or auto layout), any CRC mode, any chunking.
    StreamDecoder decoder;
    decoder.setCrcBytes(mode & 0x03);
    decoder.setAckHint(static_cast<StreamDecoder::AckHint>((mode >> 2) % 3));
    if (mode & 0x10) {
        InquiryInfo info;
        info.divider = 640;
        info.channels = {0x00, 0x01, 0x02, 0x03, 0x0A, 0x0B, 0x0C, 0x07, 0x09, 0x08};
        decoder.setLayout(makeLayout(info, (mode & 0x20) ? 2 : 3, MagLayout::Dlhc), 640);
    }
    const std::size_t chunk = 1 + (mode >> 6) * 7;
    std::vector<StreamEvent> events;
    for (std::size_t i = 0; i < body.size(); i += chunk) decoder.feed(body.subspan(i, std::min(chunk, body.size() - i)), events);
    decoder.finish(events);
    const StreamStats& st = decoder.stats();
    check(st.bytesIn == body.size());
    check(st.skippedBytes <= st.bytesIn);
    check(decoder.pendingBytes() == 0);  // finish() leaves nothing behind
    std::uint64_t lastTicks = 0;
    bool first = true;
    for (const StreamEvent& ev : events) {
        if (ev.kind == StreamEvent::Kind::Response && ev.opcode == op::kInquiryRsp) first = true;  // a new layout restarts time
        if (ev.kind != StreamEvent::Kind::Packet) continue;
        check(first || ev.ticks > lastTicks);  // unwrapped time never goes back
        lastTicks = ev.ticks;
        first = false;
    }

    // 2. Boundary parsers: either a value or std::invalid_argument, nothing else.
    try {
        const InquiryInfo info = parseInquiry(body);
        check(serializeInquiry(info) == std::vector<std::uint8_t>(body.begin(), body.end()));
    } catch (const std::invalid_argument&) {
    }
    if (body.size() >= kCalibrationBlockBytes) {
        const auto block = parseCalibrationBlock(body.first(kCalibrationBlockBytes), static_cast<CalSensor>(mode % 4));
        if (block) {
            try {
                const AppliedCalibration cal(*block);
                (void)cal.apply({static_cast<std::int32_t>(mode), -1, 4095});
            } catch (const std::invalid_argument&) {
            }
        }
    }
    try {
        const auto records = parseCapture(body);
        (void)decodeCapture(records);
    } catch (const std::invalid_argument&) {
    }
    return 0;
}

int robotParserOne(const std::uint8_t* data, std::size_t size) {
    using namespace robot;
    ParseError err = ParseError::None;
    const auto m = parseMessage(std::span<const std::uint8_t>(data, size), &err);
    check(m.has_value() == (err == ParseError::None));
    if (!m) return 0;
    // What parses re-serialises to something that parses to the same bytes again.
    const auto once = serializeMessage(*m);
    const auto again = parseMessage(once);
    check(again.has_value());
    check(serializeMessage(*again) == once);
    check(again->seq == m->seq && again->type() == m->type());
    return 0;
}

}  // namespace armrehab::devices::fuzz
