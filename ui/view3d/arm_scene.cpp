// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/view3d/arm_scene.h"

#include "ui/live/arm_frame.h"

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace armrehab::ui {
namespace {

using Rgb = ArmScene::Rgb;

constexpr Rgb rgb255(int r, int g, int b) { return {r / 255.0, g / 255.0, b / 255.0}; }

constexpr double kPi = 3.14159265358979323846;
constexpr double kTrunkHeightM = 0.40;
constexpr double kTrunkDepthM = 0.16;
constexpr double kNeckLengthM = 0.12;
constexpr double kHeadRadiusM = 0.085;
constexpr double kHandWidthM = 0.075;
constexpr double kHandThicknessM = 0.03;
constexpr double kArrowShaftRadiusM = 0.005;
constexpr double kArrowHeadRadiusM = 0.013;
constexpr double kArrowHeadLengthM = 0.025;
/// Vertical view angle of every preset, degrees (VTK's default).
constexpr double kViewAngleDeg = 30.0;

/// The upright reference shoulder frame facing +y of r (docs/simulation.md:
/// R_P_s0): x_s0 = +x (outward for a right arm), y_s0 = up, z_s0 = backwards.
Eigen::Matrix3d uprightShoulderFrame() {
    Eigen::Matrix3d R;
    R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    return R;
}

/// Writes [RS | t; 0 0 0 1] into m and marks it modified (no allocation).
void setPlacement(vtkMatrix4x4* m, const Eigen::Matrix3d& RS, const Eigen::Vector3d& t) {
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m->Element[i][j] = RS(i, j);
        m->Element[i][3] = t(i);
        m->Element[3][i] = 0.0;
    }
    m->Element[3][3] = 1.0;
    m->Modified();
}

/// A unit vector perpendicular to the unit vector d.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& d) {
    const Eigen::Vector3d other = std::abs(d.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    return d.cross(other).normalized();
}

/// The unit cylinder (axis y, height 1, radius 1, centred) from a to b with radius r.
void placeSegment(vtkMatrix4x4* m, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radiusM) {
    const Eigen::Vector3d d = b - a;
    const double length = d.norm();
    const Eigen::Vector3d axis = length > 1e-12 ? Eigen::Vector3d(d / length) : Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d u = perpendicular(axis);
    const Eigen::Vector3d w = u.cross(axis);
    Eigen::Matrix3d RS;
    RS.col(0) = u * radiusM;
    RS.col(1) = d;  // exact: the cylinder's ends land on a and b
    RS.col(2) = w * radiusM;
    setPlacement(m, RS, 0.5 * (a + b));
}

void placeSphere(vtkMatrix4x4* m, const Eigen::Vector3d& centre, double radiusM) {
    setPlacement(m, Eigen::Matrix3d::Identity() * radiusM, centre);
}

/// The unit cube (centred) with its edges along the columns of R, sizes in m.
void placeBox(vtkMatrix4x4* m, const Eigen::Vector3d& centre, const Eigen::Matrix3d& R, const Eigen::Vector3d& sizeM) {
    setPlacement(m, R * sizeM.asDiagonal(), centre);
}

void setMatteColour(vtkActor* actor, const Rgb& c) {
    vtkProperty* p = actor->GetProperty();
    p->SetColor(c[0], c[1], c[2]);
    p->SetAmbient(0.3);
    p->SetDiffuse(0.7);
    p->SetSpecular(0.0);
}

Rgb scaled(const Rgb& c, double k) { return {c[0] * k, c[1] * k, c[2] * k}; }

}  // namespace

ArmScene::Rgb ArmScene::compensationColour(Compensation level) {
    switch (level) {
        case Compensation::None: return rgb255(0, 114, 178);
        case Compensation::Caution: return rgb255(240, 228, 66);
        case Compensation::Alert: return rgb255(213, 94, 0);
    }
    return rgb255(0, 114, 178);
}
ArmScene::Rgb ArmScene::ghostColour() { return rgb255(204, 121, 167); }
ArmScene::Rgb ArmScene::targetColour() { return rgb255(230, 230, 230); }
ArmScene::Rgb ArmScene::highlightedTargetColour() { return rgb255(0, 158, 115); }
ArmScene::Rgb ArmScene::handleColour() { return rgb255(64, 64, 71); }
ArmScene::Rgb ArmScene::trunkColour() { return rgb255(166, 176, 191); }
ArmScene::Rgb ArmScene::tableColour() { return rgb255(184, 158, 128); }
ArmScene::Rgb ArmScene::backgroundBottomColour() { return {0.93, 0.95, 0.97}; }
ArmScene::Rgb ArmScene::backgroundTopColour() { return {0.78, 0.84, 0.90}; }

