// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The live plots (Qt Charts) that show a LivePlotModel: joint angles over the
// last 10 s, ROM so far per joint against the previous session, and shoulder
// displacement against the caution and alert levels. The widgets hold no
// state of their own: a timer (default 10 Hz) redraws them from the model
// when its revision() changed, with QXYSeries::replace() (one scene update
// per series per refresh, whatever the frame rate). Works on the offscreen
// platform (no OpenGL).

#include "ui/plots/live_plot_model.h"

#include <QFont>
#include <QTimer>
#include <QWidget>

#include <array>
#include <cstdint>
#include <memory>

class QBarSet;
class QChart;
class QChartView;
class QHorizontalBarSeries;
class QLabel;
class QLineSeries;
class QValueAxis;
class QBarCategoryAxis;

namespace armrehab::ui {

/// The five joint angles (degrees) over the model's window; x is seconds
/// before the newest frame (−10…0).
class JointAnglesChart : public QWidget {
    Q_OBJECT
public:
    explicit JointAnglesChart(const LivePlotModel& model, QWidget* parent = nullptr);
    /// Redraws from the model (the panel's timer calls it).
    void refresh();
    [[nodiscard]] QLineSeries* series(int joint) const { return m_series.at(static_cast<std::size_t>(joint)); }
    [[nodiscard]] QValueAxis* angleAxis() const { return m_yAxis; }
    /// "Waiting for data" message shown while the model has no frame.
    [[nodiscard]] QLabel* emptyMessage() const { return m_empty; }
    /// The legend under the chart (rich text, wraps between entries; the
    /// chart's own one-row legend, which elides names, is hidden).
    [[nodiscard]] QLabel* legend() const { return m_legend; }
    /// The title above the chart (wraps; the chart's own title, which elides, is empty).
    [[nodiscard]] QLabel* title() const { return m_title; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    const LivePlotModel& m_model;
    QChart* m_chart = nullptr;
    QChartView* m_view = nullptr;
    std::array<QLineSeries*, core::kArmDof> m_series{};
    QValueAxis* m_xAxis = nullptr;
    QValueAxis* m_yAxis = nullptr;
    QLabel* m_empty = nullptr;
    QLabel* m_legend = nullptr;
    QLabel* m_title = nullptr;
    QList<QPointF> m_points;
};

/// ROM so far per joint in this trial (bars, degrees) against the previous
/// session; a message instead of the second bar set when there is none.
class RomChart : public QWidget {
    Q_OBJECT
public:
    explicit RomChart(const LivePlotModel& model, QWidget* parent = nullptr);
    void refresh();
    [[nodiscard]] QBarSet* currentSet() const { return m_current; }
    /// Null when the model has no previous session.
    [[nodiscard]] QBarSet* previousSet() const;
    [[nodiscard]] QHorizontalBarSeries* barSeries() const { return m_series; }
    /// "No previous session" message (visible without one).
    [[nodiscard]] QLabel* emptyMessage() const { return m_empty; }
    /// The legend under the chart (rich text, wraps between entries; the
    /// chart's own one-row legend, which elides names, is hidden).
    [[nodiscard]] QLabel* legend() const { return m_legend; }
    /// The title above the chart (wraps; the chart's own title, which elides, is empty).
    [[nodiscard]] QLabel* title() const { return m_title; }
    /// The chart (its scene holds the drawn axis labels).
    [[nodiscard]] QChart* chart() const { return m_chart; }
    /// The joint names as given to the category axis. They are never elided
    /// (Qt Charts did: "Pronación de antebra…" at 1366 px, #10): in a narrow
    /// chart their font shrinks (to 75 % at least), then a name that still
    /// does not fit is broken onto two lines.
    [[nodiscard]] QStringList jointCategories() const;
    /// The font of the joint names before any shrinking.
    [[nodiscard]] QFont jointLabelBaseFont() const { return m_jointLabelFont; }
    /// The font the joint names are drawn in now.
    [[nodiscard]] QFont jointAxisFont() const;

protected:
    void changeEvent(QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void retranslate();
    void updateJointCategories();
    const LivePlotModel& m_model;
    QChart* m_chart = nullptr;
    QChartView* m_view = nullptr;
    QHorizontalBarSeries* m_series = nullptr;
    QBarSet* m_current = nullptr;
    QBarSet* m_previous = nullptr;
    bool m_previousShown = false;
    QDateTime m_previousStart;
    QBarCategoryAxis* m_jointAxis = nullptr;
    QFont m_jointLabelFont;
    QValueAxis* m_degAxis = nullptr;
    QLabel* m_empty = nullptr;
    QLabel* m_legend = nullptr;
    QLabel* m_title = nullptr;
};

/// Shoulder displacement (cm) over the window, with the caution and alert
/// levels as horizontal lines.
class DisplacementChart : public QWidget {
    Q_OBJECT
public:
    explicit DisplacementChart(const LivePlotModel& model, QWidget* parent = nullptr);
    void refresh();
    [[nodiscard]] QLineSeries* displacementSeries() const { return m_series; }
    [[nodiscard]] QLineSeries* cautionLine() const { return m_caution; }
    [[nodiscard]] QLineSeries* alertLine() const { return m_alert; }
    [[nodiscard]] QValueAxis* displacementAxis() const { return m_yAxis; }
    [[nodiscard]] QLabel* emptyMessage() const { return m_empty; }
    /// The legend under the chart (rich text, wraps between entries; the
    /// chart's own one-row legend, which elides names, is hidden).
    [[nodiscard]] QLabel* legend() const { return m_legend; }
    /// The title above the chart (wraps; the chart's own title, which elides, is empty).
    [[nodiscard]] QLabel* title() const { return m_title; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    const LivePlotModel& m_model;
    QChart* m_chart = nullptr;
    QChartView* m_view = nullptr;
    QLineSeries* m_series = nullptr;
    QLineSeries* m_caution = nullptr;
    QLineSeries* m_alert = nullptr;
    QValueAxis* m_xAxis = nullptr;
    QValueAxis* m_yAxis = nullptr;
    QLabel* m_empty = nullptr;
    QLabel* m_legend = nullptr;
    QLabel* m_title = nullptr;
    QList<QPointF> m_points;
};

/// The three charts together, owning the model and the refresh timer. Feed it
/// with addFrame() (connect LiveFeed::frameReady to it).
class LivePlotsPanel : public QWidget {
    Q_OBJECT
public:
    explicit LivePlotsPanel(QWidget* parent = nullptr);
    explicit LivePlotsPanel(const LivePlotModel::Params& params, QWidget* parent = nullptr);

