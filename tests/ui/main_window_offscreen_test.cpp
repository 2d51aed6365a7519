// SPDX-License-Identifier: GPL-3.0-or-later
// The main window under QT_QPA_PLATFORM=offscreen: no OpenGL, so the 3D view
// must be replaced by its fallback, and everything must open and close cleanly.
#include "qtest_main.h"
#include "../common/wait_for.h"

#include "core/session/session_io.h"
#include "core/simulation/virtual_patient.h"
#include "db/database.h"
#include "db/schema.h"
#include "ui/live/device_session_player.h"
#include "ui/app_environment.h"
#include "ui/live/simulated_patient_player.h"
#include "ui/main_window.h"
#include "ui/session/session_page.h"
#include <QTabWidget>
#include "ui/view3d/gl_support.h"
#include "ui/view3d/view3d_panel.h"
#include "ui/view3d/vtk_view_widget.h"
#include "ui/settings/app_settings.h"

#include "../common/emulated_devices.h"
#include "../common/joint_rmse.h"

#include <vtkActor.h>
#include <vtkMatrix4x4.h>
#include <vtkProperty.h>

#include <QAction>
#include <QFile>
#include <QGuiApplication>
#include <QLabel>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace armrehab;
using armrehab::ui::SettingsValues;
// Every wait below stretches under the sanitizers (ARMREHAB_TEST_TIMEOUT_SCALE).
using armrehab::test::scaledTimeoutMs;

