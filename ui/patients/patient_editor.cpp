// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/patients/patient_editor.h"

#include "ui/settings/app_settings.h"

#include "core/session/session_io.h"

#include <QLocale>
#include <QUndoCommand>

#include <cmath>

namespace armrehab::ui {

/// One field edit. Consecutive edits of the same field within one edit
/// (same serial) merge; an edit that returns to the old value disappears.
class SetPatientFieldCommand : public QUndoCommand {
public:
    SetPatientFieldCommand(PatientEditor* editor, PatientEditor::Field field, QVariant before, QVariant after,
                           int serial)
        : m_editor(editor), m_field(field), m_before(std::move(before)), m_after(std::move(after)), m_serial(serial) {
        setText(PatientEditor::fieldLabel(field));
    }
    int id() const override { return 1000 + static_cast<int>(m_field); }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* o = static_cast<const SetPatientFieldCommand*>(other);
        if (o->m_field != m_field || o->m_serial != m_serial) return false;
        m_after = o->m_after;
        setObsolete(m_after == m_before);
        return true;
    }
    void redo() override { m_editor->applyValue(m_field, m_after); }
    void undo() override {
        m_editor->finishEdit();
        m_editor->applyValue(m_field, m_before);
    }

private:
    PatientEditor* m_editor;
    PatientEditor::Field m_field;
    QVariant m_before;
    QVariant m_after;
    int m_serial;
};

namespace {

using Field = PatientEditor::Field;

constexpr Field kAllFields[] = {Field::RecordNumber, Field::FamilyName, Field::GivenName,  Field::DateOfBirth,
                                Field::Sex,          Field::AffectedSide, Field::DominantSide, Field::Diagnosis,
                                Field::OnsetDate,    Field::UpperArmCm, Field::ForearmCm,    Field::Notes,
                                Field::CautionCm,    Field::AlertCm,    Field::AlertPercent};

bool isDateField(Field f) { return f == Field::DateOfBirth || f == Field::OnsetDate; }

QString cmText(const std::optional<double>& metres) {
    if (!metres) return {};
    return QLocale().toString(*metres * 100.0, 'f', 1);
}

QString cmLimit(double cm) { return QLocale().toString(cm, 'f', 0); }

/// A stored level as the field shows it: cm or % with one decimal, trailing ".0" dropped.
QString levelText(const std::optional<double>& v, double scale) {
    if (!v) return {};
    const double shown = std::round(*v * scale * 10.0) / 10.0;
    return QLocale().toString(shown, 'f', std::abs(shown - std::round(shown)) < 1e-9 ? 0 : 1);
}


const QDate kEarliestDate(1900, 1, 1);

}  // namespace

PatientEditor::PatientEditor(db::Repository& repository, std::function<QDate()> today, QObject* parent)
    : QObject(parent), m_repository(repository), m_today(std::move(today)) {
    connect(&m_undo, &QUndoStack::cleanChanged, this, &PatientEditor::stateChanged);
    newPatient();
}

QString PatientEditor::fieldLabel(Field field) {
    switch (field) {
        case Field::RecordNumber: return tr("record number");
        case Field::FamilyName: return tr("family name");
        case Field::GivenName: return tr("given name");
        case Field::DateOfBirth: return tr("date of birth");
        case Field::Sex: return tr("sex");
        case Field::AffectedSide: return tr("affected side");
        case Field::DominantSide: return tr("dominant side");
        case Field::Diagnosis: return tr("diagnosis");
        case Field::OnsetDate: return tr("onset");
        case Field::UpperArmCm: return tr("upper arm length");
        case Field::ForearmCm: return tr("forearm length");
        case Field::Notes: return tr("notes");
        case Field::CautionCm: return tr("caution level");
        case Field::AlertCm: return tr("alert level");
        case Field::AlertPercent: return tr("alert share of a movement");
    }
    return {};
}

