// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/alerts/compensation_banner.h"

#include <QAccessible>
#include <QEvent>
#include <QFont>
#include <QFontMetricsF>
#include <QLocale>
#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace armrehab::ui {

CompensationBanner::CompensationBanner(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setAttribute(Qt::WA_OpaquePaintEvent);
    m_refresh.setInterval(200);
    connect(&m_refresh, &QTimer::timeout, this, [this] {
        if (m_monitor == nullptr) return;
        m_displacementM = m_monitor->currentDisplacementM();
        updateAccessibleText();
        update();
    });
    updateAccessibleText();
}

QColor CompensationBanner::backgroundColour(AlertLevel level) {
    switch (level) {
        case AlertLevel::Alert: return QColor(0xB0, 0x00, 0x20);    // dark red (relative luminance ≈ 0.09)
        case AlertLevel::Caution: return QColor(0xF2, 0xC2, 0x00);  // yellow (≈ 0.57)
        case AlertLevel::Normal: break;
    }
    return QColor(0xDD, 0xE7, 0xEE);  // calm blue-grey
}

QColor CompensationBanner::textColour(AlertLevel level) {
    return level == AlertLevel::Alert ? QColor(Qt::white) : QColor(0x11, 0x11, 0x11);
}

void CompensationBanner::setMonitor(CompensationMonitor* monitor) {
    disconnect(m_connection);
    disconnect(m_destroyedConnection);
    m_monitor = monitor;
    if (monitor == nullptr) {
        m_refresh.stop();
        return;
    }
    setLevels(monitor->params().cautionM, monitor->params().alertM);
    // The connection dies with the monitor, so capturing it is safe.
    m_connection = connect(monitor, &CompensationMonitor::levelChanged, this, [this, monitor](AlertLevel level, double) {
        setLevels(monitor->params().cautionM, monitor->params().alertM);
        setLevel(level, monitor->currentDisplacementM());
    });
    m_destroyedConnection = connect(monitor, &QObject::destroyed, this, [this] {
        m_monitor = nullptr;
        m_refresh.stop();
    });
    setLevel(monitor->level(), monitor->currentDisplacementM());
}

void CompensationBanner::setLevels(double cautionM, double alertM) {
    m_cautionM = cautionM;
    m_alertM = alertM;
    updateAccessibleText();
    update();
}

void CompensationBanner::setLevel(AlertLevel level, double displacementM) {
    const bool rose = static_cast<int>(level) > static_cast<int>(m_level);
    m_level = level;
    m_displacementM = displacementM;
    if (m_monitor != nullptr && level != AlertLevel::Normal) {
        m_refresh.start();
    } else {
        m_refresh.stop();
    }
    updateAccessibleText();
    if (rose && level == AlertLevel::Alert) {
        QAccessibleEvent event(this, QAccessible::Alert);
        QAccessible::updateAccessibility(&event);
    }
    update();
}

QString CompensationBanner::title() const {
    switch (m_level) {
        case AlertLevel::Alert: return tr("ALERT: trunk compensation");
        case AlertLevel::Caution: return tr("CAUTION: trunk moving");
        case AlertLevel::Normal: break;
    }
    return tr("Trunk position OK");
}

QString CompensationBanner::detail() const {
    const QLocale locale;
    const QString now = locale.toString(m_displacementM * 100.0, 'f', 1);
    switch (m_level) {
        case AlertLevel::Alert:
            return tr("Shoulder %1 cm from its start position (alert level %2 cm). "
                      "Ask the patient to sit back and keep the trunk still.")
                .arg(now, locale.toString(m_alertM * 100.0, 'f', 0));
        case AlertLevel::Caution:
            return tr("Shoulder %1 cm from its start position (caution level %2 cm, therapist-set, "
                      "not evidence-based for stroke).")
                .arg(now, locale.toString(m_cautionM * 100.0, 'f', 0));
        case AlertLevel::Normal: break;
    }
    return tr("Shoulder within %1 cm of its start position.").arg(locale.toString(m_cautionM * 100.0, 'f', 0));
}

void CompensationBanner::updateAccessibleText() {
    setAccessibleName(title());
    setAccessibleDescription(detail());
    setToolTip(detail());
}

QSize CompensationBanner::sizeHint() const {
    const QFontMetrics fm(font());
    return {fm.averageCharWidth() * 90, fm.height() * 7};
}

