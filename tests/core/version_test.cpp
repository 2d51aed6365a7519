// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/version.h"

#include <gtest/gtest.h>

#include <regex>
#include <string>

TEST(Version, is_semantic_and_matches_the_cmake_project_version) {
    const std::string version = armrehab::core::versionString();
    EXPECT_TRUE(std::regex_match(version, std::regex(R"(\d+\.\d+\.\d+)"))) << version;
    EXPECT_EQ(version, std::to_string(ARMREHAB_VERSION_MAJOR) + "." + std::to_string(ARMREHAB_VERSION_MINOR) +
                           "." + std::to_string(ARMREHAB_VERSION_PATCH));
}
