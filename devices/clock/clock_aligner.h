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
// H(d) = d + line(d): "arrival time of a packet with the least delay". The
// constant δmin is not observable from one-way timing, so H alone is late by
// the link's least latency — 1 ms on a LAN, 20–40 ms over Bluetooth — and two
// links would be offset by the difference (issue 11).
//
// Round trips measure it. The host sends a request at session time s; the
// device receives it at device time r (or at most r: an upper bound is enough)
// and the reply comes back. r happened δ_up ≥ δmin_up after s, and H(r) is
// δmin_down later still, so g = H(r) − s ≥ δmin_up + δmin_down: every round trip
// bounds the sum of the two least latencies from above and the minimum over
// many (min-RTT filtering) reaches it. With the least latency the same both
// ways (the assumption of NTP; an asymmetry a of the least latencies moves the
// mapping by a/2, which no round-trip method can see), δmin_down = min g / 2
// and the mapping is t_session = H(d) − min g / 2. A bare round-trip time
// (request → reply on the host, no device time) is such a bound too. Minima
// are robust to load: a busy host or device only lengthens delays, and the
// filter keeps the trips that were not held up. It is not robust to the
// opposite error — a request stamped after it left, which shortens the trip —
// so a bound below zero, which only such an error gives, is ignored, and the
// links stamp a request before writing it (issue 11). Without any round trip the
// mapping stays H(d) (the latency absorbed, as before).
//
// Sensors and the robot each get one aligner against the same session clock,
// so drift and latency between them are corrected through it.
//
// Pure arithmetic (no I/O), O(1) per sample, O(maxWindows + round trips kept)
// per window.

#include <cstddef>
#include <deque>

namespace armrehab::devices {

struct ClockAlignerParams {
    double windowS = 1.0;          ///< device seconds per minimum window (> 0)
    std::size_t maxWindows = 120;  ///< windows in the fit (sliding); 120 s at the default
    double minFitSpanS = 4.0;      ///< device seconds of windows before the drift is fitted
    /// Round trips kept for the minimum (the newest, and none older than the
    /// windows of the fit: maxWindows × windowS of device time).
    std::size_t maxRoundTrips = 2000;
};

class ClockAligner {
public:
    explicit ClockAligner(ClockAlignerParams params = {});
    void reset();
    /// Adds one packet: its device time and its arrival on the session clock, seconds.
    void observe(double deviceS, double arrivalS);
    /// A round trip: the request left the host at `hostSendS` (session clock) and
    /// reached the device at device time ≤ `deviceReceiveAtMostS`. Seconds.
    void observeRoundTrip(double hostSendS, double deviceReceiveAtMostS);
    /// A round trip without device time: request sent → reply read on the host, s
    /// (an upper bound of the sum of the least latencies, like any round trip).
    void observeRoundTripTime(double roundTripS);
    /// Session time of device time `deviceS`: H(d) − (least one-way latency);
    /// before the first observation returns deviceS.
    [[nodiscard]] double toSession(double deviceS) const;
    /// The least one-way latency removed from the mapping (min g / 2), s; 0 before
    /// any round trip.
    [[nodiscard]] double oneWayLatencyS() const { return m_haveFloor ? 0.5 * m_floorS : 0.0; }
    /// Least round trip (δmin_up + δmin_down) seen among the kept ones, s; 0 if none.
    [[nodiscard]] double leastRoundTripS() const { return m_haveFloor ? m_floorS : 0.0; }
    [[nodiscard]] std::size_t roundTrips() const { return m_roundTripCount; }
    /// Estimated rate error of the device clock relative to the session clock, ppm
    /// (positive: the device clock runs fast). 0 until a fit exists.
    [[nodiscard]] double driftPpm() const { return m_haveFit ? -m_slope / (1.0 + m_slope) * 1e6 : 0.0; }
    [[nodiscard]] bool hasDriftFit() const { return m_haveFit; }
    /// arrival − mapped time of the last observation, seconds: the packet's one-way
    /// delay once round trips were seen, before that the delay above the link minimum.
    [[nodiscard]] double lastExcessDelayS() const { return m_lastExcess; }

private:
    struct Point {
        double d;
        double offset;
    };
    void closeWindow();
    void fit();
    void refloor();
    [[nodiscard]] double envelope(double deviceS) const;
    struct Trip {
        double sendS;
        double deviceS;  // NaN: a bare round-trip time in sendS
    };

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
    std::deque<Trip> m_trips;
    std::size_t m_roundTripCount = 0;
    bool m_haveFloor = false;
    double m_floorS = 0.0;
};

}  // namespace armrehab::devices
