// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/view3d/gl_support.h"

#include <algorithm>

#include <QCoreApplication>
#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QSurfaceFormat>

#include <algorithm>
#include <cstdlib>

namespace armrehab::ui {

void preInitializeGraphics() {
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
    format.setRedBufferSize(8);
    format.setGreenBufferSize(8);
    format.setBlueBufferSize(8);
    format.setAlphaBufferSize(8);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(0);
    format.setSamples(0);
    QSurfaceFormat::setDefaultFormat(format);
    QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);

    // Mesa's software rasteriser (llvmpipe) splits each frame over worker
    // threads; for the view's quarter-size picture the hand-offs cost more
    // than they save, most of all on a busy machine where each worker waits
    // for a core (#10, view3d_bench at load 9: 33 → 56 frames per second at
    // the same CPU time per frame). Only llvmpipe reads this; the user's
    // setting wins.
    if (qEnvironmentVariableIsEmpty("LP_NUM_THREADS")) qputenv("LP_NUM_THREADS", "0");

#if defined(Q_OS_LINUX)
    // Native Wayland gives an EGL context and GLEW's glewInit() then fails;
    // XWayland/GLX is the tested path. The user's explicit choice wins.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && !qEnvironmentVariableIsEmpty("DISPLAY")) {
        qputenv("QT_QPA_PLATFORM", "xcb");
    }
#endif
}

namespace {

OpenGlSupport probe() {
    OpenGlSupport result;
    const QString platform = QGuiApplication::platformName();
    if (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal") ||
        platform == QLatin1String("vnc") || platform == QLatin1String("linuxfb")) {
        result.problem = OpenGlSupport::Problem::PlatformWithoutOpenGl;
        result.platform = platform;
        return result;
    }
    QOpenGLContext context;
    context.setFormat(QSurfaceFormat::defaultFormat());
    if (!context.create()) {
        result.problem = OpenGlSupport::Problem::NoContext;
        return result;
    }
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    if (!context.makeCurrent(&surface)) {
        result.problem = OpenGlSupport::Problem::NotCurrent;
        return result;
    }
    const auto version = context.format().version();
    result.majorVersion = version.first;
    result.minorVersion = version.second;
    const auto* renderer = context.functions()->glGetString(GL_RENDERER);
    if (renderer != nullptr) result.renderer = QString::fromLatin1(reinterpret_cast<const char*>(renderer));
    context.doneCurrent();
    result.software = isSoftwareRenderer(result.renderer);
    if (version < qMakePair(3, 2)) {
        result.problem = OpenGlSupport::Problem::OldVersion;
        return result;
    }
    result.available = true;
    return result;
}

}  // namespace

QString OpenGlSupport::reason() const {
    switch (problem) {
    case Problem::None: return {};
    case Problem::PlatformWithoutOpenGl:
        return QCoreApplication::translate("armrehab::ui", "The display platform \"%1\" has no OpenGL.").arg(platform);
    case Problem::NoContext: return QCoreApplication::translate("armrehab::ui", "No OpenGL context could be created.");
    case Problem::NotCurrent:
        return QCoreApplication::translate("armrehab::ui", "The OpenGL context could not be made current.");
    case Problem::OldVersion:
        return QCoreApplication::translate("armrehab::ui", "OpenGL %1.%2 found; the 3D view needs 3.2 or later.")
            .arg(majorVersion)
            .arg(minorVersion);
    }
    return {};
}

bool isSoftwareRenderer(const QString& glRenderer) {
    // Mesa's CPU rasterisers (llvmpipe, softpipe, the classic swrast, the
    // "Software Rasterizer" of older Mesa) and Microsoft's GDI fallback.
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "software rasterizer", "gdi generic"}) {
        if (glRenderer.contains(QLatin1String(name), Qt::CaseInsensitive)) return true;
    }
    return false;
}

double defaultViewRenderScale(const OpenGlSupport& support) {
    bool ok = false;
    const double fromEnv = qEnvironmentVariable("ARMREHAB_VIEW3D_RENDER_SCALE").toDouble(&ok);
    if (ok && fromEnv > 0.0) return std::clamp(fromEnv, 0.25, 1.0);
    return support.software ? 0.5 : 1.0;
}

const OpenGlSupport& openGlSupport() {
    static const OpenGlSupport support = probe();
    return support;
}

}  // namespace armrehab::ui
