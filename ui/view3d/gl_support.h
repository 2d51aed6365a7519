// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// OpenGL set-up shared by the application and every GUI test, so that all of
// them create the same kind of context (docs/architecture.md, "3D view").

#include <QString>

namespace armrehab::ui {

/// Must run before the QApplication is constructed: installs the default
/// surface format VTK needs (OpenGL 3.2 core, double buffer, RGBA8, depth,
/// no multisampling on the window — VTK multisamples its own FBO), shares
/// contexts between top-level windows (docking/reparenting keeps the view),
/// and on Linux selects X11/GLX unless the user chose a platform: Debian's VTK
/// loads GL through GLEW, which needs GLX. Also runs Mesa's software
/// rasteriser in the calling thread (LP_NUM_THREADS=0 unless set).
void preInitializeGraphics();

/// Result of probing whether the 3D view can run on this display.
struct OpenGlSupport {
    /// Why the view cannot run (the probe's finding, in no language).
    enum class Problem { None, PlatformWithoutOpenGl, NoContext, NotCurrent, OldVersion };

    bool available = false;  ///< a context of at least OpenGL 3.2 could be created
    Problem problem = Problem::None;
    QString platform;        ///< the Qt platform probed (named by PlatformWithoutOpenGl)
    /// Why not, in words for the user in the language installed when called
    /// (the probe is cached, its words are not: #10), empty when available.
    [[nodiscard]] QString reason() const;
    QString renderer;        ///< GL_RENDERER (e.g. "llvmpipe ...") when known
    int majorVersion = 0;
    int minorVersion = 0;
    bool software = false;   ///< the renderer rasterises on the CPU (isSoftwareRenderer)
};

/// True for CPU rasterisers (Mesa llvmpipe/softpipe/swrast, "Software
/// Rasterizer", Windows "GDI Generic"), from the GL_RENDERER string.
bool isSoftwareRenderer(const QString& glRenderer);

/// The 3D view's render scale (VtkViewWidget::setRenderScale): 0.5 on a
/// software renderer — its cost is per pixel, and the view reaches 60 frames
/// per second only with a quarter of the pixels — 1 on a GPU. The
/// environment variable ARMREHAB_VIEW3D_RENDER_SCALE (0.25–1) overrides it.
double defaultViewRenderScale(const OpenGlSupport& support);

/// Probes, after the QApplication exists, whether a VTK view can be hosted.
/// Platforms without OpenGL (offscreen, minimal, vnc) report unavailable
/// without trying, because QOpenGLWidget would crash there. The result is
/// computed once and cached.
const OpenGlSupport& openGlSupport();

}  // namespace armrehab::ui
