// SPDX-License-Identifier: GPL-3.0-or-later
// The VTK view hosted in a Qt 6 widget (a native child window with its own
// OpenGL context), on a real X server (xvfb-run, Mesa llvmpipe). Pixel checks use an unlit scene with multisampling off so
// that colours and edges are exact on every machine.
#include "qtest_main.h"

#include "db/database.h"
#include "db/schema.h"
#include "ui/main_window.h"
#include "ui/session/session_page.h"
#include <QTabWidget>
#include "ui/view3d/arm_scene.h"
#include "ui/view3d/gl_support.h"
#include "ui/view3d/view3d_panel.h"
#include "ui/view3d/vtk_view_widget.h"

#include <QLabel>
#include <QMouseEvent>
#include <QOpenGLWidget>
#include <QWindow>
#include <QTemporaryDir>
#include <QTest>
#include <QVBoxLayout>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkWeakPointer.h>

#include <cmath>

using namespace armrehab;

namespace {

/// Red unlit sphere of radius 1 at the origin, camera on +z at distance 5
/// with a 30° view angle, blue background.
vtkSmartPointer<vtkRenderer> makeKnownScene() {
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetBackground(0.0, 0.0, 1.0);
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(96);
    sphere->SetPhiResolution(96);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(1.0, 0.0, 0.0);
    actor->GetProperty()->LightingOff();
    renderer->AddActor(actor);
    vtkCamera* camera = renderer->GetActiveCamera();
    camera->SetPosition(0.0, 0.0, 5.0);
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetViewAngle(30.0);
    renderer->ResetCameraClippingRange();
    return renderer;
}

bool near(QRgb pixel, int r, int g, int b, int tolerance = 3) {
    return std::abs(qRed(pixel) - r) <= tolerance && std::abs(qGreen(pixel) - g) <= tolerance &&
           std::abs(qBlue(pixel) - b) <= tolerance;
}

QString describe(QRgb p) { return QStringLiteral("(%1,%2,%3)").arg(qRed(p)).arg(qGreen(p)).arg(qBlue(p)); }

}  // namespace

class VtkRenderTest : public QObject {
    Q_OBJECT

private slots:
    void opengl_is_available_under_xvfb() {
        QVERIFY2(ui::openGlSupport().available, qPrintable(ui::openGlSupport().reason()));
        QVERIFY(ui::openGlSupport().majorVersion * 10 + ui::openGlSupport().minorVersion >= 32);
    }

    void known_scene_has_expected_pixels_inside_and_outside_the_sphere() {
        ui::VtkViewWidget widget;
        auto renderer = makeKnownScene();
        widget.renderWindow()->AddRenderer(renderer);
        widget.resize(320, 240);
        widget.show();
        QVERIFY(QTest::qWaitForWindowExposed(&widget));
        widget.renderNow();
        const QImage image = widget.grabFramebuffer();
        QCOMPARE(image.size(), QSize(320, 240) * widget.devicePixelRatio());

        // Projected radius: r / (d · tan(15°)) of the half height.
        const double radiusPx = 1.0 / (5.0 * std::tan(15.0 * M_PI / 180.0)) * (image.height() / 2.0);
        const int cx = image.width() / 2;
        const int cy = image.height() / 2;
        const auto at = [&](double dx, double dy) {
            return image.pixel(static_cast<int>(cx + dx), static_cast<int>(cy + dy));
        };
        QVERIFY2(near(at(0, 0), 255, 0, 0), qPrintable(describe(at(0, 0))));
        QVERIFY2(near(at(0.9 * radiusPx, 0), 255, 0, 0), qPrintable(describe(at(0.9 * radiusPx, 0))));
        QVERIFY2(near(at(0, -0.9 * radiusPx), 255, 0, 0), qPrintable(describe(at(0, -0.9 * radiusPx))));
        QVERIFY2(near(at(1.1 * radiusPx, 0), 0, 0, 255), qPrintable(describe(at(1.1 * radiusPx, 0))));
        QVERIFY2(near(at(-0.75 * radiusPx, -0.75 * radiusPx), 0, 0, 255),
                 qPrintable(describe(at(-0.75 * radiusPx, -0.75 * radiusPx))));
        QVERIFY2(near(image.pixel(2, 2), 0, 0, 255), qPrintable(describe(image.pixel(2, 2))));
        QCOMPARE(qAlpha(image.pixel(2, 2)), 255);  // opaque: never composed see-through
    }

