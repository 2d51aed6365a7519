// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/shimmer/shimmer_capture_decoder.h"

#include <algorithm>

namespace armrehab::devices::shimmer {

namespace {

CaptureDecodeResult decodeWith(const std::vector<CaptureRecord>& records, const CaptureDecodeOptions& options) {
    CaptureDecodeResult result;
    StreamDecoder decoder;
    if (options.crcBytes) decoder.setCrcBytes(*options.crcBytes);
    if (options.timestampBytes) decoder.setTimestampBytes(*options.timestampBytes);
    std::array<std::uint8_t, 4> config{0x50, 0x9B, 0x39, 0x08};
    std::optional<std::vector<std::uint8_t>> allCal;
    std::array<std::optional<std::vector<std::uint8_t>>, 4> singleCal;  // LN, gyro, mag, WR
    SampleCalibrator calibrator;
    bool calibratorValid = false;
    bool haveFirst = false;
    std::uint64_t firstTicks = 0;

    auto rebuildCalibrator = [&] {
        const Generation gen = result.generation == Generation::Unknown ? Generation::Gen1 : result.generation;
        DeviceCalibration cal = defaultDeviceCalibration(gen, config);
        if (allCal) {
            try {
                cal = parseAllCalibration(*allCal, gen, config);
                result.calibrationFound = true;
            } catch (const std::invalid_argument&) {
            }
        }
        const CalSensor kinds[4] = {CalSensor::LnAccel, CalSensor::Gyro, CalSensor::Mag, CalSensor::WrAccel};
        CalibrationBlock* dst[4] = {&cal.lnAccel, &cal.gyro, &cal.mag, &cal.wrAccel};
        for (std::size_t i = 0; i < 4; ++i) {
            if (!singleCal[i] || singleCal[i]->size() != kCalibrationBlockBytes) continue;
            if (auto b = parseCalibrationBlock(*singleCal[i], kinds[i])) *dst[i] = *b;
            result.calibrationFound = true;
        }
        try {
            calibrator = SampleCalibrator(cal);
            calibratorValid = true;
        } catch (const std::invalid_argument&) {
            calibratorValid = false;  // a singular stored block: such packets are not calibrated
        }
    };
    rebuildCalibrator();

    std::vector<StreamEvent> events;
    auto consume = [&] {
        for (const StreamEvent& ev : events) {
            if (ev.kind == StreamEvent::Kind::Response) {
                switch (ev.opcode) {
                case op::kFwVersionRsp:
                    if (ev.payload.size() == 6) {
                        result.firmware = parseFirmwareVersion(ev.payload);
                        if (options.timestampBytes) decoder.setTimestampBytes(*options.timestampBytes);
                    }
                    break;
                case op::kDaughterCardIdRsp: result.generation = decoder.generation(); rebuildCalibrator(); break;
                case op::kConfigBytesRsp: std::copy_n(ev.payload.begin(), 4, config.begin()); rebuildCalibrator(); break;
                case op::kAllCalibrationRsp: allCal = ev.payload; rebuildCalibrator(); break;
                case op::kLnAccelCalRsp: singleCal[0] = ev.payload; rebuildCalibrator(); break;
                case op::kGyroCalRsp: singleCal[1] = ev.payload; rebuildCalibrator(); break;
                case op::kMagCalRsp: singleCal[2] = ev.payload; rebuildCalibrator(); break;
                case op::kWrAccelCalRsp: singleCal[3] = ev.payload; rebuildCalibrator(); break;
                case op::kInquiryRsp:
                    if (decoder.inquiry()) {
                        result.inquiry = decoder.inquiry();
                        config = result.inquiry->config;
                        rebuildCalibrator();
                    }
                    break;
                default: break;
                }
            } else if (ev.kind == StreamEvent::Kind::Packet && calibratorValid) {
                if (!haveFirst) {
                    haveFirst = true;
                    firstTicks = ev.ticks;
                }
                CalibratedSample s;
                calibrator.apply(ev.sample, s);
                s.ticks = ev.ticks - firstTicks;
                s.deviceTimeS = static_cast<double>(s.ticks) / kClockHz;
                result.samples.push_back(s);
            }
        }
        events.clear();
    };

    for (const CaptureRecord& r : records) {
        if (r.direction == CaptureRecord::Direction::HostToDevice) {
            // A new command: a lone FF still waiting for a possible reply was a bare ACK.
            decoder.setAckHint(StreamDecoder::AckHint::BareAck);
            decoder.feed({}, events);
            decoder.setAckHint(StreamDecoder::AckHint::Auto);
            consume();
            // SET_CRC switches the device's mode before its own ACK (§1.4).
            for (std::size_t i = 0; i + 1 < r.bytes.size(); ++i) {
                if (r.bytes[i] == op::kSetCrc && r.bytes.size() == 2) decoder.setCrcBytes(r.bytes[i + 1]);
            }
            if (r.bytes.size() == 1 && r.bytes[0] == op::kStopStreaming) decoder.resetTiming();
            continue;
        }
        decoder.feed(r.bytes, events);
        consume();
    }
    decoder.finish(events);
    consume();
    result.stats = decoder.stats();
    if (result.generation == Generation::Unknown) result.generation = decoder.generation();
    for (const CaptureRecord& r : records) {
        if (r.direction == CaptureRecord::Direction::DeviceToHost) result.deviceBytes += r.bytes.size();
    }
    return result;
}

}  // namespace

CaptureDecodeResult decodeCapture(const std::vector<CaptureRecord>& records, const CaptureDecodeOptions& options) {
    const bool hostRecords = std::any_of(records.begin(), records.end(),
                                         [](const CaptureRecord& r) { return r.direction == CaptureRecord::Direction::HostToDevice; });
    // A framed capture carries the host's SET_CRC; a forced mode is an override.
    if (hostRecords || options.crcBytes) return decodeWith(records, options);
    // A raw capture: the mode under which the packets' checksums hold and the
    // fewest bytes are skipped is the device's (a wrong CRC length misaligns
    // every packet; a CRC mode on a stream without one fails every check).
    std::optional<CaptureDecodeResult> best;
    std::uint64_t bestCost = 0;
    for (int crc : {0, 1, 2}) {
        for (std::optional<int> ts : {std::optional<int>{}, std::optional<int>{3}, std::optional<int>{2}}) {
            if (options.timestampBytes && ts && *ts != *options.timestampBytes) continue;
            CaptureDecodeOptions o = options;
            o.crcBytes = crc;
            if (ts) o.timestampBytes = ts;
            CaptureDecodeResult r = decodeWith(records, o);
            const std::uint64_t cost = r.stats.skippedBytes + 16 * r.stats.crcErrors;
            if (!best || cost < bestCost || (cost == bestCost && r.samples.size() > best->samples.size())) {
                r.detectedCrcBytes = crc;
                r.detectedTimestampBytes = o.timestampBytes ? o.timestampBytes : std::optional<int>{};
                best = std::move(r);
                bestCost = cost;
            }
        }
    }
    return std::move(*best);
}

}  // namespace armrehab::devices::shimmer
