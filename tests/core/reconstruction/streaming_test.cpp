// SPDX-License-Identifier: GPL-3.0-or-later
// Offline reconstruction in windows with streamed input and output (issue 9,
// memory): the windowed result equals one pass over the whole session, the
// samples held at once are bounded by the window whatever the session's
// length (counted, not timed), output leaves as it is produced, and the
// streaming CSV readers read exactly what the whole-file readers read.
#include "core/io/csv_reader.h"
#include "core/io/csv_writer.h"
#include "core/io/json.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/session/session_io.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace armrehab::core {
namespace {

namespace fs = std::filesystem;

/// A short virtual patient: 2 s dock, 3 s carry, 1 s settle, 2 s reference
/// pose, then `movements` roulette movements of ≈ 3.9 s; 51.2 Hz sensors with
/// dropouts and gaps (the hardest case for windows: flagged stretches and
/// MARG re-convergence across window boundaries).
sim::SimulationOutput shortPatient(int movements, const std::string& side = "right", int seed = 21) {
    std::ostringstream json;
    json << R"({ "seed": )" << seed << R"(,
      "subject": { "side": ")" << side << R"(" },
      "timeline": { "dock_s": 2, "carry_s": 3, "settle_s": 1, "reference_s": 2 },
      "exercise": { "movements": )" << movements << R"(, "tail_s": 0.5 },
      "robot": { "rate_hz": 100, "jitter_s": 0.0005, "drop_probability": 0.01 },
      "arm_acc": { "rate_hz": 51.2, "jitter_s": 0.001, "noise_mps2": 0.02, "drop_probability": 0.03,
                   "gaps": [ { "t_start": 14.0, "duration_s": 0.6 } ] },
      "shoulder_marg": { "rate_hz": 51.2, "jitter_s": 0.001, "gyr_noise_radps": 0.002, "mag_noise_uT": 0.3,
                         "drop_probability": 0.03, "gaps": [ { "t_start": 19.0, "duration_s": 0.7 } ] } })";
    return sim::simulate(sim::parseScenario(io::parseJson(json.str(), "streaming.json")));
}

struct Counted {
    std::size_t robotPulled = 0;
    double lastRobotPulledS = -1e300;
};

/// The streams of a session in memory, counting what has been pulled.
SessionStreams countedStreams(const SessionData& s, Counted& c) {
    SessionStreams streams = memoryStreams(s);
    streams.robot = [&s, &c, i = std::size_t{0}](RobotSample& out) mutable {
        if (i >= s.robot.size()) return false;
        out = s.robot[i++];
        ++c.robotPulled;
        c.lastRobotPulledS = out.t;
        return true;
    };
    return streams;
}

void expectSameSamples(const std::vector<ReconstructedSample>& a, const std::vector<ReconstructedSample>& b,
                       const std::string& what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    double worstQ = 0.0, worstS = 0.0;
    std::size_t flagDiff = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].tS, b[i].tS) << what << " sample " << i;
        if (a[i].flags != b[i].flags) ++flagDiff;
        if (!a[i].valid() || !b[i].valid()) continue;
        worstQ = std::max(worstQ, (a[i].qRad - b[i].qRad).cwiseAbs().maxCoeff());
        worstS = std::max(worstS, (a[i].p_s_r - b[i].p_s_r).norm());
    }
    // The same arithmetic on the same samples: equal up to rounding.
    EXPECT_EQ(flagDiff, 0U) << what << ": expected identical flags";
    EXPECT_LT(worstQ, 1e-9) << what << ": expected the windowed joints equal to one pass, got a difference of "
                            << worstQ << " rad";
    EXPECT_LT(worstS, 1e-9) << what << ": expected the windowed shoulder equal to one pass, got " << worstS << " m";
}