double PatientEditor::minUpperArmCm() { return core::kMinUpperArmLengthM * 100.0; }
double PatientEditor::maxUpperArmCm() { return core::kMaxUpperArmLengthM * 100.0; }
double PatientEditor::minForearmCm() { return core::kMinForearmLengthM * 100.0; }
double PatientEditor::maxForearmCm() { return core::kMaxForearmLengthM * 100.0; }
double PatientEditor::minCautionCm() { return SettingsLimits::kMinCautionM * 100.0; }
double PatientEditor::maxCautionCm() { return SettingsLimits::kMaxCautionM * 100.0; }
double PatientEditor::minAlertCm() { return SettingsLimits::kMinAlertM * 100.0; }
double PatientEditor::maxAlertCm() { return SettingsLimits::kMaxAlertM * 100.0; }
double PatientEditor::minAlertPercent() { return SettingsLimits::kMinAlertFraction * 100.0; }
double PatientEditor::maxAlertPercent() { return SettingsLimits::kMaxAlertFraction * 100.0; }

std::optional<double> PatientEditor::parseCm(const QString& text) {
    const QString t = text.trimmed();
    if (t.isEmpty()) return std::nullopt;
    bool ok = false;
    double v = QLocale().toDouble(t, &ok);
    if (!ok) v = QLocale::c().toDouble(QString(t).replace(QLatin1Char(','), QLatin1Char('.')), &ok);
    if (!ok || !std::isfinite(v)) return std::nullopt;
    return v;
}

void PatientEditor::setAll(const db::Patient& p) {
    m_values[Field::RecordNumber] = p.recordNumber;
    m_values[Field::FamilyName] = p.familyName;
    m_values[Field::GivenName] = p.givenName;
    m_values[Field::DateOfBirth] = p.dateOfBirth;
    m_values[Field::Sex] = p.sex;
    m_values[Field::AffectedSide] = p.affectedSide;
    m_values[Field::DominantSide] = p.dominantSide;
    m_values[Field::Diagnosis] = p.diagnosis;
    m_values[Field::OnsetDate] = p.onsetDate;
    m_values[Field::UpperArmCm] = cmText(p.upperArmLengthM);
    m_values[Field::ForearmCm] = cmText(p.forearmLengthM);
    m_values[Field::Notes] = p.notes;
    m_values[Field::CautionCm] = levelText(p.cautionDisplacementM, 100.0);
    m_values[Field::AlertCm] = levelText(p.alertDisplacementM, 100.0);
    m_values[Field::AlertPercent] = levelText(p.alertFraction, 100.0);
    m_stored = p;
    m_patientId = p.id;
    m_saveError.clear();
    m_duplicateRecordNumber.clear();
    m_undo.clear();
    ++m_editSerial;
    for (Field f : kAllFields) emit fieldChanged(f, m_values[f]);
    emit stateChanged();
}

void PatientEditor::newPatient() {
    setAll(db::Patient{});
    emit loaded(0);
}

bool PatientEditor::load(qint64 id) {
    try {
        setAll(m_repository.patient(id));
    } catch (const db::DatabaseError& error) {
        m_loadError = tr("The patient record could not be opened: %1").arg(QString::fromStdString(error.what()));
        return false;
    }
    m_loadError.clear();
    emit loaded(id);
    return true;
}

QVariant PatientEditor::value(Field field) const {
    const auto it = m_values.find(field);
    return it == m_values.end() ? QVariant() : it->second;
}

void PatientEditor::edit(Field field, const QVariant& v) {
    QVariant normalised = isDateField(field) ? QVariant(v.toDate()) : QVariant(v.toString());
    if (normalised == value(field)) return;
    m_undo.push(new SetPatientFieldCommand(this, field, value(field), normalised, m_editSerial));
}

void PatientEditor::finishEdit() { ++m_editSerial; }

void PatientEditor::applyValue(Field field, const QVariant& v) {
    m_values[field] = v;
    if (field == Field::RecordNumber) m_saveError.clear();
    emit fieldChanged(field, v);
    emit stateChanged();
}

QString PatientEditor::lengthProblem(Field field, double minCm, double maxCm) const {
    const QString text = value(field).toString();
    if (text.trimmed().isEmpty()) return {};
    const auto cm = parseCm(text);
    if (!cm) return tr("Enter a number in cm, e.g. %1.").arg(QLocale().toString(32.5, 'f', 1));
    if (!(*cm > minCm && *cm < maxCm)) {
        return tr("Expected between %1 and %2 cm, got %3 cm.")
            .arg(cmLimit(minCm), cmLimit(maxCm), QLocale().toString(*cm, 'f', 1));
    }
    return {};
}

