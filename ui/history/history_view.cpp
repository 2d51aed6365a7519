// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/history/history_view.h"

#include "ui/alerts/compensation_map.h"

#include <QAction>
#include <QAreaSeries>
#include <QBarCategoryAxis>
#include <QBarSet>
#include <QCalendarWidget>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QCursor>
#include <QDateEdit>
#include <QDateTimeAxis>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QStackedBarSeries>
#include <QTableView>
#include <QToolTip>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace armrehab::ui {
namespace {

// The report's colours (ui/report/report_renderer.h): one look on screen and paper.
const QColor kFree(0x1F, 0x5F, 0xBF);
const QColor kRestrained(0xD9, 0x6A, 0x00);
const QColor kUnaffected(0x55, 0x55, 0x55);
const QColor kBand(0xCF, 0xE8, 0xCF);
const QColor kMdc(0xE6, 0xE0, 0xF5);
const QColor kFma(0x2E, 0x7D, 0x32);

/// Dates in an edit as the current locale writes them ("6/4/2026" in
/// Spanish, "4/6/2026" in English), the period's with a four-digit year, the
/// Fugl-Meyer editor's short like the scores' table beside it. Called again on
/// a language change: a date edit keeps the format and the locale it was
/// built with.
void useLocaleDates(QDateEdit* edit, bool fourDigitYear = true) {
    const QLocale locale;
    QString format = locale.dateFormat(QLocale::ShortFormat);
    if (fourDigitYear && !format.contains(QStringLiteral("yyyy")))
        format.replace(QStringLiteral("yy"), QStringLiteral("yyyy"));
    edit->setLocale(locale);
    edit->setDisplayFormat(format);
}

/// A chart whose numbers and dates (QDateTimeAxis month names) follow the
/// current locale: "2 mar", not "2 Mar", in Spanish.
void useLocale(QChart* chart) {
    chart->setLocalizeNumbers(true);
    if (chart->locale() != QLocale()) chart->setLocale(QLocale());
}

/// The chart's axis at `where`, made on first use and kept across rebuilds:
/// Qt Charts deletes a removed axis' drawn labels later (deleteLater), so a
/// chart rebuilt with new axes showed the old labels over the new ones until
/// the event loop came round (in screenshots, and in a slow frame on screen).
template <class Axis>
Axis* keptAxis(QChart* chart, Qt::Alignment where) {
    for (QAbstractAxis* a : chart->axes()) {
        if (a->alignment() == where) {
            if (auto* axis = qobject_cast<Axis*>(a)) return axis;
        }
    }
    auto* axis = new Axis;
    chart->addAxis(axis, where);
    return axis;
}

QChartView* makeView(QWidget* parent) {
    auto* chart = new QChart;
    chart->setMargins(QMargins(4, 4, 4, 4));
    // Title and legend are labels of the view (wrapping, never elided).
    chart->legend()->hide();
    useLocale(chart);
    auto* view = new QChartView(chart, parent);
    view->setRenderHint(QPainter::Antialiasing);
    view->setMinimumSize(view->fontMetrics().height() * 24, view->fontMetrics().height() * 13);
    return view;
}

QLineSeries* lineFor(const std::vector<RomSessionPoint>& pts, const QColor& colour, Qt::PenStyle style) {
    auto* s = new QLineSeries;
    for (const auto& p : pts) s->append(static_cast<qreal>(p.startedAt.toMSecsSinceEpoch()), p.rangeDeg);
    QPen pen(colour, 2.0, style);
    s->setPen(pen);
    s->setPointsVisible(true);
    return s;
}

/// Ticks for a date axis from x0 to x1 (ms, whole days): at most `most`, and
/// never closer than a day, so that each "d MMM" label names a different day
/// (a period of one day had five ticks reading "24 dic" four times).
int dayTickCount(qint64 x0, qint64 x1, int most) {
    const qint64 days = std::max<qint64>(1, (x1 - x0 + 43200000) / 86400000);
    return static_cast<int>(std::clamp<qint64>(days + 1, 2, most));
}

QAreaSeries* bandFor(qint64 x0, qint64 x1, double lo, double hi, const QColor& colour, QObject* owner) {
    auto* upper = new QLineSeries(owner);
    auto* lower = new QLineSeries(owner);
    upper->append(static_cast<qreal>(x0), hi);
    upper->append(static_cast<qreal>(x1), hi);
    lower->append(static_cast<qreal>(x0), lo);
    lower->append(static_cast<qreal>(x1), lo);
    auto* area = new QAreaSeries(upper, lower);
    upper->setParent(area);
    lower->setParent(area);
    area->setBrush(colour);
    area->setPen(Qt::NoPen);
    return area;
}

/// Index of the point of `series` at x (ms since epoch) — the nearest one.
int nearestIndex(const QLineSeries* series, const QPointF& at) {
    int best = -1;
    double bestD = 0.0;
    for (int i = 0; i < series->count(); ++i) {
        const double d = std::abs(series->at(i).x() - at.x());
        if (best < 0 || d < bestD) {
            best = i;
            bestD = d;
        }
    }
    return best;
}

/// The locale's numeric day and month without the year ("M/d", "d/M"):
/// Qt Charts elides category labels wider than a bar ("2 …" for "2 Mar" in
/// the patient page), and the hover gives the full date.
QString dayMonthFormat() {
    QString f = QLocale().dateFormat(QLocale::ShortFormat);
    f.remove(QRegularExpression(QStringLiteral("[^dM]*y+[^dM]*")));
    return f.isEmpty() ? QStringLiteral("d/M") : f;
}

QLabel* makeWrappingLabel(QWidget* parent, const char* name) {
    auto* label = new QLabel(parent);
    label->setObjectName(QLatin1String(name));
    label->setWordWrap(true);
    label->setTextFormat(Qt::RichText);
    label->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Minimum);
    return label;
}

