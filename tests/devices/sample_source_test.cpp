// SPDX-License-Identifier: GPL-3.0-or-later
// Sources behind one interface (issue 4, item 4): session replay pacing,
// pause/resume, seek, and the virtual patient in real time.

#include "devices/sources/session_replay_source.h"
#include "devices/sources/virtual_patient_source.h"

#include "core/session/session_io.h"
#include "wait_for.h"

#include <gtest/gtest.h>

#include <QTemporaryDir>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

namespace armrehab::devices {
namespace {

enum class Stream { Robot, Acc, Marg };

struct Emitted {
    Stream stream;
    double t;
    double tag;  ///< a payload value tied to the sample's index, to check identity
};

/// A 10 s synthetic session with three streams at different, non-commensurate
/// rates and offsets; each sample carries its index in a payload field.
core::SessionData syntheticSession() {
    core::SessionData s;
    s.meta.upperArmLengthM = 0.301;
    for (int i = 0; i < 250; ++i) {  // 25 Hz from 0.013 s
        core::RobotSample r;
        r.t = 0.013 + 0.04 * i;
        r.p_r_ee.x() = i;
        s.robot.push_back(r);
    }
    for (int i = 0; i < 1024; ++i) {  // 102.4 Hz from 0
        core::AccSample a;
        a.t = i / 102.4;
        a.accMPerS2.x() = i;
        s.armAcc.push_back(a);
    }
    for (int i = 0; i < 500; ++i) {  // 50 Hz from 0.005 s
        core::MargSample m;
        m.t = 0.005 + 0.02 * i;
        m.gyrRadPerS.x() = i;
        s.shoulderMarg.push_back(m);
    }
    return s;
}

/// Counts emissions of a no-argument signal (QSignalSpy needs Qt Test).
struct Counter {
    int n = 0;
    [[nodiscard]] int count() const { return n; }
};
template <typename Signal>
void countInto(SampleSource& src, Signal signal, Counter& c) {
    QObject::connect(&src, signal, [&c] { ++c.n; });
}

/// Connects a recorder of every emitted sample.
void record(SampleSource& src, std::vector<Emitted>& out) {
    QObject::connect(&src, &SampleSource::robotSample, [&out](const core::RobotSample& r) {
        out.push_back({Stream::Robot, r.t, r.p_r_ee.x()});
    });
    QObject::connect(&src, &SampleSource::armAccSample, [&out](const core::AccSample& a) {
        out.push_back({Stream::Acc, a.t, a.accMPerS2.x()});
    });
    QObject::connect(&src, &SampleSource::shoulderMargSample, [&out](const core::MargSample& m) {
        out.push_back({Stream::Marg, m.t, m.gyrRadPerS.x()});
    });
}

/// Checks that the emitted samples of one stream are exactly `expected`
/// (times and payload index), in order.
template <typename Sample, typename Tag>
void expectStreamExactly(const std::vector<Emitted>& got, Stream stream, const std::vector<Sample>& expected,
                         std::size_t firstIndex, Tag tagOf) {
    std::vector<Emitted> mine;
    for (const auto& e : got) {
        if (e.stream == stream) mine.push_back(e);
    }
    ASSERT_EQ(mine.size(), expected.size() - firstIndex);
    for (std::size_t k = 0; k < mine.size(); ++k) {
        EXPECT_EQ(mine[k].t, expected[firstIndex + k].t);
        EXPECT_EQ(mine[k].tag, tagOf(expected[firstIndex + k]));
    }
}

void expectCompleteFrom(const std::vector<Emitted>& got, const core::SessionData& s, std::size_t iR,
                        std::size_t iA, std::size_t iM) {
    expectStreamExactly(got, Stream::Robot, s.robot, iR, [](const core::RobotSample& r) { return r.p_r_ee.x(); });
    expectStreamExactly(got, Stream::Acc, s.armAcc, iA, [](const core::AccSample& a) { return a.accMPerS2.x(); });
    expectStreamExactly(got, Stream::Marg, s.shoulderMarg, iM,
                        [](const core::MargSample& m) { return m.gyrRadPerS.x(); });
}

void expectNondecreasing(const std::vector<Emitted>& got) {
    for (std::size_t k = 1; k < got.size(); ++k) {
        ASSERT_LE(got[k - 1].t, got[k].t) << "at emission " << k;
    }
}

TEST(SessionReplaySource, EmitsEverySampleOnceInTimeOrder) {
    const core::SessionData s = syntheticSession();
    SessionReplaySource src(s);
    src.setSpeed(50.0);
    std::vector<Emitted> got;
    record(src, got);
    Counter started;
    countInto(src, &SampleSource::started, started);
    Counter finished;
    countInto(src, &SampleSource::finished, finished);
    src.start();
    EXPECT_EQ(started.count(), 1);
    ASSERT_TRUE(test::waitFor([&] { return finished.count() > 0; }, 30000));
    EXPECT_EQ(finished.count(), 1);
    EXPECT_FALSE(src.isRunning());
    expectNondecreasing(got);
    expectCompleteFrom(got, s, 0, 0, 0);
    ASSERT_TRUE(src.meta().has_value());
    EXPECT_EQ(src.meta()->upperArmLengthM, 0.301);
}

TEST(SessionReplaySource, PauseStopsEmissionAndResumeContinues) {
    const core::SessionData s = syntheticSession();
    SessionReplaySource src(s);
    src.setSpeed(5.0);  // 10 s in 2 s of wall time: long enough to pause midway
    std::vector<Emitted> got;
    record(src, got);
    Counter finished;
    countInto(src, &SampleSource::finished, finished);
    src.start();
    ASSERT_TRUE(test::waitFor([&] { return got.size() > 50; }, 30000));
    src.pause();
    EXPECT_TRUE(src.isPaused());
    const std::size_t atPause = got.size();
    const double posAtPause = src.positionS();
    // Run the event loop for a while: nothing may arrive, the position holds.
    test::waitFor([] { return false; }, 300);
    EXPECT_EQ(got.size(), atPause);
    EXPECT_EQ(src.positionS(), posAtPause);
    EXPECT_EQ(finished.count(), 0);
    src.setSpeed(100.0);
    src.resume();
    ASSERT_TRUE(test::waitFor([&] { return finished.count() > 0; }, 30000));
    EXPECT_GT(got.size(), atPause);
    expectNondecreasing(got);
    expectCompleteFrom(got, s, 0, 0, 0);
}

TEST(SessionReplaySource, SeekSkipsEarlierSamples) {
    const core::SessionData s = syntheticSession();
    SessionReplaySource src(s);
    src.setSpeed(50.0);
    std::vector<Emitted> got;
    record(src, got);
    Counter finished;
    countInto(src, &SampleSource::finished, finished);
    src.start();
    src.pause();  // nothing emitted yet: start() only arms the timer
    ASSERT_TRUE(got.empty());
    const double tSeek = 6.0;
    src.seek(tSeek);
    src.resume();
    ASSERT_TRUE(test::waitFor([&] { return finished.count() > 0; }, 30000));
    ASSERT_FALSE(got.empty());
    for (const auto& e : got) EXPECT_GE(e.t, tSeek);
    // The first sample at or after tSeek of every stream, found independently.
    auto firstIdx = [tSeek](const auto& v) {
        std::size_t i = 0;
        while (i < v.size() && v[i].t < tSeek) ++i;
        return i;
    };
    expectNondecreasing(got);
    expectCompleteFrom(got, s, firstIdx(s.robot), firstIdx(s.armAcc), firstIdx(s.shoulderMarg));
}

TEST(SessionReplaySource, ReplaysASessionFolder) {
    core::SessionData s = syntheticSession();
    s.meta.margDock = {0.0, 1.0};
    s.meta.referencePose = {1.0, 2.0};
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    core::writeSession(dir.path().toStdString(), s, core::SessionWriteOptions{-1});
    std::unique_ptr<SessionReplaySource> src(SessionReplaySource::fromFolder(dir.path().toStdString()));
    src->setSpeed(100.0);
    std::vector<Emitted> got;
    record(*src, got);
    Counter finished;
    countInto(*src, &SampleSource::finished, finished);
    src->start();
    ASSERT_TRUE(test::waitFor([&] { return finished.count() > 0; }, 30000));
    expectNondecreasing(got);
    expectCompleteFrom(got, s, 0, 0, 0);
}

TEST(SessionReplaySource, SamplesCrossQueuedConnections) {
    // Queued delivery copies the arguments through QMetaType: the payload
    // must survive intact.
    const core::SessionData s = syntheticSession();
    SessionReplaySource src(s);
    src.setSpeed(100.0);
    QObject receiver;
    std::vector<core::MargSample> got;
    QObject::connect(&src, &SampleSource::shoulderMargSample, &receiver,
                     [&got](const core::MargSample& m) { got.push_back(m); }, Qt::QueuedConnection);
    src.start();
    ASSERT_TRUE(test::waitFor([&] { return got.size() == s.shoulderMarg.size(); }, 30000));
    for (std::size_t i = 0; i < got.size(); ++i) {
        EXPECT_EQ(got[i].t, s.shoulderMarg[i].t);
        EXPECT_EQ(got[i].gyrRadPerS, s.shoulderMarg[i].gyrRadPerS);
    }
}

TEST(SessionReplaySource, RejectsNonPositiveSpeed) {
    SessionReplaySource src(syntheticSession());
    EXPECT_THROW(src.setSpeed(0.0), std::invalid_argument);
    EXPECT_THROW(src.setSpeed(-1.0), std::invalid_argument);
    EXPECT_THROW(src.setSpeed(std::nan("")), std::invalid_argument);
    EXPECT_EQ(src.speed(), 1.0);
}

TEST(SessionReplaySource, EmptySessionFinishesAtOnce) {
    SessionReplaySource src(core::SessionData{});
    Counter finished;
    countInto(src, &SampleSource::finished, finished);
    src.start();
    EXPECT_EQ(finished.count(), 1);
}

TEST(VirtualPatientSource, EmitsIncreasingSamplesWithScenarioMeta) {
    core::sim::Scenario scenario;
    scenario.upperArmLengthM = 0.29;
    scenario.forearmLengthM = 0.27;
    VirtualPatientSource src(scenario);
    src.replay().setSpeed(200.0);
    EXPECT_FALSE(src.meta().has_value());
    std::vector<Emitted> got;
    record(src, got);
    Counter errors;
    QString lastError;
    QObject::connect(&src, &SampleSource::error, [&](const QString& m) {
        ++errors.n;
        lastError = m;
    });
    Counter started;
    countInto(src, &SampleSource::started, started);
    src.start();
    auto count = [&got](Stream st) {
        return std::count_if(got.begin(), got.end(), [st](const Emitted& e) { return e.stream == st; });
    };
    ASSERT_TRUE(test::waitFor(
        [&] { return errors.count() > 0 || (count(Stream::Robot) > 20 && count(Stream::Acc) > 20 &&
                                             count(Stream::Marg) > 20); },
        60000));
    ASSERT_EQ(errors.count(), 0) << lastError.toStdString();
    src.stop();
    EXPECT_EQ(started.count(), 1);
    expectNondecreasing(got);
    for (Stream st : {Stream::Robot, Stream::Acc, Stream::Marg}) {
        double last = -1e300;
        for (const auto& e : got) {
            if (e.stream != st) continue;
            EXPECT_GT(e.t, last);
            last = e.t;
        }
    }
    ASSERT_TRUE(src.meta().has_value());
    EXPECT_EQ(src.meta()->upperArmLengthM, 0.29);
    EXPECT_EQ(src.meta()->forearmLengthM, 0.27);
    EXPECT_EQ(src.meta()->side, scenario.side);
    // After stop() nothing more arrives.
    const std::size_t atStop = got.size();
    test::waitFor([] { return false; }, 100);
    EXPECT_EQ(got.size(), atStop);
}

}  // namespace
}  // namespace armrehab::devices
