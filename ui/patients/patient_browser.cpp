// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/patients/patient_browser.h"

#include "db/schema.h"

#include <QCollator>
#include <QColor>
#include <QDate>
#include <QLocale>

namespace armrehab::ui {

QStringList PatientChoices::sexCodes() {
    return {QStringLiteral("female"), QStringLiteral("male"), QStringLiteral("other"), QStringLiteral("unknown")};
}
QStringList PatientChoices::affectedSideCodes() {
    return {QStringLiteral("left"), QStringLiteral("right"), QStringLiteral("both"), QStringLiteral("none"),
            QStringLiteral("unknown")};
}
QStringList PatientChoices::dominantSideCodes() {
    return {QStringLiteral("left"), QStringLiteral("right"), QStringLiteral("ambidextrous"), QStringLiteral("unknown")};
}

QString PatientChoices::label(const QString& code) {
    if (code == QLatin1String("female")) return tr("Female");
    if (code == QLatin1String("male")) return tr("Male");
    if (code == QLatin1String("other")) return tr("Other");
    if (code == QLatin1String("unknown")) return tr("Unknown");
    if (code == QLatin1String("left")) return tr("Left");
    if (code == QLatin1String("right")) return tr("Right");
    if (code == QLatin1String("both")) return tr("Both");
    if (code == QLatin1String("none")) return tr("None");
    if (code == QLatin1String("ambidextrous")) return tr("Ambidextrous");
    return code;
}

namespace {

/// Compares digit runs by value (HC-2 before HC-10) and the rest by code
/// point; the QCollator's numeric mode is not available in every locale.
int naturalCompare(const QString& a, const QString& b) {
    qsizetype i = 0;
    qsizetype j = 0;
    while (i < a.size() && j < b.size()) {
        if (a[i].isDigit() && b[j].isDigit()) {
            qsizetype ei = i;
            qsizetype ej = j;
            while (ei < a.size() && a[ei].isDigit()) ++ei;
            while (ej < b.size() && b[ej].isDigit()) ++ej;
            QStringView da = QStringView(a).mid(i, ei - i);
            QStringView dbv = QStringView(b).mid(j, ej - j);
            while (da.size() > 1 && da.front() == QLatin1Char('0')) da = da.mid(1);
            while (dbv.size() > 1 && dbv.front() == QLatin1Char('0')) dbv = dbv.mid(1);
            if (da.size() != dbv.size()) return da.size() < dbv.size() ? -1 : 1;
            if (const int c = da.compare(dbv); c != 0) return c;
            i = ei;
            j = ej;
        } else {
            if (a[i] != b[j]) return a[i] < b[j] ? -1 : 1;
            ++i;
            ++j;
        }
    }
    if (i < a.size()) return 1;
    if (j < b.size()) return -1;
    return 0;
}

}  // namespace

QString patientDateFormat() {
    QString f = QLocale().dateFormat(QLocale::ShortFormat);
    if (!f.contains(QLatin1String("yyyy"))) f.replace(QLatin1String("yy"), QLatin1String("yyyy"));
    return f;
}

QString patientDateText(const QDate& date) {
    return date.isValid() ? QLocale().toString(date, patientDateFormat()) : QString();
}

// --- PatientFilterProxy ----------------------------------------------------------------------

PatientFilterProxy::PatientFilterProxy(QObject* parent) : QSortFilterProxyModel(parent) {
    setSortRole(db::kRawValueRole);
    setDynamicSortFilter(true);
}

void PatientFilterProxy::setSearchText(const QString& text) {
    if (text == m_searchText) return;
    m_searchText = text;
    m_words = db::normaliseForSearch(text).split(QLatin1Char(' '), Qt::SkipEmptyParts);
    invalidateFilter();
}

void PatientFilterProxy::setAffectedSide(const QString& code) {
    if (code == m_affectedSide) return;
    m_affectedSide = code;
    invalidateFilter();
}

void PatientFilterProxy::setActiveFilter(ActiveFilter filter) {
    if (filter == m_active) return;
    m_active = filter;
    invalidateFilter();
}

bool PatientFilterProxy::isActiveAt(int proxyRow) const {
    return data(index(proxyRow, 0), db::kActiveRole).toBool();
}

qint64 PatientFilterProxy::patientIdAt(int proxyRow) const {
    return data(index(proxyRow, 0), db::kIdRole).toLongLong();
}

QVariant PatientFilterProxy::data(const QModelIndex& index, int role) const {
    const bool inactive = !QSortFilterProxyModel::data(index, db::kActiveRole).toBool();
    if (inactive && role == Qt::ForegroundRole) return QColor(0x70, 0x70, 0x70);
    if (inactive && role == Qt::DisplayRole && index.column() == db::PatientListModel::FamilyName) {
        return tr("%1 (inactive)").arg(QSortFilterProxyModel::data(index, role).toString());
    }
    if (role == Qt::DisplayRole && index.column() == db::PatientListModel::AffectedSide) {
        return PatientChoices::label(QSortFilterProxyModel::data(index, db::kRawValueRole).toString());
    }
    if (role == Qt::DisplayRole && index.column() == db::PatientListModel::DateOfBirth) {
        return patientDateText(QSortFilterProxyModel::data(index, db::kRawValueRole).toDate());
    }
    return QSortFilterProxyModel::data(index, role);
}

QVariant PatientFilterProxy::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return QSortFilterProxyModel::headerData(section, orientation, role);
    }
    switch (section) {
        case db::PatientListModel::RecordNumber: return tr("Record no.");
        case db::PatientListModel::FamilyName: return tr("Family name");
        case db::PatientListModel::GivenName: return tr("Given name");
        case db::PatientListModel::DateOfBirth: return tr("Date of birth");
        case db::PatientListModel::AffectedSide: return tr("Affected side");
        case db::PatientListModel::Diagnosis: return tr("Diagnosis");
        default: return QSortFilterProxyModel::headerData(section, orientation, role);
    }
}

