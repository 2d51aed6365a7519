// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-cli reconstruct / rom as processes (issue 9): a wrong unit is
// refused with the file, the likely unit and the fix; --force goes on and
// marks the output; the sensor calibration used is reported; every option
// (--no-integrate, --filter madgwick, --max-gap, all of them together)
// reconstructs a session of `armrehab-cli simulate` within the accuracy goal
// (Madgwick: within the paper's figure) against the simulator's own truth.csv.
#include "cli_runner.h"

#include "core/analysis/movement_analysis.h"
#include "core/io/csv_reader.h"
#include "core/io/json.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/session/session_io.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <memory>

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

// --- options against the simulator's truth ----------------------------------

/// A session written by `armrehab-cli simulate` with its truth.csv: 25 s, the
/// trunk leaning, 100 Hz sensors, one 0.4 s MARG gap at 15 s (longer than the
/// default --max-gap of 0.25 s, shorter than 0.5 s).
struct SimulatedSession {
    QTemporaryDir tmp;
    QString dir, truth;
    double gapStartS = 15.0, gapEndS = 15.4;
};

const SimulatedSession& simulatedSession() {
    static const std::unique_ptr<SimulatedSession> s = [] {
        auto out = std::make_unique<SimulatedSession>();
        const QString scenario = out->tmp.filePath(QStringLiteral("scenario.json"));
        QFile f(scenario);
        if (!f.open(QIODevice::WriteOnly)) return out;
        f.write(R"({
          "seed": 41,
          "timeline": { "dock_s": 2, "carry_s": 3, "settle_s": 1, "reference_s": 2 },
          "exercise": { "movements": 4, "tail_s": 0.5 },
          "trunk": { "translation_peak_m": 0.03, "lean_peak_deg": 4.0 },
          "arm_acc": { "noise_mps2": 0.02 },
          "shoulder_marg": { "gyr_noise_radps": 0.002, "mag_noise_uT": 0.3,
                             "gaps": [ { "t_start": 15.0, "duration_s": 0.4 } ] }
        })");
        f.close();
        out->dir = out->tmp.filePath(QStringLiteral("session"));
        out->truth = out->tmp.filePath(QStringLiteral("truth.csv"));
        const CliResult r = runCli({QStringLiteral("simulate"), scenario, QStringLiteral("--out"), out->dir,
                                    QStringLiteral("--truth"), out->truth});
        if (r.exitCode != 0) ADD_FAILURE() << "simulate failed: " << r.err.toStdString();
        return out;
    }();
    return *s;
}

struct TruthErrors {
    double meanJointRmseRad = 0.0;
    double shoulderRmseM = 0.0;
    double worstJointErrorRad = 0.0;
    std::size_t rows = 0;          ///< reconstruct's rows
    std::size_t compared = 0;      ///< finite rows compared with the truth
    std::size_t nanRows = 0;       ///< rows written as nan
    std::size_t nanInGap = 0;      ///< of which inside the MARG gap
    std::size_t rowsInGap = 0;     ///< rows inside the MARG gap
    double gapWorstJointErrorRad = 0.0;  ///< over the finite rows inside the gap
};

