// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A Qt 6 widget that hosts a VTK 9.1 render window in a native child window.
//
// Debian's VTK Qt module is built for Qt 5, so QVTKOpenGLNativeWidget cannot be
// used; this widget drives a vtkGenericOpenGLRenderWindow itself, following the
// same contract (docs/architecture.md, "3D view"): VTK renders into its own
// framebuffers, and the host blits the result to the screen.
//
// Why a native child window (QWidget::createWindowContainer) and not a
// QOpenGLWidget (#10): a QOpenGLWidget makes Qt compose the *whole* top-level
// window with OpenGL on every frame — backing-store texture upload, one quad
// per widget and a full-window swap. On a software renderer (llvmpipe) at
// 1920×1080 that composition, not VTK, capped the view below 60 frames per
// second. Here the 3D picture goes to its own X window with its own OpenGL
// context: a frame costs VTK's render plus one view-sized blit and swap, and
// the rest of the window keeps Qt's plain raster backing store.
//
// Consequences of the native window, handled here:
//   - mouse events go to the embedded window (viewWindow()), which translates
//     them to VTK; a click gives this widget the keyboard focus;
//   - the embedded window never takes the keyboard focus itself (Qt would
//     otherwise clear the focus widget, and the panel's 1/2/3 shortcuts, which
//     need the focus inside the panel, would stop working): keys arrive at
//     this widget and are forwarded to VTK;
//   - QWidget::grab()/render() cannot see a native window: when this widget is
//     painted into a pixmap (screenshots), it draws grabFramebuffer() instead;
//   - the tooltip is shown by the embedded window on hover;
//   - nothing may be stacked over the view (a native window is on top).
//
// Threading: every call, including renderNow(), must be made on the GUI thread.

#include <QImage>
#include <QWidget>

// Callers use the render window and interactor directly (AddRenderer, ...).
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>

class QWindow;

namespace armrehab::ui {

class VtkViewWidget : public QWidget {
    Q_OBJECT

public:
    explicit VtkViewWidget(QWidget* parent = nullptr);
    ~VtkViewWidget() override;

    /// The hosted render window. Add renderers to it; it stays owned by the widget.
    vtkGenericOpenGLRenderWindow* renderWindow() const;
    /// The interactor translating this widget's mouse and key events to VTK.
    vtkGenericRenderWindowInteractor* interactor() const;
    /// The embedded native window that shows the picture and receives the
    /// mouse events (tests send synthetic mouse events there).
    QWindow* viewWindow() const;

    /// Renders a new frame now and schedules it for display. Safe before the
    /// widget is shown: the frame is then rendered when the view is exposed.
    void renderNow();

    /// Marks the scene changed and schedules one render with the next screen
    /// update. Calls between two updates coalesce into one render (the newest
    /// scene), so a producer faster than the screen never queues stale frames.
    void requestRender();

    /// Renders at `scale` × the widget's device pixels and stretches the
    /// picture to the widget (bilinear) when presenting: a software renderer
    /// (llvmpipe) spends its time per pixel, so 0.5 costs about a quarter.
    /// Mouse positions are mapped to the smaller VTK window. In [0.25, 1];
    /// default 1. Values outside are clamped.
    void setRenderScale(double scale);
    double renderScale() const;

    /// Declares that every pixel VTK renders is opaque (the renderers'
    /// background alpha is 1 and no actor is translucent): presenting then
    /// skips the full-view alpha clear that otherwise keeps the picture from
    /// being composed see-through. Default false.
    void setSceneOpaque(bool opaque);
    bool sceneOpaque() const;

    /// The current picture at the widget's size × device-pixel ratio (the
    /// image carries that ratio), rendered first if the scene changed. Works
    /// on a widget that was never shown. Null image when no OpenGL context
    /// could be created.
    QImage grabFramebuffer();

    /// Number of VTK frames rendered since construction (diagnostics, tests).
    quint64 framesRendered() const;
    /// Number of frames presented (swapped) to the screen since construction.
    quint64 framesPainted() const;

signals:
    /// A frame has been swapped to the screen (after framesPainted() grew).
    void frameSwapped();

protected:
    bool event(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    class Surface;
    Surface* m_surface = nullptr;      ///< owned by m_container
    QWidget* m_container = nullptr;    ///< child of this widget, filling it
};

}  // namespace armrehab::ui