ArmScene::ArmScene() {
    const Rgb bottom = backgroundBottomColour();
    const Rgb top = backgroundTopColour();
    m_renderer->SetBackground(bottom[0], bottom[1], bottom[2]);
    m_renderer->SetBackground2(top[0], top[1], top[2]);
    m_renderer->GradientBackgroundOn();
    m_renderer->SetBackgroundAlpha(1.0);  // every pixel opaque (VtkViewWidget::setSceneOpaque)
    // Everything is opaque (the ghost is a wire cage): no translucent pass.
    // VTK 9.1 composes translucent geometry with its order-independent pass
    // (extra float targets and a full-screen composite), which cost about a
    // quarter of a frame on a software renderer.
    m_renderer->UseDepthPeelingOff();

    vtkNew<vtkCylinderSource> cylinder;
    cylinder->SetRadius(1.0);
    cylinder->SetHeight(1.0);
    // Tessellation: the parts are a few centimetres on screen; 24 facets keep
    // the silhouettes round at the view's sizes (a software renderer pays
    // per pixel, not per triangle, so this is about looks, not speed).
    cylinder->SetResolution(24);
    cylinder->CappingOn();
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(16);
    // The reference shoulder's ghost: a cage of 8 meridians and 5 parallels
    // (quadrilaterals along latitude and longitude, drawn as wires): sparse
    // enough that the shoulder and trunk behind it stay visible.
    vtkNew<vtkSphereSource> cage;
    cage->SetRadius(1.0);
    cage->SetThetaResolution(8);
    cage->SetPhiResolution(6);
    cage->LatLongTessellationOn();
    vtkNew<vtkCubeSource> cube;  // 1 × 1 × 1, centred
    vtkNew<vtkConeSource> cone;
    cone->SetHeight(1.0);
    cone->SetRadius(1.0);
    cone->SetResolution(16);
    cone->SetDirection(0.0, 1.0, 0.0);  // apex at y = +0.5, base at y = −0.5
    cone->SetCenter(0.0, 0.0, 0.0);
    const auto mapperOf = [](vtkAlgorithm* source) {
        auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
        mapper->SetInputConnection(source->GetOutputPort());
        mapper->Update();  // geometry computed once, here
        return mapper;
    };
    m_cylinderMapper = mapperOf(cylinder);
    m_sphereMapper = mapperOf(sphere);
    m_cageMapper = mapperOf(cage);
    m_cubeMapper = mapperOf(cube);
    m_coneMapper = mapperOf(cone);

    const auto part = [this](vtkPolyDataMapper* mapper, const Rgb& colour, vtkSmartPointer<vtkActor>& actor,
                             vtkSmartPointer<vtkMatrix4x4>& matrix) {
        matrix = vtkSmartPointer<vtkMatrix4x4>::New();
        actor = vtkSmartPointer<vtkActor>::New();
        actor->SetMapper(mapper);
        actor->SetUserMatrix(matrix);
        setMatteColour(actor, colour);
        m_renderer->AddActor(actor);
    };
    const Rgb arm = compensationColour(Compensation::None);
    part(m_cubeMapper, tableColour(), m_table, m_tableM);
    part(m_cylinderMapper, targetColour(), m_centreMark, m_centreMarkM);
    part(m_cubeMapper, trunkColour(), m_trunk, m_trunkM);
    part(m_cylinderMapper, trunkColour(), m_neck, m_neckM);
    part(m_sphereMapper, rgb255(222, 190, 160), m_head, m_headM);
    part(m_sphereMapper, trunkColour(), m_otherShoulder, m_otherShoulderM);
    part(m_sphereMapper, arm, m_shoulder, m_shoulderM);
    part(m_sphereMapper, arm, m_elbow, m_elbowM);
    part(m_sphereMapper, arm, m_wrist, m_wristM);
    part(m_cylinderMapper, arm, m_upperArm, m_upperArmM);
    part(m_cylinderMapper, arm, m_forearm, m_forearmM);
    part(m_cubeMapper, arm, m_hand, m_handM);
    part(m_cylinderMapper, handleColour(), m_handle, m_handleM);
    part(m_cylinderMapper, ghostColour(), m_arrowShaft, m_arrowShaftM);
    part(m_coneMapper, ghostColour(), m_arrowHead, m_arrowHeadM);
    part(m_cageMapper, ghostColour(), m_ghost, m_ghostM);
    // A see-through ghost without translucency: opaque wires (one VTK pixel:
    // two screen pixels when a software renderer draws at half scale).
    m_ghost->GetProperty()->SetRepresentationToWireframe();
    m_ghost->GetProperty()->SetLineWidth(kGhostLineWidthPx);

    vtkNew<vtkAxesActor> axes;  // robot frame origin: x red, y green, z blue
    axes->SetTotalLength(0.1, 0.1, 0.1);
    axes->SetAxisLabels(false);
    m_renderer->AddActor(axes);

    core::ExerciseInfo defaultExercise;  // the paper's roulette until the session's is set
    defaultExercise.center_r = Eigen::Vector3d(0.0, 0.45, 0.10);
    defaultExercise.radiusM = 0.18;
    defaultExercise.targets = 8;
    setExercise(defaultExercise);
    // Reference posture of a right arm (upper arm down, elbow at 90°, hand on
    // the handle) until live data arrive.
    setArmPoints({0.05, 0.13, 0.45}, {0.05, 0.13, 0.13}, {0.05, 0.38, 0.13});
    resetCamera();
}

