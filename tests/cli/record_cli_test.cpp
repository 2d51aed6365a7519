// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-cli record / recover as processes, against the device tools as
// processes: two armrehab-shimmer-emu (byte-level Shimmer3 on ptys) and
// armrehab-robot-sim (UDP) replay one simulated session in step (--epoch-ms).
#include "cli_runner.h"
#include "../common/emulated_devices.h"
#include "../common/process_runner.h"
#include "../common/wait_for.h"

#include "core/io/json.h"
#include "core/session/session_io.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <memory>

namespace armrehab::test {
namespace {

QString data(const char* name) { return QDir(cliTestDataDir()).filePath(QString::fromLatin1(name)); }

const std::array<QString, 3> kStreams{QStringLiteral("/robot.csv"), QStringLiteral("/arm_acc.csv"),
                                      QStringLiteral("/shoulder_marg.csv")};

/// Rows of a CSV file that end with a newline, header excluded.
qint64 completeRows(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return 0;
    return std::max<qint64>(0, f.readAll().count('\n') - 1);
}

/// Time of the last complete row of a CSV file (−1 when none).
double lastCompleteRowTime(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return -1.0;
    QByteArray text = f.readAll();
    const qsizetype end = text.lastIndexOf('\n');
    if (end <= 0) return -1.0;
    text.truncate(end);
    const QByteArray line = text.mid(text.lastIndexOf('\n') + 1);
    bool ok = false;
    const double t = line.left(line.indexOf(',')).toDouble(&ok);
    return ok ? t : -1.0;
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

    /// `session`: folder to replay (empty: the tools' synthetic motion). The
    /// robot simulator binds port 0 (the system picks a free one, no race with
    /// a parallel test) and says which on its first line; ready() reads it.
    DeviceTools(const QString& dir, const QString& session, qint64 epochMs) {
        armLink = QDir(dir).filePath(QStringLiteral("rfcomm-arm"));
        shoulderLink = QDir(dir).filePath(QStringLiteral("rfcomm-shoulder"));
        QStringList common{QStringLiteral("--epoch-ms"), QString::number(epochMs), QStringLiteral("--duration"), QStringLiteral("60")};
        if (!session.isEmpty()) common << QStringLiteral("--session") << session;
        start(QStringLiteral(ARMREHAB_SHIMMER_EMU_PATH),
              QStringList{QStringLiteral("--link"), armLink, QStringLiteral("--role"), QStringLiteral("upper-arm")} + common);
        start(QStringLiteral(ARMREHAB_SHIMMER_EMU_PATH), QStringList{QStringLiteral("--link"), shoulderLink, QStringLiteral("--role"),
                                                                     QStringLiteral("shoulder"), QStringLiteral("--generation"),
                                                                     QStringLiteral("2")} +
                                                             common);
        start(QStringLiteral(ARMREHAB_ROBOT_SIM_PATH), QStringList{QStringLiteral("--port"), QStringLiteral("0")} + common);
    }
    void start(const QString& program, const QStringList& args) {
        auto p = std::make_unique<QProcess>();
        p->start(program, args);
        processes.push_back(std::move(p));
    }
    /// Every tool has printed its first line (the pty path, the port): ready.
    /// The waits are hang detectors; readiness is the tools' own report.
    bool ready() {
        for (auto& p : processes) {
            if (!p->waitForReadyRead(60000)) return false;
        }
        // "armrehab-robot-sim: listening on UDP port N"
        const QString line = QString::fromLocal8Bit(processes.back()->readLine());
        const QString marker = QStringLiteral("listening on UDP port ");
        const qsizetype at = line.indexOf(marker);
        if (at < 0) return false;
        robotPort = static_cast<quint16>(line.mid(at + marker.size()).trimmed().toUInt());
        return robotPort != 0 && QFile::exists(armLink) && QFile::exists(shoulderLink);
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

/// Original's value of a stream at time `t`, linear between its samples.
template <class Sample, class Get>
Eigen::Vector3d interpolated(const std::vector<Sample>& orig, double t, Get get) {
    auto it = std::lower_bound(orig.begin(), orig.end(), t, [](const Sample& o, double x) { return o.t < x; });
    if (it == orig.begin()) ++it;
    if (it == orig.end()) --it;
    const double w = (t - (it - 1)->t) / (it->t - (it - 1)->t);
    return (1 - w) * get(*(it - 1)) + w * get(*it);
}

/// RMS of recorded − original at the recorded time + `offsetS` (rig time →
/// original time by `toOriginal`), over the recorded samples inside the original.
template <class Sample, class Get, class ToOriginal>
double streamRms(const std::vector<Sample>& rec, const std::vector<Sample>& orig, Get get, ToOriginal toOriginal, double offsetS) {
    double sq = 0;
    std::size_t n = 0;
    for (const Sample& s : rec) {
        const double t = toOriginal(s.t) + offsetS;
        if (t < orig.front().t || t > orig.back().t) continue;
        sq += (get(s) - interpolated(orig, t, get)).squaredNorm();
        ++n;
    }
    return n > 0 ? std::sqrt(sq / static_cast<double>(n)) : 1e9;
}

/// The shift of the original's time axis that fits a recorded stream best:
/// how late (> 0) the recording's clock put that stream, s. The least RMS over
/// −40…40 ms (1 ms steps), then the vertex of a parabola fitted to the mean
/// square over ±6 ms around it: the recorded values' quantization makes the
/// bottom flat over a millisecond, the sides are what resolve it (to ≈ 0.1 ms).
template <class Sample, class Get, class ToOriginal>
double bestShiftS(const std::vector<Sample>& rec, const std::vector<Sample>& orig, Get get, ToOriginal toOriginal) {
    double coarse = 0, bestRms = 1e300;
    for (int i = -40; i <= 40; ++i) {
        const double r = streamRms(rec, orig, get, toOriginal, i * 1e-3);
        if (r < bestRms) bestRms = r, coarse = i * 1e-3;
    }
    // Least squares of ms(x) = a x² + b x + c, x in ms around `coarse`.
    Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
    Eigen::Vector3d atb = Eigen::Vector3d::Zero();
    for (int i = -12; i <= 12; ++i) {
        const double x = 0.5 * i;
        const double rms = streamRms(rec, orig, get, toOriginal, coarse + x * 1e-3);
        const Eigen::Vector3d row(x * x, x, 1.0);
        ata += row * row.transpose();
        atb += row * rms * rms;
    }
    const Eigen::Vector3d abc = ata.ldlt().solve(atb);
    const double vertexMs = abc[0] > 0 ? std::clamp(-abc[1] / (2 * abc[0]), -6.0, 6.0) : 0.0;
    return -(coarse + vertexMs * 1e-3);
}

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

    // The devices in this process (tests/common/emulated_devices.h), the record
    // command a process that takes their epoch as its session clock: recorded
    // time t is rig time t, which plays the original's time t + t0.
    EmulatedDevices rig(orig, tmp.path());
    const double durationS = orig.robot.back().t - orig.robot.front().t - 0.2;  // stop before the session ends
    const ProcessResult r = runProcessServing(
        cliPath(),
        {QStringLiteral("record"), live, QStringLiteral("--meta"), original + QStringLiteral("/meta.json"), QStringLiteral("--upper-arm"),
         rig.armPath(), QStringLiteral("--shoulder"), rig.shoulderPath(), QStringLiteral("--robot"), rig.robotAddress(),
         QStringLiteral("--epoch-ms"), QString::number(rig.epochMs()), QStringLiteral("--duration"), QString::number(durationS)},
        isolatedEnvironment());
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("upper arm: "))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("shoulder: "))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("robot: "))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("record: 5 s:"))) << "progress lines\n" << r.err.toStdString();

    const core::SessionData rec = core::readSession(live.toStdString());
    EXPECT_TRUE(readAll(live + QStringLiteral("/meta.json")).contains(QStringLiteral("\"state\": \"complete\"")));
    // The session clock is the rig's epoch: where the robot handle is at each
    // recorded instant is where the original had it at that instant, and so for
    // the sensors' signals (physics, not the wall clock: when the command got
    // going on a busy machine does not matter). Each stream's lag is the shift
    // of the original's time axis that fits it best; issue 11 asks for every
    // stream within 1 ms. Measured (load 12-14 on 2 cores): 0.0-0.1 ms and
    // 0.003-0.009 mm RMS; before the fixes the robot was 5-15 ms late (0.5-1.4
    // mm RMS idle-ish, 3.3 mm seen at load 11), the sensors up to 1 ms.
    ASSERT_GT(rec.robot.size(), 300u);
    auto toOriginal = [&](double t) { return rig.originalTimeS(t); };
    auto position = [](const core::RobotSample& x) { return x.p_r_ee; };
    auto armAcc = [](const core::AccSample& x) { return x.accMPerS2; };
    auto shoulderGyr = [](const core::MargSample& x) { return x.gyrRadPerS; };
    auto robotRmsM = [&](double offsetS) { return streamRms(rec.robot, orig.robot, position, toOriginal, offsetS); };
    const double aligned = robotRmsM(0.0);
    const double robotLateS = bestShiftS(rec.robot, orig.robot, position, toOriginal);
    const double armLateS = bestShiftS(rec.armAcc, orig.armAcc, armAcc, toOriginal);
    const double shoulderLateS = bestShiftS(rec.shoulderMarg, orig.shoulderMarg, shoulderGyr, toOriginal);
    std::cout << "record: robot position RMS vs the original at the same time " << aligned * 1e3 << " mm ("
              << robotRmsM(0.01) * 1e3 << " mm with the clock 10 ms off); streams late by: robot " << robotLateS * 1e3
              << " ms, upper arm " << armLateS * 1e3 << " ms, shoulder " << shoulderLateS * 1e3 << " ms\n";
    for (const QString& line : r.err.split(QLatin1Char('\n'))) {
        if (line.contains(QStringLiteral(" clock: "))) std::cout << line.toStdString() << '\n';
    }
    EXPECT_TRUE(r.err.contains(QStringLiteral("robot clock: one-way latency"))) << r.err.toStdString();
    // The robot simulator sends a pose at the first 1 ms tick after its instant:
    // a constant phase on its down link only, up to 0.5 ms of mapping on top.
    EXPECT_LT(std::abs(robotLateS), 1.5e-3) << "robot: the recording's clock is not the devices' epoch";
    EXPECT_LT(std::abs(armLateS), 1e-3) << "upper arm: the recording's clock is not the devices' epoch";
    EXPECT_LT(std::abs(shoulderLateS), 1e-3) << "shoulder: the recording's clock is not the devices' epoch";
    // 1 ms at the handle's peak speed of 0.35 m/s is 0.35 mm: the bound on the
    // positions themselves (interpolation adds micrometres).
    EXPECT_LT(aligned, 0.35e-3) << "the recorded positions are not where the handle was";
    // Controls: the bound sees a clock 10 ms off, and the lag estimate resolves
    // a 3 ms shift of any stream's time axis.
    EXPECT_GT(robotRmsM(0.01), 0.35e-3) << "control: a clock 10 ms off must show";
    auto shifted = [&](double t) { return rig.originalTimeS(t + 0.003); };
    EXPECT_NEAR(bestShiftS(rec.robot, orig.robot, position, shifted) - robotLateS, 0.003, 3e-4) << "control: robot";
    EXPECT_NEAR(bestShiftS(rec.armAcc, orig.armAcc, armAcc, shifted) - armLateS, 0.003, 3e-4) << "control: upper arm";
    EXPECT_NEAR(bestShiftS(rec.shoulderMarg, orig.shoulderMarg, shoulderGyr, shifted) - shoulderLateS, 0.003, 3e-4)
        << "control: shoulder";
    // Nothing lost on a clean link: the links' own sequence counts say so, and
    // from 2 s on every stream holds rate × span + 1 samples. Not from the first
    // sample: until a link's aligner has its round trips the first samples of a
    // busy start are stamped up to that start's delay late (the robot's span came
    // out 27-40 ms short in 3 of 20 runs with both cores saturated).
    EXPECT_TRUE(r.err.contains(QStringLiteral(" 0.00 % lost, 0 link losses"))) << r.err.toStdString();
    EXPECT_FALSE(r.err.contains(QStringLiteral("record: dropped"))) << r.err.toStdString();
    auto expectAllSamples = [](const char* name, const auto& samples, double rateHz) {
        const double from = samples.front().t + 2.0;
        const auto first = std::find_if(samples.begin(), samples.end(), [&](const auto& x) { return x.t >= from; });
        ASSERT_NE(first, samples.end()) << name;
        const auto n = static_cast<double>(std::distance(first, samples.end()));
        EXPECT_NEAR(n, rateHz * (samples.back().t - first->t) + 1, 2.0) << name;
    };
    expectAllSamples("robot", rec.robot, 100.0);
    expectAllSamples("shoulder", rec.shoulderMarg, 102.4);
    EXPECT_GT(rec.robot.back().t, durationS - 0.5);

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
    ASSERT_TRUE(record.waitForStarted(30000));
    // Until every stream has rows past the reference pose (so the recovered
    // session can be analysed): the rows' own session times, not a wall-clock
    // wait (the timeout only detects a hang).
    const double referenceEndS = core::readSessionMeta((original + QStringLiteral("/meta.json")).toStdString()).referencePose.tEndS;
    ASSERT_TRUE(waitFor([&] {
        for (const QString& f : kStreams) {
            if (lastCompleteRowTime(live + f) < referenceEndS + 1.0) return false;
        }
        return completeRows(live + QStringLiteral("/robot.csv")) > 300;
    }, 60000, 20)) << record.readAllStandardError().toStdString();
    // What is on disk just before the kill: every one of these rows must survive it.
    std::array<double, 3> lastBeforeKill{};
    for (std::size_t i = 0; i < 3; ++i) lastBeforeKill[i] = lastCompleteRowTime(live + kStreams[i]);
    record.kill();  // SIGKILL: no destructor, no flush, no "complete"
    ASSERT_TRUE(record.waitForFinished(60000));
    EXPECT_TRUE(readAll(live + QStringLiteral("/meta.json")).contains(QStringLiteral("\"state\": \"running\"")));

    CliResult r = runCli({QStringLiteral("recover"), live});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("recovered, marked interrupted"))) << r.out.toStdString();
    const core::SessionData s = core::readSession(live.toStdString());  // strict reader: every row whole
    // Nothing written before the kill is lost, and no stream lags the others by
    // more than a second (rows are written as they arrive, not held back).
    const std::array<double, 3> last{s.robot.back().t, s.armAcc.back().t, s.shoulderMarg.back().t};
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_GE(last[i], lastBeforeKill[i]) << kStreams[i].toStdString() << ": a row on disk before the kill was lost";
    }
    const double spread = *std::max_element(last.begin(), last.end()) - *std::min_element(last.begin(), last.end());
    EXPECT_LE(spread, 1.0) << "expected the three streams to end within 1 s of each other, got " << spread << " s";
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
