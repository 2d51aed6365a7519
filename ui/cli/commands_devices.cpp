// SPDX-License-Identifier: GPL-3.0-or-later
// Command group: shimmer-decode, record, recover (docs/devices.md).
#include "core/session/session_io.h"
#include "devices/device_manager.h"
#include "devices/recording/session_recording.h"
#include "devices/shimmer/shimmer_capture_decoder.h"
#include "devices/live_session.h"
#include "ui/cli/command.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QThread>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QFileInfo>
#include <QTimer>

#include <atomic>
#include <cmath>
#include <csignal>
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

    // Refuse output that is mostly skipped bytes or physically impossible: a
    // wrong guess of the stream's format must not become a plausible-looking file.
    const auto& dst = result.stats;
    if (result.samples.empty() || dst.skippedBytes * 2 > result.deviceBytes) {
        throw RunError(QStringLiteral("%1: expected a Shimmer3 stream, got %2 of %3 bytes that decode to no packet and %4 samples: "
                                      "not written (try --crc N / --timestamp-bytes N if the capture lacks its start)")
                           .arg(capturePath)
                           .arg(dst.skippedBytes)
                           .arg(result.deviceBytes)
                           .arg(result.samples.size())
                           .toStdString());
    }
    std::size_t impossible = 0;
    constexpr double kMaxAccMPerS2 = 16 * 9.81 * 1.05;   // the widest accelerometer range (±16 g)
    constexpr double kMaxGyrRadPerS = 2000 * 3.14159265358979 / 180 * 1.05;  // ±2000 °/s
    constexpr double kMaxMagUT = 8.1 * 100 * 1.05;        // ±8.1 Ga
    for (const auto& smp : result.samples) {
        bool bad = !std::isfinite(smp.deviceTimeS) || smp.deviceTimeS > 7 * 86400.0;
        for (int k = 0; k < 3; ++k) {
            const auto kk = static_cast<std::size_t>(k);
            bad = bad || (smp.hasAccel && std::abs(smp.accMPerS2[kk]) > kMaxAccMPerS2) ||
                  (smp.hasGyro && std::abs(smp.gyrRadPerS[kk]) > kMaxGyrRadPerS) || (smp.hasMag && std::abs(smp.magUT[kk]) > kMaxMagUT);
        }
        impossible += bad ? 1 : 0;
    }
    if (impossible * 100 > result.samples.size()) {
        throw RunError(QStringLiteral("%1: expected physically possible samples (|acc| <= 16 g, |gyro| <= 2000 deg/s, "
                                      "t <= 7 days), got %2 of %3 outside: not written")
                           .arg(capturePath)
                           .arg(impossible)
                           .arg(result.samples.size())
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
           << (result.calibrationFound ? "" : ", no calibration reply: datasheet defaults used")
           << (result.detectedCrcBytes ? QStringLiteral(", detected CRC %1 byte(s)").arg(*result.detectedCrcBytes) : QString())
           << (result.detectedTimestampBytes ? QStringLiteral(", detected %1-byte timestamps").arg(*result.detectedTimestampBytes) : QString())
           << '\n';
    return 0;
}

std::atomic<bool> g_stopRequested{false};

devices::RobotLinkParams robotParams(const QString& spec) {
    try {
        return devices::robotLinkParamsFor(spec);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("record: --robot: ") + e.what());
    } catch (const std::exception& e) {
        throw RunError(std::string("record: --robot: ") + e.what());
    }
}

QString linkLine(const char* name, const devices::LinkQuality& q, std::uint64_t samples) {
    return QStringLiteral("%1: %2 samples, %3 % lost, %4 reconnects%5")
        .arg(QLatin1String(name))
        .arg(samples)
        .arg(q.packetLossPercent, 0, 'f', 2)
        .arg(q.reconnects)
        .arg(q.batteryMilliVolt > 0 ? QStringLiteral(", battery %1 mV").arg(q.batteryMilliVolt, 0, 'f', 0) : QString());
}