namespace {

/// What the window shows for one frame, read right after the window handled it.
struct Shown {
    ui::ArmFrame frame;
    Eigen::Vector3d shoulder_r, elbow_r, wrist_r;  ///< ends of the scene's upper-arm and forearm actors
    ui::ArmScene::Compensation level = ui::ArmScene::Compensation::None;
    ui::ArmScene::Rgb armColour{};                 ///< the forearm actor's colour
    QString status;                                ///< the status bar's live text
};

bool sameColour(const ui::ArmScene::Rgb& a, const ui::ArmScene::Rgb& b) {
    for (std::size_t i = 0; i < 3; ++i) {
        if (std::abs(a[i] - b[i]) > 1e-6) return false;
    }
    return true;
}

/// Point `y` (−0.5 or 0.5) of the unit cylinder's axis placed by an actor's matrix.
Eigen::Vector3d axisPoint(vtkActor* actor, double y) {
    vtkMatrix4x4* m = actor->GetMatrix();
    const double in[4] = {0.0, y, 0.0, 1.0};
    double out[4];
    m->MultiplyPoint(in, out);
    return {out[0], out[1], out[2]};
}

Shown readShown(const ui::ArmFrame& f, ui::MainWindow& window) {
    Shown s;
    s.frame = f;
    ui::ArmScene* scene = window.view3d()->scene();
    s.shoulder_r = axisPoint(scene->upperArmActor(), -0.5);
    s.elbow_r = axisPoint(scene->upperArmActor(), 0.5);
    s.wrist_r = axisPoint(scene->forearmActor(), 0.5);
    s.level = scene->compensationLevel();
    double c[3];
    scene->forearmActor()->GetProperty()->GetColor(c);
    s.armColour = {c[0], c[1], c[2]};
    s.status = window.findChild<QLabel*>(QStringLiteral("statusLive"))->text();
    return s;
}

/// Position errors of the shown arm against the truth, m (RMS over the frames).
struct ArmErrors {
    double shoulder = 0, elbow = 0, wrist = 0;
    std::size_t frames = 0;
};

ArmErrors armErrors(const std::vector<Shown>& shown, const core::sim::SimulationOutput& sim, double shiftS) {
    ArmErrors e;
    for (const Shown& s : shown) {
        const auto t = test::truthAt(sim.truth, s.frame.tS + shiftS);
        if (!t) continue;
        e.shoulder += (s.shoulder_r - t->shoulder_r).squaredNorm();
        e.elbow += (s.elbow_r - t->elbow_r).squaredNorm();
        e.wrist += (s.wrist_r - t->wrist_r).squaredNorm();
        ++e.frames;
    }
    const double n = static_cast<double>(std::max<std::size_t>(e.frames, 1));
    e.shoulder = std::sqrt(e.shoulder / n);
    e.elbow = std::sqrt(e.elbow / n);
    e.wrist = std::sqrt(e.wrist / n);
    return e;
}

/// The colour and the words the clinician sees follow the true displacement of
/// the shoulder from its reference: beyond a level (by more than what the
/// reconstruction can be off, `marginM`) they must say so, well under it not.
/// Counts the frames seen clearly above the alert level and clearly below caution.
void checkAlerts(const std::vector<Shown>& shown, const core::sim::SimulationOutput& sim, double shiftS, double cautionM,
                 double alertM, double marginM, int& above, int& below) {
    above = 0;
    below = 0;
    for (const Shown& s : shown) {
        const auto t = test::truthAt(sim.truth, s.frame.tS + shiftS);
        if (!t) continue;
        const double d = (t->shoulder_r - sim.facts.p_shoulder_ref_r).norm();
        const bool alertText = s.status.contains(QStringLiteral("trunk compensation!"));
        if (d > alertM + marginM) {
            ++above;
            QVERIFY2(s.level == ui::ArmScene::Compensation::Alert, qPrintable(QStringLiteral("no alert at %1 m").arg(d)));
            QVERIFY2(sameColour(s.armColour, ui::ArmScene::compensationColour(ui::ArmScene::Compensation::Alert)), "the arm must be vermillion");
            QVERIFY2(alertText, qPrintable(s.status));
        } else if (d < alertM - marginM) {
            QVERIFY2(s.level != ui::ArmScene::Compensation::Alert, qPrintable(QStringLiteral("alert at %1 m").arg(d)));
            QVERIFY2(!alertText, qPrintable(s.status));
            if (d < cautionM - marginM) {
                ++below;
                QVERIFY(s.level == ui::ArmScene::Compensation::None);
                const ui::ArmScene::Rgb none = ui::ArmScene::compensationColour(ui::ArmScene::Compensation::None);
                QVERIFY2(sameColour(s.armColour, none), qPrintable(QStringLiteral("arm colour %1 %2 %3, expected %4 %5 %6 at %7 m")
                                                             .arg(s.armColour[0]).arg(s.armColour[1]).arg(s.armColour[2])
                                                             .arg(none[0]).arg(none[1]).arg(none[2]).arg(d)));
            } else if (d > cautionM + marginM) {
                QVERIFY(s.level == ui::ArmScene::Compensation::Caution);
            }
        }
    }
}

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
        QVERIFY(ui::openGlSupport().reason().contains(QStringLiteral("offscreen")));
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

