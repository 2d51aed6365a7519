// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/live_plots_widget.h"

#include "ui/plots/joint_labels.h"

#include <QBarCategoryAxis>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QEvent>
#include <QFont>
#include <QFontMetrics>
#include <QFontMetricsF>
#include <QHorizontalBarSeries>
#include <QLabel>
#include <QLineSeries>
#include <QLocale>
#include <QPen>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace armrehab::ui {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// Okabe–Ito palette: distinguishable with the common colour-vision deficiencies.
const std::array<QColor, core::kArmDof> kJointColours = {QColor(0x00, 0x72, 0xB2), QColor(0xE6, 0x9F, 0x00),
                                                         QColor(0x00, 0x9E, 0x73), QColor(0xCC, 0x79, 0xA7),
                                                         QColor(0x56, 0xB4, 0xE9)};
const QColor kCautionColour(0xE6, 0x9F, 0x00);
const QColor kAlertColour(0xB0, 0x00, 0x20);

QChart* makeChart() {
    auto* chart = new QChart;
    chart->setAnimationOptions(QChart::NoAnimation);  // animations would redraw every frame
    // Qt Charts lays its legend out on one row and elides the names that do
    // not fit (five joint names in a third of a 1366 px window): each chart
    // shows its own legend below instead, a label that wraps between entries.
    chart->legend()->hide();
    chart->setMargins(QMargins(4, 4, 4, 4));
    // Numbers in the user's locale (the ROM bars' "87,3°" in Spanish), #10.
    chart->setLocalizeNumbers(true);
    chart->setLocale(QLocale());
    return chart;
}

/// The chart's numbers follow the language chosen since (QLocale's default),
/// whenever the chart is refreshed.
void followLocale(QChart* chart) {
    if (chart->locale() != QLocale()) chart->setLocale(QLocale());
}

QChartView* makeView(QChart* chart, QWidget* parent) {
    auto* view = new QChartView(chart, parent);
    view->setRenderHint(QPainter::Antialiasing, true);
    // Small enough that the whole live area fits a 1366 × 768 screen.
    view->setMinimumSize(240, 140);
    view->setCacheMode(QGraphicsView::CacheBackground);
    return view;
}

/// The chart's title as a label above it: Qt Charts elides a title that is
/// wider than the chart (the Spanish displacement title at 1366 px); this one
/// wraps.
QLabel* makeTitleLabel(QWidget* parent) {
    auto* label = new QLabel(parent);
    label->setWordWrap(true);
    label->setAlignment(Qt::AlignCenter);
    QFont font = label->font();
    font.setBold(true);
    label->setFont(font);
    label->setContentsMargins(4, 2, 4, 0);
    return label;
}

QLabel* makeLegendLabel(QWidget* parent) {
    auto* label = new QLabel(parent);
    label->setTextFormat(Qt::RichText);
    label->setWordWrap(true);
    label->setAlignment(Qt::AlignCenter);
    label->setContentsMargins(4, 0, 4, 2);
    return label;
}

enum class Swatch { Line, DashedLine, Box };

/// One legend entry: a coloured swatch and the name, kept together (the
/// label wraps only between entries).
QString legendEntry(const QColor& colour, Swatch swatch, const QString& name) {
    const QString glyph = swatch == Swatch::Box          ? QStringLiteral("&#9632;")
                          : swatch == Swatch::DashedLine ? QStringLiteral("&#9549;&#9549;")
                                                         : QStringLiteral("&#9473;&#9473;");
    QString text = name.toHtmlEscaped();
    text.replace(QLatin1Char(' '), QStringLiteral("&nbsp;"));
    return QStringLiteral("<span style=\"white-space:nowrap\"><span style=\"color:%1; font-weight:bold\">%2</span>"
                          "&nbsp;%3</span>")
        .arg(colour.name(QColor::HexRgb), glyph, text);
}

QString legendHtml(const QStringList& entries) { return entries.join(QStringLiteral(" &nbsp; ")); }

QLabel* makeEmptyLabel(QWidget* parent) {
    auto* label = new QLabel(parent);
    label->setWordWrap(true);
    label->setAlignment(Qt::AlignCenter);
    label->setStyleSheet(QStringLiteral("QLabel { color: palette(window-text); padding: 4px; "
                                        "background: palette(alternate-base); border-radius: 4px; }"));
    return label;
}

void setRangeIfChanged(QValueAxis* axis, double lo, double hi) {
    if (axis->min() != lo || axis->max() != hi) axis->setRange(lo, hi);
}

}  // namespace

