// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/view3d/vtk_view_widget.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QWheelEvent>

#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRendererCollection.h>

#include <algorithm>
#include <cmath>

namespace armrehab::ui {
namespace {

/// Trackball camera (left drag rotates, right drag / wheel zooms, middle drag
/// pans) without the style's one-letter keys: 'a' switches to moving the
/// actors themselves, 'w' to wireframe, '3' to stereo, 'r' refits the camera,
/// 'e'/'q' exit — surprises a therapist must not meet by typing in the view.
class CameraOnlyTrackballStyle : public vtkInteractorStyleTrackballCamera {
public:
    static CameraOnlyTrackballStyle* New();
    vtkTypeMacro(CameraOnlyTrackballStyle, vtkInteractorStyleTrackballCamera)
    void OnChar() override {}
};
vtkStandardNewMacro(CameraOnlyTrackballStyle)

}  // namespace

VtkViewWidget::VtkViewWidget(QWidget* parent) : QOpenGLWidget(parent) {
    // VTK must not render before Qt has a context: Render() is a no-op while
    // ReadyForRendering is false (the interactor's Initialize() calls it).
    m_renderWindow->SetReadyForRendering(false);
    // VTK renders into its own FBOs; we blit into the widget's FBO in paintGL().
    m_renderWindow->SetFrameBlitModeToNoBlit();
    m_renderWindow->SetMultiSamples(0);
    m_interactor->SetRenderWindow(m_renderWindow);
    vtkNew<CameraOnlyTrackballStyle> style;
    m_interactor->SetInteractorStyle(style);
    m_interactor->Initialize();
    // No VTK timers are used by the trackball style or our scene, so the
    // interactor's CreateTimerEvent is deliberately not bridged to QTimer.
    m_interactor->EnableRenderOff();  // rendering is driven by renderNow()/paintGL()

    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setUpdateBehavior(QOpenGLWidget::NoPartialUpdate);
    // resized() (unlike resizeGL) also fires when the device-pixel ratio changes.
    connect(this, &QOpenGLWidget::resized, this, &VtkViewWidget::updateSize);
}

VtkViewWidget::~VtkViewWidget() {
    makeCurrent();
    cleanupGl();
    // ~QOpenGLWidget destroys the context after this object is gone: it must
    // not call back into cleanupGl() then.
    if (QOpenGLContext* ctx = context()) disconnect(ctx, nullptr, this, nullptr);
    doneCurrent();
    // The interactor holds the window; break the cycle explicitly.
    m_interactor->SetRenderWindow(nullptr);
    m_interactor->SetInteractorStyle(nullptr);
    auto* renderers = m_renderWindow->GetRenderers();
    while (renderers->GetNumberOfItems() > 0) {
        m_renderWindow->RemoveRenderer(renderers->GetFirstRenderer());
    }
}

vtkGenericOpenGLRenderWindow* VtkViewWidget::renderWindow() const { return m_renderWindow.Get(); }

vtkGenericRenderWindowInteractor* VtkViewWidget::interactor() const { return m_interactor.Get(); }

void VtkViewWidget::renderNow() {
    if (!m_glInitialized) {
        m_renderPending = true;
        update();
        return;
    }
    m_renderWindow->Render();  // onFrame() schedules the repaint
}

void VtkViewWidget::requestRender() {
    m_renderPending = true;
    update();
}

void VtkViewWidget::setRenderScale(double scale) {
    const double clamped = std::clamp(scale, 0.25, 1.0);
    if (clamped == m_renderScale) return;
    m_renderScale = clamped;
    updateSize();
    update();
}

void VtkViewWidget::initializeGL() {
    if (m_glInitialized) cleanupGl();  // a new context after reparenting

    m_renderWindow->GetState()->Reset();
    m_renderWindow->GetState()->vtkglDepthFunc(GL_LEQUAL);
    m_renderWindow->GetState()->vtkglEnable(GL_DEPTH_TEST);

    m_makeCurrentTag = m_renderWindow->AddObserver(vtkCommand::WindowMakeCurrentEvent, this,
                                                   &VtkViewWidget::onMakeCurrent);
    m_isCurrentTag =
        m_renderWindow->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &VtkViewWidget::onIsCurrent);
    m_frameTag = m_renderWindow->AddObserver(vtkCommand::WindowFrameEvent, this, &VtkViewWidget::onFrame);