/// How a sensor's clock was put on the session's (what a misaligned stream is diagnosed with).
QString sensorClockLine(const char* name, const devices::ShimmerDriver& d) {
    const devices::ClockAligner& a = d.clockAligner();
    return QStringLiteral("%1 clock: one-way latency %2 ms removed (least round trip %3 ms of %4%5), drift %6 ppm")
        .arg(QLatin1String(name))
        .arg(a.oneWayLatencyS() * 1e3, 0, 'f', 2)
        .arg(a.leastRoundTripS() * 1e3, 0, 'f', 2)
        .arg(a.roundTrips())
        .arg(d.stats().rwcClock ? QStringLiteral(", RWC") : QString())
        .arg(a.driftPpm(), 0, 'f', 0);
}

int runRecord(const QStringList& args, CliIo& io) {
    QCommandLineParser parser;
    const QCommandLineOption upperArm(QStringLiteral("upper-arm"),
                                      QStringLiteral("Upper-arm Shimmer3: Bluetooth MAC or serial device (/dev/rfcomm0)."),
                                      QStringLiteral("DEVICE"));
    const QCommandLineOption shoulder(QStringLiteral("shoulder"), QStringLiteral("Shoulder Shimmer3 (MARG): Bluetooth MAC or serial device."),
                                      QStringLiteral("DEVICE"));
    const QCommandLineOption robot(QStringLiteral("robot"), QStringLiteral("Robot link, HOST[:PORT] (default port 47800)."),
                                   QStringLiteral("HOST"));
    const QCommandLineOption meta(QStringLiteral("meta"),
                                  QStringLiteral("meta.json with the subject, mounting and calibration timeline of the session."),
                                  QStringLiteral("FILE"));
    const QCommandLineOption duration(QStringLiteral("duration"), QStringLiteral("Stop after S seconds (default: at Ctrl+C)."),
                                      QStringLiteral("S"));
    const QCommandLineOption crc(QStringLiteral("crc"), QStringLiteral("Shimmer checksum bytes 0, 1 or 2 (default 2 when supported)."),
                                 QStringLiteral("N"), QStringLiteral("2"));
    const QCommandLineOption rate(QStringLiteral("rate"), QStringLiteral("Shimmer sampling rate, Hz (default 102.4)."), QStringLiteral("HZ"),
                                  QStringLiteral("102.4"));
    const QCommandLineOption epoch(QStringLiteral("epoch-ms"),
                                   QStringLiteral("Session time 0 is this instant (ms since 1970, UTC), shared with other tools; "
                                                  "recording starts then, or at once with the elapsed time if it has passed."),
                                   QStringLiteral("MS"));
    for (const auto* o : {&upperArm, &shoulder, &robot, &meta, &duration, &crc, &rate, &epoch}) parser.addOption(*o);
    parser.addPositionalArgument(QStringLiteral("SESSION_DIR"), QStringLiteral("Folder to create (must not hold a session)"));
    parseOrThrow(parser, QStringLiteral("record"), args, 1, 1);
    if (!parser.isSet(meta)) throw UsageError("record: expected --meta FILE (subject, mounting, calibration timeline), got none");
    if (!parser.isSet(upperArm) && !parser.isSet(shoulder) && !parser.isSet(robot)) {
        throw UsageError("record: expected at least one of --upper-arm, --shoulder, --robot, got none");
    }
    auto number = [&](const QCommandLineOption& o, double lo, double hi) {
        bool ok = false;
        const double v = parser.value(o).toDouble(&ok);
        if (!ok || !(v >= lo && v <= hi)) {
            throw UsageError(
                QStringLiteral("record: --%1: expected a number in [%2, %3], got '%4'").arg(o.names().first()).arg(lo).arg(hi).arg(parser.value(o)).toStdString());
        }
        return v;
    };
    devices::ShimmerConfig config;
    config.crcBytes = static_cast<int>(number(crc, 0, 2));
    config.samplingRateHz = number(rate, 1, 1024);
    const double runForS = parser.isSet(duration) ? number(duration, 0.1, 86400.0 * 7) : 0.0;
    core::SessionMeta sessionMeta;
    try {
        sessionMeta = core::readSessionMeta(parser.value(meta).toStdString());
    } catch (const std::exception& e) {
        throw RunError(e.what());
    }

    devices::LiveSessionSetup setup;
    setup.shimmer = config;
    setup.meta = sessionMeta;
    if (parser.isSet(upperArm)) setup.upperArm = parser.value(upperArm);
    if (parser.isSet(shoulder)) setup.shoulder = parser.value(shoulder);
    if (parser.isSet(robot)) {
        robotParams(parser.value(robot));  // a malformed HOST[:PORT] is a usage error (exit 2)
        setup.robot = parser.value(robot);
    }
    setup.recordingDir = parser.positionalArguments().first().toStdString();

    if (parser.isSet(epoch)) {
        bool ok = false;
        const qint64 epochMs = parser.value(epoch).toLongLong(&ok);
        if (!ok) throw UsageError(QStringLiteral("record: --epoch-ms: expected an integer, got '%1'").arg(parser.value(epoch)).toStdString());
        const qint64 waitMs = epochMs - QDateTime::currentMSecsSinceEpoch();
        if (waitMs > 600000) throw UsageError("record: --epoch-ms: expected an instant at most 10 minutes ahead");
        if (waitMs > 0) QThread::msleep(static_cast<unsigned long>(waitMs));
        // The session reads the elapsed time when its clock starts (issue 11:
        // computed here, the set-up of the links in between put every stream late).
        setup.epochMs = epochMs;
    }
    const std::filesystem::path dir = setup.recordingDir;
    devices::LiveSession session(setup);
    QObject::connect(&session, &devices::LiveSession::problem, [&](const QString& m) {
        io.err << "record: " << m << '\n';
        io.err.flush();
    });
    QString startError;
    QObject::connect(&session, &devices::SampleSource::error, [&](const QString& m) { startError = m; });
    if (!session.startSession()) throw RunError(("record: " + startError).toStdString());
    QEventLoop loop;
    QObject::connect(&session, &devices::LiveSession::recordingFailed, [&](const QString&) { loop.quit(); });
    // A unit that cannot be opened or configured at all stops the recording
    // (a link lost later reconnects and the session goes on).
    QStringList failedUnits;
    QObject::connect(&session, &devices::LiveSession::deviceFailed, [&](devices::DeviceLinkSnapshot::Device, const QString& m) {
        failedUnits << m;
        loop.quit();
    });
    g_stopRequested = false;
    std::signal(SIGINT, [](int) { g_stopRequested = true; });
    std::signal(SIGTERM, [](int) { g_stopRequested = true; });
    QElapsedTimer clock;
    clock.start();
    double lastReportS = session.sessionTimeS();
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, [&] {
        const double t = session.sessionTimeS();
        if (g_stopRequested || (runForS > 0 && clock.elapsed() >= runForS * 1e3)) loop.quit();
        if (t - lastReportS >= 5.0) {  // a progress line every 5 s
            lastReportS = t;
            const auto& st = session.recording()->stats();
            io.err << QStringLiteral("record: %1 s: robot %2, upper arm %3, shoulder %4 rows\n")
                          .arg(t, 0, 'f', 0)
                          .arg(st.robot)
                          .arg(st.armAcc)
                          .arg(st.shoulderMarg);
            io.err.flush();
        }
    });
    poll.start(20);
    loop.exec();
    poll.stop();
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    const bool completed = !session.recording()->hasFailed();
    session.stop();

    const auto& st = session.source()->stats();
    devices::DeviceManager& manager = *session.manager();
    io.err << "record: " << QString::fromStdString(dir.string()) << ": " << QString::number(session.sessionTimeS(), 'f', 1) << " s\n";
    if (manager.driver(devices::ShimmerRole::UpperArm)) {
        io.err << linkLine("upper arm", manager.quality(devices::ShimmerRole::UpperArm), st.armAcc) << '\n';
        io.err << sensorClockLine("upper arm", *manager.driver(devices::ShimmerRole::UpperArm)) << '\n';
    }
    if (manager.driver(devices::ShimmerRole::Shoulder)) {
        io.err << linkLine("shoulder", manager.quality(devices::ShimmerRole::Shoulder), st.shoulderMarg) << '\n';
        io.err << sensorClockLine("shoulder", *manager.driver(devices::ShimmerRole::Shoulder)) << '\n';
    }
    if (manager.robotLink()) {
        const auto q = manager.robotQuality();
        io.err << QStringLiteral("robot: %1 samples, %2 % lost, %3 link losses\n").arg(st.robot).arg(q.packetLossPercent, 0, 'f', 2).arg(q.linkLosses);
        // How the robot's clock was put on the session's: what a misaligned stream is diagnosed with.
        const devices::ClockAligner& a = manager.robotLink()->clockAligner();
        io.err << QStringLiteral("robot clock: one-way latency %1 ms removed (least round trip %2 ms of %3), drift %4 ppm\n")
                      .arg(a.oneWayLatencyS() * 1e3, 0, 'f', 2)
                      .arg(a.leastRoundTripS() * 1e3, 0, 'f', 2)
                      .arg(a.roundTrips())
                      .arg(a.driftPpm(), 0, 'f', 0);
    }
    if (st.nonIncreasing + st.wrongSensors > 0) {
        io.err << "record: dropped " << st.nonIncreasing << " out-of-order and " << st.wrongSensors << " wrong-sensor samples\n";
    }
    if (!completed) throw RunError(("record: the session was kept up to the failure and is marked interrupted: " + dir.string()));
    if (!failedUnits.isEmpty()) {
        throw RunError(QStringLiteral("record: %1 (the samples recorded so far are kept in %2)")
                           .arg(failedUnits.join(QStringLiteral("; ")), QString::fromStdString(dir.string()))
                           .toStdString());
    }
    return 0;
}