ArmScene::~ArmScene() = default;

vtkRenderer* ArmScene::renderer() const { return m_renderer.Get(); }
vtkActor* ArmScene::forearmActor() const { return m_forearm.Get(); }
vtkActor* ArmScene::upperArmActor() const { return m_upperArm.Get(); }
vtkActor* ArmScene::ghostActor() const { return m_ghost.Get(); }
int ArmScene::actorCount() const { return m_renderer->GetViewProps()->GetNumberOfItems(); }

void ArmScene::setFrame(const ArmFrame& frame) {
    if (!frame.valid) return;
    m_haveReference = true;
    placeBody(frame.shoulder_r, frame.elbow_r, frame.wrist_r, frame.handle_r,
              frame.q_r_s0.normalized().toRotationMatrix(), frame.referenceShoulder_r);
}

void ArmScene::setArmPoints(const Eigen::Vector3d& shoulder_r, const Eigen::Vector3d& elbow_r,
                            const Eigen::Vector3d& wrist_r) {
    const Eigen::Vector3d forearm = wrist_r - elbow_r;
    const double length = forearm.norm();
    const Eigen::Vector3d handle_r =
        length > 1e-9 ? Eigen::Vector3d(wrist_r + 0.07 * forearm / length) : wrist_r;
    const Eigen::Matrix3d R = m_side == core::ArmSide::Right
                                  ? uprightShoulderFrame()
                                  : Eigen::Matrix3d(Eigen::Vector3d(-1, 1, 1).asDiagonal() * uprightShoulderFrame() *
                                                    Eigen::Vector3d(-1, 1, 1).asDiagonal());
    placeBody(shoulder_r, elbow_r, wrist_r, handle_r, R, m_haveReference ? m_reference_r : shoulder_r);
}