    m_renderWindow->SetUseOffScreenBuffers(false);
    m_renderWindow->SetForceMaximumHardwareLineWidth(1);
    m_renderWindow->SetReadyForRendering(true);
    m_renderWindow->SetOwnContext(0);
    m_renderWindow->OpenGLInitContext();
    m_glInitialized = true;

    updateSize();
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &VtkViewWidget::cleanupGl,
            static_cast<Qt::ConnectionType>(Qt::DirectConnection | Qt::UniqueConnection));
}

void VtkViewWidget::updateSize() {
    const double dpr = devicePixelRatioF();
    const double scale = dpr * m_renderScale;
    const int widthPx = std::max(1, static_cast<int>(std::lround(width() * scale)));
    const int heightPx = std::max(1, static_cast<int>(std::lround(height() * scale)));
    m_interactor->UpdateSize(widthPx, heightPx);  // also resizes the window
    if (const QScreen* s = screen()) {
        const QSize screenPx = s->size() * dpr;
        m_renderWindow->SetScreenSize(screenPx.width(), screenPx.height());
    }
    m_renderWindow->SetDPI(std::max(1, static_cast<int>(std::lround(72.0 * scale))));
    m_renderPending = true;
}

void VtkViewWidget::paintGL() {
    if (!m_glInitialized) return;
    vtkOpenGLState* state = m_renderWindow->GetState();
    state->Reset();
    state->Push();
    state->vtkglDepthFunc(GL_LEQUAL);
    state->vtkglEnable(GL_DEPTH_TEST);

    if (m_renderPending && !m_inPaint) {
        m_inPaint = true;
        m_renderWindow->Render();
        m_inPaint = false;
        m_renderPending = false;
    }
    ++m_framesPainted;

    // A render may have switched contexts (e.g. a progress dialog repainting).
    makeCurrent();
    QOpenGLExtraFunctions* gl = context()->extraFunctions();
    gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
    const GLenum drawBuffer = GL_COLOR_ATTACHMENT0;
    gl->glDrawBuffers(1, &drawBuffer);
    const GLboolean scissorWasOn = gl->glIsEnabled(GL_SCISSOR_TEST);
    gl->glDisable(GL_SCISSOR_TEST);  // scissoring would clip the blit

    int sourceSize[2] = {0, 0};
    m_renderWindow->GetRenderFramebuffer()->GetLastSize(sourceSize);
    const double dpr = devicePixelRatioF();
    m_renderWindow->BlitDisplayFramebuffer(
        0, 0, 0, sourceSize[0], sourceSize[1], 0, 0, static_cast<int>(std::lround(width() * dpr)),
        static_cast<int>(std::lround(height() * dpr)), GL_COLOR_BUFFER_BIT, GL_LINEAR);

    // Opaque alpha: otherwise Mesa composes the view see-through over the
    // window. A scene that is opaque already needs no extra full-size pass.
    if (!m_sceneOpaque) {
        gl->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
        gl->glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        gl->glClear(GL_COLOR_BUFFER_BIT);
        gl->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
    if (scissorWasOn == GL_TRUE) gl->glEnable(GL_SCISSOR_TEST);
    state->Pop();
}

void VtkViewWidget::cleanupGl() {
    if (!m_glInitialized) return;
    // Release VTK's GL objects while Qt's context is still current.
    if (QOpenGLContext* ctx = context(); ctx != nullptr && QOpenGLContext::currentContext() != ctx) {
        makeCurrent();
    }
    m_renderWindow->RemoveObserver(m_makeCurrentTag);
    m_renderWindow->RemoveObserver(m_isCurrentTag);
    m_renderWindow->RemoveObserver(m_frameTag);
    m_renderWindow->Finalize();
    m_renderWindow->SetReadyForRendering(false);
    m_glInitialized = false;
    m_renderPending = true;
}

void VtkViewWidget::onMakeCurrent(vtkObject*, unsigned long, void*) {
    // Not QOpenGLWidget::makeCurrent(): that would also rebind Qt's FBO in the
    // middle of VTK's render passes.
    if (QOpenGLContext* ctx = context(); ctx != nullptr && ctx->surface() != nullptr) {
        ctx->makeCurrent(ctx->surface());
    }
}

void VtkViewWidget::onIsCurrent(vtkObject*, unsigned long, void* callData) {
    auto* isCurrent = static_cast<bool*>(callData);
    *isCurrent = QOpenGLContext::currentContext() == context() && context() != nullptr;
}

void VtkViewWidget::onFrame(vtkObject*, unsigned long, void*) {
    // Back-buffer-only renders (hardware picking) must not reach the screen.
    if (m_renderWindow->GetDoubleBuffer() && !m_renderWindow->GetSwapBuffers()) return;
    ++m_framesRendered;
    m_renderPending = false;
    if (!m_inPaint) update();
}

// --- events: Qt → VTK ------------------------------------------------------

void VtkViewWidget::setMouseInfo(const QPointF& position, Qt::KeyboardModifiers modifiers, int repeat) {
    const double dpr = devicePixelRatioF() * m_renderScale;  // widget → VTK window pixels
    m_interactor->SetEventInformationFlipY(static_cast<int>(std::lround(position.x() * dpr)),
                                           static_cast<int>(std::lround(position.y() * dpr)),
                                           (modifiers & Qt::ControlModifier) ? 1 : 0,
                                           (modifiers & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
    m_interactor->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

bool VtkViewWidget::event(QEvent* e) {
    if (e->type() == QEvent::Enter) m_interactor->EnterEvent();
    if (e->type() == QEvent::Leave) m_interactor->LeaveEvent();
    return QOpenGLWidget::event(e);
}

void VtkViewWidget::mousePressEvent(QMouseEvent* e) {
    setMouseInfo(e->position(), e->modifiers(), 0);
    switch (e->button()) {
        case Qt::LeftButton: m_interactor->LeftButtonPressEvent(); break;
        case Qt::MiddleButton: m_interactor->MiddleButtonPressEvent(); break;
        case Qt::RightButton: m_interactor->RightButtonPressEvent(); break;
        default: break;
    }
    renderNow();
}

void VtkViewWidget::mouseDoubleClickEvent(QMouseEvent* e) {
    setMouseInfo(e->position(), e->modifiers(), 1);
    if (e->button() == Qt::LeftButton) m_interactor->LeftButtonPressEvent();
    renderNow();
}

void VtkViewWidget::mouseMoveEvent(QMouseEvent* e) {
    setMouseInfo(e->position(), e->modifiers(), 0);
    m_interactor->MouseMoveEvent();
    if (e->buttons() != Qt::NoButton) renderNow();
}

void VtkViewWidget::mouseReleaseEvent(QMouseEvent* e) {
    setMouseInfo(e->position(), e->modifiers(), 0);
    switch (e->button()) {
        case Qt::LeftButton: m_interactor->LeftButtonReleaseEvent(); break;
        case Qt::MiddleButton: m_interactor->MiddleButtonReleaseEvent(); break;
        case Qt::RightButton: m_interactor->RightButtonReleaseEvent(); break;
        default: break;
    }
    renderNow();
}

void VtkViewWidget::wheelEvent(QWheelEvent* e) {
    setMouseInfo(e->position(), e->modifiers(), 0);
    m_wheelAccumulator += e->angleDelta().y();
    // One VTK step per notch (120 units), however the device splits them.
    while (m_wheelAccumulator >= 120) {
        m_interactor->MouseWheelForwardEvent();
        m_wheelAccumulator -= 120;
    }
    while (m_wheelAccumulator <= -120) {
        m_interactor->MouseWheelBackwardEvent();
        m_wheelAccumulator += 120;
    }
    e->accept();
    renderNow();
}

void VtkViewWidget::keyPressEvent(QKeyEvent* e) {
    const QByteArray text = e->text().toLatin1();
    const char ascii = text.isEmpty() ? '\0' : text.at(0);
    m_interactor->SetKeyEventInformation((e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                         (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, ascii,
                                         e->isAutoRepeat() ? 1 : 0, nullptr);
    m_interactor->KeyPressEvent();
    if (ascii != '\0') m_interactor->CharEvent();
    renderNow();
}

void VtkViewWidget::keyReleaseEvent(QKeyEvent* e) {
    const QByteArray text = e->text().toLatin1();
    const char ascii = text.isEmpty() ? '\0' : text.at(0);
    m_interactor->SetKeyEventInformation((e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                         (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, ascii, 0, nullptr);
    m_interactor->KeyReleaseEvent();
}

}  // namespace armrehab::ui
