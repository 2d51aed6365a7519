// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Crash-safe session recording in the contract format
// (../shared/spec/session-format.md): SESSION_DIR/{meta.json, robot.csv,
// arm_acc.csv, shoulder_marg.csv}, written while the session runs.
//
// Append-only CSV files, line-buffered (each row reaches the OS when written, so
// a killed process loses nothing already appended) and fdatasync'ed at least
// once a second (a power loss loses at most the last second). meta.json carries
// an extra key "recording": {"state": "running" | "complete" | "interrupted"}
// (readers ignore extra keys), replaced atomically (write + rename).
// recoverSession() truncates a torn last line and marks a "running" session as
// "interrupted". Not thread-safe: one recorder per session, used by one thread.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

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
    std::chrono::steady_clock::time_point m_lastSync;
    bool m_finished = false;
};

/// State found by recoverSession().
enum class RecoveryResult { Complete, Recovered, NotASession };

/// On start-up: a session left "running" (crash, kill, power loss) gets torn last
/// lines removed and is marked "interrupted". @throws std::runtime_error on I/O errors.
RecoveryResult recoverSession(const std::filesystem::path& dir);

}  // namespace armrehab::devices
