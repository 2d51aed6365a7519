// SPDX-License-Identifier: GPL-3.0-or-later
#include "devices/recording/session_recorder.h"

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace armrehab::devices {
namespace {

std::string withState(const std::string& meta, const char* state) {
    const auto close = meta.find_last_of('}');
    if (close == std::string::npos) throw std::runtime_error("meta.json: expected a JSON object, got no closing brace");
    std::string out = meta.substr(0, close);
    while (!out.empty() && (out.back() == ' ' || out.back() == '\n')) out.pop_back();
    out += std::string(",\n  \"recording\": { \"state\": \"") + state + "\" }\n}\n";
    return out;
}

std::string systemError(const std::filesystem::path& file, const char* what, int err) {
    return file.string() + ": " + what + ": " + std::strerror(err);
}

/// Opens `file` for the owner only (0600 whatever the umask: health data).
std::FILE* openPrivate(const std::filesystem::path& file, int flags, const char* mode) {
    const int fd = ::open(file.c_str(), flags | O_CLOEXEC, S_IRUSR | S_IWUSR);
    if (fd < 0) return nullptr;
    if (::fchmod(fd, S_IRUSR | S_IWUSR) != 0) {
        // A device such as /dev/full (tests) cannot be chmod'ed; a regular file of ours always can.
    }
    std::FILE* f = ::fdopen(fd, mode);
    if (!f) ::close(fd);
    return f;
}

void writeAtomically(const std::filesystem::path& file, const std::string& text) {
    const std::filesystem::path tmp = file.string() + ".tmp";
    std::FILE* f = openPrivate(tmp, O_WRONLY | O_CREAT | O_TRUNC, "wb");
    if (!f) throw std::runtime_error(systemError(tmp, "cannot create", errno));
    const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 && ::fdatasync(::fileno(f)) == 0;
    const int err = errno;
    std::fclose(f);
    if (!ok) {
        std::filesystem::remove(tmp);
        throw std::runtime_error(systemError(tmp, "cannot write", err));
    }
    std::filesystem::rename(tmp, file);  // atomic: readers see the old or the new file, never a torn one
}

std::string readText(const std::filesystem::path& file) {
    std::string text;
    std::FILE* f = std::fopen(file.c_str(), "rb");
    if (!f) return text;
    char buf[65536];
    std::size_t n = 0;
    while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
    std::fclose(f);
    return text;
}

/// Cuts a torn last row (bytes after the last newline) off a CSV file.
void cutTornRow(const std::filesystem::path& file) {
    if (!std::filesystem::exists(file)) return;
    const std::string text = readText(file);
    const auto lastNewline = text.find_last_of('\n');
    const auto keep = lastNewline == std::string::npos ? 0 : lastNewline + 1;
    if (keep != text.size()) std::filesystem::resize_file(file, keep);
}

std::FILE* openCsv(const std::filesystem::path& file, const char* header) {
    std::FILE* f = openPrivate(file, O_WRONLY | O_CREAT | O_APPEND, "ab");
    if (!f) throw std::runtime_error(systemError(file, "cannot create", errno));
    std::setvbuf(f, nullptr, _IOLBF, 1 << 16);  // every row reaches the OS at its newline
    if (std::fputs(header, f) < 0 || std::fflush(f) != 0) {
        const int err = errno;
        std::fclose(f);
        throw std::runtime_error(systemError(file, "cannot write", err));
    }
    return f;
}

}  // namespace

SessionRecorder::SessionRecorder(const std::filesystem::path& dir, const std::string& metaJson)
    : m_dir(dir), m_metaJson(metaJson), m_lastSync(std::chrono::steady_clock::now()) {
    // A file-size limit (RLIMIT_FSIZE) must fail the write with EFBIG, not kill the process.
    std::signal(SIGXFSZ, SIG_IGN);
    std::filesystem::create_directories(dir);
    // The session folder is the owner's only (0700 whatever the umask): on a
    // shared workstation no other account may read a patient's movements.
    std::filesystem::permissions(dir, std::filesystem::perms::owner_all, std::filesystem::perm_options::replace);
    if (std::filesystem::exists(dir / "meta.json")) {
        throw std::runtime_error((dir / "meta.json").string() + ": a session is already recorded here");
    }
    writeAtomically(dir / "meta.json", withState(metaJson, "running"));
    try {
        m_robot = openCsv(dir / "robot.csv", "t,px,py,pz,qw,qx,qy,qz\n");
        m_arm = openCsv(dir / "arm_acc.csv", "t,ax,ay,az\n");
        m_marg = openCsv(dir / "shoulder_marg.csv", "t,ax,ay,az,gx,gy,gz,mx,my,mz\n");
        m_events = openCsv(dir / "events.csv", "t,kind,target,trial\n");
    } catch (...) {
        closeAll();
        throw;
    }
}

void SessionRecorder::closeAll() noexcept {
    for (std::FILE** f : {&m_robot, &m_arm, &m_marg, &m_events}) {
        if (*f) std::fclose(*f);
        *f = nullptr;
    }
}

const char* SessionRecorder::fileName(const std::FILE* f) const {
    if (f == m_robot) return "robot.csv";
    if (f == m_arm) return "arm_acc.csv";
    if (f == m_events) return "events.csv";
    return "shoulder_marg.csv";
}

void SessionRecorder::updateMeta(const std::string& metaJson) {
    if (m_finished) throw std::logic_error("SessionRecorder::updateMeta: the session is already finished");
    writeAtomically(m_dir / "meta.json", withState(metaJson, "running"));
    m_metaJson = metaJson;
}

SessionRecorder::~SessionRecorder() {
    try {
        finish();
    } catch (const std::exception&) {
        // A destructor must not throw; the session stays "running" and is recovered next start.
    }
}

void SessionRecorder::writeLine(std::FILE* f, const char* line) {
    if (m_finished || !f) return;
    if (std::fputs(line, f) < 0 || std::ferror(f)) {
        // Disk full, file too large, I/O error: everything appended before is in
        // the file; the torn row (if any) is cut now, and the session ends here.
        const int err = errno;
        const std::filesystem::path file = m_dir / fileName(f);
        const std::string message = systemError(file, "cannot append", err);
        m_finished = true;
        closeAll();
        try {
            cutTornRow(file);
            writeAtomically(m_dir / "meta.json", withState(m_metaJson, "interrupted"));
        } catch (const std::exception&) {
            // Still "running" on disk: recoverSession() marks it interrupted next start.
        }
        throw std::runtime_error(message);
    }
    syncIfDue();
}

void SessionRecorder::appendRobot(double t, const double p[3], const double q[4]) {
    char line[256];
    std::snprintf(line, sizeof line, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", t, p[0], p[1], p[2], q[0], q[1], q[2], q[3]);
    writeLine(m_robot, line);
}

void SessionRecorder::appendArmAcc(double t, const double a[3]) {
    char line[160];
    std::snprintf(line, sizeof line, "%.10g,%.10g,%.10g,%.10g\n", t, a[0], a[1], a[2]);
    writeLine(m_arm, line);
}

void SessionRecorder::appendShoulderMarg(double t, const double a[3], const double g[3], const double m[3]) {
    char line[320];
    std::snprintf(line, sizeof line, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", t, a[0], a[1], a[2], g[0], g[1],
                  g[2], m[0], m[1], m[2]);
    writeLine(m_marg, line);
}

void validateSessionEvent(double t, std::string_view kind, int target, int trial, double previousT) {
    auto num = [](double v) {
        char b[40];
        std::snprintf(b, sizeof b, "%.10g", v);
        return std::string(b);
    };
    auto fail = [](const std::string& what) { throw std::invalid_argument("events.csv: " + what); };
    if (!std::isfinite(t) || t < 0.0) fail("expected a finite session time >= 0 s, got " + num(t));
    if (t < previousT) {
        fail("expected t not before the previous event (" + num(previousT) + " s), got " + num(t));
    }
    bool known = false;
    for (const auto k : kSessionEventKinds) known = known || k == kind;
    if (!known) fail("expected a kind of the contract (trial_start, target_shown, ...), got '" + std::string(kind) + "'");
    if (target < -1) fail("expected a target index >= 0 or -1 (none), got " + std::to_string(target));
    if (trial < 1) fail("expected a trial index from 1, got " + std::to_string(trial));
}

void SessionRecorder::appendEvent(double t, std::string_view kind, int target, int trial) {
    validateSessionEvent(t, kind, target, trial, m_lastEventS);
    char line[160];
    std::snprintf(line, sizeof line, "%.10g,%.*s,%d,%d\n", t, static_cast<int>(kind.size()), kind.data(), target, trial);
    writeLine(m_events, line);
    m_lastEventS = t;
}

void SessionRecorder::syncIfDue(std::chrono::milliseconds maxAge) {
    if (m_finished) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - m_lastSync < maxAge) return;
    m_lastSync = now;
    for (std::FILE* f : {m_robot, m_arm, m_marg, m_events}) {
        if (!f) continue;
        std::fflush(f);
        ::fdatasync(::fileno(f));
    }
}

void SessionRecorder::finish() {
    if (m_finished) return;
    m_finished = true;
    for (std::FILE** f : {&m_robot, &m_arm, &m_marg, &m_events}) {
        if (!*f) continue;
        std::fflush(*f);
        ::fdatasync(::fileno(*f));
        std::fclose(*f);
        *f = nullptr;
    }
    writeAtomically(m_dir / "meta.json", withState(m_metaJson, "complete"));
}

RecoveryResult recoverSession(const std::filesystem::path& dir) {
    const auto metaPath = dir / "meta.json";
    if (!std::filesystem::exists(metaPath)) return RecoveryResult::NotASession;
    std::string meta = readText(metaPath);
    const std::string running = "\"state\": \"running\"";
    const auto at = meta.find(running);
    if (at == std::string::npos) return RecoveryResult::Complete;
    for (const char* name : {"robot.csv", "arm_acc.csv", "shoulder_marg.csv", "events.csv"}) cutTornRow(dir / name);
    meta.replace(at, running.size(), "\"state\": \"interrupted\"");
    writeAtomically(metaPath, meta);
    return RecoveryResult::Recovered;
}

}  // namespace armrehab::devices
