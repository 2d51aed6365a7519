// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/game/roulette_widget.h"

#include <QEvent>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace armrehab::ui {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTableHalfSideFraction = 1.45;  // table half-side / R
constexpr int kEllipseSegments = 64;

/// Horizontal circle of radius r about p (on the plane z = p.z), projected.
QPolygonF projectedCircle(const TableProjection& proj, const Eigen::Vector3d& p, double r, int segments = kEllipseSegments) {
    QPolygonF poly;
    poly.reserve(segments);
    for (int i = 0; i < segments; ++i) {
        const double a = 2.0 * kPi * i / segments;
        poly << proj.project(p + r * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
    }
    return poly;
}

/// Largest font pixel size ≤ `px` at which `text` fits `maxWidth`.
QFont fittedFont(const QFont& base, double px, const QString& text, double maxWidth) {
    QFont f = base;
    f.setPixelSize(std::max(8, static_cast<int>(px)));
    for (int i = 0; i < 30; ++i) {
        const QFontMetricsF fm(f);
        if (fm.horizontalAdvance(text) <= maxWidth || f.pixelSize() <= 8) break;
        f.setPixelSize(std::max(8, static_cast<int>(f.pixelSize() * 0.92)));
    }
    return f;
}

/// Draws an upright box standing on the table: footprint square of side s
/// centred at `base` (z = table), turned by `yaw` about z, height h. Faces
/// turned away from the camera are skipped; the top is drawn last with
/// exactly `colour`, the sides in darker shades.
void drawBox(QPainter& p, const TableProjection& proj, const Eigen::Vector3d& base, double s, double h, double yaw,
             const QColor& colour) {
    const Eigen::Vector3d ex(std::cos(yaw), std::sin(yaw), 0.0), ey(-std::sin(yaw), std::cos(yaw), 0.0), ez(0, 0, 1);
    std::array<Eigen::Vector3d, 8> c;
    for (int i = 0; i < 8; ++i) {
        const double sx = (i & 1) ? 0.5 : -0.5, sy = (i & 2) ? 0.5 : -0.5, sz = (i & 4) ? 1.0 : 0.0;
        c[static_cast<std::size_t>(i)] = base + s * sx * ex + s * sy * ey + h * sz * ez;
    }
    struct Face {
        std::array<int, 4> idx;
        Eigen::Vector3d normal;
        int shade;
    };
    const std::array<Face, 4> sides{{
        {{0, 1, 5, 4}, -ey, 135},
        {{2, 3, 7, 6}, ey, 135},
        {{0, 2, 6, 4}, -ex, 165},
        {{1, 3, 7, 5}, ex, 165},
    }};
    p.setPen(QPen(colour.darker(220), 1.0));
    for (const Face& f : sides) {
        Eigen::Vector3d centre = Eigen::Vector3d::Zero();
        for (int i : f.idx) centre += c[static_cast<std::size_t>(i)] / 4.0;
        if ((proj.eye_r() - centre).dot(f.normal) <= 0.0) continue;
        QPolygonF poly;
        for (int i : f.idx) poly << proj.project(c[static_cast<std::size_t>(i)]);
        p.setBrush(colour.darker(f.shade));
        p.drawPolygon(poly);
    }
    QPolygonF top;
    for (int i : {4, 5, 7, 6}) top << proj.project(c[static_cast<std::size_t>(i)]);
    p.setPen(Qt::NoPen);
    p.setBrush(colour);
    p.drawPolygon(top);
}

/// The wrench on the table at `at` (ring head there, handle towards −y, an
/// open-end jaw at the far end). Built from simple projected polygons (no
/// path boolean operations: they cost milliseconds per frame).
void drawWrench(QPainter& p, const TableProjection& proj, const Eigen::Vector3d& at) {
    const double rOut = RouletteWidget::kWrenchHeadRadiusM, rIn = 0.45 * rOut;
    const double len = RouletteWidget::kWrenchHandleLengthM, w = RouletteWidget::kWrenchHandleWidthM;
    const Eigen::Vector3d dy(0, -1, 0), dx(1, 0, 0);
    const QPolygonF handle{proj.project(at + 0.6 * rOut * dy - 0.5 * w * dx), proj.project(at + 0.6 * rOut * dy + 0.5 * w * dx),
                           proj.project(at + len * dy + 0.5 * w * dx), proj.project(at + len * dy - 0.5 * w * dx)};
    // Jaw: a disc with a slot opening towards −y (the patient).
    const Eigen::Vector3d jawCentre = at + (len + 0.6 * rOut) * dy;
    const double rJaw = 0.85 * rOut, halfSlot = 0.35 * rOut;
    const double gap = std::asin(halfSlot / rJaw);
    QPolygonF jaw;
    const int n = 28;
    for (int i = 0; i <= n; ++i) {
        const double a = -kPi / 2.0 + gap + (2.0 * kPi - 2.0 * gap) * i / n;
        jaw << proj.project(jawCentre + rJaw * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
    }
    jaw << proj.project(jawCentre - halfSlot * dx) << proj.project(jawCentre + halfSlot * dx);
    QPainterPath head;
    head.setFillRule(Qt::OddEvenFill);
    head.addPolygon(projectedCircle(proj, at, rOut, 40));
    head.closeSubpath();
    head.addPolygon(projectedCircle(proj, at, rIn, 24));
    head.closeSubpath();
    p.setPen(QPen(QColor(0x40, 0x48, 0x52), 1.5));
    p.setBrush(RouletteWidget::wrenchColour());
    p.drawPolygon(handle);
    p.drawPolygon(jaw);
    p.drawPath(head);
    // Cover the handle's outline where it joins the head and the jaw.
    p.setPen(Qt::NoPen);
    p.drawPolygon(QPolygonF{proj.project(at + 0.6 * rOut * dy - 0.5 * (w - 0.004) * dx),
                            proj.project(at + 0.6 * rOut * dy + 0.5 * (w - 0.004) * dx),
                            proj.project(at + (len + 0.4 * rOut) * dy + 0.5 * (w - 0.004) * dx),
                            proj.project(at + (len + 0.4 * rOut) * dy - 0.5 * (w - 0.004) * dx)});
}

}  // namespace

// --- TableProjection ---------------------------------------------------------

TableProjection::TableProjection(const core::ExerciseInfo& exercise, const QRectF& viewport, const TableCamera& camera)
    : m_tableHalfM(kTableHalfSideFraction * exercise.radiusM) {
    const double ce = std::cos(camera.elevationRad), se = std::sin(camera.elevationRad);
    const Eigen::Vector3d forward(0.0, ce, -se);
    m_eye_r = exercise.center_r - camera.distanceM * forward;
    m_R_c_r.row(0) = Eigen::Vector3d(1.0, 0.0, 0.0).transpose();  // right = +x of r
    m_R_c_r.row(1) = Eigen::Vector3d(0.0, -se, -ce).transpose();  // down
    m_R_c_r.row(2) = forward.transpose();
    // Fit the table (and anything up to 5 cm above it) into the viewport.
    double uMin = 1e300, uMax = -1e300, vMin = 1e300, vMax = -1e300;
    for (double sx : {-1.0, 1.0}) {
        for (double sy : {-1.0, 1.0}) {
            for (double z : {0.0, 0.05}) {
                const Eigen::Vector3d pc =
                    m_R_c_r * (exercise.center_r + Eigen::Vector3d(sx * m_tableHalfM, sy * m_tableHalfM, z) - m_eye_r);
                const double u = pc.x() / pc.z(), v = pc.y() / pc.z();
                uMin = std::min(uMin, u), uMax = std::max(uMax, u), vMin = std::min(vMin, v), vMax = std::max(vMax, v);
            }
        }
    }
    m_focalPx = std::min(viewport.width() / (uMax - uMin), viewport.height() / (vMax - vMin));
    m_offsetPx = QPointF(viewport.left() + 0.5 * (viewport.width() - m_focalPx * (uMax - uMin)) - m_focalPx * uMin,
                         viewport.top() + 0.5 * (viewport.height() - m_focalPx * (vMax - vMin)) - m_focalPx * vMin);
}

QPointF TableProjection::project(const Eigen::Vector3d& p_r) const {
    const Eigen::Vector3d pc = m_R_c_r * (p_r - m_eye_r);
    return {m_offsetPx.x() + m_focalPx * pc.x() / pc.z(), m_offsetPx.y() + m_focalPx * pc.y() / pc.z()};
}

double TableProjection::pixelsPerMetreAt(const Eigen::Vector3d& p_r) const {
    return m_focalPx / (m_R_c_r.row(2).dot(p_r - m_eye_r));
}

// --- RouletteWidget ----------------------------------------------------------

RouletteWidget::RouletteWidget(QWidget* parent) : QWidget(parent) {
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMinimumSize(minimumSizeHint());
    setAccessibleName(tr("Roulette game"));
}

void RouletteWidget::setGame(const RouletteGame* game) {
    m_game = game;
    update();
}

void RouletteWidget::setCamera(const TableCamera& camera) {
    m_camera = camera;
    update();
}

double RouletteWidget::feedbackFontPx() const {
    // ≥ 1/13 of the height: 55 px (≈ 1.5 cm on a 24" monitor) at 720 px, read from 2 m.
    return std::clamp(height() / 13.0, 16.0, 140.0);
}

double RouletteWidget::headerFontPx() const { return 0.72 * feedbackFontPx(); }

QRectF RouletteWidget::tableViewport() const {
    const double top = 1.9 * headerFontPx();
    const double bottom = 1.9 * feedbackFontPx();
    const double margin = 0.02 * width();
    return QRectF(margin, top, width() - 2.0 * margin, std::max(10.0, height() - top - bottom));
}

TableProjection RouletteWidget::projection() const {
    core::ExerciseInfo ex;
    if (m_game) {
        ex = m_game->exercise();
    } else {
        ex.center_r = Eigen::Vector3d(0.0, 0.45, 0.10);
        ex.radiusM = 0.18;
    }
    return TableProjection(ex, tableViewport(), m_camera);
}

QString RouletteWidget::feedbackText(GameFeedback feedback) {
    switch (feedback) {
    case GameFeedback::None: return tr("Get ready");
    case GameFeedback::GoToCentre: return tr("Bring the wrench to the centre");
    case GameFeedback::ReachLitBox: return tr("Reach for the lit box");
    case GameFeedback::HoldToPick: return tr("Hold still to pick it up");
    case GameFeedback::BringToCentre: return tr("Bring the box to the centre");
    case GameFeedback::WellDone: return tr("Well done!");
    case GameFeedback::Quick: return tr("Great, that was quick!");
    case GameFeedback::Halfway: return tr("Halfway there, keep going!");
    case GameFeedback::LastBox: return tr("Just one more box!");
    case GameFeedback::TrialComplete: return tr("Trial complete. Great work!");
    case GameFeedback::Paused: return tr("Paused. Rest a moment");
    case GameFeedback::Aborted: return tr("The trial has stopped");
    }
    return {};
}

void RouletteWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        setAccessibleName(tr("Roulette game"));
        update();
    }
    QWidget::changeEvent(event);
}

