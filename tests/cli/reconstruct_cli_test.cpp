// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-cli reconstruct / rom as processes (issue 9): a wrong unit is
// refused with the file, the likely unit and the fix; --force goes on and
// marks the output; the sensor calibration used is reported.
#include "cli_runner.h"

#include "core/io/json.h"
#include "core/session/session_io.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

namespace armrehab::test {
namespace {

const core::SessionData& shortSession() {
    static const core::SessionData s = [] {
        const core::sim::Scenario sc = core::sim::parseScenario(core::io::parseJson(R"({
          "seed": 8,
          "timeline": { "mag_rotation_s": 20, "dock_s": 2, "carry_s": 3, "settle_s": 1, "reference_s": 2 },
          "exercise": { "movements": 3, "tail_s": 0.5 },
          "arm_acc": { "noise_mps2": 0.02 },
          "shoulder_marg": { "gyr_noise_radps": 0.002, "mag_noise_uT": 0.3, "mag_bias_uT": [3, -2, 4] }
        })", "cli.json"));
        return core::sim::simulate(sc).session;
    }();
    return s;
}

QString writeVariant(const QTemporaryDir& tmp, const char* name, double gyroScale) {
    core::SessionData s = shortSession();
    for (auto& m : s.shoulderMarg) m.gyrRadPerS *= gyroScale;
    const QString dir = tmp.filePath(QString::fromLatin1(name));
    core::writeSession(dir.toStdString(), s);
    return dir;
}

TEST(ReconstructCli, reports_the_sensor_calibration_it_used) {
    QTemporaryDir tmp;
    const QString dir = writeVariant(tmp, "ok", 1.0);
    const QString out = tmp.filePath(QStringLiteral("q.csv"));
    const CliResult r = runCli({QStringLiteral("reconstruct"), dir, QStringLiteral("--out"), out});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("magnetometer calibration: fit of mag_rotation"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("gyroscope bias: mean at rest on the dock"))) << r.err.toStdString();
    EXPECT_FALSE(QFile::exists(out + QStringLiteral(".forced.txt")));

    const CliResult rom = runCli({QStringLiteral("rom"), dir});
    ASSERT_EQ(rom.exitCode, 0) << rom.err.toStdString();
    const core::io::JsonValue doc = core::io::parseJson(rom.out.toStdString(), "rom");
    const core::io::JsonValue& q = doc.at("quality");
    EXPECT_EQ(q.at("marg_calibration").at("mag_source").asString(), "mag_rotation");
    EXPECT_NEAR(q.at("marg_calibration").at("mag_hard_iron_uT").asNumber(), std::sqrt(9.0 + 4.0 + 16.0), 0.3);
    EXPECT_NE(q.at("rom_definition").asString().find("running median"), std::string::npos);
    EXPECT_FALSE(q.at("forced").asBool());
    EXPECT_EQ(q.at("input_problems").size(), 0u);
}

TEST(ReconstructCli, a_gyroscope_in_degrees_per_second_is_refused_unless_forced) {
    QTemporaryDir tmp;
    const QString dir = writeVariant(tmp, "deg", 180.0 / M_PI);
    const QString out = tmp.filePath(QStringLiteral("q.csv"));
    const CliResult r = runCli({QStringLiteral("reconstruct"), dir, QStringLiteral("--out"), out});
    EXPECT_NE(r.exitCode, 0);
    EXPECT_TRUE(r.err.contains(dir + QStringLiteral("/shoulder_marg.csv: expected the gyroscope in rad/s")))
        << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("likely in deg/s"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("--force"))) << r.err.toStdString();
    EXPECT_FALSE(QFile::exists(out));

    const CliResult forced = runCli({QStringLiteral("reconstruct"), dir, QStringLiteral("--out"), out, QStringLiteral("--force")});
    ASSERT_EQ(forced.exitCode, 0) << forced.err.toStdString();
    EXPECT_TRUE(QFile::exists(out));
    EXPECT_TRUE(QFile::exists(out + QStringLiteral(".forced.txt")));
    EXPECT_TRUE(forced.err.contains(QStringLiteral("warning:"))) << forced.err.toStdString();

    const CliResult rom = runCli({QStringLiteral("rom"), dir, QStringLiteral("--force")});
    ASSERT_EQ(rom.exitCode, 0) << rom.err.toStdString();
    const core::io::JsonValue doc = core::io::parseJson(rom.out.toStdString(), "rom");
    EXPECT_TRUE(doc.at("quality").at("forced").asBool());
    ASSERT_EQ(doc.at("quality").at("input_problems").size(), 1u);
}

}  // namespace
}  // namespace armrehab::test
