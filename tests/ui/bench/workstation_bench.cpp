// SPDX-License-Identifier: GPL-3.0-or-later
// The whole workstation under load — a benchmark run by hand, not a test (it
// reports, it asserts nothing): the main window, logged in, runs a session on
// the virtual patient in real time with the game, the three live plots, the
// compensation monitor and the recording, exactly as a therapist starts one
// (first-run administrator, a patient in the database, the session page's
// Start, then Start trial). While the trial runs it measures:
//
//   - frames per second of the 3D view (VTK renders, and swaps to the screen);
//   - the longest stall of the GUI thread's event loop (a 1 ms precise timer
//     that records the gaps between its timeouts; the 99th percentile too);
//   - the delay from a sample's arrival to the swap that first shows it in
//     the 3D view (median, 95th percentile, max), twice: from the arrival in
//     the GUI thread of the newest device sample a frame was reconstructed
//     from (the session's sample source, a child of the SessionRunner), and
//     from the frame's own arrival (SessionRunner::frameReady; the live feed
//     batches samples into frames on its display timer, so the first figure
//     includes that wait and the reconstruction);
//   - the CPU use of the whole process (getrusage: every thread, Mesa's
//     rasteriser threads included), as % of one core and per rendered frame.
//
// Needs an X server like every VTK view:
//   xvfb-run -a -s "-screen 0 1920x1080x24" env LIBGL_ALWAYS_SOFTWARE=1
//     build/<preset>/bin/workstation_bench [--seconds 20] [--size 1280x800] [--scale S] [--speed 1] [--screenshot FILE.png]
//
// A frame's arrival is taken in this benchmark's own slot on frameReady,
// connected after the window's: the window's slots for that frame (status
// line, 3D scene update, plots, monitor, game) have run already, so that delay
// excludes them (they take well under a millisecond per frame; the stall
// figure includes them). A sample's arrival is taken in a slot on the sample
// source's signals, connected after the live feed's. On a loaded machine the wall-clock figures fall with the CPU share the
// process gets; the CPU time per rendered frame does not.
#include "db/database.h"
#include "db/repository.h"
#include "db/schema.h"
#include "devices/sources/sample_source.h"
#include "ui/accounts/accounts_controller.h"
#include "ui/accounts/accounts_logic.h"
#include "ui/accounts/account_session.h"
#include "ui/live/arm_frame.h"
#include "ui/main_window.h"
#include "ui/session/session_page.h"
#include "ui/session/session_runner.h"
#include "ui/view3d/gl_support.h"
#include "ui/view3d/view3d_panel.h"
#include "ui/view3d/vtk_view_widget.h"

#include <QApplication>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QPushButton>
#include <QStandardPaths>
#include <QStringList>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <vector>

using namespace armrehab;

namespace {

struct Options {
    double seconds = 20.0;
    int width = 1280;  ///< the window's default size (MainWindow::restoreWindowState)
    int height = 800;
    double scale = -1.0;  ///< render scale of the 3D view; default: the panel's own
    double speed = 1.0;   ///< virtual patient's playback factor (1 = real time)
    QString screenshot;   ///< PNG of the whole window at the end of the measurement (review, HiDPI)
};

Options parse(const QStringList& args) {
    Options o;
    for (int i = 1; i + 1 < args.size(); i += 2) {
        const QString& key = args[i];
        const QString& value = args[i + 1];
        if (key == QLatin1String("--seconds")) {
            o.seconds = value.toDouble();
        } else if (key == QLatin1String("--size")) {
            const QStringList wh = value.split(QLatin1Char('x'));
            if (wh.size() == 2) {
                o.width = wh[0].toInt();
                o.height = wh[1].toInt();
            }
        } else if (key == QLatin1String("--scale")) {
            o.scale = value.toDouble();
        } else if (key == QLatin1String("--speed")) {
            o.speed = value.toDouble();
        } else if (key == QLatin1String("--screenshot")) {
            o.screenshot = value;
        } else {
            std::fprintf(stderr, "workstation_bench: unknown option %s (expected --seconds, --size, --scale, --speed, --screenshot)\n",
                         qPrintable(key));
        }
    }
    return o;
}

/// CPU time of the whole process (user + system, every thread), s.
double processCpuS() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    const auto s = [](const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; };
    return s(u.ru_utime) + s(u.ru_stime);
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const auto i = static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(p * (v.size() - 1) + 0.5)));
    return v[i];
}