TEST(WindowedReconstruction, equals_one_pass_over_the_whole_session) {
    for (const std::string side : {"right", "left"}) {
        const sim::SimulationOutput sim = shortPatient(3, side);
        ReconstructionParams one;
        one.offlineWindowS = 0.0;  // the whole session at once
        // The window mechanics, exactly: the forward–backward pass's backward
        // start depends on the window (checked below to its own bound).
        one.margForwardBackward = false;
        const ReconstructionResult whole = reconstructSession(sim.session, one);
        ASSERT_GT(whole.samples.size(), 800U);
        ASSERT_GT(whole.invalidSamples, 10U) << "the scenario is meant to have flagged stretches";
        for (const double windowS : {3.0}) {
            ReconstructionParams p;
            p.offlineWindowS = windowS;
            p.margForwardBackward = false;
            const ReconstructionResult windowed = reconstructSession(sim.session, p);
            expectSameSamples(whole.samples, windowed.samples, side + " arm, window " + std::to_string(windowS) + " s");
            EXPECT_EQ(windowed.invalidSamples, whole.invalidSamples);
            EXPECT_EQ(windowed.calibration.p_s_ref_r, whole.calibration.p_s_ref_r);
        }
        // Madgwick and the plain closed form go through the same windows.
        if (side == "left") continue;
        ReconstructionParams mg = one;
        mg.filter = MargFilterKind::Madgwick;
        mg.integrate = false;
        const ReconstructionResult mgWhole = reconstructSession(sim.session, mg);
        mg.offlineWindowS = 4.0;
        expectSameSamples(mgWhole.samples, reconstructSession(sim.session, mg).samples, side + " arm, madgwick");
    }
}

TEST(WindowedReconstruction, forward_backward_pass_in_windows_stays_within_1e_4_rad_of_one_pass) {
    // The backward pass of a window starts margSmoothingLeadS after what the
    // window needs, from the forward state there; over the whole session it
    // starts at the end. The difference decays with the filter's time
    // constants (heading 9 s): a lead of 30 s leaves e^(−30/9) ≈ 4 % of the
    // difference between the forward and backward estimates (≈ 2 mrad).
    const sim::SimulationOutput sim = shortPatient(20, "right", 5);
    ReconstructionParams one;
    one.offlineWindowS = 0.0;
    const ReconstructionResult whole = reconstructSession(sim.session, one);
    ReconstructionParams p;
    p.offlineWindowS = 3.0;
    const ReconstructionResult windowed = reconstructSession(sim.session, p);
    ASSERT_EQ(whole.samples.size(), windowed.samples.size());
    ASSERT_GT(sim.session.robot.back().t - sim.session.meta.referencePose.tEndS, 2.0 * p.margSmoothingLeadS)
        << "the session must be long enough for windows whose backward pass does not start at its end";
    double worst = 0.0;
    std::size_t compared = 0;
    for (std::size_t i = 0; i < whole.samples.size(); ++i) {
        const ReconstructedSample& a = whole.samples[i];
        const ReconstructedSample& b = windowed.samples[i];
        ASSERT_EQ(a.flags, b.flags);
        if (!a.valid()) continue;
        worst = std::max(worst, (a.qRad - b.qRad).cwiseAbs().maxCoeff());
        ++compared;
    }
    EXPECT_GT(compared, whole.samples.size() / 2);
    EXPECT_LT(worst, 1e-4) << "expected windowed forward-backward joints within 1e-4 rad of one pass";
}