    // #10: the probe is cached at start-up (in English here), its words are
    // not: the notice and the tooltip speak the language chosen later.
    void the_3d_notice_follows_the_language_chosen_after_the_probe() {
        const QString english = QStringLiteral("The display platform \"offscreen\" has no OpenGL.");
        QCOMPARE(ui::openGlSupport().reason(), english);
        QTemporaryDir dir;
        db::Database database = db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath(QStringLiteral("t.sqlite"))));
        ui::MainWindow window(database);
        logIn(window);
        window.workspace()->setCurrentWidget(window.sessionPage());
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* fallback = window.findChild<QLabel*>(QStringLiteral("view3dFallback"));
        auto* status = window.findChild<QLabel*>(QStringLiteral("statusDatabase"));
        QVERIFY(fallback != nullptr && status != nullptr);
        QVERIFY(fallback->text().contains(english.toHtmlEscaped()));
        QVERIFY(status->toolTip().contains(english));
        SettingsValues values = window.settings()->values();
        values.language = QStringLiteral("es");
        QVERIFY(window.settings()->apply(values).empty());
        const QString spanish = QStringLiteral("La plataforma de visualización «offscreen» no tiene OpenGL.");
        QTRY_COMPARE(ui::openGlSupport().reason(), spanish);
        QTRY_VERIFY2(fallback->text().contains(spanish), qPrintable(fallback->text()));
        QVERIFY(fallback->text().contains(QStringLiteral("Vista 3D no disponible")));
        QVERIFY2(status->toolTip().contains(spanish), qPrintable(status->toolTip()));
        values.language = QStringLiteral("en");
        QVERIFY(window.settings()->apply(values).empty());
        QTRY_VERIFY(fallback->text().contains(english.toHtmlEscaped()));
        QCOMPARE(ui::openGlSupport().reason(), english);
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
        QTRY_VERIFY_WITH_TIMEOUT(player->framesEmitted() > 20, scaledTimeoutMs(60000));
        const ui::ArmFrame first = player->lastFrame();
        QTRY_VERIFY_WITH_TIMEOUT(player->lastFrame().tS > first.tS + 1.0, scaledTimeoutMs(20000));
        // What the window shows from now on, frame by frame, against the virtual
        // patient's truth at each frame's time (the demo replays its session's
        // own times; simulating its scenario again gives the same truth).
        std::vector<Shown> shown;
        connect(player, &ui::SimulatedPatientPlayer::frameReady, &window, [&](const ui::ArmFrame& f) {
            if (f.valid) shown.push_back(readShown(f, window));
        });
        const core::sim::SimulationOutput sim = core::sim::simulate(player->scenario());
        // (Counts of frames: the calibration phases replay at 100×, the exercise at 4×.)
        QTRY_VERIFY_WITH_TIMEOUT(shown.size() >= 80, scaledTimeoutMs(60000));
        const ArmErrors e = armErrors(shown, sim, 0.0);
        qInfo("demo: %zu frames, shown arm vs truth RMS: shoulder %.1f mm, elbow %.1f mm, wrist %.1f mm", e.frames,
              e.shoulder * 1e3, e.elbow * 1e3, e.wrist * 1e3);
        QVERIFY(e.frames >= 80);
        // Measured: demo 3.1 / 0.5 / 0.5 mm, live 1.5 / 0.9 / 0.9 mm (shoulder / elbow / wrist RMS);
        // a scene placed from the wrong frame, time or arm side is centimetres off.
        QVERIFY2(e.shoulder < 0.008, "the scene's shoulder is not where the patient's is");
        QVERIFY2(e.elbow < 0.005, "the scene's elbow is not where the patient's is");
        QVERIFY2(e.wrist < 0.005, "the scene's wrist is not where the patient's is");
        const SettingsValues levels = window.settings()->values();
        int above = 0, below = 0;
        checkAlerts(shown, sim, 0.0, levels.cautionDisplacementM, levels.alertDisplacementM, 0.01, above, below);
        QVERIFY(below > 0);
        if (QTest::currentTestFailed()) return;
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
        sc.trunk.translationPeakM = 0.08;  // crosses the levels set below
        const core::sim::SimulationOutput sim = core::sim::simulate(sc);
        QTemporaryDir dir;
        test::EmulatedDevices rig(sim.session, dir.path());  // tests/common: one epoch for the three devices

        db::Database database = db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath(QStringLiteral("t.sqlite"))));
        const QString folder = dir.filePath(QStringLiteral("session"));
        {
            ui::MainWindow window(database);
            logIn(window);
            // Levels this patient crosses: caution 2 cm, alert 4 cm.
            SettingsValues levels = window.settings()->values();
            levels.cautionDisplacementM = 0.02;
            levels.alertDisplacementM = 0.04;
            QVERIFY(window.settings()->apply(levels).empty());
            ui::DeviceSetup setup;
            setup.upperArm = rig.armPath();
            setup.shoulder = rig.shoulderPath();
            setup.robot = rig.robotAddress();
            setup.meta = sim.session.meta;
            setup.recordingDir = folder;
            window.startLiveSession(setup);
            QVERIFY(!window.simulatedPatient()->isPlaying());
            ui::DeviceSessionPlayer* live = window.liveSession();
            QVERIFY(live != nullptr);
            QVERIFY(live->recording());
            // Original time = frame time + shift (one reading of two clocks; the
            // handle refines it below).
            const double shift0 = rig.originalTimeS(rig.nowS()) - live->sessionTimeS();
            std::vector<Shown> shown;
            connect(live, &ui::DeviceSessionPlayer::frameReady, &window, [&](const ui::ArmFrame& f) {
                if (f.valid) shown.push_back(readShown(f, window));
            });
            auto* status = window.findChild<QLabel*>(QStringLiteral("statusLive"));
            QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("Live session")), scaledTimeoutMs(5000));
            // Frames start once the reference pose (6.5 s of the session) is over.
            QTRY_VERIFY_WITH_TIMEOUT(live->framesEmitted() > 25, scaledTimeoutMs(30000));
            QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("elbow")), scaledTimeoutMs(5000));
            // Link quality per device reaches the status bar from the device thread.
            auto* links = window.findChild<QLabel*>(QStringLiteral("statusLinks"));
            QVERIFY(links != nullptr);
            QTRY_VERIFY_WITH_TIMEOUT(links->text().count(QStringLiteral("streaming")) == 3, scaledTimeoutMs(20000));
            QVERIFY2(links->text().contains(QStringLiteral("Upper arm")) && links->text().contains(QStringLiteral("Robot")),
                     qPrintable(links->text()));
            QVERIFY2(status->text().contains(QStringLiteral("Live session")), qPrintable(status->text()));
            // Until the devices have played the whole session (their time, not the wall's).
            const double endS = sim.session.robot.back().t;
            QTRY_VERIFY_WITH_TIMEOUT(rig.originalTimeS(rig.nowS()) > endS + 0.3, scaledTimeoutMs(60000));
            QVERIFY(shown.size() > 100);
            // The handle is the robot's own position at the frame's time: the residual
            // of the test's clock reading is the shift that puts it where the original
            // had it (least squares over ±50 ms); the arm is then compared at that time.
            // (Over the frames well inside the session: the devices hold its last
            // instant after its end.)
            std::vector<const Shown*> inside;
            for (const Shown& x : shown) {
                const double t = x.frame.tS + shift0;
                if (t > sim.truth.front().t + 0.1 && t < sim.truth.back().t - 0.1) inside.push_back(&x);
            }
            QVERIFY(inside.size() > 100);
            auto handleSq = [&](double shift) {
                double sq = 0;
                for (const Shown* x : inside) sq += (x->frame.handle_r - test::truthAt(sim.truth, x->frame.tS + shift)->hand_r).squaredNorm();
                return sq;
            };
            double shift = shift0, best = handleSq(shift0);
            for (double d = -0.05; d <= 0.05; d += 0.0005) {
                const double sq = handleSq(shift0 + d);
                if (sq < best) best = sq, shift = shift0 + d;
            }
            const ArmErrors e = armErrors(shown, sim, shift);
            qInfo("live: %zu frames (clock reading off by %.1f ms), shown arm vs truth RMS: handle %.2f mm, shoulder %.1f mm, "
                  "elbow %.1f mm, wrist %.1f mm",
                  e.frames, (shift - shift0) * 1e3, std::sqrt(best / static_cast<double>(inside.size())) * 1e3, e.shoulder * 1e3,
                  e.elbow * 1e3, e.wrist * 1e3);
            QVERIFY(e.frames > 100);
            // (Measured and bounded as in the demo test above.)
            QVERIFY2(e.shoulder < 0.008, "the scene's shoulder is not where the patient's is");
            QVERIFY2(e.elbow < 0.005, "the scene's elbow is not where the patient's is");
            QVERIFY2(e.wrist < 0.005, "the scene's wrist is not where the patient's is");
            int above = 0, below = 0;
            checkAlerts(shown, sim, shift, 0.02, 0.04, 0.01, above, below);
            if (QTest::currentTestFailed()) return;
            qInfo("live: %d frames clearly beyond the alert level, %d clearly under caution", above, below);
            QVERIFY2(above > 10, "the simulated compensation must cross the alert level");
            QVERIFY2(below > 10, "and the patient must also be seen without compensation");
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
