// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The VTK scene of the 3D view: the robot's table, the reconstructed arm
// (shoulder, elbow and wrist joints joined by the upper-arm and forearm
// segments) and the robot frame axes. Coordinates are in the robot frame `r`
// (metres, z up; docs/conventions.md).

#include <Eigen/Core>

#include <vtkNew.h>
#include <vtkSmartPointer.h>

class vtkActor;
class vtkLineSource;
class vtkRenderer;
class vtkSphereSource;

namespace armrehab::ui {

class ArmScene {
public:
    ArmScene();
    ~ArmScene();
    ArmScene(const ArmScene&) = delete;
    ArmScene& operator=(const ArmScene&) = delete;

    /// The renderer to add to a render window.
    vtkRenderer* renderer() const;

    /// Places the arm. Points in the robot frame `r`, metres.
    void setArmPoints(const Eigen::Vector3d& shoulder_r, const Eigen::Vector3d& elbow_r,
                      const Eigen::Vector3d& wrist_r);

    /// Colours the trunk marker: false = normal, true = compensation alert.
    void setCompensationAlert(bool alert);

    /// Resets the camera to the clinician's default view (behind and above the patient).
    void resetCamera();

private:
    vtkNew<vtkRenderer> m_renderer;
    vtkSmartPointer<vtkActor> m_table;
    vtkSmartPointer<vtkActor> m_shoulderActor;
    vtkSmartPointer<vtkSphereSource> m_shoulder;
    vtkSmartPointer<vtkSphereSource> m_elbow;
    vtkSmartPointer<vtkSphereSource> m_wrist;
    vtkSmartPointer<vtkLineSource> m_upperArm;
    vtkSmartPointer<vtkLineSource> m_forearm;
};

}  // namespace armrehab::ui
