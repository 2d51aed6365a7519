// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/view3d/vtk_view_widget.h"

#include <QApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QPainter>
#include <QPlatformSurfaceEvent>
#include <QTimer>
#include <QToolTip>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <QWindow>

#include <vtkCommand.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRendererCollection.h>

#include <algorithm>
#include <cmath>
#include <memory>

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

/// How long the pointer rests on the view before its tooltip shows (Qt's
/// widgets wait about as long; the embedded window gets no QEvent::ToolTip).
constexpr int kToolTipDelayMs = 700;

}  // namespace

// --- the embedded native window ----------------------------------------------

/// The native child window: owns the OpenGL context, the VTK render window and
/// its interactor; renders, presents, and translates mouse events. Keys come
/// through the host widget (the window never takes the keyboard focus).
class VtkViewWidget::Surface : public QWindow {
public:
    explicit Surface(VtkViewWidget* host);
    ~Surface() override;

    vtkGenericOpenGLRenderWindow* renderWindow() const { return m_renderWindow.Get(); }
    vtkGenericRenderWindowInteractor* interactor() const { return m_interactor.Get(); }

    void renderNow();
    void requestRender();
    void setRenderScale(double scale);
    double renderScale() const { return m_renderScale; }
    void setSceneOpaque(bool opaque) { m_sceneOpaque = opaque; }
    bool sceneOpaque() const { return m_sceneOpaque; }
    QImage grab();
    quint64 framesRendered() const { return m_framesRendered; }
    quint64 framesPainted() const { return m_framesPainted; }