/// A chart with its title above and legend below, as one grid cell.
QWidget* chartCell(QWidget* parent, QLabel* title, QChartView* view, QLabel* legend) {
    auto* cell = new QWidget(parent);
    auto* v = new QVBoxLayout(cell);
    v->setContentsMargins(0, 0, 0, 0);
    v->setSpacing(2);
    v->addWidget(title);
    v->addWidget(view, 1);
    v->addWidget(legend);
    return cell;
}

}  // namespace

HistoryView::HistoryView(HistoryLogic& logic, QWidget* parent) : QWidget(parent), m_logic(logic) {
    m_title = new QLabel(this);
    QFont tf = m_title->font();
    tf.setBold(true);
    tf.setPointSizeF(tf.pointSizeF() * 1.2);
    m_title->setFont(tf);
    m_jointLabel = new QLabel(this);
    m_jointBox = new QComboBox(this);
    m_jointBox->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    for (int j = 0; j < kJointCount; ++j) m_jointBox->addItem(historyJointName(j), j);
    m_jointBox->setCurrentIndex(m_joint);
    m_jointLabel->setBuddy(m_jointBox);
    connect(m_jointBox, &QComboBox::currentIndexChanged, this, [this](int i) { setJoint(i); });

    m_undo = m_logic.undoStack()->createUndoAction(this);
    m_undo->setShortcut(QKeySequence::Undo);
    m_redo = m_logic.undoStack()->createRedoAction(this);
    m_redo->setShortcut(QKeySequence::Redo);
    addAction(m_undo);
    addAction(m_redo);

    m_romView = makeView(this);
    m_compView = makeView(this);
    m_fmaView = makeView(this);
    const char* titleNames[] = {"romTitle", "compensationTitle", "fuglMeyerTitle"};
    const char* legendNames[] = {"romLegend", "compensationLegend", "fuglMeyerLegend"};
    for (int i = 0; i < 3; ++i) {
        m_titles[i] = makeWrappingLabel(this, titleNames[i]);
        QFont f = m_titles[i]->font();
        f.setBold(true);
        m_titles[i]->setFont(f);
        m_titles[i]->setAlignment(Qt::AlignHCenter);
        m_legends[i] = makeWrappingLabel(this, legendNames[i]);
    }

    // The period picker.
    m_periodLabel = new QLabel(this);
    m_periodBox = new QComboBox(this);
    m_periodBox->setObjectName(QStringLiteral("periodPreset"));
    // As wide as the longest preset in the language shown (the default sizes
    // the box once, in the language it was built in: "Todas las sesio…").
    m_periodBox->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    for (HistoryPeriod p : {HistoryPeriod::Last30Days, HistoryPeriod::Last3Months, HistoryPeriod::All,
                            HistoryPeriod::Custom}) {
        m_periodBox->addItem(historyPeriodName(p), static_cast<int>(p));
    }
    m_periodLabel->setBuddy(m_periodBox);
    m_fromLabel = new QLabel(this);
    m_toLabel = new QLabel(this);
    m_periodFrom = new QDateEdit(this);
    m_periodFrom->setObjectName(QStringLiteral("periodFrom"));
    m_periodTo = new QDateEdit(this);
    m_periodTo->setObjectName(QStringLiteral("periodTo"));
    for (QDateEdit* e : {m_periodFrom, m_periodTo}) {
        e->setCalendarPopup(true);
        useLocaleDates(e);
        e->setDateRange(QDate(1999, 12, 31), QDate(2100, 12, 31));
    }
    // The start's minimum stands for "open" (All sessions: from the first one).
    m_periodFrom->setSpecialValueText(tr("first session"));
    m_fromLabel->setBuddy(m_periodFrom);
    m_toLabel->setBuddy(m_periodTo);
    m_periodProblem = new QLabel(this);
    m_periodProblem->setObjectName(QStringLiteral("periodProblem"));
    m_periodProblem->setStyleSheet(QStringLiteral("color: #b00020;"));
    m_periodProblem->setWordWrap(true);
    m_periodProblem->setVisible(false);
    connect(m_periodBox, &QComboBox::activated, this, [this](int) {
        const auto preset = static_cast<HistoryPeriod>(m_periodBox->currentData().toInt());
        if (preset == HistoryPeriod::Custom) {
            applyCustomPeriod();
        } else {
            m_periodProblem->setVisible(false);
            m_logic.setPeriodPreset(preset);
        }
    });
    // Typed dates apply when the edit is finished (Enter, leaving the field),
    // not at every keystroke (each load is an audited read); a day picked in
    // the calendar applies at once.
    for (QDateEdit* e : {m_periodFrom, m_periodTo}) {
        connect(e, &QDateEdit::editingFinished, this, [this] {
            if (!m_showingPeriod) applyCustomPeriod();
        });
        connect(e->calendarWidget(), &QCalendarWidget::clicked, this, [this] {
            if (!m_showingPeriod) applyCustomPeriod();
        });
    }
    m_change = new QLabel(this);
    m_change->setWordWrap(true);
    m_change->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_change->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    m_change->setMinimumWidth(m_change->fontMetrics().height() * 15);
    m_map = new CompensationMapWidget(this);
    m_fmaLabel = new QLabel(this);
    m_fmaLabel->setWordWrap(true);

    m_fmaTable = new QTableView(this);
    m_fmaTable->setModel(m_logic.fuglMeyerModel());
    m_fmaTable->horizontalHeader()->setStretchLastSection(true);
    m_fmaTable->verticalHeader()->hide();
    m_fmaTable->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_fmaTable->setSelectionMode(QAbstractItemView::SingleSelection);
    m_fmaTable->setMinimumHeight(m_fmaTable->fontMetrics().height() * 6);
    m_fmaDate = new QDateEdit(QDate::currentDate(), this);
    m_fmaDate->setCalendarPopup(true);
    m_fmaDate->setObjectName(QStringLiteral("fmaDate"));
    useLocaleDates(m_fmaDate, false);
    m_fmaScore = new QSpinBox(this);
    m_fmaScore->setRange(0, 66);
    m_fmaScore->setMinimumWidth(m_fmaScore->fontMetrics().horizontalAdvance(QStringLiteral("66")) * 3);
    m_fmaAdd = new QPushButton(this);
    m_fmaRemove = new QPushButton(this);
    connect(m_fmaAdd, &QPushButton::clicked, this, &HistoryView::addScore);
    connect(m_fmaRemove, &QPushButton::clicked, this, &HistoryView::removeScore);

    auto* top = new QHBoxLayout;
    top->addWidget(m_title, 1);
    top->addWidget(m_jointLabel);
    top->addWidget(m_jointBox);
    auto* period = new QHBoxLayout;
    period->addWidget(m_periodLabel);
    period->addWidget(m_periodBox);
    period->addWidget(m_fromLabel);
    period->addWidget(m_periodFrom);
    period->addWidget(m_toLabel);
    period->addWidget(m_periodTo);
    period->addWidget(m_periodProblem, 1);
    period->addStretch(0);


    // The date and the score on one line, the buttons under them: on one
    // line the Spanish buttons ("Añadir puntuación", "Eliminar puntuación")
    // made this column, and so the whole page, too wide for a 1366 px screen.
    auto* fmaEdit = new QHBoxLayout;
    fmaEdit->addWidget(m_fmaDate);
    fmaEdit->addWidget(m_fmaScore);
    fmaEdit->addStretch(1);
    auto* fmaButtons = new QHBoxLayout;
    fmaButtons->addWidget(m_fmaAdd);
    fmaButtons->addWidget(m_fmaRemove);
    fmaButtons->addStretch(1);
    auto* fmaBox = new QVBoxLayout;
    fmaBox->addWidget(m_fmaLabel);
    fmaBox->addWidget(m_fmaTable);
    fmaBox->addLayout(fmaEdit);
    fmaBox->addLayout(fmaButtons);

    // Row 0: the joint's ROM and the change text; row 1: compensation per
    // session and per direction; row 2: Fugl-Meyer chart and editor.
    auto* grid = new QGridLayout;
    grid->addWidget(chartCell(this, m_titles[0], m_romView, m_legends[0]), 0, 0);
    grid->addWidget(m_change, 0, 1);
    grid->addWidget(chartCell(this, m_titles[1], m_compView, m_legends[1]), 1, 0);
    grid->addWidget(m_map, 1, 1);
    grid->addWidget(chartCell(this, m_titles[2], m_fmaView, m_legends[2]), 2, 0);
    grid->addLayout(fmaBox, 2, 1);
    grid->setColumnStretch(0, 3);
    grid->setColumnStretch(1, 2);
    grid->setRowStretch(0, 3);
    grid->setRowStretch(1, 2);
    grid->setRowStretch(2, 2);

    // The charts scroll vertically under the fixed title and period rows: three
    // rows of charts are taller than the patient page of a 1366×768 screen.
    auto* gridHost = new QWidget(this);
    gridHost->setObjectName(QStringLiteral("historyCharts"));
    gridHost->setLayout(grid);
    grid->setContentsMargins(0, 0, 0, 0);
    m_scroll = new QScrollArea(this);
    m_scroll->setObjectName(QStringLiteral("historyScroll"));
    m_scroll->setWidget(gridHost);
    m_scroll->setWidgetResizable(true);
    m_scroll->setFrameShape(QFrame::NoFrame);
    m_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addLayout(period);
    layout->addWidget(m_scroll, 1);

    connect(&m_logic, &HistoryLogic::dataChanged, this, &HistoryView::refresh);
    retranslate();
    refresh();
}

