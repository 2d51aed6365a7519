// SPDX-License-Identifier: GPL-3.0-or-later
// The roulette's drawing on the offscreen platform: the projection's
// geometry, and pixel colours at the places where the projection of the
// known geometry puts the cursor, the lit box, an unlit box, the table and the
// background (no stored image). Screenshots of the game's states, EN and ES.
#include "ui/game/roulette_widget.h"
#include "ui/game/roulette_window.h"

#include "widget_test_support.h"

#include <QGuiApplication>
#include <QImage>
#include <QScreen>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace armrehab;

namespace {

core::ExerciseInfo paperExercise() {
    core::ExerciseInfo e;
    e.center_r = Eigen::Vector3d(0.0, 0.45, 0.10);
    e.radiusM = 0.18;
    e.targets = 8;
    e.movements = 24;
    e.startS = 17.0;
    return e;
}

QImage renderAt(QWidget& w, double dpr) {
    QImage img((QSizeF(w.size()) * dpr).toSize(), QImage::Format_ARGB32);
    img.setDevicePixelRatio(dpr);
    img.fill(Qt::magenta);
    w.render(&img);
    return img;
}

/// Colour at a logical point (scaled to device pixels).
QColor colourAt(const QImage& img, const QPointF& logical) {
    const double dpr = img.devicePixelRatio();
    return img.pixelColor(static_cast<int>(std::lround(logical.x() * dpr)), static_cast<int>(std::lround(logical.y() * dpr)));
}

bool near(const QColor& a, const QColor& b, int tol = 8) {
    return std::abs(a.red() - b.red()) <= tol && std::abs(a.green() - b.green()) <= tol && std::abs(a.blue() - b.blue()) <= tol;
}

QString describe(const QColor& actual, const QColor& expected, const QPointF& at) {
    return QStringLiteral("at (%1, %2): got %3, expected %4")
        .arg(at.x())
        .arg(at.y())
        .arg(actual.name(), expected.name());
}

#define CHECK_COLOUR(img, point, expected)                                                   \
    do {                                                                                     \
        const QPointF pt_ = (point);                                                         \
        const QColor got_ = colourAt((img), pt_);                                            \
        QVERIFY2(near(got_, (expected)), qPrintable(describe(got_, (expected), pt_)));        \
    } while (false)

/// Drives the game with a straight path to `to` in steps of 1 cm every 10 ms.
void moveTo(ui::RouletteGame& g, double& t, const Eigen::Vector3d& to, double holdS = 0.0) {
    Eigen::Vector3d p = g.cursor_r();
    while ((to - p).norm() > 1e-9) {
        const Eigen::Vector3d d = to - p;
        p = d.norm() <= 0.01 ? to : Eigen::Vector3d(p + 0.01 * d.normalized());
        t += 0.01;
        g.update(t, p);
    }
    for (double h = 0.0; h < holdS; h += 0.01) {
        t += 0.01;
        g.update(t, p);
    }
}

}  // namespace

