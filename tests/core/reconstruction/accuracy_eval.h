// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Accuracy of a reconstruction against the virtual patient's truth, shared by
// the scenario and clinic accuracy tests: joint and shoulder RMSE over the
// valid samples, ROM error per joint (the same analysis on truth and
// estimate), optionally over a time window only.
#include "core/analysis/movement_analysis.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/simulation/virtual_patient.h"

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace armrehab::core::testing {

struct Accuracy {
    std::array<double, kArmDof> jointRmseRad{};
    double meanJointRmseRad = 0.0;
    double shoulderRmseM = 0.0;
    double elbowRmseM = 0.0;
    double wristRmseM = 0.0;
    Eigen::Vector3d shoulderRmseAxisM = Eigen::Vector3d::Zero();
    std::array<double, kArmDof> romErrorRad{};
    double worstRomErrorRad = 0.0;
    double worstJointErrorRad = 0.0;  ///< largest |q − q_true| of any joint and sample
    std::size_t compared = 0;
    std::size_t flagged = 0;
    std::size_t movementsFound = 0;
    std::size_t movementsTrue = 0;
};

/// Compares the samples with tS in [fromS, toS].
Accuracy evaluate(const sim::SimulationOutput& sim, const ReconstructionResult& rec, double fromS = -1e300,
                  double toS = 1e300);

/// One line "[accuracy] name: ..." on standard output.
void print(const std::string& name, const Accuracy& a);

/// Feeds a session to the online reconstructor in arrival order, updating
/// every `updateEveryS` of session time, as the application does.
std::vector<ReconstructedSample> runOnline(const SessionData& s, OnlineReconstructor::Params params,
                                           double updateEveryS, OnlineReconstructor* keep = nullptr);

}  // namespace armrehab::core::testing
