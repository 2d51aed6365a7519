// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Crash-safe session recording in the contract format
// (../shared/spec/session-format.md): SESSION_DIR/{meta.json, robot.csv,
// arm_acc.csv, shoulder_marg.csv, events.csv}, written while the session runs.
// events.csv (the game's events, `t,kind,target,trial`) is created with its
// header at the start, so a session without events has an events.csv without rows.
//
// Append-only CSV files, line-buffered (each row reaches the OS when written, so
// a killed process loses nothing already appended) and fdatasync'ed at least
// once a second (a power loss loses at most the last second). meta.json carries
// an extra key "recording": {"state": "running" | "complete" | "interrupted"}
// (readers ignore extra keys), replaced atomically (write + rename).
// The folder is created 0700 and every file 0600 whatever the umask (health data).
// recoverSession() truncates a torn last line and marks a "running" session as
// "interrupted". Not thread-safe: one recorder per session, used by one thread.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace armrehab::devices {

class SessionRecorder {
public:
    /// Creates `dir` (must not contain a meta.json yet) and writes meta.json and the
    /// CSV headers. `metaJson` is the contract's meta.json object text (without the
    /// "recording" key). @throws std::runtime_error naming the file on any failure.
    SessionRecorder(const std::filesystem::path& dir, const std::string& metaJson);
    ~SessionRecorder();
    SessionRecorder(const SessionRecorder&) = delete;
    SessionRecorder& operator=(const SessionRecorder&) = delete;

    /// Rewrites meta.json (atomically, still "running"), e.g. when the calibration
    /// phases have ended and their intervals are known. @throws std::runtime_error
    /// on I/O errors (the previous meta.json stays), std::logic_error after finish().
    void updateMeta(const std::string& metaJson);

    /// Append one row each. @throws std::runtime_error naming the file and the
    /// system error (e.g. "No space left on device") when the row cannot be
    /// written; every earlier row stays on disk, the recorder is closed, meta.json
    /// is marked "interrupted" when possible, and later appends do nothing.
    void appendRobot(double t, const double p[3], const double q[4]);
    void appendArmAcc(double t, const double acc[3]);
    void appendShoulderMarg(double t, const double acc[3], const double gyr[3], const double mag[3]);
    /// One row of events.csv. @throws std::invalid_argument (nothing written)
    /// when the event breaks the contract (see validateSessionEvent); otherwise
    /// as the other appends.
    void appendEvent(double t, std::string_view kind, int target, int trial);
    /// fdatasync all files if the last sync is ≥ `maxAge` ago (appends call it too).
    void syncIfDue(std::chrono::milliseconds maxAge = std::chrono::milliseconds(1000));
    /// Syncs, closes and marks the session "complete".
    void finish();

private:
    void writeLine(std::FILE* f, const char* line);
    void closeAll() noexcept;
    [[nodiscard]] const char* fileName(const std::FILE* f) const;
    std::filesystem::path m_dir;
    std::string m_metaJson;
    std::FILE* m_robot = nullptr;
    std::FILE* m_arm = nullptr;
    std::FILE* m_marg = nullptr;
    std::FILE* m_events = nullptr;
    double m_lastEventS = -1e300;
    std::chrono::steady_clock::time_point m_lastSync;
    bool m_finished = false;
};

/// The event kinds of the contract (session-format.md, events.csv), in its order.
inline constexpr std::string_view kSessionEventKinds[] = {
    "trial_start", "target_shown", "target_reached", "target_picked", "target_delivered", "trial_pause",
    "trial_resume", "trial_end",   "trial_abort",    "calibration_start", "calibration_end"};

/// Checks one events.csv row against the contract: `t` finite, ≥ 0 and not
/// before `previousT`; `kind` one of kSessionEventKinds; `target` ≥ −1 (−1: no
/// target); `trial` ≥ 1. @throws std::invalid_argument "events.csv: expected …, got …".
void validateSessionEvent(double t, std::string_view kind, int target, int trial, double previousT = -1e300);

/// State found by recoverSession().
enum class RecoveryResult { Complete, Recovered, NotASession };

/// On start-up: a session left "running" (crash, kill, power loss) gets torn last
/// lines removed and is marked "interrupted". @throws std::runtime_error on I/O errors.
RecoveryResult recoverSession(const std::filesystem::path& dir);

}  // namespace armrehab::devices
