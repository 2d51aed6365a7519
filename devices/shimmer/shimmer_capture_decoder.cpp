// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/shimmer/shimmer_capture_decoder.h"

#include <algorithm>

namespace armrehab::devices::shimmer {

CaptureDecodeResult decodeCapture(const std::vector<CaptureRecord>& records, const CaptureDecodeOptions& options) {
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
    return result;
}

}  // namespace armrehab::devices::shimmer