    /// The host's size changed (or its device-pixel ratio): resizes VTK's window.
    void updateSize();
    void forwardKey(QKeyEvent* event, bool press);

protected:
    bool event(QEvent* event) override;
    void exposeEvent(QExposeEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

private:
    bool ensureGl();
    bool makeContextCurrent();
    QSurface* currentSurface();
    QSize targetSizePx() const;
    /// Renders if the scene changed; VTK's GL state is pushed by the caller.
    void renderIfPending();
    /// updateSize, VTK's GL state reset and pushed for the scene, then
    /// renderIfPending; the caller pops the returned state after its blit.
    vtkOpenGLState* renderInPushedState();
    /// Blits VTK's last frame into `fbo` (0: the window's back buffer),
    /// stretched to `sizePx`, then makes alpha opaque unless the scene is.
    void blitTo(unsigned int fbo, const QSize& sizePx);
    void present();
    void releaseGl();
    void setMouseInfo(const QPointF& position, Qt::KeyboardModifiers modifiers, int repeat);
    void hideToolTip();

    void onMakeCurrent(vtkObject* caller, unsigned long eventId, void* callData);
    void onIsCurrent(vtkObject* caller, unsigned long eventId, void* callData);
    void onFrame(vtkObject* caller, unsigned long eventId, void* callData);

    VtkViewWidget* m_host;
    vtkNew<vtkGenericOpenGLRenderWindow> m_renderWindow;
    vtkNew<vtkGenericRenderWindowInteractor> m_interactor;
    std::unique_ptr<QOpenGLContext> m_context;
    /// Where the context is made current while the native window does not
    /// exist (never shown, or destroyed): VTK's objects live in the context,
    /// not in the surface, so they survive.
    std::unique_ptr<QOffscreenSurface> m_offscreen;
    QTimer m_toolTipTimer;
    QPoint m_toolTipGlobalPos;
    unsigned long m_makeCurrentTag = 0;
    unsigned long m_isCurrentTag = 0;
    unsigned long m_frameTag = 0;
    QSize m_vtkSizePx;
    bool m_surfaceAlive = false;
    bool m_glInitialized = false;
    bool m_glFailed = false;
    bool m_renderPending = true;
    bool m_inRender = false;
    int m_wheelAccumulator = 0;
    double m_renderScale = 1.0;
    bool m_sceneOpaque = false;
    quint64 m_framesRendered = 0;
    quint64 m_framesPainted = 0;
};

VtkViewWidget::Surface::Surface(VtkViewWidget* host) : m_host(host) {
    setSurfaceType(QSurface::OpenGLSurface);
    // preInitializeGraphics()'s format (OpenGL 3.2 core), without alpha: the
    // window is opaque on screen, whatever a compositor would do with alpha.
    QSurfaceFormat fmt = QSurfaceFormat::defaultFormat();
    fmt.setAlphaBufferSize(0);
    setFormat(fmt);
    // Qt would otherwise activate the embedded window on a click and clear the
    // focus widget (QWindowContainer), which disables the panel's shortcuts.
    setFlag(Qt::WindowDoesNotAcceptFocus, true);

    // VTK must not render before there is a context: Render() is a no-op while
    // ReadyForRendering is false (the interactor's Initialize() calls it).
    m_renderWindow->SetReadyForRendering(false);
    // VTK renders into its own FBOs; blitTo() copies the result out.
    m_renderWindow->SetFrameBlitModeToNoBlit();
    m_renderWindow->SetMultiSamples(0);
    m_interactor->SetRenderWindow(m_renderWindow);
    vtkNew<CameraOnlyTrackballStyle> style;
    m_interactor->SetInteractorStyle(style);
    m_interactor->Initialize();
    // No VTK timers are used by the trackball style or our scene, so the
    // interactor's CreateTimerEvent is deliberately not bridged to QTimer.
    m_interactor->EnableRenderOff();  // rendering is driven by renderNow()/present()

    m_toolTipTimer.setSingleShot(true);
    m_toolTipTimer.setInterval(kToolTipDelayMs);
    QObject::connect(&m_toolTipTimer, &QTimer::timeout, this, [this] {
        if (!m_host->toolTip().isEmpty()) QToolTip::showText(m_toolTipGlobalPos, m_host->toolTip(), m_host);
    });
}

VtkViewWidget::Surface::~Surface() {
    releaseGl();
    // The interactor holds the window; break the cycle explicitly.
    m_interactor->SetRenderWindow(nullptr);
    m_interactor->SetInteractorStyle(nullptr);
    auto* renderers = m_renderWindow->GetRenderers();
    while (renderers->GetNumberOfItems() > 0) {
        m_renderWindow->RemoveRenderer(renderers->GetFirstRenderer());
    }
}

QSurface* VtkViewWidget::Surface::currentSurface() {
    if (m_surfaceAlive) return this;
    if (!m_offscreen) {
        m_offscreen = std::make_unique<QOffscreenSurface>();
        m_offscreen->setFormat(m_context ? m_context->format() : format());
        m_offscreen->create();
    }
    return m_offscreen.get();
}

bool VtkViewWidget::Surface::makeContextCurrent() {
    return m_context && m_context->makeCurrent(currentSurface());
}

bool VtkViewWidget::Surface::ensureGl() {
    if (m_glInitialized) return true;
    if (m_glFailed) return false;
    if (!m_context) {
        m_context = std::make_unique<QOpenGLContext>();
        m_context->setFormat(format());
        if (!m_context->create()) {
            qWarning("VtkViewWidget: no OpenGL context could be created for the 3D view");
            m_glFailed = true;
            return false;
        }
    }
    if (!makeContextCurrent()) {
        qWarning("VtkViewWidget: the 3D view's OpenGL context could not be made current");
        m_glFailed = true;
        return false;
    }
    vtkOpenGLState* state = m_renderWindow->GetState();
    state->Reset();
    state->vtkglDepthFunc(GL_LEQUAL);
    state->vtkglEnable(GL_DEPTH_TEST);

    m_makeCurrentTag = m_renderWindow->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &Surface::onMakeCurrent);
    m_isCurrentTag = m_renderWindow->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &Surface::onIsCurrent);
    m_frameTag = m_renderWindow->AddObserver(vtkCommand::WindowFrameEvent, this, &Surface::onFrame);

    m_renderWindow->SetUseOffScreenBuffers(false);
    m_renderWindow->SetForceMaximumHardwareLineWidth(1);
    m_renderWindow->SetReadyForRendering(true);
    m_renderWindow->SetOwnContext(0);
    m_renderWindow->OpenGLInitContext();
    m_glInitialized = true;
    m_vtkSizePx = QSize();
    updateSize();
    return true;
}

void VtkViewWidget::Surface::releaseGl() {
    m_toolTipTimer.stop();
    if (!m_glInitialized) return;
    // Release VTK's GL objects while the context is current.
    makeContextCurrent();
    m_renderWindow->RemoveObserver(m_makeCurrentTag);
    m_renderWindow->RemoveObserver(m_isCurrentTag);
    m_renderWindow->RemoveObserver(m_frameTag);
    m_renderWindow->Finalize();
    m_renderWindow->SetReadyForRendering(false);
    m_context->doneCurrent();
    m_glInitialized = false;
    m_renderPending = true;
}

QSize VtkViewWidget::Surface::targetSizePx() const {
    const double dpr = m_host->devicePixelRatioF();
    return {std::max(1, static_cast<int>(std::lround(m_host->width() * dpr))),
            std::max(1, static_cast<int>(std::lround(m_host->height() * dpr)))};
}

