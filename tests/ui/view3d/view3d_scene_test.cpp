// SPDX-License-Identifier: GPL-3.0-or-later
// The live 3D view on a real X server (xvfb-run, Mesa llvmpipe): the arm in
// two known poses whose joint positions come from core's forward kinematics
// (never from the view's code), rendered through the View3DPanel the window
// uses. Pixels are checked at points projected with the test's own pinhole
// model built from the camera's parameters (position, focal point, view-up,
// view angle), against the documented part colours: every part is matte, so a
// pixel of a part is that colour scaled by the lighting, k·c with k in
// [0.3, 1]; the reference shoulder's ghost is a cage of wires of its colour,
// seen through. On a software renderer the panel draws at half resolution and
// stretches the picture (bilinear), so edges are blurred by a pixel or two:
// checks stay inside parts, and wire pixels may mix with what is behind.
#include "core/kinematics/arm_model.h"
#include "ui/live/arm_frame.h"
#include "ui/view3d/arm_scene.h"
#include "ui/view3d/gl_support.h"
#include "ui/view3d/view3d_panel.h"
#include "ui/view3d/vtk_view_widget.h"
#include "widget_test_support.h"

#include <QAction>
#include <QApplication>
#include <QImage>
#include <QKeyEvent>
#include <QStandardPaths>
#include <QTest>
#include <QToolButton>
#include <QToolTip>
#include <QWindow>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace armrehab;
using ui::ArmScene;
using Compensation = ui::ArmScene::Compensation;
using Preset = ui::ArmScene::CameraPreset;