/// Runs reconstruct with `options` and compares its CSV with truth.csv, row
/// by row at the same times (one row per robot sample).
TruthErrors reconstructAgainstTruth(const QStringList& options) {
    const SimulatedSession& sim = simulatedSession();
    TruthErrors e;
    const QString out = sim.tmp.filePath(QStringLiteral("q_%1.csv").arg(qHash(options.join(QLatin1Char(' ')))));
    QStringList args{QStringLiteral("reconstruct"), sim.dir, QStringLiteral("--out"), out};
    args += options;
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    if (r.exitCode != 0) return e;
    EXPECT_FALSE(QFile::exists(out + QStringLiteral(".part"))) << "the temporary output must be gone";
    core::io::CsvReadOptions ro;
    for (const char* c : {"t", "q1", "q2", "q3", "q4", "q5", "sx", "sy", "sz"}) ro.columns.push_back({c, std::string(c) != "t"});
    const core::io::CsvTable rec = core::io::readCsv(out.toStdString(), ro);
    core::io::CsvReadOptions to;
    for (const char* c : {"t", "q1", "q2", "q3", "q4", "q5", "sx", "sy", "sz"}) to.columns.push_back({c, false});
    const core::io::CsvTable truth = core::io::readCsv(sim.truth.toStdString(), to);
    std::map<double, std::size_t> truthRow;  // by time
    for (std::size_t i = 0; i < truth.rows(); ++i) truthRow[truth.at(i, 0)] = i;
    e.rows = rec.rows();
    double sq[5] = {0, 0, 0, 0, 0}, sqS = 0.0;
    for (std::size_t i = 0; i < rec.rows(); ++i) {
        const double t = rec.at(i, 0);
        const bool inGap = t > sim.gapStartS && t < sim.gapEndS;
        if (inGap) ++e.rowsInGap;
        if (!std::isfinite(rec.at(i, 1))) {
            ++e.nanRows;
            if (inGap) ++e.nanInGap;
            continue;
        }
        // reconstruct writes t with 6 decimals, truth.csv with 10 digits: the
        // nearest truth row, within a microsecond.
        auto it = truthRow.lower_bound(t - 2e-6);
        if (it == truthRow.end() || std::abs(it->first - t) > 2e-6) {
            ADD_FAILURE() << "row at t = " << t << " s has no truth row at the same time";
            continue;
        }
        const std::size_t j = it->second;
        for (int q = 0; q < 5; ++q) {
            const double d = rec.at(i, 1 + q) - truth.at(j, 1 + q);
            sq[q] += d * d;
            e.worstJointErrorRad = std::max(e.worstJointErrorRad, std::abs(d));
            if (inGap) e.gapWorstJointErrorRad = std::max(e.gapWorstJointErrorRad, std::abs(d));
        }
        for (int c = 0; c < 3; ++c) sqS += std::pow(rec.at(i, 6 + c) - truth.at(j, 6 + c), 2);
        ++e.compared;
    }
    if (e.compared == 0) return e;
    for (double v : sq) e.meanJointRmseRad += std::sqrt(v / static_cast<double>(e.compared)) / 5.0;
    e.shoulderRmseM = std::sqrt(sqS / static_cast<double>(e.compared));
    std::cout << "[reconstruct " << options.join(QLatin1Char(' ')).toStdString() << "] mean joint RMSE "
              << e.meanJointRmseRad << " rad, shoulder " << e.shoulderRmseM * 1000 << " mm, worst "
              << e.worstJointErrorRad << " rad, " << e.nanRows << " nan rows (" << e.nanInGap << " of "
              << e.rowsInGap << " in the gap), worst in the gap " << e.gapWorstJointErrorRad << " rad\n";
    return e;
}

// The accuracy goal of issue 9 (mean joint RMSE ≤ 0.010 rad, shoulder ≤ 3.5 mm)
// holds with the default filter, with or without the CLIK integration and
// with the gap bridged; the MARG gap of 0.4 s is flagged (nan rows) at the
// default --max-gap of 0.25 s.

void expectWithinGoal(const TruthErrors& e, const char* what) {
    EXPECT_GT(e.compared, 1000U) << what;
    EXPECT_LE(e.meanJointRmseRad, 0.010) << what << ": expected mean joint RMSE <= 0.010 rad against truth.csv, got "
                                         << e.meanJointRmseRad;
    EXPECT_LE(e.shoulderRmseM, 0.0035) << what << ": expected shoulder RMSE <= 3.5 mm against truth.csv, got "
                                       << e.shoulderRmseM * 1000 << " mm";
}

