// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Magnetometer and gyroscope calibration of a MARG (issue 9).
//
// Magnetometer: a raw reading is m_raw = A · m + h, with m the field in the
// sensor frame, h the hard-iron offset and A the soft-iron distortion. Turned
// through many orientations in a constant field, the raw readings lie on the
// ellipsoid (x − h)ᵀ M (x − h) = 1. The fit is the algebraic least-squares fit
// of a general quadric
//     a x² + b y² + c z² + 2d xy + 2e xz + 2f yz + 2g x + 2h y + 2i z = 1
// (nine unknowns; the origin lies inside the ellipsoid as long as |h| is
// smaller than the field, so the right-hand side 1 is never degenerate),
// accumulated in a 9×9 normal matrix, so points may be added one by one and
// the fit asked for at any time (the calibration wizard's use).
//
// From the quadric: centre h = −A⁻¹·(g, h, i), M = A / (1 + hᵀ A h); the
// calibration is soft = det(M)^(−1/6) · M^(1/2) (determinant 1: a soft-iron
// correction that keeps the volume, so the field strength stays in µT) and
// the field strength B = det(M)^(−1/6). Calibrated: m = soft · (m_raw − h),
// |m| = B for every point of the ellipsoid. A rotation inside A is not
// observable from the field's magnitude and is left out (it would rotate
// every reading by the same constant rotation, which the dock absorbs).
//
// Gyroscope: the bias is the mean rate over an interval at rest.

#include <Eigen/Core>

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace armrehab::core {

/// Why a magnetometer fit is not accepted.
enum class MagFitRefusal {
    None = 0,
    TooFewPoints,      ///< fewer than minPoints
    PlanarRotation,    ///< turned about one axis only: the points lie in a plane
    LowCoverage,       ///< too small a fraction of the sphere of directions visited
    NotAnEllipsoid,    ///< the quadric is not an ellipsoid (noise, moving field)
    ResidualTooLarge,  ///< the points do not lie on one ellipsoid (a disturbance)
    FieldImplausible,  ///< field strength outside the Earth's 20–70 µT
};

/// Short English name of a refusal ("too little coverage", ...).
const char* toString(MagFitRefusal refusal);

struct MagCalibrationResult {
    Eigen::Vector3d hardIronUT = Eigen::Vector3d::Zero();      ///< h, µT, sensor frame
    Eigen::Matrix3d softIron = Eigen::Matrix3d::Identity();    ///< symmetric, det 1
    double fieldStrengthUT = 0.0;  ///< |calibrated field|, µT
    /// RMS of (|calibrated| − B) / B over the points: 0 on a perfect ellipsoid.
    double relativeResidual = 0.0;
    double coverage = 0.0;         ///< fraction of direction bins visited, [0, 1]
    std::size_t points = 0;
    MagFitRefusal refusal = MagFitRefusal::TooFewPoints;
    std::string message;           ///< why refused ("expected …, got …"); empty when accepted
    [[nodiscard]] bool accepted() const { return refusal == MagFitRefusal::None; }
    /// m = softIron · (raw − hardIronUT).
    [[nodiscard]] Eigen::Vector3d apply(const Eigen::Vector3d& rawUT) const { return softIron * (rawUT - hardIronUT); }
};

/// Incremental ellipsoid fit. Memory is constant (normal equations and a
/// direction histogram), whatever the number of points.
class MagEllipsoidFit {
public:
    struct Params {
        std::size_t minPoints = 50;
        double minCoverage = 0.6;         ///< of kDirectionBins
        /// Smallest / largest eigenvalue of the points' covariance below this: planar.
        double planarRatio = 0.02;
        double maxRelativeResidual = 0.03;
        double minFieldUT = 20.0;
        double maxFieldUT = 70.0;
    };
    /// Direction bins: the 6 faces of a cube, 3 × 3 cells each (54 bins).
    static constexpr int kDirectionBins = 54;

    MagEllipsoidFit() : MagEllipsoidFit(Params{}) {}
    explicit MagEllipsoidFit(const Params& params);

    /// Adds one raw reading (µT, any finite non-zero vector; others are ignored).
    void add(const Eigen::Vector3d& rawUT);
    void clear();
    [[nodiscard]] std::size_t points() const { return m_n; }

    /// Fraction of direction bins visited, [0, 1]. Directions are those of the
    /// readings about their running centre estimate (the fit's centre once it
    /// has one), so a hard-iron offset does not hide a missing side.
    [[nodiscard]] double coverage() const;
    /// Unit vectors (sensor frame) of the bin centres not visited yet: the
    /// directions the sensor's field still has to point to.
    [[nodiscard]] std::vector<Eigen::Vector3d> missingDirections() const;

    /// The fit of the points so far with its quality and refusal reason.
    [[nodiscard]] MagCalibrationResult result() const;

private:
    static int binOf(const Eigen::Vector3d& direction);
    static Eigen::Vector3d binCentre(int bin);
    /// Centre used for directions: the fit's when it is an ellipsoid, else the mean.
    [[nodiscard]] Eigen::Vector3d directionCentre() const;
    [[nodiscard]] std::vector<bool> visitedBins() const;

    Params m_params;
    Eigen::Matrix<double, 9, 9> m_DtD = Eigen::Matrix<double, 9, 9>::Zero();
    Eigen::Matrix<double, 9, 1> m_Dt1 = Eigen::Matrix<double, 9, 1>::Zero();
    // Moments for the planarity test and the residual: Σx, Σxxᵀ, and those of
    // the quadric form value, so the residual needs no stored points.
    Eigen::Vector3d m_sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d m_sumOuter = Eigen::Matrix3d::Zero();
    std::size_t m_n = 0;
    // A bounded sample of the points (up to kKeepPerBin per bin of their raw
    // direction): coverage is computed from it about the current centre.
    static constexpr unsigned kKeepPerBin = 8;
    std::vector<Eigen::Vector3d> m_keep;
    std::vector<unsigned> m_keepPerBin;
};

/// Fits the readings in one go (the mag_rotation interval of a session).
MagCalibrationResult fitMagnetometer(std::span<const Eigen::Vector3d> rawUT,
                                     const MagEllipsoidFit::Params& params = {});

/// Mean of gyroscope readings at rest (rad/s); zero for an empty span.
Eigen::Vector3d gyroBiasAtRest(std::span<const Eigen::Vector3d> gyrRadPerS);

}  // namespace armrehab::core
