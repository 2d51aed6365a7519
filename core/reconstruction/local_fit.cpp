// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/reconstruction/local_fit.h"

#include <Eigen/Dense>  // inverse() of the 2×2 fallback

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

        // Weighted moments of τ (Σwτ^0..4) and of the values (Σwτ^0..2 x):
        // the normal equations of the quadratic, built from scalars.
        double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0, s4 = 0.0;
        Eigen::Vector3d y0 = Eigen::Vector3d::Zero(), y1 = Eigen::Vector3d::Zero(), y2 = Eigen::Vector3d::Zero();
        int count = 0;
        double reachBefore = 0.0, reachAfter = 0.0;
        const double invHalf = 1.0 / (halfWindowS * 1.0001);
        for (std::size_t j = a; j < b; ++j) {
            if (!ok(j)) continue;
            const double tau = t[j] - t0;
            reachBefore = std::max(reachBefore, -tau);
            reachAfter = std::max(reachAfter, tau);
            const double u = std::abs(tau) * invHalf;
            const double w0 = 1.0 - u * u * u;
            const double weight = w0 * w0 * w0;  // tricube
            const double wt = weight * tau;
            const double wt2 = wt * tau;
            s0 += weight;
            s1 += wt;
            s2 += wt2;
            s3 += wt2 * tau;
            s4 += wt2 * tau * tau;
            y0 += weight * x[j];
            y1 += wt * x[j];
            y2 += wt2 * x[j];
            ++count;
        }
        Eigen::Matrix3d AtA;
        AtA << s0, s1, s2, s1, s2, s3, s2, s3, s4;
        Eigen::Matrix3d AtY;  // rows: c0,c1,c2; cols: xyz
        AtY.row(0) = y0.transpose();
        AtY.row(1) = y1.transpose();
        AtY.row(2) = y2.transpose();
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
        // The symmetric 3×3 normal equations by their adjugate (a fraction of
        // a factorisation's cost); refused when the reciprocal condition
        // number (1-norm) is below 1e-14, as a factorisation's estimate would.
        const double c00 = s2 * s4 - s3 * s3, c01 = s2 * s3 - s1 * s4, c02 = s1 * s3 - s2 * s2;
        const double c11 = s0 * s4 - s2 * s2, c12 = s1 * s2 - s0 * s3, c22 = s0 * s2 - s1 * s1;
        const double det = s0 * c00 + s1 * c01 + s2 * c02;
        if (!(det > 0.0)) continue;
        Eigen::Matrix3d inv;
        inv << c00, c01, c02, c01, c11, c12, c02, c12, c22;
        inv /= det;
        const double normA = AtA.cwiseAbs().colwise().sum().maxCoeff();
        const double normInv = inv.cwiseAbs().colwise().sum().maxCoeff();
        if (!(1.0 / (normA * normInv) > 1e-14)) continue;
        const Eigen::Matrix3d c = inv * AtY;
        out[i].value = c.row(0).transpose();
        out[i].firstDerivative = c.row(1).transpose();
        out[i].secondDerivative = 2.0 * c.row(2).transpose();
        out[i].valid = true;
    }
    return out;
}

}  // namespace armrehab::core
