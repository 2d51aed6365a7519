// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/robot/replay_path.h"

#include "core/session/session_io.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace armrehab::devices {

RobotPath replayRobotCsv(const std::filesystem::path& robotCsv, bool loop, double* durationS) {
    return replayRobotSamples(core::readRobotCsv(robotCsv), loop, durationS);
}

RobotPath replayRobotSamples(std::vector<core::RobotSample> robot, bool loop, double* durationS) {
    if (robot.empty()) throw std::invalid_argument("robot replay: expected at least one robot sample, got none");
    auto samples = std::make_shared<std::vector<core::RobotSample>>(std::move(robot));
    const double t0 = samples->front().t;
    const double duration = samples->back().t - t0;
    if (durationS) *durationS = duration;
    return [samples, t0, duration, loop](double t) {
        double tt = t0 + (loop && duration > 0 ? std::fmod(std::max(t, 0.0), duration) : std::min(t, duration));
        const auto& v = *samples;
        auto it = std::upper_bound(v.begin(), v.end(), tt, [](double x, const core::RobotSample& s) { return x < s.t; });
        RobotPose pose;
        const core::RobotSample* a = &v.front();
        const core::RobotSample* b = a;
        if (it == v.end()) {
            a = b = &v.back();
        } else if (it != v.begin()) {
            a = &*(it - 1);
            b = &*it;
        }
        const double span = b->t - a->t;
        const double w = span > 0 ? (tt - a->t) / span : 0.0;
        const Eigen::Vector3d p = (1 - w) * a->p_r_ee + w * b->p_r_ee;
        const Eigen::Quaterniond q = a->q_r_ee.slerp(w, b->q_r_ee).normalized();
        pose.p_r_ee = {p.x(), p.y(), p.z()};
        pose.q_r_ee = {q.w(), q.x(), q.y(), q.z()};
        return pose;
    };
}

}  // namespace armrehab::devices
