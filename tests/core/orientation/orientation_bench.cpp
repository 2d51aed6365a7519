// SPDX-License-Identifier: GPL-3.0-or-later
// ns per update of the MARG filters, fed BROAD trial 31 (rotation, rest and a
// magnetic disturbance, so every branch of the default filter runs) in a loop.

#include "core/orientation/madgwick_filter.h"
#include "core/orientation/shoulder_marg_filter.h"
#include "tests/core/orientation/broad_data.h"

#include <benchmark/benchmark.h>

namespace {

using armrehab::core::MadgwickFilter;
using armrehab::core::ShoulderMargFilter;

const armrehab::test::BroadTrial& data() {
    return armrehab::test::broadTrial(armrehab::test::broadTrialName("31"));
}

template <typename Filter>
void runUpdates(benchmark::State& state, Filter& filter) {
    const auto& d = data();
    const std::size_t n = d.tS.size();
    const double dtS = d.tS[1] - d.tS[0];
    std::size_t k = 0;
    for (auto _ : state) {
        filter.update(d.gyrRadPerS[k], d.accMPerS2[k], d.magUT[k], dtS);
        benchmark::DoNotOptimize(filter.state());
        if (++k == n) k = 0;
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_MadgwickUpdate(benchmark::State& state) {
    MadgwickFilter f(MadgwickFilter::Params{0.12});
    f.initFromSample(data().accMPerS2[0], data().magUT[0]);
    runUpdates(state, f);
}
BENCHMARK(BM_MadgwickUpdate);

void BM_DefaultFilterUpdate(benchmark::State& state) {
    ShoulderMargFilter f;
    runUpdates(state, f);
}
BENCHMARK(BM_DefaultFilterUpdate);

}  // namespace

BENCHMARK_MAIN();