void HistoryView::fitMinimumWidth() {
    // The charts' width is what the content needs in the language shown (the
    // buttons and the change text are only set by retranslate()); the scroll
    // area only scrolls up and down, so anything narrower would be cut off.
    const QMargins margins = layout()->contentsMargins();
    setMinimumWidth(m_scroll->widget()->minimumSizeHint().width() + m_scroll->verticalScrollBar()->sizeHint().width() +
                    margins.left() + margins.right());
}

QChart* HistoryView::romChart() const { return m_romView->chart(); }
QChart* HistoryView::compensationChart() const { return m_compView->chart(); }
QChart* HistoryView::fuglMeyerChart() const { return m_fmaView->chart(); }

QLineSeries* HistoryView::romLine(RomSeries series) const {
    switch (series) {
        case RomSeries::Free: return m_free;
        case RomSeries::Restrained: return m_restrained;
        case RomSeries::Unaffected: return m_unaffected;
    }
    return nullptr;
}

void HistoryView::setJoint(int jointIndex) {
    if (jointIndex < 0 || jointIndex >= kJointCount) return;
    m_joint = jointIndex;
    if (m_jointBox->currentIndex() != jointIndex) m_jointBox->setCurrentIndex(jointIndex);
    buildRomChart();
}

QLabel* HistoryView::chartTitle(Chart chart) const { return m_titles[static_cast<int>(chart)]; }
QLabel* HistoryView::chartLegend(Chart chart) const { return m_legends[static_cast<int>(chart)]; }
QStringList HistoryView::legendEntries(Chart chart) const { return m_legendEntries[static_cast<int>(chart)]; }