void ArmScene::placeBody(const Eigen::Vector3d& shoulder_r, const Eigen::Vector3d& elbow_r,
                         const Eigen::Vector3d& wrist_r, const Eigen::Vector3d& handle_r,
                         const Eigen::Matrix3d& R_r_s0, const Eigen::Vector3d& referenceShoulder_r) {
    m_shoulder_r = shoulder_r;
    m_reference_r = referenceShoulder_r;

    // The arm: joints at the frame's points, segments exactly between them.
    placeSphere(m_shoulderM, shoulder_r, kShoulderRadiusM);
    placeSphere(m_elbowM, elbow_r, kElbowRadiusM);
    placeSphere(m_wristM, wrist_r, kWristRadiusM);
    placeSegment(m_upperArmM, shoulder_r, elbow_r, kUpperArmRadiusM);
    placeSegment(m_forearmM, elbow_r, wrist_r, kForearmRadiusM);

    // The hand: a flat box from the wrist to the handle, its palm horizontal.
    Eigen::Vector3d along = handle_r - wrist_r;
    double handLength = along.norm();
    if (handLength < 1e-6) {
        along = wrist_r - elbow_r;
        handLength = 0.0;
    }
    const Eigen::Vector3d a =
        along.norm() > 1e-9 ? Eigen::Vector3d(along.normalized()) : Eigen::Vector3d(Eigen::Vector3d::UnitY());
    Eigen::Vector3d across = a.cross(Eigen::Vector3d::UnitZ());
    across = across.norm() > 1e-6 ? Eigen::Vector3d(across.normalized()) : perpendicular(a);
    Eigen::Matrix3d handAxes;
    handAxes.col(0) = across;
    handAxes.col(1) = a;
    handAxes.col(2) = across.cross(a);
    placeBox(m_handM, 0.5 * (wrist_r + handle_r), handAxes,
             Eigen::Vector3d(kHandWidthM, std::max(handLength, 0.02), kHandThicknessM));

    m_handle_r = handle_r;
    placeHandle();

    // The trunk from the shoulder frame: y_s0 up, z_s0 backwards, x_s0 to
    // the right of the patient (a left arm's frame is the mirror conjugate,
    // so its x_s0 also points to the patient's right, i.e. medially).
    const Eigen::Vector3d x_s0 = R_r_s0.col(0);
    const Eigen::Vector3d y_s0 = R_r_s0.col(1);
    const Eigen::Vector3d z_s0 = R_r_s0.col(2);
    Eigen::Vector3d facing = -z_s0;  // the patient's forward direction, horizontal
    facing.z() = 0.0;
    if (facing.norm() > 0.1) m_facing_r = facing.normalized();
    const Eigen::Vector3d towardsOther = m_side == core::ArmSide::Right ? Eigen::Vector3d(-x_s0) : x_s0;
    const Eigen::Vector3d other_r = shoulder_r + m_shoulderWidthM * towardsOther;
    const Eigen::Vector3d middle_r = 0.5 * (shoulder_r + other_r);
    placeSphere(m_otherShoulderM, other_r, kShoulderRadiusM);
    placeBox(m_trunkM, middle_r - 0.5 * kTrunkHeightM * y_s0 + 0.02 * z_s0, R_r_s0,
             Eigen::Vector3d(m_shoulderWidthM - 0.04, kTrunkHeightM, kTrunkDepthM));
    placeSegment(m_neckM, middle_r, middle_r + kNeckLengthM * y_s0, 0.045);
    placeSphere(m_headM, middle_r + (kNeckLengthM + 0.8 * kHeadRadiusM) * y_s0, kHeadRadiusM);

    placeDisplacement();
    m_headTop_r = middle_r + (kNeckLengthM + 1.8 * kHeadRadiusM) * y_s0;
    m_otherShoulder_r = other_r;
    m_elbow_r = elbow_r;
    m_wrist_r = wrist_r;
    fitClippingRange();
}

void ArmScene::fitClippingRange() {
    // The camera's near and far planes around every part, from a handful of
    // points instead of VTK's traversal of every actor's bounds (which costs
    // about half a millisecond per frame). The margin covers the parts'
    // radii, the trunk below the shoulders and the target boxes.
    Eigen::AlignedBox3d box;
    for (const Eigen::Vector3d& p : {m_shoulder_r, m_reference_r, m_otherShoulder_r, m_headTop_r, m_elbow_r,
                                     m_wrist_r, m_handle_r}) {
        box.extend(p);
    }
    box.extend(Eigen::Vector3d(m_handle_r.x(), m_handle_r.y(), m_handle_r.z() + kHandleTopAboveM));
    const double tableHalf = m_exerciseRadiusM + 0.30;
    box.extend(Eigen::Vector3d(m_exerciseCentre_r.x() - tableHalf, m_exerciseCentre_r.y() - m_exerciseRadiusM - 0.15,
                               m_tableTopZ - 0.03));
    box.extend(Eigen::Vector3d(m_exerciseCentre_r.x() + tableHalf, m_exerciseCentre_r.y() + m_exerciseRadiusM + 0.15,
                               m_tableTopZ + kTargetHeightM));
    box.extend(Eigen::Vector3d::Zero());  // the robot frame's axes at the origin
    const Eigen::Vector3d below = box.min() - Eigen::Vector3d(0.0, 0.0, kTrunkHeightM);
    box.extend(below);
    const double margin = 0.12;
    double bounds[6] = {box.min().x() - margin, box.max().x() + margin, box.min().y() - margin,
                        box.max().y() + margin, box.min().z() - margin, box.max().z() + margin};
    m_renderer->ResetCameraClippingRange(bounds);
}

void ArmScene::placeHandle() {
    // The robot handle: a vertical grip from the table to above the hand.
    placeSegment(m_handleM, Eigen::Vector3d(m_handle_r.x(), m_handle_r.y(), m_tableTopZ),
                 Eigen::Vector3d(m_handle_r.x(), m_handle_r.y(), m_handle_r.z() + kHandleTopAboveM), kHandleRadiusM);
}