// --- JointAnglesChart -----------------------------------------------------------------

JointAnglesChart::JointAnglesChart(const LivePlotModel& model, QWidget* parent) : QWidget(parent), m_model(model) {
    m_chart = makeChart();
    m_xAxis = new QValueAxis;
    m_yAxis = new QValueAxis;
    m_xAxis->setRange(-model.params().windowS, 0.0);
    m_xAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_xAxis->setTickCount(6);
    m_yAxis->setRange(-30.0, 90.0);
    m_yAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_yAxis->setTickCount(5);
    m_chart->addAxis(m_xAxis, Qt::AlignBottom);
    m_chart->addAxis(m_yAxis, Qt::AlignLeft);
    for (std::size_t j = 0; j < m_series.size(); ++j) {
        auto* s = new QLineSeries;
        QPen pen(kJointColours[j]);
        pen.setWidthF(2.0);
        s->setPen(pen);
        m_chart->addSeries(s);
        s->attachAxis(m_xAxis);
        s->attachAxis(m_yAxis);
        m_series[j] = s;
    }
    m_view = makeView(m_chart, this);
    m_title = makeTitleLabel(this);
    m_legend = makeLegendLabel(this);
    m_empty = makeEmptyLabel(this);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(m_title);
    layout->addWidget(m_view, 1);
    layout->addWidget(m_legend);
    layout->addWidget(m_empty);
    retranslate();
    refresh();
}

void JointAnglesChart::retranslate() {
    followLocale(m_chart);
    m_title->setText(tr("Joint angles, last %1 s").arg(m_model.params().windowS, 0, 'f', 0));
    m_xAxis->setTitleText(tr("Time (s)"));
    m_yAxis->setTitleText(tr("Angle (°)"));
    QStringList entries;
    for (std::size_t j = 0; j < m_series.size(); ++j) {
        m_series[j]->setName(jointDisplayName(static_cast<int>(j)));
        entries << legendEntry(kJointColours[j], Swatch::Line, m_series[j]->name());
    }
    m_legend->setText(legendHtml(entries));
    m_empty->setText(tr("No data yet: the angles appear once the arm is calibrated and the trial runs."));
}

void JointAnglesChart::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void JointAnglesChart::refresh() {
    followLocale(m_chart);
    for (std::size_t j = 0; j < m_series.size(); ++j) {
        m_model.jointPointsDeg(static_cast<int>(j), m_points);
        m_series[j]->replace(m_points);
    }
    m_empty->setVisible(m_model.historySize() == 0);
    if (const auto span = m_model.historyAngleSpanRad()) {
        // Whole multiples of 30° around the data (at least −30…90°), so the
        // axis moves only when the motion leaves the current band.
        const double lo = std::min(-30.0, 30.0 * std::floor(span->minRad * kRadToDeg / 30.0));
        const double hi = std::max(90.0, 30.0 * std::ceil(span->maxRad * kRadToDeg / 30.0));
        if (m_yAxis->min() != lo || m_yAxis->max() != hi) {
            m_yAxis->setRange(lo, hi);
            m_yAxis->setTickCount(static_cast<int>(std::lround((hi - lo) / 30.0)) + 1);
        }
    }
}

// --- RomChart -------------------------------------------------------------------------