int runRecover(const QStringList& args, CliIo& io) {
    QCommandLineParser parser;
    parser.addPositionalArgument(QStringLiteral("SESSION_DIR"), QStringLiteral("Recorded session folder(s)"), QStringLiteral("DIR..."));
    parseOrThrow(parser, QStringLiteral("recover"), args, 1, 1 << 20);
    int rc = 0;
    for (const QString& d : parser.positionalArguments()) {
        try {
            switch (devices::recoverSession(d.toStdString())) {
                case devices::RecoveryResult::Complete: io.out << d << ": complete, nothing to recover\n"; break;
                case devices::RecoveryResult::Recovered: io.out << d << ": recovered, marked interrupted\n"; break;
                case devices::RecoveryResult::NotASession:
                    io.err << "recover: " << d << ": expected a session folder with meta.json, got none\n";
                    rc = 1;
                    break;
            }
        } catch (const std::exception& e) {
            io.err << "recover: " << d << ": " << e.what() << '\n';
            rc = 1;
        }
    }
    return rc;
}

}  // namespace

std::vector<Command> deviceCommands() {
    return {
        {QStringLiteral("shimmer-decode"), QStringLiteral("CAPTURE.bin --out FILE.csv [--crc N] [--timestamp-bytes N]"),
         QStringLiteral("Decode a raw Shimmer3 capture into calibrated samples (SI units)."), runShimmerDecode},
        {QStringLiteral("record"),
         QStringLiteral("SESSION_DIR --meta META.json [--upper-arm DEV] [--shoulder DEV] [--robot HOST[:PORT]] [--duration S] "
                        "[--crc N] [--rate HZ]"),
         QStringLiteral("Record a live session from the sensors and the robot into a session folder (crash-safe)."), runRecord},
        {QStringLiteral("recover"), QStringLiteral("SESSION_DIR..."),
         QStringLiteral("Repair sessions left by a crash or power loss (torn last rows cut, marked interrupted)."), runRecover},
    };
}

}  // namespace armrehab::cli