void ArmScene::placeDisplacement() {
    // Within one shoulder radius of the reference the ghost would sit inside
    // the current shoulder (and tint it): it is shown once they separate.
    const bool showGhost = m_referenceVisible && m_haveReference &&
                           (m_shoulder_r - m_reference_r).norm() > kShoulderRadiusM;
    m_ghost->SetVisibility(showGhost);
    placeSphere(m_ghostM, m_reference_r, kShoulderRadiusM);

    // The displacement vector: from the reference shoulder's centre to the
    // surface of the current shoulder (its tip would be hidden inside it).
    const Eigen::Vector3d d = m_shoulder_r - m_reference_r;
    const double distance = d.norm();
    const bool showArrow = showGhost && distance > kShoulderRadiusM + 0.008;
    m_arrowShaft->SetVisibility(showArrow);
    m_arrowHead->SetVisibility(showArrow);
    if (!showArrow) return;
    const Eigen::Vector3d dir = d / distance;
    const Eigen::Vector3d tip = m_shoulder_r - kShoulderRadiusM * dir;
    const double headLength = std::min(kArrowHeadLengthM, 0.5 * (distance - kShoulderRadiusM));
    const Eigen::Vector3d headBase = tip - headLength * dir;
    placeSegment(m_arrowShaftM, m_reference_r, headBase, kArrowShaftRadiusM);
    const Eigen::Vector3d u = perpendicular(dir);
    Eigen::Matrix3d RS;
    RS.col(0) = u * kArrowHeadRadiusM;
    RS.col(1) = dir * headLength;
    RS.col(2) = u.cross(dir) * kArrowHeadRadiusM;
    setPlacement(m_arrowHeadM, RS, headBase + 0.5 * headLength * dir);
}

void ArmScene::setArmSide(core::ArmSide side) { m_side = side; }

void ArmScene::setShoulderWidth(double widthM) {
    if (!(widthM >= 0.20 && widthM <= 0.60)) {
        throw std::invalid_argument("3D view: expected a shoulder width in [0.20, 0.60] m, got " +
                                    std::to_string(widthM) + " m");
    }
    m_shoulderWidthM = widthM;
}

void ArmScene::rebuildTable(const Eigen::Vector3d& centre_r, double radiusM) {
    m_tableTopZ = centre_r.z() - kTableBelowExerciseM;
    const double halfX = radiusM + 0.30;
    const double front = radiusM + 0.15;
    const double back = radiusM + 0.15;
    const double thickness = 0.03;
    placeBox(m_tableM,
             Eigen::Vector3d(centre_r.x(), centre_r.y() + 0.5 * (front - back), m_tableTopZ - 0.5 * thickness),
             Eigen::Matrix3d::Identity(), Eigen::Vector3d(2.0 * halfX, front + back, thickness));
    placeSegment(m_centreMarkM, Eigen::Vector3d(centre_r.x(), centre_r.y(), m_tableTopZ),
                 Eigen::Vector3d(centre_r.x(), centre_r.y(), m_tableTopZ + 0.004), 0.03);
}

void ArmScene::clearTargets() {
    for (const auto& actor : m_targetActors) m_renderer->RemoveActor(actor);
    m_targetActors.clear();
    m_targetTops_r.clear();
}

void ArmScene::setExercise(const core::ExerciseInfo& exercise) {
    const bool roulette = exercise.kind == "roulette" && exercise.targets > 0;
    if (roulette && !(exercise.radiusM > 0.0 && exercise.radiusM < 2.0)) {
        throw std::invalid_argument("3D view: expected a roulette radius in (0, 2) m, got " +
                                    std::to_string(exercise.radiusM) + " m");
    }
    if (roulette && exercise.targets > 64) {
        throw std::invalid_argument("3D view: expected at most 64 roulette targets, got " +
                                    std::to_string(exercise.targets));
    }
    clearTargets();
    m_exerciseCentre_r = exercise.center_r;
    m_exerciseRadiusM = roulette ? exercise.radiusM : 0.18;
    rebuildTable(m_exerciseCentre_r, m_exerciseRadiusM);
    m_centreMark->SetVisibility(roulette);
    if (roulette) {
        for (int i = 0; i < exercise.targets; ++i) {
            const double angle = 2.0 * kPi * i / exercise.targets;
            const Eigen::Vector3d onTable(exercise.center_r.x() + exercise.radiusM * std::cos(angle),
                                          exercise.center_r.y() + exercise.radiusM * std::sin(angle), m_tableTopZ);
            auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
            // Each box faces the centre (rotated by its angle about z).
            const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            placeBox(matrix, onTable + Eigen::Vector3d(0, 0, 0.5 * kTargetHeightM), R,
                     Eigen::Vector3d(kTargetSideM, kTargetSideM, kTargetHeightM));
            auto actor = vtkSmartPointer<vtkActor>::New();
            actor->SetMapper(m_cubeMapper);
            actor->SetUserMatrix(matrix);
            m_renderer->AddActor(actor);
            m_targetActors.push_back(actor);
            m_targetTops_r.push_back(onTable + Eigen::Vector3d(0, 0, kTargetHeightM));
        }
    }
    if (m_highlighted >= targetCount()) m_highlighted = -1;
    applyTargetColours();
    placeHandle();  // the grip starts at the (new) table top
    fitClippingRange();
}

