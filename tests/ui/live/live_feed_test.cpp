// SPDX-License-Identifier: GPL-3.0-or-later
// The live feed's playout (#10): a new, true-to-time pose at every display
// tick however bunched the samples arrive.
//
//  - FrameHistory on synthetic motions whose pose at any time is known in
//    closed form (constant velocities, a constant-rate rotation about a fixed
//    axis): interpolation, at most one period of extrapolation, no arm across
//    an invalid sample or a gap.
//  - PlayoutClock on a saw-tooth lag: evenly spaced display times, always
//    behind the newest sample, a pause shows nothing new.
//  - LiveFeed end to end on the virtual patient: the simulated session's
//    samples arrive in bursts of 3 robot samples every 30 ms of a simulated
//    session clock while the display ticks at 60 Hz of the same clock (no
//    wall clock anywhere): one frame per tick, evenly spaced times, each pose
//    the patient's truth at the frame's time; a stream gap shows no arm.
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"
#include "devices/sources/sample_source.h"
#include "ui/live/frame_playout.h"
#include "ui/live/live_feed.h"

#include "../../common/joint_rmse.h"
#include "widget_test_support.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

using namespace armrehab;
using ui::ArmFrame;

namespace {

// --- A synthetic motion known at every instant -------------------------------

const Eigen::Vector3d kAxis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
constexpr double kOmegaRadPerS = 2.0;

/// The pose of a motion with constant velocities and a constant-rate rotation.
ArmFrame motionAt(double t) {
    ArmFrame f;
    f.tS = t;
    f.valid = true;
    f.shoulder_r = Eigen::Vector3d(0.10, 0.20, 0.30) + t * Eigen::Vector3d(0.02, -0.01, 0.005);
    f.elbow_r = Eigen::Vector3d(0.12, 0.05, 0.10) + t * Eigen::Vector3d(0.20, 0.10, -0.05);
    f.wrist_r = Eigen::Vector3d(0.15, 0.30, 0.05) + t * Eigen::Vector3d(-0.30, 0.25, 0.02);
    f.handle_r = Eigen::Vector3d(0.16, 0.38, 0.08) + t * Eigen::Vector3d(-0.31, 0.24, 0.0);
    f.referenceShoulder_r = Eigen::Vector3d(0.09, 0.21, 0.30);
    f.shoulderDisplacementM = (f.shoulder_r - f.referenceShoulder_r).norm();
    const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 1.0, 0.0).normalized()));
    f.q_r_s0 = Eigen::Quaterniond(Eigen::AngleAxisd(kOmegaRadPerS * t, kAxis)) * q0;
    for (int j = 0; j < core::kArmDof; ++j) f.qRad[j] = 0.1 * (j + 1) - 0.4 * (j - 2) * t;
    return f;
}

/// Largest difference between two frames (m, rad), orientation as the angle between them.
double frameDistance(const ArmFrame& a, const ArmFrame& b) {
    double d = 0.0;
    d = std::max(d, (a.shoulder_r - b.shoulder_r).norm());
    d = std::max(d, (a.elbow_r - b.elbow_r).norm());
    d = std::max(d, (a.wrist_r - b.wrist_r).norm());
    d = std::max(d, (a.handle_r - b.handle_r).norm());
    d = std::max(d, (a.qRad - b.qRad).cwiseAbs().maxCoeff());
    d = std::max(d, a.q_r_s0.angularDistance(b.q_r_s0));
    d = std::max(d, std::abs(a.shoulderDisplacementM - b.shoulderDisplacementM));
    return d;
}

// --- The virtual patient, fed to a LiveFeed by a simulated clock ------------

/// A SampleSource the test emits from by hand.
class ManualSource : public devices::SampleSource {
public:
    std::optional<core::SessionMeta> meta() const override { return std::nullopt; }
    void start() override {}
    void stop() override {}
    void send(const core::RobotSample& s) { emit robotSample(s); }
    void send(const core::AccSample& s) { emit armAccSample(s); }
    void send(const core::MargSample& s) { emit shoulderMargSample(s); }
};

