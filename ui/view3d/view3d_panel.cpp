// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/view3d/view3d_panel.h"

#include "ui/view3d/arm_scene.h"
#include "ui/view3d/gl_support.h"
#include "ui/view3d/vtk_view_widget.h"

#include <QLabel>
#include <QVBoxLayout>

#include <vtkRenderer.h>

namespace armrehab::ui {

View3DPanel::View3DPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);

    const OpenGlSupport& gl = openGlSupport();
    if (gl.available) {
        m_scene = std::make_unique<ArmScene>();
        m_view = new VtkViewWidget(this);
        m_view->setObjectName(QStringLiteral("view3dLive"));
        m_view->setMinimumSize(320, 240);
        m_view->renderWindow()->AddRenderer(m_scene->renderer());
        m_view->setToolTip(tr("Drag to rotate, right-drag or wheel to zoom, middle-drag to pan. "
                              "Press Home to reset the view."));
        layout->addWidget(m_view);
    } else {
        m_fallback = new QLabel(this);
        m_fallback->setObjectName(QStringLiteral("view3dFallback"));
        m_fallback->setAlignment(Qt::AlignCenter);
        m_fallback->setWordWrap(true);
        m_fallback->setFrameShape(QFrame::StyledPanel);
        m_fallback->setMinimumSize(320, 240);
        m_fallback->setText(tr("<b>3D view unavailable</b><br>%1<br><br>"
                               "Joint angles, alerts and recording keep working; "
                               "the 3D arm is shown when the application runs on a display with "
                               "OpenGL 3.2 or later.")
                                .arg(gl.reason.toHtmlEscaped()));
        layout->addWidget(m_fallback);
    }
}

View3DPanel::~View3DPanel() {
    // The view (a child widget) must release its GL resources before the scene
    // it renders is destroyed.
    delete m_view;
    m_view = nullptr;
}

void View3DPanel::resetCamera() {
    if (!m_scene) return;
    m_scene->resetCamera();
    m_view->renderNow();
}

}  // namespace armrehab::ui
