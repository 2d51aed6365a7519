// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The roulette drawn for the patient with QPainter only (it runs on every Qt
// platform, the offscreen one included): the table in perspective seen by a
// fixed virtual camera, the eight boxes (the lit one highlighted, the carried
// one on the wrench), the centre, a wrench-shaped cursor, and score, progress
// and feedback text sized to be read from 2 m. It only shows a RouletteGame;
// the owner calls refresh() after feeding the game.

#include "ui/game/roulette_game.h"

#include <Eigen/Core>

#include <array>

#include <QColor>
#include <QImage>
#include <QPointF>
#include <QRectF>
#include <QWidget>

namespace armrehab::ui {

/// The virtual camera: on the patient's side of the table (−y of r from the
/// centre, the patient faces +y), raised, looking at the exercise centre,
/// with the robot frame's +x to the right of the picture.
struct TableCamera {
    double elevationRad = 0.96;  ///< 55°: angle of the line of sight below the horizontal
    double distanceM = 0.80;     ///< camera to the exercise centre, m
};

/// Perspective projection from the robot frame r (metres) to widget pixels
/// (logical, device-independent pixels; multiply by devicePixelRatio for
/// device pixels). A pinhole camera at eye_r() looking at the exercise centre,
/// whose focal length and image offset are chosen so that the table (a square
/// of half-side 1.45 R about the centre, with the boxes on it) fills `viewport`
/// as much as it can without leaving it, centred:
///   p_c = R_c_r (p_r − eye_r),  x right (+x of r), y down, z forward;
///   u = u0 + f · x_c / z_c,  v = v0 + f · y_c / z_c.
class TableProjection {
public:
    TableProjection(const core::ExerciseInfo& exercise, const QRectF& viewport, const TableCamera& camera = {});

    /// Pixel of `p_r`. Points behind the camera (z_c ≤ 0) are not meaningful.
    [[nodiscard]] QPointF project(const Eigen::Vector3d& p_r) const;
    /// Pixels per metre at `p_r` (for sizes of things seen there).
    [[nodiscard]] double pixelsPerMetreAt(const Eigen::Vector3d& p_r) const;
    [[nodiscard]] const Eigen::Vector3d& eye_r() const noexcept { return m_eye_r; }
    /// Half-side of the table square about the centre, m.
    [[nodiscard]] double tableHalfSideM() const noexcept { return m_tableHalfM; }

private:
    Eigen::Vector3d m_eye_r;
    Eigen::Matrix3d m_R_c_r;
    double m_focalPx = 1.0;
    QPointF m_offsetPx;
    double m_tableHalfM = 0.0;
};

class RouletteWidget : public QWidget {
    Q_OBJECT
public:
    // Colours (exact fills, used by the pixel tests).
    static QColor backgroundColour() { return {0x18, 0x22, 0x2F}; }
    static QColor tableColour() { return {0xC8, 0xB0, 0x86}; }
    static QColor idleBoxColour() { return {0x3F, 0x6E, 0xA8}; }  ///< top face of an unlit box
    static QColor litBoxColour() { return {0xFF, 0xC2, 0x1A}; }   ///< top face of the lit / carried box
    static QColor wrenchColour() { return {0xDA, 0xDF, 0xE6}; }
    static QColor centreColour() { return {0x5B, 0x6B, 0x7A}; }
    static QColor centreActiveColour() { return {0x3F, 0xA3, 0x4D}; }  ///< the centre while carrying
    static QColor cueColour() { return {0xFF, 0x8C, 0x1A}; }

    /// Box edge, m: 1.2 × the target zone radius (5.4 cm for R = 18 cm).
    [[nodiscard]] static double boxSideM(const RouletteGame& game) { return 1.2 * game.targetZoneRadiusM(); }
    /// Box height, m: 0.6 × its edge.
    [[nodiscard]] static double boxHeightM(const RouletteGame& game) { return 0.6 * boxSideM(game); }
    /// The wrench lies on the table at the cursor's x–y (its height is the
    /// table's): ring head centred on the cursor, outer radius 0.02 m; the
    /// handle, 0.018 m wide, runs from the head 0.10 m towards the patient (−y).
    static constexpr double kWrenchHeadRadiusM = 0.02;
    static constexpr double kWrenchHandleLengthM = 0.10;
    static constexpr double kWrenchHandleWidthM = 0.018;

    explicit RouletteWidget(QWidget* parent = nullptr);

    /// The game shown (not owned; may be null: an empty table with a message).
    void setGame(const RouletteGame* game);
    [[nodiscard]] const RouletteGame* game() const noexcept { return m_game; }
    void setCamera(const TableCamera& camera);

    /// The projection used for the current size (logical pixels).
    [[nodiscard]] TableProjection projection() const;
    /// The area the table is fitted into (between the header and the feedback band).
    [[nodiscard]] QRectF tableViewport() const;
    /// The sentence shown for `feedback` in the current language.
    [[nodiscard]] static QString feedbackText(GameFeedback feedback);

    QSize sizeHint() const override { return {1024, 720}; }
    QSize minimumSizeHint() const override { return {480, 360}; }

public slots:
    /// Repaint from the game's current state.
    void refresh() { update(); }

protected:
    void paintEvent(QPaintEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    [[nodiscard]] double feedbackFontPx() const;
    [[nodiscard]] double headerFontPx() const;

    const RouletteGame* m_game = nullptr;
    TableCamera m_camera;
    QImage m_staticLayer;                 // background, table, circle, slots (device pixels)
    std::array<double, 9> m_staticKey{};  // geometry, camera and pixel ratio it was drawn for
};

}  // namespace armrehab::ui