RomChart::RomChart(const LivePlotModel& model, QWidget* parent) : QWidget(parent), m_model(model) {
    m_chart = makeChart();
    m_series = new QHorizontalBarSeries;
    m_current = new QBarSet(QString());
    m_current->setColor(QColor(0x00, 0x72, 0xB2));
    m_current->setLabelColor(Qt::black);
    m_previous = new QBarSet(QString(), this);  // owned by the series only while shown
    m_previous->setColor(QColor(0xBB, 0xBB, 0xBB));
    m_previous->setBorderColor(QColor(0x55, 0x55, 0x55));
    m_previous->setLabelColor(Qt::black);
    for (int j = 0; j < core::kArmDof; ++j) {
        m_current->append(0.0);
        m_previous->append(0.0);
    }
    // Previous first: a horizontal bar series draws the last set on top, so
    // "this trial" sits above its comparison in each joint's group.
    m_series->append(m_current);
    m_series->setLabelsVisible(true);
    m_series->setLabelsPosition(QAbstractBarSeries::LabelsOutsideEnd);
    m_series->setLabelsFormat(QStringLiteral("@value°"));
    m_series->setLabelsPrecision(3);
    m_series->setBarWidth(0.85);
    QFont labelFont = m_current->labelFont();
    labelFont.setPointSizeF(labelFont.pointSizeF() * 0.85);
    m_current->setLabelFont(labelFont);
    m_previous->setLabelFont(labelFont);
    m_chart->addSeries(m_series);
    m_jointAxis = new QBarCategoryAxis;
    m_jointAxis->setReverse(true);  // q1 at the top, read like a table
    m_jointLabelFont = m_jointAxis->labelsFont();
    m_degAxis = new QValueAxis;
    m_degAxis->setRange(0.0, 180.0);
    m_degAxis->setTickCount(7);
    m_degAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_chart->addAxis(m_jointAxis, Qt::AlignLeft);
    m_chart->addAxis(m_degAxis, Qt::AlignBottom);
    m_series->attachAxis(m_jointAxis);
    m_series->attachAxis(m_degAxis);
    m_view = makeView(m_chart, this);
    m_title = makeTitleLabel(this);
    m_legend = makeLegendLabel(this);
    m_empty = makeEmptyLabel(this);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(m_title);
    layout->addWidget(m_view, 1);
    layout->addWidget(m_legend);
    layout->addWidget(m_empty);
    retranslate();
    refresh();
}

QBarSet* RomChart::previousSet() const { return m_previousShown ? m_previous : nullptr; }

void RomChart::retranslate() {
    followLocale(m_chart);
    m_title->setText(tr("Range of motion so far (°)"));
    m_current->setLabel(tr("This trial"));
    const auto& previous = m_model.previousSession();
    if (previous && previous->startedAt.isValid()) {
        m_previous->setLabel(tr("Previous session (%1)")
                                 .arg(QLocale().toString(previous->startedAt.toLocalTime().date(), QLocale::ShortFormat)));
    } else {
        m_previous->setLabel(tr("Previous session"));
    }
    updateJointCategories();
    m_degAxis->setTitleText(tr("Range (°)"));
    QStringList entries;
    if (m_model.previousSession().has_value()) {
        entries << legendEntry(m_previous->color(), Swatch::Box, m_previous->label());
    }
    entries << legendEntry(m_current->color(), Swatch::Box, m_current->label());
    m_legend->setText(legendHtml(entries));
    m_empty->setText(tr("No previous session for this patient: nothing to compare with yet."));
}

void RomChart::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void RomChart::resizeEvent(QResizeEvent* event) {
    QWidget::resizeEvent(event);
    updateJointCategories();
    // 0–180° every 30° where there is room, every 60° in a narrow chart (a
    // 1366 px window with the session's side panel): "120" and "150" were
    // elided to "1…" between their neighbours.
    const int labelWidth = QFontMetrics(m_degAxis->labelsFont()).horizontalAdvance(QStringLiteral("180")) * 2;
    m_degAxis->setTickCount(m_view->width() >= 7 * labelWidth + 80 ? 7 : 4);
}

QStringList RomChart::jointCategories() const { return m_jointAxis->categories(); }

QFont RomChart::jointAxisFont() const { return m_jointAxis->labelsFont(); }

void RomChart::updateJointCategories() {
    // Qt Charts gives a vertical axis at most 40 % of the chart's width
    // (CartesianChartLayout's maxAxisPortion) and elides a label that does not
    // fit ("Pronación de antebra…" in a third of a 1366 px window, #10). The
    // joint names keep their full text: the labels' font shrinks to fit, down
    // to kMinFontScale of its size; a name that still does not fit is broken
    // at the space nearest its middle (the axis draws rich text: <br>).
    constexpr double kMaxAxisPortion = 0.4;
    constexpr double kMinFontScale = 0.75;
    // The chart's inner margins and the axis's label padding (Qt Charts draws
    // a label item with a 4 px document margin on each side).
    const double chartWidthPx = std::max(1, m_view->width()) - 2.0 * 12.0;
    const double maxLabelPx = kMaxAxisPortion * chartWidthPx - 16.0;
    QStringList names;
    for (int j = 0; j < core::kArmDof; ++j) names << jointDisplayName(j);
    const auto widestIn = [&names](const QFont& f) {
        const QFontMetricsF m(f);
        double widest = 0.0;
        for (const QString& name : names) widest = std::max(widest, m.horizontalAdvance(name));
        return widest;
    };
    // Font widths do not scale exactly with the size (hinting): step down.
    QFont font = m_jointLabelFont;
    for (double scale = 1.0; widestIn(font) > maxLabelPx && scale - 0.025 >= kMinFontScale - 1e-9;) {
        scale -= 0.025;
        font.setPointSizeF(m_jointLabelFont.pointSizeF() * scale);
    }
    const QFontMetricsF metrics(font);
    for (QString& name : names) {
        if (metrics.horizontalAdvance(name) <= maxLabelPx) continue;
        int best = -1;
        for (int i = 0; i < name.size(); ++i) {
            if (name.at(i) == QLatin1Char(' ') &&
                (best < 0 || std::abs(i - name.size() / 2) < std::abs(best - name.size() / 2))) {
                best = i;
            }
        }
        if (best > 0) {
            name = name.left(best).toHtmlEscaped() + QStringLiteral("<br>") + name.mid(best + 1).toHtmlEscaped();
        }
    }
    if (font != m_jointAxis->labelsFont()) m_jointAxis->setLabelsFont(font);
    if (names != m_jointAxis->categories()) m_jointAxis->setCategories(names);
}