void VtkViewWidget::Surface::updateSize() {
    const double dpr = m_host->devicePixelRatioF();
    const double scale = dpr * m_renderScale;
    const QSize px(std::max(1, static_cast<int>(std::lround(m_host->width() * scale))),
                   std::max(1, static_cast<int>(std::lround(m_host->height() * scale))));
    if (px == m_vtkSizePx) return;
    m_vtkSizePx = px;
    m_interactor->UpdateSize(px.width(), px.height());  // also resizes the window
    if (const QScreen* s = m_host->screen()) {
        const QSize screenPx = s->size() * dpr;
        m_renderWindow->SetScreenSize(screenPx.width(), screenPx.height());
    }
    // 72 is vtkWindow's default DPI: text actors keep their physical size.
    m_renderWindow->SetDPI(std::max(1, static_cast<int>(std::lround(72.0 * scale))));
    requestRender();
}

void VtkViewWidget::Surface::setRenderScale(double scale) {
    const double clamped = std::clamp(scale, 0.25, 1.0);
    if (clamped == m_renderScale) return;
    m_renderScale = clamped;
    updateSize();
}

void VtkViewWidget::Surface::renderNow() {
    if (!ensureGl()) {
        m_renderPending = true;
        return;
    }
    updateSize();
    m_renderWindow->Render();  // onFrame() schedules the presentation
}

void VtkViewWidget::Surface::requestRender() {
    m_renderPending = true;
    // Coalesced by Qt: one UpdateRequest however often this is called.
    requestUpdate();
}

void VtkViewWidget::Surface::renderIfPending() {
    if (!m_renderPending || m_inRender) return;
    m_inRender = true;
    m_renderWindow->Render();
    m_inRender = false;
    m_renderPending = false;
}

void VtkViewWidget::Surface::blitTo(unsigned int fbo, const QSize& sizePx) {
    vtkOpenGLState* state = m_renderWindow->GetState();
    state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    state->vtkglDrawBuffer(fbo == 0 ? GL_BACK : GL_COLOR_ATTACHMENT0);
    state->vtkglDisable(GL_SCISSOR_TEST);  // scissoring would clip the blit
    state->vtkglViewport(0, 0, sizePx.width(), sizePx.height());
    int sourceSize[2] = {0, 0};
    m_renderWindow->GetRenderFramebuffer()->GetLastSize(sourceSize);
    m_renderWindow->BlitDisplayFramebuffer(0, 0, 0, sourceSize[0], sourceSize[1], 0, 0, sizePx.width(),
                                           sizePx.height(), GL_COLOR_BUFFER_BIT, GL_LINEAR);
    // Opaque alpha, so the picture is never composed see-through (grabs into
    // an RGBA image; windows with alpha). An opaque scene needs no extra pass.
    if (!m_sceneOpaque) {
        state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
        state->vtkglClearColor(0.0, 0.0, 0.0, 1.0);
        state->vtkglClear(GL_COLOR_BUFFER_BIT);
        state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    }
}

vtkOpenGLState* VtkViewWidget::Surface::renderInPushedState() {
    // The context is current. VTK's cached GL state is reset (Qt may have
    // touched the context), pushed with the depth test the scene needs, and
    // the pending render done; the caller blits and then pops the state.
    updateSize();
    vtkOpenGLState* state = m_renderWindow->GetState();
    state->Reset();
    state->Push();
    state->vtkglDepthFunc(GL_LEQUAL);
    state->vtkglEnable(GL_DEPTH_TEST);
    renderIfPending();
    return state;
}

void VtkViewWidget::Surface::present() {
    if (!isExposed() || !m_surfaceAlive || !ensureGl()) return;
    if (!m_context->makeCurrent(this)) return;
    vtkOpenGLState* state = renderInPushedState();
    // A render may have switched contexts (e.g. a progress dialog repainting).
    m_context->makeCurrent(this);
    blitTo(m_context->defaultFramebufferObject(), targetSizePx());
    state->Pop();
    m_context->swapBuffers(this);
    ++m_framesPainted;
    emit m_host->frameSwapped();
}

QImage VtkViewWidget::Surface::grab() {
    if (!ensureGl() || !makeContextCurrent()) return {};
    vtkOpenGLState* state = renderInPushedState();
    makeContextCurrent();
    const QSize sizePx = targetSizePx();
    // An FBO of our own: the window's back buffer is undefined after a swap
    // and not owned at all while the window is hidden or covered.
    QOpenGLFramebufferObject target(sizePx);
    blitTo(target.handle(), sizePx);
    state->Pop();
    QImage image = target.toImage();
    image.setDevicePixelRatio(m_host->devicePixelRatioF());
    return image;
}