class RouletteWidgetTest : public QObject {
    Q_OBJECT

private slots:
    void projectionIsAPerspectiveOfTheTableFittedToTheViewport() {
        const core::ExerciseInfo ex = paperExercise();
        const QRectF viewport(20, 80, 980, 520);
        const ui::TableProjection proj(ex, viewport);
        const Eigen::Vector3d& c = ex.center_r;
        const double h = proj.tableHalfSideM();
        QCOMPARE(h, 1.45 * 0.18);
        const QPointF nearLeft = proj.project(c + Eigen::Vector3d(-h, -h, 0)), nearRight = proj.project(c + Eigen::Vector3d(h, -h, 0));
        const QPointF farLeft = proj.project(c + Eigen::Vector3d(-h, h, 0)), farRight = proj.project(c + Eigen::Vector3d(h, h, 0));
        // Inside the viewport, touching it on at least one pair of sides (fitted).
        for (const QPointF& q : {nearLeft, nearRight, farLeft, farRight}) QVERIFY(viewport.adjusted(-0.5, -0.5, 0.5, 0.5).contains(q));
        const bool fillsWidth = std::abs(nearLeft.x() - viewport.left()) < 0.5 && std::abs(nearRight.x() - viewport.right()) < 0.5;
        const bool fillsHeight = std::abs(farLeft.y() - viewport.top()) < 0.5 || std::abs(nearLeft.y() - viewport.bottom()) < 0.5;
        QVERIFY(fillsWidth || fillsHeight);
        // Perspective from the patient's side: the far edge (+y) is higher up and shorter.
        QVERIFY(farLeft.y() < nearLeft.y());
        QVERIFY(farRight.x() - farLeft.x() < nearRight.x() - nearLeft.x());
        QVERIFY(std::abs(nearLeft.y() - nearRight.y()) < 1e-9);
        // +x of r to the right, symmetric about the centre's column.
        const QPointF pc = proj.project(c);
        QVERIFY(proj.project(c + Eigen::Vector3d(0.18, 0, 0)).x() > pc.x());
        QVERIFY(std::abs((proj.project(c + Eigen::Vector3d(0.1, 0, 0)).x() - pc.x()) -
                         (pc.x() - proj.project(c + Eigen::Vector3d(-0.1, 0, 0)).x())) < 1e-9);
        // Pinhole: every point on a ray from the eye lands on the same pixel.
        const Eigen::Vector3d p = c + Eigen::Vector3d(0.07, 0.11, 0.02);
        const QPointF a = proj.project(p), b = proj.project(proj.eye_r() + 2.5 * (p - proj.eye_r()));
        QVERIFY(std::hypot(a.x() - b.x(), a.y() - b.y()) < 1e-9);
        // The eye: 0.8 m from the centre, 55° above the horizontal, on the −y side.
        const Eigen::Vector3d e = proj.eye_r() - c;
        QVERIFY(std::abs(e.norm() - 0.80) < 1e-12);
        QVERIFY(std::abs(std::asin(e.z() / e.norm()) - 0.96) < 1e-12);
        QVERIFY(e.y() < 0.0 && std::abs(e.x()) < 1e-12);
        // Pixels per metre: a small step on the table at the centre.
        const double ppm = proj.pixelsPerMetreAt(c);
        const double dx = proj.project(c + Eigen::Vector3d(0.001, 0, 0)).x() - pc.x();
        QVERIFY(std::abs(dx / 0.001 - ppm) < 1e-6 * ppm);
    }

