// SPDX-License-Identifier: GPL-3.0-or-later
#include "tests/core/orientation/broad_data.h"

#include "core/io/csv_reader.h"

#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace armrehab::test {

const std::vector<std::string>& broadTrialNames() {
    static const std::vector<std::string> names{
        "02_undisturbed_slow_rotation_B",   "05_undisturbed_slow_rotation_with_breaks_B",
        "07_undisturbed_fast_rotation_B",   "11_undisturbed_slow_translation_B",
        "15_undisturbed_fast_translation_A", "24_disturbed_tapping_A",
        "31_disturbed_stationary_magnet_D", "33_disturbed_attached_magnet_2cm"};
    return names;
}

std::string broadTrialName(const std::string& prefix) {
    for (const auto& n : broadTrialNames()) {
        if (n.starts_with(prefix)) return n;
    }
    throw std::invalid_argument("no BROAD trial starts with " + prefix);
}

const BroadTrial& broadTrial(const std::string& name) {
    static std::mutex mutex;
    static std::map<std::string, std::unique_ptr<BroadTrial>> cache;
    const std::lock_guard lock(mutex);
    auto& slot = cache[name];
    if (slot) return *slot;

    core::io::CsvReadOptions options;
    for (const char* c : {"t", "gx", "gy", "gz", "ax", "ay", "az", "mx", "my", "mz"}) options.columns.push_back({c});
    for (const char* c : {"qw", "qx", "qy", "qz"}) options.columns.push_back({c, true});
    options.columns.push_back({"movement"});
    options.strictlyIncreasing = std::string("t");  // move-assign: GCC 12 -O3 false -Wrestrict on assign(const char*)
    options.minRows = 1;
    // path composition rather than a chain of string operator+ (GCC 12 -O2 reports a
    // false -Wrestrict on the latter).
    const std::filesystem::path file = std::filesystem::path(ARMREHAB_SHARED_DIR) / "data" / "broad" / (name + ".csv");
    const auto table = core::io::readCsv(file, options);

    auto trial = std::make_unique<BroadTrial>();
    trial->name = name;
    const std::size_t n = table.rows();
    trial->tS.reserve(n);
    trial->gyrRadPerS.reserve(n);
    trial->accMPerS2.reserve(n);
    trial->magUT.reserve(n);
    trial->q_ENU_s_ref.reserve(n);
    trial->movement.reserve(n);
    for (std::size_t r = 0; r < n; ++r) {
        const auto v = table.row(r);
        trial->tS.push_back(v[0]);
        trial->gyrRadPerS.emplace_back(v[1], v[2], v[3]);
        trial->accMPerS2.emplace_back(v[4], v[5], v[6]);
        trial->magUT.emplace_back(v[7], v[8], v[9]);
        trial->q_ENU_s_ref.emplace_back(v[10], v[11], v[12], v[13]);
        trial->movement.push_back(v[14] == 1.0);
    }
    slot = std::move(trial);
    return *slot;
}

core::OrientationRmse scoreBroad(const BroadTrial& trial,
                                 const std::function<Eigen::Quaterniond(std::size_t)>& estimate) {
    core::OrientationRmse rmse;
    for (std::size_t k = 0; k < trial.tS.size(); ++k) {
        const Eigen::Quaterniond q = estimate(k);
        if (trial.movement[k]) rmse.add(q, trial.q_ENU_s_ref[k]);
    }
    return rmse;
}

}  // namespace armrehab::test
