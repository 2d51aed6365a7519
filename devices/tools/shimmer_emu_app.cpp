// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/tools/shimmer_emu_app.h"

#include "devices/shimmer/session_motion.h"
#include "devices/shimmer/shimmer_emulator_pty.h"
#include "devices/tools/tool_session.h"

#include <QDateTime>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTextStream>
#include <QTimer>

#include <csignal>
#include <memory>

namespace armrehab::devices {
namespace {

double number(const QCommandLineParser& p, const QCommandLineOption& o, double lo, double hi) {
    bool ok = false;
    const double v = p.value(o).toDouble(&ok);
    if (!ok || v < lo || v > hi) {
        QTextStream(stderr) << "armrehab-shimmer-emu: --" << o.names().first() << ": expected a number in [" << lo << ", " << hi
                            << "], got '" << p.value(o) << "'\n";
        std::exit(2);
    }
    return v;
}

}  // namespace

int runShimmerEmuApp(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("armrehab-shimmer-emu"));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Emulates a Shimmer3 (LogAndStream) on a pseudo-terminal. Open the printed path like /dev/rfcomm0."));
    parser.addHelpOption();
    const QCommandLineOption link(QStringLiteral("link"), QStringLiteral("Symlink to create for the pty."), QStringLiteral("PATH"));
    const QCommandLineOption speed(QStringLiteral("speed"), QStringLiteral("Emulated seconds per real second."), QStringLiteral("X"), QStringLiteral("1"));
    const QCommandLineOption skew(QStringLiteral("skew-ppm"), QStringLiteral("Device clock error."), QStringLiteral("PPM"), QStringLiteral("0"));
    const QCommandLineOption gen(QStringLiteral("generation"), QStringLiteral("Board generation 1 or 2."), QStringLiteral("N"), QStringLiteral("1"));
    const QCommandLineOption garbage(QStringLiteral("garbage"), QStringLiteral("Probability of garbage before a packet."), QStringLiteral("P"), QStringLiteral("0"));
    const QCommandLineOption truncate(QStringLiteral("truncate"), QStringLiteral("Probability of a truncated packet."), QStringLiteral("P"), QStringLiteral("0"));
    const QCommandLineOption corrupt(QStringLiteral("corrupt"), QStringLiteral("Probability of a flipped bit."), QStringLiteral("P"), QStringLiteral("0"));
    const QCommandLineOption drop(QStringLiteral("drop"), QStringLiteral("Probability of a lost packet."), QStringLiteral("P"), QStringLiteral("0"));
    const QCommandLineOption disconnectAt(QStringLiteral("disconnect-at"), QStringLiteral("Drop the link at emulated time T."), QStringLiteral("T"), QStringLiteral("-1"));
    const QCommandLineOption disconnectFor(QStringLiteral("disconnect-for"), QStringLiteral("Outage length."), QStringLiteral("S"), QStringLiteral("3"));
    const QCommandLineOption duration(QStringLiteral("duration"), QStringLiteral("Exit after S real seconds (0 = never)."), QStringLiteral("S"), QStringLiteral("0"));
    const QCommandLineOption latency(QStringLiteral("latency-ms"), QStringLiteral("One-way link latency each way, emulated ms."),
                                     QStringLiteral("MS"), QStringLiteral("0"));
    const QCommandLineOption jitter(QStringLiteral("jitter-ms"), QStringLiteral("Latency jitter (uniform ±), ms."), QStringLiteral("MS"),
                                    QStringLiteral("0"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Random seed."), QStringLiteral("N"), QStringLiteral("1"));
    const QCommandLineOption role(QStringLiteral("role"),
                                  QStringLiteral("With --session/--scenario: which sensor of the session to replay, "
                                                 "upper-arm (arm_acc.csv) or shoulder (shoulder_marg.csv)."),
                                  QStringLiteral("ROLE"), QStringLiteral("shoulder"));
    for (const auto* o : {&link, &speed, &skew, &gen, &garbage, &truncate, &corrupt, &drop, &disconnectAt, &disconnectFor, &duration, &latency, &jitter, &seed, &role}) {
        parser.addOption(*o);
    }
    const tools::SessionOptions sessionOptions;
    sessionOptions.addTo(parser);
    parser.process(app);

    const QString roleName = parser.value(role);
    if (roleName != QLatin1String("upper-arm") && roleName != QLatin1String("shoulder")) {
        QTextStream(stderr) << "armrehab-shimmer-emu: --role: expected upper-arm or shoulder, got '" << roleName << "'\n";
        return 2;
    }
    const double clockSpeed = number(parser, speed, 0.01, 1000);
    shimmer::MotionSource motion = shimmer::syntheticArmMotion;
    try {
        if (auto session = tools::loadSession(parser, sessionOptions)) {
            motion = shimmer::sessionMotion(*session, roleName == QLatin1String("upper-arm") ? shimmer::MotionRole::UpperArm
                                                                                              : shimmer::MotionRole::Shoulder,
                                            true);
        }
    } catch (const std::exception& e) {
        QTextStream(stderr) << "armrehab-shimmer-emu: " << e.what() << '\n';
        return 1;
    }
    // The emulator's true time starts at pty.open(); the session may have started
    // earlier (--epoch-ms), so the motion is read that much further on.
    auto offsetS = std::make_shared<double>(0.0);
    auto shifted = [motion, offsetS](double tS) { return motion(tS + *offsetS); };

    shimmer::EmulatorParams params;
    params.clockSkewPpm = number(parser, skew, -10000, 10000);
    params.boardMajor = number(parser, gen, 1, 2) >= 2 ? 7 : 5;
    params.seed = static_cast<std::uint64_t>(number(parser, seed, 0, 1e15));
    shimmer::ShimmerEmulator emulator(params, shifted);
    shimmer::FaultPlan faults;
    faults.garbageProbability = number(parser, garbage, 0, 1);
    faults.truncateProbability = number(parser, truncate, 0, 1);
    faults.corruptProbability = number(parser, corrupt, 0, 1);
    faults.dropProbability = number(parser, drop, 0, 1);
    emulator.setFaults(faults);
    shimmer::ShimmerEmulatorPty pty(emulator, clockSpeed);
    pty.setLatency(LinkLatency::symmetric(number(parser, latency, 0, 10000) * 1e-3, number(parser, jitter, 0, 10000) * 1e-3,
                                          static_cast<std::uint64_t>(number(parser, seed, 0, 1e15)) + 1));
    try {
        pty.open(parser.value(link));
        *offsetS = tools::epochOffsetS(parser, sessionOptions, [&pty] { return pty.trueTimeS(); }, clockSpeed);
    } catch (const std::exception& e) {
        QTextStream(stderr) << "armrehab-shimmer-emu: " << e.what() << '\n';
        return 1;
    }
    QTextStream(stdout) << pty.devicePath() << Qt::endl;

    const double at = number(parser, disconnectAt, -1, 1e9);
    const double outage = number(parser, disconnectFor, 0, 1e6);
    QTimer watch;
    bool dropped = false;
    QObject::connect(&watch, &QTimer::timeout, &app, [&] {
        if (!dropped && at >= 0 && pty.trueTimeS() >= at) {
            dropped = true;
            pty.disconnectFor(outage);
        }
    });
    watch.start(5);
    const double runFor = number(parser, duration, 0, 1e7);
    if (runFor > 0) QTimer::singleShot(static_cast<int>(runFor * 1000), &app, &QCoreApplication::quit);
    std::signal(SIGTERM, [](int) { QCoreApplication::quit(); });
    std::signal(SIGINT, [](int) { QCoreApplication::quit(); });
    return QCoreApplication::exec();
}

}  // namespace armrehab::devices
