// SPDX-License-Identifier: GPL-3.0-or-later
// `reconstruct` and `rom`: the paper's algorithm on a recorded session folder
// (../shared/spec/session-format.md is the contract for input and output).

#include "core/analysis/movement_analysis.h"
#include "core/io/csv_reader.h"
#include "core/io/csv_writer.h"
#include "core/io/json.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/session/session_io.h"
#include "ui/cli/command.h"

#include <cmath>
#include <filesystem>

namespace armrehab::cli {
namespace {

core::ReconstructionParams paramsFrom(const QCommandLineParser& parser, const QCommandLineOption& filter,
                                      const QCommandLineOption& noIntegrate, const QCommandLineOption& maxGap) {
    core::ReconstructionParams params;
    if (parser.isSet(filter)) {
        const QString f = parser.value(filter);
        if (f == QLatin1String("madgwick")) {
            params.filter = core::MargFilterKind::Madgwick;
        } else if (f != QLatin1String("default")) {
            throw UsageError(("--filter: expected 'default' or 'madgwick', got '" + f + "'").toStdString());
        }
    }
    params.integrate = !parser.isSet(noIntegrate);
    if (parser.isSet(maxGap)) {
        bool ok = false;
        const double v = parser.value(maxGap).toDouble(&ok);
        if (!ok || !(v > 0.0)) {
            throw UsageError(("--max-gap: expected seconds > 0, got '" + parser.value(maxGap) + "'").toStdString());
        }
        params.maxSensorGapS = v;
    }
    return params;
}

struct CommonOptions {
    QCommandLineOption filter{QStringLiteral("filter"), QStringLiteral("Shoulder orientation filter: default|madgwick."),
                              QStringLiteral("name")};
    QCommandLineOption noIntegrate{QStringLiteral("no-integrate"),
                                   QStringLiteral("Plain closed form (no CLIK integration).")};
    QCommandLineOption maxGap{QStringLiteral("max-gap"),
                              QStringLiteral("Longest sensor gap bridged by interpolation, s (default 0.25)."),
                              QStringLiteral("s")};
    void addTo(QCommandLineParser& p) const { p.addOptions({filter, noIntegrate, maxGap}); }
};

core::ReconstructionResult reconstructDir(const QString& dir, const core::ReconstructionParams& params,
                                          core::SessionMeta* metaOut) {
    const core::SessionData session = core::readSession(std::filesystem::path(dir.toStdString()));
    if (metaOut != nullptr) *metaOut = session.meta;
    try {
        return core::reconstructSession(session, params);
    } catch (const std::invalid_argument& e) {
        throw RunError(dir.toStdString() + ": " + e.what());
    }
}

int runReconstruct(const QStringList& args, CliIo& io) {
    QCommandLineParser parser;
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("Output CSV file."), QStringLiteral("file"));
    parser.addOption(out);
    const CommonOptions common;
    common.addTo(parser);
    parseOrThrow(parser, QStringLiteral("reconstruct"), args, 1, 1);
    if (!parser.isSet(out)) throw UsageError("reconstruct: expected --out FILE.csv");
    const core::ReconstructionResult result =
        reconstructDir(parser.positionalArguments().first(),
                       paramsFrom(parser, common.filter, common.noIntegrate, common.maxGap), nullptr);