bool PatientFilterProxy::filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const {
    const QAbstractItemModel* m = sourceModel();
    auto text = [&](int column) { return m->index(sourceRow, column, sourceParent).data(db::kRawValueRole).toString(); };
    if (!m_affectedSide.isEmpty() && text(db::PatientListModel::AffectedSide) != m_affectedSide) return false;
    if (m_active != ActiveFilter::All) {
        const bool active = m->index(sourceRow, 0, sourceParent).data(db::kActiveRole).toBool();
        if (active != (m_active == ActiveFilter::Active)) return false;
    }
    if (m_words.isEmpty()) return true;
    const QString haystack = db::normaliseForSearch(text(db::PatientListModel::RecordNumber) + QLatin1Char(' ') +
                                                    text(db::PatientListModel::FamilyName) + QLatin1Char(' ') +
                                                    text(db::PatientListModel::GivenName));
    for (const QString& word : m_words) {
        if (!haystack.contains(word)) return false;
    }
    return true;
}

bool PatientFilterProxy::lessThan(const QModelIndex& left, const QModelIndex& right) const {
    const QVariant a = left.data(db::kRawValueRole);
    const QVariant b = right.data(db::kRawValueRole);
    if (left.column() == db::PatientListModel::DateOfBirth) {
        // Unknown dates last in ascending order.
        const QDate da = a.toDate();
        const QDate dbb = b.toDate();
        if (da.isValid() != dbb.isValid()) return da.isValid();
        return da < dbb;
    }
    const bool side = left.column() == db::PatientListModel::AffectedSide;
    const QString sa = side ? PatientChoices::label(a.toString()) : a.toString();
    const QString sb = side ? PatientChoices::label(b.toString()) : b.toString();
    // Accents and case do not move a name (Á with A, not after Z, whatever
    // the collation of the machine's locale); ties in the locale's order.
    const int primary = naturalCompare(db::normaliseForSearch(sa), db::normaliseForSearch(sb));
    if (primary != 0) return primary < 0;
    QCollator collator{QLocale()};
    collator.setCaseSensitivity(Qt::CaseInsensitive);
    return collator.compare(sa, sb) < 0;
}

// --- PatientBrowser ------------------------------------------------------------------------------

PatientBrowser::PatientBrowser(db::Repository& repository, QObject* parent)
    : QObject(parent),
      m_model(new db::PatientListModel(repository, this)),
      m_proxy(new PatientFilterProxy(this)),
      m_repository(repository) {
    m_proxy->setSourceModel(m_model);
    refresh();
}

void PatientBrowser::refresh() {
    db::PatientFilter all;
    all.limit = kLoadLimit;
    m_model->setFilter(all);  // reloads
    emit countsChanged(visibleCount(), totalCount());
}

void PatientBrowser::setSearchText(const QString& text) {
    m_proxy->setSearchText(text);
    emit countsChanged(visibleCount(), totalCount());
}

void PatientBrowser::setAffectedSide(const QString& code) {
    m_proxy->setAffectedSide(code);
    emit countsChanged(visibleCount(), totalCount());
}

void PatientBrowser::setActiveFilter(ActiveFilter filter) {
    m_proxy->setActiveFilter(filter);
    emit countsChanged(visibleCount(), totalCount());
}

bool PatientBrowser::setPatientActive(qint64 patientId, bool active) {
    try {
        m_repository.setPatientActive(patientId, active);
    } catch (const db::DatabaseError& e) {
        m_lastError = active ? tr("The patient could not be reactivated: %1").arg(QString::fromUtf8(e.what()))
                             : tr("The patient could not be deactivated: %1").arg(QString::fromUtf8(e.what()));
        return false;
    }
    m_lastError.clear();
    refresh();
    emit patientActiveChanged(patientId, active);
    return true;
}

int PatientBrowser::totalCount() const { return m_model->rowCount(); }
int PatientBrowser::visibleCount() const { return m_proxy->rowCount(); }

}  // namespace armrehab::ui
