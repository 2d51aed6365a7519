// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-cli record / recover as processes, against the device tools as
// processes: two armrehab-shimmer-emu (byte-level Shimmer3 on ptys) and
// armrehab-robot-sim (UDP) replay one simulated session in step (--epoch-ms).
#include "cli_runner.h"

#include "core/io/json.h"
#include "core/session/session_io.h"

#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QThread>
#include <QUdpSocket>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace armrehab::test {
namespace {

QString data(const char* name) { return QDir(cliTestDataDir()).filePath(QString::fromLatin1(name)); }

quint16 freeUdpPort() {
    QUdpSocket s;
    s.bind(QHostAddress::LocalHost, 0);
    return s.localPort();
}

QString readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

/// The three device tools, started together, killed at the end of the test.
struct DeviceTools {
    std::vector<std::unique_ptr<QProcess>> processes;
    QString armLink, shoulderLink;
    quint16 robotPort = 0;

    /// `session`: folder to replay (empty: the tools' synthetic motion).
    DeviceTools(const QString& dir, const QString& session, qint64 epochMs) {
        armLink = QDir(dir).filePath(QStringLiteral("rfcomm-arm"));
        shoulderLink = QDir(dir).filePath(QStringLiteral("rfcomm-shoulder"));
        robotPort = freeUdpPort();
        QStringList common{QStringLiteral("--epoch-ms"), QString::number(epochMs), QStringLiteral("--duration"), QStringLiteral("60")};
        if (!session.isEmpty()) common << QStringLiteral("--session") << session;
        start(QStringLiteral(ARMREHAB_SHIMMER_EMU_PATH),
              QStringList{QStringLiteral("--link"), armLink, QStringLiteral("--role"), QStringLiteral("upper-arm")} + common);
        start(QStringLiteral(ARMREHAB_SHIMMER_EMU_PATH), QStringList{QStringLiteral("--link"), shoulderLink, QStringLiteral("--role"),
                                                                     QStringLiteral("shoulder"), QStringLiteral("--generation"),
                                                                     QStringLiteral("2")} +
                                                             common);
        start(QStringLiteral(ARMREHAB_ROBOT_SIM_PATH), QStringList{QStringLiteral("--port"), QString::number(robotPort)} + common);
    }
    void start(const QString& program, const QStringList& args) {
        auto p = std::make_unique<QProcess>();
        p->start(program, args);
        processes.push_back(std::move(p));
    }
    /// Every tool has printed its first line (the pty path, the port): ready.
    bool ready() {
        for (auto& p : processes) {
            if (!p->waitForReadyRead(20000)) return false;
        }
        return QFile::exists(armLink) && QFile::exists(shoulderLink);
    }
    ~DeviceTools() {
        for (auto& p : processes) {
            p->terminate();
            if (!p->waitForFinished(3000)) {
                p->kill();
                p->waitForFinished(3000);
            }
        }
    }
};

core::io::JsonValue romOf(const QString& session) {
    const CliResult r = runCli({QStringLiteral("rom"), session});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    return core::io::parseJson(r.out.toStdString(), "rom of " + session.toStdString());
}

TEST(RecordCli, records_emulated_devices_and_the_recording_analyses_like_the_original) {
    QTemporaryDir tmp;
    const QString original = tmp.filePath(QStringLiteral("original"));
    const QString live = tmp.filePath(QStringLiteral("live"));
    ASSERT_EQ(runCli({QStringLiteral("simulate"), data("simulate_short.json"), QStringLiteral("--out"), original}).exitCode, 0);
    const core::SessionData orig = core::readSession(original.toStdString());

    const qint64 epoch = QDateTime::currentMSecsSinceEpoch() + 1500;  // the tools start replaying in step then
    DeviceTools tools(tmp.path(), original, epoch);
    ASSERT_TRUE(tools.ready());
    const double durationS = orig.robot.back().t - 0.2;  // stop before the tools loop the session
    const CliResult r = runCli({QStringLiteral("record"), live, QStringLiteral("--meta"), original + QStringLiteral("/meta.json"),
                                QStringLiteral("--upper-arm"), tools.armLink, QStringLiteral("--shoulder"), tools.shoulderLink,
                                QStringLiteral("--robot"), QStringLiteral("127.0.0.1:%1").arg(tools.robotPort),
                                QStringLiteral("--epoch-ms"), QString::number(epoch), QStringLiteral("--duration"),
                                QString::number(durationS)});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("upper arm: "))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("shoulder: "))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("robot: "))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("record: 5 s:"))) << "progress lines\n" << r.err.toStdString();

    const core::SessionData rec = core::readSession(live.toStdString());
    EXPECT_TRUE(readAll(live + QStringLiteral("/meta.json")).contains(QStringLiteral("\"state\": \"complete\"")));
    // The session clock is the tools' epoch: the recording starts near 0 and spans the session.
    EXPECT_LT(rec.robot.front().t, 0.5);
    EXPECT_GT(rec.robot.back().t, durationS - 0.5);
    EXPECT_NEAR(static_cast<double>(rec.shoulderMarg.size()), 102.4 * (rec.shoulderMarg.back().t - rec.shoulderMarg.front().t), 3.0);

    // The recording's analysis agrees with the original's (measured: ≤ 0.006 rad per joint).
    const auto a = romOf(original);
    const auto b = romOf(live);
    for (int j = 1; j <= 5; ++j) {
        const std::string q = "q" + std::to_string(j);
        const double ra = a.at("joints").at(q).at("range").asNumber();
        const double rb = b.at("joints").at(q).at("range").asNumber();
        EXPECT_NEAR(rb, ra, 0.0175) << q;  // 1°
    }
    EXPECT_EQ(b.at("movements").asNumber(), a.at("movements").asNumber());
    EXPECT_NEAR(b.at("max_shoulder_displacement").asNumber(), a.at("max_shoulder_displacement").asNumber(), 0.005);
}

