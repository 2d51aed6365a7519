// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/alerts/compensation_map.h"

#include "db/results.h"

#include <QEvent>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace armrehab::ui {

// --- CompensationMap ------------------------------------------------------------------

CompensationMap::CompensationMap(int directions) {
    if (directions < 1 || directions > 64)
        throw std::invalid_argument("CompensationMap: expected 1..64 directions, got " + std::to_string(directions));
    m_caution.assign(static_cast<std::size_t>(directions), 0);
    m_alert.assign(static_cast<std::size_t>(directions), 0);
}

void CompensationMap::addEvent(std::optional<int> targetIndex, AlertLevel level) {
    if (level == AlertLevel::Normal) return;
    if (!targetIndex || *targetIndex < 0 || *targetIndex >= directions()) {
        ++m_unassigned;
        return;
    }
    auto& counts = level == AlertLevel::Alert ? m_alert : m_caution;
    ++counts[static_cast<std::size_t>(*targetIndex)];
}

void CompensationMap::addEvents(const std::vector<LiveCompensationEvent>& events) {
    for (const auto& e : events) addEvent(e.targetIndex, e.level);
}

void CompensationMap::addTrialResults(const db::TrialResults& results, double alertM) {
    for (const db::CompensationEvent& e : results.compensationEvents) {
        std::optional<int> target;
        if (e.movementIndex) {
            for (const db::MovementResult& m : results.movements) {
                if (m.index == *e.movementIndex) {
                    target = m.targetIndex;
                    break;
                }
            }
        }
        addEvent(target, e.peakDisplacementM >= alertM ? AlertLevel::Alert : AlertLevel::Caution);
    }
}

void CompensationMap::clear() {
    std::fill(m_caution.begin(), m_caution.end(), 0);
    std::fill(m_alert.begin(), m_alert.end(), 0);
    m_unassigned = 0;
}

int CompensationMap::cautionCount(int direction) const {
    return direction >= 0 && direction < directions() ? m_caution[static_cast<std::size_t>(direction)] : 0;
}

int CompensationMap::alertCount(int direction) const {
    return direction >= 0 && direction < directions() ? m_alert[static_cast<std::size_t>(direction)] : 0;
}

int CompensationMap::maxTotal() const {
    int m = 0;
    for (int k = 0; k < directions(); ++k) m = std::max(m, total(k));
    return m;
}

int CompensationMap::grandTotal() const {
    int n = m_unassigned;
    for (int k = 0; k < directions(); ++k) n += total(k);
    return n;
}

double CompensationMap::angleRad(int direction) const {
    return 2.0 * std::numbers::pi * static_cast<double>(direction) / static_cast<double>(directions());
}

// --- CompensationMapWidget --------------------------------------------------------------

CompensationMapWidget::CompensationMapWidget(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    updateAccessibleText();
}

void CompensationMapWidget::setMap(const CompensationMap& map) {
    m_map = map;
    updateAccessibleText();
    update();
}

QColor CompensationMapWidget::sectorColour(int count, int maxCount) {
    if (count <= 0 || maxCount <= 0) return QColor(0xEE, 0xEE, 0xEE);
    // From light yellow (one event when the busiest has many) to dark red.
    const double t = maxCount == 1 ? 1.0 : static_cast<double>(count - 1) / static_cast<double>(maxCount - 1);
    const QColor lo(0xFF, 0xE0, 0x82);
    const QColor hi(0xB0, 0x00, 0x20);
    auto mix = [t](int a, int b) { return static_cast<int>(std::lround(a + (b - a) * t)); };
    return QColor(mix(lo.red(), hi.red()), mix(lo.green(), hi.green()), mix(lo.blue(), hi.blue()));
}

QRectF CompensationMapWidget::discRect() const {
    const QFontMetricsF fm(font());
    const double titleH = 2.0 * fm.height();
    const double captionH = 3.0 * fm.height();  // legend + empty-state line
    const double labelMargin = 2.2 * fm.height();
    // Left and right the labels are as wide as their text (Spanish is longer).
    const double sideMargin = fm.horizontalAdvance(tr("Target %1").arg(m_map.directions())) + 1.5 * fm.height();
    const double availW = width() - 2.0 * sideMargin;
    const double availH = height() - titleH - captionH - 2.0 * labelMargin;
    const double side = std::max(10.0, std::min(availW, availH));
    return {(width() - side) / 2.0, titleH + labelMargin + (availH - side) / 2.0, side, side};
}

QSize CompensationMapWidget::sizeHint() const {
    const QFontMetrics fm(font());
    return {fm.height() * 26, fm.height() * 30};
}

QSize CompensationMapWidget::minimumSizeHint() const {
    // discRect()'s title, caption and label margins take 9.4 lines: at its
    // smallest the disc keeps 5.6 lines (about 95 px at 17 px a line), still
    // large enough to tell its sectors apart, so that a small screen's trial
    // summary can give the movements table the height.
    const QFontMetrics fm(font());
    return {fm.height() * 16, fm.height() * 15};
}

void CompensationMapWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        updateAccessibleText();
        update();
    }
    QWidget::changeEvent(event);
}

void CompensationMapWidget::updateAccessibleText() {
    setAccessibleName(tr("Compensation map"));
    QStringList parts;
    for (int k = 0; k < m_map.directions(); ++k) {
        if (m_map.total(k) > 0)
            parts << tr("target %1: alerts %2, cautions %3").arg(k + 1).arg(m_map.alertCount(k)).arg(m_map.cautionCount(k));
    }
    setAccessibleDescription(parts.isEmpty() ? tr("No compensation events") : parts.join(QStringLiteral("; ")));
}

void CompensationMapWidget::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing, true);
    p.fillRect(rect(), palette().base());
    const QFontMetricsF fm(font());
    const QColor ink = palette().color(QPalette::Text);

    QFont titleFont = font();
    titleFont.setBold(true);
    p.setFont(titleFont);
    p.setPen(ink);
    // Two lines are kept for the title (discRect()): in a narrow column (the
    // patient page beside the list, in Spanish) it wraps instead of losing
    // both ends.
    p.drawText(QRectF(0.5 * fm.height(), 0, width() - fm.height(), 2.0 * fm.height()),
               Qt::AlignCenter | Qt::TextWordWrap, tr("Compensation events per target direction"));
    p.setFont(font());

    const QRectF disc = discRect();
    const QPointF c = disc.center();
    const double r = disc.width() / 2.0;
    const int n = m_map.directions();
    const int maxCount = m_map.maxTotal();
    const double half = 180.0 / n;  // degrees
    for (int k = 0; k < n; ++k) {
        const double centreDeg = 360.0 * k / n;
        QPainterPath wedge;
        wedge.moveTo(c);
        // Qt's arcs: degrees counter-clockwise from 3 o'clock on screen (y up) —
        // the same convention as the targets seen from above.
        wedge.arcTo(disc, centreDeg - half, 2.0 * half);
        wedge.closeSubpath();
        p.setPen(QPen(palette().color(QPalette::Base), 2.0));
        p.setBrush(sectorColour(m_map.total(k), maxCount));
        p.drawPath(wedge);
    }
    // Rings at ⅓ and ⅔ of the radius help read the map; the centre is the
    // roulette's centre, where every movement starts.
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(QColor(0x99, 0x99, 0x99), 1.0, Qt::DotLine));
    p.drawEllipse(c, r, r);
    p.setPen(QPen(ink, 1.0));
    p.setBrush(palette().base());
    p.drawEllipse(c, 0.08 * r, 0.08 * r);

    for (int k = 0; k < n; ++k) {
        const double a = m_map.angleRad(k);
        const QPointF dir(std::cos(a), -std::sin(a));
        // Count near the rim (the middle of the sector stays plain colour).
        const int total = m_map.total(k);
        if (total > 0) {
            const QPointF at = c + 0.8 * r * dir;
            QFont countFont = font();
            countFont.setBold(true);
            p.setFont(countFont);
            const int maxC = maxCount;
            const QColor fill = sectorColour(total, maxC);
            p.setPen(fill.lightnessF() < 0.45f ? QColor(Qt::white) : QColor(0x11, 0x11, 0x11));
            p.drawText(QRectF(at.x() - 2.0 * fm.height(), at.y() - fm.height() / 2.0, 4.0 * fm.height(), fm.height()),
                       Qt::AlignCenter, QString::number(total));
            p.setFont(font());
        }
        // Target label outside the circle: its nearest edge 0.4 em off the rim.
        const QString label = tr("Target %1").arg(k + 1);
        const double halfW = fm.horizontalAdvance(label) / 2.0;
        const double halfH = fm.height() / 2.0;
        const double reach = std::abs(dir.x()) * halfW + std::abs(dir.y()) * halfH;
        const QPointF lab = c + (r + 0.4 * fm.height() + reach) * dir;
        p.setPen(ink);
        p.drawText(QRectF(lab.x() - halfW - 2.0, lab.y() - halfH, 2.0 * halfW + 4.0, fm.height()), Qt::AlignCenter,
                   label);
    }

    // Caption: legend, or the empty state.
    const QRectF caption(0, height() - 3.0 * fm.height(), width(), 3.0 * fm.height());
    QString text;
    if (m_map.grandTotal() == 0) {
        text = tr("No compensation events in this trial.");
    } else {
        int alerts = 0;
        int cautions = 0;
        for (int k = 0; k < n; ++k) {
            alerts += m_map.alertCount(k);
            cautions += m_map.cautionCount(k);
        }
        text = tr("Alerts: %1 · Cautions: %2 · darker = more events").arg(alerts).arg(cautions);
        if (m_map.unassigned() > 0) text += QLatin1Char(' ') + tr("%1 without a target.").arg(m_map.unassigned());
    }
    p.setPen(ink);
    p.drawText(caption, Qt::AlignCenter | Qt::TextWordWrap, text);
}

}  // namespace armrehab::ui
