// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The history view of one patient (issue 14): ROM of the chosen joint over
// the sessions (free and trunk-restrained trials, the unaffected side, the
// normative band, the baseline ± MDC band), the change since baseline,
// compensation per session and per target direction, and the Fugl-Meyer
// scores with their editor. It only shows HistoryLogic: hover shows a
// point's values, a click on a point or bar asks the logic to open that
// session (HistoryLogic::sessionActivated).
//
// A period picker above the charts (presets: last 30 days, last 3 months,
// all sessions; or from/to dates) sets the logic's period. The charts'
// titles and legends are wrapping labels of the widget, not Qt Charts' own:
// in the patient page of a 1366×768 screen Qt Charts elides them ("Without
// trunk res…"), more so in Spanish.

#include "ui/history/history_logic.h"

#include <QColor>
#include <QStringList>
#include <QWidget>

#include <vector>

class QAction;
class QChart;
class QChartView;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineSeries;
class QPushButton;
class QScrollArea;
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
    /// The charts, for the title and legend accessors.
    enum class Chart { Rom, Compensation, FuglMeyer };
    [[nodiscard]] QLabel* chartTitle(Chart chart) const;
    [[nodiscard]] QLabel* chartLegend(Chart chart) const;
    /// The legend's entries (series names) as shown, in order.
    [[nodiscard]] QStringList legendEntries(Chart chart) const;
    /// Period picker: the preset box (data: int of HistoryPeriod) and the dates.
    [[nodiscard]] QComboBox* periodBox() const { return m_periodBox; }
    [[nodiscard]] QDateEdit* periodFrom() const { return m_periodFrom; }
    [[nodiscard]] QDateEdit* periodTo() const { return m_periodTo; }
    /// "The start is after the end." next to the dates (hidden when fine).
    [[nodiscard]] QLabel* periodProblem() const { return m_periodProblem; }
    /// The charts' scroll area (the title and period rows stay above it).
    [[nodiscard]] QScrollArea* chartsScrollArea() const { return m_scroll; }

public slots:
    void refresh();

protected:
    void changeEvent(QEvent* event) override;

private:
    void buildRomChart();
    void buildCompensationChart();
    void buildFuglMeyerChart();
    void retranslate();
    void fitMinimumWidth();
    void showHover(const QString& text, bool state);
    void addScore();
    void removeScore();
    void showPeriod();
    void applyCustomPeriod();
    struct LegendEntry {
        QColor colour;
        QString symbol;  ///< a line style or a filled square
        QString name;
    };
    void setLegend(Chart chart, const std::vector<LegendEntry>& entries);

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
    QLabel* m_titles[3] = {nullptr, nullptr, nullptr};
    QLabel* m_legends[3] = {nullptr, nullptr, nullptr};
    QStringList m_legendEntries[3];
    QLabel* m_periodLabel = nullptr;
    QComboBox* m_periodBox = nullptr;
    QLabel* m_fromLabel = nullptr;
    QLabel* m_toLabel = nullptr;
    QDateEdit* m_periodFrom = nullptr;
    QDateEdit* m_periodTo = nullptr;
    QLabel* m_periodProblem = nullptr;
    QScrollArea* m_scroll = nullptr;
    bool m_showingPeriod = false;
};

}  // namespace armrehab::ui