TEST(WindowedReconstruction, holds_samples_bounded_by_the_window_whatever_the_length) {
    // A session and one 4× longer: the most samples held at once must not grow
    // with the length; it is bounded by the calibration prefix (the session up
    // to the reference pose's end) plus the window and its two margins.
    const sim::SimulationOutput shortSim = shortPatient(3, "right", 5);
    const sim::SimulationOutput longSim = shortPatient(12, "right", 5);
    ReconstructionParams p;
    p.offlineWindowS = 3.0;
    p.margForwardBackward = false;  // its lead is added below
    const double margin = offlineWindowMarginS(p);
    EXPECT_NEAR(margin, 2.0 * (0.20 + 0.25 + (0.06 + 0.25) + 0.25) + 0.5, 1e-12);
    const auto held = [&](const sim::SimulationOutput& sim) {
        Counted c;
        std::size_t out = 0;
        double worstLagS = 0.0;  // how far input was read ahead of a sample when it left
        const StreamedReconstruction st =
            reconstructStreamed(sim.session.meta, countedStreams(sim.session, c), [&](const ReconstructedSample& s) {
                ++out;
                worstLagS = std::max(worstLagS, c.lastRobotPulledS - s.tS);
            }, p);
        EXPECT_EQ(out, st.samples);
        EXPECT_EQ(c.robotPulled, sim.session.robot.size());
        return std::make_pair(st, worstLagS);
    };
    const auto [a, lagA] = held(shortSim);
    const auto [b, lagB] = held(longSim);
    // The exercise (after the reference pose) of the long session is ≥ 3× longer.
    const double longS = longSim.session.robot.back().t - longSim.session.meta.referencePose.tEndS;
    const double shortS = shortSim.session.robot.back().t - shortSim.session.meta.referencePose.tEndS;
    ASSERT_GT(longS, 3.0 * shortS) << "the long session must be much longer";
    ASSERT_GT(b.windows, a.windows + 8);

    // Bound from the contract: samples up to the reference pose's end plus one
    // window with its margins (a sample past each end) at the streams' rates.
    const SessionMeta& m = longSim.session.meta;
    const auto boundFor = [&](double rateHz) {
        const double prefixS = m.referencePose.tEndS - longSim.session.robot.front().t;
        return static_cast<std::size_t>(std::ceil((std::max(prefixS, p.offlineWindowS + 2.0 * margin + 1.0)) * rateHz)) +
               4;
    };
    EXPECT_LE(b.maxRobotHeld, boundFor(100.0)) << "robot samples held at once";
    EXPECT_LE(b.maxAccHeld, boundFor(51.2)) << "accelerometer samples held at once";
    EXPECT_LE(b.maxMargHeld, boundFor(51.2)) << "MARG samples held at once";
    // ... and the same as for the short session: the same time span, only the
    // random drops (probability 0.03 per sample) differ — 3σ of a binomial
    // count, and 3 samples of jitter.
    const auto same = [](std::size_t n) { return n + static_cast<std::size_t>(3.0 * std::sqrt(0.03 * n) + 3.0); };
    EXPECT_LE(b.maxRobotHeld, same(a.maxRobotHeld));
    EXPECT_LE(b.maxAccHeld, same(a.maxAccHeld));
    EXPECT_LE(b.maxMargHeld, same(a.maxMargHeld));
    EXPECT_LT(b.maxRobotHeld * 5, longSim.session.robot.size()) << "expected a small part of the session held";
    // Output leaves as it is produced: when a sample is given to the sink, the
    // input has been read at most a window and a margin beyond it.
    EXPECT_LE(lagB, p.offlineWindowS + margin + 0.05);
    EXPECT_LE(lagA, p.offlineWindowS + margin + 0.05);
}

// --- streaming readers -------------------------------------------------------