bool VtkViewWidget::Surface::event(QEvent* e) {
    switch (e->type()) {
        case QEvent::UpdateRequest:
            present();
            return true;
        case QEvent::PlatformSurface: {
            const auto type = static_cast<QPlatformSurfaceEvent*>(e)->surfaceEventType();
            if (type == QPlatformSurfaceEvent::SurfaceCreated) {
                m_surfaceAlive = true;
            } else if (type == QPlatformSurfaceEvent::SurfaceAboutToBeDestroyed) {
                // Keep VTK's objects: move the context off the dying surface.
                if (m_context && QOpenGLContext::currentContext() == m_context.get()) m_context->doneCurrent();
                m_surfaceAlive = false;
            }
            break;
        }
        case QEvent::Enter: m_interactor->EnterEvent(); break;
        case QEvent::Leave:
            hideToolTip();
            m_interactor->LeaveEvent();
            break;
        default: break;
    }
    return QWindow::event(e);
}

void VtkViewWidget::Surface::exposeEvent(QExposeEvent*) {
    // Shown, uncovered or restored: the back buffer has to be filled again.
    if (isExposed()) present();
}

void VtkViewWidget::Surface::resizeEvent(QResizeEvent*) { updateSize(); }

void VtkViewWidget::Surface::onMakeCurrent(vtkObject*, unsigned long, void*) {
    // On the surface in use (the window, or the offscreen one while it has none).
    if (m_context) m_context->makeCurrent(m_context->surface() != nullptr ? m_context->surface() : currentSurface());
}

void VtkViewWidget::Surface::onIsCurrent(vtkObject*, unsigned long, void* callData) {
    auto* isCurrent = static_cast<bool*>(callData);
    *isCurrent = m_context != nullptr && QOpenGLContext::currentContext() == m_context.get();
}

void VtkViewWidget::Surface::onFrame(vtkObject*, unsigned long, void*) {
    // Back-buffer-only renders (hardware picking) must not reach the screen.
    if (m_renderWindow->GetDoubleBuffer() && !m_renderWindow->GetSwapBuffers()) return;
    ++m_framesRendered;
    m_renderPending = false;
    if (!m_inRender) requestUpdate();  // renderNow(): present the new frame
}

// --- events: Qt → VTK ------------------------------------------------------

void VtkViewWidget::Surface::hideToolTip() {
    m_toolTipTimer.stop();
    if (QToolTip::isVisible()) QToolTip::hideText();
}

