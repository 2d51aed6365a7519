// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// QtTest entry point for ArmRehab GUI tests: the same OpenGL pre-initialisation
// as the application, test-mode standard paths, one QApplication.

#include <QObject>

namespace armrehab::test {

/// Runs `testObject`'s private slots as QtTest cases. Use via ARMREHAB_QTEST_MAIN.
int runQtTest(int argc, char** argv, QObject* (*makeTest)());

}  // namespace armrehab::test

#define ARMREHAB_QTEST_MAIN(TestClass)                                                        \
    int main(int argc, char** argv) {                                                         \
        return ::armrehab::test::runQtTest(argc, argv, []() -> QObject* { return new TestClass; }); \
    }
