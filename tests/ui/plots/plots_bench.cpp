// SPDX-License-Identifier: GPL-3.0-or-later
// Cost of the live plots and the compensation monitor per frame and per
// redraw — a benchmark, not a test: it reports, it asserts nothing.
//
//   QT_QPA_PLATFORM=offscreen build/<preset>/bin/plots_bench [--frames 30000] [--redraws 200]
//
// Reported: LivePlotModel::addFrame and CompensationMonitor::addFrame per
// frame (µs), and one redraw of the three charts with full 10 s windows
// (replace() of every series + the paint it causes, ms), with the share of
// one core that costs at the panel's refresh rate.
#include "ui/alerts/compensation_monitor.h"
#include "ui/plots/live_plots_widget.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QStringList>

#include <cmath>
#include <cstdio>

using namespace armrehab;

namespace {

ui::ArmFrame frameAt(int k) {
    ui::ArmFrame f;
    f.tS = k / 50.0;
    f.valid = true;
    for (int j = 0; j < 5; ++j) f.qRad[j] = 0.5 * std::sin(0.5 * f.tS + j);
    f.shoulderDisplacementM = 0.06 + 0.05 * std::sin(0.9 * f.tS);
    return f;
}

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    const QStringList args = QCoreApplication::arguments();
    int frames = 30000;
    int redraws = 200;
    for (int i = 1; i + 1 < args.size(); i += 2) {
        if (args[i] == QLatin1String("--frames")) frames = args[i + 1].toInt();
        if (args[i] == QLatin1String("--redraws")) redraws = args[i + 1].toInt();
    }

    ui::LivePlotModel model;
    QElapsedTimer timer;
    timer.start();
    for (int k = 0; k < frames; ++k) model.addFrame(frameAt(k));
    const double modelUs = timer.nsecsElapsed() / 1e3 / frames;

    ui::CompensationMonitor monitor;
    timer.restart();
    for (int k = 0; k < frames; ++k) monitor.addFrame(frameAt(k));
    const double monitorUs = timer.nsecsElapsed() / 1e3 / frames;

    ui::LivePlotsPanel panel;
    panel.resize(1000, 1000);
    panel.show();
    QCoreApplication::processEvents();
    int k = 0;
    for (; k < 600; ++k) panel.addFrame(frameAt(k));  // full 10 s windows
    panel.refreshNow();
    QCoreApplication::processEvents();
    qint64 totalNs = 0;
    qint64 replaceNs = 0;
    for (int r = 0; r < redraws; ++r) {
        for (int i = 0; i < 4; ++i) panel.model().addFrame(frameAt(k++));  // 50 Hz frames at 12.5 Hz redraws
        timer.restart();
        panel.refreshNow();
        replaceNs += timer.nsecsElapsed();
        panel.repaint();  // the paint the redraw causes, now
        QCoreApplication::processEvents();
        totalNs += timer.nsecsElapsed();
    }
    const double redrawMs = totalNs / 1e6 / redraws;
    const double replaceMs = replaceNs / 1e6 / redraws;
    std::printf("plots_bench: %d frames, %d redraws of 3 charts (%zu points per series)\n", frames, redraws,
                panel.model().historySize());
    std::printf("  LivePlotModel::addFrame        %8.3f us/frame\n", modelUs);
    std::printf("  CompensationMonitor::addFrame  %8.3f us/frame\n", monitorUs);
    std::printf("  of which replace() and axes     %8.3f ms\n", replaceMs);
    std::printf("  redraw (replace + paint)       %8.3f ms  -> %.1f %% of one core at %.0f Hz\n", redrawMs,
                redrawMs * panel.refreshRateHz() / 10.0, panel.refreshRateHz());
    return 0;
}
