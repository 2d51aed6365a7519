// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Each test process gets a home of its own. Qt's test mode keeps settings,
// data (recorded sessions) and logs under ~/.qttest, which every test program
// shares: under `ctest -j2` two programs could read each other's settings
// (one test's alert level in another's window) or record into one sessions
// folder. Call before QCoreApplication is constructed. The folder is removed
// at exit unless ARMREHAB_KEEP_TEST_HOME is set (then its path is printed).
// Caches (fontconfig, Mesa's shader cache) stay in the real home's ~/.cache.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace armrehab::test {

inline void isolateTestHome() {
    static std::string home;
    if (!home.empty()) return;
    const char* realHome = std::getenv("HOME");
    if (std::getenv("XDG_CACHE_HOME") == nullptr && realHome != nullptr) {
        ::setenv("XDG_CACHE_HOME", (std::string(realHome) + "/.cache").c_str(), 1);
    }
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::temp_directory_path(ec);
    std::string pattern = (ec ? std::filesystem::path("/tmp") : base).string() + "/armrehab-testhome-XXXXXX";
    if (::mkdtemp(pattern.data()) == nullptr) {
        std::fprintf(stderr, "isolateTestHome: cannot create %s; the tests share the real home\n", pattern.c_str());
        return;
    }
    home = pattern;
    ::setenv("HOME", home.c_str(), 1);
    if (std::getenv("ARMREHAB_KEEP_TEST_HOME") != nullptr) {
        std::fprintf(stderr, "test home: %s\n", home.c_str());
    } else {
        std::atexit([] {
            std::error_code ignored;
            std::filesystem::remove_all(home, ignored);
        });
    }
}

}  // namespace armrehab::test
