// SPDX-License-Identifier: GPL-3.0-or-later
// Frames per second of the live 3D view (View3DPanel, as in the window) while
// frames arrive at a fixed rate — a benchmark, not a test: it reports, it
// asserts nothing. Needs an X server (xvfb-run) like every VTK view:
//
//   xvfb-run -a -s "-screen 0 1280x1024x24" env LIBGL_ALWAYS_SOFTWARE=1
//       build/<preset>/bin/view3d_bench [--seconds 10] [--rates 50,100] [--size 1024x640]
// (one command line)
//
// For each arrival rate, two modes:
//   paced — the application's path: each frame calls showFrame() (scene
//           update + coalesced render request); the view renders once per paint;
//   max   — render as fast as possible: a new render is requested as soon as
//           the previous frame has been swapped to the window, whatever arrives.
// Reported: frames rendered by VTK and frames swapped to the window per
// second, the scene-update cost per arriving frame, and the delay from a
// frame's arrival to the swap that first shows it (median, 95th percentile, max),
// and the process's CPU time (all threads, llvmpipe's rasterisers included)
// per second and per rendered frame: on a loaded machine the wall-clock rates
// fall with the CPU share the process gets, the CPU time per frame does not.
#include "core/kinematics/arm_model.h"
#include "ui/live/arm_frame.h"
#include "ui/view3d/arm_scene.h"
#include "ui/view3d/gl_support.h"
#include "ui/view3d/view3d_panel.h"
#include "ui/view3d/vtk_view_widget.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QStringList>
#include <QTimer>

#include <vtkAxesActor.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace armrehab;

namespace {

struct Options {
    double seconds = 10.0;
    std::vector<double> ratesHz = {50.0, 100.0};
    int width = 1024;
    int height = 640;
    bool ghost = true;  ///< --ghost 0 hides the translucent reference shoulder
    double scale = -1.0;  ///< --scale S: render scale (default: the panel's, 0.5 in software)
    bool probe = false;  ///< --probe 1: VTK render cost of scene variants, then exit
};

Options parse(const QStringList& args) {
    Options o;
    for (int i = 1; i + 1 < args.size(); i += 2) {
        const QString& key = args[i];
        const QString& value = args[i + 1];
        if (key == QLatin1String("--seconds")) {
            o.seconds = value.toDouble();
        } else if (key == QLatin1String("--rates")) {
            o.ratesHz.clear();
            for (const QString& r : value.split(QLatin1Char(','))) o.ratesHz.push_back(r.toDouble());
        } else if (key == QLatin1String("--size")) {
            const QStringList wh = value.split(QLatin1Char('x'));
            if (wh.size() == 2) {
                o.width = wh[0].toInt();
                o.height = wh[1].toInt();
            }
        } else if (key == QLatin1String("--scale")) {
            o.scale = value.toDouble();
        } else if (key == QLatin1String("--probe")) {
            o.probe = value.toInt() != 0;
        } else if (key == QLatin1String("--ghost")) {
            o.ghost = value.toInt() != 0;
        } else {
            std::fprintf(stderr, "view3d_bench: unknown option %s (expected --seconds, --rates, --size, --ghost)\n",
                         qPrintable(key));
        }
    }
    return o;
}

/// A reaching movement: the shoulder abducts and flexes, the elbow extends,
/// the trunk leans 8 cm forward and back (positions from forward kinematics).
ui::ArmFrame frameAt(double tS) {
    static const core::ArmModel model;
    Eigen::Matrix3d R_P_s0;
    R_P_s0 << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    const double phase = 0.5 - 0.5 * std::cos(2.0 * M_PI * tS / 2.6);
    core::JointVector q;
    q << 0.5 * phase, 0.6 * phase, 0.1 * phase, -0.6 * phase, 0.2 * phase;
    const Eigen::Vector3d reference(0.05, 0.13, 0.45);
    const Eigen::Vector3d shoulder = reference + Eigen::Vector3d(0.0, 0.08 * phase, -0.02 * phase);
    const core::ArmKinematics k = core::forwardKinematics(model, q);
    ui::ArmFrame f;
    f.valid = true;
    f.tS = tS;
    f.shoulder_r = shoulder;
    f.elbow_r = shoulder + R_P_s0 * k.T_s0_e().translation();
    f.wrist_r = shoulder + R_P_s0 * k.T_s0_w().translation();
    f.handle_r = f.wrist_r + Eigen::Vector3d(0.0, 0.07, -0.03);
    f.q_r_s0 = Eigen::Quaterniond(R_P_s0);
    f.referenceShoulder_r = reference;
    f.qRad = q;
    f.shoulderDisplacementM = (shoulder - reference).norm();
    return f;
}

/// CPU time of the whole process (every thread, llvmpipe's included), s.
double processCpuS() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const auto i = static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(p * (v.size() - 1) + 0.5)));
    return v[i];
}

