// SPDX-License-Identifier: GPL-3.0-or-later
// Replays the committed fuzz corpus (seeds and inputs found by libFuzzer) through
// the same entry points the fuzzers use; an invariant violation aborts the test.
#include "fuzz/fuzz_targets.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

namespace armrehab::devices {
namespace {

std::vector<std::filesystem::path> corpus(const char* name) {
    std::vector<std::filesystem::path> files;
    const std::filesystem::path dir = std::filesystem::path(ARMREHAB_DEVICES_FUZZ_CORPUS) / name;
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
        if (e.is_regular_file()) files.push_back(e.path());
    }
    return files;
}

std::vector<std::uint8_t> readAll(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FuzzCorpus, ShimmerParserInputsStayWithinInvariants) {
    const auto files = corpus("shimmer");
    ASSERT_GE(files.size(), 5u);
    for (const auto& f : files) {
        SCOPED_TRACE(f.string());
        const auto bytes = readAll(f);
        EXPECT_EQ(fuzz::shimmerParserOne(bytes.data(), bytes.size()), 0);
    }
}

TEST(FuzzCorpus, RobotParserInputsStayWithinInvariants) {
    const auto files = corpus("robot");
    ASSERT_GE(files.size(), 5u);
    for (const auto& f : files) {
        SCOPED_TRACE(f.string());
        const auto bytes = readAll(f);
        EXPECT_EQ(fuzz::robotParserOne(bytes.data(), bytes.size()), 0);
    }
}

TEST(FuzzCorpus, SessionReaderInputsStayWithinInvariants) {
    const auto files = corpus("session");
    ASSERT_GE(files.size(), 8u);
    for (const auto& f : files) {
        SCOPED_TRACE(f.string());
        const auto bytes = readAll(f);
        EXPECT_EQ(fuzz::sessionReadersOne(bytes.data(), bytes.size()), 0);
    }
}

}  // namespace
}  // namespace armrehab::devices
