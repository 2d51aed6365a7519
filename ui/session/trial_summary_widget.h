// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// End-of-trial summary: the stored results of one trial as the therapist
// reads them — movements, range of motion per joint in degrees (for the trial
// and per movement), the largest shoulder displacement, and the trunk-
// compensation events with a map per target direction. Shows what the
// database holds (db::TrialResults), so what is on screen is what was stored.

#include "db/results.h"

#include <QWidget>

class QLabel;
class QTableWidget;

namespace armrehab::ui {

class TrialSummaryWidget : public QWidget {
    Q_OBJECT

public:
    explicit TrialSummaryWidget(QWidget* parent = nullptr);

    /// Shows `results` of trial `trialIndex` (1-based); `aborted` marks a trial
    /// stopped early; `problem` (non-empty) replaces the results with the reason.
    void showTrial(int trialIndex, bool trunkRestraint, bool aborted, int plannedMovements,
                   const db::TrialResults& results, const QString& problem = {});
    /// Puts the compensation map (a widget showing events per target direction)
    /// next to the tables; the summary owns it.
    void setCompensationMap(QWidget* map);

    /// The value shown for `joint`'s whole-trial ROM, degrees (tests read what is on screen).
    [[nodiscard]] QString romText(db::Joint joint) const;
    [[nodiscard]] QString headline() const;
    [[nodiscard]] int compensationEventsShown() const { return m_events; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();

    QLabel* m_title = nullptr;
    QLabel* m_headline = nullptr;
    QTableWidget* m_rom = nullptr;
    QTableWidget* m_movements = nullptr;
    QLabel* m_compensation = nullptr;
    QWidget* m_mapHolder = nullptr;
    int m_trial = 0;
    bool m_restraint = false;
    bool m_aborted = false;
    int m_planned = 0;
    int m_events = 0;
    db::TrialResults m_results;
    QString m_problem;
};

}  // namespace armrehab::ui
