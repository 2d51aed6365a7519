// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Robot side of the robot link: serves a hand path over the protocol of
// docs/robot-protocol.md (`armrehab-robot-sim`, and loopback tests).
//
// Each HEARTBEAT of the application is answered at once with a HEARTBEAT that
// echoes it (its time, and when it arrived on the robot's clock: an NTP-style
// round trip that lets the application measure the link's latency). Optional
// latency per direction (RobotSimParams::latency): a datagram from the
// application is handled an up-link delay after it was read; one to the
// application leaves a down-link delay after it was made (a POSE: after its
// sample instant). With an EmulatedClock (setClock) true time is that clock's.

#include "devices/clock/emulated_clock.h"
#include "devices/robot/robot_protocol.h"

#include <QElapsedTimer>
#include <QHostAddress>
#include <QObject>
#include <QTimer>
#include <QUdpSocket>

#include <deque>
#include <functional>
#include <map>
#include <random>
#include <set>

namespace armrehab::devices {

/// End-effector pose T_r_ee at a time.
struct RobotPose {
    std::array<double, 3> p_r_ee{};
    std::array<double, 4> q_r_ee{1, 0, 0, 0};  ///< (w, x, y, z)
};
using RobotPath = std::function<RobotPose(double tS)>;

/// Synthetic roulette exercise (session-format.md example): centre (0, 0.45, 0.10) m,
/// radius 0.18 m, 8 targets; each movement goes out to a target and back with a
/// minimum-jerk profile (1 s each way); the handle yaws slightly with the reach.
RobotPose roulettePath(double tS);

struct RobotSimParams {
    quint16 port = 0;               ///< 0: any free port (see port())
    double rateHz = 100.0;
    double clockSkewPpm = 0.0;      ///< robot clock error
    double dropProbability = 0.0;   ///< datagrams not sent (sequence numbers still used)
    bool withForce = true;
    int clientTimeoutMs = 3000;     ///< stop streaming to a client that went silent
    std::uint64_t seed = 1;
    double speed = 1.0;             ///< true seconds per wall-clock second (without an EmulatedClock)
    LinkLatency latency;            ///< one-way delays of the emulated link (default none)
    /// Poses whose sampling time robotTimeOfSeq() can still give (8 bytes each;
    /// 200000 = the last ~33 min at 100 Hz, 1.6 MB). Older ones answer −1.
    std::size_t seqHistoryLimit = 200000;
};

class RobotSimulator : public QObject {
    Q_OBJECT
public:
    explicit RobotSimulator(RobotSimParams params = {}, RobotPath path = roulettePath, QObject* parent = nullptr);
    /// Binds the UDP port. @throws std::runtime_error when it is taken.
    void listen();
    void close();
    /// Stops answering without giving the port up (a robot that hangs; says BYE
    /// first when `sayBye`), and resume() answers again on the same port: no
    /// other process can take the port in between, unlike close() + listen().
    void pause(bool sayBye = true);
    void resume();
    /// Runs on `clock` (call before listen()); the clock must outlive this object.
    void setClock(EmulatedClock* clock);
    /// Robot true time now, s.
    [[nodiscard]] double trueTimeS() const;
    [[nodiscard]] quint16 port() const { return m_socket.localPort(); }
    [[nodiscard]] bool streaming() const { return m_haveClient; }
    [[nodiscard]] const std::vector<robot::EventPayload>& events() const { return m_events; }
    [[nodiscard]] std::uint64_t posesSent() const { return m_sent; }
    [[nodiscard]] std::uint64_t posesDropped() const { return m_dropped; }
    /// Robot time (s) of the sample with sequence number `seq`; −1 for one not
    /// sent yet or older than RobotSimParams::seqHistoryLimit poses.
    [[nodiscard]] double robotTimeOfSeq(std::uint32_t seq) const;
    [[nodiscard]] const RobotPath& path() const { return m_path; }

signals:
    void clientConnected(const QHostAddress& address, quint16 port);
    void eventReceived(const armrehab::devices::robot::EventPayload& event);

private:
    void onReadyRead();
    void onTick();
    void service(double now);
    void handle(const robot::Message& msg, const QHostAddress& from, quint16 fromPort, double now);
    void send(const robot::Payload& payload, std::uint32_t seq, double createdS);
    void sendNow(const std::vector<std::uint8_t>& bytes);
    struct Incoming {
        double dueS;
        robot::Message msg;
        QHostAddress from;
        quint16 port;
    };

    RobotSimParams m_params;
    RobotPath m_path;
    QUdpSocket m_socket;
    QTimer m_tick;
    QElapsedTimer m_clock;
    bool m_haveClient = false;
    QHostAddress m_client;
    quint16 m_clientPort = 0;
    double m_lastClientS = 0.0;
    double m_lastHeartbeatS = -1e300;
    std::uint32_t m_seq = 1;
    std::uint32_t m_firstPoseSeq = 0;
    std::uint64_t m_sampleIndex = 0;  // next sample k at true time k / rate
    std::uint32_t m_ctrlSeq = 1;
    std::uint64_t m_sent = 0, m_dropped = 0;
    // Sampling time of pose seq m_seqTimeFirst + i (sequence numbers are consecutive):
    // a ring of doubles, not a map node of ~64 bytes per pose (the soak grew 4.5 MB
    // in 15 min with the map, issue 11).
    std::deque<double> m_seqTime;
    std::uint32_t m_seqTimeFirst = 0;
    std::set<std::uint32_t> m_seenEvents;
    std::vector<robot::EventPayload> m_events;
    std::mt19937_64 m_rng;
    LatencySampler m_latency;
    EmulatedClock* m_emulatedClock = nullptr;
    bool m_paused = false;
    std::deque<Incoming> m_in;
    std::multimap<double, std::vector<std::uint8_t>> m_out;  // by due time
};

}  // namespace armrehab::devices
