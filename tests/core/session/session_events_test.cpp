// SPDX-License-Identifier: GPL-3.0-or-later
// events.csv reader and writer, checked against the contract's own text
// (../shared/spec/session-format.md, section "events.csv").
#include "core/session/session_events.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <unistd.h>

namespace armrehab::core {
namespace {

namespace fs = std::filesystem;

std::string readAll(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

/// The events.csv section of the contract.
std::string specSection() {
    const std::string spec = readAll(fs::path(ARMREHAB_SHARED_DIR) / "spec" / "session-format.md");
    const auto start = spec.find("## events.csv");
    EXPECT_NE(start, std::string::npos) << "the contract has no events.csv section";
    const auto end = spec.find("\n## ", start + 1);
    return spec.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

/// Kind names as the contract lists them: the backquoted words of the
/// "`kind`: one of ..." item, up to the semicolon before "unknown kinds".
std::vector<std::string> specKinds() {
    const std::string section = specSection();
    const auto from = section.find("`kind`: one of");
    const auto to = section.find(';', from);  // "...`calibration_end`; unknown kinds ..."
    EXPECT_NE(from, std::string::npos);
    const std::string list = section.substr(from, to - from);
    std::vector<std::string> kinds;
    const std::regex word("`([a-z_]+)`");
    for (auto it = std::sregex_iterator(list.begin(), list.end(), word); it != std::sregex_iterator(); ++it) {
        if ((*it)[1] != "kind") kinds.push_back((*it)[1]);
    }
    return kinds;
}

std::string errorOf(const std::string& text) {
    try {
        (void)parseEventsCsv(text, "events.csv");
    } catch (const io::FileFormatError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(SessionEvents, EveryKindOfTheContractHasItsName) {
    const std::vector<std::string> kinds = specKinds();
    ASSERT_EQ(kinds.size(), 11u) << "the contract lists 11 kinds";
    for (const std::string& k : kinds) {
        const auto kind = parseEventKind(k);
        ASSERT_TRUE(kind.has_value()) << "contract kind '" << k << "' is not known";
        EXPECT_EQ(eventKindName(*kind), k);
    }
    EXPECT_FALSE(parseEventKind("Target_Shown").has_value()) << "names are case-sensitive";
}

TEST(SessionEvents, HeaderOfTheContractReads) {
    // The header line shown in the contract's code block.
    const std::string section = specSection();
    std::smatch m;
    ASSERT_TRUE(std::regex_search(section, m, std::regex("```\\n([^\\n]+)\\n```")));
    const std::string header = m[1];
    EXPECT_EQ(header, "t,kind,target,trial");
    const auto r = parseEventsCsv(header + "\n17.5,target_shown,3,1\n19.25,target_delivered,3,1\n", "events.csv");
    ASSERT_EQ(r.events.size(), 2u);
    EXPECT_EQ(r.events[0], (SessionEvent{17.5, SessionEventKind::TargetShown, 3, 1}));
    EXPECT_EQ(r.events[1], (SessionEvent{19.25, SessionEventKind::TargetDelivered, 3, 1}));
}

TEST(SessionEvents, UnknownKindsAreIgnoredAndExtraColumnsToo) {
    const auto r = parseEventsCsv(
        "trial,target,kind,t,note\n"
        "1,-1,trial_start,17,x\n"
        "1,0,robot_wave,16,whatever\n"  // unknown kind: ignored, its t not checked
        "1,0,target_shown,17.0,y\n"
        "2,-1,calibration_end,18,\n",
        "events.csv");
    ASSERT_EQ(r.events.size(), 3u);
    EXPECT_EQ(r.ignoredRows, 1u);
    EXPECT_EQ(r.events[0], (SessionEvent{17.0, SessionEventKind::TrialStart, -1, 1}));
    EXPECT_EQ(r.events[1], (SessionEvent{17.0, SessionEventKind::TargetShown, 0, 1})) << "equal t is non-decreasing";
    EXPECT_EQ(r.events[2], (SessionEvent{18.0, SessionEventKind::CalibrationEnd, -1, 2}));
}

TEST(SessionEvents, HeaderOnlyIsAnEmptyListCrLfAndBomAccepted) {
    EXPECT_TRUE(parseEventsCsv("t,kind,target,trial\n", "e").events.empty());
    const auto r = parseEventsCsv("\xEF\xBB\xBFt,kind,target,trial\r\n1.5,trial_end,-1,3\r\n\r\n", "e");
    ASSERT_EQ(r.events.size(), 1u);
    EXPECT_EQ(r.events[0], (SessionEvent{1.5, SessionEventKind::TrialEnd, -1, 3}));
}

TEST(SessionEvents, MalformedInputNamesFileLineAndProblem) {
    EXPECT_EQ(errorOf(""), "events.csv:1: expected a header line, got an empty file");
    EXPECT_EQ(errorOf("t,kind,target\n1,trial_end,-1\n"),
              "events.csv:1: missing column 'trial' (expected header t,kind,target,trial, got 't,kind,target')");
    EXPECT_EQ(errorOf("t,kind,target,trial,t\n"), "events.csv:1: expected column 't' once, got it more than once in the header");
    EXPECT_EQ(errorOf("t,kind,target,trial\n1,trial_start,-1,1\n2,target_shown,4\n"),
              "events.csv:3: expected 4 fields, got 3");
    EXPECT_EQ(errorOf("t,kind,target,trial\n2,trial_start,-1,1\n1.5,target_shown,4,1\n"),
              "events.csv:3: expected t non-decreasing (≥ 2 s), got 1.5 s");
    EXPECT_EQ(errorOf("t,kind,target,trial\nabc,trial_start,-1,1\n"),
              "events.csv:2: expected a finite time t in seconds, got 'abc'");
    EXPECT_EQ(errorOf("t,kind,target,trial\ninf,trial_start,-1,1\n"),
              "events.csv:2: expected a finite time t in seconds, got 'inf'");
    EXPECT_EQ(errorOf("t,kind,target,trial\n1,target_shown,-2,1\n"),
              "events.csv:2: expected a target index ≥ -1 (integer), got '-2'");
    EXPECT_EQ(errorOf("t,kind,target,trial\n1,target_shown,2.5,1\n"),
              "events.csv:2: expected a target index ≥ -1 (integer), got '2.5'");
    EXPECT_EQ(errorOf("t,kind,target,trial\n1,target_shown,2,0\n"),
              "events.csv:2: expected a trial index ≥ 1 (integer), got '0'");
    EXPECT_EQ(errorOf("t,kind,target,trial\n1,target_shown,2,1\n\n2,target_shown,2,1\n"),
              "events.csv:3: expected an event row, got an empty line");
}

class EventsDir : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() / ("armrehab_events_" + std::to_string(::getpid()) + "_" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }
    fs::path m_dir;
};

TEST_F(EventsDir, WriterOutputIsTheContractFormatAndReadsBackExactly) {
    const std::vector<SessionEvent> events{
        {17.0, SessionEventKind::TrialStart, -1, 1},
        {17.0, SessionEventKind::TargetShown, 0, 1},
        {18.123456789012345, SessionEventKind::TargetReached, 0, 1},
        {18.5, SessionEventKind::TargetPicked, 0, 1},
        {19.75, SessionEventKind::TrialPause, -1, 1},
        {25.0, SessionEventKind::TrialResume, -1, 1},
        {26.1, SessionEventKind::TargetDelivered, 0, 1},
        {30.0, SessionEventKind::TrialAbort, -1, 1},
        {31.0, SessionEventKind::CalibrationStart, -1, 2},
        {36.0, SessionEventKind::CalibrationEnd, -1, 2},
        {40.0, SessionEventKind::TrialEnd, -1, 2},
    };
    writeEventsCsv(m_dir / "events.csv", events);
    const std::string text = readAll(m_dir / "events.csv");
    EXPECT_EQ(text.substr(0, text.find('\n') + 1), "t,kind,target,trial\n");
    EXPECT_NE(text.find("\n17,target_shown,0,1\n"), std::string::npos) << text;
    const auto back = readSessionEvents(m_dir);
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->events, events);
}

TEST_F(EventsDir, FolderWithoutEventsIsAccepted) { EXPECT_FALSE(readSessionEvents(m_dir).has_value()); }

TEST_F(EventsDir, StreamingWriterKeepsEveryAppendedRowAndRefusesTimeGoingBack) {
    const fs::path file = m_dir / "events.csv";
    EventsCsvWriter w(file);
    w.append({1.0, SessionEventKind::TrialStart, -1, 1});
    w.append({2.0, SessionEventKind::TargetShown, 5, 1});
    // Readable while still open (each row flushed): what a crash would leave.
    EXPECT_EQ(readEventsCsv(file).events.size(), 2u);
    try {
        w.append({1.5, SessionEventKind::TargetReached, 5, 1});
        ADD_FAILURE() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("expected t non-decreasing (≥ 2 s), got 1.5 s"), std::string::npos)
            << e.what();
    }
    EXPECT_THROW(w.append({3.0, SessionEventKind::TargetReached, 5, 0}), std::invalid_argument);
    w.close();
    EXPECT_EQ(w.rowsWritten(), 2u);
    EXPECT_EQ(readEventsCsv(file).events.size(), 2u) << "rejected rows were not written";
}

TEST_F(EventsDir, InvalidListWritesNothing) {
    const fs::path file = m_dir / "events.csv";
    EXPECT_THROW(writeEventsCsv(file, {{2.0, SessionEventKind::TrialStart, -1, 1}, {1.0, SessionEventKind::TrialEnd, -1, 1}}),
                 std::invalid_argument);
    EXPECT_FALSE(fs::exists(file));
    EXPECT_THROW(EventsCsvWriter(m_dir / "no" / "such" / "events.csv"), std::runtime_error);
}

TEST_F(EventsDir, MissingFileNamesIt) {
    try {
        (void)readEventsCsv(m_dir / "events.csv");
        ADD_FAILURE() << "expected FileFormatError";
    } catch (const io::FileFormatError& e) {
        EXPECT_NE(std::string(e.what()).find("events.csv"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace armrehab::core