void PatientEditor::setWorkstationLevels(const CompensationLevels& levels) {
    if (levels == m_workstation) return;
    m_workstation = levels;
    emit stateChanged();
}

/// A level typed in the field, in the stored unit (m or fraction), if it parses and is in range.
static std::optional<double> parsedLevel(const QString& text, double lo, double hi, double scale) {
    const auto v = PatientEditor::parseCm(text);
    if (!v || *v < lo - 1e-9 || *v > hi + 1e-9) return std::nullopt;
    return *v / scale;
}

EffectiveCompensationLevels PatientEditor::effectiveLevels() const {
    db::Patient p;
    p.cautionDisplacementM = parsedLevel(value(Field::CautionCm).toString(), minCautionCm(), maxCautionCm(), 100.0);
    p.alertDisplacementM = parsedLevel(value(Field::AlertCm).toString(), minAlertCm(), maxAlertCm(), 100.0);
    p.alertFraction = parsedLevel(value(Field::AlertPercent).toString(), minAlertPercent(), maxAlertPercent(), 100.0);
    return effectiveCompensationLevels(p, m_workstation);
}

QString PatientEditor::levelProblem(Field field) const {
    const QString text = value(field).toString();
    if (text.trimmed().isEmpty()) return {};
    const auto v = parseCm(text);
    const bool percent = field == Field::AlertPercent;
    const double lo = field == Field::CautionCm ? minCautionCm() : field == Field::AlertCm ? minAlertCm() : minAlertPercent();
    const double hi = field == Field::CautionCm ? maxCautionCm() : field == Field::AlertCm ? maxAlertCm() : maxAlertPercent();
    if (!v) {
        return percent ? tr("Enter a number in %, e.g. %1.").arg(QLocale().toString(20))
                       : tr("Enter a number in cm, e.g. %1.").arg(QLocale().toString(7.5, 'f', 1));
    }
    if (*v < lo - 1e-9 || *v > hi + 1e-9) {
        return percent ? tr("Expected between %1 and %2 %, got %3 %.")
                             .arg(cmLimit(lo), cmLimit(hi), QLocale().toString(*v, 'f', 1))
                       : tr("Expected between %1 and %2 cm, got %3 cm.")
                             .arg(cmLimit(lo), cmLimit(hi), QLocale().toString(*v, 'f', 1));
    }
    if (percent) return {};
    // The pair that will apply must keep caution < alert: the patient's value
    // where set, the workstation's otherwise. The message goes to the field
    // the user set (the alert one when both are set).
    const auto caution = parsedLevel(value(Field::CautionCm).toString(), minCautionCm(), maxCautionCm(), 100.0);
    const auto alert = parsedLevel(value(Field::AlertCm).toString(), minAlertCm(), maxAlertCm(), 100.0);
    const QString alertText = value(Field::AlertCm).toString().trimmed();
    if (field == Field::AlertCm) {
        const double c = caution.value_or(m_workstation.cautionM);
        if (!(*alert > c + 1e-12)) {
            return caution ? tr("The alert level must be above the caution level (%1 cm).")
                                 .arg(QLocale().toString(c * 100.0, 'f', 1))
                           : tr("The alert level must be above the workstation's caution level (%1 cm).")
                                 .arg(QLocale().toString(c * 100.0, 'f', 1));
        }
    } else if (field == Field::CautionCm && alertText.isEmpty()) {
        if (!(m_workstation.alertM > *caution + 1e-12)) {
            return tr("The caution level must be below the workstation's alert level (%1 cm).")
                .arg(QLocale().toString(m_workstation.alertM * 100.0, 'f', 1));
        }
    }
    return {};
}

