// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The therapist's compensation banner: a wide band that can be read from
// across the room — large text, a strong background, an icon whose shape
// differs per level (circle with a tick, triangle, octagon), colours chosen so
// the levels also differ in lightness (readable with any colour-vision
// deficiency): calm blue-grey, yellow with black text, dark red with white
// text. Accessible name/description carry the same text; reaching Alert sends
// an accessibility alert event. Shows a CompensationMonitor or a level set
// directly.

#include "ui/alerts/compensation_monitor.h"

#include <QColor>
#include <QTimer>
#include <QWidget>

namespace armrehab::ui {

class CompensationBanner : public QWidget {
    Q_OBJECT
public:
    explicit CompensationBanner(QWidget* parent = nullptr);

    /// Follows `monitor` (level changes at once; the displacement figure is
    /// refreshed at 5 Hz while a level is shown). nullptr detaches.
    void setMonitor(CompensationMonitor* monitor);
    /// Shows `level` with `displacementM` (for a banner without a monitor, and tests).
    void setLevel(AlertLevel level, double displacementM);
    /// The levels quoted in the text, m (the monitor's, when one is set).
    void setLevels(double cautionM, double alertM);

    [[nodiscard]] AlertLevel level() const { return m_level; }
    [[nodiscard]] QString title() const;
    [[nodiscard]] QString detail() const;
    /// Background colour of `level` (what the banner fills itself with).
    [[nodiscard]] static QColor backgroundColour(AlertLevel level);
    [[nodiscard]] static QColor textColour(AlertLevel level);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    void updateAccessibleText();
    AlertLevel m_level = AlertLevel::Normal;
    double m_displacementM = 0.0;
    double m_cautionM = 0.05;
    double m_alertM = 0.10;
    CompensationMonitor* m_monitor = nullptr;  ///< cleared when it is destroyed
    QMetaObject::Connection m_connection;
    QMetaObject::Connection m_destroyedConnection;
    QTimer m_refresh;
};

}  // namespace armrehab::ui
