// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/robot/robot_simulator.h"

#include <QNetworkDatagram>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace armrehab::devices {

using namespace robot;

RobotPose roulettePath(double t) {
    constexpr double kPi = 3.14159265358979323846;
    const double c[3] = {0.0, 0.45, 0.10};
    const double radius = 0.18;
    const double movement = std::floor(t / 2.0);
    const double tau = t - 2.0 * movement;  // 0..2 s: out, then back
    const double u = tau < 1.0 ? tau : 2.0 - tau;
    const double s = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);  // minimum jerk 0→1
    const int target = static_cast<int>(std::fmod(movement * 3.0, 8.0));
    const double theta = 2.0 * kPi * target / 8.0;
    RobotPose pose;
    pose.p_r_ee = {c[0] + s * radius * std::cos(theta), c[1] + s * radius * std::sin(theta), c[2]};
    const double yaw = 0.2 * s * std::sin(theta);
    pose.q_r_ee = {std::cos(yaw / 2), 0.0, 0.0, std::sin(yaw / 2)};
    return pose;
}

RobotSimulator::RobotSimulator(RobotSimParams params, RobotPath path, QObject* parent)
    : QObject(parent), m_params(params), m_path(std::move(path)), m_rng(params.seed), m_latency(params.latency) {
    if (!(m_params.speed > 0)) m_params.speed = 1.0;
    connect(&m_socket, &QUdpSocket::readyRead, this, &RobotSimulator::onReadyRead);
    connect(&m_tick, &QTimer::timeout, this, &RobotSimulator::onTick);
    m_tick.setTimerType(Qt::PreciseTimer);
}

void RobotSimulator::setClock(EmulatedClock* clock) {
    m_emulatedClock = clock;
    if (clock) {
        clock->attach(nullptr, [this](double now) { service(now); },
                      [this] {
                          double due = static_cast<double>(m_sampleIndex) / m_params.rateHz;
                          for (const Incoming& in : m_in) due = std::min(due, in.dueS);
                          if (!m_out.empty()) due = std::min(due, m_out.begin()->first);
                          return due;
                      });
    }
}

double RobotSimulator::trueTimeS() const {
    if (m_emulatedClock) return m_emulatedClock->nowS();
    return m_clock.isValid() ? static_cast<double>(m_clock.nsecsElapsed()) * 1e-9 * m_params.speed : 0.0;
}

void RobotSimulator::listen() {
    if (!m_socket.bind(QHostAddress(QHostAddress::AnyIPv4), m_params.port)) {
        throw std::runtime_error("robot simulator: cannot bind UDP port " + std::to_string(m_params.port) + ": " +
                                 m_socket.errorString().toStdString());
    }
    m_clock.start();
    // 1 ms: a pose leaves at the first tick after its instant, a constant phase
    // of up to one tick that only the down link has (half of it would show as
    // mapping error, issue 11).
    if (!m_emulatedClock) m_tick.start(1);
}

void RobotSimulator::close() {
    if (m_haveClient) sendNow(serializeMessage(Message{m_ctrlSeq++, ByePayload{}}));
    m_tick.stop();
    m_socket.close();
    m_haveClient = false;
    m_in.clear();
    m_out.clear();
}

void RobotSimulator::pause(bool sayBye) {
    if (m_haveClient && sayBye) sendNow(serializeMessage(Message{m_ctrlSeq++, ByePayload{}}));
    m_paused = true;
    m_haveClient = false;
    m_in.clear();
    m_out.clear();
}

void RobotSimulator::resume() { m_paused = false; }

double RobotSimulator::robotTimeOfSeq(std::uint32_t seq) const {
    if (m_seqTime.empty() || seq < m_seqTimeFirst) return -1.0;
    const std::size_t i = seq - m_seqTimeFirst;
    return i < m_seqTime.size() ? m_seqTime[i] : -1.0;
}

void RobotSimulator::sendNow(const std::vector<std::uint8_t>& bytes) {
    m_socket.writeDatagram(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size()), m_client, m_clientPort);
}

void RobotSimulator::send(const Payload& payload, std::uint32_t seq, double createdS) {
    if (!m_haveClient) return;
    Message m;
    m.seq = seq;
    m.payload = payload;
    m_out.emplace(createdS + m_latency.down(), serializeMessage(m));
}