QString PatientEditor::problem(Field field) const {
    const QDate today = m_today();
    switch (field) {
        case Field::RecordNumber: {
            const QString t = value(field).toString().trimmed();
            if (t.isEmpty()) return tr("Enter the clinic's record number.");
            if (t.size() > 40) return tr("At most 40 characters.");
            if (!m_duplicateRecordNumber.isEmpty() && t == m_duplicateRecordNumber) {
                return tr("Another patient has this record number.");
            }
            return {};
        }
        case Field::FamilyName:
            return value(field).toString().trimmed().isEmpty() ? tr("Enter the family name.") : QString();
        case Field::DateOfBirth: {
            const QDate d = value(field).toDate();
            if (!d.isValid()) return {};
            if (d > today) return tr("The date of birth is in the future.");
            if (d < kEarliestDate) return tr("Expected a date after 1900.");
            return {};
        }
        case Field::OnsetDate: {
            const QDate d = value(field).toDate();
            if (!d.isValid()) return {};
            if (d > today) return tr("The onset is in the future.");
            const QDate birth = value(Field::DateOfBirth).toDate();
            if (birth.isValid() && d < birth) return tr("The onset is before the date of birth.");
            if (d < kEarliestDate) return tr("Expected a date after 1900.");
            return {};
        }
        case Field::UpperArmCm: return lengthProblem(field, minUpperArmCm(), maxUpperArmCm());
        case Field::ForearmCm: return lengthProblem(field, minForearmCm(), maxForearmCm());
        case Field::CautionCm:
        case Field::AlertCm:
        case Field::AlertPercent: return levelProblem(field);
        default: return {};
    }
}

std::map<PatientEditor::Field, QString> PatientEditor::problems() const {
    std::map<Field, QString> out;
    for (Field f : kAllFields) {
        QString p = problem(f);
        if (!p.isEmpty()) out.emplace(f, std::move(p));
    }
    return out;
}

db::Patient PatientEditor::draft() const {
    db::Patient p;
    p.id = m_patientId;
    p.recordNumber = value(Field::RecordNumber).toString().trimmed();
    p.familyName = value(Field::FamilyName).toString().trimmed();
    p.givenName = value(Field::GivenName).toString().trimmed();
    p.dateOfBirth = value(Field::DateOfBirth).toDate();
    p.sex = value(Field::Sex).toString();
    p.affectedSide = value(Field::AffectedSide).toString();
    p.dominantSide = value(Field::DominantSide).toString();
    p.diagnosis = value(Field::Diagnosis).toString().trimmed();
    p.onsetDate = value(Field::OnsetDate).toDate();
    p.notes = value(Field::Notes).toString();
    if (const auto cm = parseCm(value(Field::UpperArmCm).toString())) p.upperArmLengthM = *cm / 100.0;
    if (const auto cm = parseCm(value(Field::ForearmCm).toString())) p.forearmLengthM = *cm / 100.0;
    if (const auto v = parseCm(value(Field::CautionCm).toString())) p.cautionDisplacementM = *v / 100.0;
    if (const auto v = parseCm(value(Field::AlertCm).toString())) p.alertDisplacementM = *v / 100.0;
    if (const auto v = parseCm(value(Field::AlertPercent).toString())) p.alertFraction = *v / 100.0;
    p.active = m_stored.active;
    return p;
}

bool PatientEditor::save() {
    finishEdit();
    if (!isValid()) {
        m_saveError = tr("Correct the marked fields first.");
        emit stateChanged();
        return false;
    }
    const db::Patient p = draft();
    try {
        if (p.id == 0) {
            m_patientId = m_repository.addPatient(p);
        } else {
            m_repository.updatePatient(p);
        }
    } catch (const db::DatabaseError& error) {
        // The repository refuses a duplicate record number (its own check on
        // add, the UNIQUE constraint on update): say it next to the field.
        const QString what = QString::fromStdString(error.what());
        if (what.contains(QLatin1String("already exists"), Qt::CaseInsensitive) ||
            what.contains(QLatin1String("UNIQUE"), Qt::CaseInsensitive)) {
            m_duplicateRecordNumber = p.recordNumber;
            m_saveError = tr("Another patient has this record number.");
        } else {
            m_saveError = tr("The record could not be saved: %1").arg(what);
        }
        emit stateChanged();
        return false;
    }
    m_saveError.clear();
    m_duplicateRecordNumber.clear();
    m_stored = p;
    m_stored.id = m_patientId;
    m_undo.setClean();
    emit stateChanged();
    emit saved(m_patientId);
    return true;
}

}  // namespace armrehab::ui