fs::path tempFile(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("armrehab_streaming_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir / name;
}

void writeText(const fs::path& file, const std::string& text) {
    std::ofstream f(file, std::ios::binary);
    f << text;
}

TEST(CsvRowReader, reads_what_parse_csv_reads_across_block_boundaries_bit_for_bit) {
    // Numbers in every form a session file may hold, enough rows that lines
    // straddle the reader's blocks; the fast decimal path must give the very
    // double std::from_chars gives.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> mag(-12.0, 12.0);
    std::string text = "t,a,b,c,d\r\n";
    double t = 0.0;
    char buf[64];
    const auto format = [&buf](int k, double v) {
        switch (k) {
            case 0: return std::snprintf(buf, sizeof buf, "%.17g", v);
            case 1: return std::snprintf(buf, sizeof buf, "%.10g", v);
            case 2: return std::snprintf(buf, sizeof buf, "%.6f", v);
            case 3: return std::snprintf(buf, sizeof buf, "%.3e", v);
            case 4: return std::snprintf(buf, sizeof buf, "%.9f", v);
            case 5: return std::snprintf(buf, sizeof buf, "%g", v);
            case 6: return std::snprintf(buf, sizeof buf, "%.15g", v);
            default: return std::snprintf(buf, sizeof buf, "%.16g", v);
        }
    };
    std::size_t rows = 0;
    while (text.size() < 3 * io::CsvRowReader::kBlockBytes + 1000) {
        t += 0.0097;
        std::snprintf(buf, sizeof buf, "%.10g", t);
        text += buf;
        for (int c = 0; c < 4; ++c) {
            const double v = std::pow(10.0, mag(rng)) * (rng() % 2 ? 1.0 : -1.0);
            format(static_cast<int>(rng() % 8), v);
            text += ',';
            if (rng() % 17 == 0) text += ' ';
            text += rng() % 29 == 0 ? "+0.5" : buf;
        }
        text += rows % 3 == 0 ? "\r\n" : "\n";
        ++rows;
    }
    text += "\n\n";  // trailing empty lines are fine
    const fs::path file = tempFile("numbers.csv");
    writeText(file, text);
    io::CsvReadOptions o;
    o.strictlyIncreasing = "t";
    const io::CsvTable whole = io::parseCsv(text, file.string(), o);
    ASSERT_EQ(whole.rows(), rows);
    io::CsvRowReader reader(file, o);
    EXPECT_EQ(reader.columns(), whole.columns);
    std::size_t r = 0;
    std::size_t differ = 0;
    while (reader.next()) {
        ASSERT_LT(r, whole.rows());
        EXPECT_EQ(reader.line(), whole.lineOfRow[r]);
        for (std::size_t c = 0; c < whole.cols(); ++c) {
            if (std::memcmp(&reader.row()[c], &whole.values[r * whole.cols() + c], sizeof(double)) != 0) ++differ;
        }
        ++r;
    }
    EXPECT_EQ(r, rows);
    EXPECT_EQ(differ, 0U);
    // Against std::from_chars directly, cell by cell.
    std::size_t checked = 0;
    std::istringstream lines(text);
    std::string line;
    std::getline(lines, line);
    for (std::size_t row = 0; row < 2000 && std::getline(lines, line); ++row) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::size_t start = 0;
        for (std::size_t c = 0; c < 5; ++c) {
            const std::size_t end = std::min(line.find(',', start), line.size());
            std::string cell = line.substr(start, end - start);
            while (!cell.empty() && cell.front() == ' ') cell.erase(0, 1);
            if (!cell.empty() && cell.front() == '+') cell.erase(0, 1);
            double expected = 0.0;
            std::from_chars(cell.data(), cell.data() + cell.size(), expected);
            EXPECT_EQ(std::memcmp(&expected, &whole.values[row * 5 + c], sizeof(double)), 0) << cell;
            ++checked;
            start = end + 1;
        }
    }
    EXPECT_EQ(checked, 10000U);
}

TEST(CsvWriterNumbers, fixed_notation_writes_the_bytes_of_std_to_chars) {
    // The writer's integer fast path against std::to_chars itself, on values
    // of every magnitude a session holds, exact decimals and ties included.
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> mag(-12.0, 7.0);
    std::size_t checked = 0;
    for (int i = 0; i < 200000; ++i) {
        double v = std::pow(10.0, mag(rng)) * (rng() % 2 ? 1.0 : -1.0);
        const int precision = static_cast<int>(rng() % 16);
        if (i % 5 == 0) v = std::round(v * std::pow(10.0, precision + 1)) / std::pow(10.0, precision + 1);  // ties
        if (i % 7 == 0) v = static_cast<double>(static_cast<long long>(rng() % 2000001) - 1000000) / 8.0;  // exact halves
        if (i == 0) v = -0.0;
        std::string got;
        io::appendNumber(got, v, {precision, true});
        char buf[400];
        const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, precision);
        std::string_view expected(buf, static_cast<std::size_t>(r.ptr - buf));
        if (expected.size() > 1 && expected.front() == '-' && expected.find_first_not_of("-0.") == std::string_view::npos) {
            expected.remove_prefix(1);
        }
        ASSERT_EQ(got, expected) << "value " << v << ", " << precision << " decimals";
        ++checked;
    }
    EXPECT_EQ(checked, 200000U);
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const io::FileFormatError& e) {
        return e.what();
    }
    return "no error";
}