void RomChart::refresh() {
    followLocale(m_chart);
    const auto& previous = m_model.previousSession();
    const bool showPrevious = previous.has_value();
    if (showPrevious != m_previousShown || (showPrevious && previous->startedAt != m_previousStart)) {
        if (showPrevious) m_previousStart = previous->startedAt;
        retranslate();  // the legend names the previous session's date
    }
    if (showPrevious != m_previousShown) {
        if (showPrevious) {
            m_series->take(m_current);
            m_series->append(m_previous);
            m_series->append(m_current);
        } else {
            m_series->take(m_previous);
            m_previous->setParent(this);
        }
        m_previousShown = showPrevious;
    }
    double top = 0.0;
    for (int j = 0; j < core::kArmDof; ++j) {
        const auto now = m_model.romSoFar(j);
        const double nowDeg = now ? now->rangeRad() * kRadToDeg : 0.0;
        if (m_current->at(j) != nowDeg) m_current->replace(j, nowDeg);
        top = std::max(top, nowDeg);
        if (showPrevious) {
            const auto& before = previous->joints[static_cast<std::size_t>(j)];
            const double beforeDeg = before ? before->rangeRad() * kRadToDeg : 0.0;
            if (m_previous->at(j) != beforeDeg) m_previous->replace(j, beforeDeg);
            top = std::max(top, beforeDeg);
        }
    }
    setRangeIfChanged(m_degAxis, 0.0, std::max(180.0, 30.0 * std::ceil(top / 30.0)));
    m_empty->setVisible(!showPrevious);
}

// --- DisplacementChart ------------------------------------------------------------------

DisplacementChart::DisplacementChart(const LivePlotModel& model, QWidget* parent) : QWidget(parent), m_model(model) {
    m_chart = makeChart();
    m_xAxis = new QValueAxis;
    m_yAxis = new QValueAxis;
    m_xAxis->setRange(-model.params().windowS, 0.0);
    m_xAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_xAxis->setTickCount(6);
    m_yAxis->setRange(0.0, 15.0);
    m_yAxis->setTickCount(4);
    m_yAxis->setLabelFormat(QStringLiteral("%.0f"));
    m_chart->addAxis(m_xAxis, Qt::AlignBottom);
    m_chart->addAxis(m_yAxis, Qt::AlignLeft);
    m_series = new QLineSeries;
    QPen pen(QColor(0x22, 0x22, 0x22));
    pen.setWidthF(2.5);
    m_series->setPen(pen);
    m_caution = new QLineSeries;
    QPen cautionPen(kCautionColour);
    cautionPen.setWidthF(2.0);
    cautionPen.setStyle(Qt::DashLine);  // dashed vs solid: distinct without colour
    m_caution->setPen(cautionPen);
    m_alert = new QLineSeries;
    QPen alertPen(kAlertColour);
    alertPen.setWidthF(2.5);
    m_alert->setPen(alertPen);
    for (QLineSeries* s : {m_caution, m_alert, m_series}) {
        m_chart->addSeries(s);
        s->attachAxis(m_xAxis);
        s->attachAxis(m_yAxis);
    }
    m_view = makeView(m_chart, this);
    m_title = makeTitleLabel(this);
    m_legend = makeLegendLabel(this);
    m_empty = makeEmptyLabel(this);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addWidget(m_title);
    layout->addWidget(m_view, 1);
    layout->addWidget(m_legend);
    layout->addWidget(m_empty);
    retranslate();
    refresh();
}