/// Rows inside the 0.4 s gap: 100 Hz robot, less one robot period at each end
/// (the bracket around the gap's edges), a 2-sample tolerance.
constexpr std::size_t kGapRowsMin = 37;

TEST(ReconstructCliTruth, default_options_meet_the_goal_and_flag_the_long_marg_gap) {
    const TruthErrors e = reconstructAgainstTruth({});
    expectWithinGoal(e, "default");
    EXPECT_GE(e.rowsInGap, kGapRowsMin);
    EXPECT_EQ(e.nanInGap, e.rowsInGap) << "every row inside a MARG gap longer than --max-gap is nan";
    EXPECT_LE(e.nanRows, e.rowsInGap + 4) << "no nan row outside the gap (but its edges)";
}

TEST(ReconstructCliTruth, no_integrate_is_the_plain_closed_form_within_the_goal) {
    const TruthErrors e = reconstructAgainstTruth({QStringLiteral("--no-integrate")});
    expectWithinGoal(e, "--no-integrate");
    EXPECT_EQ(e.nanInGap, e.rowsInGap);
}

/// The paper's own result with its Madgwick filter and dock calibration on
/// real subjects (mean joint RMSE 0.047 rad). Madgwick (β = 0.1) turns its
/// heading from the dock's to the shoulder's over tens of seconds, longer than
/// this short session: it is kept for comparison and is not held to the
/// product's goal (measured here: 0.014 rad), only to the paper's figure.
constexpr double kPaperMeanJointRmseRad = 0.047;

TEST(ReconstructCliTruth, madgwick_filter_reaches_the_papers_accuracy) {
    const TruthErrors e = reconstructAgainstTruth({QStringLiteral("--filter"), QStringLiteral("madgwick")});
    EXPECT_GT(e.compared, 1000U);
    EXPECT_LE(e.meanJointRmseRad, kPaperMeanJointRmseRad)
        << "--filter madgwick: expected mean joint RMSE <= 0.047 rad (the paper), got " << e.meanJointRmseRad;
    EXPECT_LE(e.shoulderRmseM, 0.0035) << "the shoulder position does not depend on the heading";
    EXPECT_EQ(e.nanInGap, e.rowsInGap);
}

TEST(ReconstructCliTruth, max_gap_longer_than_the_gap_bridges_it_within_the_goal) {
    const TruthErrors e = reconstructAgainstTruth({QStringLiteral("--max-gap"), QStringLiteral("0.5")});
    expectWithinGoal(e, "--max-gap 0.5");
    EXPECT_GE(e.rowsInGap, kGapRowsMin);
    EXPECT_EQ(e.nanInGap, 0U) << "a 0.4 s gap is bridged with --max-gap 0.5";
    EXPECT_LE(e.nanRows, 2U) << "expected no nan row but at the session's ends";
    // Bridged by slerp between the filter's orientations on both sides: the
    // trunk leans by at most 4° over a movement of seconds, so across 0.4 s the
    // shoulder turns by well under 1°; with the joints' own error that stays
    // within 2° (0.035 rad).
    EXPECT_LE(e.gapWorstJointErrorRad, 0.035);
}

TEST(ReconstructCliTruth, every_option_at_once_meets_the_goal) {
    const TruthErrors e = reconstructAgainstTruth({QStringLiteral("--filter"), QStringLiteral("madgwick"),
                                                   QStringLiteral("--no-integrate"), QStringLiteral("--max-gap"),
                                                   QStringLiteral("0.5")});
    EXPECT_GT(e.compared, 1000U);
    EXPECT_LE(e.meanJointRmseRad, kPaperMeanJointRmseRad) << "madgwick + no-integrate + max-gap 0.5";
    EXPECT_LE(e.shoulderRmseM, 0.0035);
    EXPECT_EQ(e.nanInGap, 0U);
    EXPECT_LE(e.nanRows, 2U);
}

