// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Synthetic MARG recordings with exact ground truth for the filter tests:
// a trajectory q_ENU_s(t) defined by its body rate, and the ideal readings a
// sensor on it produces (plus chosen bias, noise and field disturbances).

#include <Eigen/Geometry>

#include <functional>
#include <random>
#include <vector>

namespace armrehab::test {

struct SyntheticMarg {
    double dtS = 0.01;
    std::vector<Eigen::Quaterniond> q_ENU_s;  ///< truth
    std::vector<Eigen::Vector3d> gyrRadPerS, accMPerS2, magUT;
};

/// Earth field used by the generator: 20 µT north, 40 µT down (ENU), dip −63.4°.
Eigen::Vector3d earthFieldEnuUT();
constexpr double kGravityMPerS2 = 9.81;

struct SyntheticOptions {
    double dtS = 0.01;
    double durationS = 10.0;
    Eigen::Quaterniond q0_ENU_s = Eigen::Quaterniond::Identity();
    /// Body rate (sensor frame) as a function of time, rad/s.
    std::function<Eigen::Vector3d(double)> rateRadPerS = [](double) { return Eigen::Vector3d::Zero(); };
    Eigen::Vector3d gyrBiasRadPerS = Eigen::Vector3d::Zero();
    double gyrNoiseRadPerS = 0.0;  ///< white noise σ per sample
    double accNoiseMPerS2 = 0.0;
    double magNoiseUT = 0.0;
    /// Extra field in the Earth frame (a magnet fixed in the room) as a function of time, µT.
    std::function<Eigen::Vector3d(double)> magDisturbanceEnuUT = [](double) { return Eigen::Vector3d::Zero(); };
    unsigned seed = 1;
};

/// Generates the recording. The gyroscope sample k is the mean rate over
/// [t_k − dt, t_k] (what a filter integrating sample k to reach q_k needs), so a
/// perfect integrator reproduces the truth; sample 0 carries zero motion.
SyntheticMarg makeSynthetic(const SyntheticOptions& options);

/// Heading error of q_est relative to q_ref (BROAD definition), radians.
double headingErrorRad(const Eigen::Quaterniond& q_est, const Eigen::Quaterniond& q_ref);
/// Total angle between two orientations, radians.
double angleBetweenRad(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

}  // namespace armrehab::test
