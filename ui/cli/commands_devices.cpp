// SPDX-License-Identifier: GPL-3.0-or-later
// Command group: shimmer-decode (docs/devices.md).
#include "devices/shimmer/shimmer_capture_decoder.h"
#include "ui/cli/command.h"

#include <QFile>
#include <QFileInfo>

#include <cstdio>

namespace armrehab::cli {
namespace {

QString number(double v) { return QString::number(v, 'g', 10); }

int runShimmerDecode(const QStringList& args, CliIo& io) {
    QCommandLineParser parser;
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("CSV file to write."), QStringLiteral("FILE.csv"));
    const QCommandLineOption crc(QStringLiteral("crc"),
                                 QStringLiteral("CRC bytes the device appended from the start (0, 1, 2) for raw captures."),
                                 QStringLiteral("N"));
    const QCommandLineOption ts(QStringLiteral("timestamp-bytes"),
                                QStringLiteral("Packet timestamp width (2 or 3) when the capture lacks the firmware reply."),
                                QStringLiteral("N"));
    parser.addOption(out);
    parser.addOption(crc);
    parser.addOption(ts);
    parser.addPositionalArgument(QStringLiteral("CAPTURE.bin"), QStringLiteral("Capture file"));
    parseOrThrow(parser, QStringLiteral("shimmer-decode"), args, 1, 1);
    if (!parser.isSet(out)) throw UsageError("shimmer-decode: expected --out FILE.csv, got none");

    devices::shimmer::CaptureDecodeOptions options;
    auto intOption = [&](const QCommandLineOption& o, int lo, int hi) -> std::optional<int> {
        if (!parser.isSet(o)) return std::nullopt;
        bool ok = false;
        const int v = parser.value(o).toInt(&ok);
        if (!ok || v < lo || v > hi) {
            throw UsageError(QStringLiteral("shimmer-decode: --%1: expected %2..%3, got '%4'")
                                 .arg(o.names().first())
                                 .arg(lo)
                                 .arg(hi)
                                 .arg(parser.value(o))
                                 .toStdString());
        }
        return v;
    };
    options.crcBytes = intOption(crc, 0, 2);
    options.timestampBytes = intOption(ts, 2, 3);
    if (options.timestampBytes && *options.timestampBytes != 2 && *options.timestampBytes != 3) {
        throw UsageError("shimmer-decode: --timestamp-bytes: expected 2 or 3");
    }

    const QString capturePath = parser.positionalArguments().first();
    std::vector<devices::shimmer::CaptureRecord> records;
    try {
        records = devices::shimmer::readCaptureFile(capturePath.toStdString());
    } catch (const std::exception& e) {
        throw RunError(e.what());
    }
    const auto result = devices::shimmer::decodeCapture(records, options);
    if (!result.inquiry) {
        throw RunError(QStringLiteral("%1: expected an inquiry reply (FF 02 ...) before the stream, got none: "
                                      "the packet layout is unknown")
                           .arg(capturePath)
                           .toStdString());
    }

    QFile file(parser.value(out));
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
        throw RunError(QStringLiteral("%1: cannot write: %2").arg(file.fileName(), file.errorString()).toStdString());
    }
    QTextStream csv(&file);
    csv << "t,ax,ay,az,gx,gy,gz,mx,my,mz\n";
    for (const auto& s : result.samples) {
        csv << number(s.deviceTimeS);
        auto triple = [&csv](bool has, const std::array<double, 3>& v) {
            for (double x : v) {
                csv << ',';
                if (has) csv << number(x);
            }
        };
        triple(s.hasAccel, s.accMPerS2);
        triple(s.hasGyro, s.gyrRadPerS);
        triple(s.hasMag, s.magUT);
        csv << '\n';
    }
    csv.flush();
    if (file.error() != QFileDevice::NoError) {
        throw RunError(QStringLiteral("%1: write failed: %2").arg(file.fileName(), file.errorString()).toStdString());
    }
    const auto& st = result.stats;
    io.err << "shimmer-decode: " << result.samples.size() << " samples at " << result.inquiry->samplingRateHz() << " Hz"
           << (result.firmware ? QStringLiteral(" (%1)").arg(QString::fromStdString(result.firmware->toString())) : QString())
           << ", skipped bytes " << st.skippedBytes << ", lost packets " << st.lostPackets << ", CRC errors " << st.crcErrors
           << (result.calibrationFound ? "" : ", no calibration reply: datasheet defaults used") << '\n';
    return 0;
}

}  // namespace

std::vector<Command> deviceCommands() {
    return {
        {QStringLiteral("shimmer-decode"), QStringLiteral("CAPTURE.bin --out FILE.csv [--crc N] [--timestamp-bytes N]"),
         QStringLiteral("Decode a raw Shimmer3 capture into calibrated samples (SI units)."), runShimmerDecode},
    };
}

}  // namespace armrehab::cli
