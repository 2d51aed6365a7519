// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/reconstruction/local_fit.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace armrehab::core {

std::vector<LocalFit> localQuadraticFit(std::span<const double> t, std::span<const Eigen::Vector3d> x,
                                        double halfWindowS, double maxGapS, std::span<const bool> usable) {
    const std::size_t n = t.size();
    std::vector<LocalFit> out(n);
    const auto ok = [&](std::size_t i) { return usable.empty() || usable[i]; };
    std::size_t lo = 0;  // first index of the current window
    std::size_t hi = 0;  // one past the last index
    for (std::size_t i = 0; i < n; ++i) {
        const double t0 = t[i];
        while (lo < i && t[lo] < t0 - halfWindowS) ++lo;
        if (hi < i + 1) hi = i + 1;
        while (hi < n && t[hi] <= t0 + halfWindowS) ++hi;
        // Shrink the window to the stretch around i that has no long gap.
        std::size_t a = i, b = i + 1;
        while (a > lo && t[a] - t[a - 1] <= maxGapS) --a;
        while (b < hi && t[b] - t[b - 1] <= maxGapS) ++b;

        Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
        Eigen::Matrix<double, 3, 3> AtY = Eigen::Matrix<double, 3, 3>::Zero();  // rows: c0,c1,c2; cols: xyz
        int count = 0;
        double reachBefore = 0.0, reachAfter = 0.0;
        for (std::size_t j = a; j < b; ++j) {
            if (!ok(j)) continue;
            const double tau = t[j] - t0;
            reachBefore = std::max(reachBefore, -tau);
            reachAfter = std::max(reachAfter, tau);
            const double u = std::abs(tau) / (halfWindowS * 1.0001);
            const double w0 = 1.0 - u * u * u;
            const double weight = w0 * w0 * w0;  // tricube
            const Eigen::Vector3d phi(1.0, tau, tau * tau);
            AtA += weight * phi * phi.transpose();
            AtY += weight * phi * x[j].transpose();
            ++count;
        }
        if (count < 2) continue;
        out[i].reachBeforeS = reachBefore;
        out[i].reachAfterS = reachAfter;
        if (count < 3 || std::min(reachBefore, reachAfter) < 0.25 * halfWindowS) {
            // One-sided (end of a stretch): a quadratic would extrapolate its
            // curvature and amplify noise; a straight line is the safer fit.
            const Eigen::Matrix2d A2 = AtA.topLeftCorner<2, 2>();
            if (!(std::abs(A2.determinant()) > 1e-18 * (1.0 + A2.squaredNorm()))) continue;
            const Eigen::Matrix<double, 2, 3> c2 = A2.inverse() * AtY.topRows<2>();
            out[i].value = c2.row(0).transpose();
            out[i].firstDerivative = c2.row(1).transpose();
            out[i].secondDerivative.setZero();
            out[i].valid = true;
            out[i].linear = true;
            continue;
        }
        const Eigen::LDLT<Eigen::Matrix3d> ldlt(AtA);
        if (ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-14)) continue;
        const Eigen::Matrix3d c = ldlt.solve(AtY);
        out[i].value = c.row(0).transpose();
        out[i].firstDerivative = c.row(1).transpose();
        out[i].secondDerivative = 2.0 * c.row(2).transpose();
        out[i].valid = true;
    }
    return out;
}

}  // namespace armrehab::core
