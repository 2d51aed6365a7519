// SPDX-License-Identifier: GPL-3.0-or-later
// `reconstruct` and `rom`: the paper's algorithm on a recorded session folder
// (../shared/spec/session-format.md is the contract for input and output).

#include "core/analysis/movement_analysis.h"
#include "core/analysis/streaming_analysis.h"
#include "core/io/csv_reader.h"
#include "core/io/csv_writer.h"
#include "core/io/json.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/session/session_events.h"
#include "core/session/session_io.h"
#include "ui/cli/command.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <span>
#include <sstream>

#if defined(__GLIBC__) && defined(__linux__)
#include <malloc.h>
#include <sys/mman.h>
#endif

namespace armrehab::cli {
namespace {

/// The offline commands fill and free buffers of a few MB per window (input
/// samples, closed-form and fit workspaces). With glibc's defaults the large
/// ones are fresh mmaps given back at each free, and every 4 KiB page of them
/// costs a page fault (≈ 4800 on a 2-minute session, a third of its CPU time,
/// docs/performance.md). Keep freed memory in the heap for the next window
/// (no trimming, no mmap per buffer) and let the kernel back the heap with
/// 2 MiB pages: ≈ 1000 faults. Peak RSS grows by at most the heap's rounding
/// to huge pages. Only glibc on Linux; elsewhere the defaults stay.
void prepareHeapForWindows() {
#if defined(__GLIBC__) && defined(__linux__)
    constexpr std::size_t kMiB = std::size_t{1} << 20;
    mallopt(M_MMAP_THRESHOLD, static_cast<int>(256 * kMiB));
    mallopt(M_TRIM_THRESHOLD, static_cast<int>(512 * kMiB));
    mallopt(M_TOP_PAD, static_cast<int>(16 * kMiB));
    // Grow the heap once by what a window needs and mark it for huge pages;
    // freed, it stays the heap's top for the buffers that follow (untouched
    // pages cost nothing).
    constexpr std::size_t kArena = 48 * kMiB;
    if (void* block = std::malloc(kArena)) {
        constexpr std::uintptr_t kHuge = 2 * kMiB;
        const auto at = reinterpret_cast<std::uintptr_t>(block);
        const std::uintptr_t begin = (at + kHuge - 1) & ~(kHuge - 1);
        const std::uintptr_t end = (at + kArena) & ~(kHuge - 1);
        if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
        std::free(block);
    }
#endif
}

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
    QCommandLineOption force{QStringLiteral("force"),
                             QStringLiteral("Go on although a stream reads like a wrong unit (the output is marked).")};
    void addTo(QCommandLineParser& p) const { p.addOptions({filter, noIntegrate, maxGap, force}); }
};

struct DirResult {
    core::StreamedReconstruction result;
    core::InputCheckResult input;
    bool forced = false;  ///< a wrong unit was found and --force given
};

/// Reads (streamed, row by row), checks the units (input_check.h) and
/// reconstructs a session folder in windows, giving each output sample to
/// `sink` as it is produced: memory stays bounded whatever the session's
/// length. The unit check sees every sample; it is decided at the end, so a
/// wrong unit stops with the checks' messages (after the sink has seen the
/// samples: the caller writes to a temporary file) unless `force`; then the
/// problems are reported on stderr and the caller marks its output.
DirResult reconstructDir(const QString& dir, const core::ReconstructionParams& params, bool force, CliIo& io,
                         core::SessionMeta* metaOut, const core::ReconstructedSampleSink& sink,
                         const std::function<void(const core::SessionMeta&, const core::Calibration&)>& onCalibrated = {}) {
    const std::filesystem::path folder(dir.toStdString());
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) {
        throw core::io::FileFormatError(folder.string(), 0,
                                        "expected a session folder, got " +
                                            std::string(std::filesystem::exists(folder, ec) ? "a file" : "nothing"));
    }
    const core::SessionMeta meta = core::readSessionMeta(folder / "meta.json");
    if (metaOut != nullptr) *metaOut = meta;
    core::RobotCsvStream robot(folder / "robot.csv");
    core::ArmAccCsvStream acc(folder / "arm_acc.csv");
    core::ShoulderMargCsvStream marg(folder / "shoulder_marg.csv");
    core::StreamInputChecker checker;
    core::SessionStreams streams;
    streams.robot = [&](core::RobotSample& s) { return robot.next(s); };
    streams.armAcc = [&](core::AccSample& s) {
        if (!acc.next(s)) return false;
        checker.addArmAcc(s);
        return true;
    };
    streams.shoulderMarg = [&](core::MargSample& s) {
        if (!marg.next(s)) return false;
        checker.addShoulderMarg(s);
        return true;
    };
    DirResult out;
    const std::string name = dir.toStdString();
    std::string reconstructionError;
    try {
        out.result = core::reconstructStreamed(meta, streams, sink, params, [&](const core::Calibration& c) {
            if (onCalibrated) onCalibrated(meta, c);
        });
    } catch (const std::invalid_argument& e) {
        reconstructionError = name + ": " + e.what();
    }
    // The unit check covers every sample (as checkSessionInput on the whole
    // session): read what the reconstruction did not need.
    {
        core::RobotSample r;
        while (robot.next(r)) {
        }
        core::AccSample a;
        while (streams.armAcc(a)) {
        }
        core::MargSample m;
        while (streams.shoulderMarg(m)) {
        }
    }
    out.input.problems = checker.problems();
    for (const auto& p : out.input.problems) out.input.flags |= p.flag;
    if (out.input.refused() && !force) {
        std::string msg;
        for (const auto& p : out.input.problems) {
            if (p.refusal()) msg += (msg.empty() ? "" : "\n") + name + "/" + p.message;
        }
        throw RunError(msg);
    }
    for (const auto& p : out.input.problems) {
        io.err << "warning: " << QString::fromStdString(name + "/" + p.message) << '\n';
    }
    if (!reconstructionError.empty()) throw RunError(reconstructionError);
    out.forced = out.input.refused();
    return out;
}