/// A short session of the virtual patient (calibration, then two movements).
const core::sim::SimulationOutput& patient() {
    static const core::sim::SimulationOutput sim = [] {
        core::sim::Scenario sc;
        sc.seed = 11;
        sc.upperArmLengthM = 0.30;
        sc.forearmLengthM = 0.27;
        sc.timeline.dockS = 2.0;
        sc.timeline.carryS = 1.5;
        sc.timeline.settleS = 1.0;
        sc.timeline.referenceS = 2.0;
        sc.exercise.movements = 2;
        sc.trunk.translationPeakM = 0.05;
        return core::sim::simulate(sc);
    }();
    return sim;
}

struct Tick {
    double clockS;
    int frames;  ///< frames emitted by this tick
};

struct PlayedSession {
    std::vector<ArmFrame> frames;
    std::vector<Tick> ticks;
    std::size_t firstFrameTick = 0;
    double lastSampleS = 0.0;
    quint64 outputs = 0;
};

constexpr double kBurstS = 0.03;       // the source delivers every 30 ms …
constexpr double kTickS = 1.0 / 60.0;  // … the display ticks at 60 Hz
constexpr int kPauseTicks = 12;        // the clock stands still (a pause) for this many ticks

/// Plays `session` into a LiveFeed on a simulated clock. Events on a schedule
/// w (s, from the session's first sample): every kBurstS the samples up to the
/// clock arrive, every kTickS the display ticks. The clock is w, except that
/// from w = pauseAtS (a tick) it stands still for kPauseTicks ticks, then runs
/// on from where it stopped. Robot samples with t in [dropFromS, dropToS)
/// never arrive (a stream gap).
PlayedSession play(const core::SessionData& session, double pauseAtS, double dropFromS = 0.0, double dropToS = 0.0) {
    ManualSource source;
    double clockS = 0.0;
    ui::LiveFeed feed(source, [&clockS] { return clockS; });
    feed.setDisplayTimerEnabled(false);
    feed.begin(session.meta);
    PlayedSession out;
    QObject::connect(&feed, &ui::LiveFeed::frameReady, [&](const ArmFrame& f) { out.frames.push_back(f); });
    const auto& r = session.robot;
    const auto& a = session.armAcc;
    const auto& m = session.shoulderMarg;
    std::size_t ir = 0, ia = 0, im = 0;
    const double t0 = std::min({r.front().t, a.front().t, m.front().t});
    out.lastSampleS = std::max({r.back().t, a.back().t, m.back().t});
    const double pauseW = std::round((pauseAtS - t0) / kTickS) * kTickS;
    const double pauseLengthS = kPauseTicks * kTickS;
    const auto clockAt = [&](double w) { return t0 + w - std::clamp(w - pauseW, 0.0, pauseLengthS); };
    // Event times as integer multiples (no accumulated rounding).
    long burst = 1, tick = 1;
    constexpr double kNone = std::numeric_limits<double>::infinity();
    for (;;) {
        const double burstW = static_cast<double>(burst) * kBurstS;
        const double tickW = static_cast<double>(tick) * kTickS;
        if (clockAt(std::min(burstW, tickW)) > out.lastSampleS + 0.3) break;
        if (burstW <= tickW) {
            clockS = clockAt(burstW);
            for (;;) {
                const double tr = ir < r.size() && r[ir].t <= clockS ? r[ir].t : kNone;
                const double ta = ia < a.size() && a[ia].t <= clockS ? a[ia].t : kNone;
                const double tm = im < m.size() && m[im].t <= clockS ? m[im].t : kNone;
                const double t = std::min({tr, ta, tm});
                if (t == kNone) break;
                if (t == tr) {
                    if (!(t >= dropFromS && t < dropToS)) source.send(r[ir]);
                    ++ir;
                } else if (t == ta) {
                    source.send(a[ia++]);
                } else {
                    source.send(m[im++]);
                }
            }
            ++burst;
            continue;
        }
        clockS = clockAt(tickW);
        const quint64 before = feed.framesEmitted();
        feed.displayTick();
        out.ticks.push_back({clockS, static_cast<int>(feed.framesEmitted() - before)});
        if (out.frames.size() == 1 && out.ticks.back().frames == 1) out.firstFrameTick = out.ticks.size() - 1;
        ++tick;
    }
    out.outputs = feed.outputSamples();
    return out;
}

}  // namespace

