// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The patient list's logic, without widgets: the repository's PatientListModel
// (one audited load) behind PatientFilterProxy, which searches as the user
// types — record number and names, ignoring case and accents ("jose" finds
// "José", "MUNOZ" finds "Muñoz"), every word must match — filters by affected
// side and by active/inactive (active only by default: discharged patients
// keep their records but leave the daily list), and sorts by any column
// (names by the user's locale). Deactivating and reactivating a patient goes
// through the audited Repository (therapists and administrators may).

#include "db/models.h"
#include "db/repository.h"

#include <QCoreApplication>
#include <QObject>
#include <QSortFilterProxyModel>
#include <QString>
#include <QStringList>

namespace armrehab::ui {

/// The stored codes of the patient record's choice fields, with their labels.
struct PatientChoices {
    Q_DECLARE_TR_FUNCTIONS(armrehab::ui::PatientChoices)
public:
    static QStringList sexCodes();           ///< female, male, other, unknown
    static QStringList affectedSideCodes();  ///< left, right, both, none, unknown
    static QStringList dominantSideCodes();  ///< left, right, ambidextrous, unknown
    /// The translated label of a stored code (any of the three lists); the code itself when unknown to us.
    static QString label(const QString& code);
};

/// A date as patient screens show it: the locale's short format with a
/// four-digit year (birth dates span a century); empty when invalid.
QString patientDateText(const QDate& date);
/// That display format, for date edits.
QString patientDateFormat();

/// Which patients the list shows.
enum class ActiveFilter { Active, Inactive, All };

class PatientFilterProxy : public QSortFilterProxyModel {
    Q_OBJECT
public:
    explicit PatientFilterProxy(QObject* parent = nullptr);

    /// Words (separated by spaces) that must all occur in the record number,
    /// family or given name, compared after db::normaliseForSearch.
    void setSearchText(const QString& text);
    QString searchText() const { return m_searchText; }
    /// Stored code ("left", "right", "both", "none", "unknown"); empty = any.
    void setAffectedSide(const QString& code);
    QString affectedSide() const { return m_affectedSide; }
    /// Default ActiveFilter::Active.
    void setActiveFilter(ActiveFilter filter);
    ActiveFilter activeFilter() const { return m_active; }

    /// The patient id of a proxy row.
    qint64 patientIdAt(int proxyRow) const;
    /// Whether the patient of a proxy row is active.
    bool isActiveAt(int proxyRow) const;

    /// Affected side shown translated ("Left"), dates in the user's locale,
    /// an inactive patient's family name marked "(inactive)" and greyed,
    /// everything else as the source.
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    /// Column titles in the user's language.
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;
    bool lessThan(const QModelIndex& left, const QModelIndex& right) const override;

private:
    QString m_searchText;
    QStringList m_words;  ///< normalised
    QString m_affectedSide;
    ActiveFilter m_active = ActiveFilter::Active;
};

class PatientBrowser : public QObject {
    Q_OBJECT
public:
    explicit PatientBrowser(db::Repository& repository, QObject* parent = nullptr);

    db::PatientListModel* sourceModel() const { return m_model; }
    PatientFilterProxy* model() const { return m_proxy; }

    /// Reloads from the database (one audited "list"), keeping search and filter.
    void refresh();
    void setSearchText(const QString& text);
    void setAffectedSide(const QString& code);
    void setActiveFilter(ActiveFilter filter);

    /// Deactivates or reactivates `patientId` (audited as the repository's
    /// actor) and reloads. @return false with lastError() when refused.
    bool setPatientActive(qint64 patientId, bool active);
    QString lastError() const { return m_lastError; }

    /// Patients in the database (up to the load limit) and shown after the filter.
    int totalCount() const;
    int visibleCount() const;
    /// No patient at all: the list shows "Create the first patient".
    bool isDatabaseEmpty() const { return totalCount() == 0; }

    /// The most patients loaded at once.
    static constexpr int kLoadLimit = 20000;

signals:
    /// After a reload or a change of search/filter.
    void countsChanged(int visible, int total);
    /// A patient was deactivated (active = false) or reactivated.
    void patientActiveChanged(qint64 patientId, bool active);

private:
    db::PatientListModel* m_model;
    PatientFilterProxy* m_proxy;
    db::Repository& m_repository;
    QString m_lastError;
};

}  // namespace armrehab::ui
