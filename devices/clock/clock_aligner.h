// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Maps a device's own clock onto the session clock and estimates its drift.
//
// Each packet gives a pair (device time d, host arrival time a) with
// a = offset + (1 + drift)·d + delay, where delay ≥ δmin is the link latency
// (radio, UART, OS) and only its jitter is random. The lower envelope of a − d
// is therefore a straight line in d; the aligner takes the minimum of a − d in
// windows of `windowS` of device time, fits a line through the window minima
// of the last `maxWindows` windows (least squares, one pass of rejection of
// minima far above the line: windows where every packet was late), and maps
// t_session = d + line(d). The constant δmin is not observable from one-way
// timing and is part of the offset: mapped times are "arrival time of a packet
// with the least delay". Sensors and the robot each get one aligner against the
// same session clock, so drift between them is corrected through it.
//
// Pure arithmetic (no I/O), O(1) per sample, O(maxWindows) per window.

#include <cstddef>
#include <deque>

namespace armrehab::devices {

struct ClockAlignerParams {
    double windowS = 1.0;          ///< device seconds per minimum window (> 0)
    std::size_t maxWindows = 120;  ///< windows in the fit (sliding); 120 s at the default
    double minFitSpanS = 4.0;      ///< device seconds of windows before the drift is fitted
};

class ClockAligner {
public:
    explicit ClockAligner(ClockAlignerParams params = {});
    void reset();
    /// Adds one packet: its device time and its arrival on the session clock, seconds.
    void observe(double deviceS, double arrivalS);
    /// Session time of device time `deviceS`; before the first observation returns deviceS.
    [[nodiscard]] double toSession(double deviceS) const;
    /// Estimated rate error of the device clock relative to the session clock, ppm
    /// (positive: the device clock runs fast). 0 until a fit exists.
    [[nodiscard]] double driftPpm() const { return m_haveFit ? -m_slope / (1.0 + m_slope) * 1e6 : 0.0; }
    [[nodiscard]] bool hasDriftFit() const { return m_haveFit; }
    /// arrival − mapped time of the last observation (delay above the link minimum), seconds.
    [[nodiscard]] double lastExcessDelayS() const { return m_lastExcess; }

private:
    struct Point {
        double d;
        double offset;
    };
    void closeWindow();
    void fit();

    ClockAlignerParams m_params;
    std::deque<Point> m_points;
    bool m_windowOpen = false;
    long long m_windowIndex = 0;
    Point m_windowMin{0, 0};
    bool m_haveAny = false;
    double m_minOffset = 0.0;  // running minimum before a fit exists
    bool m_haveFit = false;
    double m_ref = 0.0, m_intercept = 0.0, m_slope = 0.0;
    double m_lastExcess = 0.0;
};

}  // namespace armrehab::devices