    void a_direct_render_after_a_scene_change_reaches_the_widget() {
        ui::VtkViewWidget widget;
        auto renderer = makeKnownScene();
        widget.renderWindow()->AddRenderer(renderer);
        widget.resize(200, 200);
        widget.show();
        QVERIFY(QTest::qWaitForWindowExposed(&widget));
        widget.renderNow();
        QVERIFY(near(widget.grabFramebuffer().pixel(2, 2), 0, 0, 255));
        const quint64 framesBefore = widget.framesRendered();
        renderer->SetBackground(0.0, 1.0, 0.0);
        widget.renderNow();
        QVERIFY(widget.framesRendered() > framesBefore);
        QVERIFY2(near(widget.grabFramebuffer().pixel(2, 2), 0, 255, 0),
                 qPrintable(describe(widget.grabFramebuffer().pixel(2, 2))));
    }

    void render_window_size_follows_the_widget_in_device_pixels() {
        ui::VtkViewWidget widget;
        widget.renderWindow()->AddRenderer(makeKnownScene());
        widget.resize(300, 300);
        widget.show();
        QVERIFY(QTest::qWaitForWindowExposed(&widget));
        widget.renderNow();
        const double dpr = widget.devicePixelRatioF();
        QCOMPARE(widget.renderWindow()->GetSize()[0], static_cast<int>(std::lround(300 * dpr)));
        widget.resize(400, 250);
        QTRY_COMPARE(widget.renderWindow()->GetSize()[1], static_cast<int>(std::lround(250 * dpr)));
        QCOMPARE(widget.grabFramebuffer().size(), QSize(400, 250) * dpr);
    }

    void a_left_drag_rotates_the_camera() {
        ui::VtkViewWidget widget;
        auto renderer = makeKnownScene();
        widget.renderWindow()->AddRenderer(renderer);
        widget.resize(300, 300);
        widget.show();
        QVERIFY(QTest::qWaitForWindowExposed(&widget));
        widget.renderNow();
        const double xBefore = renderer->GetActiveCamera()->GetPosition()[0];
        // The mouse reaches the embedded native window, not the widget.
        QWindow* window = widget.viewWindow();
        QVERIFY(window != nullptr);
        const auto send = [&](QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::MouseButtons buttons) {
            QMouseEvent event(type, pos, window->mapToGlobal(pos), button, buttons, Qt::NoModifier);
            QApplication::sendEvent(window, &event);
        };
        send(QEvent::MouseButtonPress, {150, 150}, Qt::LeftButton, Qt::LeftButton);
        for (int x = 150; x >= 90; x -= 10) send(QEvent::MouseMove, QPointF(x, 150), Qt::NoButton, Qt::LeftButton);
        send(QEvent::MouseButtonRelease, {90, 150}, Qt::LeftButton, Qt::NoButton);
        QVERIFY2(std::abs(renderer->GetActiveCamera()->GetPosition()[0] - xBefore) > 0.5,
                 qPrintable(QString::number(renderer->GetActiveCamera()->GetPosition()[0])));
    }

    // #10: the view presents its frames in its own native window, so a new
    // frame makes Qt neither repaint nor re-compose the window around it (the
    // whole-window composition of a QOpenGLWidget capped the frame rate).
    void presenting_frames_does_not_update_the_window_around_the_view() {
        QWidget host;
        auto* layout = new QVBoxLayout(&host);
        auto* label = new QLabel(QStringLiteral("sibling"), &host);
        auto* widget = new ui::VtkViewWidget(&host);
        layout->addWidget(label);
        layout->addWidget(widget, 1);
        auto renderer = makeKnownScene();
        widget->renderWindow()->AddRenderer(renderer);
        host.resize(400, 400);
        host.show();
        QVERIFY(QTest::qWaitForWindowExposed(&host));
        QTRY_VERIFY(widget->framesPainted() > 0);
        QVERIFY(host.findChildren<QOpenGLWidget*>().isEmpty());
        QCoreApplication::processEvents();

        struct Counter : QObject {
            QObject* watchedA = nullptr;
            QObject* watchedB = nullptr;
            int updates = 0;
            bool eventFilter(QObject* o, QEvent* e) override {
                if ((o == watchedA || o == watchedB) &&
                    (e->type() == QEvent::UpdateRequest || e->type() == QEvent::Paint)) {
                    ++updates;
                }
                return false;
            }
        } counter;
        counter.watchedA = &host;
        counter.watchedB = host.windowHandle();
        qApp->installEventFilter(&counter);
        constexpr int kFrames = 20;
        for (int i = 0; i < kFrames; ++i) {
            const quint64 painted = widget->framesPainted();
            renderer->SetBackground(0.0, (i % 2) ? 1.0 : 0.5, 1.0);
            widget->requestRender();
            QTRY_VERIFY(widget->framesPainted() > painted);
        }
        qApp->removeEventFilter(&counter);
        // Each of the frames reached the screen, the top-level window was not
        // asked to update for them: a QOpenGLWidget costs one or two updates
        // per frame; a few stray ones (another test's window on the same X
        // server taking the activation under ctest -j2) are tolerated.
        QVERIFY2(counter.updates <= kFrames / 4,
                 qPrintable(QStringLiteral("expected at most %1 updates of the window around the view for %2 "
                                           "frames, got %3")
                                .arg(kFrames / 4)
                                .arg(kFrames)
                                .arg(counter.updates)));
    }

