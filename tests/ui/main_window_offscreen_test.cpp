// SPDX-License-Identifier: GPL-3.0-or-later
// The main window under QT_QPA_PLATFORM=offscreen: no OpenGL, so the 3D view
// must be replaced by its fallback, and everything must open and close cleanly.
#include "qtest_main.h"

#include "db/database.h"
#include "ui/app_environment.h"
#include "ui/live/simulated_patient_player.h"
#include "ui/main_window.h"
#include "ui/view3d/gl_support.h"
#include "ui/view3d/view3d_panel.h"
#include "ui/view3d/vtk_view_widget.h"

#include <QAction>
#include <QGuiApplication>
#include <QLabel>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace armrehab;

class MainWindowOffscreenTest : public QObject {
    Q_OBJECT

private slots:
    void platform_is_offscreen_and_gl_is_reported_unavailable() {
        QCOMPARE(QGuiApplication::platformName(), QStringLiteral("offscreen"));
        QVERIFY(!ui::openGlSupport().available);
        QVERIFY(ui::openGlSupport().reason.contains(QStringLiteral("offscreen")));
    }

    void window_shows_the_3d_fallback_and_closes_cleanly() {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        db::Database database = db::Database::openSqlite(dir.filePath(QStringLiteral("t.sqlite")));
        auto* window = new ui::MainWindow(database);
        window->show();
        QVERIFY(QTest::qWaitForWindowExposed(window));

        QVERIFY(!window->view3d()->hasLiveView());
        QVERIFY(window->findChild<ui::VtkViewWidget*>() == nullptr);
        auto* fallback = window->findChild<QLabel*>(QStringLiteral("view3dFallback"));
        QVERIFY(fallback != nullptr);
        QVERIFY(fallback->isVisible());
        QVERIFY(fallback->text().contains(QStringLiteral("3D view unavailable")));

        auto* reset = window->findChild<QAction*>(QStringLiteral("actionResetView"));
        QVERIFY(reset != nullptr);
        QVERIFY(!reset->isEnabled());
        auto* quit = window->findChild<QAction*>(QStringLiteral("actionQuit"));
        QVERIFY(quit != nullptr);
        QCOMPARE(quit->shortcut(), QKeySequence(QKeySequence::Quit));

        auto* status = window->findChild<QLabel*>(QStringLiteral("statusDatabase"));
        QVERIFY(status != nullptr);
        QVERIFY(status->text().contains(QStringLiteral("t.sqlite")));

        QVERIFY(window->close());
        QVERIFY(QSettings().contains(QStringLiteral("mainWindow/geometry")));
        delete window;
    }

    void the_virtual_patient_moves_while_no_sensor_is_paired() {
        QTemporaryDir dir;
        db::Database database = db::Database::openSqlite(dir.filePath(QStringLiteral("t.sqlite")));
        ui::MainWindow window(database);
        ui::SimulatedPatientPlayer* player = window.simulatedPatient();
        QVERIFY(player != nullptr);
        QVERIFY(player->isPlaying());
        player->setSpeed(4.0);
        // Simulating the session takes a few seconds in a Debug build.
        QTRY_VERIFY_WITH_TIMEOUT(player->framesEmitted() > 20, 60000);
        const ui::ArmFrame first = player->lastFrame();
        QTRY_VERIFY_WITH_TIMEOUT(player->lastFrame().tS > first.tS + 1.0, 20000);
        const ui::ArmFrame f = player->lastFrame();
        QVERIFY(f.valid);
        // The reconstructed arm has the patient's segment lengths.
        QVERIFY(std::abs((f.elbow_r - f.shoulder_r).norm() - 0.32) < 1e-9);
        QVERIFY(std::abs((f.wrist_r - f.elbow_r).norm() - 0.25) < 1e-9);
        QVERIFY(f.shoulderDisplacementM < 0.15);
        auto* status = window.findChild<QLabel*>(QStringLiteral("statusLive"));
        QVERIFY(status->text().contains(QStringLiteral("Simulated patient")));
        QVERIFY(status->text().contains(QStringLiteral("elbow")));
    }

    void spanish_translation_is_compiled_in_and_used() {
        ui::installTranslations(*qApp, QStringLiteral("es"));
        QTemporaryDir dir;
        db::Database database = db::Database::openSqlite(dir.filePath(QStringLiteral("t.sqlite")));
        ui::MainWindow window(database);
        auto* quit = window.findChild<QAction*>(QStringLiteral("actionQuit"));
        QVERIFY(quit != nullptr);
        QCOMPARE(quit->text(), QStringLiteral("&Salir"));
        auto* fallback = window.findChild<QLabel*>(QStringLiteral("view3dFallback"));
        QVERIFY(fallback->text().contains(QStringLiteral("Vista 3D no disponible")));
    }
};

ARMREHAB_QTEST_MAIN(MainWindowOffscreenTest)
#include "main_window_offscreen_test.moc"
