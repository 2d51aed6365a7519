// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Smoothing and differentiation of irregularly sampled 3-D signals by local
// quadratic least squares (a Savitzky–Golay filter that accepts jitter and
// gaps): at each sample, fit p(τ) = c0 + c1 τ + c2 τ² to the neighbours within
// ±halfWindowS (tricube-weighted) and report p(0), p'(0), p''(0).
//
// Used for the elbow's acceleration from the robot path (to remove the
// upper-arm sensor's own acceleration from its gravity reading) and for the
// shoulder path. Offline: symmetric windows (zero phase).

#include <Eigen/Core>

#include <span>
#include <vector>

namespace armrehab::core {

struct LocalFit {
    Eigen::Vector3d value = Eigen::Vector3d::Zero();
    Eigen::Vector3d firstDerivative = Eigen::Vector3d::Zero();   ///< per second
    Eigen::Vector3d secondDerivative = Eigen::Vector3d::Zero();  ///< per second²
    bool valid = false;  ///< false when fewer than 3 distinct samples lay in the window
};

/// Fits every sample. `timesS` strictly increasing, same length as `values`;
/// samples flagged false in `usable` (if non-empty) are ignored as neighbours.
/// The window never crosses a gap longer than `maxGapS` (data on the far side
/// of a gap belong to another stretch of motion).
std::vector<LocalFit> localQuadraticFit(std::span<const double> timesS, std::span<const Eigen::Vector3d> values,
                                        double halfWindowS, double maxGapS,
                                        std::span<const bool> usable = {});

}  // namespace armrehab::core
