// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/view3d/view3d_panel.h"

#include "ui/live/arm_frame.h"
#include "ui/view3d/gl_support.h"
#include "ui/view3d/vtk_view_widget.h"

#include <QAction>
#include <QColor>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QToolButton>
#include <QVBoxLayout>

#include <vtkRenderer.h>

#include <algorithm>

namespace armrehab::ui {
namespace {

QString hexOf(const ArmScene::Rgb& c) {
    return QColor::fromRgbF(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]))
        .name(QColor::HexRgb);
}

QString swatch(const ArmScene::Rgb& c) {
    return QStringLiteral("<span style=\"color:%1; font-size:large\">&#9632;</span>").arg(hexOf(c));
}

}  // namespace

View3DPanel::View3DPanel(QWidget* parent) : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);

    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(4, 2, 4, 0);
    const std::array<ArmScene::CameraPreset, 3> presets = {
        ArmScene::CameraPreset::Therapist, ArmScene::CameraPreset::Side, ArmScene::CameraPreset::Top};
    const std::array<const char*, 3> names = {"view3dTherapistView", "view3dSideView", "view3dTopView"};
    const std::array<Qt::Key, 3> keys = {Qt::Key_1, Qt::Key_2, Qt::Key_3};
    for (std::size_t i = 0; i < presets.size(); ++i) {
        auto* action = new QAction(this);
        action->setObjectName(QString::fromLatin1(names[i]));
        action->setShortcut(QKeySequence(keys[i]));
        action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        const ArmScene::CameraPreset preset = presets[i];
        connect(action, &QAction::triggered, this, [this, preset] { setCameraPreset(preset); });
        addAction(action);
        m_cameraActions.append(action);
        auto* button = new QToolButton(this);
        button->setDefaultAction(action);
        button->setToolButtonStyle(Qt::ToolButtonTextOnly);
        bar->addWidget(button);
    }
    m_legend = new QLabel(this);
    m_legend->setObjectName(QStringLiteral("view3dLegend"));
    m_legend->setTextFormat(Qt::RichText);
    // Wraps: on one line the Spanish legend alone needed 822 px and widened
    // the panel, squeezing the game beside it at 1366 px.
    m_legend->setWordWrap(true);
    bar->addSpacing(12);
    bar->addWidget(m_legend, 1);
    layout->addLayout(bar);

    // The scene exists in fallback mode too (VTK objects without a window: no
    // OpenGL call): it keeps the pose and the colours a view would draw, so the
    // window's behaviour (what it would show) is the same and testable offscreen.
    m_scene = std::make_unique<ArmScene>();
    const OpenGlSupport& gl = openGlSupport();
    if (gl.available) {
        m_view = new VtkViewWidget(this);
        m_view->setObjectName(QStringLiteral("view3dLive"));
        m_view->setMinimumSize(320, 240);
        m_view->setRenderScale(defaultViewRenderScale(gl));
        m_view->setSceneOpaque(true);  // ArmScene: background alpha 1, no translucent part
        m_view->renderWindow()->AddRenderer(m_scene->renderer());
        layout->addWidget(m_view, 1);
    } else {
        m_fallback = new QLabel(this);
        m_fallback->setObjectName(QStringLiteral("view3dFallback"));
        m_fallback->setAlignment(Qt::AlignCenter);
        m_fallback->setWordWrap(true);
        m_fallback->setFrameShape(QFrame::StyledPanel);
        m_fallback->setMinimumSize(320, 240);
        layout->addWidget(m_fallback, 1);
        for (QAction* action : m_cameraActions) action->setEnabled(false);
    }
    retranslate();
}

View3DPanel::~View3DPanel() {
    // The view (a child widget) must release its GL resources before the scene
    // it renders is destroyed.
    delete m_view;
    m_view = nullptr;
}

void View3DPanel::retranslate() {
    const std::array<QString, 3> texts = {tr("Therapist"), tr("Side"), tr("Top")};
    const std::array<QString, 3> tips = {
        tr("Therapist's view: behind the patient, above the treated arm (key 1)"),
        tr("Side view, from the treated arm's side (key 2)"),
        tr("Top view, the patient at the bottom of the picture (key 3)")};
    for (int i = 0; i < m_cameraActions.size(); ++i) {
        m_cameraActions[i]->setText(texts[static_cast<std::size_t>(i)]);
        m_cameraActions[i]->setToolTip(tips[static_cast<std::size_t>(i)]);
    }
    QString legend =
        tr("Arm: %1 no compensation %2 caution %3 alert &nbsp; %4 reference shoulder and its displacement")
            .arg(swatch(ArmScene::compensationColour(ArmScene::Compensation::None)),
                 swatch(ArmScene::compensationColour(ArmScene::Compensation::Caution)),
                 swatch(ArmScene::compensationColour(ArmScene::Compensation::Alert)),
                 swatch(ArmScene::ghostColour()));
    // The legend wraps; a swatch stays with the word after it.
    legend.replace(QStringLiteral("</span> "), QStringLiteral("</span>&nbsp;"));
    m_legend->setText(legend);
    if (m_view) {
        m_view->setToolTip(tr("Drag to rotate, right-drag or wheel to zoom, middle-drag to pan. "
                              "Press Home to reset the view."));
    }
    if (m_fallback) {
        m_fallback->setText(tr("<b>3D view unavailable</b><br>%1<br><br>"
                               "Joint angles, alerts and recording keep working; "
                               "the 3D arm is shown when the application runs on a display with "
                               "OpenGL 3.2 or later.")
                                .arg(openGlSupport().reason().toHtmlEscaped()));
    }
}

QSize View3DPanel::sizeHint() const {
    const int em = std::max(1, fontMetrics().averageCharWidth());
    return QSize(100 * em, 70 * em).expandedTo(minimumSizeHint());
}

void View3DPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void View3DPanel::showFrame(const ArmFrame& frame) {
    if (!m_scene || !frame.valid) return;
    m_scene->setFrame(frame);
    requestRender();
}

void View3DPanel::setCompensationLevel(ArmScene::Compensation level) {
    if (!m_scene || level == m_scene->compensationLevel()) return;
    m_scene->setCompensationLevel(level);
    requestRender();
}

void View3DPanel::setExercise(const core::ExerciseInfo& exercise) {
    if (!m_scene) return;
    m_scene->setExercise(exercise);
    requestRender();
}

void View3DPanel::setHighlightedTarget(int index) {
    if (!m_scene) return;
    m_scene->setHighlightedTarget(index);
    requestRender();
}

void View3DPanel::setArmSide(core::ArmSide side) {
    if (!m_scene) return;
    m_scene->setArmSide(side);
    requestRender();
}

void View3DPanel::requestRender() {
    if (!m_view) return;
    // The clipping planes follow the arm in ArmScene::setFrame() already.
    m_view->requestRender();
}

void View3DPanel::setCameraPreset(ArmScene::CameraPreset preset) {
    if (!m_scene) return;
    m_scene->setCameraPreset(preset);
    if (m_view) m_view->renderNow();
}

void View3DPanel::resetCamera() { setCameraPreset(ArmScene::CameraPreset::Therapist); }

}  // namespace armrehab::ui