namespace {

constexpr double kDeg = M_PI / 180.0;

/// The reference shoulder frame of docs/simulation.md for a patient facing +y
/// of r, upper arm 10° away from the trunk: R_r_s0 = Rot_y(−10°) · R_P_s0.
Eigen::Matrix3d referenceShoulderFrame() {
    Eigen::Matrix3d R_P_s0;
    R_P_s0 << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    return Eigen::AngleAxisd(-10.0 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix() * R_P_s0;
}

/// A frame from joint angles through core's forward kinematics; the shoulder
/// at `shoulder_r`, the reference shoulder at `shoulder_r − displacement_r`,
/// the handle 7 cm beyond the wrist along the forearm's horizontal direction
/// and 3 cm lower (the hand strapped to the grip).
ui::ArmFrame poseFrame(const core::JointVector& q, const Eigen::Vector3d& shoulder_r,
                       const Eigen::Vector3d& displacement_r = Eigen::Vector3d::Zero()) {
    const core::ArmModel model;  // l_u = 0.32 m, l_f = 0.25 m
    const core::ArmKinematics k = core::forwardKinematics(model, q);
    const Eigen::Matrix3d R = referenceShoulderFrame();
    ui::ArmFrame f;
    f.valid = true;
    f.shoulder_r = shoulder_r;
    f.elbow_r = shoulder_r + R * k.T_s0_e().translation();
    f.wrist_r = shoulder_r + R * k.T_s0_w().translation();
    Eigen::Vector3d forearm = f.wrist_r - f.elbow_r;
    forearm.z() = 0.0;
    f.handle_r = f.wrist_r + 0.07 * forearm.normalized() - Eigen::Vector3d(0.0, 0.0, 0.03);
    f.q_r_s0 = Eigen::Quaterniond(R);
    f.referenceShoulder_r = shoulder_r - displacement_r;
    f.shoulderDisplacementM = displacement_r.norm();
    f.qRad = q;
    return f;
}

core::JointVector qZero() { return core::JointVector::Zero(); }

/// Shoulder abducted 30° and flexed 30°, elbow flexed at 110° (20° more open
/// than the right angle of q = 0), forearm pronated 20°: a reach forward and out.
core::JointVector qAbductedFlexed() {
    core::JointVector q;
    q << 30.0 * kDeg, 30.0 * kDeg, 0.0, -20.0 * kDeg, 20.0 * kDeg;
    return q;
}

const Eigen::Vector3d kShoulder_r(0.05, 0.13, 0.45);

core::ExerciseInfo paperRoulette() {
    core::ExerciseInfo e;
    e.kind = "roulette";
    e.center_r = Eigen::Vector3d(0.0, 0.45, 0.10);
    e.radiusM = 0.18;
    e.targets = 8;
    e.movements = 24;
    return e;
}

/// Pinhole projection from the camera's parameters, top-left pixel origin.
struct Projector {
    Eigen::Vector3d position, right, up, forward;
    double tanHalf = 0.0;
    int width = 0, height = 0;

    Projector(vtkCamera* camera, int w, int h) : width(w), height(h) {
        const Eigen::Vector3d p(camera->GetPosition());
        const Eigen::Vector3d f(camera->GetFocalPoint());
        const Eigen::Vector3d u(camera->GetViewUp());
        position = p;
        forward = (f - p).normalized();
        right = forward.cross(u).normalized();
        up = right.cross(forward);
        tanHalf = std::tan(0.5 * camera->GetViewAngle() * kDeg);
    }
    Eigen::Vector2d pixel(const Eigen::Vector3d& x_r) const {
        const Eigen::Vector3d v = x_r - position;
        const double depth = v.dot(forward);
        const double ndcY = v.dot(up) / (depth * tanHalf);
        const double ndcX = v.dot(right) / (depth * tanHalf * width / height);
        return {(ndcX + 1.0) * 0.5 * width, (1.0 - ndcY) * 0.5 * height};
    }
    /// Pixels per metre at the depth of x (for offsets within a part).
    double pixelsPerMetre(const Eigen::Vector3d& x_r) const {
        return 0.5 * height / ((x_r - position).dot(forward) * tanHalf);
    }
    /// Screen-space unit direction (pixels) of a world step from a to b.
    Eigen::Vector2d screenDirection(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
        return (pixel(b) - pixel(a)).normalized();
    }
};

Eigen::Vector3d rgbOf(QRgb p) { return {double(qRed(p)), double(qGreen(p)), double(qBlue(p))}; }
Eigen::Vector3d to255(const ArmScene::Rgb& c) { return {255.0 * c[0], 255.0 * c[1], 255.0 * c[2]}; }
QString text(const Eigen::Vector3d& v) {
    return QStringLiteral("(%1,%2,%3)").arg(v.x(), 0, 'f', 0).arg(v.y(), 0, 'f', 0).arg(v.z(), 0, 'f', 0);
}

/// Empty when `pixel` is k·colour with k in [0.28, 1.02] within `tolerance`
/// per channel, else why not.
QString shadeMismatch(const Eigen::Vector3d& pixel, const ArmScene::Rgb& colour, double tolerance = 8.0) {
    const Eigen::Vector3d c = to255(colour);
    const double k = pixel.dot(c) / c.dot(c);
    const double residual = (pixel - k * c).cwiseAbs().maxCoeff();
    if (k >= 0.28 && k <= 1.02 && residual <= tolerance) return {};
    return QStringLiteral("expected a shade k*%1 with k in [0.28, 1.02], got %2 (k = %3, residual %4)")
        .arg(text(c), text(pixel))
        .arg(k, 0, 'f', 2)
        .arg(residual, 0, 'f', 1);
}

QRgb pixelAt(const QImage& image, const Eigen::Vector2d& p) {
    const int x = static_cast<int>(std::floor(p.x()));
    const int y = static_cast<int>(std::floor(p.y()));
    if (x < 0 || y < 0 || x >= image.width() || y >= image.height()) return qRgb(255, 0, 255);
    return image.pixel(x, y);
}

#define VERIFY_SHADE(image, point, colour, what)                                                         \
    do {                                                                                                 \
        const Eigen::Vector2d px_ = (point);                                                             \
        const QString why_ = shadeMismatch(rgbOf(pixelAt((image), px_)), (colour));                      \
        QVERIFY2(why_.isEmpty(), qPrintable(QStringLiteral("%1 at pixel (%2, %3): %4")                   \
                                                .arg(QStringLiteral(what))                               \
                                                .arg(px_.x(), 0, 'f', 1)                                 \
                                                .arg(px_.y(), 0, 'f', 1)                                 \
                                                .arg(why_)));                                            \
    } while (false)

/// A shown panel with the paper's roulette; the view is 640 × 480 device pixels
/// or the window's size at its DPR.
struct ShownPanel {
    ui::View3DPanel panel;
    ShownPanel() {
        panel.resize(720, 560);
        panel.show();
    }
    ArmScene& scene() { return *panel.scene(); }
    vtkCamera* camera() { return scene().renderer()->GetActiveCamera(); }
    QImage render() {
        panel.view()->renderNow();
        return panel.view()->grabFramebuffer();
    }
    Projector projector(const QImage& image) { return Projector(camera(), image.width(), image.height()); }
};

void saveImage(const QImage& image, const QString& name) {
    const QString path = test::screenshotDirectory() + QLatin1Char('/') + name + QStringLiteral(".png");
    QVERIFY2(image.save(path, "PNG"), qPrintable(QStringLiteral("cannot write %1").arg(path)));
}

}  // namespace

class View3DSceneTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QVERIFY2(ui::openGlSupport().available, qPrintable(ui::openGlSupport().reason())); }

    void segments_go_exactly_from_joint_to_joint() {
        ArmScene scene;
        const ui::ArmFrame f = poseFrame(qAbductedFlexed(), kShoulder_r);
        scene.setFrame(f);
        const auto check = [&](vtkActor* actor, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius,
                               const char* what) {
            vtkMatrix4x4* m = actor->GetMatrix();
            auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
            QVERIFY(mapper != nullptr);
            vtkPolyData* poly = mapper->GetInput();
            QVERIFY(poly != nullptr && poly->GetNumberOfPoints() > 20);
            const Eigen::Vector3d axis = (b - a).normalized();
            double tMin = 1e9, tMax = -1e9, rMax = 0.0;
            for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
                double p[4] = {0, 0, 0, 1};
                poly->GetPoint(i, p);
                double out[4];
                m->MultiplyPoint(p, out);
                const Eigen::Vector3d x(out[0], out[1], out[2]);
                const double t = (x - a).dot(axis);
                tMin = std::min(tMin, t);
                tMax = std::max(tMax, t);
                rMax = std::max(rMax, (x - a - t * axis).norm());
            }
            const double length = (b - a).norm();
            QVERIFY2(std::abs(tMin) < 1e-9 && std::abs(tMax - length) < 1e-9,
                     qPrintable(QStringLiteral("%1: expected ends at 0 and %2 m along the segment, got %3 and %4")
                                    .arg(QLatin1String(what))
                                    .arg(length)
                                    .arg(tMin)
                                    .arg(tMax)));
            QVERIFY2(std::abs(rMax - radius) < 1e-9,
                     qPrintable(QStringLiteral("%1: expected radius %2 m, got %3 m")
                                    .arg(QLatin1String(what))
                                    .arg(radius)
                                    .arg(rMax)));
        };
        check(scene.upperArmActor(), f.shoulder_r, f.elbow_r, ArmScene::kUpperArmRadiusM, "upper arm");
        check(scene.forearmActor(), f.elbow_r, f.wrist_r, ArmScene::kForearmRadiusM, "forearm");
    }

    void streaming_frames_only_moves_matrices() {
        ArmScene scene;
        scene.setFrame(poseFrame(qZero(), kShoulder_r));
        const int actors = scene.actorCount();
        vtkMapper* mapper = scene.forearmActor()->GetMapper();
        vtkDataSet* geometry = mapper->GetInput();
        const vtkMTimeType geometryTime = geometry->GetMTime();
        const vtkMTimeType matrixBefore = scene.forearmActor()->GetUserMatrix()->GetMTime();
        for (int i = 0; i < 200; ++i) {
            core::JointVector q = qAbductedFlexed() * (i / 200.0);
            scene.setFrame(poseFrame(q, kShoulder_r + Eigen::Vector3d(0, 0.0005 * i, 0), Eigen::Vector3d(0, 0.0005 * i, 0)));
        }
        QCOMPARE(scene.actorCount(), actors);
        QVERIFY(scene.forearmActor()->GetMapper() == mapper);
        QVERIFY(mapper->GetInput() == geometry);
        QCOMPARE(geometry->GetMTime(), geometryTime);  // no geometry regenerated
        QVERIFY(scene.forearmActor()->GetUserMatrix()->GetMTime() > matrixBefore);
    }

    void invalid_input_is_refused_with_a_clear_message() {
        ArmScene scene;
        try {
            scene.setShoulderWidth(1.5);
            QFAIL("a 1.5 m shoulder width was accepted");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("expected a shoulder width in [0.20, 0.60] m, got 1.5")),
                     e.what());
        }
        core::ExerciseInfo bad = paperRoulette();
        bad.radiusM = -0.1;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, scene.setExercise(bad));
        QCOMPARE(scene.targetCount(), 8);  // the previous roulette stays
        scene.setHighlightedTarget(12);
        QCOMPARE(scene.highlightedTarget(), -1);
    }

    void reference_pose_shows_arm_handle_target_and_background() {
        ShownPanel view;
        QVERIFY(QTest::qWaitForWindowExposed(&view.panel));
        view.panel.setExercise(paperRoulette());
        view.panel.setHighlightedTarget(2);
        const ui::ArmFrame f = poseFrame(qZero(), kShoulder_r);
        view.panel.showFrame(f);
        view.panel.setCameraPreset(Preset::Therapist);
        const QImage image = view.render();
        const Projector proj = view.projector(image);

        VERIFY_SHADE(image, proj.pixel(0.5 * (f.elbow_r + f.wrist_r)), ArmScene::compensationColour(Compensation::None),
                     "forearm midpoint");
        VERIFY_SHADE(image, proj.pixel(0.5 * (f.shoulder_r + f.elbow_r)),
                     ArmScene::compensationColour(Compensation::None), "upper-arm midpoint");
        // The grip above the hand, 1.5 cm below its top.
        VERIFY_SHADE(image, proj.pixel(f.handle_r + Eigen::Vector3d(0, 0, ArmScene::kHandleTopAboveM - 0.015)),
                     ArmScene::handleColour(), "robot handle grip");
        const ArmScene& scene = view.scene();
        VERIFY_SHADE(image, proj.pixel(scene.targetTopCentre(2)), ArmScene::highlightedTargetColour(),
                     "highlighted target 2 (90°)");
        VERIFY_SHADE(image, proj.pixel(scene.targetTopCentre(1)), ArmScene::targetColour(), "target 1 (45°)");
        VERIFY_SHADE(image, proj.pixel(scene.targetTopCentre(3)), ArmScene::targetColour(), "target 3 (135°)");
        // The target boxes' tops are at the table height + box height (geometry
        // check independent of the pixels).
        QCOMPARE(scene.targetTopCentre(2).z(), paperRoulette().center_r.z() - ArmScene::kTableBelowExerciseM +
                                                   ArmScene::kTargetHeightM);
        QVERIFY((scene.targetTopCentre(2).head<2>() - Eigen::Vector2d(0.0, 0.63)).norm() < 1e-12);

        // Background far from everything: the top corners show the gradient's
        // top rows (VTK: Background at the bottom, Background2 at the top).
        const auto gradientAt = [&](int y) -> Eigen::Vector3d {
            const double t = 1.0 - (y + 0.5) / image.height();
            return to255(ArmScene::backgroundBottomColour()) +
                   t * (to255(ArmScene::backgroundTopColour()) - to255(ArmScene::backgroundBottomColour()));
        };
        for (const QPoint p : {QPoint(3, 3), QPoint(image.width() - 4, 3)}) {
            const Eigen::Vector3d got = rgbOf(image.pixel(p));
            QCOMPARE(qAlpha(image.pixel(p)), 255);  // opaque without the widget's alpha pass
            QVERIFY2((got - gradientAt(p.y())).cwiseAbs().maxCoeff() <= 4.0,
                     qPrintable(QStringLiteral("background at (%1,%2): expected %3, got %4")
                                    .arg(p.x())
                                    .arg(p.y())
                                    .arg(text(gradientAt(p.y())), text(got))));
        }
        saveImage(image, QStringLiteral("view3d-therapist-q0"));
    }

    void flexed_abducted_pose_follows_the_kinematics_and_the_compensation_colour() {
        ShownPanel view;
        QVERIFY(QTest::qWaitForWindowExposed(&view.panel));
        view.panel.setExercise(paperRoulette());
        const ui::ArmFrame f = poseFrame(qAbductedFlexed(), kShoulder_r);
        view.panel.showFrame(f);
        view.panel.setCameraPreset(Preset::Therapist);
        const Eigen::Vector3d forearmMid = 0.5 * (f.elbow_r + f.wrist_r);
        const Eigen::Vector3d upperMid = 0.5 * (f.shoulder_r + f.elbow_r);

        for (const Compensation level : {Compensation::None, Compensation::Caution, Compensation::Alert}) {
            view.panel.setCompensationLevel(level);
            const QImage image = view.render();
            const Projector proj = view.projector(image);
            VERIFY_SHADE(image, proj.pixel(forearmMid), ArmScene::compensationColour(level), "forearm midpoint");
            VERIFY_SHADE(image, proj.pixel(upperMid), ArmScene::compensationColour(level), "upper-arm midpoint");
            // The other levels' colours are not what is shown.
            for (const Compensation other : {Compensation::None, Compensation::Caution, Compensation::Alert}) {
                if (other == level) continue;
                QVERIFY2(!shadeMismatch(rgbOf(pixelAt(image, proj.pixel(forearmMid))),
                                        ArmScene::compensationColour(other))
                              .isEmpty(),
                         "the forearm's pixel also matches another level's colour: colours not distinct");
            }
            if (level == Compensation::Alert) saveImage(image, QStringLiteral("view3d-therapist-alert"));
        }
        // The q = 0 forearm midpoint is no longer covered by the arm.
        const ui::ArmFrame rest = poseFrame(qZero(), kShoulder_r);
        const QImage image = view.render();
        const Projector proj = view.projector(image);
        const QString atRest = shadeMismatch(rgbOf(pixelAt(image, proj.pixel(0.5 * (rest.elbow_r + rest.wrist_r)))),
                                             ArmScene::compensationColour(Compensation::Alert));
        QVERIFY2(!atRest.isEmpty(), "the arm is still drawn where the q = 0 forearm was");
    }

    void ghost_shoulder_is_a_see_through_cage_at_the_reference_position() {
        ShownPanel view;
        QVERIFY(QTest::qWaitForWindowExposed(&view.panel));
        view.panel.setExercise(paperRoulette());
        // Trunk compensation: the shoulder moved 10 cm towards the table and 2 cm down.
        const Eigen::Vector3d displacement(0.0, 0.10, -0.02);
        const ui::ArmFrame f = poseFrame(qAbductedFlexed(), kShoulder_r, displacement);
        view.panel.showFrame(f);
        view.panel.setCameraPreset(Preset::Therapist);
        view.panel.setCompensationLevel(Compensation::Alert);
        const QImage with = view.render();
        view.scene().setReferenceVisible(false);
        const QImage without = view.render();
        view.scene().setReferenceVisible(true);
        const Projector proj = view.projector(with);

        // Only the ghost and the arrow differ between the two pictures. The
        // arrow runs from the ghost's centre to the current shoulder: pixels
        // near that segment, and the current shoulder's disk, are left out.
        const Eigen::Vector3d ref = f.referenceShoulder_r;
        const Eigen::Vector2d centre = proj.pixel(ref);
        const Eigen::Vector2d shoulderPx = proj.pixel(f.shoulder_r);
        const double radiusPx = ArmScene::kShoulderRadiusM * proj.pixelsPerMetre(ref);
        const double shoulderRadiusPx = ArmScene::kShoulderRadiusM * proj.pixelsPerMetre(f.shoulder_r);
        QVERIFY2(radiusPx > 10.0, qPrintable(QStringLiteral("ghost too small on screen: %1 px").arg(radiusPx)));
        const double arrowBandPx = 0.013 * proj.pixelsPerMetre(ref) + 4.0;  // arrow head radius + blur
        const auto nearArrowOrShoulder = [&](const Eigen::Vector2d& p) {
            const Eigen::Vector2d d = shoulderPx - centre;
            const double t = std::clamp((p - centre).dot(d) / d.squaredNorm(), 0.0, 1.0);
            return (p - (centre + t * d)).norm() < arrowBandPx || (p - shoulderPx).norm() < shoulderRadiusPx + 4.0;
        };
        const Eigen::Vector3d g = to255(ArmScene::ghostColour());
        int inside = 0, changedInside = 0, mixOfGhostAndBehind = 0, ring = 0, changedRing = 0;
        int seenThrough = 0, solidWire = 0;  // unchanged or mostly what is behind / mostly wire
        QString firstBad;
        const double ringInner = std::max(1.25 * radiusPx, radiusPx + 6.0);
        for (int y = static_cast<int>(centre.y() - 2 * radiusPx); y <= centre.y() + 2 * radiusPx; ++y) {
            for (int x = static_cast<int>(centre.x() - 2 * radiusPx); x <= centre.x() + 2 * radiusPx; ++x) {
                const Eigen::Vector2d p(x + 0.5, y + 0.5);
                const double r = (p - centre).norm();
                if (nearArrowOrShoulder(p) || x < 0 || y < 0 || x >= with.width() || y >= with.height()) continue;
                const Eigen::Vector3d a = rgbOf(with.pixel(x, y));
                const Eigen::Vector3d b = rgbOf(without.pixel(x, y));
                const bool changed = (a - b).cwiseAbs().maxCoeff() > 12.0;
                if (r < 0.95 * radiusPx) {
                    ++inside;
                    if (!changed) {
                        ++seenThrough;
                        continue;
                    }
                    ++changedInside;
                    // a = u·g + (1 − v)·b: a wire pixel (v = 1, u = k) or, at a
                    // wire's edge, a mix of it with what is behind (0 < v < 1).
                    Eigen::Matrix<double, 3, 2> A;
                    A.col(0) = g;
                    A.col(1) = -b;
                    const Eigen::Vector2d uv = A.colPivHouseholderQr().solve(a - b);
                    const double residual = (A * uv - (a - b)).cwiseAbs().maxCoeff();
                    const double u = uv(0), v = uv(1);
                    const bool ok = residual <= 10.0 && v > 0.02 && v <= 1.05 && (v < 0.5 || (u / v >= 0.28 && u / v <= 1.02));
                    if (ok) {
                        ++mixOfGhostAndBehind;
                        if (v < 0.6) ++seenThrough;
                        if (v >= 0.8) ++solidWire;
                    } else if (firstBad.isEmpty()) {
                        firstBad = QStringLiteral("(%1,%2): with %3, without %4, u %5, v %6, residual %7")
                                       .arg(x)
                                       .arg(y)
                                       .arg(text(a), text(b))
                                       .arg(u, 0, 'f', 2)
                                       .arg(v, 0, 'f', 2)
                                       .arg(residual, 0, 'f', 1);
                    }
                } else if (r > ringInner && r < 2.0 * radiusPx) {
                    ++ring;
                    if (changed) ++changedRing;
                }
            }
        }
        QVERIFY2(inside > 100, qPrintable(QStringLiteral("only %1 pixels checked in the ghost's disk").arg(inside)));
        const double through = double(seenThrough) / inside;
        const double wire = double(solidWire) / inside;
        QVERIFY2(through > 0.25 && wire > 0.05,
                 qPrintable(QStringLiteral("ghost's disk (%1 px radius at (%2,%3)): expected wires (> 5 % of its "
                                           "pixels the ghost's shade) with what is behind seen through (> 25 % "
                                           "unchanged or less than 60 % wire), got %4 % wire, %5 % seen through")
                                .arg(radiusPx, 0, 'f', 1)
                                .arg(centre.x(), 0, 'f', 1)
                                .arg(centre.y(), 0, 'f', 1)
                                .arg(100.0 * wire, 0, 'f', 1)
                                .arg(100.0 * through, 0, 'f', 1)));
        QVERIFY2(mixOfGhostAndBehind >= 0.9 * changedInside,
                 qPrintable(QStringLiteral("expected every changed pixel of the ghost's disk to be a shade of %1 "
                                           "(or its mix with what is behind), got %2 of %3; first: %4")
                                .arg(text(g))
                                .arg(mixOfGhostAndBehind)
                                .arg(changedInside)
                                .arg(firstBad)));
        QVERIFY(ring > 100);
        QVERIFY2(changedRing <= 0.02 * ring,
                 qPrintable(QStringLiteral("expected nothing drawn between 1.25 and 2 ghost radii, got %1 of %2 pixels")
                                .arg(changedRing)
                                .arg(ring)));
        // The current shoulder is drawn where it moved to (a joint: 0.8 × arm colour).
        VERIFY_SHADE(with, shoulderPx, ArmScene::compensationColour(Compensation::Alert), "current shoulder");
        // The arrow's shaft is drawn halfway between the ghost and the shoulder.
        const Eigen::Vector3d shaftMid = ref + 0.4 * (f.shoulder_r - ref);
        VERIFY_SHADE(with, proj.pixel(shaftMid), ArmScene::ghostColour(), "displacement arrow");
        saveImage(with, QStringLiteral("view3d-ghost-displacement"));
    }

    void camera_presets_put_the_shoulder_where_expected() {
        ShownPanel view;
        QVERIFY(QTest::qWaitForWindowExposed(&view.panel));
        view.panel.setExercise(paperRoulette());
        const ui::ArmFrame f = poseFrame(qZero(), kShoulder_r);
        view.panel.showFrame(f);
        const Eigen::Vector3d centre = paperRoulette().center_r;
        const ArmScene::Rgb arm = ArmScene::compensationColour(Compensation::None);

        // Top: the patient at the bottom, +x of r to the right of the picture.
        view.panel.setCameraPreset(Preset::Top);
        QImage image = view.render();
        Projector proj = view.projector(image);
        Eigen::Vector2d shoulder = proj.pixel(f.shoulder_r);
        Eigen::Vector2d middle = proj.pixel(centre);
        QVERIFY2(shoulder.y() > middle.y() + 40, qPrintable(QStringLiteral("top: shoulder y %1, centre y %2")
                                                                .arg(shoulder.y())
                                                                .arg(middle.y())));
        // Aligned with the patient: the patient faces straight up the picture.
        const Eigen::Vector2d ahead = proj.pixel(f.shoulder_r + Eigen::Vector3d(0.0, 0.2, 0.0));
        QVERIFY2(std::abs(ahead.x() - shoulder.x()) < 1.0 && ahead.y() < shoulder.y() - 40,
                 "top: the patient's forward direction is not up the picture");
        const Eigen::Vector2d other = proj.pixel(f.shoulder_r - 0.38 * referenceShoulderFrame().col(0));
        QVERIFY2(other.x() < shoulder.x() - 40, "top: the other shoulder of a right arm is not to the left");
        VERIFY_SHADE(image, shoulder, arm, "top view: shoulder");
        VERIFY_SHADE(image, other, ArmScene::trunkColour(), "top view: other shoulder");
        const Eigen::Vector2d inFrame(image.width() / 2.0, image.height() / 2.0);
        QVERIFY((shoulder - inFrame).norm() < 0.5 * image.height());
        saveImage(image, QStringLiteral("view3d-top"));

        // Side: from the treated (right) side, the patient on the left, the table to the right.
        view.panel.setCameraPreset(Preset::Side);
        image = view.render();
        proj = view.projector(image);
        shoulder = proj.pixel(f.shoulder_r);
        middle = proj.pixel(centre);
        QVERIFY2(shoulder.x() < middle.x() - 40 && shoulder.y() < middle.y() - 40,
                 qPrintable(QStringLiteral("side: shoulder (%1,%2), centre (%3,%4)")
                                .arg(shoulder.x())
                                .arg(shoulder.y())
                                .arg(middle.x())
                                .arg(middle.y())));
        VERIFY_SHADE(image, shoulder, arm, "side view: shoulder");
        // Level camera: the view direction is horizontal.
        QVERIFY(std::abs(view.camera()->GetDirectionOfProjection()[2]) < 1e-9);
        saveImage(image, QStringLiteral("view3d-side"));

        // Therapist: from behind, above and outside the treated (right) arm;
        // the shoulder in the picture, left of the roulette's centre.
        view.panel.resetCamera();
        image = view.render();
        proj = view.projector(image);
        shoulder = proj.pixel(f.shoulder_r);
        middle = proj.pixel(centre);
        QVERIFY(view.camera()->GetPosition()[1] < f.shoulder_r.y());  // behind the patient
        QVERIFY(view.camera()->GetPosition()[2] > f.shoulder_r.z());  // above
        QVERIFY(view.camera()->GetPosition()[0] > f.shoulder_r.x());  // outside the right arm
        QVERIFY((shoulder - inFrame).norm() < 0.5 * image.height());
        QVERIFY(shoulder.x() < middle.x());
        VERIFY_SHADE(image, shoulder, arm, "therapist view: shoulder");
        saveImage(image, QStringLiteral("view3d-therapist"));
    }

    void keys_and_buttons_switch_presets() {
        ShownPanel view;
        QVERIFY(QTest::qWaitForWindowExposed(&view.panel));
        view.panel.showFrame(poseFrame(qZero(), kShoulder_r));
        view.panel.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&view.panel));
        view.panel.view()->setFocus();
        QTRY_VERIFY(view.panel.view()->hasFocus());
        QTest::keyClick(view.panel.view(), Qt::Key_3);
        QTRY_VERIFY(std::abs(view.camera()->GetDirectionOfProjection()[2] + 1.0) < 1e-9);  // looking down
        QTest::keyClick(view.panel.view(), Qt::Key_2);
        QTRY_VERIFY(std::abs(view.camera()->GetDirectionOfProjection()[2]) < 1e-9);  // level
        // VTK's one-letter keys are off: 'w' (wireframe) and 'a' (move actors) change nothing.
        QTest::keyClick(view.panel.view(), Qt::Key_W, Qt::NoModifier);
        QCOMPARE(view.scene().forearmActor()->GetProperty()->GetRepresentation(), VTK_SURFACE);
        QCOMPARE(view.panel.cameraActions().size(), 3);
        view.panel.cameraActions().at(0)->trigger();
        QVERIFY(view.camera()->GetDirectionOfProjection()[2] < -0.3);  // therapist: looking down obliquely
    }

    // The picture is a native window that never takes the keyboard focus
    // itself: a click in it gives the focus to the view widget, so the
    // panel's keys (1/2/3, sent as real key events to the focus window) work,
    // and resting the pointer on it shows the view's tooltip.
    void a_click_in_the_view_gives_it_the_keys_and_hovering_shows_its_tooltip() {
        ShownPanel view;
        QVERIFY(QTest::qWaitForWindowExposed(&view.panel));
        view.panel.showFrame(poseFrame(qZero(), kShoulder_r));
        view.panel.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&view.panel));
        auto* button = view.panel.findChild<QToolButton*>();
        QVERIFY(button != nullptr);
        button->setFocus();
        QTRY_VERIFY(button->hasFocus());
        QWindow* picture = view.panel.view()->viewWindow();
        QVERIFY(QTest::qWaitForWindowExposed(picture));
        const QPoint middle(picture->width() / 2, picture->height() / 2);
        QTest::mouseClick(picture, Qt::LeftButton, Qt::NoModifier, middle);
        // What the X11 platform does on a real button press (QTest's synthetic
        // click bypasses it): it asks the X server to activate the clicked
        // window unless the window refuses the focus; the activation arrives
        // after the press has been delivered.
        if (!(picture->flags() & Qt::WindowDoesNotAcceptFocus)) {
            picture->requestActivate();
            QTRY_COMPARE(QGuiApplication::focusWindow(), picture);  // then the focus widget is gone
        }
        QTRY_VERIFY(view.panel.view()->hasFocus());
        QCOMPARE(QGuiApplication::focusWindow(), view.panel.windowHandle());
        QTest::keyClick(view.panel.windowHandle(), Qt::Key_3);
        QTRY_VERIFY(std::abs(view.camera()->GetDirectionOfProjection()[2] + 1.0) < 1e-9);  // top: looking down
        QTest::keyClick(view.panel.windowHandle(), Qt::Key_2);
        QTRY_VERIFY(std::abs(view.camera()->GetDirectionOfProjection()[2]) < 1e-9);  // side: level

        // Another test's window on the same X server (ctest -j2) may take the
        // activation, which hides a tooltip: rest the pointer again then.
        bool shown = false;
        for (int attempt = 0; attempt < 5 && !shown; ++attempt) {
            QTest::mouseMove(picture, middle + QPoint(5 + attempt, 5));
            shown = QTest::qWaitFor([] { return QToolTip::isVisible(); }, 3000);
        }
        QVERIFY(shown);
        QCOMPARE(QToolTip::text(), view.panel.view()->toolTip());
    }

    void left_arm_puts_the_other_shoulder_on_the_right() {
        ShownPanel view;
        QVERIFY(QTest::qWaitForWindowExposed(&view.panel));
        view.panel.setArmSide(core::ArmSide::Left);
        // The mirror image of the right-arm pose (docs/conventions.md, M = diag(−1, 1, 1)).
        ui::ArmFrame f = poseFrame(qZero(), kShoulder_r);
        const Eigen::Matrix3d M = Eigen::Vector3d(-1, 1, 1).asDiagonal();
        for (Eigen::Vector3d* p : {&f.shoulder_r, &f.elbow_r, &f.wrist_r, &f.handle_r, &f.referenceShoulder_r}) {
            *p = M * *p;
        }
        f.q_r_s0 = Eigen::Quaterniond(Eigen::Matrix3d(M * referenceShoulderFrame() * M));
        view.panel.showFrame(f);
        view.panel.setCameraPreset(Preset::Top);
        const QImage image = view.render();
        const Projector proj = view.projector(image);
        const Eigen::Vector2d shoulder = proj.pixel(f.shoulder_r);
        const Eigen::Vector3d otherAt = f.shoulder_r + Eigen::Vector3d(0.38 * std::cos(10.0 * kDeg), 0, 0);
        QVERIFY(proj.pixel(otherAt).x() > shoulder.x() + 40);
        VERIFY_SHADE(image, proj.pixel(otherAt), ArmScene::trunkColour(), "left arm: other shoulder");
        VERIFY_SHADE(image, shoulder, ArmScene::compensationColour(Compensation::None), "left arm: shoulder");
        VERIFY_SHADE(image, proj.pixel(0.5 * (f.elbow_r + f.wrist_r)),
                     ArmScene::compensationColour(Compensation::None), "left arm: forearm");
    }

    void panel_screenshots_in_both_languages() {
        for (const QString& language : {QStringLiteral("en"), QStringLiteral("es")}) {
            test::ScopedLanguage scoped(language);
            ShownPanel view;
            QVERIFY(QTest::qWaitForWindowExposed(&view.panel));
            view.panel.setExercise(paperRoulette());
            view.panel.setHighlightedTarget(1);
            view.panel.showFrame(poseFrame(qAbductedFlexed(), kShoulder_r, Eigen::Vector3d(0.0, 0.08, -0.02)));
            view.panel.setCompensationLevel(Compensation::Caution);
            view.panel.resetCamera();
            QTRY_VERIFY(view.panel.view()->framesRendered() > 0);
            QVERIFY(!test::saveScreenshot(&view.panel, QStringLiteral("view3d-panel-") + language).isEmpty());
        }
    }
};

int main(int argc, char** argv) {
    // As the application: the OpenGL default format before the QApplication.
    ui::preInitializeGraphics();
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    View3DSceneTest test;
    return QTest::qExec(&test, argc, argv);
}

#include "view3d_scene_test.moc"