TEST(RecordCli, kill_dash_nine_mid_session_then_recover_loses_at_most_a_second) {
    QTemporaryDir tmp;
    const QString original = tmp.filePath(QStringLiteral("original"));
    const QString live = tmp.filePath(QStringLiteral("live"));
    ASSERT_EQ(runCli({QStringLiteral("simulate"), data("simulate_short.json"), QStringLiteral("--out"), original}).exitCode, 0);
    const qint64 epoch = QDateTime::currentMSecsSinceEpoch() + 1000;
    DeviceTools tools(tmp.path(), QString(), epoch);
    ASSERT_TRUE(tools.ready());
    QProcess record;
    record.setProcessEnvironment(isolatedEnvironment());
    record.start(cliPath(), {QStringLiteral("record"), live, QStringLiteral("--meta"), original + QStringLiteral("/meta.json"),
                             QStringLiteral("--upper-arm"), tools.armLink, QStringLiteral("--shoulder"), tools.shoulderLink,
                             QStringLiteral("--robot"), QStringLiteral("127.0.0.1:%1").arg(tools.robotPort),
                             QStringLiteral("--epoch-ms"), QString::number(epoch)});
    ASSERT_TRUE(record.waitForStarted(5000));
    // Until every stream has rows for a few seconds.
    QElapsedTimer wait;
    wait.start();
    while (QFile(live + QStringLiteral("/shoulder_marg.csv")).size() < 30000 || QFile(live + QStringLiteral("/robot.csv")).size() < 30000) {
        ASSERT_LT(wait.elapsed(), 30000) << record.readAllStandardError().toStdString();
        QThread::msleep(50);
    }
    QThread::msleep(500);
    const double killedAtS = static_cast<double>(QDateTime::currentMSecsSinceEpoch() - epoch) * 1e-3;
    record.kill();  // SIGKILL: no destructor, no flush, no "complete"
    ASSERT_TRUE(record.waitForFinished(5000));
    EXPECT_TRUE(readAll(live + QStringLiteral("/meta.json")).contains(QStringLiteral("\"state\": \"running\"")));

    CliResult r = runCli({QStringLiteral("recover"), live});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("recovered, marked interrupted"))) << r.out.toStdString();
    const core::SessionData s = core::readSession(live.toStdString());  // strict reader: every row whole
    for (const double last : {s.robot.back().t, s.armAcc.back().t, s.shoulderMarg.back().t}) {
        EXPECT_GT(last, killedAtS - 1.0);
        EXPECT_LT(last, killedAtS + 0.1);
    }
    r = runCli({QStringLiteral("recover"), live});
    EXPECT_TRUE(r.out.contains(QStringLiteral("complete, nothing to recover"))) << r.out.toStdString();
    // The recovered session re-analyses.
    EXPECT_EQ(runCli({QStringLiteral("rom"), live}).exitCode, 0);
}

TEST(RecordCli, usage_and_device_errors_are_named) {
    QTemporaryDir tmp;
    const QString original = tmp.filePath(QStringLiteral("original"));
    ASSERT_EQ(runCli({QStringLiteral("simulate"), data("simulate_short.json"), QStringLiteral("--out"), original}).exitCode, 0);
    const QString meta = original + QStringLiteral("/meta.json");
    const QString out = tmp.filePath(QStringLiteral("out"));

    CliResult r = runCli({QStringLiteral("record"), out, QStringLiteral("--upper-arm"), QStringLiteral("/dev/null")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("expected --meta"))) << r.err.toStdString();
    r = runCli({QStringLiteral("record"), out, QStringLiteral("--meta"), meta});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("expected at least one of --upper-arm, --shoulder, --robot"))) << r.err.toStdString();
    r = runCli({QStringLiteral("record"), out, QStringLiteral("--meta"), meta, QStringLiteral("--robot"), QStringLiteral("127.0.0.1:99999")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("port 1..65535, got '127.0.0.1:99999'"))) << r.err.toStdString();
    r = runCli({QStringLiteral("record"), out, QStringLiteral("--meta"), tmp.filePath(QStringLiteral("nope.json")), QStringLiteral("--robot"),
                QStringLiteral("127.0.0.1")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("nope.json"))) << r.err.toStdString();

    // A sensor that is not there: the command stops at once, names it, and keeps the folder.
    const QString missing = tmp.filePath(QStringLiteral("rfcomm-missing"));
    r = runCli({QStringLiteral("record"), out, QStringLiteral("--meta"), meta, QStringLiteral("--shoulder"), missing,
                QStringLiteral("--duration"), QStringLiteral("30")},
               20000);
    EXPECT_EQ(r.exitCode, 1) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("shoulder sensor"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(missing)) << r.err.toStdString();
    EXPECT_TRUE(QFile::exists(out + QStringLiteral("/meta.json")));
    // The folder now holds a session: a second recording into it is refused.
    r = runCli({QStringLiteral("record"), out, QStringLiteral("--meta"), meta, QStringLiteral("--shoulder"), missing});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("a session is already recorded here"))) << r.err.toStdString();

    r = runCli({QStringLiteral("recover"), tmp.path()});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("expected a session folder with meta.json"))) << r.err.toStdString();
}

}  // namespace
}  // namespace armrehab::test
