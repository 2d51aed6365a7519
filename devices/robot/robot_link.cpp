// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/robot/robot_link.h"

#include <cmath>

#include <QHostInfo>

#include <QNetworkDatagram>

#include <stdexcept>

namespace armrehab::devices {

using namespace robot;

RobotLinkParams robotLinkParamsFor(const QString& spec) {
    RobotLinkParams p;
    QString host = spec;
    const qsizetype colon = spec.lastIndexOf(QLatin1Char(':'));
    if (colon > 0) {
        bool ok = false;
        const uint port = spec.mid(colon + 1).toUInt(&ok);
        if (!ok || port == 0 || port > 65535) {
            throw std::invalid_argument("expected HOST[:PORT] with a port 1..65535, got '" + spec.toStdString() + "'");
        }
        p.robotPort = static_cast<quint16>(port);
        host = spec.left(colon);
    }
    if (host.isEmpty()) throw std::invalid_argument("expected HOST[:PORT], got '" + spec.toStdString() + "'");
    QHostAddress address(host);
    if (address.isNull()) {
        const auto found = QHostInfo::fromName(host).addresses();
        if (found.isEmpty()) throw std::runtime_error("cannot resolve the robot's host '" + host.toStdString() + "'");
        address = found.first();
    }
    p.robotAddress = address;
    return p;
}

RobotLink::RobotLink(RobotLinkParams params, QObject* parent) : QObject(parent), m_params(std::move(params)) {
    qRegisterMetaType<RobotPoseSample>();
    m_elapsed.start();
    connect(&m_socket, &QUdpSocket::readyRead, this, &RobotLink::onReadyRead);
    connect(&m_tick, &QTimer::timeout, this, &RobotLink::onTick);
}

void RobotLink::start() {
    if (m_socket.state() != QAbstractSocket::BoundState) {
        const QHostAddress local = m_params.robotAddress.isLoopback() ? QHostAddress(QHostAddress::LocalHost) : QHostAddress(QHostAddress::AnyIPv4);
        if (!m_socket.bind(local, 0)) {
            throw std::runtime_error("robot link: cannot bind a UDP port: " + m_socket.errorString().toStdString());
        }
    }
    m_tick.start(std::max(5, std::min(m_params.heartbeatMs, m_params.eventRetryMs) / 2));
    onTick();
}

void RobotLink::stop() {
    if (m_socket.state() == QAbstractSocket::BoundState) send(ByePayload{}, nextSeq());
    m_tick.stop();
    m_socket.close();
    setConnected(false);
}

void RobotLink::setConnected(bool c) {
    if (c == m_connected) return;
    m_connected = c;
    emit connectedChanged(c);
}

void RobotLink::send(const Payload& payload, std::uint32_t seq) {
    Message m;
    m.seq = seq;
    m.payload = payload;
    const auto bytes = serializeMessage(m);
    m_socket.writeDatagram(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()), m_params.robotAddress,
                           m_params.robotPort);
}

std::uint32_t RobotLink::sendEvent(EventKind kind, std::int16_t target, const QString& text, std::optional<double> sessionTimeS) {
    PendingEvent e;
    e.payload.sessionTimeUs = static_cast<std::uint64_t>(std::llround(std::max(0.0, sessionTimeS.value_or(nowS())) * 1e6));
    e.payload.kind = kind;
    e.payload.target = target;
    e.payload.text = text.toUtf8().left(200).toStdString();
    const std::uint32_t seq = nextSeq();
    e.sent = 1;
    e.lastSentS = nowS();
    send(e.payload, seq);
    m_pending[seq] = e;
    return seq;
}