/// A JSON number of `rom` against the whole-track analysis' value, exactly
/// (the JSON writes the shortest form that reads back the same double; NaN is null).
void expectNumber(const core::io::JsonValue& v, double expected, const std::string& what) {
    if (std::isnan(expected)) {
        EXPECT_TRUE(v.isNull()) << what;
    } else {
        EXPECT_EQ(v.asNumber(), expected) << what;
    }
}

void expectJoints(const core::io::JsonValue& j, const std::array<core::JointRange, core::kArmDof>& r, const std::string& what) {
    for (int i = 0; i < core::kArmDof; ++i) {
        const core::io::JsonValue& q = j.at("q" + std::to_string(i + 1));
        expectNumber(q.at("min"), r[static_cast<std::size_t>(i)].minRad, what + " q" + std::to_string(i + 1) + " min");
        expectNumber(q.at("max"), r[static_cast<std::size_t>(i)].maxRad, what + " q" + std::to_string(i + 1) + " max");
    }
}

// `rom` analyses the samples as the reconstruction streams them
// (core::StreamingExerciseAnalyser): its JSON holds exactly what the
// whole-track analysis (core::analyseExercise over core::reconstructSession)
// finds on the same session read back, gap (flagged samples) and trunk lean included.
TEST(ReconstructCliTruth, rom_streams_to_the_whole_track_analysis) {
    const SimulatedSession& sim = simulatedSession();
    const CliResult r = runCli({QStringLiteral("rom"), sim.dir});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const core::io::JsonValue doc = core::io::parseJson(r.out.toStdString(), "rom");

    const core::SessionData session = core::readSession(sim.dir.toStdString());
    const core::ReconstructionResult rec = core::reconstructSession(session);
    const core::ExerciseResult ex =
        core::analyseExercise(core::toTrack(rec), rec.calibration.p_s_ref_r, core::rouletteLayout(session.meta));
    ASSERT_GE(ex.movements.size(), 4U);
    ASSERT_LT(ex.validSamples, ex.totalSamples) << "the gap's samples are flagged";

    expectJoints(doc.at("joints"), ex.joints, "exercise");
    EXPECT_EQ(doc.at("movements").asNumber(), static_cast<double>(ex.movements.size()));
    expectNumber(doc.at("max_shoulder_displacement"), ex.maxShoulderDisplacementM, "displacement");
    EXPECT_EQ(doc.at("quality").at("samples").asNumber(), static_cast<double>(ex.totalSamples));
    EXPECT_EQ(doc.at("quality").at("valid_samples").asNumber(), static_cast<double>(ex.validSamples));
    const core::io::JsonValue& per = doc.at("per_movement");
    ASSERT_EQ(per.size(), ex.movements.size());
    for (std::size_t m = 0; m < ex.movements.size(); ++m) {
        const std::string what = "movement " + std::to_string(m + 1);
        const core::io::JsonValue& mv = per.at(m);
        expectNumber(mv.at("start"), ex.movements[m].movement.startS, what + " start");
        expectNumber(mv.at("end"), ex.movements[m].movement.endS, what + " end");
        expectNumber(mv.at("direction"), ex.movements[m].movement.directionRad, what + " direction");
        expectJoints(mv.at("joints"), ex.movements[m].joints, what);
        expectNumber(mv.at("max_shoulder_displacement"), ex.movements[m].maxShoulderDisplacementM, what + " displacement");
    }
    const core::io::JsonValue& events = doc.at("compensation_events");
    ASSERT_EQ(events.size(), ex.compensationEvents.size());
    for (std::size_t e = 0; e < ex.compensationEvents.size(); ++e) {
        expectNumber(events.at(e).at("start"), ex.compensationEvents[e].startS, "event start");
        expectNumber(events.at(e).at("fraction_above"), ex.compensationEvents[e].fractionAbove, "event fraction");
    }
}

}  // namespace
}  // namespace armrehab::test