    [[nodiscard]] LivePlotModel& model() { return m_model; }
    [[nodiscard]] const LivePlotModel& model() const { return m_model; }
    [[nodiscard]] JointAnglesChart* anglesChart() const { return m_angles; }
    [[nodiscard]] RomChart* romChart() const { return m_rom; }
    [[nodiscard]] DisplacementChart* displacementChart() const { return m_displacement; }

    /// Redraw rate while frames come, Hz (clamped to 1…60; default 10: one redraw
    /// of the three charts with full windows costs ~10–25 ms on the CI machine, plots_bench).
    void setRefreshRateHz(double hz);
    [[nodiscard]] double refreshRateHz() const;
    /// Redraws now if the model changed since the last redraw (tests, pauses).
    void refreshNow();
    /// How many redraws happened (each one replace() per series).
    [[nodiscard]] std::uint64_t redraws() const { return m_redraws; }

public slots:
    void addFrame(const armrehab::ui::ArmFrame& frame);
    /// New trial: ROM so far starts again.
    void resetTrial();

private:
    LivePlotModel m_model;
    JointAnglesChart* m_angles = nullptr;
    RomChart* m_rom = nullptr;
    DisplacementChart* m_displacement = nullptr;
    QTimer m_timer;
    std::uint64_t m_shownRevision = ~std::uint64_t{0};
    std::uint64_t m_redraws = 0;
};

}  // namespace armrehab::ui
