// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The history view of one patient (issue 14): ROM of the chosen joint over
// the sessions (free and trunk-restrained trials, the unaffected side, the
// normative band, the baseline ± MDC band), the change since baseline,
// compensation per session and per target direction, and the Fugl-Meyer
// scores with their editor. It only shows HistoryLogic: hover shows a
// point's values, a click on a point or bar asks the logic to open that
// session (HistoryLogic::sessionActivated).

#include "ui/history/history_logic.h"

#include <QWidget>

class QAction;
class QChart;
class QChartView;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineSeries;
class QPushButton;
class QSpinBox;
class QTableView;

namespace armrehab::ui {

class CompensationMapWidget;

class HistoryView : public QWidget {
    Q_OBJECT
public:
    explicit HistoryView(HistoryLogic& logic, QWidget* parent = nullptr);

    [[nodiscard]] HistoryLogic& logic() { return m_logic; }
    /// The joint shown in the ROM chart (0..4).
    void setJoint(int jointIndex);
    [[nodiscard]] int joint() const { return m_joint; }

    // For tests and the window: the parts on screen.
    [[nodiscard]] QChart* romChart() const;
    [[nodiscard]] QChart* compensationChart() const;
    [[nodiscard]] QChart* fuglMeyerChart() const;
    [[nodiscard]] QLineSeries* romLine(RomSeries series) const;
    [[nodiscard]] QLineSeries* fuglMeyerLine() const { return m_fmaLine; }
    [[nodiscard]] CompensationMapWidget* compensationMap() const { return m_map; }
    [[nodiscard]] QTableView* fuglMeyerTable() const { return m_fmaTable; }
    [[nodiscard]] QAction* undoAction() const { return m_undo; }
    [[nodiscard]] QAction* redoAction() const { return m_redo; }
    /// The text of the last hover (also shown as the tooltip); empty after leaving a point.
    [[nodiscard]] QString hoverText() const { return m_hoverText; }

public slots:
    void refresh();

protected:
    void changeEvent(QEvent* event) override;

private:
    void buildRomChart();
    void buildCompensationChart();
    void buildFuglMeyerChart();
    void retranslate();
    void showHover(const QString& text, bool state);
    void addScore();
    void removeScore();

    HistoryLogic& m_logic;
    int m_joint = 1;  // shoulder flexion first: the most asked-for
    QComboBox* m_jointBox = nullptr;
    QLabel* m_title = nullptr;
    QLabel* m_jointLabel = nullptr;
    QChartView* m_romView = nullptr;
    QChartView* m_compView = nullptr;
    QChartView* m_fmaView = nullptr;
    QLabel* m_change = nullptr;
    QLabel* m_fmaLabel = nullptr;
    CompensationMapWidget* m_map = nullptr;
    QTableView* m_fmaTable = nullptr;
    QDateEdit* m_fmaDate = nullptr;
    QSpinBox* m_fmaScore = nullptr;
    QPushButton* m_fmaAdd = nullptr;
    QPushButton* m_fmaRemove = nullptr;
    QAction* m_undo = nullptr;
    QAction* m_redo = nullptr;
    QLineSeries* m_free = nullptr;
    QLineSeries* m_restrained = nullptr;
    QLineSeries* m_unaffected = nullptr;
    QLineSeries* m_fmaLine = nullptr;
    QString m_hoverText;
};

}  // namespace armrehab::ui