std::string describeSensor(const core::MargSensorCalibration& c) {
    std::ostringstream s;
    s << "magnetometer calibration: ";
    if (c.magSource == "marg_calibration") {
        s << "marg_calibration of meta.json";
    } else if (c.magSource == "mag_rotation") {
        s << "fit of mag_rotation (residual " << 100.0 * c.magFitResidual << " %, coverage "
          << 100.0 * c.magFitCoverage << " %, field " << c.magFieldStrengthUT << " uT, hard iron "
          << c.magHardIronUT.norm() << " uT)";
    } else {
        s << "none (the filter's own estimates)";
        if (!c.magFitRefusal.empty()) s << "; mag_rotation fit refused: " << c.magFitRefusal;
    }
    s << "; gyroscope bias: ";
    if (c.gyroSource == "marg_calibration") {
        s << "marg_calibration of meta.json";
    } else if (c.gyroSource == "dock") {
        s << "mean at rest on the dock (" << c.gyroBiasRadPerS.norm() << " rad/s)";
    } else {
        s << "the filter's own estimate";
    }
    s << "; field at the reference pose " << c.referenceFieldUT << " uT";
    return s.str();
}

core::io::JsonValue number(double v);

core::io::JsonValue sensorJson(const core::MargSensorCalibration& c) {
    core::io::JsonValue j = core::io::JsonValue::object();
    j.set("mag_source", c.magSource);
    j.set("gyro_source", c.gyroSource);
    j.set("mag_fit_residual", number(c.magFitResidual));
    j.set("mag_fit_coverage", number(c.magFitCoverage));
    j.set("mag_field_uT", number(c.magFieldStrengthUT));
    j.set("mag_hard_iron_uT", number(c.magHardIronUT.norm()));
    j.set("gyro_bias_rad_s", number(c.gyroBiasRadPerS.norm()));
    j.set("reference_field_uT", number(c.referenceFieldUT));
    if (!c.magFitRefusal.empty()) j.set("mag_fit_refusal", c.magFitRefusal);
    return j;
}