Eigen::Vector3d ArmScene::targetTopCentre(int index) const {
    if (index < 0 || index >= targetCount()) {
        throw std::out_of_range("3D view: expected a target index in [0, " + std::to_string(targetCount()) +
                                "), got " + std::to_string(index));
    }
    return m_targetTops_r[static_cast<std::size_t>(index)];
}

void ArmScene::setHighlightedTarget(int index) {
    m_highlighted = index >= 0 && index < targetCount() ? index : -1;
    applyTargetColours();
}

void ArmScene::applyTargetColours() {
    for (int i = 0; i < targetCount(); ++i) {
        setMatteColour(m_targetActors[static_cast<std::size_t>(i)],
                       i == m_highlighted ? highlightedTargetColour() : targetColour());
    }
}

void ArmScene::setCompensationLevel(Compensation level) {
    m_level = level;
    applyArmColour();
}

void ArmScene::setCompensationAlert(bool alert) {
    setCompensationLevel(alert ? Compensation::Alert : Compensation::None);
}

void ArmScene::applyArmColour() {
    const Rgb c = compensationColour(m_level);
    for (vtkActor* actor : {m_upperArm.Get(), m_forearm.Get(), m_hand.Get()}) setMatteColour(actor, c);
    // Joints a shade darker, so the segments' ends stay readable.
    for (vtkActor* actor : {m_shoulder.Get(), m_elbow.Get(), m_wrist.Get()}) setMatteColour(actor, scaled(c, 0.8));
}

void ArmScene::setReferenceVisible(bool visible) {
    m_referenceVisible = visible;
    placeDisplacement();
}

void ArmScene::setCameraPreset(CameraPreset preset) {
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d shoulder = m_haveReference ? m_reference_r : m_shoulder_r;
    const Eigen::Vector3d centre = m_exerciseCentre_r;
    const Eigen::Vector3d forward = m_facing_r;  // where the patient faces (from the shoulder frame)
    const Eigen::Vector3d right = forward.cross(up);
    const Eigen::Vector3d outward = m_side == core::ArmSide::Right ? right : Eigen::Vector3d(-right);

    Eigen::Vector3d focal = 0.4 * shoulder + 0.6 * centre;
    focal.z() = 0.5 * (shoulder.z() + m_tableTopZ);
    Eigen::Vector3d span = centre - shoulder;
    span.z() = 0.0;
    const double radius = std::max(0.40, 0.5 * span.norm() + m_exerciseRadiusM + 0.12);
    const double distance = radius / std::sin(0.5 * kViewAngleDeg * kPi / 180.0);

    // From the focal point to the camera.
    Eigen::Vector3d direction = (0.70 * outward - 0.60 * forward + 0.75 * up).normalized();  // therapist
    Eigen::Vector3d viewUp = up;
    if (preset == CameraPreset::Side) {
        direction = outward;
    } else if (preset == CameraPreset::Top) {
        direction = up;
        viewUp = forward;
    }
    const Eigen::Vector3d position = focal + distance * direction;
    vtkCamera* camera = m_renderer->GetActiveCamera();
    camera->SetViewAngle(kViewAngleDeg);
    camera->SetFocalPoint(focal.data());
    camera->SetPosition(position.data());
    camera->SetViewUp(viewUp.data());
    fitClippingRange();
}

void ArmScene::resetCamera() { setCameraPreset(CameraPreset::Therapist); }

}  // namespace armrehab::ui
