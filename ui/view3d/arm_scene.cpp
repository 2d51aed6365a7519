// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/view3d/arm_scene.h"

#include <vtkActor.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCubeSource.h>
#include <vtkLineSource.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTubeFilter.h>

namespace armrehab::ui {
namespace {

vtkSmartPointer<vtkActor> makeActor(vtkAlgorithm* source, double r, double g, double b) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(source->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(r, g, b);
    return actor;
}

vtkSmartPointer<vtkSphereSource> makeJoint(double radiusM) {
    auto sphere = vtkSmartPointer<vtkSphereSource>::New();
    sphere->SetRadius(radiusM);
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(16);
    return sphere;
}

}  // namespace

ArmScene::ArmScene() {
    m_renderer->SetBackground(0.93, 0.95, 0.97);
    m_renderer->SetBackground2(0.78, 0.84, 0.90);
    m_renderer->GradientBackgroundOn();

    // The robot's table: 1.0 m × 0.8 m, its top at z = 0 of the robot frame.
    vtkNew<vtkCubeSource> table;
    table->SetBounds(-0.5, 0.5, 0.0, 0.8, -0.03, 0.0);
    m_table = makeActor(table, 0.72, 0.62, 0.50);
    m_renderer->AddActor(m_table);

    m_shoulder = makeJoint(0.030);
    m_elbow = makeJoint(0.025);
    m_wrist = makeJoint(0.022);
    m_shoulderActor = makeActor(m_shoulder, 0.20, 0.45, 0.80);
    m_renderer->AddActor(m_shoulderActor);
    m_renderer->AddActor(makeActor(m_elbow, 0.20, 0.45, 0.80));
    m_renderer->AddActor(makeActor(m_wrist, 0.20, 0.45, 0.80));

    m_upperArm = vtkSmartPointer<vtkLineSource>::New();
    m_forearm = vtkSmartPointer<vtkLineSource>::New();
    for (vtkLineSource* line : {m_upperArm.Get(), m_forearm.Get()}) {
        vtkNew<vtkTubeFilter> tube;
        tube->SetInputConnection(line->GetOutputPort());
        tube->SetRadius(0.018);
        tube->SetNumberOfSides(20);
        tube->CappingOn();
        m_renderer->AddActor(makeActor(tube, 0.95, 0.80, 0.65));
    }

    vtkNew<vtkAxesActor> axes;
    axes->SetTotalLength(0.1, 0.1, 0.1);
    axes->SetAxisLabels(false);
    m_renderer->AddActor(axes);

    // Reference posture of a right arm (upper arm down, elbow at 90°, hand on the
    // handle 0.10 m above the table) until live data arrive.
    setArmPoints({0.18, 0.05, 0.42}, {0.18, 0.05, 0.10}, {0.18, 0.30, 0.10});
    resetCamera();
}

ArmScene::~ArmScene() = default;

vtkRenderer* ArmScene::renderer() const { return m_renderer.Get(); }

void ArmScene::setArmPoints(const Eigen::Vector3d& shoulder_r, const Eigen::Vector3d& elbow_r,
                            const Eigen::Vector3d& wrist_r) {
    m_shoulder->SetCenter(shoulder_r.data());
    m_elbow->SetCenter(elbow_r.data());
    m_wrist->SetCenter(wrist_r.data());
    m_upperArm->SetPoint1(shoulder_r.data());
    m_upperArm->SetPoint2(elbow_r.data());
    m_forearm->SetPoint1(elbow_r.data());
    m_forearm->SetPoint2(wrist_r.data());
}

void ArmScene::setCompensationAlert(bool alert) {
    if (alert) {
        m_shoulderActor->GetProperty()->SetColor(0.85, 0.15, 0.10);
    } else {
        m_shoulderActor->GetProperty()->SetColor(0.20, 0.45, 0.80);
    }
}

void ArmScene::resetCamera() {
    vtkCamera* camera = m_renderer->GetActiveCamera();
    camera->SetFocalPoint(0.0, 0.35, 0.0);
    camera->SetPosition(0.9, -0.9, 0.8);
    camera->SetViewUp(0.0, 0.0, 1.0);
    m_renderer->ResetCameraClippingRange();
}

}  // namespace armrehab::ui