TEST(CsvRowReader, reports_the_same_errors_as_parse_csv) {
    io::CsvReadOptions o;
    o.columns = {{"t", false}, {"x", false}};
    o.strictlyIncreasing = "t";
    o.minRows = 1;
    const std::vector<std::string> bad = {
        "",                               // empty file
        "\n\n",                           // blank only
        "\nt,x\n0,1\n",                   // empty first line
        "t,y\n0,1\n",                     // missing column
        "t,x\n0,1\n\n1,2\n",              // empty line inside
        "t,x\n0,1\n1,2,3\n",              // too many fields
        "t,x\n0,1\n1",                    // truncated last line
        "t,x\n0,1\n1,abc\n",              // not a number
        "t,x\n0,1\n0,2\n",                // not increasing
        "t,x\n0,inf\n",                   // infinity
        "t,x\n0,1e\n",                    // malformed exponent
        "t,x\n0,--1\n",
        "t,x\n0,+-1\n",
        "t,x\n",                          // no rows
        "t,x\nnan,1\n",
    };
    for (std::size_t i = 0; i < bad.size(); ++i) {
        const fs::path file = tempFile("bad" + std::to_string(i) + ".csv");
        writeText(file, bad[i]);
        const std::string expected = errorOf([&] { io::parseCsv(bad[i], file.string(), o); });
        const std::string got = errorOf([&] {
            io::CsvRowReader reader(file, o);
            while (reader.next()) {
            }
        });
        EXPECT_NE(expected, "no error") << "case " << i;
        EXPECT_EQ(got, expected) << "case " << i << ": " << bad[i];
    }
}

TEST(SessionStreams, read_the_same_samples_as_the_whole_file_readers) {
    const sim::SimulationOutput sim = shortPatient(2);
    const fs::path dir = tempFile("session");
    writeSession(dir, sim.session);
    const SessionData whole = readSession(dir);
    RobotCsvStream robot(dir / "robot.csv");
    ArmAccCsvStream acc(dir / "arm_acc.csv");
    ShoulderMargCsvStream marg(dir / "shoulder_marg.csv");
    std::size_t i = 0;
    for (RobotSample r; robot.next(r); ++i) {
        ASSERT_LT(i, whole.robot.size());
        EXPECT_EQ(r.t, whole.robot[i].t);
        EXPECT_EQ(r.p_r_ee, whole.robot[i].p_r_ee);
        EXPECT_EQ(r.q_r_ee.coeffs(), whole.robot[i].q_r_ee.coeffs());
    }
    EXPECT_EQ(i, whole.robot.size());
    i = 0;
    for (AccSample a; acc.next(a); ++i) EXPECT_EQ(a.accMPerS2, whole.armAcc.at(i).accMPerS2);
    EXPECT_EQ(i, whole.armAcc.size());
    i = 0;
    for (MargSample m; marg.next(m); ++i) {
        EXPECT_EQ(m.t, whole.shoulderMarg.at(i).t);
        EXPECT_EQ(m.gyrRadPerS, whole.shoulderMarg.at(i).gyrRadPerS);
        EXPECT_EQ(m.magUT, whole.shoulderMarg.at(i).magUT);
    }
    EXPECT_EQ(i, whole.shoulderMarg.size());
    // A robot quaternion off unit norm: the same message as readRobotCsv.
    writeText(dir / "bad_robot.csv", "t,px,py,pz,qw,qx,qy,qz\n0,0,0,0,1,0,0,0\n0.01,0,0,0,1.5,0,0,0\n");
    const std::string expected = errorOf([&] { readRobotCsv(dir / "bad_robot.csv"); });
    const std::string got = errorOf([&] {
        RobotCsvStream s(dir / "bad_robot.csv");
        for (RobotSample r; s.next(r);) {
        }
    });
    EXPECT_NE(expected, "no error");
    EXPECT_EQ(got, expected);
    fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace armrehab::core