void HistoryView::setLegend(Chart chart, const std::vector<LegendEntry>& entries) {
    QStringList names;
    QStringList html;
    for (const LegendEntry& e : entries) {
        names << e.name;
        // The symbol and the first word stay together; the rest wraps freely.
        html << QStringLiteral("<span style=\"color:%1\">%2</span>&nbsp;%3")
                    .arg(e.colour.name(), e.symbol, e.name.toHtmlEscaped());
    }
    m_legendEntries[static_cast<int>(chart)] = names;
    m_legends[static_cast<int>(chart)]->setText(html.join(QStringLiteral(" &nbsp;&nbsp; ")));
}

void HistoryView::showPeriod() {
    // Show the logic's period without re-applying it.
    m_showingPeriod = true;
    const HistoryPeriod preset = m_logic.periodPreset();
    m_periodBox->setCurrentIndex(m_periodBox->findData(static_cast<int>(preset)));
    const QDate from = m_logic.periodFrom();
    const QDate to = m_logic.periodTo();
    m_periodFrom->setDate(from.isValid() ? from : m_periodFrom->minimumDate());
    m_periodTo->setDate(to.isValid() ? to : m_logic.today());
    m_showingPeriod = false;
}

void HistoryView::applyCustomPeriod() {
    const QDate from = m_periodFrom->date() == m_periodFrom->minimumDate() ? QDate() : m_periodFrom->date();
    const QDate to = m_periodTo->date();
    if (from.isValid() && from > to) {
        m_periodProblem->setText(tr("The start is after the end."));
        m_periodProblem->setVisible(true);
        return;
    }
    m_periodProblem->setVisible(false);
    if (m_logic.periodPreset() == HistoryPeriod::Custom && from == m_logic.periodFrom() && to == m_logic.periodTo()) {
        return;
    }
    m_logic.setPeriod(from, to);
}

