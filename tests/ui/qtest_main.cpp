// SPDX-License-Identifier: GPL-3.0-or-later
#include "qtest_main.h"

#include "../common/isolated_home.h"
#include "ui/app_environment.h"
#include "ui/view3d/gl_support.h"

#include <QApplication>
#include <QStandardPaths>
#include <QTest>

#include <memory>

namespace armrehab::test {

int runQtTest(int argc, char** argv, QObject* (*makeTest)()) {
    armrehab::test::isolateTestHome();
    ui::setApplicationIdentity("armrehab-test");
    ui::preInitializeGraphics();
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    const std::unique_ptr<QObject> test(makeTest());
    return QTest::qExec(test.get(), argc, argv);
}

}  // namespace armrehab::test