struct Result {
    double renderedPerS = 0.0;
    double swappedPerS = 0.0;
    double arrivedPerS = 0.0;
    double updateUsMean = 0.0;
    double cpuPercent = 0.0;        ///< process CPU time / wall time, % of one core
    double cpuMsPerRender = 0.0;    ///< process CPU time per rendered frame
    double latencyMsMedian = 0.0, latencyMsP95 = 0.0, latencyMsMax = 0.0;
};

/// Runs the event loop for `ms` of wall time, sleeping while idle (a
/// processEvents() loop would spin in poll() and take the measured CPU).
void runEventLoopFor(int ms) {
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

Result run(ui::View3DPanel& panel, double rateHz, bool maxMode, double seconds) {
    ui::VtkViewWidget* view = panel.view();
    QElapsedTimer clock;
    std::vector<double> pendingArrivalsMs;  // arrivals not yet on screen
    std::vector<double> latenciesMs;
    double updateNs = 0.0;
    quint64 arrived = 0;
    quint64 swapped = 0;
    bool measuring = false;

    QTimer producer;
    producer.setTimerType(Qt::PreciseTimer);
    producer.setInterval(static_cast<int>(std::lround(1000.0 / rateHz)));
    QObject::connect(&producer, &QTimer::timeout, [&] {
        const double nowMs = clock.nsecsElapsed() / 1e6;
        QElapsedTimer u;
        u.start();
        const ui::ArmFrame f = frameAt(nowMs / 1000.0);
        if (maxMode) {
            panel.scene()->setFrame(f);  // the next render (already looping) shows it
        } else {
            panel.showFrame(f);
        }
        updateNs += static_cast<double>(u.nsecsElapsed());
        if (measuring) {
            ++arrived;
            pendingArrivalsMs.push_back(nowMs);
        }
    });
    const QMetaObject::Connection swap = QObject::connect(view, &ui::VtkViewWidget::frameSwapped, [&] {
        const double nowMs = clock.nsecsElapsed() / 1e6;
        if (measuring) {
            ++swapped;
            for (double a : pendingArrivalsMs) latenciesMs.push_back(nowMs - a);
        }
        pendingArrivalsMs.clear();
        if (maxMode) panel.requestRender();
    });

    clock.start();
    producer.start();
    if (maxMode) panel.requestRender();
    // One second of warm-up (shader compilation, first allocations), then measure.
    QElapsedTimer wall;
    wall.start();
    runEventLoopFor(1000);
    measuring = true;
    updateNs = 0.0;
    const quint64 renderedStart = view->framesRendered();
    const double cpuStart = processCpuS();
    wall.restart();
    runEventLoopFor(static_cast<int>(std::lround(seconds * 1000.0)));
    const double elapsedS = wall.elapsed() / 1000.0;
    const quint64 rendered = view->framesRendered() - renderedStart;
    const double cpuS = processCpuS() - cpuStart;
    measuring = false;
    producer.stop();
    QObject::disconnect(swap);
    QCoreApplication::processEvents();

    Result r;
    r.renderedPerS = rendered / elapsedS;
    r.swappedPerS = swapped / elapsedS;
    r.arrivedPerS = arrived / elapsedS;
    r.cpuPercent = 100.0 * cpuS / elapsedS;
    r.cpuMsPerRender = rendered > 0 ? 1e3 * cpuS / static_cast<double>(rendered) : 0.0;
    r.updateUsMean = arrived > 0 ? updateNs / 1e3 / static_cast<double>(arrived) : 0.0;
    r.latencyMsMedian = percentile(latenciesMs, 0.5);
    r.latencyMsP95 = percentile(latenciesMs, 0.95);
    r.latencyMsMax = latenciesMs.empty() ? 0.0 : *std::max_element(latenciesMs.begin(), latenciesMs.end());
    return r;
}


/// VTK render cost (process CPU per renderNow(), 40 frames) of scene variants:
/// what each part of a frame costs on this renderer.
void probe(ui::View3DPanel& panel) {
    vtkRenderer* renderer = panel.scene()->renderer();
    const auto cost = [&](const char* what) {
        for (int i = 0; i < 5; ++i) panel.view()->renderNow();  // warm-up (shaders)
        const double cpu0 = processCpuS();
        QElapsedTimer t;
        t.start();
        for (int i = 0; i < 40; ++i) {
            panel.scene()->setFrame(frameAt(i * 0.02));
            panel.view()->renderNow();
        }
        std::printf("probe %-36s CPU %6.2f ms/frame, wall %6.2f ms/frame\n", what,
                    (processCpuS() - cpu0) * 1e3 / 40.0, t.nsecsElapsed() / 1e6 / 40.0);
        std::fflush(stdout);
    };
    cost("as shown");
    vtkPropCollection* props = renderer->GetViewProps();
    std::vector<vtkProp*> all;
    std::vector<int> visible;
    props->InitTraversal();
    while (vtkProp* p = props->GetNextProp()) {
        all.push_back(p);
        visible.push_back(p->GetVisibility());
    }
    for (vtkProp* p : all) p->VisibilityOff();
    cost("background only");
    renderer->GradientBackgroundOff();
    cost("background only, no gradient");
    renderer->GradientBackgroundOn();
    for (std::size_t i = 0; i < all.size(); ++i) all[i]->SetVisibility(visible[i]);
    panel.scene()->ghostActor()->VisibilityOff();
    cost("ghost hidden");
    panel.scene()->ghostActor()->VisibilityOn();
    for (std::size_t i = 0; i < all.size(); ++i) {
        if (vtkAxesActor::SafeDownCast(all[i]) != nullptr) all[i]->VisibilityOff();
    }
    cost("axes hidden");
    for (std::size_t i = 0; i < all.size(); ++i) all[i]->SetVisibility(visible[i]);
}

}  // namespace

