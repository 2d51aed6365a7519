// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Emulated links for tests and tools: a latency model per direction, and a
// shared emulated clock that makes the emulators' timing independent of the
// machine's load.
//
// LinkLatency: each message (a data packet, a command, a reply, a datagram)
// takes mean ± jitter seconds (uniform in [mean − jitter, mean + jitter], so
// the link has a least latency mean − jitter, as a real one does) in its
// direction. A byte stream (the Shimmer's RFCOMM pty) stays in order: a
// message never overtakes an earlier one (it waits behind it, as bytes do in
// the device's TX buffer); datagrams (the robot) are independent.
//
// EmulatedClock: true time of every emulator attached to it and, given to the
// host side as its session clock, of the host too. It runs at `speed` × wall
// time, in steps of at most `stepS`, but it does not step while the host
// still has unread bytes from any attached link: whatever the host does with
// them (stamp, decode, answer) happens at the emulated instant they arrived,
// however late the machine's load makes it happen in wall time. Timing
// results are then a function of the emulated links alone: the same idle and
// with both cores busy (only the wall time a run takes changes). Lives in the
// thread of the emulators and the host objects (one event loop).

#include <QElapsedTimer>

#include <algorithm>
#include <QObject>
#include <QTimer>

#include <functional>
#include <limits>
#include <random>
#include <vector>

namespace armrehab::devices {

/// One-way latency of both directions of a link, seconds ("up": host → device).
struct LinkLatency {
    double upMeanS = 0.0;
    double upJitterS = 0.0;
    double downMeanS = 0.0;
    double downJitterS = 0.0;
    std::uint64_t seed = 1;
    /// Symmetric: the same mean ± jitter both ways.
    static LinkLatency symmetric(double meanS, double jitterS, std::uint64_t seed = 1) {
        return {meanS, jitterS, meanS, jitterS, seed};
    }
    [[nodiscard]] bool zero() const { return upMeanS == 0 && upJitterS == 0 && downMeanS == 0 && downJitterS == 0; }
};

/// Draws the per-message delays of a LinkLatency (never negative).
class LatencySampler {
public:
    explicit LatencySampler(LinkLatency l = {}) : m_l(l), m_rng(l.seed) {}
    double up() { return draw(m_l.upMeanS, m_l.upJitterS); }
    double down() { return draw(m_l.downMeanS, m_l.downJitterS); }
    [[nodiscard]] const LinkLatency& latency() const { return m_l; }

private:
    double draw(double mean, double jitter) {
        if (jitter <= 0) return std::max(0.0, mean);
        return std::max(0.0, mean + std::uniform_real_distribution<double>(-jitter, jitter)(m_rng));
    }
    LinkLatency m_l;
    std::mt19937_64 m_rng;
};

class EmulatedClock : public QObject {
    Q_OBJECT
public:
    /// @param speed emulated seconds per wall-clock second (> 0); @param stepS largest step, s.
    explicit EmulatedClock(double speed = 1.0, double stepS = 0.0005, QObject* parent = nullptr);
    /// Emulated true time, s (0 until start()).
    [[nodiscard]] double nowS() const { return m_nowS; }
    /// A link: `hostHasUnread` true while the host has not read what the link
    /// delivered; `service(now)` lets the emulator deliver what is due at now;
    /// `nextDueS()` (optional) the time of its next event (a delivery, a sample),
    /// so the clock steps exactly there: deliveries are not rounded to a step.
    void attach(std::function<bool()> hostHasUnread, std::function<void(double nowS)> service,
                std::function<double()> nextDueS = {});
    /// An extra hold (e.g. the robot link's unread datagrams, seen from the host).
    void addHold(std::function<bool()> hostHasUnread);
    void start();
    void stop();
    /// Steps taken, and steps refused because the host had not read yet.
    [[nodiscard]] std::uint64_t steps() const { return m_steps; }
    [[nodiscard]] std::uint64_t holds() const { return m_holds; }

private:
    void onTick();
    [[nodiscard]] bool held() const;

    double m_speed;
    double m_stepS;
    double m_nowS = 0.0;
    QElapsedTimer m_wall;
    QTimer m_timer;
    std::vector<std::function<bool()>> m_holdsFn;
    std::vector<std::function<void(double)>> m_services;
    std::vector<std::function<double()>> m_nextDue;
    std::uint64_t m_steps = 0, m_holds = 0;
};

}  // namespace armrehab::devices
