// SPDX-License-Identifier: GPL-3.0-or-later
#include "accuracy_eval.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

namespace armrehab::core::testing {

namespace {
constexpr double kDeg = EIGEN_PI / 180.0;
}

Accuracy evaluate(const sim::SimulationOutput& sim, const ReconstructionResult& rec, double fromS, double toS) {
    Accuracy acc;
    std::map<double, const sim::TruthSample*> truthAt;
    for (const auto& t : sim.truth) truthAt[t.t] = &t;
    std::array<double, kArmDof> se{};
    Eigen::Vector3d seAxis = Eigen::Vector3d::Zero();
    std::vector<ArmTrackPoint> truthTrack;
    ReconstructionResult windowed;
    windowed.calibration = rec.calibration;
    for (const auto& s : rec.samples) {
        if (s.tS < fromS || s.tS > toS) continue;
        windowed.samples.push_back(s);
        const auto it = truthAt.find(s.tS);
        if (it == truthAt.end()) continue;
        const sim::TruthSample& t = *it->second;
        ArmTrackPoint tp;
        tp.tS = t.t;
        tp.qRad = t.qRad;
        tp.p_s_r = t.T_r_s0.translation();
        tp.p_hand_r = t.T_r_ee.translation();
        truthTrack.push_back(tp);
        if (!s.valid()) {
            ++acc.flagged;
            continue;
        }
        for (int i = 0; i < kArmDof; ++i) {
            const double d = s.qRad[i] - t.qRad[i];
            se[static_cast<std::size_t>(i)] += d * d;
            acc.worstJointErrorRad = std::max(acc.worstJointErrorRad, std::abs(d));
        }
        seAxis += (s.p_s_r - t.T_r_s0.translation()).cwiseAbs2();
        acc.elbowRmseM += (s.p_elbow_r - t.p_elbow_r).squaredNorm();
        acc.wristRmseM += (s.p_wrist_r - t.p_wrist_r).squaredNorm();
        ++acc.compared;
    }
    const double n = static_cast<double>(std::max<std::size_t>(acc.compared, 1));
    for (std::size_t i = 0; i < kArmDof; ++i) {
        acc.jointRmseRad[i] = std::sqrt(se[i] / n);
        acc.meanJointRmseRad += acc.jointRmseRad[i] / kArmDof;
    }
    acc.shoulderRmseAxisM = (seAxis / n).cwiseSqrt();
    acc.shoulderRmseM = std::sqrt(seAxis.sum() / n);
    acc.elbowRmseM = std::sqrt(acc.elbowRmseM / n);
    acc.wristRmseM = std::sqrt(acc.wristRmseM / n);

    const RouletteLayout layout = rouletteLayout(sim.session.meta);
    const ExerciseResult est = analyseExercise(toTrack(windowed), rec.calibration.p_s_ref_r, layout);
    const ExerciseResult truth = analyseExercise(truthTrack, sim.facts.p_shoulder_ref_r, layout);
    for (std::size_t i = 0; i < kArmDof; ++i) {
        acc.romErrorRad[i] = std::abs(est.joints[i].rangeRad() - truth.joints[i].rangeRad());
        acc.worstRomErrorRad = std::max(acc.worstRomErrorRad, acc.romErrorRad[i]);
    }
    acc.movementsFound = est.movements.size();
    acc.movementsTrue = sim.movements.size();
    return acc;
}

void print(const std::string& name, const Accuracy& a) {
    std::cout << "[accuracy] " << name << ": mean joint RMSE " << a.meanJointRmseRad << " rad (";
    for (double v : a.jointRmseRad) std::cout << v << ' ';
    std::cout << "), shoulder RMSE " << a.shoulderRmseM * 100 << " cm (x/y/z " << a.shoulderRmseAxisM.transpose() * 100
              << "), elbow " << a.elbowRmseM * 100 << " cm, wrist " << a.wristRmseM * 100 << " cm, ROM error deg (";
    for (double v : a.romErrorRad) std::cout << v / kDeg << ' ';
    std::cout << "), worst ROM error " << a.worstRomErrorRad / kDeg << " deg, compared " << a.compared << ", flagged " << a.flagged << ", movements " << a.movementsFound << "/"
              << a.movementsTrue << '\n';
}

std::vector<ReconstructedSample> runOnline(const SessionData& s, OnlineReconstructor::Params params, double updateEveryS,
                                           OnlineReconstructor* keep) {
    OnlineReconstructor local(s.meta, params);
    OnlineReconstructor& online = keep != nullptr ? *keep : local;
    std::vector<ReconstructedSample> out;
    std::size_t ir = 0, ia = 0, im = 0;
    const double tEnd = std::max({s.robot.back().t, s.armAcc.back().t, s.shoulderMarg.back().t});
    for (double t = updateEveryS; t < tEnd + updateEveryS; t += updateEveryS) {
        while (ir < s.robot.size() && s.robot[ir].t <= t) online.addRobot(s.robot[ir++]);
        while (ia < s.armAcc.size() && s.armAcc[ia].t <= t) online.addArmAcc(s.armAcc[ia++]);
        while (im < s.shoulderMarg.size() && s.shoulderMarg[im].t <= t) online.addShoulderMarg(s.shoulderMarg[im++]);
        auto some = online.update();
        out.insert(out.end(), some.begin(), some.end());
    }
    EXPECT_TRUE(online.calibrated()) << online.calibrationStatus();
    EXPECT_EQ(online.droppedSamples(), 0U);
    return out;
}
}  // namespace armrehab::core::testing
