// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The 3D view area of the main window: the live VTK arm view when OpenGL is
// available, otherwise a clear, non-blocking fallback that explains why and
// tells the therapist that everything else (angles, alerts, recording) works.

#include <QWidget>

#include <memory>

class QLabel;

namespace armrehab::ui {

class ArmScene;
class VtkViewWidget;

class View3DPanel : public QWidget {
    Q_OBJECT

public:
    explicit View3DPanel(QWidget* parent = nullptr);
    ~View3DPanel() override;

    /// True when the VTK view is hosted, false when the fallback is shown.
    bool hasLiveView() const { return m_view != nullptr; }
    /// The hosted view, or nullptr in fallback mode.
    VtkViewWidget* view() const { return m_view; }
    /// The scene, or nullptr in fallback mode.
    ArmScene* scene() const { return m_scene.get(); }

public slots:
    /// Resets the camera to the default clinical view (no-op in fallback mode).
    void resetCamera();

private:
    std::unique_ptr<ArmScene> m_scene;
    VtkViewWidget* m_view = nullptr;
    QLabel* m_fallback = nullptr;
};

}  // namespace armrehab::ui