int main(int argc, char** argv) {
    ui::preInitializeGraphics();
    QApplication app(argc, argv);
    const Options options = parse(QCoreApplication::arguments());
    if (!ui::openGlSupport().available) {
        std::fprintf(stderr, "view3d_bench: no OpenGL view on this display: %s\n",
                     qPrintable(ui::openGlSupport().reason()));
        return 1;
    }
    ui::View3DPanel panel;
    panel.resize(options.width, options.height);
    panel.show();
    panel.scene()->setCompensationLevel(ui::ArmScene::Compensation::Caution);
    panel.scene()->setReferenceVisible(options.ghost);
    if (options.scale > 0.0) panel.view()->setRenderScale(options.scale);
    for (int i = 0; i < 20 && panel.view()->framesRendered() == 0; ++i) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 50);
    }
    const int* size = panel.view()->renderWindow()->GetSize();
    std::printf("view3d_bench: GL renderer %s (OpenGL %d.%d), widget %d x %d px, VTK window %d x %d px (scale %.2f),"
                " MSAA %d, ghost %s, %.0f s per run\n",
                qPrintable(ui::openGlSupport().renderer), ui::openGlSupport().majorVersion,
                ui::openGlSupport().minorVersion, panel.view()->width(), panel.view()->height(), size[0], size[1],
                panel.view()->renderScale(), panel.view()->renderWindow()->GetMultiSamples(),
                options.ghost ? "on" : "off", options.seconds);
    {
        // VTK's render alone (no Qt paint or window composition), 100 frames.
        QElapsedTimer t;
        std::vector<double> ms;
        const double cpu0 = processCpuS();
        for (int i = 0; i < 100; ++i) {
            panel.scene()->setFrame(frameAt(i * 0.02));
            t.start();
            panel.view()->renderNow();
            ms.push_back(t.nsecsElapsed() / 1e6);
        }
        const double cpuMs = (processCpuS() - cpu0) * 1e3 / 100.0;
        QCoreApplication::processEvents();
        std::printf("VTK render alone (renderNow, 100 frames): wall median %.2f ms, p95 %.2f ms, max %.2f ms;"
                    " process CPU %.2f ms per frame\n",
                    percentile(ms, 0.5), percentile(ms, 0.95), *std::max_element(ms.begin(), ms.end()), cpuMs);
        std::printf("load average at start: %s", [] {
            static char line[128] = "?\n";
            if (FILE* f = std::fopen("/proc/loadavg", "r")) {
                if (std::fgets(line, sizeof line, f) == nullptr) line[0] = '\0';
                std::fclose(f);
            }
            return line;
        }());
    }
    if (options.probe) {
        probe(panel);
        return 0;
    }
    std::printf("%-6s %-7s %10s %12s %11s %14s %9s %12s %22s\n", "mode", "rate", "arrived/s", "rendered/s",
                "swapped/s", "update us/fr", "CPU %", "CPU ms/fr", "arrival->swap ms");
    std::printf("%-6s %-7s %10s %12s %11s %14s %9s %12s %22s\n", "", "", "", "", "", "", "", "",
                "median / p95 / max");
    for (const double rate : options.ratesHz) {
        for (const bool maxMode : {false, true}) {
            const Result r = run(panel, rate, maxMode, options.seconds);
            std::printf("%-6s %4.0f Hz %10.1f %12.1f %11.1f %14.1f %9.0f %12.2f %8.1f / %5.1f / %5.1f\n",
                        maxMode ? "max" : "paced", rate, r.arrivedPerS, r.renderedPerS, r.swappedPerS,
                        r.updateUsMean, r.cpuPercent, r.cpuMsPerRender, r.latencyMsMedian, r.latencyMsP95,
                        r.latencyMsMax);
            std::fflush(stdout);
        }
    }
    return 0;
}