class LiveFeedTest : public QObject {
    Q_OBJECT

private slots:
    void the_history_gives_the_motion_between_its_samples() {
        ui::FrameHistory h;
        for (int k = 0; k <= 20; ++k) h.push(motionAt(0.01 * k));
        QCOMPARE(h.size(), std::size_t(21));
        QVERIFY(std::abs(h.periodS() - 0.01) < 1e-12);
        // At the samples themselves and at fractions between them: the motion.
        for (const double t : {0.0, 0.01, 0.0137, 0.05, 0.0555, 0.1049, 0.19999, 0.2}) {
            const std::optional<ArmFrame> f = h.at(t);
            QVERIFY2(f && f->valid, qPrintable(QStringLiteral("no frame at %1").arg(t)));
            QCOMPARE(f->tS, t);
            QVERIFY2(frameDistance(*f, motionAt(t)) < 1e-9,
                     qPrintable(QStringLiteral("at %1 s off by %2").arg(t).arg(frameDistance(*f, motionAt(t)))));
        }
        // Before the oldest sample there is nothing to show.
        QVERIFY(!h.at(-0.001));
        // Forgetting what no later display time needs keeps the interpolation.
        h.dropBefore(0.0555);
        QCOMPARE(h.oldestS(), 0.05);
        QVERIFY(frameDistance(*h.at(0.0555), motionAt(0.0555)) < 1e-9);
        QVERIFY(!h.at(0.049));
        // Samples not after the newest are ignored (the stream is in time order).
        h.push(motionAt(0.15));
        QCOMPARE(h.newestS(), 0.2);
    }

    void the_history_extrapolates_at_most_one_sample_period() {
        ui::FrameHistory h;
        for (int k = 0; k <= 5; ++k) h.push(motionAt(0.01 * k));
        for (const double t : {0.052, 0.055, 0.0599}) {
            const std::optional<ArmFrame> f = h.at(t);
            QVERIFY(f && f->valid);
            QVERIFY2(frameDistance(*f, motionAt(t)) < 1e-9, qPrintable(QString::number(t)));
        }
        QVERIFY(!h.at(0.0601));
        QVERIFY(!h.at(0.08));
        // A single sample: its own time only.
        ui::FrameHistory one;
        one.push(motionAt(1.0));
        QVERIFY(one.at(1.0));
        QVERIFY(!one.at(1.001));
    }

    void an_invalid_sample_or_a_gap_gives_no_arm_around_it() {
        ui::FrameHistory h;
        // 100 Hz, sample 0.05 invalid, 0.09 missing (one dropped sample is no
        // gap), then nothing from 0.12 to 0.20 (a gap).
        for (int k = 0; k <= 12; ++k) {
            if (k == 9) continue;
            ArmFrame f = motionAt(0.01 * k);
            if (k == 5) f = ArmFrame{.tS = 0.05};
            h.push(f);
        }
        for (int k = 20; k <= 23; ++k) h.push(motionAt(0.01 * k));
        QVERIFY(std::abs(h.periodS() - 0.01) < 1e-12);  // the median spacing
        for (const double t : {0.041, 0.045, 0.05, 0.055, 0.059}) {
            const std::optional<ArmFrame> f = h.at(t);
            QVERIFY(f);
            QVERIFY2(!f->valid, qPrintable(QStringLiteral("an arm at %1 s next to an invalid sample").arg(t)));
            QCOMPARE(f->tS, t);
        }
        for (const double t : {0.039, 0.061, 0.085, 0.095, 0.2, 0.215}) {
            const std::optional<ArmFrame> f = h.at(t);
            QVERIFY(f && f->valid);
            QVERIFY2(frameDistance(*f, motionAt(t)) < 1e-9, qPrintable(QString::number(t)));
        }
        for (const double t : {0.121, 0.15, 0.199}) {
            const std::optional<ArmFrame> f = h.at(t);
            QVERIFY(f);
            QVERIFY2(!f->valid, qPrintable(QStringLiteral("an arm interpolated across the gap at %1 s").arg(t)));
        }
    }