    // Screenshots (QWidget::grab) cannot see a native window: the widget paints
    // its current picture into the pixmap instead.
    void grabbing_the_widget_into_a_pixmap_shows_the_picture() {
        QWidget host;
        auto* layout = new QVBoxLayout(&host);
        layout->setContentsMargins(10, 10, 10, 10);
        auto* widget = new ui::VtkViewWidget(&host);
        layout->addWidget(widget);
        widget->renderWindow()->AddRenderer(makeKnownScene());
        host.resize(300, 260);
        host.show();
        QVERIFY(QTest::qWaitForWindowExposed(&host));
        const QImage image = host.grab().toImage();
        const double dpr = image.devicePixelRatio();
        const QPoint centre = widget->geometry().center();
        const QPoint corner = widget->geometry().topLeft() + QPoint(3, 3);
        const QRgb atCentre = image.pixel((QPointF(centre) * dpr).toPoint());
        const QRgb atCorner = image.pixel((QPointF(corner) * dpr).toPoint());
        QVERIFY2(near(atCentre, 255, 0, 0), qPrintable(describe(atCentre)));
        QVERIFY2(near(atCorner, 0, 0, 255), qPrintable(describe(atCorner)));
    }

    void destroying_the_widget_releases_every_vtk_object() {
        vtkWeakPointer<vtkRenderWindow> window;
        vtkWeakPointer<vtkRenderer> renderer;
        vtkWeakPointer<vtkRenderWindowInteractor> interactor;
        {
            auto* widget = new ui::VtkViewWidget;
            auto scene = makeKnownScene();
            widget->renderWindow()->AddRenderer(scene);
            window = widget->renderWindow();
            renderer = scene.Get();
            interactor = widget->interactor();
            widget->resize(100, 100);
            widget->show();
            QVERIFY(QTest::qWaitForWindowExposed(widget));
            widget->renderNow();
            delete widget;
        }
        QVERIFY(window == nullptr);
        QVERIFY(renderer == nullptr);
        QVERIFY(interactor == nullptr);
    }

    void main_window_hosts_the_live_arm_view_and_frees_it_on_close() {
        QTemporaryDir dir;
        db::Database database =
            db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath(QStringLiteral("t.sqlite"))));
        vtkWeakPointer<vtkRenderWindow> window;
        vtkWeakPointer<vtkRenderer> renderer;
        {
            ui::MainWindow main(database);
            // The 3D view is on the session tab, shown once someone is logged in.
            db::Actor actor;
            actor.name = QStringLiteral("therapist");
            main.logInAs(actor, QStringLiteral("Test Therapist"));
            main.workspace()->setCurrentWidget(main.sessionPage());
            main.resize(1100, 800);
            main.show();
            QVERIFY(QTest::qWaitForWindowExposed(&main));
            QVERIFY(main.view3d()->hasLiveView());
            QVERIFY(main.findChild<QWidget*>(QStringLiteral("view3dFallback")) == nullptr);
            ui::VtkViewWidget* view = main.view3d()->view();
            window = view->renderWindow();
            renderer = main.view3d()->scene()->renderer();
            QTRY_VERIFY(view->framesRendered() > 0);
            // Top edge: ArmScene's gradient background, whose top colour is Background2.
            const QImage image = view->grabFramebuffer();
            QVERIFY2(near(image.pixel(image.width() / 2, 1), 199, 214, 230, 6),
                     qPrintable(describe(image.pixel(image.width() / 2, 1))));
        }
        QVERIFY(window == nullptr);
        QVERIFY(renderer == nullptr);
    }
};

ARMREHAB_QTEST_MAIN(VtkRenderTest)
#include "vtk_render_test.moc"
