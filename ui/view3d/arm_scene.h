// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The VTK scene of the live 3D view, for the therapist: the trunk with both
// shoulders and the head, the reconstructed arm (upper arm, forearm, hand),
// the robot handle, the table with the roulette's targets, and the reference
// shoulder as a ghost (a see-through wire cage) with the displacement vector from it to the
// current shoulder. Coordinates are in the robot frame `r` (metres, z up;
// docs/conventions.md).
//
// Real-time contract: every VTK object (sources, mappers, actors) is created
// once — in the constructor, or in setExercise() for the targets — and a new
// frame only rewrites preallocated 4×4 actor matrices (no pipeline update, no
// allocation). Each part is a unit primitive (cylinder of radius 1 and height
// 1 along y, sphere of radius 1, unit cube, unit cone) placed by its matrix,
// so a segment goes exactly from one joint centre to the next.
//
// Threading: GUI thread only (VTK objects are not thread-safe).
//
// Colours (RGB 0–255; the Okabe–Ito palette, Okabe & Ito 2008, chosen to stay
// distinguishable with protan, deutan and tritan colour-vision deficiency and
// also differing in lightness):
//   arm, no compensation      blue        (  0, 114, 178)
//   arm, caution              yellow      (240, 228,  66)
//   arm, alert                vermillion  (213,  94,   0)
//   reference shoulder ghost, reddish purple (204, 121, 167), a wire cage
//                             (8 meridians, 5 parallels; opaque wires);
//   displacement vector       the same purple, opaque
//   roulette target           light grey  (230, 230, 230)
//   highlighted target        bluish green(  0, 158, 115)
//   robot handle              dark grey   ( 64,  64,  71)
//   trunk, other shoulder     grey-blue   (166, 176, 191)
//   table                     wood        (184, 158, 128)
// All surfaces are matte (specular 0): a rendered pixel of a part is its
// colour scaled by the lighting (between 30 % and 100 %), never whitened.

#include "core/kinematics/arm_side.h"
#include "core/session/session_data.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <array>
#include <vector>

class vtkActor;
class vtkMatrix4x4;
class vtkPolyDataMapper;
class vtkRenderer;

namespace armrehab::ui {

struct ArmFrame;

class ArmScene {
public:
    /// Trunk-compensation level shown by the arm's colour.
    enum class Compensation { None, Caution, Alert };
    /// Camera presets.
    enum class CameraPreset {
        Therapist,  ///< behind the patient, above and outside the treated arm (the default)
        Side,       ///< from the treated arm's side, level with the table
        Top,        ///< from above, the patient at the bottom of the picture
    };
    using Rgb = std::array<double, 3>;  ///< colour components in [0, 1]

    /// The colour of the arm at a compensation level (see the table above).
    static Rgb compensationColour(Compensation level);
    static Rgb ghostColour();
    static Rgb targetColour();
    static Rgb highlightedTargetColour();
    static Rgb handleColour();
    static Rgb trunkColour();
    static Rgb tableColour();
    /// The gradient background: bottom and top colours.
    static Rgb backgroundBottomColour();
    static Rgb backgroundTopColour();
    /// Width of the ghost cage's wires, in pixels of the VTK window.
    static constexpr double kGhostLineWidthPx = 1.0;

    /// Radii of the drawn parts, m (tests place pixels with them).
    static constexpr double kShoulderRadiusM = 0.035;
    static constexpr double kElbowRadiusM = 0.030;
    static constexpr double kWristRadiusM = 0.025;
    static constexpr double kUpperArmRadiusM = 0.028;
    static constexpr double kForearmRadiusM = 0.023;
    static constexpr double kHandleRadiusM = 0.016;
    /// The handle's grip rises this far above the handle position, m.
    static constexpr double kHandleTopAboveM = 0.06;
    static constexpr double kTargetSideM = 0.05;    ///< target boxes: square side, m
    static constexpr double kTargetHeightM = 0.03;  ///< target boxes: height above the table, m
    /// The table top lies this far below the exercise plane (the handle's
    /// height above the table), m.
    static constexpr double kTableBelowExerciseM = 0.10;

    ArmScene();
    ~ArmScene();
    ArmScene(const ArmScene&) = delete;
    ArmScene& operator=(const ArmScene&) = delete;

    /// The renderer to add to a render window.
    vtkRenderer* renderer() const;

    /// Places the whole body from one reconstructed instant (positions in r,
    /// metres; the other shoulder from q_r_s0 and the shoulder width). An
    /// invalid frame leaves the last valid pose. No allocation.
    void setFrame(const ArmFrame& frame);

    /// Places the arm without a shoulder orientation or handle: the shoulder
    /// frame is taken upright, facing +y of r (the reference posture of
    /// docs/simulation.md), the handle at the wrist. Points in r, metres.
    void setArmPoints(const Eigen::Vector3d& shoulder_r, const Eigen::Vector3d& elbow_r,
                      const Eigen::Vector3d& wrist_r);

    /// The treated arm (decides on which side the other shoulder is). Default right.
    void setArmSide(core::ArmSide side);
    /// Distance between the two shoulder joint centres, m, in [0.20, 0.60]
    /// (default 0.38). @throws std::invalid_argument "expected ..., got ...".
    void setShoulderWidth(double widthM);

