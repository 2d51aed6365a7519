// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/shimmer/session_motion.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

namespace armrehab::devices::shimmer {
namespace {

struct Track {
    std::vector<double> t;
    std::vector<MotionSample> v;
};

std::array<double, 3> toArray(const Eigen::Vector3d& x) { return {x.x(), x.y(), x.z()}; }

MotionSample lerp(const MotionSample& a, const MotionSample& b, double w) {
    MotionSample m;
    for (int i = 0; i < 3; ++i) {
        m.accMPerS2[i] = a.accMPerS2[i] + w * (b.accMPerS2[i] - a.accMPerS2[i]);
        m.gyrRadPerS[i] = a.gyrRadPerS[i] + w * (b.gyrRadPerS[i] - a.gyrRadPerS[i]);
        m.magUT[i] = a.magUT[i] + w * (b.magUT[i] - a.magUT[i]);
    }
    return m;
}

MotionSample at(const Track& tr, double t) {
    if (t <= tr.t.front()) return tr.v.front();
    if (t >= tr.t.back()) return tr.v.back();
    const auto it = std::upper_bound(tr.t.begin(), tr.t.end(), t);
    const auto k = static_cast<std::size_t>(it - tr.t.begin());
    const double w = (t - tr.t[k - 1]) / (tr.t[k] - tr.t[k - 1]);
    return lerp(tr.v[k - 1], tr.v[k], w);
}

}  // namespace

double sessionMotionPeriodS(const core::SessionData& session) {
    if (session.robot.size() < 2) {
        throw std::invalid_argument("sessionMotion: expected >= 2 robot samples, got " + std::to_string(session.robot.size()));
    }
    return session.robot.back().t - session.robot.front().t;
}

MotionSource sessionMotion(const core::SessionData& session, MotionRole role, bool loop) {
    const double period = sessionMotionPeriodS(session);
    const double t0 = session.robot.front().t;
    auto track = std::make_shared<Track>();
    if (role == MotionRole::UpperArm) {
        for (const auto& s : session.armAcc) {
            track->t.push_back(s.t);
            MotionSample m;
            m.accMPerS2 = toArray(s.accMPerS2);
            track->v.push_back(m);
        }
    } else {
        for (const auto& s : session.shoulderMarg) {
            track->t.push_back(s.t);
            track->v.push_back({toArray(s.accMPerS2), toArray(s.gyrRadPerS), toArray(s.magUT)});
        }
    }
    if (track->t.size() < 2) {
        throw std::invalid_argument(std::string("sessionMotion: expected >= 2 samples in ") +
                                    (role == MotionRole::UpperArm ? "arm_acc" : "shoulder_marg") + ", got " +
                                    std::to_string(track->t.size()));
    }
    return [track, t0, period, loop](double tS) {
        double rel = std::max(tS, 0.0);
        if (loop && period > 0) rel = std::fmod(rel, period);
        return at(*track, t0 + rel);
    };
}

}  // namespace armrehab::devices::shimmer