    core::io::CsvWriter writer(std::filesystem::path(parser.value(out).toStdString()),
                               {"t", "q1", "q2", "q3", "q4", "q5", "sx", "sy", "sz"}, {9, true});
    std::vector<core::io::CsvNumberFormat> formats(9, {9, true});
    formats[0] = {6, true};
    writer.setColumnFormats(formats);
    for (const auto& s : result.samples) {
        writer.writeRow({s.tS, s.qRad[0], s.qRad[1], s.qRad[2], s.qRad[3], s.qRad[4], s.p_s_r.x(), s.p_s_r.y(),
                         s.p_s_r.z()});
    }
    writer.close();
    if (result.invalidSamples > 0) {
        io.err << "reconstruct: " << result.invalidSamples << " of " << result.samples.size()
               << " samples flagged (a sensor was missing for longer than the gap limit); written as nan\n";
    }
    return 0;
}

core::io::JsonValue number(double v) { return std::isfinite(v) ? core::io::JsonValue(v) : core::io::JsonValue(nullptr); }

core::io::JsonValue rangesJson(const std::array<core::JointRange, core::kArmDof>& ranges) {
    core::io::JsonValue joints = core::io::JsonValue::object();
    for (int i = 0; i < core::kArmDof; ++i) {
        const auto& r = ranges[static_cast<std::size_t>(i)];
        core::io::JsonValue j = core::io::JsonValue::object();
        j.set("min", number(r.minRad));
        j.set("max", number(r.maxRad));
        j.set("range", number(r.rangeRad()));
        joints.set("q" + std::to_string(i + 1), j);
    }
    return joints;
}

int runRom(const QStringList& args, CliIo& io) {
    QCommandLineParser parser;
    const CommonOptions common;
    common.addTo(parser);
    parseOrThrow(parser, QStringLiteral("rom"), args, 1, 1);
    core::SessionMeta meta;
    const core::ReconstructionResult result =
        reconstructDir(parser.positionalArguments().first(),
                       paramsFrom(parser, common.filter, common.noIntegrate, common.maxGap), &meta);
    const auto track = core::toTrack(result);
    const core::ExerciseResult ex =
        core::analyseExercise(track, result.calibration.p_s_ref_r, core::rouletteLayout(meta));

    core::io::JsonValue doc = core::io::JsonValue::object();
    doc.set("format", "armrehab-rom");
    doc.set("version", 1);
    core::io::JsonValue units = core::io::JsonValue::object();
    units.set("angles", "rad");
    units.set("lengths", "m");
    units.set("times", "s");
    doc.set("units", units);
    doc.set("joints", rangesJson(ex.joints));
    doc.set("movements", static_cast<double>(ex.movements.size()));
    doc.set("max_shoulder_displacement", number(ex.maxShoulderDisplacementM));
    core::io::JsonValue events = core::io::JsonValue::array();
    for (const auto& e : ex.compensationEvents) {
        core::io::JsonValue ev = core::io::JsonValue::object();
        ev.set("start", e.startS);
        ev.set("end", e.endS);
        ev.set("peak_displacement", e.peakDisplacementM);
        ev.set("movement", static_cast<double>(e.movement + 1));
        ev.set("level", e.level == core::CompensationLevel::Alert ? "alert" : "caution");
        ev.set("fraction_above", e.fractionAbove);
        events.push(ev);
    }
    doc.set("compensation_events", events);
    core::io::JsonValue perMovement = core::io::JsonValue::array();
    for (std::size_t m = 0; m < ex.movements.size(); ++m) {
        const auto& mr = ex.movements[m];
        core::io::JsonValue mv = core::io::JsonValue::object();
        mv.set("index", static_cast<double>(m + 1));
        mv.set("start", mr.movement.startS);
        mv.set("end", mr.movement.endS);
        mv.set("direction", mr.movement.directionRad);
        mv.set("joints", rangesJson(mr.joints));
        mv.set("max_shoulder_displacement", number(mr.maxShoulderDisplacementM));
        perMovement.push(mv);
    }
    doc.set("per_movement", perMovement);
    core::io::JsonValue quality = core::io::JsonValue::object();
    quality.set("samples", static_cast<double>(ex.totalSamples));
    quality.set("valid_samples", static_cast<double>(ex.validSamples));
    quality.set("acc_mounting_correction", result.calibration.accMountingCorrectionRad);
    doc.set("quality", quality);
    io.out << QString::fromStdString(core::io::writeJson(doc)) << '\n';
    return 0;
}

}  // namespace

std::vector<Command> reconstructCommands() {
    return {
        {QStringLiteral("reconstruct"),
         QStringLiteral("SESSION_DIR --out FILE.csv [--filter default|madgwick] [--no-integrate] [--max-gap S]"),
         QStringLiteral("Joint angles and shoulder position per robot sample (t,q1..q5,sx,sy,sz)."), runReconstruct},
        {QStringLiteral("rom"), QStringLiteral("SESSION_DIR [--filter default|madgwick] [--no-integrate] [--max-gap S]"),
         QStringLiteral("Range of motion, movements, shoulder displacement and compensation events (JSON)."),
         runRom},
    };
}

}  // namespace armrehab::cli
