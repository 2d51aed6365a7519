// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A Qt 6 QOpenGLWidget that hosts a VTK 9.1 render window.
//
// Debian's VTK Qt module is built for Qt 5, so QVTKOpenGLNativeWidget cannot be
// used; this widget drives a vtkGenericOpenGLRenderWindow itself, following the
// same contract (docs/architecture.md, "3D view"): VTK renders into its own
// framebuffers, and paintGL() blits the result into the widget's FBO.
//
// Threading: every call, including renderNow(), must be made on the GUI thread.

#include <QOpenGLWidget>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkNew.h>

namespace armrehab::ui {

class VtkViewWidget : public QOpenGLWidget {
    Q_OBJECT

public:
    explicit VtkViewWidget(QWidget* parent = nullptr);
    ~VtkViewWidget() override;

    /// The hosted render window. Add renderers to it; it stays owned by the widget.
    vtkGenericOpenGLRenderWindow* renderWindow() const;
    /// The interactor translating this widget's mouse and key events to VTK.
    vtkGenericRenderWindowInteractor* interactor() const;

    /// Renders a new frame now and schedules it for display. Safe before the
    /// widget is shown: the frame is then rendered on first paint.
    void renderNow();

    /// Marks the scene changed and schedules one render in the next paint.
    /// Calls between two paints coalesce into one render (the newest scene),
    /// so a producer faster than the screen never queues stale frames.
    void requestRender();

    /// Renders at `scale` × the widget's device pixels and stretches the
    /// picture to the widget (bilinear) when painting: a software renderer
    /// (llvmpipe) spends its time per pixel, so 0.5 costs about a quarter.
    /// Mouse positions are mapped to the smaller VTK window. In [0.25, 1];
    /// default 1. Values outside are clamped.
    void setRenderScale(double scale);
    double renderScale() const { return m_renderScale; }

    /// Declares that every pixel VTK renders is opaque (the renderers'
    /// background alpha is 1 and no actor is translucent): paintGL() then
    /// skips the full-widget alpha clear that otherwise keeps the view from
    /// being composed see-through. Default false.
    void setSceneOpaque(bool opaque) { m_sceneOpaque = opaque; }
    bool sceneOpaque() const { return m_sceneOpaque; }

    /// Number of VTK frames rendered since construction (diagnostics, tests).
    quint64 framesRendered() const { return m_framesRendered; }
    /// Number of paintGL() calls (frames handed to the window) since construction.
    quint64 framesPainted() const { return m_framesPainted; }

protected:
    void initializeGL() override;
    void paintGL() override;

    bool event(QEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;

private slots:
    void cleanupGl();
    void updateSize();

private:
    void onMakeCurrent(vtkObject* caller, unsigned long eventId, void* callData);
    void onIsCurrent(vtkObject* caller, unsigned long eventId, void* callData);
    void onFrame(vtkObject* caller, unsigned long eventId, void* callData);
    void setMouseInfo(const QPointF& position, Qt::KeyboardModifiers modifiers, int repeat);

    vtkNew<vtkGenericOpenGLRenderWindow> m_renderWindow;
    vtkNew<vtkGenericRenderWindowInteractor> m_interactor;
    unsigned long m_makeCurrentTag = 0;
    unsigned long m_isCurrentTag = 0;
    unsigned long m_frameTag = 0;
    bool m_glInitialized = false;
    bool m_renderPending = true;
    bool m_inPaint = false;
    int m_wheelAccumulator = 0;
    double m_renderScale = 1.0;
    bool m_sceneOpaque = false;
    quint64 m_framesRendered = 0;
    quint64 m_framesPainted = 0;
};

}  // namespace armrehab::ui