void RobotLink::onTick() {
    const double now = nowS();
    if (m_connected && now - m_lastRxS > m_params.timeoutMs * 1e-3) {
        ++m_stats.linkLosses;
        setConnected(false);
        emit linkLost();
    }
    if (now - m_lastHeartbeatS >= m_params.heartbeatMs * 1e-3) {
        m_lastHeartbeatS = now;
        if (m_connected) {
            send(HeartbeatPayload{static_cast<std::uint64_t>(std::llround(std::max(0.0, now) * 1e6)), 1}, nextSeq());
        } else {
            send(HelloPayload{m_params.clientName.toUtf8().left(64).toStdString(), m_params.requestedRateHz}, nextSeq());
        }
    }
    for (auto it = m_pending.begin(); it != m_pending.end();) {
        PendingEvent& e = it->second;
        if (now - e.lastSentS < m_params.eventRetryMs * 1e-3) {
            ++it;
            continue;
        }
        if (e.sent > m_params.eventRetries) {
            const std::uint32_t seq = it->first;
            it = m_pending.erase(it);
            emit eventFailed(seq);
            continue;
        }
        ++e.sent;
        e.lastSentS = now;
        send(e.payload, it->first);  // same seq: the robot de-duplicates
        ++it;
    }
}

void RobotLink::onReadyRead() {
    while (m_socket.hasPendingDatagrams()) {
        const QNetworkDatagram dg = m_socket.receiveDatagram(static_cast<qint64>(kMaxDatagramBytes) * 2);
        const double arrival = nowS();
        const QByteArray data = dg.data();
        ParseError err = ParseError::None;
        const auto msg = parseMessage(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(data.constData()),
                                                                    static_cast<std::size_t>(data.size())),
                                      &err);
        if (!msg) {
            ++m_stats.malformed;
            continue;
        }
        m_lastRxS = arrival;
        if (const auto* pose = std::get_if<PosePayload>(&msg->payload)) {
            std::uint64_t lost = 0;
            if (m_haveSeq) {
                const auto delta = static_cast<std::int32_t>(msg->seq - m_lastPoseSeq);
                if (delta <= 0 && delta > -1000) {
                    ++m_stats.stale;  // duplicate or overtaken by a later datagram
                    continue;
                }
                // A jump backwards or far ahead is a restarted robot, not lost samples.
                lost = (delta > 0 && delta <= 100000) ? static_cast<std::uint64_t>(delta - 1) : 0;
            }
            m_haveSeq = true;
            m_lastPoseSeq = msg->seq;
            setConnected(true);
            RobotPoseSample s;
            s.seq = msg->seq;
            s.robotTimeS = static_cast<double>(pose->robotTimeUs) * 1e-6;
            m_aligner.observe(s.robotTimeS, arrival);
            s.sessionTimeS = m_aligner.toSession(s.robotTimeS);
            s.arrivalTimeS = arrival;
            s.p_r_ee = pose->p_r_ee;
            s.q_r_ee = pose->q_r_ee;
            s.forceN = pose->forceN;
            s.buttons = pose->buttons;
            s.lostBefore = lost;
            ++m_stats.poses;
            m_stats.lost += lost;
            if (m_sink) m_sink(s);
            emit poseReceived(s);
            emit statsChanged();
        } else if (const auto* hb = std::get_if<HeartbeatPayload>(&msg->payload)) {
            // The robot's echo of one of our heartbeats: sent at originTimeUs on the
            // session clock, received at receiveTimeUs on the robot's (docs/robot-protocol.md).
            if (hb->echo && hb->echo->originTimeUs > 0) {
                const double sentS = static_cast<double>(hb->echo->originTimeUs) * 1e-6;
                if (sentS <= arrival && arrival - sentS < m_params.timeoutMs * 1e-3) {
                    m_aligner.observeRoundTrip(sentS, static_cast<double>(hb->echo->receiveTimeUs) * 1e-6);
                    ++m_stats.roundTrips;
                }
            }
        } else if (const auto* ack = std::get_if<EventAckPayload>(&msg->payload)) {
            if (m_pending.erase(ack->eventSeq) > 0) emit eventAcknowledged(ack->eventSeq);
        } else if (std::holds_alternative<ByePayload>(msg->payload)) {
            if (m_connected) {
                ++m_stats.linkLosses;
                setConnected(false);
                emit linkLost();
            }
            m_haveSeq = false;
        }
    }
}

}  // namespace armrehab::devices