void HistoryView::refresh() {
    showPeriod();
    const ProgressData& d = m_logic.data();
    if (m_logic.hasPatient()) {
        m_title->setText(tr("Progress of %1, %2").arg(d.patient.familyName, d.patient.givenName));
    } else {
        m_title->setText(tr("Progress history: no patient selected"));
    }
    buildRomChart();
    buildCompensationChart();
    buildFuglMeyerChart();
    CompensationMap map(std::max(1, d.directions.directions()));
    for (int k = 0; k < d.directions.directions(); ++k) {
        for (int n = 0; n < d.directions.caution[static_cast<std::size_t>(k)]; ++n) map.addEvent(k, AlertLevel::Caution);
        for (int n = 0; n < d.directions.alert[static_cast<std::size_t>(k)]; ++n) map.addEvent(k, AlertLevel::Alert);
    }
    for (int n = 0; n < d.directions.unassigned; ++n) map.addEvent(std::nullopt, AlertLevel::Caution);
    m_map->setMap(map);
    m_fmaRemove->setEnabled(!d.fuglMeyer.empty());
    m_fmaTable->resizeColumnsToContents();
    m_fmaAdd->setEnabled(m_logic.hasPatient());
}

void HistoryView::showHover(const QString& text, bool state) {
    m_hoverText = state ? text : QString();
    if (state && isVisible()) QToolTip::showText(QCursor::pos(), text, this);
    else QToolTip::hideText();
}

