// SPDX-License-Identifier: GPL-3.0-or-later
// Measurement, not a check (DISABLED_: run by hand): time and peak memory to
// export a patient with 100 sessions in each format. One simulated session of
// 24 movements is reconstructed once (its time is reported: a stored export
// of .mot/.sto/.trc reconstructs every recording) and copied 100 times.
//   build/<dir>/bin/core_tests --gtest_also_run_disabled_tests --gtest_filter='*ExportBench*'
#include "core/export/csv_export.h"
#include "core/export/fhir_export.h"
#include "core/export/opensim_export.h"
#include "core/export/session_export.h"
#include "core/io/json.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>

namespace armrehab::core {
namespace {

long maxRssKiB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

double seconds(const std::function<void()>& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(ExportBench, DISABLED_patient_with_100_sessions_in_each_format) {
    sim::Scenario sc = sim::parseScenario(io::parseJson(R"({ "seed": 3, "exercise": { "movements": 24 } })", "b.json"));
    const sim::SimulationOutput out = sim::simulate(sc);
    ReconstructionResult result;
    const double reconS = seconds([&] { result = reconstructSession(out.session); });
    ExportSession one;
    one.startedAtUtc = "2026-01-01T10:00:00Z";
    one.trials = trialsFromReconstruction(out.session.meta, result, std::nullopt);
    one.series = seriesFromReconstruction(out.session.meta, result);
    const long rssBefore = maxRssKiB();
    ExportDataset data;
    data.patient.id = "p1";
    data.patient.familyName = "Núñez";
    for (int i = 0; i < 100; ++i) {
        ExportSession s = one;
        s.id = std::to_string(i + 1);
        data.sessions.push_back(std::move(s));
    }
    const long rssData = maxRssKiB();
    const auto dir = std::filesystem::temp_directory_path() / "armrehab-export-bench";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    std::printf("one session: %zu rows (%.0f s), %d movements; reconstruction %.2f s\n", one.series->rows.size(),
                one.series->rows.back().tS - one.series->rows.front().tS, one.trials[0].movementsDetected, reconS);
    std::printf("dataset of 100 sessions in memory: +%ld MiB peak RSS\n", (rssData - rssBefore) / 1024);
    auto report = [&](const char* name, double s, const std::filesystem::path& p) {
        std::uintmax_t bytes = 0;
        if (std::filesystem::is_directory(p)) {
            for (const auto& e : std::filesystem::recursive_directory_iterator(p)) {
                if (e.is_regular_file()) bytes += e.file_size();
            }
        } else {
            bytes = std::filesystem::file_size(p);
        }
        std::printf("%-5s %7.2f s  %8.1f MB written  peak RSS %ld MiB\n", name, s, bytes / 1e6, maxRssKiB() / 1024);
    };
    report("csv", seconds([&] { writeSummaryCsv(dir / "csv", data); }), dir / "csv");
    report("fhir", seconds([&] { writeFhirBundle(dir / "b.json", data); }), dir / "b.json");
    for (const char* ext : {"mot", "sto", "trc"}) {
        const auto sub = dir / ext;
        std::filesystem::create_directories(sub);
        const double s = seconds([&] {
            for (const auto& session : data.sessions) {
                const auto file = sub / ("session-" + session.id + "." + ext);
                if (std::string(ext) == "mot") writeOpenSimMot(file, session);
                if (std::string(ext) == "sto") writeOpenSimSto(file, session, sub / ("session-" + session.id + "_calibration.sto"));
                if (std::string(ext) == "trc") writeOpenSimTrc(file, session);
            }
        });
        report(ext, s, sub);
    }
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace armrehab::core