void VtkViewWidget::Surface::setMouseInfo(const QPointF& position, Qt::KeyboardModifiers modifiers, int repeat) {
    const double dpr = m_host->devicePixelRatioF() * m_renderScale;  // window → VTK window pixels
    m_interactor->SetEventInformationFlipY(static_cast<int>(std::lround(position.x() * dpr)),
                                           static_cast<int>(std::lround(position.y() * dpr)),
                                           (modifiers & Qt::ControlModifier) ? 1 : 0,
                                           (modifiers & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
    m_interactor->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

void VtkViewWidget::Surface::mousePressEvent(QMouseEvent* e) {
    hideToolTip();
    // The click a widget would take as focus: the host gets the keyboard (and
    // with it the panel's camera shortcuts), its window becomes active.
    if ((m_host->focusPolicy() & Qt::ClickFocus) != 0) m_host->setFocus(Qt::MouseFocusReason);
    if (QWidget* top = m_host->window(); !top->isActiveWindow()) top->activateWindow();
    setMouseInfo(e->position(), e->modifiers(), 0);
    switch (e->button()) {
        case Qt::LeftButton: m_interactor->LeftButtonPressEvent(); break;
        case Qt::MiddleButton: m_interactor->MiddleButtonPressEvent(); break;
        case Qt::RightButton: m_interactor->RightButtonPressEvent(); break;
        default: break;
    }
    requestRender();
}

void VtkViewWidget::Surface::mouseDoubleClickEvent(QMouseEvent* e) {
    setMouseInfo(e->position(), e->modifiers(), 1);
    if (e->button() == Qt::LeftButton) m_interactor->LeftButtonPressEvent();
    requestRender();
}

void VtkViewWidget::Surface::mouseMoveEvent(QMouseEvent* e) {
    setMouseInfo(e->position(), e->modifiers(), 0);
    m_interactor->MouseMoveEvent();
    if (e->buttons() != Qt::NoButton) {
        requestRender();  // the camera moved; renders coalesce to one per update
    } else {
        m_toolTipGlobalPos = e->globalPosition().toPoint();
        m_toolTipTimer.start();
    }
}

void VtkViewWidget::Surface::mouseReleaseEvent(QMouseEvent* e) {
    setMouseInfo(e->position(), e->modifiers(), 0);
    switch (e->button()) {
        case Qt::LeftButton: m_interactor->LeftButtonReleaseEvent(); break;
        case Qt::MiddleButton: m_interactor->MiddleButtonReleaseEvent(); break;
        case Qt::RightButton: m_interactor->RightButtonReleaseEvent(); break;
        default: break;
    }
    requestRender();
}

void VtkViewWidget::Surface::wheelEvent(QWheelEvent* e) {
    hideToolTip();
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
    requestRender();
}

void VtkViewWidget::Surface::forwardKey(QKeyEvent* e, bool press) {
    const QByteArray text = e->text().toLatin1();
    const char ascii = text.isEmpty() ? '\0' : text.at(0);
    m_interactor->SetKeyEventInformation((e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                         (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, ascii,
                                         press && e->isAutoRepeat() ? 1 : 0, nullptr);
    if (press) {
        m_interactor->KeyPressEvent();
        if (ascii != '\0') m_interactor->CharEvent();
        requestRender();
    } else {
        m_interactor->KeyReleaseEvent();
    }
}

// --- the host widget -----------------------------------------------------------

VtkViewWidget::VtkViewWidget(QWidget* parent) : QWidget(parent), m_surface(new Surface(this)) {
    m_container = QWidget::createWindowContainer(m_surface, this);
    m_container->setObjectName(QStringLiteral("vtkViewContainer"));
    m_container->setFocusPolicy(Qt::NoFocus);  // the focus stays on this widget (see the header)
    m_container->installEventFilter(this);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_container);
    setFocusPolicy(Qt::StrongFocus);
}

VtkViewWidget::~VtkViewWidget() {
    // The container owns the surface; its destruction releases VTK's GL
    // objects while the context still exists.
    delete m_container;
    m_container = nullptr;
    m_surface = nullptr;
}

vtkGenericOpenGLRenderWindow* VtkViewWidget::renderWindow() const { return m_surface->renderWindow(); }
vtkGenericRenderWindowInteractor* VtkViewWidget::interactor() const { return m_surface->interactor(); }
QWindow* VtkViewWidget::viewWindow() const { return m_surface; }
void VtkViewWidget::renderNow() { m_surface->renderNow(); }
void VtkViewWidget::requestRender() { m_surface->requestRender(); }
void VtkViewWidget::setRenderScale(double scale) { m_surface->setRenderScale(scale); }
double VtkViewWidget::renderScale() const { return m_surface->renderScale(); }
void VtkViewWidget::setSceneOpaque(bool opaque) { m_surface->setSceneOpaque(opaque); }
bool VtkViewWidget::sceneOpaque() const { return m_surface->sceneOpaque(); }
QImage VtkViewWidget::grabFramebuffer() { return m_surface->grab(); }
quint64 VtkViewWidget::framesRendered() const { return m_surface->framesRendered(); }
quint64 VtkViewWidget::framesPainted() const { return m_surface->framesPainted(); }

bool VtkViewWidget::event(QEvent* e) {
    // Another screen (device-pixel ratio) or a new top-level window.
    if (e->type() == QEvent::ScreenChangeInternal || e->type() == QEvent::ParentChange) {
        if (m_surface) m_surface->updateSize();
    }
    return QWidget::event(e);
}

void VtkViewWidget::resizeEvent(QResizeEvent* e) {
    QWidget::resizeEvent(e);
    m_surface->updateSize();
}

void VtkViewWidget::keyPressEvent(QKeyEvent* e) { m_surface->forwardKey(e, true); }

void VtkViewWidget::keyReleaseEvent(QKeyEvent* e) { m_surface->forwardKey(e, false); }

bool VtkViewWidget::eventFilter(QObject* watched, QEvent* e) {
    // The container is painted only when the window around it repaints that
    // area (never per frame) or when it is rendered into a pixmap (grab(),
    // screenshots): on screen the native window covers it; in a pixmap this
    // is the only way the picture gets there.
    if (watched == m_container && e->type() == QEvent::Paint) {
        const QImage image = m_surface->grab();
        QPainter painter(m_container);
        if (image.isNull()) {
            painter.fillRect(m_container->rect(), palette().color(QPalette::Window));
        } else {
            painter.drawImage(m_container->rect(), image);
        }
        return true;
    }
    return QWidget::eventFilter(watched, e);
}

}  // namespace armrehab::ui
