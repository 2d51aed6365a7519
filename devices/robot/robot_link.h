// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Application side of the robot link (docs/robot-protocol.md) over UDP.
//
// Subscribes with HELLO (repeated every heartbeat period until poses arrive, and
// again after a link loss, which is how it reconnects), sends heartbeats,
// receives POSE samples, counts lost (sequence gaps) and stale (duplicated or
// reordered, dropped) datagrams, maps robot time onto the session clock with a
// ClockAligner, and sends exercise events with retransmission until acknowledged.
// The robot echoes each of our heartbeats with the time it arrived on its clock
// (docs/robot-protocol.md): those round trips give the aligner the link's
// latency, so robot samples land on the session clock at their sampling instant
// (not "sampling instant + least latency"); a robot that does not echo leaves
// the latency absorbed, as before.
// Lives in one thread with an event loop.

#include "devices/clock/clock_aligner.h"
#include "devices/robot/robot_protocol.h"

#include <QElapsedTimer>
#include <QHostAddress>
#include <QObject>
#include <QTimer>
#include <QUdpSocket>

#include <functional>
#include <map>

namespace armrehab::devices {

struct RobotLinkParams {
    QHostAddress robotAddress = QHostAddress(QHostAddress::LocalHost);
    quint16 robotPort = robot::kDefaultPort;
    int heartbeatMs = 250;    ///< heartbeat / HELLO period
    int timeoutMs = 1500;     ///< no datagram for this long → link lost
    int eventRetryMs = 100;   ///< retransmit an unacknowledged event
    int eventRetries = 5;
    QString clientName = QStringLiteral("armrehab");
    std::uint16_t requestedRateHz = 100;
};

struct RobotPoseSample {
    std::uint32_t seq = 0;
    double robotTimeS = 0.0;
    double sessionTimeS = 0.0;  ///< robot time mapped to the session clock
    double arrivalTimeS = 0.0;
    std::array<double, 3> p_r_ee{};
    std::array<double, 4> q_r_ee{1, 0, 0, 0};  ///< (w, x, y, z)
    std::optional<std::array<float, 3>> forceN;
    std::optional<std::uint32_t> buttons;
    std::uint64_t lostBefore = 0;
};

struct RobotLinkStats {
    std::uint64_t poses = 0;
    std::uint64_t lost = 0;         ///< sequence gaps
    std::uint64_t stale = 0;        ///< duplicates / late datagrams dropped
    std::uint64_t malformed = 0;    ///< datagrams that did not parse
    std::uint64_t linkLosses = 0;
    std::uint64_t roundTrips = 0;   ///< heartbeat echoes used for the latency
    [[nodiscard]] double lossPercent() const {
        const double n = static_cast<double>(poses + lost);
        return n > 0 ? 100.0 * static_cast<double>(lost) / n : 0.0;
    }
};

/// Link parameters for "HOST[:PORT]" (default port robot::kDefaultPort); a host
/// name is resolved now. @throws std::invalid_argument "expected HOST[:PORT] …,
/// got '…'" for a malformed spec, std::runtime_error when the host does not resolve.
RobotLinkParams robotLinkParamsFor(const QString& spec);

class RobotLink : public QObject {
    Q_OBJECT
    Q_PROPERTY(bool connected READ isConnected NOTIFY connectedChanged)
    Q_PROPERTY(double packetLossPercent READ packetLossPercent NOTIFY statsChanged)
public:
    explicit RobotLink(RobotLinkParams params = {}, QObject* parent = nullptr);
    /// A new clock invalidates the mapping learnt so far: the aligner starts again.
    void setSessionClock(std::function<double()> clock) {
        m_clock = std::move(clock);
        m_aligner.reset();
    }
    void setSampleSink(std::function<void(const RobotPoseSample&)> sink) { m_sink = std::move(sink); }
    /// Binds a local UDP port and starts subscribing. @throws std::runtime_error if binding fails.
    void start();
    void stop();
    /// Sends an exercise event stamped `sessionTimeS` (default: now on the session
    /// clock); returns its sequence number (see eventAcknowledged / eventFailed).
    std::uint32_t sendEvent(robot::EventKind kind, std::int16_t target = -1, const QString& text = {},
                            std::optional<double> sessionTimeS = std::nullopt);
    [[nodiscard]] bool isConnected() const { return m_connected; }
    [[nodiscard]] const RobotLinkParams& params() const { return m_params; }
    [[nodiscard]] const RobotLinkStats& stats() const { return m_stats; }
    [[nodiscard]] double packetLossPercent() const { return m_stats.lossPercent(); }
    [[nodiscard]] const ClockAligner& clockAligner() const { return m_aligner; }
    /// Datagrams received by the socket and not read yet (an EmulatedClock holds on it).
    [[nodiscard]] bool hasPendingInput() const { return m_socket.hasPendingDatagrams(); }

signals:
    void poseReceived(const armrehab::devices::RobotPoseSample& sample);
    void connectedChanged(bool connected);
    void linkLost();
    void eventAcknowledged(quint32 seq);
    void eventFailed(quint32 seq);
    void statsChanged();

private:
    void onReadyRead();
    void onTick();
    void send(const robot::Payload& payload, std::uint32_t seq);
    std::uint32_t nextSeq() { return m_seq++; }
    void setConnected(bool c);
    [[nodiscard]] double nowS() const { return m_clock ? m_clock() : static_cast<double>(m_elapsed.nsecsElapsed()) * 1e-9; }

    struct PendingEvent {
        robot::EventPayload payload;
        int sent = 0;
        double lastSentS = 0.0;
    };
    RobotLinkParams m_params;
    QUdpSocket m_socket;
    QTimer m_tick;
    QElapsedTimer m_elapsed;
    std::function<double()> m_clock;
    std::function<void(const RobotPoseSample&)> m_sink;
    std::uint32_t m_seq = 1;
    bool m_connected = false;
    bool m_haveSeq = false;
    std::uint32_t m_lastPoseSeq = 0;
    double m_lastRxS = -1e300;
    double m_lastHeartbeatS = -1e300;
    std::map<std::uint32_t, PendingEvent> m_pending;
    ClockAligner m_aligner;
    RobotLinkStats m_stats;
};

}  // namespace armrehab::devices

Q_DECLARE_METATYPE(armrehab::devices::RobotPoseSample)