void HistoryView::buildRomChart() {
    QChart* chart = m_romView->chart();
    useLocale(chart);
    chart->removeAllSeries();
    m_free = m_restrained = m_unaffected = nullptr;
    const ProgressData& d = m_logic.data();
    const JointProgress& jp = d.joints[static_cast<std::size_t>(m_joint)];
    m_titles[0]->setText(tr("%1: range of motion per session").arg(historyJointName(m_joint)).toHtmlEscaped());
    qint64 x0 = d.from.isValid() ? QDateTime(d.from, QTime(0, 0), Qt::UTC).toMSecsSinceEpoch() : 0;
    qint64 x1 = d.to.isValid() ? QDateTime(d.to.addDays(1), QTime(0, 0), Qt::UTC).toMSecsSinceEpoch() : 86400000;
    auto* axisX = keptAxis<QDateTimeAxis>(chart, Qt::AlignBottom);
    axisX->setFormat(QStringLiteral("d MMM"));
    axisX->setRange(QDateTime::fromMSecsSinceEpoch(x0), QDateTime::fromMSecsSinceEpoch(x1));
    axisX->setTickCount(dayTickCount(x0, x1, 5));
    auto* axisY = keptAxis<QValueAxis>(chart, Qt::AlignLeft);
    axisY->setTitleText(tr("Range (°)"));
    axisY->setLabelFormat(QStringLiteral("%.0f"));

    double lo = jp.band.lowDeg, hi = jp.band.highDeg;
    auto* band = bandFor(x0, x1, jp.band.lowDeg - 0.5, jp.band.highDeg + 0.5, kBand, chart);
    band->setName(tr("Normative range (%1)").arg(QString::fromUtf8(jp.band.sources)));
    chart->addSeries(band);
    const auto& base = !jp.free.empty() ? jp.free : jp.restrained;
    if (!base.empty()) {
        auto* mdc = bandFor(x0, x1, base.front().rangeDeg - jp.mdcDeg, base.front().rangeDeg + jp.mdcDeg, kMdc, chart);
        mdc->setName(tr("Baseline ± MDC"));
        chart->addSeries(mdc);
        lo = std::min(lo, base.front().rangeDeg - jp.mdcDeg);
    }
    struct Spec {
        RomSeries kind;
        QLineSeries** slot;
        QColor colour;
        Qt::PenStyle style;
        QString name;
    };
    const Spec specs[] = {{RomSeries::Unaffected, &m_unaffected, kUnaffected, Qt::DotLine, tr("Unaffected side")},
                          {RomSeries::Restrained, &m_restrained, kRestrained, Qt::DashLine, tr("With trunk restraint")},
                          {RomSeries::Free, &m_free, kFree, Qt::SolidLine, tr("Without trunk restraint")}};
    for (const Spec& s : specs) {
        const auto& pts = m_logic.romSeries(m_joint, s.kind);
        for (const auto& p : pts) {
            lo = std::min(lo, p.rangeDeg);
            hi = std::max(hi, p.rangeDeg);
        }
        QLineSeries* line = lineFor(pts, s.colour, s.style);
        line->setName(s.name);
        chart->addSeries(line);
        *s.slot = line;
        const RomSeries kind = s.kind;
        connect(line, &QLineSeries::hovered, this, [this, line, kind](const QPointF& at, bool state) {
            showHover(m_logic.romPointText(m_joint, kind, nearestIndex(line, at)), state);
        });
        connect(line, &QLineSeries::clicked, this, [this, kind](const QPointF& at) {
            const auto& pts2 = m_logic.romSeries(m_joint, kind);
            if (pts2.empty()) return;
            auto best = std::min_element(pts2.begin(), pts2.end(), [&at](const auto& a, const auto& b) {
                return std::abs(static_cast<double>(a.startedAt.toMSecsSinceEpoch()) - at.x()) <
                       std::abs(static_cast<double>(b.startedAt.toMSecsSinceEpoch()) - at.x());
            });
            m_logic.openSession(best->sessionId);
        });
    }
    for (QAbstractSeries* s : chart->series()) {
        s->attachAxis(axisX);
        s->attachAxis(axisY);
    }
    std::vector<LegendEntry> legend{{kFree, QStringLiteral("━━"), tr("Without trunk restraint")},
                                    {kRestrained, QStringLiteral("╍╍"), tr("With trunk restraint")},
                                    {kUnaffected, QStringLiteral("┈┈"), tr("Unaffected side")},
                                    {kBand.darker(115), QStringLiteral("■"), band->name()}};
    if (!base.empty()) legend.push_back({kMdc.darker(115), QStringLiteral("■"), tr("Baseline ± MDC")});
    setLegend(Chart::Rom, legend);
    axisY->setTickCount(5);  // the default: applyNiceNumbers() changed it on the last build
    axisY->setRange(std::max(0.0, std::floor((lo - 10.0) / 10.0) * 10.0), std::ceil((hi + 10.0) / 10.0) * 10.0);
    axisY->applyNiceNumbers();
    QString text = m_logic.changeSummary(m_joint) + QLatin1Char('\n') + m_logic.mdcStatement(m_joint);
    if (d.sessions.empty()) text = tr("No session in this period.");
    m_change->setText(text);
}

