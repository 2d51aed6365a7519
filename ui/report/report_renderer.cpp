// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/report/report_renderer.h"

#include "ui/history/history_logic.h"

#include <QFile>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QPagedPaintDevice>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QTextLayout>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace armrehab::ui {

// --- geometry (points) -----------------------------------------------------------------
namespace {

constexpr double kMarginX = 50.0;      // left and right margin
constexpr double kHeaderTop = 28.0;    // running header baseline area
constexpr double kContentTop = 62.0;   // first content line
constexpr double kContentBottom = 52.0;  // space kept free for the footer
constexpr double kGap = 10.0;          // between blocks
constexpr double kRomChartH = 130.0;
constexpr double kSmallChartH = 150.0;

QFont font(int pixelSize, bool bold = false) {
    QFont f(QStringLiteral("DejaVu Sans"));
    f.setStyleHint(QFont::SansSerif);
    // Pixel sizes in the report's point coordinates (the painter is scaled
    // to points), so 9 means 9 pt on paper at any device resolution.
    f.setPixelSize(pixelSize);
    f.setBold(bold);
    return f;
}

double lineH(int pixelSize) { return QFontMetricsF(font(pixelSize)).height(); }

/// Height of `text` wrapped to `width` in `f`.
double wrappedHeight(const QString& text, const QFont& f, double width) {
    const QFontMetricsF fm(f);
    return fm.boundingRect(QRectF(0, 0, width, 1e6), Qt::TextWordWrap, text).height();
}

QRectF plotOf(const QRectF& frame) { return frame.adjusted(38.0, 8.0, -8.0, -20.0); }

double niceStep(double span, int ticks) {
    const double raw = span / std::max(1, ticks);
    const double mag = std::pow(10.0, std::floor(std::log10(std::max(raw, 1e-9))));
    for (double m : {1.0, 2.0, 5.0, 10.0}) {
        if (raw <= m * mag) return m * mag;
    }
    return 10.0 * mag;
}

struct Series {
    std::vector<QPointF> points;  // x: ms since epoch, y: value
    QColor colour;
    Qt::PenStyle style = Qt::SolidLine;
};

struct TimeChart {
    qint64 x0 = 0;
    qint64 x1 = 1;
    std::optional<std::pair<double, double>> band;      // normative
    std::optional<std::pair<double, double>> mdcBand;   // baseline ± MDC
    std::vector<Series> series;
    std::optional<std::pair<double, double>> fixedY;
    QString yUnit;
    QString empty;  // text when no series has points
};

void drawFrame(QPainter& p, const QRectF& frame) {
    p.setPen(QPen(QColor(0x88, 0x88, 0x88), 0.6));
    p.setBrush(Qt::NoBrush);
    p.drawRect(frame);
}

void drawTimeChart(QPainter& p, const QRectF& frame, const TimeChart& c, const QLocale& locale) {
    drawFrame(p, frame);
    const QRectF plot = plotOf(frame);
    double lo = 1e300;
    double hi = -1e300;
    bool any = false;
    for (const Series& s : c.series) {
        for (const QPointF& pt : s.points) {
            lo = std::min(lo, pt.y());
            hi = std::max(hi, pt.y());
            any = true;
        }
    }
    for (const auto& b : {c.band, c.mdcBand}) {
        if (b) {
            lo = std::min(lo, b->first);
            hi = std::max(hi, b->second);
        }
    }
    if (c.fixedY) {
        lo = c.fixedY->first;
        hi = c.fixedY->second;
    }
    if (lo > hi) {
        lo = 0.0;
        hi = 1.0;
    }
    if (hi - lo < 1e-9) {
        lo -= 5.0;
        hi += 5.0;
    }
    const double step = niceStep(hi - lo, 5);
    if (!c.fixedY) {
        lo = std::floor(lo / step) * step;
        hi = std::ceil(hi / step) * step;
        if (lo < 0.0 && c.yUnit == QStringLiteral("°")) lo = std::min(0.0, lo);
    }
    const double xSpan = static_cast<double>(std::max<qint64>(1, c.x1 - c.x0));
    auto X = [&](double ms) { return plot.left() + (ms - static_cast<double>(c.x0)) / xSpan * plot.width(); };
    auto Y = [&](double v) { return plot.bottom() - (v - lo) / (hi - lo) * plot.height(); };

    p.save();
    p.setClipRect(plot);
    if (c.band) {
        p.fillRect(QRectF(QPointF(plot.left(), Y(c.band->second)), QPointF(plot.right(), Y(c.band->first)))
                       .normalized()
                       .adjusted(0, -0.6, 0, 0.6),
                   ReportColours::band());
    }
    if (c.mdcBand) {
        p.fillRect(QRectF(QPointF(plot.left(), Y(c.mdcBand->second)), QPointF(plot.right(), Y(c.mdcBand->first)))
                       .normalized(),
                   ReportColours::mdc());
        p.setPen(QPen(QColor(0x80, 0x70, 0xB0), 0.5, Qt::DashLine));
        const double mid = (c.mdcBand->first + c.mdcBand->second) / 2.0;
        p.drawLine(QPointF(plot.left(), Y(mid)), QPointF(plot.right(), Y(mid)));
    }
    p.restore();

    // Grid and y labels.
    p.setFont(font(7));
    const QFontMetricsF fm(font(7));
    for (double v = lo; v <= hi + step * 0.01; v += step) {
        const double y = Y(v);
        p.setPen(QPen(QColor(0xDD, 0xDD, 0xDD), 0.4));
        p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
        p.setPen(QColor(0x33, 0x33, 0x33));
        p.drawText(QRectF(frame.left() + 1.0, y - fm.height() / 2.0, plot.left() - frame.left() - 4.0, fm.height()),
                   Qt::AlignRight | Qt::AlignVCenter, locale.toString(v, 'f', step < 1.0 ? 1 : 0) + c.yUnit);
    }
    // x labels: up to 5 dates spread over the period.
    const int xTicks = 4;
    for (int i = 0; i <= xTicks; ++i) {
        const double ms = static_cast<double>(c.x0) + xSpan * i / xTicks;
        const double x = X(ms);
        p.setPen(QPen(QColor(0xDD, 0xDD, 0xDD), 0.4));
        p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
        p.setPen(QColor(0x33, 0x33, 0x33));
        const QDate d = QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(ms), Qt::UTC).date();
        const QString label = locale.toString(d, QStringLiteral("d MMM yy"));
        const double w = fm.horizontalAdvance(label) + 4.0;
        const double left = std::clamp(x - w / 2.0, frame.left(), frame.right() - w);
        p.drawText(QRectF(left, plot.bottom() + 3.0, w, fm.height()), Qt::AlignCenter, label);
    }
    p.setPen(QPen(QColor(0x66, 0x66, 0x66), 0.6));
    p.drawLine(plot.bottomLeft(), plot.bottomRight());
    p.drawLine(plot.bottomLeft(), plot.topLeft());