/// Runs the event loop until `done` or `timeoutS` of wall time; false on
/// timeout. A real event loop that sleeps while there is nothing to do (a
/// processEvents() loop would spin in poll() and take the CPU the measured
/// window needs); `done` is checked every 20 ms.
template <typename F>
bool waitUntil(F done, double timeoutS) {
    if (done()) return true;
    QEventLoop loop;
    bool timedOut = false;
    QTimer check;
    check.setInterval(20);
    QObject::connect(&check, &QTimer::timeout, &loop, [&] {
        if (done()) loop.quit();
    });
    QTimer deadline;
    deadline.setSingleShot(true);
    QObject::connect(&deadline, &QTimer::timeout, &loop, [&] {
        timedOut = !done();
        loop.quit();
    });
    check.start();
    deadline.start(static_cast<int>(std::lround(timeoutS * 1000.0)));
    loop.exec();
    return !timedOut;
}

}  // namespace

int main(int argc, char** argv) {
    ui::preInitializeGraphics();
    QStandardPaths::setTestModeEnabled(true);  // settings and data folders of the test mode, not the user's
    QApplication app(argc, argv);
    const Options options = parse(QCoreApplication::arguments());
    if (!ui::openGlSupport().available) {
        std::fprintf(stderr, "workstation_bench: no OpenGL view on this display: %s\n",
                     qPrintable(ui::openGlSupport().reason()));
        return 1;
    }
    QTemporaryDir dir;
    if (!dir.isValid()) {
        std::fprintf(stderr, "workstation_bench: cannot create a temporary folder\n");
        return 1;
    }
    db::Database database =
        db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath(QStringLiteral("clinic.sqlite"))));
    ui::MainWindow window(database);
    window.resize(options.width, options.height);
    window.show();

    // The first run creates the administrator, who is then logged in.
    ui::AccountsController& accounts = *window.accounts();
    const ui::AccountOutcome created = accounts.firstRunLogic().createAdministrator(
        QStringLiteral("admin"), QStringLiteral("Bench Administrator"), QStringLiteral("Correct-Horse-42"),
        QStringLiteral("Correct-Horse-42"));
    if (!created.ok || accounts.session().repository() == nullptr) {
        std::fprintf(stderr, "workstation_bench: cannot log in: %s\n", qPrintable(created.message));
        return 1;
    }
    db::Patient patient;
    patient.recordNumber = QStringLiteral("BENCH-1");
    patient.familyName = QStringLiteral("Bench");
    patient.givenName = QStringLiteral("Patient");
    patient.affectedSide = QStringLiteral("right");
    patient.upperArmLengthM = 0.30;
    patient.forearmLengthM = 0.25;
    const qint64 patientId = accounts.session().repository()->addPatient(patient);

    ui::SessionPage* page = window.sessionPage();
    ui::SessionRunner* runner = window.sessionRunner();
    page->setSessionsDirectory(dir.filePath(QStringLiteral("sessions")));
    page->setPatient(patientId, QStringLiteral("Patient Bench"), 0.30, 0.25, QStringLiteral("right"));
    window.workspace()->setCurrentWidget(page);
    if (auto* speed = page->findChild<QDoubleSpinBox*>(QStringLiteral("setupSpeed"))) speed->setValue(options.speed);
    auto* start = page->findChild<QPushButton*>(QStringLiteral("setupStart"));
    if (start == nullptr || !window.view3d()->hasLiveView()) {
        std::fprintf(stderr, "workstation_bench: no session page start button or no live 3D view\n");
        return 1;
    }
    ui::VtkViewWidget* view = window.view3d()->view();
    if (options.scale > 0.0) view->setRenderScale(options.scale);

    start->click();
    runner->calibrateAutomatically();  // the virtual patient's calibration wizard, walked by the runner
    const auto failed = [&] { return runner->phase() == ui::SessionPhase::Failed; };
    if (!waitUntil([&] { return runner->phase() == ui::SessionPhase::ReadyForTrial || failed(); }, 300.0) ||
        failed()) {
        std::fprintf(stderr, "workstation_bench: the session did not calibrate: %s\n", qPrintable(runner->lastProblem()));
        return 1;
    }
    page->startTrialAction()->trigger();
    if (runner->phase() != ui::SessionPhase::TrialRunning) {
        std::fprintf(stderr, "workstation_bench: the trial did not start: %s\n", qPrintable(runner->lastProblem()));
        return 1;
    }

    // Instruments.
    QElapsedTimer clock;
    clock.start();
    bool measuring = false;
    struct Pending {
        double arrivalMs;
        quint64 renderedAtArrival;
    };
    std::deque<Pending> pending;        // frames: their own arrival
    std::deque<Pending> pendingSample;  // frames: their newest sample's arrival
    std::vector<double> latencyMs;
    std::vector<double> sampleLatencyMs;
    std::vector<double> lagMs;  // newest sample's time − the frame's time, session clock
    std::vector<double> gapMs;
    quint64 arrived = 0, swapped = 0, samples = 0;
    double lastTickMs = -1.0;
    // Sample arrivals (session time, wall time), in arrival order; every
    // stream counts (a frame at time t needs all of them up to t).
    struct Arrival {
        double tS;
        double arrivalMs;
    };
    std::deque<Arrival> arrivals;
    const auto sampleArrived = [&](double tS) {
        if (!measuring) return;
        ++samples;
        arrivals.push_back({tS, clock.nsecsElapsed() / 1e6});
    };
    auto* source = runner->findChild<devices::SampleSource*>();
    if (source == nullptr) {
        std::fprintf(stderr, "workstation_bench: the session runner has no sample source\n");
        return 1;
    }
    QObject::connect(source, &devices::SampleSource::robotSample,
                     [&](const core::RobotSample& x) { sampleArrived(x.t); });
    QObject::connect(source, &devices::SampleSource::armAccSample, [&](const core::AccSample& x) { sampleArrived(x.t); });
    QObject::connect(source, &devices::SampleSource::shoulderMargSample,
                     [&](const core::MargSample& x) { sampleArrived(x.t); });
    QObject::connect(runner, &ui::SessionRunner::frameReady, [&](const ui::ArmFrame& frame) {
        if (!measuring) return;
        ++arrived;
        const double nowMs = clock.nsecsElapsed() / 1e6;
        pending.push_back({nowMs, view->framesRendered()});
        // The newest sample this frame was reconstructed from: the last to
        // arrive with a time up to the frame's.
        double newestMs = -1.0;
        if (!arrivals.empty()) lagMs.push_back(1e3 * (arrivals.back().tS - frame.tS));
        while (!arrivals.empty() && arrivals.front().tS <= frame.tS + 1e-9) {
            newestMs = arrivals.front().arrivalMs;
            arrivals.pop_front();
        }
        if (newestMs >= 0.0) pendingSample.push_back({newestMs, view->framesRendered()});
    });
    // (&VtkViewWidget::frameSwapped: the widget's own signal, or QOpenGLWidget's
    // in the views that were one — the bench builds against both.)
    QObject::connect(view, &ui::VtkViewWidget::frameSwapped, [&] {
        if (!measuring) return;
        ++swapped;
        const double nowMs = clock.nsecsElapsed() / 1e6;
        const quint64 rendered = view->framesRendered();
        // A frame is on screen once a render after its arrival has been swapped.
        for (auto* queue : {&pending, &pendingSample}) {
            auto& out = queue == &pending ? latencyMs : sampleLatencyMs;
            while (!queue->empty() && queue->front().renderedAtArrival < rendered) {
                out.push_back(nowMs - queue->front().arrivalMs);
                queue->pop_front();
            }
        }
    });
    QTimer heartbeat;
    heartbeat.setTimerType(Qt::PreciseTimer);
    heartbeat.setInterval(1);
    QObject::connect(&heartbeat, &QTimer::timeout, [&] {
        const double nowMs = clock.nsecsElapsed() / 1e6;
        if (measuring && lastTickMs >= 0.0) gapMs.push_back(nowMs - lastTickMs);
        lastTickMs = nowMs;
    });
    heartbeat.start();

    // Two seconds of warm-up into the trial, then the measurement.
    waitUntil([] { return false; }, 2.0);
    measuring = true;
    lastTickMs = -1.0;
    const quint64 renderedStart = view->framesRendered();
    const double cpuStart = processCpuS();
    QElapsedTimer wall;
    wall.start();
    waitUntil([&] { return runner->phase() != ui::SessionPhase::TrialRunning; }, options.seconds);
    const double elapsedS = wall.elapsed() / 1000.0;
    const double cpuS = processCpuS() - cpuStart;
    const quint64 rendered = view->framesRendered() - renderedStart;
    measuring = false;
    heartbeat.stop();
    const bool stillRunning = runner->phase() == ui::SessionPhase::TrialRunning;
    if (!options.screenshot.isEmpty() && !window.grab().save(options.screenshot, "PNG")) {
        std::fprintf(stderr, "workstation_bench: cannot write %s\n", qPrintable(options.screenshot));
    }

    const int* size = view->renderWindow()->GetSize();
    std::printf("workstation_bench: GL renderer %s (OpenGL %d.%d); window %d x %d, 3D view %d x %d px, "
                "VTK window %d x %d px (render scale %.2f); virtual patient at %.1fx; %.1f s measured%s\n",
                qPrintable(ui::openGlSupport().renderer), ui::openGlSupport().majorVersion,
                ui::openGlSupport().minorVersion, window.width(), window.height(), view->width(), view->height(),
                size[0], size[1], view->renderScale(), options.speed, elapsedS,
                stillRunning ? " (trial still running)" : " (the trial ended early)");
    std::printf("load average: %s", [] {
        static char line[128] = "?\n";
        if (FILE* f = std::fopen("/proc/loadavg", "r")) {
            if (std::fgets(line, sizeof line, f) == nullptr) line[0] = '\0';
            std::fclose(f);
        }
        return line;
    }());
    std::printf("frames arriving:       %.1f /s\n", arrived / elapsedS);
    std::printf("3D view:               %.1f renders/s, %.1f window swaps/s\n", rendered / elapsedS,
                swapped / elapsedS);
    std::printf("event loop stall:      longest %.1f ms, 99th percentile %.1f ms (1 ms timer gaps)\n",
                gapMs.empty() ? 0.0 : *std::max_element(gapMs.begin(), gapMs.end()), percentile(gapMs, 0.99));
    std::printf("samples arriving:      %.1f /s (all streams)\n", samples / elapsedS);
    std::printf("sample -> on screen:   median %.1f ms, 95th percentile %.1f ms, max %.1f ms (%zu frames)\n",
                percentile(sampleLatencyMs, 0.5), percentile(sampleLatencyMs, 0.95),
                sampleLatencyMs.empty() ? 0.0 : *std::max_element(sampleLatencyMs.begin(), sampleLatencyMs.end()),
                sampleLatencyMs.size());
    std::printf("reconstruction lag:    median %.1f ms (the newest sample's time minus the frame's, session clock)\n",
                percentile(lagMs, 0.5));
    std::printf("frame -> on screen:    median %.1f ms, 95th percentile %.1f ms, max %.1f ms (%zu frames)\n",
                percentile(latencyMs, 0.5), percentile(latencyMs, 0.95),
                latencyMs.empty() ? 0.0 : *std::max_element(latencyMs.begin(), latencyMs.end()), latencyMs.size());
    std::printf("process CPU:           %.0f %% of one core, %.2f ms per rendered frame\n", 100.0 * cpuS / elapsedS,
                rendered > 0 ? 1e3 * cpuS / static_cast<double>(rendered) : 0.0);
    std::fflush(stdout);
    runner->abort();  // what was recorded stays; nothing is left running
    waitUntil([&] { return !runner->isActive(); }, 30.0);
    return 0;
}
