// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The optional events.csv of a session folder (../shared/spec/session-format.md,
// "events.csv"): what the exercise showed and what the patient did, on the
// session clock.
//
//     t,kind,target,trial
//
// - t: session time in seconds (same clock as the streams), non-decreasing;
// - kind: one of the names of SessionEventKind (eventKindName); rows with an
//   unknown kind are ignored by the reader (the contract lets newer writers
//   add kinds);
// - target: roulette target index (0 = angle 0 of the circle in r, counting
//   counter-clockwise seen from above), or -1 when the event concerns none;
// - trial: index of the trial within the session, from 1.
//
// Reading is strict like the other stream readers (session_io.h): every
// problem throws io::FileFormatError naming the file, the 1-based line and
// the problem ("expected …, got …"). Extra columns are ignored; the four
// columns may appear in any order.

#include "core/io/csv_reader.h"

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace armrehab::core {

/// The event kinds of the contract.
enum class SessionEventKind {
    TrialStart,
    TargetShown,
    TargetReached,
    TargetPicked,
    TargetDelivered,
    TrialPause,
    TrialResume,
    TrialEnd,
    TrialAbort,
    CalibrationStart,
    CalibrationEnd,
};

/// One row of events.csv.
struct SessionEvent {
    double tS = 0.0;                                   ///< session time, s
    SessionEventKind kind = SessionEventKind::TrialStart;
    int target = -1;                                   ///< target index, -1 for none
    int trial = 1;                                     ///< trial index, ≥ 1

    friend bool operator==(const SessionEvent&, const SessionEvent&) = default;
};

/// The contract's name of `kind` ("trial_start", "target_shown", ...).
std::string_view eventKindName(SessionEventKind kind) noexcept;
/// The kind named `name` (exact, case-sensitive), or nullopt for an unknown name.
std::optional<SessionEventKind> parseEventKind(std::string_view name) noexcept;

/// What the reader saw besides the events.
struct EventsReadResult {
    std::vector<SessionEvent> events;
    std::vector<std::size_t> lines;  ///< 1-based line of each event in the file (for later checks' messages)
    std::size_t ignoredRows = 0;  ///< rows with an unknown kind (skipped, not checked further)
};

/// Parses events.csv text. `fileName` is used in messages only.
/// Checks: header with t, kind, target, trial (once each); every row has as
/// many fields as the header; t a finite number, non-decreasing over the
/// known-kind rows; target an integer ≥ -1; trial an integer ≥ 1. A header
/// with no rows is a valid, empty file.
/// @throws io::FileFormatError naming `fileName` and the line.
EventsReadResult parseEventsCsv(std::string_view text, const std::string& fileName);
/// Reads `file` (events.csv). @throws io::FileFormatError (a missing file included).
EventsReadResult readEventsCsv(const std::filesystem::path& file);
/// Reads SESSION_DIR/events.csv when it exists; nullopt when the folder has
/// none (the file is optional). @throws io::FileFormatError when it is malformed.
std::optional<EventsReadResult> readSessionEvents(const std::filesystem::path& sessionDir);

/// Checks a list before writing: t finite and non-decreasing, target ≥ -1,
/// trial ≥ 1. @throws std::invalid_argument naming the index and the problem.
void validateEvents(const std::vector<SessionEvent>& events);

/// Writes events.csv row by row while a session runs. Every row is flushed
/// to the operating system as it is appended (events are rare and each one
/// matters: a crash loses none that was appended). Times are written with
/// the shortest text that reads back to the identical double.
class EventsCsvWriter {
public:
    /// Creates (truncates) `file` and writes the header.
    /// @throws std::runtime_error naming the file if it cannot be created.
    explicit EventsCsvWriter(const std::filesystem::path& file);
    EventsCsvWriter(const EventsCsvWriter&) = delete;
    EventsCsvWriter& operator=(const EventsCsvWriter&) = delete;
    ~EventsCsvWriter();

    /// Appends one event. @throws std::invalid_argument when it breaks the
    /// checks of validateEvents (t before the previous event's, ...), nothing
    /// written then; std::runtime_error naming the file on a write failure.
    void append(const SessionEvent& event);
    /// Flushes and closes. @throws std::runtime_error on a write failure.
    void close();

    [[nodiscard]] std::size_t rowsWritten() const noexcept { return m_rows; }

private:
    std::filesystem::path m_path;
    std::ofstream m_out;
    std::size_t m_rows = 0;
    double m_lastT = 0.0;
    bool m_closed = false;
};

/// Writes the whole list to `file` (validated first).
/// @throws std::invalid_argument (invalid list, nothing written),
///         std::runtime_error naming the file on a write failure.
void writeEventsCsv(const std::filesystem::path& file, const std::vector<SessionEvent>& events);

}  // namespace armrehab::core