    void knownCursorAndLitBoxLandWhereTheProjectionPutsThem_data() {
        QTest::addColumn<double>("dpr");
        QTest::newRow("1x") << 1.0;
        QTest::newRow("2x HiDPI") << 2.0;
    }
    void knownCursorAndLitBoxLandWhereTheProjectionPutsThem() {
        QFETCH(double, dpr);
        ui::RouletteGame game(paperExercise());
        const Eigen::Vector3d c = game.exercise().center_r;
        double t = 0.0;
        game.update(t, c);
        game.start(t);  // box 0 lights (in turn)
        // The cursor: 6 cm towards −x and 4 cm towards −y of the centre, handle height 12 cm.
        const Eigen::Vector3d cursor = c + Eigen::Vector3d(-0.06, -0.04, 0.02);
        game.update(0.01, cursor);
        QCOMPARE(game.litTarget(), 0);
        ui::RouletteWidget w;
        w.setGame(&game);
        w.resize(1024, 720);
        const QImage img = renderAt(w, dpr);
        const ui::TableProjection proj = w.projection();
        const double boxH = ui::RouletteWidget::boxHeightM(game);
        // Top face centres of the lit box (0) and of an unlit one (4, the nearest to nothing else).
        CHECK_COLOUR(img, proj.project(game.targetPosition_r(0) + Eigen::Vector3d(0, 0, boxH)), ui::RouletteWidget::litBoxColour());
        for (int k : {2, 4, 6}) {
            CHECK_COLOUR(img, proj.project(game.targetPosition_r(k) + Eigen::Vector3d(0, 0, boxH)),
                         ui::RouletteWidget::idleBoxColour());
        }
        // The wrench's handle, halfway along it, on the table under the cursor.
        const Eigen::Vector3d onTable(cursor.x(), cursor.y(), c.z());
        CHECK_COLOUR(img, proj.project(onTable + Eigen::Vector3d(0, -0.055, 0)), ui::RouletteWidget::wrenchColour());
        // The head's ring, 1.45 cm to the +x side of its centre.
        CHECK_COLOUR(img, proj.project(onTable + Eigen::Vector3d(0.0145, 0, 0)), ui::RouletteWidget::wrenchColour());
        // The centre (not carrying): its plain colour, off the wrench.
        CHECK_COLOUR(img, proj.project(c + Eigen::Vector3d(0.02, 0.02, 0)), ui::RouletteWidget::centreColour());
        // The table, in a corner region away from boxes and text.
        const double h = proj.tableHalfSideM();
        CHECK_COLOUR(img, proj.project(c + Eigen::Vector3d(0.85 * h, -0.85 * h, 0)), ui::RouletteWidget::tableColour());
        // The background: on the table's plane beyond its far edge, and left of its near half.
        const QPointF beyond = proj.project(c + Eigen::Vector3d(-1.1 * h, 1.6 * h, 0));
        QVERIFY(QRectF(w.rect()).contains(beyond));
        CHECK_COLOUR(img, beyond, ui::RouletteWidget::backgroundColour());
    }

    void carriedBoxRidesOnTheWrenchAndItsSlotIsEmpty() {
        ui::RouletteGame game(paperExercise());
        const Eigen::Vector3d c = game.exercise().center_r;
        double t = 0.0;
        game.update(t, c);
        game.start(t);
        moveTo(game, t, game.targetPosition_r(0), 0.4);
        QVERIFY(game.carrying());
        const Eigen::Vector3d cursor = c + 0.55 * (game.targetPosition_r(0) - c);  // on the way back
        moveTo(game, t, cursor);
        QVERIFY(game.carrying());
        ui::RouletteWidget w;
        w.setGame(&game);
        w.resize(1024, 720);
        const QImage img = renderAt(w, 1.0);
        const ui::TableProjection proj = w.projection();
        const double boxH = ui::RouletteWidget::boxHeightM(game);
        CHECK_COLOUR(img, proj.project(cursor + Eigen::Vector3d(0, 0, 0.01 + boxH)), ui::RouletteWidget::litBoxColour());
        const QColor slot = colourAt(img, proj.project(game.targetPosition_r(0) + Eigen::Vector3d(0, 0, boxH)));
        QVERIFY2(!near(slot, ui::RouletteWidget::litBoxColour(), 40) && !near(slot, ui::RouletteWidget::idleBoxColour(), 40),
                 qPrintable(slot.name()));
        // The centre turns green: bring the box here.
        CHECK_COLOUR(img, proj.project(c + Eigen::Vector3d(-0.02, 0.02, 0)), ui::RouletteWidget::centreActiveColour());
    }

    void benchmarkOneFrame_data() {
        QTest::addColumn<double>("dpr");
        QTest::newRow("1x") << 1.0;
        QTest::newRow("2x") << 2.0;
    }
    /// Cost of one frame (1024×720 logical pixels), reported, not asserted.
    void benchmarkOneFrame() {
        QFETCH(double, dpr);
        ui::RouletteGame game(paperExercise());
        double t = 0.0;
        game.update(t, game.exercise().center_r);
        game.start(t);
        moveTo(game, t, game.targetPosition_r(0), 0.1);
        ui::RouletteWidget w;
        w.setGame(&game);
        w.resize(1024, 720);
        QImage img((QSizeF(1024, 720) * dpr).toSize(), QImage::Format_ARGB32_Premultiplied);
        img.setDevicePixelRatio(dpr);
        QBENCHMARK {
            w.render(&img);
        }
    }

