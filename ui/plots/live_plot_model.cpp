// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/live_plot_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace armrehab::ui {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

LivePlotModel::Params checked(const LivePlotModel::Params& p) {
    if (!(p.windowS > 0.0) || !std::isfinite(p.windowS))
        throw std::invalid_argument("LivePlotModel: expected windowS > 0, got " + std::to_string(p.windowS));
    if (!(p.maxRateHz > 0.0) || !std::isfinite(p.maxRateHz))
        throw std::invalid_argument("LivePlotModel: expected maxRateHz > 0, got " + std::to_string(p.maxRateHz));
    if (p.romMedianFrames < 1 || p.romMedianFrames % 2 == 0)
        throw std::invalid_argument("LivePlotModel: expected an odd romMedianFrames >= 1, got " +
                                    std::to_string(p.romMedianFrames));
    if (p.windowS * p.maxRateHz > 1.0e6)
        throw std::invalid_argument("LivePlotModel: expected windowS*maxRateHz <= 1e6 samples, got " +
                                    std::to_string(p.windowS * p.maxRateHz));
    return p;
}

std::size_t capacityFor(const LivePlotModel::Params& p) {
    // Kept frames are at least 1/maxRateHz apart (less a tolerance, below), so
    // a window holds at most floor(windowS·maxRateHz)+1 of them; +1 spare.
    return static_cast<std::size_t>(std::ceil(p.windowS * p.maxRateHz)) + 2;
}

// Frames of a nominal rate arrive with jitter; one closer than this share of
// the minimum interval is the "same" display tick.
constexpr double kIntervalTolerance = 0.999;

}  // namespace

LivePlotModel::LivePlotModel() : LivePlotModel(Params{}) {}

LivePlotModel::LivePlotModel(const Params& params)
    : m_params(checked(params)),
      m_history(capacityFor(m_params)),
      m_recent(static_cast<std::size_t>(m_params.romMedianFrames)),
      m_scratch(static_cast<std::size_t>(m_params.romMedianFrames)) {}

bool LivePlotModel::plausible(const ArmFrame& frame) const {
    if (!frame.valid || !std::isfinite(frame.tS)) return false;
    for (int j = 0; j < core::kArmDof; ++j) {
        const double q = frame.qRad[j];
        if (!std::isfinite(q) || std::abs(q) > m_params.maxAbsJointRad) return false;
    }
    const double d = frame.shoulderDisplacementM;
    return std::isfinite(d) && d >= 0.0 && d <= m_params.maxDisplacementM;
}

void LivePlotModel::addFrame(const ArmFrame& frame) {
    if (!plausible(frame)) {
        ++m_invalid;
        return;
    }
    Sample s;
    s.tS = frame.tS;
    for (int j = 0; j < core::kArmDof; ++j) s.qRad[static_cast<std::size_t>(j)] = frame.qRad[j];
    s.displacementM = frame.shoulderDisplacementM;

    if (!m_history.empty() && s.tS < m_history.back().tS) {
        m_history.clear();  // the clock went back: a new session or a replay sought backwards
        m_recent.clear();
    }
    ++m_taken;
    updateRom(s);

    const double minIntervalS = kIntervalTolerance / m_params.maxRateHz;
    if (m_history.empty() || s.tS - m_lastTakenS >= minIntervalS) {
        m_history.push(s);
        m_lastTakenS = s.tS;
        const double oldestS = s.tS - m_params.windowS;
        // 1e-9 s: frames exactly windowS old stay (inclusive window) despite rounding.
        while (m_history.front().tS < oldestS - 1e-9) m_history.popFront();
    }
    ++m_revision;
}

void LivePlotModel::updateRom(const Sample& sample) {
    m_recent.push(sample);
    if (m_recent.size() < m_recent.capacity()) return;
    const std::size_t n = m_recent.size();
    double* v = m_scratch.data();  // allocated once: no allocation per frame
    for (std::size_t j = 0; j < static_cast<std::size_t>(core::kArmDof); ++j) {
        for (std::size_t i = 0; i < n; ++i) v[i] = m_recent[i].qRad[j];
        std::nth_element(v, v + n / 2, v + n);
        const double median = v[n / 2];
        auto& range = m_rom[j];
        if (!range) {
            range = JointRangeRad{median, median};
        } else {
            range->minRad = std::min(range->minRad, median);
            range->maxRad = std::max(range->maxRad, median);
        }
    }
}

void LivePlotModel::resetTrial() {
    m_rom = {};
    m_recent.clear();
    ++m_revision;
}

void LivePlotModel::clear() {
    m_history.clear();
    m_recent.clear();
    m_rom = {};
    ++m_revision;
}

void LivePlotModel::setPreviousSession(std::optional<PreviousSessionRom> previous) {
    m_previous = std::move(previous);
    ++m_revision;
}

void LivePlotModel::setDisplacementLevels(double cautionM, double alertM) {
    m_cautionM = cautionM;
    m_alertM = alertM;
    ++m_revision;
}

double LivePlotModel::historyStartS() const {
    return m_history.empty() ? std::numeric_limits<double>::quiet_NaN() : m_history.front().tS;
}

double LivePlotModel::latestS() const {
    return m_history.empty() ? std::numeric_limits<double>::quiet_NaN() : m_history.back().tS;
}

void LivePlotModel::jointPointsDeg(int joint, QList<QPointF>& out) const {
    out.clear();
    if (joint < 0 || joint >= core::kArmDof || m_history.empty()) return;
    out.reserve(static_cast<qsizetype>(m_history.size()));
    const double t0 = m_history.back().tS;
    const auto j = static_cast<std::size_t>(joint);
    for (std::size_t i = 0; i < m_history.size(); ++i) {
        const Sample& s = m_history[i];
        out.append(QPointF(s.tS - t0, s.qRad[j] * kRadToDeg));
    }
}

void LivePlotModel::displacementPointsCm(QList<QPointF>& out) const {
    out.clear();
    if (m_history.empty()) return;
    out.reserve(static_cast<qsizetype>(m_history.size()));
    const double t0 = m_history.back().tS;
    for (std::size_t i = 0; i < m_history.size(); ++i) {
        const Sample& s = m_history[i];
        out.append(QPointF(s.tS - t0, s.displacementM * 100.0));
    }
}

double LivePlotModel::historyMaxDisplacementM() const {
    double m = 0.0;
    for (std::size_t i = 0; i < m_history.size(); ++i) m = std::max(m, m_history[i].displacementM);
    return m;
}

std::optional<JointRangeRad> LivePlotModel::historyAngleSpanRad() const {
    if (m_history.empty()) return std::nullopt;
    JointRangeRad span{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (std::size_t i = 0; i < m_history.size(); ++i) {
        for (double q : m_history[i].qRad) {
            span.minRad = std::min(span.minRad, q);
            span.maxRad = std::max(span.maxRad, q);
        }
    }
    return span;
}

std::optional<JointRangeRad> LivePlotModel::romSoFar(int joint) const {
    if (joint < 0 || joint >= core::kArmDof) return std::nullopt;
    return m_rom[static_cast<std::size_t>(joint)];
}

}  // namespace armrehab::ui
