// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/orientation/marg_calibration.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <charconv>
#include <cmath>

namespace armrehab::core {
namespace {

std::string fmt(double v) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 4);
    return std::string(buf, r.ptr);
}

Eigen::Matrix<double, 9, 1> row(const Eigen::Vector3d& p) {
    Eigen::Matrix<double, 9, 1> d;
    d << p.x() * p.x(), p.y() * p.y(), p.z() * p.z(), 2.0 * p.x() * p.y(), 2.0 * p.x() * p.z(), 2.0 * p.y() * p.z(),
        2.0 * p.x(), 2.0 * p.y(), 2.0 * p.z();
    return d;
}

struct Quadric {
    bool ellipsoid = false;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    Eigen::Matrix3d M = Eigen::Matrix3d::Identity();  ///< (x − c)ᵀ M (x − c) = 1
    double k = 1.0;
    Eigen::Matrix<double, 9, 1> v = Eigen::Matrix<double, 9, 1>::Zero();
};

Quadric solveQuadric(const Eigen::Matrix<double, 9, 9>& DtD, const Eigen::Matrix<double, 9, 1>& Dt1) {
    Quadric q;
    // Scale the unknowns so the normal matrix is well conditioned whatever the
    // unit (quadratic terms ~ B², linear ~ B).
    const Eigen::Matrix<double, 9, 1> diag = DtD.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
    const Eigen::Matrix<double, 9, 9> N = diag.asDiagonal() * DtD * diag.asDiagonal();
    const Eigen::LDLT<Eigen::Matrix<double, 9, 9>> ldlt(N);
    if (ldlt.info() != Eigen::Success) return q;
    q.v = diag.asDiagonal() * ldlt.solve(diag.asDiagonal() * Dt1);
    if (!q.v.allFinite()) return q;
    Eigen::Matrix3d A;
    A << q.v[0], q.v[3], q.v[4], q.v[3], q.v[1], q.v[5], q.v[4], q.v[5], q.v[2];
    const Eigen::Vector3d g(q.v[6], q.v[7], q.v[8]);
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
    if (!lu.isInvertible()) return q;
    q.centre = -lu.solve(g);
    q.k = 1.0 + q.centre.dot(A * q.centre);
    if (!(q.k > 0.0)) return q;
    q.M = A / q.k;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(q.M);
    q.ellipsoid = es.info() == Eigen::Success && es.eigenvalues().minCoeff() > 0.0;
    return q;
}

}  // namespace

const char* toString(MagFitRefusal r) {
    switch (r) {
        case MagFitRefusal::None: return "accepted";
        case MagFitRefusal::TooFewPoints: return "too few points";
        case MagFitRefusal::PlanarRotation: return "planar rotation";
        case MagFitRefusal::LowCoverage: return "too little coverage";
        case MagFitRefusal::NotAnEllipsoid: return "not an ellipsoid";
        case MagFitRefusal::ResidualTooLarge: return "residual too large";
        case MagFitRefusal::FieldImplausible: return "field implausible for the Earth";
    }
    return "unknown";
}

MagEllipsoidFit::MagEllipsoidFit(const Params& params) : m_params(params) { clear(); }

void MagEllipsoidFit::clear() {
    m_DtD.setZero();
    m_Dt1.setZero();
    m_sum.setZero();
    m_sumOuter.setZero();
    m_n = 0;
    m_keep.clear();
    m_keepPerBin.assign(kDirectionBins, 0U);
}

int MagEllipsoidFit::binOf(const Eigen::Vector3d& d) {
    // Cube face of the dominant axis, then a 3 × 3 cell of the other two
    // coordinates divided by the dominant one (each in [−1, 1]).
    Eigen::Index axis = 0;
    d.cwiseAbs().maxCoeff(&axis);
    const double a = d[axis];
    const int face = static_cast<int>(axis) * 2 + (a < 0.0 ? 1 : 0);
    const Eigen::Index u = (axis + 1) % 3;
    const Eigen::Index w = (axis + 2) % 3;
    const auto cell = [&](double x) { return std::clamp(static_cast<int>(std::floor((x / std::abs(a) + 1.0) * 1.5)), 0, 2); };
    return face * 9 + cell(d[u]) * 3 + cell(d[w]);
}

Eigen::Vector3d MagEllipsoidFit::binCentre(int bin) {
    const int face = bin / 9;
    const int cu = (bin % 9) / 3;
    const int cw = bin % 3;
    const Eigen::Index axis = face / 2;
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[axis] = (face % 2 == 0) ? 1.0 : -1.0;
    d[(axis + 1) % 3] = (cu - 1) * (2.0 / 3.0);
    d[(axis + 2) % 3] = (cw - 1) * (2.0 / 3.0);
    return d.normalized();
}

void MagEllipsoidFit::add(const Eigen::Vector3d& p) {
    if (!p.allFinite() || !(p.squaredNorm() > 0.0)) return;
    const Eigen::Matrix<double, 9, 1> d = row(p);
    m_DtD.selfadjointView<Eigen::Lower>().rankUpdate(d);
    m_Dt1 += d;
    m_sum += p;
    m_sumOuter += p * p.transpose();
    ++m_n;
    const int b = binOf(p);
    if (m_keepPerBin[static_cast<std::size_t>(b)] < kKeepPerBin) {
        ++m_keepPerBin[static_cast<std::size_t>(b)];
        m_keep.push_back(p);
    }
}

