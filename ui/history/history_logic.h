// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The history view's logic (no widgets): one patient's progress over a
// period (ProgressData), the texts shown on hover, the session a click
// means, and the Fugl-Meyer editor — every edit audited through the
// Repository and undoable on undoStack(). The widgets in history_view.h only
// show it.

#include "ui/history/progress_data.h"

#include <QAbstractTableModel>
#include <QDate>
#include <QObject>
#include <QUndoStack>

#include <functional>
#include <memory>
#include <utility>

namespace armrehab::ui {

class HistoryLogic;

/// The Fugl-Meyer scores of the period as a table: date, FMA-UE motor score,
/// notes. Editable (each change goes through HistoryLogic, undoable).
class FuglMeyerModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Date, Score, Notes, ColumnCount };
    explicit FuglMeyerModel(HistoryLogic& logic, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    /// The score in `row`.
    const db::FuglMeyerScore& scoreAt(int row) const;
    void reset();

private:
    HistoryLogic& m_logic;
};

/// One of the ROM series of a joint.
enum class RomSeries { Free, Restrained, Unaffected };

/// The period picker's choices. The presets end today and start on the same
/// calendar day 30 days / 3 months earlier (both ends inclusive); All is open
/// at both ends; Custom is whatever setPeriod() was given.
enum class HistoryPeriod { Last30Days, Last3Months, All, Custom };

/// The dates of a preset relative to `today` (invalid dates = open; Custom: both invalid).
std::pair<QDate, QDate> historyPeriodRange(HistoryPeriod preset, const QDate& today);

class HistoryLogic : public QObject {
    Q_OBJECT
public:
    explicit HistoryLogic(db::Repository& repository, QObject* parent = nullptr);
    ~HistoryLogic() override;

    /// Shows `patientId` (0 = none) and reloads. Clears the undo stack.
    void setPatient(qint64 patientId);
    [[nodiscard]] qint64 patientId() const { return m_patientId; }
    /// The period (inclusive dates; invalid = open at that end) and reload.
    /// The preset becomes Custom. A start after the end is refused
    /// (errorOccurred, nothing changes).
    void setPeriod(const QDate& from, const QDate& to);
    /// One of the presets (not Custom), relative to today(); kept when the
    /// patient changes (then recomputed for the current day). Default All.
    void setPeriodPreset(HistoryPeriod preset);
    [[nodiscard]] HistoryPeriod periodPreset() const { return m_preset; }
    /// The day the presets count back from (tests fix it). Default QDate::currentDate.
    void setToday(std::function<QDate()> today);
    [[nodiscard]] QDate today() const { return m_today(); }
    [[nodiscard]] QDate periodFrom() const { return m_from; }
    [[nodiscard]] QDate periodTo() const { return m_to; }
    void setParams(const ProgressParams& params);
    /// Reads the database again (audited). Errors go to errorOccurred().
    void reload();

    [[nodiscard]] const ProgressData& data() const { return m_data; }
    [[nodiscard]] bool hasPatient() const { return m_patientId != 0 && m_loaded; }
    [[nodiscard]] const std::vector<RomSessionPoint>& romSeries(int jointIndex, RomSeries series) const;

    // --- texts (translated; numbers and dates in the UI locale) --------------------------
    /// Hover text of point `index` of a ROM series: date, value, trials, change from baseline.
    [[nodiscard]] QString romPointText(int jointIndex, RomSeries series, int index) const;
    /// Hover text of session `sessionIndex` (data().sessions) in the compensation chart.
    [[nodiscard]] QString compensationPointText(int sessionIndex) const;
    /// Hover text of Fugl-Meyer score `index` (data().fuglMeyer).
    [[nodiscard]] QString fuglMeyerPointText(int index) const;
    /// "Change since baseline …" lines for one joint: per kind, the change
    /// against the MDC and whether it is a real change.
    [[nodiscard]] QString changeSummary(int jointIndex) const;
    /// The MDC statement shown under the charts (and printed in the report).
    [[nodiscard]] QString mdcStatement(int jointIndex) const;

    // --- clicks ----------------------------------------------------------------------------
    /// The session of the period nearest in time to `at` (empty without sessions).
    [[nodiscard]] std::optional<qint64> nearestSession(const QDateTime& at) const;
    /// Emits sessionActivated(sessionId) for a session of the period.
    void openSession(qint64 sessionId);

    // --- Fugl-Meyer editor (audited, undoable) ----------------------------------------------
    [[nodiscard]] QUndoStack* undoStack() { return &m_undo; }
    [[nodiscard]] FuglMeyerModel* fuglMeyerModel() { return m_fmaModel.get(); }
    /// Adds a score (0..66, one per date). false + errorOccurred() when refused.
    bool addFuglMeyer(const QDate& assessedOn, int motorScore, const QString& notes = {});
    /// Changes the score stored for `assessedOn`.
    bool editFuglMeyer(const QDate& assessedOn, const QDate& newDate, int motorScore, const QString& notes);
    bool removeFuglMeyer(const QDate& assessedOn);

    // Used by the undo commands: run one database change, then reload.
    bool applyFuglMeyerChange(const std::function<void()>& change);
    db::Repository& repository() { return m_repository; }

signals:
    /// The data was reloaded (patient, period, an edit, undo/redo).
    void dataChanged();
    void sessionActivated(qint64 sessionId);
    void errorOccurred(const QString& message);

private:
    db::Repository& m_repository;
    qint64 m_patientId = 0;
    QDate m_from;
    QDate m_to;
    HistoryPeriod m_preset = HistoryPeriod::All;
    std::function<QDate()> m_today = &QDate::currentDate;
    ProgressParams m_params;
    ProgressData m_data;
    bool m_loaded = false;
    QUndoStack m_undo;
    std::unique_ptr<FuglMeyerModel> m_fmaModel;
};

/// Translated clinical name of joint q1..q5 (0-based index).
QString historyJointName(int jointIndex);
/// Translated name of a period choice ("Last 30 days").
QString historyPeriodName(HistoryPeriod period);

}  // namespace armrehab::ui
