// SPDX-License-Identifier: GPL-3.0-or-later
// The main window under QT_QPA_PLATFORM=offscreen: no OpenGL, so the 3D view
// must be replaced by its fallback, and everything must open and close cleanly.
#include "qtest_main.h"

#include "core/session/session_io.h"
#include "core/simulation/virtual_patient.h"
#include "db/database.h"
#include "db/schema.h"
#include "devices/robot/replay_path.h"
#include "devices/robot/robot_simulator.h"
#include "devices/shimmer/session_motion.h"
#include "devices/shimmer/shimmer_emulator_pty.h"
#include "ui/live/device_session_player.h"
#include "ui/app_environment.h"
#include "ui/live/simulated_patient_player.h"
#include "ui/main_window.h"
#include "ui/session/session_page.h"
#include <QTabWidget>
#include "ui/view3d/gl_support.h"
#include "ui/view3d/view3d_panel.h"
#include "ui/view3d/vtk_view_widget.h"

#include <QAction>
#include <QFile>
#include <QGuiApplication>
#include <QLabel>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace armrehab;

namespace {
/// A therapist as the accounts feature logs one in (the log-in itself is
/// tested in tests/ui/accounts).
void logIn(ui::MainWindow& window) {
    db::Actor actor;
    actor.name = QStringLiteral("therapist");
    actor.role = db::Role::Therapist;
    window.logInAs(actor, QStringLiteral("Test Therapist"));
}
}  // namespace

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
        db::Database database = db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath(QStringLiteral("t.sqlite"))));
        auto* window = new ui::MainWindow(database);
        logIn(*window);
        window->workspace()->setCurrentWidget(window->sessionPage());  // the live 3D view's tab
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
        db::Database database = db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath(QStringLiteral("t.sqlite"))));
        ui::MainWindow window(database);
        logIn(window);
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

    // The application's live path on emulated devices: two byte-level Shimmer3
    // emulators (ptys) and the robot simulator replay a short virtual-patient
    // session; the window shows the reconstructed arm and the session is recorded.
    void a_live_session_on_emulated_devices_moves_the_arm_and_is_recorded() {
        core::sim::Scenario sc;
        sc.seed = 8;
        sc.upperArmLengthM = 0.30;
        sc.forearmLengthM = 0.27;
        sc.timeline.dockS = 2.0;
        sc.timeline.carryS = 1.5;
        sc.timeline.settleS = 1.0;
        sc.timeline.referenceS = 2.0;
        sc.exercise.movements = 2;
        const core::sim::SimulationOutput sim = core::sim::simulate(sc);
        QTemporaryDir dir;
        devices::shimmer::ShimmerEmulator armEmu({}, devices::shimmer::sessionMotion(sim.session, devices::shimmer::MotionRole::UpperArm, false));
        devices::shimmer::ShimmerEmulator shoulderEmu({}, devices::shimmer::sessionMotion(sim.session, devices::shimmer::MotionRole::Shoulder, false));
        devices::shimmer::ShimmerEmulatorPty armPty(armEmu), shoulderPty(shoulderEmu);
        armPty.open(dir.filePath(QStringLiteral("arm")));
        shoulderPty.open(dir.filePath(QStringLiteral("shoulder")));
        devices::RobotSimulator robot({}, devices::replayRobotSamples(sim.session.robot, false));
        robot.listen();

        db::Database database = db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath(QStringLiteral("t.sqlite"))));
        const QString folder = dir.filePath(QStringLiteral("session"));
        {
            ui::MainWindow window(database);
            logIn(window);
            ui::DeviceSetup setup;
            setup.upperArm = armPty.devicePath();
            setup.shoulder = shoulderPty.devicePath();
            setup.robot = QStringLiteral("127.0.0.1:%1").arg(robot.port());
            setup.meta = sim.session.meta;
            setup.recordingDir = folder;
            window.startLiveSession(setup);
            QVERIFY(!window.simulatedPatient()->isPlaying());
            ui::DeviceSessionPlayer* live = window.liveSession();
            QVERIFY(live != nullptr);
            QVERIFY(live->recording());
            auto* status = window.findChild<QLabel*>(QStringLiteral("statusLive"));
            QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("Live session")), 5000);
            // Frames start once the reference pose (6.5 s of the session) is over.
            QTRY_VERIFY_WITH_TIMEOUT(live->framesEmitted() > 25, 30000);
            QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("elbow")), 5000);
            // Link quality per device reaches the status bar from the device thread.
            auto* links = window.findChild<QLabel*>(QStringLiteral("statusLinks"));
            QVERIFY(links != nullptr);
            QTRY_VERIFY_WITH_TIMEOUT(links->text().count(QStringLiteral("streaming")) == 3, 20000);
            QVERIFY2(links->text().contains(QStringLiteral("Upper arm")) && links->text().contains(QStringLiteral("Robot")),
                     qPrintable(links->text()));
            QVERIFY2(status->text().contains(QStringLiteral("Live session")), qPrintable(status->text()));
            QTRY_VERIFY_WITH_TIMEOUT(live->lastFrame().valid, 5000);
            const ui::ArmFrame f = live->lastFrame();
            QVERIFY(std::abs((f.elbow_r - f.shoulder_r).norm() - 0.30) < 1e-9);  // this patient's segments
            QVERIFY(std::abs((f.wrist_r - f.elbow_r).norm() - 0.27) < 1e-9);
            QVERIFY(f.shoulderDisplacementM < 0.05);  // this patient keeps the trunk still
        }
        // Closing the window finished the recording: a complete contract session.
        const core::SessionData rec = core::readSession(folder.toStdString());
        QVERIFY(rec.robot.size() > 500);
        QVERIFY(rec.armAcc.size() > 500);
        QVERIFY(rec.shoulderMarg.size() > 500);
        QFile meta(folder + QStringLiteral("/meta.json"));
        QVERIFY(meta.open(QIODevice::ReadOnly));
        QVERIFY(meta.readAll().contains("\"state\": \"complete\""));
        QCOMPARE(rec.meta.upperArmLengthM, 0.30);
    }

    void spanish_translation_is_compiled_in_and_used() {
        ui::installTranslations(*qApp, QStringLiteral("es"));
        QTemporaryDir dir;
        db::Database database = db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath(QStringLiteral("t.sqlite"))));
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
