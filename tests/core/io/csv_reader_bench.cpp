// SPDX-License-Identifier: GPL-3.0-or-later
// Parsing speed of a 2-minute session (robot 100 Hz, arm accelerometer and
// shoulder MARG 102.4 Hz: ~12k rows each), from memory and from files.
#include "core/io/csv_reader.h"
#include "core/io/csv_writer.h"
#include "core/session/session_io.h"
#include "core/simulation/virtual_patient.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include <unistd.h>

namespace {

using armrehab::core::io::appendNumber;
using armrehab::core::io::CsvReadOptions;
using armrehab::core::io::parseCsv;

std::string makeText(const std::vector<std::string>& header, double rateHz, double durationS) {
    std::mt19937_64 rng(1);
    std::normal_distribution<double> n(0.0, 1.0);
    std::string text;
    for (std::size_t i = 0; i < header.size(); ++i) text += (i ? "," : "") + header[i];
    text += '\n';
    const auto rows = static_cast<std::size_t>(durationS * rateHz);
    for (std::size_t r = 0; r < rows; ++r) {
        appendNumber(text, static_cast<double>(r) / rateHz, {6, true});
        for (std::size_t c = 1; c < header.size(); ++c) {
            text += ',';
            appendNumber(text, n(rng), {9, false});
        }
        text += '\n';
    }
    return text;
}

CsvReadOptions optionsFor(const std::vector<std::string>& header) {
    CsvReadOptions o;
    for (const auto& h : header) o.columns.push_back({h, false});
    o.strictlyIncreasing = "t";
    return o;
}

const std::vector<std::string> kRobot{"t", "px", "py", "pz", "qw", "qx", "qy", "qz"};
const std::vector<std::string> kAcc{"t", "ax", "ay", "az"};
const std::vector<std::string> kMarg{"t", "ax", "ay", "az", "gx", "gy", "gz", "mx", "my", "mz"};

void BM_ParseSessionStreamsFromMemory(benchmark::State& state) {
    const std::string robot = makeText(kRobot, 100.0, 120.0);
    const std::string acc = makeText(kAcc, 102.4, 120.0);
    const std::string marg = makeText(kMarg, 102.4, 120.0);
    const auto oRobot = optionsFor(kRobot);
    const auto oAcc = optionsFor(kAcc);
    const auto oMarg = optionsFor(kMarg);
    std::size_t rows = 0;
    for (auto _ : state) {
        rows = 0;
        for (const auto* job : {&robot, &acc, &marg}) {
            const auto& options = job == &robot ? oRobot : job == &acc ? oAcc : oMarg;
            const auto t = parseCsv(*job, "stream.csv", options);
            rows += t.rows();
            benchmark::DoNotOptimize(t.values.data());
        }
    }
    state.counters["rows"] = static_cast<double>(rows);
    state.counters["rows/s"] = benchmark::Counter(static_cast<double>(rows) * static_cast<double>(state.iterations()),
                                                  benchmark::Counter::kIsRate);
    state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) *
                            static_cast<int64_t>(robot.size() + acc.size() + marg.size()));
}
BENCHMARK(BM_ParseSessionStreamsFromMemory)->Unit(benchmark::kMillisecond);

void BM_ReadSessionStreamsFromFiles(benchmark::State& state) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("armrehab_csv_bench_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::vector<std::pair<std::string, const std::vector<std::string>*>> files{
        {"robot.csv", &kRobot}, {"arm_acc.csv", &kAcc}, {"shoulder_marg.csv", &kMarg}};
    for (const auto& [name, header] : files) {
        const std::string text = makeText(*header, name == "robot.csv" ? 100.0 : 102.4, 120.0);
        FILE* f = std::fopen((dir / name).c_str(), "wb");
        std::fwrite(text.data(), 1, text.size(), f);
        std::fclose(f);
    }
    for (auto _ : state) {
        for (const auto& [name, header] : files) {
            const auto t = armrehab::core::io::readCsv(dir / name, optionsFor(*header));
            benchmark::DoNotOptimize(t.values.data());
        }
    }
    fs::remove_all(dir);
}
BENCHMARK(BM_ReadSessionStreamsFromFiles)->Unit(benchmark::kMillisecond);

/// readSession() of the simulated still-trunk scenario (2 minutes, contract
/// format, 10 significant digits): meta.json + the three streams into samples.
void BM_ReadSimulatedSession(benchmark::State& state) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("armrehab_session_bench_" + std::to_string(::getpid()));
    const auto scenario = armrehab::core::sim::readScenarioFile(fs::path(ARMREHAB_TEST_DATA_DIR) / "scenarios" /
                                                                "still_trunk.json");
    const auto out = armrehab::core::sim::simulate(scenario);
    armrehab::core::writeSession(dir, out.session);
    std::size_t samples = 0;
    for (auto _ : state) {
        const auto s = armrehab::core::readSession(dir);
        samples = s.robot.size() + s.armAcc.size() + s.shoulderMarg.size();
        benchmark::DoNotOptimize(s.robot.data());
    }
    state.counters["samples"] = static_cast<double>(samples);
    state.counters["session_s"] = out.facts.sessionEndS;
    fs::remove_all(dir);
}
BENCHMARK(BM_ReadSimulatedSession)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
