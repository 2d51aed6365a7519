// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Real devices behind SampleSource: the two Shimmer3 units and the robot of a
// DeviceManager, all mapped onto one session clock (issue 4, item 4).
//
// start() starts the session clock (t = 0 s) and every assigned link; samples
// then leave as robotSample / armAccSample / shoulderMargSample in the
// contract's units and frames (sensor frames as the units report them; the
// mounting is the calibration's business). A link that drops reconnects by
// itself (ShimmerDriver backoff, RobotLink resubscription) while the others keep
// streaming, so a session is never stopped by one sensor; the gap shows as
// missing samples, which the reconstruction bridges or flags.
//
// Per stream the emitted times strictly increase (the contract): a sample not
// later than the previous one of its stream is dropped and counted, and so is
// a shoulder packet that lacks the gyroscope or magnetometer (a unit configured
// for the wrong role).
//
// Thread: lives in the DeviceManager's thread (an event loop); signals are
// emitted there, connect with queued connections from other threads.

#include "devices/device_manager.h"
#include "devices/sources/sample_source.h"

#include <atomic>
#include <functional>

#include <optional>

namespace armrehab::devices {

/// Counters of what a LiveDeviceSource emitted and dropped.
struct LiveSourceStats {
    std::uint64_t robot = 0, armAcc = 0, shoulderMarg = 0;  ///< samples emitted per stream
    std::uint64_t nonIncreasing = 0;  ///< dropped: time not after the previous sample of its stream
    std::uint64_t wrongSensors = 0;   ///< dropped: shoulder packet without gyroscope/magnetometer, or no accelerometer
};

class LiveDeviceSource : public SampleSource {
    Q_OBJECT
public:
    /// The manager must outlive the source; its roles and robot are assigned
    /// before start() (assignments made later take effect at the next start()).
    explicit LiveDeviceSource(DeviceManager& manager, QObject* parent = nullptr);
    ~LiveDeviceSource() override;

    /// The session's facts (from the patient record and the calibration wizard).
    void setMeta(const core::SessionMeta& meta) { m_meta = meta; }
    [[nodiscard]] std::optional<core::SessionMeta> meta() const override { return m_meta; }

    /// Starts the session clock at 0 and connects every assigned link. Emits
    /// started() at once, error() for each link that cannot start.
    /// Without any assigned link, error() and no started().
    void start() override;
    /// Disconnects every link; nothing is emitted until the next start().
    void stop() override;

    /// Session time at the moment of start(), s (default 0): lets a recording share
    /// its time origin with other tools (e.g. armrehab-cli record --epoch-ms).
    void setStartTimeS(double t) { m_startTimeS.store(t); }
    /// Replaces the steady clock the session clock counts (seconds, monotonic;
    /// e.g. an EmulatedClock's in a soak test). Session time = start time +
    /// clock() − clock() at start(). Call before start(); thread-safe only if
    /// `nowS` is. Empty: the steady clock again.
    void setClock(std::function<double()> nowS) { m_externalClock = std::move(nowS); }
    /// Session time now, s (the start time before start()). Thread-safe: the
    /// GUI stamps the game's events with it.
    [[nodiscard]] double sessionTimeS() const;
    /// std::chrono::steady_clock time (ns since its epoch) of session time
    /// startTimeS; 0 before the first start().
    [[nodiscard]] std::int64_t clockOriginNs() const { return m_originNs.load(); }
    [[nodiscard]] const LiveSourceStats& stats() const { return m_stats; }
    [[nodiscard]] bool running() const { return m_running; }

private:
    void onShimmer(ShimmerRole role, const ShimmerSample& s);
    void onRobot(const RobotPoseSample& s);

    DeviceManager& m_manager;
    std::optional<core::SessionMeta> m_meta;
    // Steady-clock origin of session time m_startTimeS, ns; 0 before start().
    std::atomic<std::int64_t> m_originNs{0};
    std::atomic<double> m_startTimeS{0.0};
    bool m_running = false;
    std::function<double()> m_externalClock;
    double m_externalAtStartS = 0.0;
    double m_lastRobotS = -1e300, m_lastArmS = -1e300, m_lastMargS = -1e300;
    LiveSourceStats m_stats;
};

}  // namespace armrehab::devices