    void the_playout_clock_runs_evenly_behind_a_bursty_source() {
        // The newest sample: the 100 Hz grid up to the last burst (every 30 ms),
        // 150 ms behind the clock (the reconstruction's look-ahead).
        ui::PlayoutClock p;
        std::vector<double> shown;
        std::vector<double> newestAt;
        double maxLagLastSecondS = 0.0;  // the saw-tooth's top, as the ticks see it
        for (int k = 1; k <= 600; ++k) {
            const double c = k * kTickS;
            const double lastBurst = std::floor(c / kBurstS + 1e-9) * kBurstS;
            const double newest = std::floor((lastBurst - 0.15) / 0.01 + 1e-9) * 0.01;
            if (k > 540) maxLagLastSecondS = std::max(maxLagLastSecondS, c - newest);
            if (const std::optional<double> d = p.tick(c, newest)) {
                shown.push_back(*d);
                newestAt.push_back(newest);
            } else {
                QVERIFY2(c < ui::PlayoutClock::kWarmUpS + 2 * kTickS, qPrintable(QStringLiteral("no display time at %1 s").arg(c)));
            }
        }
        QVERIFY(shown.size() > 580);
        for (std::size_t i = 0; i < shown.size(); ++i) {
            QVERIFY2(shown[i] <= newestAt[i], "the display must stay behind the newest sample (no extrapolation)");
            if (i > 0) QVERIFY2(std::abs(shown[i] - shown[i - 1] - kTickS) < 1e-9, "display times evenly spaced as the ticks");
        }
        // The delay is the saw-tooth's top (the look-ahead, up to a burst
        // period and the 100 Hz grid) and no more.
        QVERIFY2(maxLagLastSecondS > 0.15 + 0.02 && maxLagLastSecondS < 0.15 + 0.03 + 0.01, "the test's saw-tooth");
        QVERIFY2(std::abs(p.delayS() - (maxLagLastSecondS + ui::PlayoutClock::kMarginS)) < 1e-9,
                 qPrintable(QStringLiteral("delay %1 s, largest lag %2 s").arg(p.delayS()).arg(maxLagLastSecondS)));
        // A pause (the clock stands still, nothing arrives): nothing new; then on at the same pace.
        const double c = 600 * kTickS;
        QVERIFY(!p.tick(c, newestAt.back()));
        QVERIFY(!p.tick(c, newestAt.back()));
        const double c1 = 601 * kTickS;
        const std::optional<double> after =
            p.tick(c1, std::floor((std::floor(c1 / kBurstS + 1e-9) * kBurstS - 0.15) / 0.01 + 1e-9) * 0.01);
        QVERIFY(after);
        QVERIFY(std::abs(*after - shown.back() - kTickS) < 1e-9);
        // The clock going back (a new session): a new timeline after a warm-up.
        QVERIFY(!p.tick(1.0, 0.8));
    }

