// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Internal to core/analysis: the arithmetic that the whole-track analysis
// (movement_analysis.cpp) and the streaming one (streaming_analysis.cpp) must
// share so that their results agree to the bit (tests/core/analysis). Not a
// public API.

#include "core/analysis/movement_analysis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace armrehab::core::analysis_detail {

/// The upper median (element size/2 after a partial sort); 0 for none.
inline double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

/// The element at rank floor(p·(n−1)), p clamped to [0, 1]; 0 for none.
inline double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    const auto k = static_cast<std::size_t>(std::clamp(p, 0.0, 1.0) * static_cast<double>(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
    return v[k];
}

/// Ranges that any sample widens (min +∞, max −∞).
inline std::array<JointRange, kArmDof> emptyRanges() {
    std::array<JointRange, kArmDof> r{};
    for (auto& j : r) {
        j.minRad = std::numeric_limits<double>::infinity();
        j.maxRad = -std::numeric_limits<double>::infinity();
    }
    return r;
}

inline void include(std::array<JointRange, kArmDof>& ranges, const JointVector& q) {
    for (int i = 0; i < kArmDof; ++i) {
        auto& r = ranges[static_cast<std::size_t>(i)];
        r.minRad = std::min(r.minRad, q[i]);
        r.maxRad = std::max(r.maxRad, q[i]);
    }
}

/// A joint no sample reached is NaN (not observed), not ±∞.
inline void finalize(std::array<JointRange, kArmDof>& ranges) {
    for (auto& r : ranges) {
        if (!std::isfinite(r.minRad)) r.minRad = r.maxRad = std::numeric_limits<double>::quiet_NaN();
    }
}

}  // namespace armrehab::core::analysis_detail
