// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/clock/clock_aligner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace armrehab::devices {

ClockAligner::ClockAligner(ClockAlignerParams params) : m_params(params) {
    if (!(m_params.windowS > 0)) m_params.windowS = 1.0;
    if (m_params.maxWindows < 2) m_params.maxWindows = 2;
}

void ClockAligner::reset() { *this = ClockAligner(m_params); }

void ClockAligner::observe(double deviceS, double arrivalS) {
    const double offset = arrivalS - deviceS;
    const auto index = static_cast<long long>(std::floor(deviceS / m_params.windowS));
    if (m_windowOpen && index != m_windowIndex) closeWindow();
    if (!m_windowOpen) {
        m_windowOpen = true;
        m_windowIndex = index;
        m_windowMin = {deviceS, offset};
    } else if (offset < m_windowMin.offset) {
        m_windowMin = {deviceS, offset};
    }
    const bool lower = !m_haveAny || offset < m_minOffset;
    if (lower) m_minOffset = offset;
    m_haveAny = true;
    if (lower && !m_haveFit) refloor();  // H before the first fit moves with every new minimum
    m_lastExcess = arrivalS - toSession(deviceS);
}

void ClockAligner::closeWindow() {
    m_points.push_back(m_windowMin);
    while (m_points.size() > m_params.maxWindows) m_points.pop_front();
    m_windowOpen = false;
    fit();
    refloor();
}

void ClockAligner::observeRoundTrip(double hostSendS, double deviceReceiveAtMostS) {
    if (!std::isfinite(hostSendS) || !std::isfinite(deviceReceiveAtMostS)) return;
    m_trips.push_back({hostSendS, deviceReceiveAtMostS});
    while (m_trips.size() > m_params.maxRoundTrips) m_trips.pop_front();
    ++m_roundTripCount;
    if (!m_haveAny) return;  // H unknown yet: counted at the next refloor
    const double g = envelope(deviceReceiveAtMostS) - hostSendS;
    if (g >= 0 && (!m_haveFloor || g < m_floorS)) m_floorS = g, m_haveFloor = true;
}

void ClockAligner::observeRoundTripTime(double roundTripS) {
    if (!std::isfinite(roundTripS) || roundTripS < 0) return;
    m_trips.push_back({roundTripS, std::numeric_limits<double>::quiet_NaN()});
    while (m_trips.size() > m_params.maxRoundTrips) m_trips.pop_front();
    ++m_roundTripCount;
    if (!m_haveFloor || roundTripS < m_floorS) m_floorS = roundTripS, m_haveFloor = true;
}

void ClockAligner::refloor() {
    // H moved (a refit): the bounds g = H(r) − s of the kept trips move with it.
    // Trips older than the windows H is fitted on would be judged by an
    // extrapolation of it: they go (bare round-trip times stay).
    if (m_haveFit && !m_points.empty()) {
        const double oldest = m_points.front().d - m_params.windowS;
        std::erase_if(m_trips, [oldest](const Trip& t) { return !std::isnan(t.deviceS) && t.deviceS < oldest; });
    }
    bool have = false;
    double floor = 0.0;
    for (const Trip& t : m_trips) {
        const double g = std::isnan(t.deviceS) ? t.sendS : envelope(t.deviceS) - t.sendS;
        // A bound below zero is no round trip: the request was stamped after it
        // left, or the device time is not an upper bound. The minimum would take
        // it (and add latency instead of removing it); it is ignored.
        if (g < 0) continue;
        if (!have || g < floor) floor = g, have = true;
    }
    m_haveFloor = have;
    m_floorS = floor;
}

void ClockAligner::fit() {
    if (m_points.size() < 2 || m_points.back().d - m_points.front().d < m_params.minFitSpanS) {
        if (!m_haveFit && !m_points.empty()) {
            m_minOffset = m_points.front().offset;
            for (const Point& p : m_points) m_minOffset = std::min(m_minOffset, p.offset);
        }
        return;
    }
    std::vector<bool> use(m_points.size(), true);
    for (int pass = 0; pass < 2; ++pass) {
        double n = 0, sd = 0, so = 0;
        for (std::size_t i = 0; i < m_points.size(); ++i) {
            if (!use[i]) continue;
            n += 1;
            sd += m_points[i].d;
            so += m_points[i].offset;
        }
        if (n < 2) return;
        const double md = sd / n, mo = so / n;
        double sdd = 0, sdo = 0;
        for (std::size_t i = 0; i < m_points.size(); ++i) {
            if (!use[i]) continue;
            sdd += (m_points[i].d - md) * (m_points[i].d - md);
            sdo += (m_points[i].d - md) * (m_points[i].offset - mo);
        }
        if (!(sdd > 0)) return;
        m_slope = sdo / sdd;
        m_ref = md;
        m_intercept = mo;
        m_haveFit = true;
        if (pass == 1) break;
        // Reject minima far above the line (a window in which every packet was late).
        std::vector<double> res;
        for (const Point& p : m_points) res.push_back(p.offset - (m_intercept + m_slope * (p.d - m_ref)));
        std::vector<double> absRes;
        for (double r : res) absRes.push_back(std::abs(r));
        std::nth_element(absRes.begin(), absRes.begin() + static_cast<std::ptrdiff_t>(absRes.size() / 2), absRes.end());
        const double mad = absRes[absRes.size() / 2];
        for (std::size_t i = 0; i < res.size(); ++i) use[i] = res[i] <= 3.0 * mad + 1e-6;
    }
}

double ClockAligner::envelope(double deviceS) const {
    if (!m_haveAny) return deviceS;
    if (!m_haveFit) return deviceS + m_minOffset;
    return deviceS + m_intercept + m_slope * (deviceS - m_ref);
}

double ClockAligner::toSession(double deviceS) const {
    if (!m_haveAny) return deviceS;
    return envelope(deviceS) - oneWayLatencyS();
}

}  // namespace armrehab::devices