    void the_display_ticks_a_little_faster_than_the_screen() {
        for (const double hz : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), 30.0, 50.0, 59.94, 60.0, 75.0,
                                90.0, 120.0, 144.0, 240.0}) {
            const int ms = ui::LiveFeed::displayIntervalMs(hz);
            const double tickHz = 1000.0 / ms;
            QVERIFY2(tickHz >= 60.0 * 1.05, qPrintable(QStringLiteral("%1 Hz screen: %2 Hz ticks").arg(hz).arg(tickHz)));
            if (hz > 0.0 && hz <= 80.0) QVERIFY2(tickHz >= hz * 1.05, qPrintable(QString::number(hz)));
            QVERIFY2(tickHz <= 91.0, qPrintable(QString::number(hz)));  // software rendering's budget
        }
    }

    void every_display_tick_shows_the_patients_pose_at_the_frames_time() {
        const core::sim::SimulationOutput& sim = patient();
        const double pauseAtS = sim.session.meta.referencePose.tEndS + 3.0;
        const PlayedSession s = play(sim.session, pauseAtS);
        QVERIFY(s.frames.size() > 200);
        // One frame per tick from the first frame (after the reference pose and
        // the playout's warm-up) while the source streams, except while the clock stood still.
        int pauseTicks = 0, missed = 0;
        std::size_t streamingTicks = 0;
        for (std::size_t i = s.firstFrameTick; i < s.ticks.size(); ++i) {
            const Tick& t = s.ticks[i];
            if (i > 0 && t.clockS == s.ticks[i - 1].clockS) {
                QCOMPARE(t.frames, 0);  // paused: nothing new to show
                ++pauseTicks;
                continue;
            }
            if (t.clockS > s.lastSampleS) break;
            ++streamingTicks;
            if (t.frames != 1) ++missed;
            QVERIFY2(t.frames <= 1, "at most one frame per tick");
        }
        qInfo("%zu frames from %llu reconstructed samples; %zu streaming ticks, %d without a frame, %d paused",
              s.frames.size(), static_cast<unsigned long long>(s.outputs), streamingTicks, missed, pauseTicks);
        QCOMPARE(pauseTicks, kPauseTicks);
        QCOMPARE(missed, 0);
        QVERIFY(streamingTicks > 300);
        // Strictly increasing, evenly spaced frame times: the clock's tick,
        // the pause aside; where the playout's delay adapts to the source, at
        // most its slew (10 %) off.
        int uneven = 0;
        for (std::size_t i = 1; i < s.frames.size(); ++i) {
            const double dt = s.frames[i].tS - s.frames[i - 1].tS;
            QVERIFY2(std::abs(dt - kTickS) <= ui::PlayoutClock::kSlew * kTickS + 1e-9,
                     qPrintable(QStringLiteral("frame %1 at %2 s: %3 ms after the previous").arg(i).arg(s.frames[i].tS).arg(dt * 1e3)));
            if (std::abs(dt - kTickS) > 1e-9) ++uneven;
        }
        qInfo("%d of %zu frame spacings not exactly the tick", uneven, s.frames.size() - 1);
        QVERIFY2(uneven <= static_cast<int>(s.frames.size()) / 50, "the display time must run at the clock's pace");
        // Each frame is the patient at the frame's time: the handle (the robot's
        // own position, exact in the simulation) best matches the truth at
        // exactly the frame's time, not at a time a sample period or a burst off.
        std::vector<const ArmFrame*> valid;
        for (const ArmFrame& f : s.frames) {
            if (f.valid) valid.push_back(&f);
        }
        QVERIFY(valid.size() > 300);
        const auto handleRms = [&](double shiftS) {
            double sq = 0.0;
            std::size_t n = 0;
            for (const ArmFrame* f : valid) {
                if (const auto t = test::truthAt(sim.truth, f->tS + shiftS)) {
                    sq += (f->handle_r - t->hand_r).squaredNorm();
                    ++n;
                }
            }
            return std::sqrt(sq / static_cast<double>(std::max<std::size_t>(n, 1)));
        };
        double bestShift = 0.0, best = handleRms(0.0);
        for (double d = -0.05; d <= 0.05 + 1e-12; d += 0.001) {
            if (const double e = handleRms(d); e < best) best = e, bestShift = d;
        }
        qInfo("handle vs truth RMS %.3f mm at the frame's time (best match %.0f ms off: %.3f mm); "
              "10 ms off: %.3f mm",
              handleRms(0.0) * 1e3, bestShift * 1e3, best * 1e3, handleRms(0.01) * 1e3);
        QVERIFY2(std::abs(bestShift) <= 0.001, "the poses shown are not the patient's at the frames' times");
        QVERIFY2(handleRms(0.0) < 0.5e-3, "the handle shown is not where the robot was");
        // And the whole arm (the reconstruction's own error, as the window's tests bound it).
        double shoulder = 0.0, elbow = 0.0, wrist = 0.0, qSq = 0.0;
        std::size_t n = 0;
        for (const ArmFrame* f : valid) {
            const auto t = test::truthAt(sim.truth, f->tS);
            if (!t) continue;
            shoulder += (f->shoulder_r - t->shoulder_r).squaredNorm();
            elbow += (f->elbow_r - t->elbow_r).squaredNorm();
            wrist += (f->wrist_r - t->wrist_r).squaredNorm();
            qSq += (f->qRad - t->qRad).squaredNorm() / core::kArmDof;
            ++n;
        }
        const double k = 1.0 / static_cast<double>(std::max<std::size_t>(n, 1));
        qInfo("arm vs truth RMS over %zu frames: shoulder %.1f mm, elbow %.1f mm, wrist %.1f mm, joints %.2f deg", n,
              std::sqrt(shoulder * k) * 1e3, std::sqrt(elbow * k) * 1e3, std::sqrt(wrist * k) * 1e3,
              std::sqrt(qSq * k) * 180.0 / std::numbers::pi);
        QVERIFY(std::sqrt(shoulder * k) < 0.008);
        QVERIFY(std::sqrt(elbow * k) < 0.005);
        QVERIFY(std::sqrt(wrist * k) < 0.005);
        // Distinct poses: wherever the patient's hand moved between two frames,
        // the shown one moved too (a repeated frame would stand still).
        int stuck = 0, moving = 0;
        for (std::size_t i = 1; i < valid.size(); ++i) {
            const auto t0 = test::truthAt(sim.truth, valid[i - 1]->tS);
            const auto t1 = test::truthAt(sim.truth, valid[i]->tS);
            if (!t0 || !t1 || (t1->hand_r - t0->hand_r).norm() < 1e-4) continue;
            ++moving;
            if ((valid[i]->handle_r - valid[i - 1]->handle_r).norm() < 1e-6) ++stuck;
        }
        QVERIFY(moving > 150);
        QCOMPARE(stuck, 0);
    }

    void a_gap_in_the_stream_shows_no_arm_across_it() {
        const core::sim::SimulationOutput& sim = patient();
        const double from = sim.session.meta.referencePose.tEndS + 2.0;
        const double to = from + 0.2;
        const PlayedSession s = play(sim.session, to + 3.0, from, to);
        int inside = 0, validBefore = 0, validAfter = 0;
        for (const ArmFrame& f : s.frames) {
            // Samples are at most one period (10 ms) from either end of the gap.
            if (f.tS > from + 0.001 && f.tS < to - 0.011) {
                ++inside;
                QVERIFY2(!f.valid, qPrintable(QStringLiteral("an arm at %1 s, inside the gap").arg(f.tS)));
            } else if (f.tS < from - 0.011 && f.tS > from - 1.0) {
                validBefore += f.valid ? 1 : 0;
            } else if (f.tS > to && f.tS < to + 1.0) {
                validAfter += f.valid ? 1 : 0;
            }
        }
        qInfo("gap of %.0f ms: %d frames inside it, %d valid in the second before, %d in the second after", (to - from) * 1e3,
              inside, validBefore, validAfter);
        QVERIFY2(validBefore > 50 && validAfter > 40, "the arm must be shown on both sides of the gap");
        // Frames go on through the gap (invalid) or stop; they never run backwards.
        for (std::size_t i = 1; i < s.frames.size(); ++i) QVERIFY(s.frames[i].tS > s.frames[i - 1].tS);
    }
};

ARMREHAB_WIDGET_QTEST_MAIN(LiveFeedTest)
#include "live_feed_test.moc"
