// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/reconstruction/local_fit.h"

#include <Eigen/Dense>  // inverse() of the 2×2 fallback

#include <algorithm>
#include <cmath>

namespace armrehab::core {
namespace {

/// Weighted moments of one window: Σwτ^0..4 and Σwτ^0..2 x (tricube weights).
struct Moments {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0, s4 = 0.0;
    double y0x = 0.0, y0y = 0.0, y0z = 0.0, y1x = 0.0, y1y = 0.0, y1z = 0.0, y2x = 0.0, y2y = 0.0, y2z = 0.0;
    int count = 0;
    std::size_t first = 0, last = 0;  ///< first and last sample used
};

/// The fits' whole cost is this loop (issue 9): written out in scalars, with
/// the usable test compiled only where there are flags.
template <bool kFlags>
Moments accumulate(const double* t, const Eigen::Vector3d* x, const bool* usable, std::size_t a, std::size_t b,
                   double t0, double invHalf) {
    Moments m;
    m.first = b;
    m.last = b;
    for (std::size_t j = a; j < b; ++j) {
        if constexpr (kFlags) {
            if (!usable[j]) continue;
        }
        if (m.first == b) m.first = j;
        m.last = j;
        const double tau = t[j] - t0;
        const double u = std::abs(tau) * invHalf;
        const double w0 = 1.0 - u * u * u;
        const double weight = w0 * w0 * w0;  // tricube
        const double wt = weight * tau;
        const double wt2 = wt * tau;
        m.s0 += weight;
        m.s1 += wt;
        m.s2 += wt2;
        m.s3 += wt2 * tau;
        m.s4 += wt2 * tau * tau;
        const double* xj = x[j].data();
        m.y0x += weight * xj[0];
        m.y0y += weight * xj[1];
        m.y0z += weight * xj[2];
        m.y1x += wt * xj[0];
        m.y1y += wt * xj[1];
        m.y1z += wt * xj[2];
        m.y2x += wt2 * xj[0];
        m.y2y += wt2 * xj[1];
        m.y2z += wt2 * xj[2];
        ++m.count;
    }
    return m;
}

}  // namespace

std::vector<LocalFit> localQuadraticFit(std::span<const double> t, std::span<const Eigen::Vector3d> x,
                                        double halfWindowS, double maxGapS, std::span<const bool> usable) {
    std::vector<LocalFit> out;
    localQuadraticFit(t, x, halfWindowS, maxGapS, usable, out);
    return out;
}

void localQuadraticFit(std::span<const double> t, std::span<const Eigen::Vector3d> x, double halfWindowS,
                       double maxGapS, std::span<const bool> usable, std::vector<LocalFit>& out) {
    out.assign(t.size(), LocalFit());
    localQuadraticFitRange(t, x, halfWindowS, maxGapS, usable, 0, t.size(), out);
}

void localQuadraticFitRange(std::span<const double> t, std::span<const Eigen::Vector3d> x, double halfWindowS,
                            double maxGapS, std::span<const bool> usable, std::size_t from, std::size_t to,
                            std::span<LocalFit> out) {
    const std::size_t n = t.size();
    to = std::min(to, n);
    if (from >= to) return;
    // The window's first index as the loop from 0 would have left it: the
    // first sample at or after t[from] − halfWindowS (never past `from`).
    std::size_t lo = static_cast<std::size_t>(
        std::lower_bound(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(from), t[from] - halfWindowS) -
        t.begin());
    std::size_t hi = from;  // one past the last index
    for (std::size_t i = from; i < to; ++i) {
        out[i] = LocalFit();
        const double t0 = t[i];
        while (lo < i && t[lo] < t0 - halfWindowS) ++lo;
        if (hi < i + 1) hi = i + 1;
        while (hi < n && t[hi] <= t0 + halfWindowS) ++hi;
        // Shrink the window to the stretch around i that has no long gap.
        std::size_t a = i, b = i + 1;
        while (a > lo && t[a] - t[a - 1] <= maxGapS) --a;
        while (b < hi && t[b] - t[b - 1] <= maxGapS) ++b;

        // Weighted moments of τ (Σwτ^0..4) and of the values (Σwτ^0..2 x):
        // the normal equations of the quadratic, built from scalars. The
        // samples are sorted, so the reach is that of the first and the last
        // usable one (issue 9: this loop is the fits' whole cost).
        const double invHalf = 1.0 / (halfWindowS * 1.0001);
        const Moments m = usable.empty() ? accumulate<false>(t.data(), x.data(), nullptr, a, b, t0, invHalf)
                                         : accumulate<true>(t.data(), x.data(), usable.data(), a, b, t0, invHalf);
        const double s0 = m.s0, s1 = m.s1, s2 = m.s2, s3 = m.s3, s4 = m.s4;
        const int count = m.count;
        const std::size_t first = m.first, last = m.last;
        const double y0x = m.y0x, y0y = m.y0y, y0z = m.y0z, y1x = m.y1x, y1y = m.y1y, y1z = m.y1z, y2x = m.y2x,
                     y2y = m.y2y, y2z = m.y2z;
        const double reachBefore = count > 0 ? std::max(0.0, t0 - t[first]) : 0.0;
        const double reachAfter = count > 0 ? std::max(0.0, t[last] - t0) : 0.0;
        const Eigen::Vector3d y0(y0x, y0y, y0z), y1(y1x, y1y, y1z), y2(y2x, y2y, y2z);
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
}

}  // namespace armrehab::core