void RobotSimulator::onReadyRead() {
    const double now = trueTimeS();
    while (m_socket.hasPendingDatagrams()) {
        const QNetworkDatagram dg = m_socket.receiveDatagram(static_cast<qint64>(kMaxDatagramBytes) * 2);
        if (m_paused) continue;  // a hung robot: read and forget
        const QByteArray data = dg.data();
        const auto msg = parseMessage(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(data.constData()),
                                                                    static_cast<std::size_t>(data.size())));
        if (!msg) continue;
        m_in.push_back({now + m_latency.up(), *msg, dg.senderAddress(), static_cast<quint16>(dg.senderPort())});
    }
    if (!m_emulatedClock) service(now);
}

void RobotSimulator::handle(const Message& msg, const QHostAddress& from, quint16 fromPort, double now) {
    const double skew = 1.0 + m_params.clockSkewPpm * 1e-6;
    if (std::holds_alternative<HelloPayload>(msg.payload)) {
        const bool fresh = !m_haveClient || from != m_client || fromPort != m_clientPort;
        m_client = from;
        m_clientPort = fromPort;
        m_haveClient = true;
        m_lastClientS = now;
        if (fresh) emit clientConnected(m_client, m_clientPort);
    } else if (std::holds_alternative<ByePayload>(msg.payload)) {
        m_haveClient = false;
    } else if (const auto* ev = std::get_if<EventPayload>(&msg.payload)) {
        m_lastClientS = now;
        if (m_seenEvents.insert(msg.seq).second) {  // retransmissions are acknowledged, not repeated
            m_events.push_back(*ev);
            emit eventReceived(*ev);
        }
        send(EventAckPayload{msg.seq}, m_ctrlSeq++, now);
    } else if (const auto* hb = std::get_if<HeartbeatPayload>(&msg.payload)) {
        m_lastClientS = now;
        // The echo: the application's time, and when it arrived here (robot clock).
        const auto robotUs = static_cast<std::uint64_t>(std::llround(now * skew * 1e6));
        send(HeartbeatPayload{robotUs, 1, HeartbeatEcho{hb->timeUs, robotUs}}, m_ctrlSeq++, now);
    } else {
        m_lastClientS = now;
    }
}

void RobotSimulator::onTick() { service(trueTimeS()); }

void RobotSimulator::service(double now) {
    if (m_emulatedClock) onReadyRead();  // what arrived is stamped with the emulated time
    while (!m_in.empty() && m_in.front().dueS <= now) {
        const Incoming in = std::move(m_in.front());
        m_in.pop_front();
        handle(in.msg, in.from, in.port, in.dueS);
    }
    if (m_paused) return;
    if (m_haveClient && now - m_lastClientS > m_params.clientTimeoutMs * 1e-3) m_haveClient = false;
    const double skew = 1.0 + m_params.clockSkewPpm * 1e-6;
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    while (static_cast<double>(m_sampleIndex) / m_params.rateHz <= now) {
        const double tTrue = static_cast<double>(m_sampleIndex) / m_params.rateHz;
        ++m_sampleIndex;
        if (!m_haveClient) continue;
        PosePayload p;
        const double robotTime = tTrue * skew;
        p.robotTimeUs = static_cast<std::uint64_t>(std::llround(robotTime * 1e6));
        const RobotPose pose = m_path(tTrue);
        p.p_r_ee = pose.p_r_ee;
        p.q_r_ee = pose.q_r_ee;
        if (m_params.withForce) p.forceN = std::array<float, 3>{0.5f, -0.25f, 2.0f};
        p.buttons = 0u;
        const std::uint32_t seq = m_seq++;
        if (m_seqTime.empty()) m_seqTimeFirst = seq;
        m_seqTime.push_back(tTrue);
        while (m_seqTime.size() > std::max<std::size_t>(1, m_params.seqHistoryLimit)) {
            m_seqTime.pop_front();
            ++m_seqTimeFirst;
        }
        if (u01(m_rng) < m_params.dropProbability) {
            ++m_dropped;
            continue;
        }
        send(p, seq, tTrue);
        ++m_sent;
    }
    if (m_haveClient && now - m_lastHeartbeatS >= 0.5) {
        m_lastHeartbeatS = now;
        send(HeartbeatPayload{static_cast<std::uint64_t>(std::llround(now * skew * 1e6)), 1}, m_ctrlSeq++, now);
    }
    while (!m_out.empty() && m_out.begin()->first <= now) {
        if (m_haveClient) sendNow(m_out.begin()->second);
        m_out.erase(m_out.begin());
    }
}

}  // namespace armrehab::devices
