// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The error metric of the BROAD benchmark (Laidig et al., Data 6(7):72, 2021):
// q_err = q_est ⊗ q_ref*, both sensor-to-Earth in the same Earth frame;
// total 2·acos|w|, heading 2·atan|z/w| (rotation about the Earth's vertical),
// inclination 2·acos√(w²+z²) (the rest); RMSE over the evaluated samples.

#include <Eigen/Geometry>

#include <cstddef>

namespace armrehab::core {

/// Error angles of one sample, radians in [0, π].
struct OrientationErrorRad {
    double totalRad = 0.0;
    double headingRad = 0.0;
    double inclinationRad = 0.0;
};

/// BROAD error of an estimate against a reference (both q_E_s, unit norm; the sign
/// of either quaternion does not matter).
OrientationErrorRad orientationError(const Eigen::Quaterniond& q_E_s_est, const Eigen::Quaterniond& q_E_s_ref);

/// Accumulates squared errors; reports RMSE in degrees (NaN when empty).
class OrientationRmse {
public:
    void add(const OrientationErrorRad& e);
    /// Adds orientationError(est, ref) unless the reference has a non-finite component
    /// (lost markers). A non-finite estimate counts as an error of π on all three angles.
    /// @returns whether the sample was counted.
    bool add(const Eigen::Quaterniond& q_E_s_est, const Eigen::Quaterniond& q_E_s_ref);
    [[nodiscard]] std::size_t count() const { return m_count; }
    [[nodiscard]] double totalDeg() const;
    [[nodiscard]] double headingDeg() const;
    [[nodiscard]] double inclinationDeg() const;

private:
    double m_sumTotal2 = 0.0;
    double m_sumHeading2 = 0.0;
    double m_sumInclination2 = 0.0;
    std::size_t m_count = 0;
};

}  // namespace armrehab::core
