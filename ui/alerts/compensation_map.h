// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Compensation per target direction: the counts (logic, no widgets) and a
// polar map that shows them (one sector per roulette target, seen from above,
// target 0 at angle 0 = the robot's +x to the right, counting counter-
// clockwise, as in events.csv). Used by the end-of-trial summary and the
// history view.

#include "ui/alerts/compensation_monitor.h"

#include <QColor>
#include <QRectF>
#include <QWidget>

#include <optional>
#include <vector>

namespace armrehab::db {
struct TrialResults;
}

namespace armrehab::ui {

class CompensationMap {
public:
    /// @throws std::invalid_argument unless 1 ≤ directions ≤ 64.
    explicit CompensationMap(int directions = 8);

    [[nodiscard]] int directions() const { return static_cast<int>(m_caution.size()); }
    /// Counts one event toward target `targetIndex` (0-based); others are
    /// counted in unassigned() (movement or target unknown, or out of range).
    void addEvent(std::optional<int> targetIndex, AlertLevel level);
    /// Every live event of a trial.
    void addEvents(const std::vector<LiveCompensationEvent>& events);
    /// Stored results of a trial: each compensation event goes to the target
    /// of its movement (MovementResult::targetIndex); an event whose peak is
    /// ≥ alertM counts as Alert, otherwise Caution.
    void addTrialResults(const db::TrialResults& results, double alertM = 0.10);
    void clear();

    [[nodiscard]] int cautionCount(int direction) const;
    [[nodiscard]] int alertCount(int direction) const;
    [[nodiscard]] int total(int direction) const { return cautionCount(direction) + alertCount(direction); }
    [[nodiscard]] int maxTotal() const;
    [[nodiscard]] int grandTotal() const;
    [[nodiscard]] int unassigned() const { return m_unassigned; }
    /// Direction of target `direction` in the exercise plane, rad (2π·k/N).
    [[nodiscard]] double angleRad(int direction) const;

private:
    std::vector<int> m_caution;
    std::vector<int> m_alert;
    int m_unassigned = 0;
};

class CompensationMapWidget : public QWidget {
    Q_OBJECT
public:
    explicit CompensationMapWidget(QWidget* parent = nullptr);

    void setMap(const CompensationMap& map);
    [[nodiscard]] const CompensationMap& map() const { return m_map; }

    /// The map's circle in widget coordinates (a square centred horizontally,
    /// below the title, leaving room for the target labels). A sector k spans
    /// angles 2π(k ∓ ½)/N about its centre, y up.
    [[nodiscard]] QRectF discRect() const;
    /// Fill of a sector with `count` events when the busiest has `maxCount`:
    /// light grey for none, then from light yellow to dark red with the
    /// count (a lightness ramp, readable with colour-vision deficiencies).
    [[nodiscard]] static QColor sectorColour(int count, int maxCount);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    void updateAccessibleText();
    CompensationMap m_map;
};

}  // namespace armrehab::ui