    p.save();
    p.setClipRect(plot.adjusted(-3, -3, 3, 3));
    p.setRenderHint(QPainter::Antialiasing, true);
    for (const Series& s : c.series) {
        if (s.points.empty()) continue;
        QPen pen(s.colour, 1.6, s.style);
        pen.setCapStyle(Qt::RoundCap);
        p.setPen(pen);
        QPolygonF line;
        for (const QPointF& pt : s.points) line << QPointF(X(pt.x()), Y(pt.y()));
        p.drawPolyline(line);
        p.setPen(QPen(s.colour, 0.8));
        p.setBrush(s.colour);
        for (const QPointF& pt : line) p.drawEllipse(pt, 2.2, 2.2);
    }
    p.restore();
    if (!any && !c.empty.isEmpty()) {
        p.setPen(QColor(0x55, 0x55, 0x55));
        p.setFont(font(8));
        p.drawText(plot, Qt::AlignCenter | Qt::TextWordWrap, c.empty);
    }
}

QColor sectorColour(int count, int maxCount) {
    // The same ramp as the live compensation map (ui/alerts/compensation_map.cpp).
    if (count <= 0 || maxCount <= 0) return QColor(0xEE, 0xEE, 0xEE);
    const double t = maxCount == 1 ? 1.0 : static_cast<double>(count - 1) / static_cast<double>(maxCount - 1);
    const QColor a(0xFF, 0xE0, 0x82);
    const QColor b(0xB0, 0x00, 0x20);
    auto mix = [t](int x, int y) { return static_cast<int>(std::lround(x + (y - x) * t)); };
    return QColor(mix(a.red(), b.red()), mix(a.green(), b.green()), mix(a.blue(), b.blue()));
}

void drawCompensationMap(QPainter& p, const QRectF& frame, const DirectionCounts& counts, const QLocale& locale) {
    drawFrame(p, frame);
    const QRectF plot = frame.adjusted(8, 8, -8, -8);
    const QFontMetricsF fm(font(7));
    const double labelW = fm.horizontalAdvance(QStringLiteral("T00")) + 6.0;
    const double side = std::min(plot.width() - 2.0 * labelW, plot.height() - 2.0 * fm.height() - 14.0);
    const QRectF disc(plot.center().x() - side / 2.0, plot.top() + fm.height() + 4.0, side, side);
    const QPointF c = disc.center();
    const int n = std::max(1, counts.directions());
    const int maxCount = counts.maxTotal();
    const double half = 180.0 / n;
    p.save();
    p.setRenderHint(QPainter::Antialiasing, true);
    for (int k = 0; k < n; ++k) {
        QPainterPath wedge;
        wedge.moveTo(c);
        wedge.arcTo(disc, 360.0 * k / n - half, 2.0 * half);
        wedge.closeSubpath();
        p.setPen(QPen(Qt::white, 1.0));
        p.setBrush(sectorColour(counts.total(k), maxCount));
        p.drawPath(wedge);
    }
    p.setFont(font(7, true));
    for (int k = 0; k < n; ++k) {
        const double a = 2.0 * std::numbers::pi * k / n;
        const QPointF dir(std::cos(a), -std::sin(a));
        const int total = counts.total(k);
        if (total > 0) {
            const QColor fill = sectorColour(total, maxCount);
            p.setPen(fill.lightnessF() < 0.45f ? QColor(Qt::white) : QColor(0x11, 0x11, 0x11));
            const QPointF at = c + 0.68 * side / 2.0 * dir;
            p.drawText(QRectF(at.x() - 12, at.y() - 5, 24, 10), Qt::AlignCenter, locale.toString(total));
        }
        p.setPen(QColor(0x33, 0x33, 0x33));
        const QPointF lab = c + (side / 2.0 + labelW / 2.0) * dir;
        p.drawText(QRectF(lab.x() - labelW / 2.0, lab.y() - fm.height() / 2.0, labelW, fm.height()), Qt::AlignCenter,
                   QStringLiteral("T%1").arg(k + 1));
    }
    p.restore();
}

}  // namespace

// --- blocks ---------------------------------------------------------------------------------

struct ReportRenderer::Block {
    double height = 0.0;
    bool keepWithNext = false;  ///< a heading: never last on a page
    std::optional<ReportBoxKind> box;
    int joint = -1;
    /// The chart frame inside the block's rectangle.
    std::function<QRectF(const QRectF&)> frameOf;
    std::function<void(QPainter&, const QRectF&)> paint;
    const Block* repeatHeader = nullptr;  ///< table row: this header starts each page
};

struct ReportRenderer::Placed {
    QRectF rect;
    const Block* block = nullptr;
};

ReportRenderer::ReportRenderer(ProgressData data, ReportOptions options)
    : m_data(std::move(data)), m_options(std::move(options)) {
    if (!m_options.generatedOn.isValid()) m_options.generatedOn = QDate::currentDate();
}