    /// The roulette: targets on the circle (target i at angle 2πi/n from +x of
    /// r, counter-clockwise seen from above, as events.csv numbers them) drawn
    /// as boxes on the table, the table sized around it. A non-roulette or
    /// empty exercise shows the table without targets.
    /// @throws std::invalid_argument for a roulette with radius ≤ 0 or more
    ///         than 64 targets ("expected ..., got ...").
    void setExercise(const core::ExerciseInfo& exercise);
    /// Highlights target `index` (the one the patient must reach); -1 or an
    /// index outside [0, targets) highlights none.
    void setHighlightedTarget(int index);
    int highlightedTarget() const { return m_highlighted; }
    int targetCount() const { return static_cast<int>(m_targetActors.size()); }
    /// Centre of the top face of target `index` in r (m); requires 0 ≤ index < targetCount().
    Eigen::Vector3d targetTopCentre(int index) const;
    /// Height of the table top in r, m.
    double tableTopZ() const { return m_tableTopZ; }

    /// Colours the arm (segments, joints, hand) by compensation level.
    void setCompensationLevel(Compensation level);
    Compensation compensationLevel() const { return m_level; }
    /// Backwards-compatible form: true = Alert, false = None.
    void setCompensationAlert(bool alert);

    /// Shows or hides the reference-shoulder ghost and the displacement vector.
    /// Even when shown, they appear only once the shoulder is more than one
    /// shoulder radius (kShoulderRadiusM) from the reference: closer, the
    /// ghost would sit inside the current shoulder.
    void setReferenceVisible(bool visible);
    bool referenceVisible() const { return m_referenceVisible; }

    /// Puts the camera at a preset around the patient and the exercise: framed
    /// on the reference shoulder (if known, else the current one) and the
    /// roulette, oriented by the direction the patient faces (−z of s0,
    /// horizontal, from the last frame). Every new frame refits the near and
    /// far planes around the parts (from their joint points, no traversal).
    void setCameraPreset(CameraPreset preset);
    /// The therapist's view.
    void resetCamera();

    /// Parts, for tests and picking (the actors are owned by the scene).
    vtkActor* forearmActor() const;
    vtkActor* upperArmActor() const;
    vtkActor* ghostActor() const;
    /// Number of actors in the renderer (constant while frames stream).
    int actorCount() const;

private:
    void placeBody(const Eigen::Vector3d& shoulder_r, const Eigen::Vector3d& elbow_r,
                   const Eigen::Vector3d& wrist_r, const Eigen::Vector3d& handle_r,
                   const Eigen::Matrix3d& R_r_s0, const Eigen::Vector3d& referenceShoulder_r);
    void placeDisplacement();
    void placeHandle();
    void applyArmColour();
    void applyTargetColours();
    void rebuildTable(const Eigen::Vector3d& centre_r, double radiusM);
    void clearTargets();
    void fitClippingRange();

    vtkNew<vtkRenderer> m_renderer;
    // Unit sources and their mappers, shared by every part of that shape.
    vtkSmartPointer<vtkPolyDataMapper> m_cylinderMapper;
    vtkSmartPointer<vtkPolyDataMapper> m_sphereMapper;
    vtkSmartPointer<vtkPolyDataMapper> m_cubeMapper;
    vtkSmartPointer<vtkPolyDataMapper> m_coneMapper;
    vtkSmartPointer<vtkPolyDataMapper> m_cageMapper;  ///< the ghost's wire sphere

    // One actor and its placement matrix per part.
    vtkSmartPointer<vtkActor> m_table, m_trunk, m_head, m_neck, m_otherShoulder;
    vtkSmartPointer<vtkActor> m_shoulder, m_elbow, m_wrist, m_upperArm, m_forearm, m_hand;
    vtkSmartPointer<vtkActor> m_handle, m_ghost, m_arrowShaft, m_arrowHead, m_centreMark;
    vtkSmartPointer<vtkMatrix4x4> m_tableM, m_trunkM, m_headM, m_neckM, m_otherShoulderM;
    vtkSmartPointer<vtkMatrix4x4> m_shoulderM, m_elbowM, m_wristM, m_upperArmM, m_forearmM, m_handM;
    vtkSmartPointer<vtkMatrix4x4> m_handleM, m_ghostM, m_arrowShaftM, m_arrowHeadM, m_centreMarkM;
    std::vector<vtkSmartPointer<vtkActor>> m_targetActors;
    std::vector<Eigen::Vector3d> m_targetTops_r;

    core::ArmSide m_side = core::ArmSide::Right;
    double m_shoulderWidthM = 0.38;
    Compensation m_level = Compensation::None;
    bool m_referenceVisible = true;
    bool m_haveReference = false;
    int m_highlighted = -1;
    double m_tableTopZ = 0.0;
    Eigen::Vector3d m_exerciseCentre_r = Eigen::Vector3d(0.0, 0.45, 0.10);
    double m_exerciseRadiusM = 0.18;
    Eigen::Vector3d m_shoulder_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_reference_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_handle_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_otherShoulder_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_headTop_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_elbow_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_wrist_r = Eigen::Vector3d::Zero();
    Eigen::Vector3d m_facing_r = Eigen::Vector3d::UnitY();  ///< patient's forward, horizontal unit
};

}  // namespace armrehab::ui
