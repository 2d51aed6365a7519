// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The patient record editor's logic, without widgets: a draft of one patient,
// validation of every field (message per field), undo/redo of field edits
// (QUndoStack: one command per field edit — consecutive changes to the same
// field merge until finishEdit()), and saving through the audited Repository
// as the logged-in actor.
//
// Segment lengths are entered in centimetres (what a therapist measures with
// a tape) and stored in metres; their plausible ranges are core's
// (core/session/session_io.h: upper arm (15, 60) cm, forearm (12, 50) cm),
// the same the session format enforces, so a record that saves also makes a
// valid recording.
//
// The patient's trunk-compensation levels (caution and alert displacement,
// cm; alert share of a movement, %) are optional: empty = the workstation's
// setting (setWorkstationLevels()). Their ranges are the settings' own
// (ui/settings/app_settings.h, SettingsLimits), and the levels that will
// apply — the patient's where set, the workstation's otherwise — must keep
// the caution below the alert (ui/alerts/compensation_levels.h).

#include "ui/alerts/compensation_levels.h"

#include "db/repository.h"

#include <QDate>
#include <QObject>
#include <QString>
#include <QUndoStack>
#include <QVariant>

#include <functional>
#include <map>
#include <optional>

namespace armrehab::ui {

class PatientEditor : public QObject {
    Q_OBJECT
public:
    /// The record's fields. Values: QString for text, choice codes and the
    /// two lengths (text as typed, cm, in the user's locale), QDate for dates
    /// (invalid = unknown). CautionCm, AlertCm (cm) and AlertPercent (%)
    /// are text as typed; empty = the workstation's level.
    enum class Field {
        RecordNumber, FamilyName, GivenName, DateOfBirth, Sex, AffectedSide, DominantSide, Diagnosis, OnsetDate,
        UpperArmCm, ForearmCm, Notes, CautionCm, AlertCm, AlertPercent
    };
    Q_ENUM(Field)

    /// `today` gives the date validation compares with (tests fix it).
    explicit PatientEditor(db::Repository& repository, std::function<QDate()> today = &QDate::currentDate,
                           QObject* parent = nullptr);

    /// A blank record (new patient). Clears the undo history.
    void newPatient();
    /// Loads patient `id` (an audited read). Clears the undo history.
    /// @return false with loadError() when it does not exist or cannot be read.
    bool load(qint64 id);
    QString loadError() const { return m_loadError; }
    /// 0 for a patient not yet saved.
    qint64 patientId() const { return m_patientId; }
    bool isNew() const { return m_patientId == 0; }

    QVariant value(Field field) const;
    /// A user's edit: pushes (or merges into) an undoable command.
    void edit(Field field, const QVariant& value);
    /// Ends the current field edit: the next change is a new undo step.
    void finishEdit();
    QUndoStack* undoStack() { return &m_undo; }

    /// The message of `field` (empty when valid).
    QString problem(Field field) const;
    std::map<Field, QString> problems() const;
    bool isValid() const { return problems().empty(); }
    /// Changed since loaded / saved.
    bool isModified() const { return !m_undo.isClean(); }
    /// Valid, and new or modified.
    bool canSave() const { return isValid() && (isNew() || isModified()); }

    /// The record as it would be stored (lengths in metres). Only meaningful when valid.
    db::Patient draft() const;
    /// The record as last loaded or saved (what the database holds; a new
    /// record: blank). The session uses these levels, not unsaved edits.
    const db::Patient& stored() const { return m_stored; }

    /// The workstation's levels the empty fields stand for (validation and
    /// the fields' placeholders). Emits stateChanged().
    void setWorkstationLevels(const CompensationLevels& levels);
    const CompensationLevels& workstationLevels() const { return m_workstation; }
    /// The levels that would apply with the record as edited (the patient's
    /// where set and valid, else the workstation's).
    EffectiveCompensationLevels effectiveLevels() const;

    /// Saves through the repository (add or update, audited with the actor).
    /// On failure saveError() (and, for a duplicate record number, the field's problem).
    bool save();
    QString saveError() const { return m_saveError; }

    /// The field's name in a sentence ("family name"), for "Undo family name".
    static QString fieldLabel(Field field);
    /// Parses a length typed in the user's locale (or with '.'), cm.
    static std::optional<double> parseCm(const QString& text);
    /// Plausible ranges, cm (exclusive), from core.
    static double minUpperArmCm();
    static double maxUpperArmCm();
    static double minForearmCm();
    static double maxForearmCm();
    /// Ranges of the compensation fields (inclusive), the settings' limits.
    static double minCautionCm();
    static double maxCautionCm();
    static double minAlertCm();
    static double maxAlertCm();
    static double minAlertPercent();
    static double maxAlertPercent();

signals:
    /// A field's value changed (edit, undo, redo, load).
    void fieldChanged(armrehab::ui::PatientEditor::Field field, const QVariant& value);
    /// Validity, modification or save state may have changed.
    void stateChanged();
    void loaded(qint64 patientId);
    void saved(qint64 patientId);

private:
    friend class SetPatientFieldCommand;
    void applyValue(Field field, const QVariant& value);
    void setAll(const db::Patient& p);
    QString lengthProblem(Field field, double minCm, double maxCm) const;
    QString levelProblem(Field field) const;

    db::Repository& m_repository;
    std::function<QDate()> m_today;
    QUndoStack m_undo;
    std::map<Field, QVariant> m_values;
    qint64 m_patientId = 0;
    int m_editSerial = 0;
    QString m_loadError;
    QString m_saveError;
    QString m_duplicateRecordNumber;  ///< refused by the database at the last save
    db::Patient m_stored;
    CompensationLevels m_workstation;
};

}  // namespace armrehab::ui