QString ReportRenderer::title() const {
    return tr("Progress report — %1, %2").arg(m_data.patient.familyName, m_data.patient.givenName);
}

QPageSize reportPageSize(const QString& name) {
    const QString n = name.trimmed().toLower();
    if (n == QLatin1String("a4")) return QPageSize(QPageSize::A4);
    if (n == QLatin1String("letter")) return QPageSize(QPageSize::Letter);
    throw std::invalid_argument(("page size: expected a4 or letter, got '" + name + "'").toStdString());
}

std::vector<ReportRenderer::Block> ReportRenderer::blocks(double W) const {
    const QLocale& L = m_options.locale;
    const ProgressData& d = m_data;
    auto dayText = [&L](const QDate& day) { return day.isValid() ? L.toString(day, QStringLiteral("d MMM yyyy")) : QStringLiteral("—"); };
    auto num = [&L](double v, int dec = 1) { return L.toString(v, 'f', dec); };
    auto sideText = [](const QString& s) {
        if (s == QLatin1String("left")) return tr("left");
        if (s == QLatin1String("right")) return tr("right");
        if (s == QLatin1String("both")) return tr("both");
        if (s == QLatin1String("none")) return tr("none");
        return tr("unknown");
    };
    auto sexText = [](const QString& s) {
        if (s == QLatin1String("female")) return tr("female");
        if (s == QLatin1String("male")) return tr("male");
        if (s == QLatin1String("other")) return tr("other");
        return tr("unknown");
    };
    std::vector<Block> out;
    out.reserve(64 + d.sessions.size());

    auto heading = [&](const QString& text) {
        Block b;
        b.height = lineH(11) + 4.0;
        b.keepWithNext = true;
        b.paint = [text](QPainter& p, const QRectF& r) {
            p.setFont(font(11, true));
            p.setPen(QColor(0x1A, 0x3A, 0x6A));
            p.drawText(r, Qt::AlignLeft | Qt::AlignBottom, text);
        };
        out.push_back(std::move(b));
    };
    auto paragraph = [&](const QString& text, int size = 8, bool keep = false) {
        Block b;
        b.height = wrappedHeight(text, font(size), W) + 2.0;
        b.keepWithNext = keep;
        b.paint = [text, size](QPainter& p, const QRectF& r) {
            p.setFont(font(size));
            p.setPen(QColor(0x11, 0x11, 0x11));
            p.drawText(r, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, text);
        };
        out.push_back(std::move(b));
    };

    // Title and patient.
    {
        const db::Patient& pt = d.patient;
        QString dob = dayText(pt.dateOfBirth);
        if (d.ageYears) dob += QStringLiteral(" ") + tr("(%1 years)").arg(*d.ageYears);
        const std::vector<std::pair<QString, QString>> left = {
            {tr("Patient"), QStringLiteral("%1, %2").arg(pt.familyName, pt.givenName)},
            {tr("Record number"), pt.recordNumber},
            {tr("Date of birth"), dob},
            {tr("Sex"), sexText(pt.sex)},
        };
        const std::vector<std::pair<QString, QString>> right = {
            {tr("Affected side"), sideText(pt.affectedSide)},
            {tr("Diagnosis"), pt.diagnosis.isEmpty() ? QStringLiteral("—") : pt.diagnosis},
            {tr("Period"), tr("%1 to %2").arg(dayText(d.from), dayText(d.to))},
            {tr("Sessions"), L.toString(static_cast<int>(d.sessions.size()))},
        };
        Block b;
        const double rowH = lineH(9) + 2.0;
        b.height = lineH(16) + lineH(12) + 10.0 + 4.0 * rowH + 4.0;
        const QString clinic = m_options.clinicName.isEmpty() ? QStringLiteral("ArmRehab") : m_options.clinicName;
        const QString generated = tr("Generated on %1").arg(dayText(m_options.generatedOn));
        b.paint = [=](QPainter& p, const QRectF& r) {
            double y = r.top();
            p.setPen(QColor(0x1A, 0x3A, 0x6A));
            p.setFont(font(16, true));
            p.drawText(QRectF(r.left(), y, r.width(), lineH(16)), Qt::AlignLeft, clinic);
            y += lineH(16);
            p.setFont(font(12));
            p.drawText(QRectF(r.left(), y, r.width(), lineH(12)), Qt::AlignLeft, tr("Progress report"));
            p.setFont(font(8));
            p.setPen(QColor(0x55, 0x55, 0x55));
            p.drawText(QRectF(r.left(), y, r.width(), lineH(12)), Qt::AlignRight | Qt::AlignVCenter, generated);
            y += lineH(12) + 4.0;
            p.setPen(QPen(QColor(0x1A, 0x3A, 0x6A), 0.8));
            p.drawLine(QPointF(r.left(), y), QPointF(r.right(), y));
            y += 6.0;
            const double colW = r.width() / 2.0;
            const double labelW = 0.36 * colW;
            for (int col = 0; col < 2; ++col) {
                const auto& rows = col == 0 ? left : right;
                for (std::size_t i = 0; i < rows.size(); ++i) {
                    const double x = r.left() + col * colW;
                    const double yy = y + static_cast<double>(i) * rowH;
                    p.setFont(font(9, true));
                    p.setPen(QColor(0x33, 0x33, 0x33));
                    p.drawText(QRectF(x, yy, labelW, rowH), Qt::AlignLeft | Qt::AlignVCenter, rows[i].first);
                    p.setFont(font(9));
                    p.setPen(QColor(0x11, 0x11, 0x11));
                    p.drawText(QRectF(x + labelW, yy, colW - labelW - 4.0, rowH), Qt::AlignLeft | Qt::AlignVCenter,
                               QFontMetricsF(font(9)).elidedText(rows[i].second, Qt::ElideRight, colW - labelW - 4.0));
                }
            }
        };
        out.push_back(std::move(b));
    }

    // Session table.
    heading(tr("Sessions"));
    {
        QStringList headers = {tr("Date"), tr("Arm"), tr("Trials (restrained)"), tr("Movements"),
                               tr("Compensation events (alerts)"), tr("Max. shoulder displacement (cm)")};
        for (int j = 0; j < kJointCount; ++j) headers << tr("%1 (°)").arg(historyJointName(j));
        // Column widths as fractions of the content width.
        const std::vector<double> frac = {0.115, 0.13, 0.085, 0.09, 0.105, 0.1, 0.075, 0.075, 0.075, 0.075, 0.075};
        auto columnRects = [frac](const QRectF& r) {
            std::vector<QRectF> rects;
            double x = r.left();
            for (double f : frac) {
                rects.emplace_back(x, r.top(), f * r.width(), r.height());
                x += f * r.width();
            }
            return rects;
        };
        // Each header in the largest size (7, else 6 or 5) whose longest word fits its column.
        std::vector<int> headerPx;
        double headerH = 0.0;
        for (qsizetype i = 0; i < headers.size(); ++i) {
            const double colW = frac[static_cast<std::size_t>(i)] * W - 4.0;
            int px = 7;
            while (px > 5) {
                double widest = 0.0;
                for (const QString& word : headers[i].split(QLatin1Char(' ')))
                    widest = std::max(widest, QFontMetricsF(font(px)).horizontalAdvance(word));
                if (widest <= colW) break;
                --px;
            }
            headerPx.push_back(px);
            headerH = std::max(headerH, wrappedHeight(headers[i], font(px), colW));
        }
        auto header = std::make_shared<Block>();
        header->height = headerH + 6.0;
        header->box = ReportBoxKind::SessionTable;
        header->paint = [headers, headerPx, columnRects](QPainter& p, const QRectF& r) {
            p.fillRect(r, QColor(0xE8, 0xEE, 0xF6));
            p.setPen(QColor(0x11, 0x11, 0x11));
            const auto cols = columnRects(r);
            for (std::size_t i = 0; i < cols.size(); ++i) {
                p.setFont(font(headerPx[i]));
                p.drawText(cols[i].adjusted(2, 2, -2, -2), Qt::AlignCenter | Qt::TextWordWrap, headers[static_cast<int>(i)]);
            }
        };
        // The header block is owned by the first row's lambda captures; keep it alive via shared_ptr.
        if (d.sessions.empty()) {
            paragraph(tr("No session in this period."), 9);
        }
        const double rowH = lineH(8) + 3.0;
        for (std::size_t i = 0; i < d.sessions.size(); ++i) {
            const SessionProgress& s = d.sessions[i];
            QStringList cells;
            cells << dayText(s.startedAt.toUTC().date());
            cells << (s.affectedSide ? sideText(s.armSide) : tr("%1 (other arm)").arg(sideText(s.armSide)));
            cells << QStringLiteral("%1 (%2)").arg(L.toString(s.trials), L.toString(s.restrainedTrials));
            cells << L.toString(s.movements);
            cells << QStringLiteral("%1 (%2)").arg(L.toString(s.compensationEvents), L.toString(s.compensationAlerts));
            cells << (s.maxShoulderDisplacementM ? num(*s.maxShoulderDisplacementM * 100.0) : QStringLiteral("—"));
            for (int j = 0; j < kJointCount; ++j) {
                const auto& v = s.romDeg[static_cast<std::size_t>(j)];
                cells << (v ? num(*v) : QStringLiteral("—"));
            }
            Block b;
            b.height = rowH;
            b.repeatHeader = header.get();
            const bool shade = i % 2 == 1;
            b.paint = [cells, columnRects, shade, header](QPainter& p, const QRectF& r) {
                if (shade) p.fillRect(r, QColor(0xF5, 0xF5, 0xF5));
                p.setFont(font(8));
                p.setPen(QColor(0x11, 0x11, 0x11));
                const auto cols = columnRects(r);
                for (std::size_t c = 0; c < cols.size(); ++c) {
                    // A long cell (the other arm) in a smaller size rather than cut.
                    int px = 8;
                    while (px > 6 && QFontMetricsF(font(px)).horizontalAdvance(cells[static_cast<int>(c)]) > cols[c].width() - 4.0) --px;
                    p.setFont(font(px));
                    p.drawText(cols[c].adjusted(2, 0, -2, 0), (c < 2 ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignVCenter,
                               cells[static_cast<int>(c)]);
                }
            };
            out.push_back(std::move(b));
        }
    }

    // ROM charts.
    heading(tr("Range of motion per session"));
    paragraph(tr("Whole-trial range of each joint, mean of the session's trials. Blue: without trunk restraint; "
                 "orange (dashed): with trunk restraint; grey (dotted): the unaffected arm. Green band: normative "
                 "range for the patient's age group; violet band: baseline ± minimal detectable change (MDC)."),
              8, true);
    const qint64 x0 = d.from.isValid() ? QDateTime(d.from, QTime(0, 0), Qt::UTC).toMSecsSinceEpoch() : 0;
    const qint64 x1 = d.to.isValid() ? QDateTime(d.to.addDays(1), QTime(0, 0), Qt::UTC).toMSecsSinceEpoch() : 1;
    for (int j = 0; j < kJointCount; ++j) {
        const JointProgress& jp = d.joints[static_cast<std::size_t>(j)];
        TimeChart c;
        c.x0 = x0;
        c.x1 = x1;
        c.yUnit = QStringLiteral("°");
        c.band = std::make_pair(jp.band.lowDeg, jp.band.highDeg);
        const auto& baseSeries = !jp.free.empty() ? jp.free : jp.restrained;
        if (!baseSeries.empty())
            c.mdcBand = std::make_pair(baseSeries.front().rangeDeg - jp.mdcDeg, baseSeries.front().rangeDeg + jp.mdcDeg);
        auto toSeries = [](const std::vector<RomSessionPoint>& v, QColor col, Qt::PenStyle st) {
            Series s;
            s.colour = col;
            s.style = st;
            for (const auto& p : v) s.points.emplace_back(static_cast<double>(p.startedAt.toMSecsSinceEpoch()), p.rangeDeg);
            return s;
        };
        c.series = {toSeries(jp.unaffected, ReportColours::unaffected(), Qt::DotLine),
                    toSeries(jp.restrained, ReportColours::restrained(), Qt::DashLine),
                    toSeries(jp.free, ReportColours::free(), Qt::SolidLine)};
        c.empty = tr("No ROM recorded for this joint in the period.");
        QStringList lines;
        auto changeLine = [&](const std::optional<RomChange>& ch, const QString& kind) {
            if (!ch) return;
            lines << tr("%1: baseline %2°, latest %3°, change %4° — %5")
                         .arg(kind, num(ch->baselineDeg), num(ch->latestDeg),
                              (ch->changeDeg > 0 ? QStringLiteral("+") : QString()) + num(ch->changeDeg),
                              ch->beyondMdc ? tr("beyond the MDC (%1°): a real change").arg(num(jp.mdcDeg))
                                            : tr("within the MDC (%1°): not a detectable change").arg(num(jp.mdcDeg)));
        };
        changeLine(jp.freeChange, tr("Without restraint"));
        changeLine(jp.restrainedChange, tr("With restraint"));
        const QString bandText = jp.band.lowDeg == jp.band.highDeg
                                     ? num(jp.band.lowDeg, 0)
                                     : QStringLiteral("%1–%2").arg(num(jp.band.lowDeg, 0), num(jp.band.highDeg, 0));
        lines << tr("Normative range %1° (%2).").arg(bandText, QString::fromUtf8(jp.band.sources));
        const QString text = lines.join(QLatin1Char('\n'));
        const QString name = historyJointName(j);
        const double titleH = lineH(9) + 2.0;
        const double textH = wrappedHeight(text, font(7), W) + 2.0;
        Block b;
        b.height = titleH + kRomChartH + 3.0 + textH;
        b.box = ReportBoxKind::RomChart;
        b.joint = j;
        b.frameOf = [titleH](const QRectF& r) { return QRectF(r.left(), r.top() + titleH, r.width(), kRomChartH); };
        const QLocale loc = L;
        b.paint = [=](QPainter& p, const QRectF& r) {
            p.setFont(font(9, true));
            p.setPen(QColor(0x11, 0x11, 0x11));
            p.drawText(QRectF(r.left(), r.top(), r.width(), titleH), Qt::AlignLeft | Qt::AlignVCenter, name);
            const QRectF frame(r.left(), r.top() + titleH, r.width(), kRomChartH);
            drawTimeChart(p, frame, c, loc);
            p.setFont(font(7));
            p.setPen(QColor(0x22, 0x22, 0x22));
            p.drawText(QRectF(r.left(), frame.bottom() + 3.0, r.width(), textH), Qt::AlignLeft | Qt::TextWordWrap, text);
        };
        out.push_back(std::move(b));
    }

    // Change against baseline.
    heading(tr("Change against baseline"));
    paragraph(tr("The minimal detectable change (MDC) is the smallest change larger than the measurement error: "
                 "a change at least as large as the MDC is a real change; a smaller one may be noise. The baseline is "
                 "the first session of the period with that kind of trial."),
              8, true);
    {
        struct Row {
            QString joint, kind, baseline, latest, change, mdc, verdict;
        };
        std::vector<Row> rows;
        for (int j = 0; j < kJointCount; ++j) {
            const JointProgress& jp = d.joints[static_cast<std::size_t>(j)];
            for (TrialKind k : {TrialKind::Free, TrialKind::Restrained}) {
                const auto& ch = jp.change(k);
                Row r;
                r.joint = historyJointName(j);
                r.kind = k == TrialKind::Free ? tr("without restraint") : tr("with restraint");
                r.mdc = num(jp.mdcDeg) + QStringLiteral("°");
                if (ch) {
                    r.baseline = num(ch->baselineDeg) + QStringLiteral("°");
                    r.latest = num(ch->latestDeg) + QStringLiteral("°");
                    r.change = (ch->changeDeg > 0 ? QStringLiteral("+") : QString()) + num(ch->changeDeg) + QStringLiteral("°");
                    r.verdict = ch->beyondMdc ? tr("real change") : tr("within MDC");
                } else {
                    r.baseline = r.latest = r.change = QStringLiteral("—");
                    r.verdict = tr("fewer than two sessions");
                }
                rows.push_back(r);
            }
        }
        const std::vector<double> frac = {0.22, 0.17, 0.11, 0.11, 0.11, 0.1, 0.18};
        const QStringList heads = {tr("Joint"), tr("Trials"), tr("Baseline"), tr("Latest"), tr("Change"), tr("MDC"),
                                   tr("Assessment")};
        const double rowH = lineH(8) + 3.0;
        Block b;
        b.height = rowH * static_cast<double>(rows.size() + 1);
        b.paint = [=](QPainter& p, const QRectF& r) {
            auto cells = [&](int row, const QStringList& texts, bool bold) {
                double x = r.left();
                const double y = r.top() + row * rowH;
                if (bold) p.fillRect(QRectF(r.left(), y, r.width(), rowH), QColor(0xE8, 0xEE, 0xF6));
                else if (row % 2 == 0) p.fillRect(QRectF(r.left(), y, r.width(), rowH), QColor(0xF5, 0xF5, 0xF5));
                p.setFont(font(8, bold));
                p.setPen(QColor(0x11, 0x11, 0x11));
                for (int c = 0; c < texts.size(); ++c) {
                    const double w = frac[static_cast<std::size_t>(c)] * r.width();
                    p.drawText(QRectF(x + 2, y, w - 4, rowH), (c < 2 || c == 6 ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignVCenter,
                               texts[c]);
                    x += w;
                }
            };
            cells(0, heads, true);
            for (std::size_t i = 0; i < rows.size(); ++i) {
                const Row& x = rows[i];
                cells(static_cast<int>(i) + 1, {x.joint, x.kind, x.baseline, x.latest, x.change, x.mdc, x.verdict}, false);
            }
        };
        out.push_back(std::move(b));
        QStringList basis;
        for (int j = 0; j < kJointCount; ++j) {
            const JointProgress& jp = d.joints[static_cast<std::size_t>(j)];
            QString how;
            if (jp.mdcMeasured)
                how = tr("MDC95 %1° from %2 pairs of repeated trials (1.96 × RMS difference)").arg(num(jp.mdcDeg)).arg(jp.mdcPairs);
            else if (d.params.romMdcDeg)
                how = tr("MDC %1° set by the clinic").arg(num(jp.mdcDeg));
            else
                how = tr("MDC %1° by default (too few repeated trials to measure it)").arg(num(jp.mdcDeg));
            basis << QStringLiteral("%1: %2").arg(historyJointName(j), how);
        }
        paragraph(basis.join(QStringLiteral("; ")) + QLatin1Char('.'), 7);
    }

    // Compensation.
    heading(tr("Trunk compensation"));
    {
        DirectionCounts counts = d.directions;
        std::vector<std::pair<QDate, std::pair<int, int>>> bars;  // date, (events, alerts)
        for (const SessionProgress& s : d.sessions) bars.push_back({s.startedAt.toUTC().date(), {s.compensationEvents, s.compensationAlerts}});
        int alerts = 0;
        int cautions = 0;
        for (int k = 0; k < counts.directions(); ++k) {
            alerts += counts.alert[static_cast<std::size_t>(k)];
            cautions += counts.caution[static_cast<std::size_t>(k)];
        }
        QString caption = tr("Left: events per session (dark: alerts, ≥ %1 cm shoulder displacement). Right: affected-side "
                             "events per target direction (T1 = right, counter-clockwise, seen from above): %2 alerts, %3 cautions.")
                              .arg(num(d.params.alertM * 100.0, 0), L.toString(alerts), L.toString(cautions));
        if (counts.unassigned > 0) caption += QLatin1Char(' ') + tr("%1 without a target.").arg(L.toString(counts.unassigned));
        const double capH = wrappedHeight(caption, font(7), W) + 2.0;
        const double mapW = std::min(0.38 * W, kSmallChartH + 40.0);
        const double chartW = W - mapW - 10.0;
        Block b;
        b.height = kSmallChartH + 4.0 + capH;
        b.box = ReportBoxKind::CompensationChart;
        b.frameOf = [chartW](const QRectF& r) { return QRectF(r.left(), r.top(), chartW, kSmallChartH); };
        const QLocale loc = L;
        b.paint = [=](QPainter& p, const QRectF& r) {
            const QRectF frame(r.left(), r.top(), chartW, kSmallChartH);
            drawFrame(p, frame);
            const QRectF plot = plotOf(frame);
            int maxN = 1;
            for (const auto& x : bars) maxN = std::max(maxN, x.second.first);
            const double step = niceStep(maxN, 4);
            const double top = std::ceil(maxN / step) * step;
            p.setFont(font(7));
            const QFontMetricsF fm(font(7));
            for (double v = 0; v <= top + 1e-9; v += step) {
                const double y = plot.bottom() - v / top * plot.height();
                p.setPen(QPen(QColor(0xDD, 0xDD, 0xDD), 0.4));
                p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
                p.setPen(QColor(0x33, 0x33, 0x33));
                p.drawText(QRectF(frame.left(), y - fm.height() / 2, plot.left() - frame.left() - 4, fm.height()),
                           Qt::AlignRight | Qt::AlignVCenter, loc.toString(v, 'f', 0));
            }
            const int n = static_cast<int>(bars.size());
            if (n == 0) {
                p.drawText(plot, Qt::AlignCenter, tr("No session in this period."));
            }
            const double slot = n > 0 ? plot.width() / n : plot.width();
            const int labelEvery = std::max(1, static_cast<int>(std::ceil(n * 40.0 / std::max(1.0, plot.width()))));
            for (int i = 0; i < n; ++i) {
                const double x = plot.left() + i * slot;
                const double hAll = bars[static_cast<std::size_t>(i)].second.first / top * plot.height();
                const double hAlert = bars[static_cast<std::size_t>(i)].second.second / top * plot.height();
                const QRectF all(x + 0.15 * slot, plot.bottom() - hAll, 0.7 * slot, hAll);
                p.fillRect(all, sectorColour(1, 2));
                p.fillRect(QRectF(all.left(), plot.bottom() - hAlert, all.width(), hAlert), ReportColours::bars());
                if (i % labelEvery == 0) {
                    p.setPen(QColor(0x33, 0x33, 0x33));
                    const QString label = loc.toString(bars[static_cast<std::size_t>(i)].first, QStringLiteral("d MMM"));
                    p.drawText(QRectF(x + slot / 2 - 20, plot.bottom() + 3, 40, fm.height()), Qt::AlignCenter, label);
                }
            }
            p.setPen(QPen(QColor(0x66, 0x66, 0x66), 0.6));
            p.drawLine(plot.bottomLeft(), plot.bottomRight());
            p.drawLine(plot.bottomLeft(), plot.topLeft());
            drawCompensationMap(p, QRectF(r.right() - mapW, r.top(), mapW, kSmallChartH), counts, loc);
            p.setFont(font(7));
            p.setPen(QColor(0x22, 0x22, 0x22));
            p.drawText(QRectF(r.left(), r.top() + kSmallChartH + 4.0, r.width(), capH), Qt::AlignLeft | Qt::TextWordWrap, caption);
        };
        out.push_back(std::move(b));
    }

    // Fugl-Meyer.
    heading(tr("Fugl-Meyer assessment (FMA-UE motor, 0–66)"));
    {
        TimeChart c;
        c.x0 = x0;
        c.x1 = x1;
        c.fixedY = std::make_pair(0.0, 66.0);
        Series s;
        s.colour = ReportColours::fma();
        for (const auto& f : d.fuglMeyer)
            s.points.emplace_back(static_cast<double>(QDateTime(f.assessedOn, QTime(12, 0), Qt::UTC).toMSecsSinceEpoch()),
                                  f.motorScore);
        c.series = {s};
        if (!d.fuglMeyer.empty()) {
            const double b0 = d.fuglMeyer.front().motorScore;
            c.mdcBand = std::make_pair(b0 - d.params.fuglMeyerMdcPoints, b0 + d.params.fuglMeyerMdcPoints);
        }
        c.empty = tr("No Fugl-Meyer score in this period.");
        QString text;
        if (d.fuglMeyerChange) {
            const bool real = std::abs(*d.fuglMeyerChange) >= d.params.fuglMeyerMdcPoints;
            text = tr("From %1 to %2 points (%3) — %4. Severity: mild ≥ 54, moderate 35–53, severe < 35.")
                       .arg(L.toString(d.fuglMeyer.front().motorScore), L.toString(d.fuglMeyer.back().motorScore),
                            (*d.fuglMeyerChange > 0 ? QStringLiteral("+") : QString()) + L.toString(*d.fuglMeyerChange),
                            real ? tr("beyond the MDC of %1 points: a real change").arg(num(d.params.fuglMeyerMdcPoints, 2))
                                 : tr("within the MDC of %1 points").arg(num(d.params.fuglMeyerMdcPoints, 2)));
        } else {
            text = tr("Fewer than two scores in the period: no change to show. Severity: mild ≥ 54, moderate 35–53, severe < 35.");
        }
        const double textH = wrappedHeight(text, font(7), W) + 2.0;
        Block b;
        b.height = kRomChartH + 3.0 + textH;
        b.box = ReportBoxKind::FuglMeyerChart;
        b.frameOf = [](const QRectF& r) { return QRectF(r.left(), r.top(), r.width(), kRomChartH); };
        const QLocale loc = L;
        b.paint = [=](QPainter& p, const QRectF& r) {
            const QRectF frame(r.left(), r.top(), r.width(), kRomChartH);
            drawTimeChart(p, frame, c, loc);
            p.setFont(font(7));
            p.setPen(QColor(0x22, 0x22, 0x22));
            p.drawText(QRectF(r.left(), frame.bottom() + 3.0, r.width(), textH), Qt::AlignLeft | Qt::TextWordWrap, text);
        };
        out.push_back(std::move(b));
    }

    // Notes and signature.
    heading(tr("Therapist's notes"));
    {
        const QString notes = m_options.therapistNotes;
        const double textH = std::max(70.0, wrappedHeight(notes, font(9), W - 12.0) + 12.0);
        Block b;
        b.height = textH + 50.0;
        b.box = ReportBoxKind::NotesBox;
        b.frameOf = [textH](const QRectF& r) { return QRectF(r.left(), r.top(), r.width(), textH); };
        b.paint = [=](QPainter& p, const QRectF& r) {
            const QRectF box(r.left(), r.top(), r.width(), textH);
            drawFrame(p, box);
            p.setFont(font(9));
            p.setPen(QColor(0x11, 0x11, 0x11));
            p.drawText(box.adjusted(6, 6, -6, -6), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, notes);
            const double y = box.bottom() + 36.0;
            const double third = r.width() / 3.0;
            p.setPen(QPen(QColor(0x33, 0x33, 0x33), 0.6));
            p.setFont(font(8));
            const QStringList labels = {tr("Therapist"), tr("Signature"), tr("Date")};
            for (int i = 0; i < 3; ++i) {
                const double x = r.left() + i * third;
                p.drawLine(QPointF(x, y), QPointF(x + third - 14.0, y));
                p.drawText(QRectF(x, y + 2.0, third - 14.0, lineH(8)), Qt::AlignLeft, labels[i]);
            }
        };
        out.push_back(std::move(b));
    }
    return out;
}

std::vector<std::vector<ReportRenderer::Placed>> ReportRenderer::place(const QSizeF& pagePt,
                                                                       const std::vector<Block>& all) const {
    const double top = kContentTop;
    const double bottom = pagePt.height() - kContentBottom;
    const double width = pagePt.width() - 2.0 * kMarginX;
    std::vector<std::vector<Placed>> pages(1);
    double y = top;
    const Block* lastHeader = nullptr;  // the table header on this page
    for (std::size_t i = 0; i < all.size(); ++i) {
        const Block& b = all[i];
        double need = b.height;
        // A heading travels with the block after it.
        if (b.keepWithNext && i + 1 < all.size()) need += all[i + 1].height + (all[i + 1].keepWithNext && i + 2 < all.size() ? all[i + 2].height : 0.0);
        if (b.repeatHeader && lastHeader != b.repeatHeader) need += b.repeatHeader->height;
        if (y + need > bottom && y > top) {
            pages.emplace_back();
            y = top;
            lastHeader = nullptr;
        }
        if (b.repeatHeader && lastHeader != b.repeatHeader) {
            pages.back().push_back({QRectF(kMarginX, y, width, b.repeatHeader->height), b.repeatHeader});
            y += b.repeatHeader->height;
            lastHeader = b.repeatHeader;
        }
        pages.back().push_back({QRectF(kMarginX, y, width, b.height), &b});
        y += b.height + (b.repeatHeader && i + 1 < all.size() && all[i + 1].repeatHeader ? 0.0 : kGap);
        if (!b.repeatHeader) lastHeader = nullptr;
    }
    return pages;
}

ReportLayout ReportRenderer::layout() const {
    const QSizeF page = m_options.pageSize.size(QPageSize::Point);
    const auto all = blocks(page.width() - 2.0 * kMarginX);
    const auto pages = place(page, all);
    ReportLayout l;
    l.pageCount = static_cast<int>(pages.size());
    l.pageSizePt = page;
    bool tableSeen = false;
    for (std::size_t p = 0; p < pages.size(); ++p) {
        for (const Placed& pl : pages[p]) {
            if (!pl.block->box) continue;
            ReportBox box;
            box.page = static_cast<int>(p);
            box.kind = *pl.block->box;
            box.joint = pl.block->joint;
            box.rectPt = pl.block->frameOf ? pl.block->frameOf(pl.rect) : pl.rect;
            box.plotPt = plotOf(box.rectPt);
            if (box.kind == ReportBoxKind::SessionTable) {
                if (tableSeen) continue;  // the first page's header only
                tableSeen = true;
            }
            l.boxes.push_back(box);
            if (box.kind == ReportBoxKind::CompensationChart) {
                const double mapW = std::min(0.38 * pl.rect.width(), kSmallChartH + 40.0);
                ReportBox map = box;
                map.kind = ReportBoxKind::CompensationMap;
                map.rectPt = QRectF(pl.rect.right() - mapW, pl.rect.top(), mapW, kSmallChartH);
                map.plotPt = map.rectPt.adjusted(8, 8, -8, -8);
                l.boxes.push_back(map);
            }
        }
    }
    return l;
}

void ReportRenderer::paintAll(QPainter& painter, const QSizeF& pagePt, QPagedPaintDevice& device) const {
    const auto all = blocks(pagePt.width() - 2.0 * kMarginX);
    const auto pages = place(pagePt, all);
    const QLocale& L = m_options.locale;
    const QString clinic = m_options.clinicName.isEmpty() ? QStringLiteral("ArmRehab") : m_options.clinicName;
    const QString patient = QStringLiteral("%1, %2").arg(m_data.patient.familyName, m_data.patient.givenName);
    auto day = [&L](const QDate& d) { return d.isValid() ? L.toString(d, QStringLiteral("d MMM yyyy")) : QStringLiteral("—"); };
    const QString footLeft = tr("Record %1 · %2 to %3").arg(m_data.patient.recordNumber, day(m_data.from), day(m_data.to));
    for (std::size_t p = 0; p < pages.size(); ++p) {
        if (p > 0 && !device.newPage()) throw std::runtime_error("report: the device refused a new page");
        painter.fillRect(QRectF(QPointF(0, 0), pagePt), Qt::white);
        // Running header and footer.
        painter.setFont(font(8));
        painter.setPen(QColor(0x55, 0x55, 0x55));
        const double w = pagePt.width() - 2.0 * kMarginX;
        painter.drawText(QRectF(kMarginX, kHeaderTop, w / 2.0, lineH(8)), Qt::AlignLeft | Qt::AlignVCenter, clinic);
        painter.drawText(QRectF(kMarginX + w / 2.0, kHeaderTop, w / 2.0, lineH(8)), Qt::AlignRight | Qt::AlignVCenter,
                         tr("Progress report — %1").arg(patient));
        painter.setPen(QPen(QColor(0xAA, 0xAA, 0xAA), 0.5));
        painter.drawLine(QPointF(kMarginX, kHeaderTop + lineH(8) + 3.0), QPointF(kMarginX + w, kHeaderTop + lineH(8) + 3.0));
        const double fy = pagePt.height() - kContentBottom + 18.0;
        painter.drawLine(QPointF(kMarginX, fy - 4.0), QPointF(kMarginX + w, fy - 4.0));
        painter.setPen(QColor(0x55, 0x55, 0x55));
        painter.drawText(QRectF(kMarginX, fy, w * 0.7, lineH(8)), Qt::AlignLeft | Qt::AlignVCenter, footLeft);
        painter.drawText(QRectF(kMarginX + w * 0.7, fy, w * 0.3, lineH(8)), Qt::AlignRight | Qt::AlignVCenter,
                         tr("Page %1 of %2").arg(L.toString(static_cast<int>(p + 1)), L.toString(static_cast<int>(pages.size()))));
        for (const Placed& pl : pages[p]) {
            painter.save();
            pl.block->paint(painter, pl.rect);
            painter.restore();
        }
    }
}

void ReportRenderer::renderOnConfiguredDevice(QPagedPaintDevice& device) const {
    QPainter painter;
    if (!painter.begin(&device)) throw std::runtime_error("report: cannot paint on the output device");
    const QPageLayout pl = device.pageLayout();
    const QSizeF pagePt = pl.fullRectPoints().size();
    const double sx = device.logicalDpiX() / 72.0;
    const double sy = device.logicalDpiY() / 72.0;
    painter.scale(sx, sy);
    // The painter's origin is the device's paintable area; draw in paper coordinates.
    if (pl.mode() != QPageLayout::FullPageMode) painter.translate(-pl.paintRectPoints().topLeft());
    painter.setRenderHint(QPainter::TextAntialiasing, true);
    // The layout follows the device's paper (A4/Letter chosen in the print dialog).
    ReportRenderer sized(m_data, m_options);
    sized.m_options.pageSize = pl.pageSize();
    sized.paintAll(painter, pagePt, device);
    painter.end();
}

void ReportRenderer::render(QPagedPaintDevice& device) const {
    device.setPageLayout(QPageLayout(m_options.pageSize, QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
    renderOnConfiguredDevice(device);
}

void ReportRenderer::writePdf(const QString& fileName) const {
    {
        QFile probe(fileName);
        if (!probe.open(QIODevice::WriteOnly)) {
            throw std::runtime_error(
                (QStringLiteral("%1: cannot write the report: %2").arg(fileName, probe.errorString())).toStdString());
        }
    }
    {
        QPdfWriter writer(fileName);
        writer.setResolution(300);
        writer.setTitle(title());
        writer.setCreator(QStringLiteral("ArmRehab"));
        writer.setPdfVersion(QPagedPaintDevice::PdfVersion_A1b);
        render(writer);
    }
    if (QFileInfo(fileName).size() == 0)
        throw std::runtime_error((fileName + QStringLiteral(": the report is empty")).toStdString());
}

}  // namespace armrehab::ui
