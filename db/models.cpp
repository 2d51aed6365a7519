// SPDX-License-Identifier: GPL-3.0-or-later
#include "db/models.h"

#include <numbers>

namespace armrehab::db {
namespace {

QString degrees(double rad) { return QString::number(rad * 180.0 / std::numbers::pi, 'f', 1); }

QString dateTimeText(const QDateTime& t) { return t.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm")); }

bool validCell(const QModelIndex& index, std::size_t rows, int columns) {
    return index.isValid() && !index.parent().isValid() && index.row() >= 0 &&
           static_cast<std::size_t>(index.row()) < rows && index.column() >= 0 && index.column() < columns;
}

}  // namespace

// --- PatientListModel -------------------------------------------------------------

PatientListModel::PatientListModel(Repository& repository, QObject* parent)
    : QAbstractTableModel(parent), m_repository(repository) {}

void PatientListModel::setFilter(const PatientFilter& filter) {
    m_filter = filter;
    refresh();
}

void PatientListModel::refresh() {
    beginResetModel();
    m_rows = m_repository.searchPatients(m_filter);
    endResetModel();
}

int PatientListModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int PatientListModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant PatientListModel::data(const QModelIndex& index, int role) const {
    if (!validCell(index, m_rows.size(), ColumnCount)) return {};
    const PatientSummary& p = m_rows[static_cast<std::size_t>(index.row())];
    if (role == kIdRole) return p.id;
    if (role == kActiveRole) return p.active;
    if (role != Qt::DisplayRole && role != kRawValueRole) return {};
    switch (index.column()) {
        case RecordNumber: return p.recordNumber;
        case FamilyName: return p.familyName;
        case GivenName: return p.givenName;
        case DateOfBirth:
            if (role == kRawValueRole) return p.dateOfBirth;
            return p.dateOfBirth.isValid() ? p.dateOfBirth.toString(Qt::ISODate) : QString();
        case AffectedSide: return p.affectedSide;
        case Diagnosis: return p.diagnosis;
        default: return {};
    }
}

QVariant PatientListModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
        case RecordNumber: return tr("Record no.");
        case FamilyName: return tr("Family name");
        case GivenName: return tr("Given name");
        case DateOfBirth: return tr("Date of birth");
        case AffectedSide: return tr("Affected side");
        case Diagnosis: return tr("Diagnosis");
        default: return {};
    }
}

// --- SessionHistoryModel ------------------------------------------------------------

SessionHistoryModel::SessionHistoryModel(Repository& repository, QObject* parent)
    : QAbstractTableModel(parent), m_repository(repository) {}

void SessionHistoryModel::setPatient(qint64 patientId) {
    m_patientId = patientId;
    refresh();
}

void SessionHistoryModel::refresh() {
    beginResetModel();
    m_rows = m_patientId > 0 ? m_repository.sessionHistory(m_patientId) : std::vector<SessionSummary>{};
    endResetModel();
}

int SessionHistoryModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int SessionHistoryModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant SessionHistoryModel::data(const QModelIndex& index, int role) const {
    if (!validCell(index, m_rows.size(), ColumnCount)) return {};
    const SessionSummary& s = m_rows[static_cast<std::size_t>(index.row())];
    if (role == kIdRole) return s.id;
    const bool raw = role == kRawValueRole;
    if (role != Qt::DisplayRole && !raw) return {};
    switch (index.column()) {
        case StartedAt: return raw ? QVariant(s.startedAt) : QVariant(dateTimeText(s.startedAt));
        case Therapist: return s.therapist;
        case ArmSide: return s.armSide;
        case Trials: return s.trials;
        case Movements: return s.movements;
        case TrunkRestraint:
            return raw ? QVariant(s.anyTrunkRestraint) : QVariant(s.anyTrunkRestraint ? tr("yes") : tr("no"));
        case MaxShoulderDisplacement:
            if (!s.maxShoulderDisplacementM) return raw ? QVariant() : QVariant(QString());
            return raw ? QVariant(*s.maxShoulderDisplacementM)
                       : QVariant(QString::number(*s.maxShoulderDisplacementM * 100.0, 'f', 1) + tr(" cm"));
        case CompensationEvents: return s.compensationEvents;
        case RecordingFolder: return s.recordingFolder;
        default: return {};
    }
}

QVariant SessionHistoryModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
        case StartedAt: return tr("Date");
        case Therapist: return tr("Therapist");
        case ArmSide: return tr("Arm");
        case Trials: return tr("Trials");
        case Movements: return tr("Movements");
        case TrunkRestraint: return tr("Trunk restraint");
        case MaxShoulderDisplacement: return tr("Max shoulder displacement");
        case CompensationEvents: return tr("Compensation events");
        case RecordingFolder: return tr("Recording");
        default: return {};
    }
}

// --- RomHistoryModel -------------------------------------------------------------------

RomHistoryModel::RomHistoryModel(Repository& repository, QObject* parent)
    : QAbstractTableModel(parent), m_repository(repository) {}

void RomHistoryModel::setQuery(qint64 patientId, Joint joint) {
    m_patientId = patientId;
    m_joint = joint;
    refresh();
}

void RomHistoryModel::refresh() {
    beginResetModel();
    m_rows = m_patientId > 0 ? m_repository.romHistory(m_patientId, m_joint) : std::vector<RomPoint>{};
    endResetModel();
}

int RomHistoryModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_rows.size());
}

int RomHistoryModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant RomHistoryModel::data(const QModelIndex& index, int role) const {
    if (!validCell(index, m_rows.size(), ColumnCount)) return {};
    const RomPoint& p = m_rows[static_cast<std::size_t>(index.row())];
    if (role == kIdRole) return p.trialId;
    const bool raw = role == kRawValueRole;
    if (role != Qt::DisplayRole && !raw) return {};
    switch (index.column()) {
        case StartedAt: return raw ? QVariant(p.startedAt) : QVariant(dateTimeText(p.startedAt));
        case TrunkRestraint: return raw ? QVariant(p.trunkRestraint) : QVariant(p.trunkRestraint ? tr("yes") : tr("no"));
        case Min: return raw ? QVariant(p.minRad) : QVariant(degrees(p.minRad));
        case Max: return raw ? QVariant(p.maxRad) : QVariant(degrees(p.maxRad));
        case Range: return raw ? QVariant(p.rangeRad) : QVariant(degrees(p.rangeRad));
        default: return {};
    }
}

QVariant RomHistoryModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return QAbstractTableModel::headerData(section, orientation, role);
    switch (section) {
        case StartedAt: return tr("Date");
        case TrunkRestraint: return tr("Trunk restraint");
        case Min: return tr("Min (°)");
        case Max: return tr("Max (°)");
        case Range: return tr("Range (°)");
        default: return {};
    }
}

}  // namespace armrehab::db