void HistoryView::buildCompensationChart() {
    QChart* chart = m_compView->chart();
    useLocale(chart);
    chart->removeAllSeries();
    const ProgressData& d = m_logic.data();
    m_titles[1]->setText(tr("Compensation events per session").toHtmlEscaped());
    auto* cautions = new QBarSet(tr("Cautions"));
    auto* alerts = new QBarSet(tr("Alerts (≥ %1 cm)").arg(QLocale().toString(d.params.alertM * 100.0, 'f', 0)));
    cautions->setColor(QColor(0xFF, 0xE0, 0x82));
    alerts->setColor(QColor(0xB0, 0x00, 0x20));
    QStringList categories;
    int maxN = 1;
    for (const SessionProgress& s : d.sessions) {
        *cautions << (s.compensationEvents - s.compensationAlerts);
        *alerts << s.compensationAlerts;
        maxN = std::max(maxN, s.compensationEvents);
        categories << QLocale().toString(s.startedAt.toLocalTime().date(), dayMonthFormat());
    }
    auto* series = new QStackedBarSeries;
    series->append(cautions);
    series->append(alerts);
    chart->addSeries(series);
    auto* axisX = keptAxis<QBarCategoryAxis>(chart, Qt::AlignBottom);
    axisX->clear();
    axisX->append(categories);
    auto* axisY = keptAxis<QValueAxis>(chart, Qt::AlignLeft);
    axisY->setTickCount(5);  // the default: applyNiceNumbers() changed it on the last build
    axisY->setRange(0, maxN);
    axisY->applyNiceNumbers();
    axisY->setLabelFormat(QStringLiteral("%.0f"));
    axisY->setTitleText(tr("Events"));
    series->attachAxis(axisX);
    series->attachAxis(axisY);
    setLegend(Chart::Compensation, {{cautions->color(), QStringLiteral("■"), cautions->label()},
                                    {alerts->color(), QStringLiteral("■"), alerts->label()}});
    for (QBarSet* set : {cautions, alerts}) {
        connect(set, &QBarSet::hovered, this, [this](bool state, int index) {
            showHover(m_logic.compensationPointText(index), state);
        });
        connect(set, &QBarSet::clicked, this, [this](int index) {
            const auto& sessions = m_logic.data().sessions;
            if (index >= 0 && index < static_cast<int>(sessions.size()))
                m_logic.openSession(sessions[static_cast<std::size_t>(index)].id);
        });
    }
}

void HistoryView::buildFuglMeyerChart() {
    QChart* chart = m_fmaView->chart();
    useLocale(chart);
    chart->removeAllSeries();
    m_fmaLine = nullptr;
    const ProgressData& d = m_logic.data();
    m_titles[2]->setText(tr("Fugl-Meyer (FMA-UE motor)").toHtmlEscaped());
    auto* line = new QLineSeries;
    line->setName(tr("FMA-UE motor score"));
    line->setPen(QPen(kFma, 2.0));
    line->setPointsVisible(true);
    for (const auto& f : d.fuglMeyer)
        line->append(static_cast<qreal>(QDateTime(f.assessedOn, QTime(12, 0), Qt::UTC).toMSecsSinceEpoch()), f.motorScore);
    qint64 x0 = d.from.isValid() ? QDateTime(d.from, QTime(0, 0), Qt::UTC).toMSecsSinceEpoch() : 0;
    qint64 x1 = d.to.isValid() ? QDateTime(d.to.addDays(1), QTime(0, 0), Qt::UTC).toMSecsSinceEpoch() : 86400000;
    for (const auto& f : d.fuglMeyer) {
        const qint64 t = QDateTime(f.assessedOn, QTime(12, 0), Qt::UTC).toMSecsSinceEpoch();
        x0 = std::min(x0, t - 86400000);
        x1 = std::max(x1, t + 86400000);
    }
    if (!d.fuglMeyer.empty()) {
        const double b = d.fuglMeyer.front().motorScore;
        auto* mdc = bandFor(x0, x1, b - d.params.fuglMeyerMdcPoints, b + d.params.fuglMeyerMdcPoints, kMdc, chart);
        mdc->setName(tr("Baseline ± MDC"));
        chart->addSeries(mdc);
    }
    chart->addSeries(line);
    m_fmaLine = line;
    std::vector<LegendEntry> legend{{kFma, QStringLiteral("━━"), line->name()}};
    if (!d.fuglMeyer.empty()) legend.push_back({kMdc.darker(115), QStringLiteral("■"), tr("Baseline ± MDC")});
    setLegend(Chart::FuglMeyer, legend);
    auto* axisX = keptAxis<QDateTimeAxis>(chart, Qt::AlignBottom);
    axisX->setFormat(QStringLiteral("d MMM"));
    axisX->setRange(QDateTime::fromMSecsSinceEpoch(x0), QDateTime::fromMSecsSinceEpoch(x1));
    axisX->setTickCount(dayTickCount(x0, x1, 4));
    auto* axisY = keptAxis<QValueAxis>(chart, Qt::AlignLeft);
    axisY->setRange(0, 66);
    axisY->setTickCount(4);
    axisY->setLabelFormat(QStringLiteral("%.0f"));  // "%d" prints nothing once numbers are localised
    for (QAbstractSeries* s : chart->series()) {
        s->attachAxis(axisX);
        s->attachAxis(axisY);
    }
    connect(line, &QLineSeries::hovered, this, [this, line](const QPointF& at, bool state) {
        showHover(m_logic.fuglMeyerPointText(nearestIndex(line, at)), state);
    });
    if (d.fuglMeyerChange) {
        const bool real = std::abs(*d.fuglMeyerChange) >= d.params.fuglMeyerMdcPoints;
        m_fmaLabel->setText(tr("Change %1 points since %2 — %3")
                                .arg((*d.fuglMeyerChange > 0 ? QStringLiteral("+") : QString()) + QLocale().toString(*d.fuglMeyerChange),
                                     QLocale().toString(d.fuglMeyer.front().assessedOn, QLocale::ShortFormat),
                                     real ? tr("beyond the MDC of %1 points").arg(QLocale().toString(d.params.fuglMeyerMdcPoints, 'f', 2))
                                          : tr("within the MDC of %1 points").arg(QLocale().toString(d.params.fuglMeyerMdcPoints, 'f', 2))));
    } else {
        m_fmaLabel->setText(d.fuglMeyer.empty() ? tr("No Fugl-Meyer score yet: add one below.")
                                                : tr("One score: add another to see the change."));
    }
}

