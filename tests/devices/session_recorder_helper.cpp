// SPDX-License-Identifier: GPL-3.0-or-later
// Helper process for session_recorder_test.cpp (like db_test_helper): a
// recording process the test can kill, and a recording whose clock and
// fdatasync calls the test controls.
//
//   session_recorder_helper record DIR ROWS
//       Records ROWS rows of each stream (10 ms of session time apart), appends
//       half a row to arm_acc.csv (as if killed mid-write), prints
//       "ready ROWS" and waits for SIGKILL. No wall clock anywhere.
//   session_recorder_helper sync DIR SECONDS
//       Records SECONDS of session time at 100 rows/s with the monotonic clock
//       replaced by the session clock (clock_gettime(CLOCK_MONOTONIC) below)
//       and every fdatasync noted. Prints "lost S" — the most session time a
//       power loss could have lost at any instant (rows not yet covered by an
//       fdatasync of their file) — and "syncs N".
//
// The interposed clock_gettime and fdatasync are found first by the dynamic
// linker (the executable's own symbols), so the recorder's steady_clock and
// its fdatasync calls come here; everything else is passed on unchanged.
#include "devices/recording/session_recorder.h"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include <dlfcn.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace {

const char* kMeta = R"({
  "format": "armrehab-session",
  "version": 1,
  "subject": { "upper_arm_length_m": 0.32, "forearm_length_m": 0.25, "side": "right" },
  "T_ee_w": [[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]],
  "R_e_acc": [[1,0,0],[0,1,0],[0,0,1]],
  "marg_dock": { "t_start": 0.0, "t_end": 5.0, "R_r_m": [[1,0,0],[0,1,0],[0,0,1]] },
  "reference_pose": { "t_start": 12.0, "t_end": 17.0, "R_r_s0": [[1,0,0],[0,1,0],[0,0,1]] }
})";

bool g_fakeClock = false;
long long g_fakeNowNs = 1'000'000'000LL;  // the session clock, as CLOCK_MONOTONIC

struct SyncRecord {
    long long nowNs;
    off_t size;
};
std::map<dev_t, std::map<ino_t, std::vector<SyncRecord>>>* g_syncs = nullptr;

}  // namespace

extern "C" int clock_gettime(clockid_t clock, struct timespec* ts) {
    if (g_fakeClock && (clock == CLOCK_MONOTONIC || clock == CLOCK_MONOTONIC_RAW)) {
        ts->tv_sec = static_cast<time_t>(g_fakeNowNs / 1'000'000'000LL);
        ts->tv_nsec = static_cast<long>(g_fakeNowNs % 1'000'000'000LL);
        return 0;
    }
    return static_cast<int>(::syscall(SYS_clock_gettime, clock, ts));
}

extern "C" int fdatasync(int fd) {
    using Fn = int (*)(int);
    static const Fn real = reinterpret_cast<Fn>(::dlsym(RTLD_NEXT, "fdatasync"));
    const int rc = real(fd);
    struct stat st {};
    if (rc == 0 && g_syncs != nullptr && ::fstat(fd, &st) == 0) {
        (*g_syncs)[st.st_dev][st.st_ino].push_back({g_fakeNowNs, st.st_size});
    }
    return rc;
}

namespace {

const double p[3] = {0.0, 0.45, 0.1}, q[4] = {1, 0, 0, 0}, a[3] = {0, 0, 9.81}, g[3] = {0, 0, 0}, m[3] = {0, 20, -40};

int record(const std::string& dir, long rows) {
    armrehab::devices::SessionRecorder rec(dir, kMeta);
    for (long i = 0; i < rows; ++i) {
        const double t = 0.01 * static_cast<double>(i);
        rec.appendRobot(t, p, q);
        rec.appendArmAcc(t + 0.001, a);
        rec.appendShoulderMarg(t + 0.002, a, g, m);
    }
    // A torn row, as a kill in the middle of a write leaves it.
    std::FILE* f = std::fopen((dir + "/arm_acc.csv").c_str(), "ab");
    if (f == nullptr) return 3;
    std::fputs("9.99,0.0,0", f);
    std::fclose(f);
    std::printf("ready %ld\n", rows);
    std::fflush(stdout);
    for (;;) ::pause();  // until SIGKILL: no destructor, no flush, no finish()
}

struct FileRows {
    std::string name;
    std::vector<std::pair<off_t, double>> sizeAfterRow;  // file size after the row, its session time
};

off_t fileSize(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 ? st.st_size : -1;
}

int syncCheck(const std::string& dir, double seconds) {
    std::map<dev_t, std::map<ino_t, std::vector<SyncRecord>>> syncs;
    g_syncs = &syncs;
    g_fakeClock = true;
    const long rows = static_cast<long>(seconds * 100.0);
    std::vector<FileRows> files{{"robot.csv", {}}, {"arm_acc.csv", {}}, {"shoulder_marg.csv", {}}};
    {
        armrehab::devices::SessionRecorder rec(dir, kMeta);
        for (long i = 0; i < rows; ++i) {
            const double t = 0.01 * static_cast<double>(i);
            g_fakeNowNs = 1'000'000'000LL + i * 10'000'000LL;
            rec.appendRobot(t, p, q);
            files[0].sizeAfterRow.emplace_back(fileSize(dir + "/robot.csv"), t);
            rec.appendArmAcc(t, a);
            files[1].sizeAfterRow.emplace_back(fileSize(dir + "/arm_acc.csv"), t);
            rec.appendShoulderMarg(t, a, g, m);
            files[2].sizeAfterRow.emplace_back(fileSize(dir + "/shoulder_marg.csv"), t);
        }
        // No finish(): the power fails here.
        g_fakeClock = false;
        g_syncs = nullptr;
        // The worst loss. A sync of a file covers exactly the rows whose end
        // lies within the size it saw; just before sync j the rows written are
        // those sync j covers and the durable ones those sync j−1 covered, so
        // the session time lost there is t(newest row of sync j) − t(oldest row
        // not in sync j−1); at the power loss, t(last row) − t(oldest row not
        // in the last sync).
        double worst = 0.0;
        std::size_t syncCount = 0;
        for (const FileRows& fr : files) {
            struct stat st {};
            if (::stat((dir + "/" + fr.name).c_str(), &st) != 0) return 4;
            const std::vector<SyncRecord>& list = syncs[st.st_dev][st.st_ino];
            syncCount += list.size();
            const auto& rowsOf = fr.sizeAfterRow;
            std::size_t durable = 0;  // rows covered by the previous sync
            auto lose = [&](std::size_t written) {
                if (written > durable) worst = std::max(worst, rowsOf[written - 1].second - rowsOf[durable].second);
            };
            for (const SyncRecord& sr : list) {
                std::size_t covered = 0;
                while (covered < rowsOf.size() && rowsOf[covered].first <= sr.size) ++covered;
                lose(covered);
                durable = std::max(durable, covered);
            }
            lose(rowsOf.size());
        }
        std::printf("lost %.6f\nsyncs %zu\n", worst, syncCount);
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 4 && std::strcmp(argv[1], "record") == 0) return record(argv[2], std::atol(argv[3]));
    if (argc == 4 && std::strcmp(argv[1], "sync") == 0) return syncCheck(argv[2], std::atof(argv[3]));
    std::fprintf(stderr, "usage: %s record DIR ROWS | sync DIR SECONDS\n", argv[0]);
    return 2;
}
