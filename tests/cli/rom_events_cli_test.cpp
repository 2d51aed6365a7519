// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-cli rom with the session's events.csv, as a process
// (../shared/spec/session-format.md, "events.csv": "when the file is
// present, segmentation uses these events"): on a simulated session whose
// events mark only 4 of its 6 movements, rom reports the events' 4 — their
// times, their targets' directions — where the hand path finds 6, with the
// per-movement ROM and compensation of the application's whole-track
// analysis with events (core::analyseExerciseWithEvents); the JSON says
// which segmentation it used. A malformed events.csv (header, t going back,
// a target the roulette does not have, a truncated last line) is refused
// with the file, the line and "expected …, got …", before any output.
#include "cli_runner.h"

#include "core/analysis/event_segmentation.h"
#include "core/io/json.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/session/session_events.h"
#include "core/session/session_io.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace armrehab::test {
namespace {

/// Shortest text that reads back to the same double.
std::string exact(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

/// A 6-movement simulated session written twice: with an events.csv marking
/// movements 1, 3, 4 and 6 of the simulation (2 and 5 left out; the rows of
/// a kind of a newer writer ignored), and without one.
struct EventsSession {
    QTemporaryDir tmp;
    core::sim::SimulationOutput sim;
    std::string withEvents, withoutEvents;
    std::vector<std::size_t> marked;  ///< 0-based simulated movements the events mark
    std::vector<double> shownS, deliveredS;
    std::string eventsText;
};

const EventsSession& session() {
    static const std::unique_ptr<EventsSession> s = [] {
        auto out = std::make_unique<EventsSession>();
        out->sim = core::sim::simulate(core::sim::parseScenario(core::io::parseJson(R"({
          "seed": 17,
          "timeline": { "dock_s": 2, "carry_s": 3, "settle_s": 1, "reference_s": 2 },
          "exercise": { "movements": 6, "targets": 8, "tail_s": 0.5 },
          "trunk": { "translation_peak_m": 0.12, "lean_peak_deg": 5.0 },
          "arm_acc": { "noise_mps2": 0.02 },
          "shoulder_marg": { "gyr_noise_radps": 0.002, "mag_noise_uT": 0.3 }
        })", "rom_events.json")));
        out->withEvents = out->tmp.filePath(QStringLiteral("with")).toStdString();
        out->withoutEvents = out->tmp.filePath(QStringLiteral("without")).toStdString();
        core::writeSession(out->withEvents, out->sim.session);
        core::writeSession(out->withoutEvents, out->sim.session);
        out->marked = {0, 2, 3, 5};
        std::string text = "t,kind,target,trial\n";
        const auto row = [&](double t, const char* kind, int target) {
            text += exact(t) + "," + kind + "," + std::to_string(target) + ",1\n";
        };
        row(out->sim.movements.front().tStartS - 0.5, "trial_start", -1);
        for (const std::size_t m : out->marked) {
            const auto& mv = out->sim.movements[m];
            const double shown = mv.tStartS - 0.1, delivered = mv.tAtCenterS + 0.05;
            out->shownS.push_back(shown);
            out->deliveredS.push_back(delivered);
            row(shown, "target_shown", mv.target);
            row(mv.tAtTargetS, "target_reached", mv.target);
            row(mv.tAtTargetS + 0.01, "hint_flashed", mv.target);  // a newer writer's kind: ignored
            row(mv.tLeaveTargetS, "target_picked", mv.target);
            row(delivered, "target_delivered", mv.target);
        }
        row(out->sim.movements.back().tEndS, "trial_end", -1);
        out->eventsText = text;
        std::ofstream(std::filesystem::path(out->withEvents) / "events.csv") << text;
        return out;
    }();
    return *s;
}

void expectNumber(const core::io::JsonValue& v, double expected, const std::string& what) {
    if (std::isnan(expected)) {
        EXPECT_TRUE(v.isNull()) << what;
    } else {
        EXPECT_EQ(v.asNumber(), expected) << what;
    }
}

void expectJoints(const core::io::JsonValue& j, const std::array<core::JointRange, core::kArmDof>& r,
                  const std::string& what) {
    for (int i = 0; i < core::kArmDof; ++i) {
        const core::io::JsonValue& q = j.at("q" + std::to_string(i + 1));
        expectNumber(q.at("min"), r[static_cast<std::size_t>(i)].minRad, what + " q" + std::to_string(i + 1) + " min");
        expectNumber(q.at("max"), r[static_cast<std::size_t>(i)].maxRad, what + " q" + std::to_string(i + 1) + " max");
    }
}

core::io::JsonValue rom(const std::string& dir) {
    const CliResult r = runCli({QStringLiteral("rom"), QString::fromStdString(dir)});
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    return core::io::parseJson(r.out.toStdString(), "rom");
}

double wrapped(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

TEST(RomEventsCli, without_events_the_hand_path_finds_every_movement) {
    const EventsSession& s = session();
    const core::io::JsonValue doc = rom(s.withoutEvents);
    EXPECT_EQ(doc.at("movements").asNumber(), 6.0);
    EXPECT_EQ(doc.at("quality").at("segmentation").at("method").asString(), "path");
}

TEST(RomEventsCli, with_events_rom_reports_the_events_movements) {
    const EventsSession& s = session();
    const core::io::JsonValue doc = rom(s.withEvents);
    const core::io::JsonValue& seg = doc.at("quality").at("segmentation");
    EXPECT_EQ(seg.at("method").asString(), "events");
    EXPECT_EQ(seg.at("event_movements").asNumber(), 4.0);
    EXPECT_EQ(seg.at("ignored_rows").asNumber(), 4.0);

    // The events' movements, not the path's: 4, spanning the events' times,
    // each farthest towards the target the events name (the simulator's truth).
    ASSERT_EQ(doc.at("movements").asNumber(), 4.0);
    const core::io::JsonValue& per = doc.at("per_movement");
    ASSERT_EQ(per.size(), 4U);
    const Eigen::Vector3d centre = s.sim.session.meta.exercise->center_r;
    for (std::size_t k = 0; k < 4; ++k) {
        const std::string what = "movement " + std::to_string(k + 1);
        EXPECT_EQ(per.at(k).at("start").asNumber(), s.shownS[k]) << what;
        EXPECT_EQ(per.at(k).at("end").asNumber(), s.deliveredS[k]) << what;
        const Eigen::Vector3d toTarget = s.sim.movements[s.marked[k]].target_r - centre;
        const double expected = std::atan2(toTarget.y(), toTarget.x());
        EXPECT_LT(std::abs(wrapped(per.at(k).at("direction").asNumber() - expected)), 0.15) << what;
    }

    // The per-movement ROM and the compensation attribution are the
    // application's (the whole-track analysis with the same events), exactly.
    const core::SessionData data = core::readSession(s.withEvents);
    const core::ReconstructionResult rec = core::reconstructSession(data);
    const auto events = core::readSessionEvents(s.withEvents);
    ASSERT_TRUE(events.has_value());
    const core::ExerciseResult ex = core::analyseExerciseWithEvents(
        core::toTrack(rec), rec.calibration.p_s_ref_r, core::rouletteLayout(data.meta), events->events);
    ASSERT_EQ(ex.movements.size(), 4U);
    expectJoints(doc.at("joints"), ex.joints, "exercise");
    for (std::size_t m = 0; m < 4; ++m) {
        const std::string what = "movement " + std::to_string(m + 1);
        expectNumber(per.at(m).at("direction"), ex.movements[m].movement.directionRad, what + " direction");
        expectJoints(per.at(m).at("joints"), ex.movements[m].joints, what);
        expectNumber(per.at(m).at("max_shoulder_displacement"), ex.movements[m].maxShoulderDisplacementM,
                     what + " displacement");
    }
    const core::io::JsonValue& comp = doc.at("compensation_events");
    ASSERT_GE(ex.compensationEvents.size(), 1U) << "the trunk's 12 cm should raise an event";
    ASSERT_EQ(comp.size(), ex.compensationEvents.size());
    for (std::size_t e = 0; e < comp.size(); ++e) {
        EXPECT_EQ(comp.at(e).at("movement").asNumber(), static_cast<double>(ex.compensationEvents[e].movement + 1));
        expectNumber(comp.at(e).at("start"), ex.compensationEvents[e].startS, "event start");
        expectNumber(comp.at(e).at("fraction_above"), ex.compensationEvents[e].fractionAbove, "event fraction");
    }
}

/// rom on a copy of the session whose events.csv is `text`: refused, the
/// message names events.csv and `line`, and holds `problem` (what was
/// expected and what the file has).
void expectRefused(const std::string& text, std::size_t line, const std::string& problem) {
    const EventsSession& s = session();
    QTemporaryDir tmp;
    const std::filesystem::path dir = tmp.filePath(QStringLiteral("s")).toStdString();
    core::writeSession(dir, s.sim.session);
    std::ofstream(dir / "events.csv") << text;
    const CliResult r = runCli({QStringLiteral("rom"), QString::fromStdString(dir.string())});
    const std::string err = r.err.toStdString();
    EXPECT_EQ(r.exitCode, 1) << err;
    EXPECT_TRUE(r.out.isEmpty()) << "no JSON for a refused session";
    EXPECT_NE(err.find((dir / "events.csv").string() + ":" + std::to_string(line) + ": "), std::string::npos)
        << err;
    EXPECT_NE(err.find(problem), std::string::npos) << err;
}

TEST(RomEventsCli, a_malformed_events_file_is_refused_naming_the_file_and_the_line) {
    const std::string good = session().eventsText;
    const std::size_t lines = static_cast<std::size_t>(std::count(good.begin(), good.end(), '\n'));
    // A bad header.
    expectRefused("time,kind,target,trial" + good.substr(good.find('\n')), 1,
                  "expected header t,kind,target,trial, got 'time,kind,target,trial'");
    // t going back on the 4th line (target_shown after its target_reached).
    {
        std::vector<std::string> rows;
        for (std::size_t a = 0, b; (b = good.find('\n', a)) != std::string::npos; a = b + 1) {
            rows.push_back(good.substr(a, b - a));
        }
        std::swap(rows[2], rows[3]);
        std::string text;
        for (const auto& r : rows) text += r + "\n";
        expectRefused(text, 4, "expected t non-decreasing (≥ ");
    }
    // A target the roulette (8 targets) does not have, on the last line.
    expectRefused(good + "99,target_shown,8,1\n", lines + 1,
                  "expected a target index from -1 to 7 (meta.json's exercise has 8 targets), got 8");
    // A last line cut short by a crash.
    expectRefused(good + "99.5,target_deliv", lines + 1, "expected 4 fields, got 2");
}

}  // namespace
}  // namespace armrehab::test