void DisplacementChart::retranslate() {
    followLocale(m_chart);
    m_title->setText(tr("Shoulder displacement from the reference position (cm)"));
    m_xAxis->setTitleText(tr("Time (s)"));
    m_yAxis->setTitleText(tr("cm"));
    m_series->setName(tr("Shoulder displacement"));
    m_caution->setName(tr("Caution %1 cm").arg(m_model.cautionLevelM() * 100.0, 0, 'f', 0));
    m_alert->setName(tr("Alert %1 cm").arg(m_model.alertLevelM() * 100.0, 0, 'f', 0));
    m_legend->setText(legendHtml({legendEntry(m_series->pen().color(), Swatch::Line, m_series->name()),
                                  legendEntry(kCautionColour, Swatch::DashedLine, m_caution->name()),
                                  legendEntry(kAlertColour, Swatch::Line, m_alert->name())}));
    m_empty->setText(tr("No data yet: the displacement appears once the arm is calibrated and the trial runs."));
}

void DisplacementChart::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QWidget::changeEvent(event);
}

void DisplacementChart::refresh() {
    followLocale(m_chart);
    m_model.displacementPointsCm(m_points);
    m_series->replace(m_points);
    const double x0 = -m_model.params().windowS;
    const double cautionCm = m_model.cautionLevelM() * 100.0;
    const double alertCm = m_model.alertLevelM() * 100.0;
    if (m_caution->count() != 2 || m_caution->at(0).y() != cautionCm || m_alert->at(0).y() != alertCm) {
        m_caution->replace(QList<QPointF>{QPointF(x0, cautionCm), QPointF(0.0, cautionCm)});
        m_alert->replace(QList<QPointF>{QPointF(x0, alertCm), QPointF(0.0, alertCm)});
        retranslate();
    }
    const double top = std::max({alertCm * 1.5, m_model.historyMaxDisplacementM() * 100.0 * 1.1, 1.0});
    const double yTop = 5.0 * std::ceil(top / 5.0);
    if (m_yAxis->max() != yTop) {
        m_yAxis->setRange(0.0, yTop);
        // Ticks every 5 cm (every 10 beyond 30 cm), so the levels read on whole numbers.
        const double step = yTop > 30.0 ? 10.0 : 5.0;
        m_yAxis->setMax(step * std::ceil(yTop / step));
        m_yAxis->setTickCount(static_cast<int>(std::lround(m_yAxis->max() / step)) + 1);
    }
    m_empty->setVisible(m_model.historySize() == 0);
}

// --- LivePlotsPanel ---------------------------------------------------------------------

LivePlotsPanel::LivePlotsPanel(QWidget* parent) : LivePlotsPanel(LivePlotModel::Params{}, parent) {}

LivePlotsPanel::LivePlotsPanel(const LivePlotModel::Params& params, QWidget* parent)
    : QWidget(parent), m_model(params) {
    m_angles = new JointAnglesChart(m_model, this);
    m_rom = new RomChart(m_model, this);
    m_displacement = new DisplacementChart(m_model, this);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_angles, 3);
    layout->addWidget(m_rom, 2);
    layout->addWidget(m_displacement, 2);
    setRefreshRateHz(10.0);
    // Runs only while frames come: it stops at the first tick with nothing new.
    connect(&m_timer, &QTimer::timeout, this, [this] {
        if (m_model.revision() == m_shownRevision) {
            m_timer.stop();
            return;
        }
        refreshNow();
    });
}

void LivePlotsPanel::setRefreshRateHz(double hz) {
    const double clamped = std::clamp(std::isfinite(hz) ? hz : 10.0, 1.0, 60.0);
    m_timer.setInterval(static_cast<int>(std::lround(1000.0 / clamped)));
}

double LivePlotsPanel::refreshRateHz() const { return 1000.0 / m_timer.interval(); }

void LivePlotsPanel::refreshNow() {
    if (m_model.revision() == m_shownRevision) return;
    m_angles->refresh();
    m_rom->refresh();
    m_displacement->refresh();
    m_shownRevision = m_model.revision();
    ++m_redraws;
}

void LivePlotsPanel::addFrame(const ArmFrame& frame) {
    m_model.addFrame(frame);
    if (!m_timer.isActive()) m_timer.start();
}

void LivePlotsPanel::resetTrial() {
    m_model.resetTrial();
    if (!m_timer.isActive()) m_timer.start();
}

}  // namespace armrehab::ui