    void patientScreenIsTheSecondMonitorWhenThereIsOne() {
        QScreen* primary = QGuiApplication::primaryScreen();
        QVERIFY(primary != nullptr);
        QCOMPARE(ui::RouletteWindow::patientScreen({primary}, primary), static_cast<QScreen*>(nullptr));
        QCOMPARE(ui::RouletteWindow::patientScreen({}, nullptr), static_cast<QScreen*>(nullptr));
        // A second screen cannot be attached offscreen; the choice is by identity.
        auto* fakeSecond = reinterpret_cast<QScreen*>(0x10);
        QCOMPARE(ui::RouletteWindow::patientScreen({primary, fakeSecond}, primary), fakeSecond);
        QCOMPARE(ui::RouletteWindow::patientScreen({fakeSecond, primary}, primary), fakeSecond);
        ui::RouletteWindow win;
        const bool fullScreen = win.present();
        QCOMPARE(fullScreen, QGuiApplication::screens().size() > 1);
        QVERIFY(win.isVisible());
        win.close();
    }

    void screenshotsOfTheGameStates_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("es") << QStringLiteral("es");
    }
    void screenshotsOfTheGameStates() {
        QFETCH(QString, language);
        test::ScopedLanguage lang(language);
        const core::ExerciseInfo ex = paperExercise();
        const Eigen::Vector3d c = ex.center_r;
        ui::RouletteWidget w;
        w.resize(1024, 720);

        ui::RouletteGame idle(ex);
        idle.update(0.0, c + Eigen::Vector3d(0.05, -0.08, 0));
        w.setGame(&idle);
        QVERIFY(!test::saveScreenshot(&w, "game-idle-" + language).isEmpty());

        ui::RouletteGame lit(ex);
        double t = 0.0;
        lit.update(t, c);
        lit.start(t);
        moveTo(lit, t, c + 0.8 * (lit.targetPosition_r(0) - c));
        moveTo(lit, t, lit.targetPosition_r(0), 0.15);  // dwell half done
        w.setGame(&lit);
        QVERIFY(!test::saveScreenshot(&w, "game-target-lit-" + language).isEmpty());

        moveTo(lit, t, lit.targetPosition_r(0), 0.3);
        moveTo(lit, t, c + 0.5 * (lit.targetPosition_r(0) - c));
        QVERIFY(lit.carrying());
        lit.setCompensationCue(true);
        QVERIFY(!test::saveScreenshot(&w, "game-carrying-cue-" + language).isEmpty());
        lit.setCompensationCue(false);
        lit.pause(t);
        QVERIFY(!test::saveScreenshot(&w, "game-paused-" + language).isEmpty());

        ui::RouletteGame done(ex);
        t = 0.0;
        done.update(t, c);
        done.start(t);
        while (!done.over()) {
            const int k = done.litTarget();
            if (k >= 0) {
                moveTo(done, t, done.targetPosition_r(k), 0.35);
                moveTo(done, t, c);
            } else {
                moveTo(done, t, c, 0.1);
            }
        }
        QCOMPARE(done.phase(), ui::GamePhase::Complete);
        w.setGame(&done);
        QVERIFY(!test::saveScreenshot(&w, "game-trial-complete-" + language).isEmpty());

        // A smaller, embedded size (a tab on a laptop): the text still fits.
        w.resize(800, 560);
        w.setGame(&lit);
        lit.resume(t);
        QVERIFY(!test::saveScreenshot(&w, "game-embedded-" + language).isEmpty());
    }
};

ARMREHAB_WIDGET_QTEST_MAIN(RouletteWidgetTest)
#include "roulette_widget_test.moc"
