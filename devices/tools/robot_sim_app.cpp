// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/tools/robot_sim_app.h"

#include "devices/robot/replay_path.h"
#include "devices/robot/robot_simulator.h"
#include "devices/tools/tool_session.h"

#include <QDateTime>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTextStream>
#include <QTimer>

#include <csignal>
#include <memory>

namespace armrehab::devices {

int runRobotSimApp(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("armrehab-robot-sim"));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Streams end-effector poses over UDP (ArmRehab robot link v1): a synthetic roulette exercise, "
        "or robot.csv of a recorded session."));
    parser.addHelpOption();
    const QCommandLineOption port(QStringLiteral("port"), QStringLiteral("UDP port (default 47800)."), QStringLiteral("N"),
                                  QString::number(robot::kDefaultPort));
    const QCommandLineOption rate(QStringLiteral("rate"), QStringLiteral("Samples per second."), QStringLiteral("HZ"), QStringLiteral("100"));
    const QCommandLineOption skew(QStringLiteral("skew-ppm"), QStringLiteral("Robot clock error."), QStringLiteral("PPM"), QStringLiteral("0"));
    const QCommandLineOption drop(QStringLiteral("drop"), QStringLiteral("Probability of a lost datagram."), QStringLiteral("P"), QStringLiteral("0"));
    const QCommandLineOption duration(QStringLiteral("duration"), QStringLiteral("Exit after S seconds (0 = never)."), QStringLiteral("S"), QStringLiteral("0"));
    for (const auto* o : {&port, &rate, &skew, &drop, &duration}) parser.addOption(*o);
    const tools::SessionOptions sessionOptions;
    sessionOptions.addTo(parser);
    parser.process(app);
    auto num = [&](const QCommandLineOption& o, double lo, double hi) {
        bool ok = false;
        const double v = parser.value(o).toDouble(&ok);
        if (!ok || v < lo || v > hi) {
            QTextStream(stderr) << "armrehab-robot-sim: --" << o.names().first() << ": expected a number in [" << lo << ", " << hi
                                << "], got '" << parser.value(o) << "'\n";
            std::exit(2);
        }
        return v;
    };
    RobotSimParams params;
    params.port = static_cast<quint16>(num(port, 0, 65535));
    params.rateHz = num(rate, 1, 2000);
    params.clockSkewPpm = num(skew, -10000, 10000);
    params.dropProbability = num(drop, 0, 1);
    RobotPath path = roulettePath;
    auto offsetS = std::make_shared<double>(0.0);
    try {
        if (auto data = tools::loadSession(parser, sessionOptions)) {
            path = replayRobotSamples(data->robot, true);
        }
    } catch (const std::exception& e) {
        QTextStream(stderr) << "armrehab-robot-sim: " << e.what() << '\n';
        return 1;
    }
    // True time starts in listen() (after the bind); with --epoch-ms the session
    // began earlier, by what the epoch and the running clock say.
    RobotSimulator sim(params, [path, offsetS](double tS) { return path(tS + *offsetS); });
    try {
        sim.listen();
        *offsetS = tools::epochOffsetS(parser, sessionOptions, [&sim] { return sim.trueTimeS(); }, 1.0);
    } catch (const std::exception& e) {
        QTextStream(stderr) << "armrehab-robot-sim: " << e.what() << '\n';
        return 1;
    }
    QTextStream(stdout) << "armrehab-robot-sim: listening on UDP port " << sim.port() << Qt::endl;
    const double runFor = num(duration, 0, 1e7);
    if (runFor > 0) QTimer::singleShot(static_cast<int>(runFor * 1000), &app, &QCoreApplication::quit);
    std::signal(SIGTERM, [](int) { QCoreApplication::quit(); });
    std::signal(SIGINT, [](int) { QCoreApplication::quit(); });
    const int rc = QCoreApplication::exec();
    sim.close();
    return rc;
}

}  // namespace armrehab::devices
