// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Smoothing and differentiation of irregularly sampled 3-D signals by local
// quadratic least squares (a Savitzky–Golay filter that accepts jitter and
// gaps): at each sample, fit p(τ) = c0 + c1 τ + c2 τ² to the neighbours within
// ±halfWindowS (tricube-weighted) and report p(0), p'(0), p''(0). At the ends
// of a stretch of data the fit falls back to a straight line.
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
    /// How far the samples used reach before and after the evaluated time, s.
    /// A one-sided fit (at the ends of a stretch of data) extrapolates: its
    /// derivatives, above all the second, are then unreliable.
    double reachBeforeS = 0.0;
    double reachAfterS = 0.0;
    /// The fit fell back to a straight line (reach below a quarter of the half
    /// window on one side, or only two samples): secondDerivative is zero.
    bool linear = false;
    /// True when the fit reaches at least `fraction` of `halfWindowS` on both sides.
    bool balanced(double halfWindowS, double fraction = 0.5) const {
        return valid && reachBeforeS >= fraction * halfWindowS && reachAfterS >= fraction * halfWindowS;
    }
};

/// Fits every sample. `timesS` strictly increasing, same length as `values`;
/// samples flagged false in `usable` (if non-empty) are ignored as neighbours.
/// The window never crosses a gap longer than `maxGapS` (data on the far side
/// of a gap belong to another stretch of motion).
std::vector<LocalFit> localQuadraticFit(std::span<const double> timesS, std::span<const Eigen::Vector3d> values,
                                        double halfWindowS, double maxGapS,
                                        std::span<const bool> usable = {});
/// The same into `out` (resized; its capacity is reused: the offline windows
/// fit the same lengths again and again).
void localQuadraticFit(std::span<const double> timesS, std::span<const Eigen::Vector3d> values, double halfWindowS,
                       double maxGapS, std::span<const bool> usable, std::vector<LocalFit>& out);
/// The fits of samples [from, to) only, into out[from, to) (out.size() ≥ to;
/// the rest of `out` is left alone): each equals, bit for bit, the fit of the
/// same sample by localQuadraticFit over the same arrays. The live path
/// (issue 9) refits only the samples whose window is still open.
void localQuadraticFitRange(std::span<const double> timesS, std::span<const Eigen::Vector3d> values,
                            double halfWindowS, double maxGapS, std::span<const bool> usable, std::size_t from,
                            std::size_t to, std::span<LocalFit> out);

}  // namespace armrehab::core
