// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The 3D view area of the main window: the live VTK arm view when OpenGL is
// available, otherwise a clear, non-blocking fallback that explains why and
// tells the therapist that everything else (angles, alerts, recording) works.
//
// Above the view: camera preset buttons (Therapist 1, Side 2, Top 3 — the
// keys work while the panel has focus; cameraActions() lets a window add them
// to a menu) and the legend of the arm colours.

#include "ui/view3d/arm_scene.h"

#include <QList>
#include <QWidget>

#include <memory>

class QAction;
class QLabel;

namespace armrehab::ui {

class VtkViewWidget;
struct ArmFrame;

class View3DPanel : public QWidget {
    Q_OBJECT

public:
    explicit View3DPanel(QWidget* parent = nullptr);
    ~View3DPanel() override;

    /// True when the VTK view is hosted, false when the fallback is shown.
    bool hasLiveView() const { return m_view != nullptr; }
    /// The hosted view, or nullptr in fallback mode.
    VtkViewWidget* view() const { return m_view; }
    /// The scene; in fallback mode too (it is not drawn then, but holds the
    /// pose and colours a view would show).
    ArmScene* scene() const { return m_scene.get(); }

    /// The three camera preset actions (Therapist, Side, Top), in that order;
    /// disabled in fallback mode.
    QList<QAction*> cameraActions() const { return m_cameraActions; }

    /// Shows one reconstructed instant: places the scene and schedules a render.
    /// Frames arriving faster than the screen refreshes coalesce (the newest is
    /// drawn). Invalid frames keep the last pose. GUI thread; in fallback mode
    /// only the scene is placed (nothing is drawn).
    void showFrame(const ArmFrame& frame);
    /// Arm colour by compensation level (the thresholds are the caller's).
    void setCompensationLevel(ArmScene::Compensation level);
    /// The session's roulette and arm (see ArmScene).
    void setExercise(const core::ExerciseInfo& exercise);
    void setHighlightedTarget(int index);
    void setArmSide(core::ArmSide side);
    /// Schedules a render of the current scene (coalesced).
    void requestRender();

public slots:
    /// Puts the camera at a preset (no-op in fallback mode).
    void setCameraPreset(armrehab::ui::ArmScene::CameraPreset preset);
    /// Resets the camera to the therapist's view (no-op in fallback mode).
    void resetCamera();

    /// About 100 × 70 average characters: the share of a splitter the view
    /// asks for (its wrapping legend no longer does).
    QSize sizeHint() const override;

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();

    std::unique_ptr<ArmScene> m_scene;
    VtkViewWidget* m_view = nullptr;
    QLabel* m_fallback = nullptr;
    QLabel* m_legend = nullptr;
    QList<QAction*> m_cameraActions;
};

}  // namespace armrehab::ui
