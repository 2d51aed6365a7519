// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-cli orient as a process: output format, BROAD reference accuracy,
// malformed input (exit 1, file/line/problem) and usage errors (exit 2).

#include "cli_runner.h"
#include "core/io/csv_reader.h"
#include "core/orientation/orientation_error.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace armrehab::test {
namespace {

QString broadFile(const QString& stem) { return sharedDir() + QStringLiteral("/data/broad/") + stem + ".csv"; }

void writeFile(const QString& path, const QByteArray& text) {
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    f.write(text);
}

core::io::CsvTable readOutput(const QString& path) {
    core::io::CsvReadOptions o;
    for (const char* c : {"t", "qw", "qx", "qy", "qz"}) o.columns.push_back({c});
    return core::io::readCsv(path.toStdString(), o);
}

/// Runs orient on a BROAD trial and scores the written quaternions against the
/// trial's optical reference with the BROAD metric.
core::OrientationRmse orientBroad(const QString& stem, const QStringList& filterArgs, QTemporaryDir& dir) {
    const QString out = dir.filePath(stem + ".orient.csv");
    QStringList args{QStringLiteral("orient"), broadFile(stem)};
    args << filterArgs << QStringLiteral("--out") << out;
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    core::io::CsvReadOptions in;
    for (const char* c : {"t"}) in.columns.push_back({c});
    for (const char* c : {"qw", "qx", "qy", "qz"}) in.columns.push_back({c, true});
    in.columns.push_back({"movement"});
    const auto ref = core::io::readCsv(broadFile(stem).toStdString(), in);
    const auto est = readOutput(out);
    EXPECT_EQ(est.rows(), ref.rows());
    core::OrientationRmse rmse;
    if (est.rows() != ref.rows()) return rmse;
    for (std::size_t k = 0; k < ref.rows(); ++k) {
        EXPECT_EQ(est.at(k, 0), ref.at(k, 0)) << "row " << k;  // t copied exactly
        if (ref.at(k, 5) != 1.0) continue;
        rmse.add(Eigen::Quaterniond(est.at(k, 1), est.at(k, 2), est.at(k, 3), est.at(k, 4)),
                 Eigen::Quaterniond(ref.at(k, 1), ref.at(k, 2), ref.at(k, 3), ref.at(k, 4)));
    }
    return rmse;
}

TEST(OrientCli, madgwick_output_matches_the_broad_reference_like_the_library) {
    QTemporaryDir dir;
    const auto rmse = orientBroad(QStringLiteral("02_undisturbed_slow_rotation_B"),
                                  {QStringLiteral("--filter"), QStringLiteral("madgwick"), QStringLiteral("--beta"),
                                   QStringLiteral("0.12")},
                                  dir);
    ASSERT_GT(rmse.count(), 10000U);
    // Issue 3's acceptance figures for trial 02.
    EXPECT_NEAR(rmse.totalDeg(), 1.670, 0.02);
    EXPECT_NEAR(rmse.headingDeg(), 1.415, 0.02);
    EXPECT_NEAR(rmse.inclinationDeg(), 0.888, 0.02);
}

TEST(OrientCli, default_filter_output_is_accurate_on_a_disturbed_broad_trial) {
    QTemporaryDir dir;
    const auto rmse = orientBroad(QStringLiteral("31_disturbed_stationary_magnet_D"),
                                  {QStringLiteral("--filter"), QStringLiteral("default")}, dir);
    ASSERT_GT(rmse.count(), 10000U);
    EXPECT_LT(rmse.totalDeg(), 2.5);          // per-trial bound of docs/orientation.md
    EXPECT_LT(rmse.totalDeg(), 4.496 - 1.0);  // clearly better than Madgwick on it
}

TEST(OrientCli, writes_sensor_to_enu_and_ignores_extra_columns_in_any_order) {
    QTemporaryDir dir;
    // Sensor x towards magnetic north, z up, at rest: q_ENU_s is +90° about z.
    QByteArray text = "extra,mz,my,mx,az,ay,ax,gz,gy,gx,t\n";
    for (int k = 0; k < 5; ++k) text += "7,-40,0,20,9.81,0,0,0,0,0," + QByteArray::number(0.01 * k) + "\n";
    writeFile(dir.filePath("still.csv"), text);
    for (const char* filter : {"madgwick", "default"}) {
        const QString out = dir.filePath(QStringLiteral("still_%1.csv").arg(QLatin1String(filter)));
        const CliResult r = runCli({QStringLiteral("orient"), dir.filePath("still.csv"), QStringLiteral("--filter"),
                                    QString::fromLatin1(filter), QStringLiteral("--out"), out});
        ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
        QFile f(out);
        ASSERT_TRUE(f.open(QIODevice::ReadOnly));
        EXPECT_EQ(f.readLine().trimmed(), QByteArray("t,qw,qx,qy,qz"));
        const auto table = readOutput(out);
        ASSERT_EQ(table.rows(), 5U);
        const Eigen::Quaterniond expected(std::sqrt(0.5), 0.0, 0.0, std::sqrt(0.5));
        for (std::size_t k = 0; k < table.rows(); ++k) {
            const Eigen::Quaterniond q(table.at(k, 1), table.at(k, 2), table.at(k, 3), table.at(k, 4));
            EXPECT_LT(core::orientationError(q, expected).totalRad, 1e-6) << filter << " row " << k;
            EXPECT_DOUBLE_EQ(table.at(k, 0), 0.01 * static_cast<double>(k));
        }
    }
}

struct BadInput {
    const char* name;
    QByteArray text;
    const char* expectInError;  ///< besides the file name
};

TEST(OrientCli, malformed_input_names_file_line_and_problem_and_exits_1) {
    QTemporaryDir dir;
    const QByteArray header = "t,gx,gy,gz,ax,ay,az,mx,my,mz\n";
    const QByteArray row0 = "0,0,0,0,0,0,9.81,20,0,-40\n";
    const QByteArray row1 = "0.01,0,0,0,0,0,9.81,20,0,-40\n";
    const BadInput cases[] = {
        {"bad_number.csv", header + row0 + row1 + "0.02,0,0,x,0,0,9.81,20,0,-40\n", ":4:"},
        {"short_row.csv", header + row0 + "0.01,0,0,0,0,0,9.81,20,0\n", ":3:"},
        {"nan_value.csv", header + row0 + "0.01,0,0,0,nan,0,9.81,20,0,-40\n", ":3:"},
        {"time_backwards.csv", header + row1 + row0, ":3:"},
        {"missing_column.csv", "t,gx,gy,gz,ax,ay,az,mx,my\n0,0,0,0,0,0,9.81,20,0\n", "mz"},
        {"one_row.csv", header + row0, "row"},
        {"zero_first_sample.csv", header + "0,0,0,0,0,0,0,20,0,-40\n" + row1, ":2:"},
    };
    for (const auto& c : cases) {
        const QString in = dir.filePath(QString::fromLatin1(c.name));
        writeFile(in, c.text);
        const CliResult r = runCli({QStringLiteral("orient"), in, QStringLiteral("--filter"),
                                    QStringLiteral("madgwick"), QStringLiteral("--out"), dir.filePath("out.csv")});
        EXPECT_FALSE(QFile::exists(dir.filePath("out.csv"))) << c.name << ": bad input must leave no output";
        EXPECT_EQ(r.exitCode, 1) << c.name << ": " << r.err.toStdString();
        EXPECT_TRUE(r.err.contains(QString::fromLatin1(c.name))) << c.name << ": " << r.err.toStdString();
        EXPECT_TRUE(r.err.contains(QString::fromLatin1(c.expectInError))) << c.name << ": " << r.err.toStdString();
    }
    const CliResult missing = runCli({QStringLiteral("orient"), dir.filePath("nope.csv"), QStringLiteral("--filter"),
                                      QStringLiteral("default"), QStringLiteral("--out"), dir.filePath("out.csv")});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(missing.err.contains(QStringLiteral("nope.csv"))) << missing.err.toStdString();

    // An output that cannot be created is a run failure naming it.
    writeFile(dir.filePath("good.csv"), header + row0 + row1);
    const QString badOut = dir.filePath("no_such_dir/out.csv");
    const CliResult unwritable = runCli({QStringLiteral("orient"), dir.filePath("good.csv"), QStringLiteral("--filter"),
                                         QStringLiteral("default"), QStringLiteral("--out"), badOut});
    EXPECT_EQ(unwritable.exitCode, 1);
    EXPECT_TRUE(unwritable.err.contains(QStringLiteral("no_such_dir"))) << unwritable.err.toStdString();
}

TEST(OrientCli, usage_errors_exit_2) {
    QTemporaryDir dir;
    const QString in = broadFile(QStringLiteral("02_undisturbed_slow_rotation_B"));
    const QString out = dir.filePath("out.csv");
    const QStringList cases[] = {
        {QStringLiteral("orient")},
        {QStringLiteral("orient"), in, QStringLiteral("--out"), out},
        {QStringLiteral("orient"), in, QStringLiteral("--filter"), QStringLiteral("kalman"), QStringLiteral("--out"), out},
        {QStringLiteral("orient"), in, QStringLiteral("--filter"), QStringLiteral("default")},
        {QStringLiteral("orient"), in, QStringLiteral("--filter"), QStringLiteral("default"), QStringLiteral("--beta"),
         QStringLiteral("0.1"), QStringLiteral("--out"), out},
        {QStringLiteral("orient"), in, QStringLiteral("--filter"), QStringLiteral("madgwick"), QStringLiteral("--beta"),
         QStringLiteral("-1"), QStringLiteral("--out"), out},
        {QStringLiteral("orient"), in, QStringLiteral("--filter"), QStringLiteral("madgwick"), QStringLiteral("--beta"),
         QStringLiteral("abc"), QStringLiteral("--out"), out},
        {QStringLiteral("orient"), in, in, QStringLiteral("--filter"), QStringLiteral("madgwick"), QStringLiteral("--out"), out},
        {QStringLiteral("orient"), in, QStringLiteral("--filter"), QStringLiteral("madgwick"), QStringLiteral("--bogus"),
         QStringLiteral("--out"), out},
    };
    for (const auto& args : cases) {
        const CliResult r = runCli(args);
        EXPECT_EQ(r.exitCode, 2) << args.join(' ').toStdString() << ": " << r.err.toStdString();
        EXPECT_FALSE(r.err.isEmpty());
    }
    EXPECT_FALSE(QFile::exists(out));
}

}  // namespace
}  // namespace armrehab::test