QSize CompensationBanner::minimumSizeHint() const {
    const QFontMetrics fm(font());
    return {fm.averageCharWidth() * 40, fm.height() * 5};
}

void CompensationBanner::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        updateAccessibleText();
        update();
    }
    QWidget::changeEvent(event);
}

void CompensationBanner::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing, true);
    const QColor bg = backgroundColour(m_level);
    const QColor fg = textColour(m_level);
    p.fillRect(rect(), bg);

    const QRectF r = QRectF(rect()).adjusted(0.5, 0.5, -0.5, -0.5);
    const double h = r.height();
    const double pad = h * 0.12;
    // Icon: a square of the banner's height less the padding, on the left.
    const double side = h - 2.0 * pad;
    const QRectF icon(r.left() + pad, r.top() + pad, side, side);
    const QPointF c = icon.center();
    QPen outline(fg, std::max(2.0, side * 0.06));
    outline.setJoinStyle(Qt::RoundJoin);
    p.setPen(outline);
    p.setBrush(Qt::NoBrush);
    if (m_level == AlertLevel::Alert) {
        QPolygonF octagon;
        for (int k = 0; k < 8; ++k) {
            const double a = std::numbers::pi / 8.0 + k * std::numbers::pi / 4.0;
            octagon << c + QPointF(0.46 * side * std::cos(a), 0.46 * side * std::sin(a));
        }
        p.drawPolygon(octagon);
    } else if (m_level == AlertLevel::Caution) {
        QPolygonF triangle;
        triangle << QPointF(c.x(), icon.top() + 0.06 * side) << QPointF(icon.right() - 0.04 * side, icon.bottom() - 0.1 * side)
                 << QPointF(icon.left() + 0.04 * side, icon.bottom() - 0.1 * side);
        p.drawPolygon(triangle);
    } else {
        p.drawEllipse(c, 0.42 * side, 0.42 * side);
        QPainterPath tick;
        tick.moveTo(c + QPointF(-0.2 * side, 0.0));
        tick.lineTo(c + QPointF(-0.05 * side, 0.16 * side));
        tick.lineTo(c + QPointF(0.22 * side, -0.16 * side));
        p.drawPath(tick);
    }
    if (m_level != AlertLevel::Normal) {  // the exclamation mark
        const double top = m_level == AlertLevel::Caution ? icon.top() + 0.34 * side : icon.top() + 0.24 * side;
        QPen bar(fg, side * 0.09, Qt::SolidLine, Qt::RoundCap);
        p.setPen(bar);
        p.drawLine(QPointF(c.x(), top), QPointF(c.x(), icon.top() + 0.62 * side));
        p.drawPoint(QPointF(c.x(), icon.top() + 0.76 * side));
    }

    // Text: the title takes ~40 % of the height, the detail below it, both
    // shrunk to fit the width (Spanish is ~25 % longer).
    const QRectF text(icon.right() + pad, r.top() + pad * 0.6, r.right() - icon.right() - 2.0 * pad,
                      h - 1.2 * pad);
    QFont titleFont = font();
    titleFont.setBold(true);
    titleFont.setPixelSize(std::max(12, static_cast<int>(h * 0.36)));
    while (titleFont.pixelSize() > 12 && QFontMetricsF(titleFont).horizontalAdvance(title()) > text.width())
        titleFont.setPixelSize(titleFont.pixelSize() - 1);
    QFont detailFont = font();
    detailFont.setPixelSize(std::max(10, std::min(static_cast<int>(h * 0.15), titleFont.pixelSize() * 2 / 3)));
    const double titleH = QFontMetricsF(titleFont).height();
    const QRectF detailRect(text.left(), text.top() + titleH, text.width(), text.height() - titleH);
    while (detailFont.pixelSize() > 9 &&
           QFontMetricsF(detailFont)
                   .boundingRect(detailRect, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, detail())
                   .height() > detailRect.height())
        detailFont.setPixelSize(detailFont.pixelSize() - 1);
    p.setPen(fg);
    p.setFont(titleFont);
    p.drawText(QRectF(text.left(), text.top(), text.width(), titleH), Qt::AlignLeft | Qt::AlignVCenter, title());
    p.setFont(detailFont);
    p.drawText(detailRect, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, detail());
}

}  // namespace armrehab::ui
