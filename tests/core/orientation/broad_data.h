// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// BROAD trials (../shared/data/broad, CC BY 4.0, Laidig et al. 2021) for the
// orientation tests, parsed once per test process and file.

#include "core/orientation/orientation_error.h"

#include <Eigen/Geometry>

#include <functional>
#include <string>
#include <vector>

namespace armrehab::test {

struct BroadTrial {
    std::string name;  ///< file stem, e.g. "02_undisturbed_slow_rotation_B"
    std::vector<double> tS;
    std::vector<Eigen::Vector3d> gyrRadPerS, accMPerS2, magUT;
    std::vector<Eigen::Quaterniond> q_ENU_s_ref;  ///< NaN where markers were lost
    std::vector<bool> movement;
};

/// The eight trials' file stems, in the README's order.
const std::vector<std::string>& broadTrialNames();
/// Stem of the trial whose name starts with `prefix` (e.g. "02").
std::string broadTrialName(const std::string& prefix);
/// Loads (once) and returns a trial. Throws if the file is missing or malformed.
const BroadTrial& broadTrial(const std::string& name);

/// Runs `estimate(k)` for every sample k in order (it must feed sample k to a filter
/// and return q_ENU_s) and scores it with the BROAD metric (movement == 1, valid reference).
core::OrientationRmse scoreBroad(const BroadTrial& trial, const std::function<Eigen::Quaterniond(std::size_t)>& estimate);

}  // namespace armrehab::test
