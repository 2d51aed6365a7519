// SPDX-License-Identifier: GPL-3.0-or-later
// GoogleTest entry point for test executables that use Qt Core services.
#include "isolated_home.h"

#include <QCoreApplication>
#include <QStandardPaths>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    // Keep tests away from the user's real data, settings and logs.
    armrehab::test::isolateTestHome();
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