void HistoryView::addScore() {
    m_logic.addFuglMeyer(m_fmaDate->date(), m_fmaScore->value());
}

void HistoryView::removeScore() {
    const QModelIndex current = m_fmaTable->currentIndex();
    const auto& scores = m_logic.data().fuglMeyer;
    if (scores.empty()) return;
    const int row = current.isValid() ? current.row() : static_cast<int>(scores.size()) - 1;
    m_logic.removeFuglMeyer(scores.at(static_cast<std::size_t>(row)).assessedOn);
}

void HistoryView::retranslate() {
    m_jointLabel->setText(tr("&Joint:"));
    m_periodLabel->setText(tr("&Period:"));
    m_fromLabel->setText(tr("&From:"));
    m_toLabel->setText(tr("&To:"));
    m_periodFrom->setSpecialValueText(tr("first session"));
    for (QDateEdit* e : {m_periodFrom, m_periodTo}) useLocaleDates(e);
    useLocaleDates(m_fmaDate, false);
    // QDateEdit sizes itself for dates only; the start's "first session"
    // ("primera sesión") must fit whole too. The edit's chrome (frame, the
    // calendar button) is what the end's hint adds to its text.
    const QFontMetrics fm(m_periodFrom->font());
    const int chrome = m_periodTo->sizeHint().width() - fm.horizontalAdvance(m_periodTo->text());
    m_periodFrom->setMinimumWidth(
        std::max(m_periodTo->sizeHint().width(), chrome + fm.horizontalAdvance(m_periodFrom->specialValueText())));
    for (int i = 0; i < m_periodBox->count(); ++i)
        m_periodBox->setItemText(i, historyPeriodName(static_cast<HistoryPeriod>(m_periodBox->itemData(i).toInt())));
    m_periodBox->setToolTip(tr("Sessions and scores shown: a recent period, all of them, or the dates chosen"));
    for (int j = 0; j < kJointCount; ++j) m_jointBox->setItemText(j, historyJointName(j));
    m_fmaAdd->setText(tr("&Add score"));
    m_fmaAdd->setToolTip(tr("Store the Fugl-Meyer score for the chosen date (undo with Ctrl+Z)"));
    m_fmaRemove->setText(tr("&Delete score"));
    m_fmaScore->setToolTip(tr("FMA-UE motor score, 0–66"));
    m_fmaDate->setToolTip(tr("Date of the assessment"));
    m_undo->setStatusTip(tr("Undo the last Fugl-Meyer change"));
    m_redo->setStatusTip(tr("Redo the last undone Fugl-Meyer change"));
    fitMinimumWidth();
}

void HistoryView::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
        refresh();
    }
    QWidget::changeEvent(event);
}

}  // namespace armrehab::ui
