// SPDX-License-Identifier: GPL-3.0-or-later
// `orient IMU.csv --filter madgwick|default [--beta B] --out FILE.csv`: runs a
// MARG orientation filter over a recording (columns t,gx,gy,gz,ax,ay,az,mx,my,mz
// as in the BROAD files; rad/s, m/s², µT; extra columns ignored) and writes
// t,qw,qx,qy,qz (sensor to East–North–Up, Hamilton, one row per input row).
// Filters and frames: docs/orientation.md.

#include "core/io/csv_reader.h"
#include "core/io/csv_writer.h"
#include "core/orientation/madgwick_filter.h"
#include "core/orientation/shoulder_marg_filter.h"
#include "ui/cli/command.h"

#include <QCommandLineOption>
#include <QCommandLineParser>

#include <cmath>
#include <cstddef>
#include <string>

namespace armrehab::cli {
namespace {

enum class FilterKind { Madgwick, Default };

struct Counts {
    std::size_t accUnused = 0;
    std::size_t magUnused = 0;
    std::size_t rest = 0;
    std::size_t magRejected = 0;
};

void count(Counts& c, core::MargFlags f) {
    if ((f & core::kMargAccUnused) != 0) ++c.accUnused;
    if ((f & core::kMargMagUnused) != 0) ++c.magUnused;
    if ((f & core::kMargRest) != 0) ++c.rest;
    if ((f & core::kMargMagRejected) != 0) ++c.magRejected;
}

struct OrientOptions {
    QCommandLineOption filterOpt{QStringLiteral("filter"), QStringLiteral("Orientation filter."),
                                 QStringLiteral("NAME")};
    QCommandLineOption betaOpt{QStringLiteral("beta"), QStringLiteral("Madgwick gain beta in rad/s (default 0.12)."),
                               QStringLiteral("B")};
    QCommandLineOption outOpt{QStringLiteral("out"), QStringLiteral("Output CSV file."), QStringLiteral("FILE.csv")};
    OptionTable table() const {
        return {{filterOpt, betaOpt, outOpt},
                {{QStringLiteral("IMU.csv"), QStringLiteral("Input recording (t,gx,gy,gz,ax,ay,az,mx,my,mz).")}},
                {{QStringLiteral("filter"), {QStringLiteral("madgwick"), QStringLiteral("default")}}}};
    }
};

int runOrient(const QStringList& args, CliIo& io) {
    QCommandLineParser parser;
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    const OrientOptions options;
    const QCommandLineOption& filterOpt = options.filterOpt;
    const QCommandLineOption& betaOpt = options.betaOpt;
    const QCommandLineOption& outOpt = options.outOpt;
    options.table().addTo(parser);
    parseOrThrow(parser, QStringLiteral("orient"), args, 1, 1);

    if (!parser.isSet(filterOpt)) throw UsageError("orient: expected --filter madgwick|default");
    const QString filterName = parser.value(filterOpt);
    FilterKind kind{};
    if (filterName == QLatin1String("madgwick")) {
        kind = FilterKind::Madgwick;
    } else if (filterName == QLatin1String("default")) {
        kind = FilterKind::Default;
    } else {
        throw UsageError("orient: expected --filter madgwick or default, got '" + filterName.toStdString() + "'");
    }
    if (!parser.isSet(outOpt) || parser.value(outOpt).isEmpty()) throw UsageError("orient: expected --out FILE.csv");
    core::MadgwickFilter::Params madgwickParams;
    if (parser.isSet(betaOpt)) {
        if (kind != FilterKind::Madgwick) throw UsageError("orient: --beta applies to --filter madgwick only");
        bool ok = false;
        const double beta = parser.value(betaOpt).toDouble(&ok);
        if (!ok || !std::isfinite(beta) || beta < 0.0) {
            throw UsageError("orient: expected --beta a number >= 0 (rad/s), got '" +
                             parser.value(betaOpt).toStdString() + "'");
        }
        madgwickParams.beta = beta;
    }
    const std::string inPath = parser.positionalArguments().at(0).toStdString();
    const std::string outPath = parser.value(outOpt).toStdString();

    core::io::CsvReadOptions read;
    for (const char* c : {"t", "gx", "gy", "gz", "ax", "ay", "az", "mx", "my", "mz"}) read.columns.push_back({c});
    read.strictlyIncreasing = std::string("t");  // move-assign: GCC 12 -O3 false -Wrestrict on assign(const char*)
    read.minRows = 2;  // the sampling period comes from the time stamps
    const core::io::CsvTable table = core::io::readCsv(inPath, read);  // FileFormatError: exit 1
    const std::size_t n = table.rows();

    core::MadgwickFilter madgwick(madgwickParams);
    core::ShoulderMargFilter shoulder;
    if (kind == FilterKind::Madgwick) {
        const auto v = table.row(0);
        if (!madgwick.initFromSample(Eigen::Vector3d(v[4], v[5], v[6]), Eigen::Vector3d(v[7], v[8], v[9]))) {
            throw RunError(inPath + ":" + std::to_string(table.lineOfRow[0]) +
                           ": expected a first sample with non-zero acceleration and a magnetic field "
                           "not parallel to it (the filter is initialised from it)");
        }
    }
    // Created only once the input is known to be good: bad input leaves no output file.
    core::io::CsvWriter writer(outPath, {"t", "qw", "qx", "qy", "qz"});
    Counts counts;
    for (std::size_t r = 0; r < n; ++r) {
        const auto v = table.row(r);
        const Eigen::Vector3d gyr(v[1], v[2], v[3]);
        const Eigen::Vector3d acc(v[4], v[5], v[6]);
        const Eigen::Vector3d mag(v[7], v[8], v[9]);
        // dt from the time stamps; the first sample gets the first interval.
        const double dtS = r > 0 ? v[0] - table.at(r - 1, 0) : table.at(1, 0) - v[0];
        Eigen::Quaterniond q;
        if (kind == FilterKind::Madgwick) {
            count(counts, madgwick.update(gyr, acc, mag, dtS));
            q = madgwick.quaternion();
        } else {
            count(counts, shoulder.update(gyr, acc, mag, dtS));
            q = shoulder.quaternion();
        }
        writer.writeRow({v[0], q.w(), q.x(), q.y(), q.z()});
    }
    writer.close();
    io.out << "orient: " << n << " samples, filter " << filterName << ", written to "
           << QString::fromStdString(outPath) << '\n';
    if (counts.accUnused > 0) io.out << "orient: " << counts.accUnused << " samples without usable accelerometer\n";
    if (counts.magUnused > 0) io.out << "orient: " << counts.magUnused << " samples without usable magnetometer\n";
    if (kind == FilterKind::Default) {
        io.out << "orient: rest detected in " << counts.rest << " samples, magnetometer rejected in "
               << counts.magRejected << '\n';
    }
    return 0;
}

}  // namespace

std::vector<Command> orientCommands() {
    return {
        {QStringLiteral("orient"), QStringLiteral("IMU.csv --filter madgwick|default [--beta B] --out FILE.csv"),
         QStringLiteral("Sensor orientation (to East-North-Up) from a MARG recording."), runOrient, false,
         [] { return OrientOptions().table(); }},
    };
}

}  // namespace armrehab::cli