int runReconstruct(const QStringList& args, CliIo& io) {
    QCommandLineParser parser;
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("Output CSV file."), QStringLiteral("file"));
    parser.addOption(out);
    const CommonOptions common;
    common.addTo(parser);
    parseOrThrow(parser, QStringLiteral("reconstruct"), args, 1, 1);
    if (!parser.isSet(out)) throw UsageError("reconstruct: expected --out FILE.csv");
    prepareHeapForWindows();
    // Rows are written as they are produced, to a temporary file that takes
    // the output's name once the session has been read and checked whole.
    const std::filesystem::path outPath(parser.value(out).toStdString());
    const std::filesystem::path partial(outPath.string() + ".part");
    DirResult dr;
    {
        core::io::CsvWriter writer(partial, {"t", "q1", "q2", "q3", "q4", "q5", "sx", "sy", "sz"}, {9, true});
        std::vector<core::io::CsvNumberFormat> formats(9, {9, true});
        formats[0] = {6, true};
        writer.setColumnFormats(formats);
        try {
            dr = reconstructDir(parser.positionalArguments().first(),
                                paramsFrom(parser, common.filter, common.noIntegrate, common.maxGap),
                                parser.isSet(common.force), io, nullptr, [&](const core::ReconstructedSample& s) {
                                    writer.writeRow({s.tS, s.qRad[0], s.qRad[1], s.qRad[2], s.qRad[3], s.qRad[4],
                                                     s.p_s_r.x(), s.p_s_r.y(), s.p_s_r.z()});
                                });
            writer.close();
        } catch (...) {
            // Nothing half-written keeps the output's name (the writer's
            // destructor closes the removed file).
            std::error_code ec;
            std::filesystem::remove(partial, ec);
            throw;
        }
    }
    {
        std::error_code ec;
        std::filesystem::rename(partial, outPath, ec);
        if (ec) {
            std::filesystem::remove(partial, ec);
            throw RunError(outPath.string() + ": expected to write the output, got " + ec.message());
        }
    }
    const core::StreamedReconstruction& result = dr.result;
    if (result.invalidSamples > 0) {
        io.err << "reconstruct: " << result.invalidSamples << " of " << result.samples
               << " samples flagged (a sensor was missing for longer than the gap limit); written as nan\n";
    }
    io.err << "reconstruct: " << QString::fromStdString(describeSensor(result.calibration.sensor)) << '\n';
    if (dr.forced) {
        // The contract's CSV has no room for a mark: a sidecar file says it.
        const std::filesystem::path mark = std::filesystem::path(parser.value(out).toStdString() + ".forced.txt");
        std::ofstream f(mark);
        f << "written with --force despite:\n";
        for (const auto& p : dr.input.problems) f << p.message << '\n';
        f.close();
        if (!f) throw RunError(mark.string() + ": expected to write the --force mark, got a write error");
        io.err << "reconstruct: written with --force despite a wrong unit; marked in "
               << QString::fromStdString(mark.string()) << '\n';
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

/// events.csv's target indices against meta.json's roulette: a target the
/// exercise does not have is a malformed file (the events would attribute
/// movements to a target that was never shown). Without an exercise in
/// meta.json (or its target count) only the reader's check (≥ -1) applies.
/// @throws core::io::FileFormatError naming `file` and the event's line.
void checkEventTargets(const core::EventsReadResult& events, const core::SessionMeta& meta, const std::string& file) {
    if (!meta.exercise || meta.exercise->targets <= 0) return;
    const int targets = meta.exercise->targets;
    for (std::size_t i = 0; i < events.events.size(); ++i) {
        const int target = events.events[i].target;
        if (target >= targets) {
            throw core::io::FileFormatError(file, i < events.lines.size() ? events.lines[i] : 0,
                                            "expected a target index from -1 to " + std::to_string(targets - 1) +
                                                " (meta.json's exercise has " + std::to_string(targets) +
                                                " targets), got " + std::to_string(target));
        }
    }
}

int runRom(const QStringList& args, CliIo& io) {
    QCommandLineParser parser;
    const CommonOptions common;
    common.addTo(parser);
    parseOrThrow(parser, QStringLiteral("rom"), args, 1, 1);
    prepareHeapForWindows();
    // The exercise's events (events.csv, optional): read and checked whole
    // before the reconstruction (they are small; a malformed file stops here,
    // naming the file and the line), their movements then replace the hand
    // path's as in the application (core/analysis/event_segmentation.h).
    const std::filesystem::path folder(parser.positionalArguments().first().toStdString());
    std::optional<core::EventsReadResult> sessionEvents;
    {
        std::error_code ec;
        if (std::filesystem::is_directory(folder, ec)) sessionEvents = core::readSessionEvents(folder);
    }
    const auto makeAnalyser = [&](std::optional<core::StreamingExerciseAnalyser>& a, const core::SessionMeta& m,
                                  const Eigen::Vector3d& p_s_ref_r) {
        if (!sessionEvents) {
            a.emplace(p_s_ref_r, core::rouletteLayout(m));
            return;
        }
        checkEventTargets(*sessionEvents, m, (folder / "events.csv").string());
        a.emplace(p_s_ref_r, core::rouletteLayout(m), std::span<const core::SessionEvent>(sessionEvents->events));
    };
    core::SessionMeta meta;
    // The analysis streams (core/analysis/streaming_analysis.h): each sample
    // is analysed as the reconstruction produces it, once the calibration
    // has given the shoulder's reference position, so memory stays flat in
    // the session's length.
    std::optional<core::StreamingExerciseAnalyser> analyser;
    const DirResult dr = reconstructDir(
        parser.positionalArguments().first(), paramsFrom(parser, common.filter, common.noIntegrate, common.maxGap),
        parser.isSet(common.force), io, &meta,
        [&](const core::ReconstructedSample& s) { analyser->add(core::toTrackPoint(s)); },
        [&](const core::SessionMeta& m, const core::Calibration& c) {
            makeAnalyser(analyser, m, c.p_s_ref_r);
        });
    const core::StreamedReconstruction& result = dr.result;
    if (!analyser) makeAnalyser(analyser, meta, result.calibration.p_s_ref_r);
    const core::ExerciseResult ex = analyser->finish();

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
    quality.set("marg_calibration", sensorJson(result.calibration.sensor));
    // Which segmentation gave the movements (the contract lets readers ignore
    // extra keys): "events" (events.csv's target_shown → target_delivered) or
    // "path" (the hand's distance from the centre: no events.csv, or none of
    // its movements held two samples).
    core::io::JsonValue seg = core::io::JsonValue::object();
    seg.set("method", analyser->segmentedByEvents() ? "events" : "path");
    if (sessionEvents) {
        const core::EventSegmentationDiagnostics& d = analyser->eventDiagnostics();
        seg.set("event_movements", static_cast<double>(analyser->eventMovements()));
        seg.set("abandoned", static_cast<double>(d.abandoned));
        seg.set("unmatched_deliveries", static_cast<double>(d.unmatchedDeliveries));
        seg.set("without_samples", static_cast<double>(d.tooFewSamples));
        seg.set("ignored_rows", static_cast<double>(sessionEvents->ignoredRows));
    }
    quality.set("segmentation", seg);
    quality.set("rom_definition",
                "max - min over the exercise's valid samples of each joint after a centred running median of " +
                    std::to_string(core::kRomMedianSamples) +
                    " valid samples: an extreme counts when held for 3 samples; one bad sample cannot move it");
    core::io::JsonValue problems = core::io::JsonValue::array();
    for (const auto& p : dr.input.problems) problems.push(p.message);
    quality.set("input_problems", problems);
    quality.set("forced", dr.forced);
    doc.set("quality", quality);
    io.out << QString::fromStdString(core::io::writeJson(doc)) << '\n';
    return 0;
}

}  // namespace

std::vector<Command> reconstructCommands() {
    return {
        {QStringLiteral("reconstruct"),
         QStringLiteral("SESSION_DIR --out FILE.csv [--filter default|madgwick] [--no-integrate] [--max-gap S] [--force]"),
         QStringLiteral("Joint angles and shoulder position per robot sample (t,q1..q5,sx,sy,sz)."), runReconstruct},
        {QStringLiteral("rom"), QStringLiteral("SESSION_DIR [--filter default|madgwick] [--no-integrate] [--max-gap S] [--force]"),
         QStringLiteral("Range of motion, movements, shoulder displacement and compensation events (JSON)."),
         runRom},
    };
}

}  // namespace armrehab::cli