Eigen::Vector3d MagEllipsoidFit::directionCentre() const {
    if (m_n >= 9) {
        Eigen::Matrix<double, 9, 9> full = m_DtD.selfadjointView<Eigen::Lower>();
        const Quadric q = solveQuadric(full, m_Dt1);
        if (q.ellipsoid) return q.centre;
    }
    return m_n > 0 ? Eigen::Vector3d(m_sum / static_cast<double>(m_n)) : Eigen::Vector3d::Zero();
}

std::vector<bool> MagEllipsoidFit::visitedBins() const {
    std::vector<bool> visited(kDirectionBins, false);
    const Eigen::Vector3d c = directionCentre();
    for (const Eigen::Vector3d& p : m_keep) {
        const Eigen::Vector3d d = p - c;
        if (d.squaredNorm() > 0.0) visited[static_cast<std::size_t>(binOf(d))] = true;
    }
    return visited;
}

double MagEllipsoidFit::coverage() const {
    const auto v = visitedBins();
    return static_cast<double>(std::count(v.begin(), v.end(), true)) / kDirectionBins;
}

std::vector<Eigen::Vector3d> MagEllipsoidFit::missingDirections() const {
    const auto v = visitedBins();
    std::vector<Eigen::Vector3d> out;
    for (int b = 0; b < kDirectionBins; ++b) {
        if (!v[static_cast<std::size_t>(b)]) out.push_back(binCentre(b));
    }
    return out;
}

MagCalibrationResult MagEllipsoidFit::result() const {
    MagCalibrationResult r;
    r.points = m_n;
    if (m_n < std::max<std::size_t>(m_params.minPoints, 9)) {
        r.refusal = MagFitRefusal::TooFewPoints;
        r.message = "expected at least " + std::to_string(std::max<std::size_t>(m_params.minPoints, 9)) +
                    " magnetometer readings, got " + std::to_string(m_n);
        return r;
    }
    const double n = static_cast<double>(m_n);
    const Eigen::Vector3d mean = m_sum / n;
    const Eigen::Matrix3d cov = m_sumOuter / n - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    const double ratio = es.eigenvalues().maxCoeff() > 0.0 ? es.eigenvalues().minCoeff() / es.eigenvalues().maxCoeff() : 0.0;
    r.coverage = coverage();
    if (ratio < m_params.planarRatio) {
        r.refusal = MagFitRefusal::PlanarRotation;
        r.message = "expected turns about more than one axis (readings spread in 3-D), got readings in a plane "
                    "(spread ratio " + fmt(ratio) + " < " + fmt(m_params.planarRatio) +
                    "): turn the sensor over as well as round";
        return r;
    }
    if (r.coverage < m_params.minCoverage) {
        r.refusal = MagFitRefusal::LowCoverage;
        r.message = "expected the field seen from at least " + fmt(100.0 * m_params.minCoverage) +
                    " % of the directions, got " + fmt(100.0 * r.coverage) + " %: keep turning the sensor";
        return r;
    }
    Eigen::Matrix<double, 9, 9> full = m_DtD.selfadjointView<Eigen::Lower>();
    const Quadric q = solveQuadric(full, m_Dt1);
    if (!q.ellipsoid) {
        r.refusal = MagFitRefusal::NotAnEllipsoid;
        r.message = "expected the readings on an ellipsoid, got another quadric (a moving disturbance or too much noise)";
        return r;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> em(q.M);
    const Eigen::Vector3d lambda = em.eigenvalues();
    const Eigen::Matrix3d sqrtM = em.eigenvectors() * lambda.cwiseSqrt().asDiagonal() * em.eigenvectors().transpose();
    const double detM = lambda.prod();
    r.fieldStrengthUT = std::pow(detM, -1.0 / 6.0);
    r.softIron = sqrtM * r.fieldStrengthUT;
    r.hardIronUT = q.centre;
    // Σ(q(x) − 1)² from the normal equations; (|m|/B)² − 1 = (q(x) − 1)/k.
    const double sse = std::max(0.0, q.v.dot(full * q.v) - 2.0 * q.v.dot(m_Dt1) + n);
    r.relativeResidual = 0.5 * std::sqrt(sse / n) / q.k;
    if (r.relativeResidual > m_params.maxRelativeResidual) {
        r.refusal = MagFitRefusal::ResidualTooLarge;
        r.message = "expected the readings within " + fmt(100.0 * m_params.maxRelativeResidual) +
                    " % of one ellipsoid, got " + fmt(100.0 * r.relativeResidual) +
                    " % RMS: a magnetic disturbance nearby? move away from metal and repeat";
        return r;
    }
    if (!(r.fieldStrengthUT >= m_params.minFieldUT && r.fieldStrengthUT <= m_params.maxFieldUT)) {
        r.refusal = MagFitRefusal::FieldImplausible;
        r.message = "expected an Earth field of " + fmt(m_params.minFieldUT) + "–" + fmt(m_params.maxFieldUT) +
                    " uT, got " + fmt(r.fieldStrengthUT) + " uT (a unit other than uT, or a magnet nearby)";
        return r;
    }
    r.refusal = MagFitRefusal::None;
    return r;
}

MagCalibrationResult fitMagnetometer(std::span<const Eigen::Vector3d> rawUT, const MagEllipsoidFit::Params& params) {
    MagEllipsoidFit fit(params);
    for (const Eigen::Vector3d& p : rawUT) fit.add(p);
    return fit.result();
}

Eigen::Vector3d gyroBiasAtRest(std::span<const Eigen::Vector3d> gyr) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& w : gyr) sum += w;
    return gyr.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(gyr.size()));
}

}  // namespace armrehab::core