void RouletteWidget::paintEvent(QPaintEvent*) {
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing, true);
    p.setRenderHint(QPainter::TextAntialiasing, true);
    const TableProjection proj = projection();
    const double W = width();

    core::ExerciseInfo ex;
    if (m_game) ex = m_game->exercise();
    else {
        ex.center_r = Eigen::Vector3d(0.0, 0.45, 0.10);
        ex.radiusM = 0.18;
    }
    const Eigen::Vector3d& c = ex.center_r;

    // The still part (background, table, circle, slots) is drawn once per
    // size and geometry into an image at the device's resolution: the large
    // antialiased table fill is most of a frame's cost otherwise.
    const qreal dpr = p.device() ? p.device()->devicePixelRatioF() : devicePixelRatioF();
    const QSize deviceSize = (QSizeF(size()) * dpr).toSize();
    const std::array<double, 9> key{ex.center_r.x(), ex.center_r.y(), ex.center_r.z(), ex.radiusM,
                                    m_game ? static_cast<double>(m_game->targetCount()) : 0.0,
                                    m_game ? m_game->targetZoneRadiusM() : 0.0, m_camera.elevationRad,
                                    m_camera.distanceM, dpr};
    if (m_staticLayer.size() != deviceSize || key != m_staticKey) {
        m_staticLayer = QImage(deviceSize, QImage::Format_ARGB32_Premultiplied);
        m_staticLayer.setDevicePixelRatio(dpr);
        m_staticKey = key;
        QPainter sp(&m_staticLayer);
        sp.setRenderHint(QPainter::Antialiasing, true);
        sp.fillRect(QRectF(QPointF(0, 0), QSizeF(size())), backgroundColour());
        const double h = proj.tableHalfSideM();
        const QPolygonF table{proj.project(c + Eigen::Vector3d(-h, -h, 0)), proj.project(c + Eigen::Vector3d(h, -h, 0)),
                              proj.project(c + Eigen::Vector3d(h, h, 0)), proj.project(c + Eigen::Vector3d(-h, h, 0))};
        sp.setPen(QPen(tableColour().darker(140), 2.0));
        sp.setBrush(tableColour());
        sp.drawPolygon(table);
        sp.setPen(QPen(QColor(255, 255, 255, 150), std::max(1.5, 0.004 * proj.pixelsPerMetreAt(c))));
        sp.setBrush(Qt::NoBrush);
        sp.drawPolygon(projectedCircle(proj, c, ex.radiusM));
        if (m_game) {
            sp.setPen(QPen(QColor(0x50, 0x40, 0x2A, 150), 1.5));
            for (int k = 0; k < m_game->targetCount(); ++k) {
                sp.drawPolygon(projectedCircle(proj, m_game->targetPosition_r(k), m_game->targetZoneRadiusM()));
            }
        }
    }
    p.drawImage(QPointF(0, 0), m_staticLayer);

    const QFont baseFont = font();
    if (!m_game) {
        p.setPen(Qt::white);
        const QString msg = tr("Waiting for the exercise");
        p.setFont(fittedFont(baseFont, feedbackFontPx(), msg, 0.94 * W));
        p.drawText(QRectF(0, height() - 1.9 * feedbackFontPx(), W, 1.9 * feedbackFontPx()), Qt::AlignCenter, msg);
        return;
    }
    const RouletteGame& g = *m_game;
    const bool carrying = g.carrying();
    const double zone = g.centreZoneRadiusM();
    p.setPen(QPen(Qt::white, std::max(1.5, 0.003 * proj.pixelsPerMetreAt(c))));
    p.setBrush(carrying ? centreActiveColour() : centreColour());
    p.drawPolygon(projectedCircle(proj, c, zone));

    // Boxes, far ones first.
    const int lit = g.litTarget();
    std::vector<int> order(static_cast<std::size_t>(g.targetCount()));
    for (int k = 0; k < g.targetCount(); ++k) order[static_cast<std::size_t>(k)] = k;
    std::sort(order.begin(), order.end(), [&](int a, int b) {
        return (g.targetPosition_r(a) - proj.eye_r()).norm() > (g.targetPosition_r(b) - proj.eye_r()).norm();
    });
    const double side = boxSideM(g), boxH = boxHeightM(g);
    for (int k : order) {
        const Eigen::Vector3d t = g.targetPosition_r(k);
        const double yaw = 2.0 * kPi * k / g.targetCount();
        if (k == lit && carrying) continue;  // the box is on the wrench
        if (k == lit) {
            QColor glow = litBoxColour();
            glow.setAlpha(110);
            p.setPen(Qt::NoPen);
            p.setBrush(glow);
            p.drawPolygon(projectedCircle(proj, t, 1.15 * g.targetZoneRadiusM()));
        }
        drawBox(p, proj, t, side, boxH, yaw, k == lit ? litBoxColour() : idleBoxColour());
        if (k == lit && g.dwellFraction() > 0.0) {
            // Pick-up progress: an arc round the box on the table.
            QPolygonF arc;
            const int n = std::max(2, static_cast<int>(std::ceil(48 * g.dwellFraction())));
            for (int i = 0; i <= n; ++i) {
                const double a = kPi / 2.0 - 2.0 * kPi * g.dwellFraction() * i / n;
                arc << proj.project(t + 1.15 * g.targetZoneRadiusM() * Eigen::Vector3d(std::cos(a), std::sin(a), 0.0));
            }
            p.setPen(QPen(Qt::white, std::max(3.0, 0.008 * proj.pixelsPerMetreAt(t)), Qt::SolidLine, Qt::RoundCap));
            p.setBrush(Qt::NoBrush);
            p.drawPolyline(arc);
        }
    }

    // The wrench on the table under the cursor, the carried box on its head.
    const Eigen::Vector3d cur(g.cursor_r().x(), g.cursor_r().y(), c.z());
    drawWrench(p, proj, cur);
    if (carrying) {
        const double yaw = 2.0 * kPi * lit / g.targetCount();
        drawBox(p, proj, cur + Eigen::Vector3d(0, 0, 0.01), side, boxH, yaw, litBoxColour());
    }

    // Header: score (left), boxes done (right), progress bar under them.
    const double hp = headerFontPx();
    const double margin = 0.02 * W;
    p.setPen(Qt::white);
    const QString score = tr("Score: %1").arg(g.score());
    const QString boxes = tr("Boxes: %1 of %2").arg(g.completedMovements()).arg(g.movementCount());
    p.setFont(fittedFont(baseFont, hp, score + QStringLiteral("    ") + boxes, W - 2.0 * margin));
    const QRectF header(margin, 0.0, W - 2.0 * margin, 1.6 * hp);
    p.drawText(header, Qt::AlignLeft | Qt::AlignVCenter, score);
    p.drawText(header, Qt::AlignRight | Qt::AlignVCenter, boxes);
    const QRectF bar(margin, 1.62 * hp, W - 2.0 * margin, 0.18 * hp);
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(255, 255, 255, 50));
    p.drawRoundedRect(bar, bar.height() / 2, bar.height() / 2);
    p.setBrush(centreActiveColour());
    QRectF done = bar;
    done.setWidth(bar.width() * g.completedMovements() / std::max(1, g.movementCount()));
    if (done.width() > 0.0) p.drawRoundedRect(done, bar.height() / 2, bar.height() / 2);

    // Overlays on the table area: paused, over.
    const QRectF view = tableViewport();
    if (g.phase() == GamePhase::Paused || g.over()) {
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(0, 0, 0, 150));
        p.drawRect(view);
        p.setPen(Qt::white);
        QString big;
        if (g.phase() == GamePhase::Paused) big = tr("Paused");
        else if (g.phase() == GamePhase::Complete) big = tr("Score: %1 of %2").arg(g.score()).arg(g.maxScore());
        else big = tr("Stopped");
        p.setFont(fittedFont(baseFont, 1.6 * feedbackFontPx(), big, 0.9 * W));
        p.drawText(view, Qt::AlignCenter, big);
    }

    // Compensation cue: a banner across the top of the table area.
    if (g.compensationCue() && !g.over()) {
        const QString cue = tr("Sit back: keep your back against the chair");
        const QFont f = fittedFont(baseFont, 0.8 * feedbackFontPx(), cue, 0.9 * W);
        const double bh = 1.6 * QFontMetricsF(f).height();
        const QRectF banner(margin, view.top() + 0.02 * view.height(), W - 2.0 * margin, bh);
        p.setPen(Qt::NoPen);
        p.setBrush(cueColour());
        p.drawRoundedRect(banner, 0.3 * bh, 0.3 * bh);
        p.setPen(QColor(0x20, 0x14, 0x00));
        p.setFont(f);
        p.drawText(banner, Qt::AlignCenter, cue);
    }

    // Feedback sentence, large, at the bottom.
    const QString msg = feedbackText(g.feedback());
    p.setPen(g.phase() == GamePhase::Resting || g.phase() == GamePhase::Complete ? litBoxColour() : QColor(Qt::white));
    p.setFont(fittedFont(baseFont, feedbackFontPx(), msg, 0.94 * W));
    p.drawText(QRectF(0, view.bottom(), W, height() - view.bottom()), Qt::AlignCenter, msg);
}

}  // namespace armrehab::ui
