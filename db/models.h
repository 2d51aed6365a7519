// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Qt item models over the repository, ready for QTableView / charts: the
// patient list (search and filter), one patient's session history and one
// joint's ROM history. Each model reloads on refresh() (or when its query
// changes); the repository audits every load. Angles are radians in
// Qt::UserRole data and degrees (one decimal) in Qt::DisplayRole.

#include "db/repository.h"

#include <QAbstractTableModel>

#include <vector>

namespace armrehab::db {

/// Roles beyond Qt's: the raw value of a cell (id, radians, metres, QDateTime).
inline constexpr int kRawValueRole = Qt::UserRole;
/// The database id of the row's patient / session / trial.
inline constexpr int kIdRole = Qt::UserRole + 1;
/// PatientListModel: whether the row's patient is active (bool), on every column.
inline constexpr int kActiveRole = Qt::UserRole + 2;

class PatientListModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { RecordNumber, FamilyName, GivenName, DateOfBirth, AffectedSide, Diagnosis, ColumnCount };

    explicit PatientListModel(Repository& repository, QObject* parent = nullptr);

    /// Sets the search text and side filter and reloads.
    void setFilter(const PatientFilter& filter);
    const PatientFilter& filter() const { return m_filter; }
    void refresh();
    const PatientSummary& patientAt(int row) const { return m_rows.at(static_cast<std::size_t>(row)); }

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    Repository& m_repository;
    PatientFilter m_filter;
    std::vector<PatientSummary> m_rows;
};

class SessionHistoryModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column {
        StartedAt, Therapist, ArmSide, Trials, Movements, TrunkRestraint, MaxShoulderDisplacement,
        CompensationEvents, RecordingFolder, ColumnCount
    };

    explicit SessionHistoryModel(Repository& repository, QObject* parent = nullptr);

    /// Shows the sessions of `patientId` (0 = none), newest first.
    void setPatient(qint64 patientId);
    qint64 patientId() const { return m_patientId; }
    void refresh();

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    Repository& m_repository;
    qint64 m_patientId = 0;
    std::vector<SessionSummary> m_rows;
};

class RomHistoryModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { StartedAt, TrunkRestraint, Min, Max, Range, ColumnCount };

    explicit RomHistoryModel(Repository& repository, QObject* parent = nullptr);

    /// Shows the ROM of `joint` for `patientId` (0 = none), oldest first.
    void setQuery(qint64 patientId, Joint joint);
    qint64 patientId() const { return m_patientId; }
    Joint joint() const { return m_joint; }
    void refresh();

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    Repository& m_repository;
    qint64 m_patientId = 0;
    Joint m_joint = Joint::ShoulderAbduction;
    std::vector<RomPoint> m_rows;
};

}  // namespace armrehab::db
