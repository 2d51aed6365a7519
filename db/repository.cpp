// SPDX-License-Identifier: GPL-3.0-or-later
#include "db/repository.h"

#include "db/schema.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSqlQuery>

#include <cmath>

namespace armrehab::db {
namespace {

QVariant nullable(const std::optional<double>& v) {
    return v ? QVariant(*v) : QVariant(QMetaType::fromType<double>());
}
QVariant nullable(const std::optional<int>& v) { return v ? QVariant(*v) : QVariant(QMetaType::fromType<int>()); }
QVariant nullable(const std::optional<qint64>& v) {
    return v ? QVariant(*v) : QVariant(QMetaType::fromType<qint64>());
}
QVariant dateValue(const QDate& d) {
    return d.isValid() ? QVariant(d.toString(Qt::ISODate)) : QVariant(QMetaType::fromType<QString>());
}
QVariant textOrNull(const QString& s) { return s.isEmpty() ? QVariant(QMetaType::fromType<QString>()) : QVariant(s); }

std::optional<double> optDouble(const QVariant& v) {
    if (v.isNull()) return std::nullopt;
    return v.toDouble();
}
std::optional<int> optInt(const QVariant& v) {
    if (v.isNull()) return std::nullopt;
    return v.toInt();
}
std::optional<qint64> optId(const QVariant& v) {
    if (v.isNull()) return std::nullopt;
    return v.toLongLong();
}
QDate dateFromColumn(const QVariant& v) {
    if (v.isNull()) return {};
    if (v.typeId() == QMetaType::QDate) return v.toDate();
    return QDate::fromString(v.toString(), Qt::ISODate);
}

QJsonValue json(const std::optional<double>& v) { return v ? QJsonValue(*v) : QJsonValue(); }
QJsonValue json(const std::optional<int>& v) { return v ? QJsonValue(*v) : QJsonValue(); }
QJsonValue json(const std::optional<qint64>& v) { return v ? QJsonValue(*v) : QJsonValue(); }
QJsonValue json(const QDate& d) { return d.isValid() ? QJsonValue(d.toString(Qt::ISODate)) : QJsonValue(); }
QJsonValue json(const QDateTime& t) { return t.isValid() ? QJsonValue(timestampText(t)) : QJsonValue(); }

void requireOneOf(const QString& field, const QString& value, std::initializer_list<const char*> allowed) {
    QStringList names;
    for (const char* a : allowed) {
        if (value == QLatin1String(a)) return;
        names << QLatin1String(a);
    }
    throw DatabaseError(QStringLiteral("%1: expected one of %2, got '%3'")
                            .arg(field, names.join(QStringLiteral(", ")), value)
                            .toStdString());
}

void validatePatient(const Patient& p) {
    if (p.recordNumber.trimmed().isEmpty()) throw DatabaseError("patient record number: expected text, got nothing");
    if (p.familyName.trimmed().isEmpty()) throw DatabaseError("patient family name: expected text, got nothing");
    requireOneOf(QStringLiteral("patient sex"), p.sex, {"female", "male", "other", "unknown"});
    requireOneOf(QStringLiteral("patient affected side"), p.affectedSide, {"left", "right", "both", "none", "unknown"});
    requireOneOf(QStringLiteral("patient dominant side"), p.dominantSide, {"left", "right", "ambidextrous", "unknown"});
    for (const auto& [name, value] : {std::pair{"upper arm length", p.upperArmLengthM},
                                      std::pair{"forearm length", p.forearmLengthM}}) {
        if (value && !(std::isfinite(*value) && *value > 0.05 && *value < 1.0)) {
            throw DatabaseError(QStringLiteral("patient %1: expected 0.05..1.0 m, got %2 m")
                                    .arg(QLatin1String(name))
                                    .arg(*value)
                                    .toStdString());
        }
    }
    if (p.dateOfBirth.isValid() && p.onsetDate.isValid() && p.onsetDate < p.dateOfBirth) {
        throw DatabaseError("patient onset date: expected a date after the date of birth, got an earlier one");
    }
    // Compensation levels: physically possible values only; the workstation's
    // tighter ranges are the editor's (ui/settings/app_settings.h).
    for (const auto& [name, value] : {std::pair{"caution displacement", p.cautionDisplacementM},
                                      std::pair{"alert displacement", p.alertDisplacementM}}) {
        if (value && !(std::isfinite(*value) && *value > 0.0 && *value <= 0.5)) {
            throw DatabaseError(QStringLiteral("patient %1: expected more than 0 and at most 0.5 m, got %2 m")
                                    .arg(QLatin1String(name))
                                    .arg(*value)
                                    .toStdString());
        }
    }
    if (p.cautionDisplacementM && p.alertDisplacementM && !(*p.alertDisplacementM > *p.cautionDisplacementM)) {
        throw DatabaseError(QStringLiteral("patient alert displacement: expected more than the caution level "
                                           "(%1 m), got %2 m")
                                .arg(*p.cautionDisplacementM)
                                .arg(*p.alertDisplacementM)
                                .toStdString());
    }
    if (p.alertFraction && !(std::isfinite(*p.alertFraction) && *p.alertFraction > 0.0 && *p.alertFraction <= 1.0)) {
        throw DatabaseError(QStringLiteral("patient alert fraction: expected more than 0 and at most 1, got %1")
                                .arg(*p.alertFraction)
                                .toStdString());
    }
}

bool sameLevels(const Patient& a, const Patient& b) {
    return a.cautionDisplacementM == b.cautionDisplacementM && a.alertDisplacementM == b.alertDisplacementM &&
           a.alertFraction == b.alertFraction;
}

QString searchKeyOf(const Patient& p) {
    return normaliseForSearch(p.recordNumber + QLatin1Char(' ') + p.familyName + QLatin1Char(' ') + p.givenName);
}

/// A LIKE pattern matching `word` anywhere; % _ and \ in the word are literal.
QString containsPattern(const QString& word) {
    QString escaped;
    for (const QChar c : word) {
        if (c == QLatin1Char('%') || c == QLatin1Char('_') || c == QLatin1Char('\\')) escaped += QLatin1Char('\\');
        escaped += c;
    }
    return QLatin1Char('%') + escaped + QLatin1Char('%');
}

const QString kPatientColumns = QStringLiteral(
    "SELECT id, record_number, family_name, given_name, date_of_birth, sex, affected_side, dominant_side, "
    "diagnosis, onset_date, notes, upper_arm_length_m, forearm_length_m, active, caution_displacement_m, "
    "alert_displacement_m, alert_fraction FROM patients ");

Patient readPatient(const QSqlQuery& q) {
    Patient p;
    p.id = q.value(0).toLongLong();
    p.recordNumber = q.value(1).toString();
    p.familyName = q.value(2).toString();
    p.givenName = q.value(3).toString();
    p.dateOfBirth = dateFromColumn(q.value(4));
    p.sex = q.value(5).toString();
    p.affectedSide = q.value(6).toString();
    p.dominantSide = q.value(7).toString();
    p.diagnosis = q.value(8).toString();
    p.onsetDate = dateFromColumn(q.value(9));
    p.notes = q.value(10).toString();
    p.upperArmLengthM = optDouble(q.value(11));
    p.forearmLengthM = optDouble(q.value(12));
    p.active = q.value(13).toInt() != 0;
    p.cautionDisplacementM = optDouble(q.value(14));
    p.alertDisplacementM = optDouble(q.value(15));
    p.alertFraction = optDouble(q.value(16));
    return p;
}

std::optional<Patient> loadPatient(const Database& db, qint64 id) {
    QSqlQuery q = db.exec(kPatientColumns + QStringLiteral("WHERE id = ?"), {id});
    if (!q.next()) return std::nullopt;
    return readPatient(q);
}

std::vector<JointRange> loadRom(const Database& db, qint64 trialId, std::optional<int> movement) {
    QSqlQuery q = movement ? db.exec(QStringLiteral("SELECT joint, min_rad, max_rad, range_rad FROM joint_rom "
                                                    "WHERE trial_id = ? AND movement_index = ? ORDER BY id"),
                                     {trialId, *movement})
                           : db.exec(QStringLiteral("SELECT joint, min_rad, max_rad, range_rad FROM joint_rom "
                                                    "WHERE trial_id = ? AND movement_index IS NULL ORDER BY id"),
                                     {trialId});
    std::vector<JointRange> out;
    while (q.next()) {
        const auto joint = jointFromName(q.value(0).toString());
        if (!joint) continue;
        out.push_back({*joint, q.value(1).toDouble(), q.value(2).toDouble(), q.value(3).toDouble()});
    }
    return out;
}

std::optional<TrialResults> loadResults(const Database& db, qint64 trialId) {
    TrialResults r;
    {
        QSqlQuery q = db.exec(QStringLiteral("SELECT movements_detected, max_shoulder_displacement_m, source "
                                             "FROM trial_results WHERE trial_id = ?"),
                              {trialId});
        if (!q.next()) return std::nullopt;
        r.movementsDetected = q.value(0).toInt();
        r.maxShoulderDisplacementM = optDouble(q.value(1));
        r.source = q.value(2).toString();
    }
    r.rom = loadRom(db, trialId, std::nullopt);
    {
        QSqlQuery q = db.exec(QStringLiteral("SELECT movement_index, t_start_s, t_end_s, target_index, "
                                             "max_shoulder_displacement_m FROM movements WHERE trial_id = ? "
                                             "ORDER BY movement_index"),
                              {trialId});
        while (q.next()) {
            MovementResult m;
            m.index = q.value(0).toInt();
            m.tStartS = optDouble(q.value(1));
            m.tEndS = optDouble(q.value(2));
            m.targetIndex = optInt(q.value(3));
            m.maxShoulderDisplacementM = optDouble(q.value(4));
            r.movements.push_back(std::move(m));
        }
    }
    for (MovementResult& m : r.movements) m.rom = loadRom(db, trialId, m.index);
    {
        QSqlQuery q = db.exec(QStringLiteral("SELECT t_start_s, t_end_s, peak_displacement_m, movement_index "
                                             "FROM compensation_events WHERE trial_id = ? ORDER BY t_start_s, id"),
                              {trialId});
        while (q.next()) {
            r.compensationEvents.push_back(
                {q.value(0).toDouble(), q.value(1).toDouble(), q.value(2).toDouble(), optInt(q.value(3))});
        }
    }
    return r;
}

QJsonArray romJson(const std::vector<JointRange>& rom) {
    QJsonArray a;
    for (const JointRange& j : rom) {
        a.append(QJsonObject{{QStringLiteral("joint"), jointName(j.joint)},
                             {QStringLiteral("min_rad"), j.minRad},
                             {QStringLiteral("max_rad"), j.maxRad},
                             {QStringLiteral("range_rad"), j.rangeRad}});
    }
    return a;
}

QJsonObject resultsJson(const TrialResults& r) {
    QJsonArray movements;
    for (const MovementResult& m : r.movements) {
        movements.append(QJsonObject{{QStringLiteral("index"), m.index},
                                     {QStringLiteral("t_start_s"), json(m.tStartS)},
                                     {QStringLiteral("t_end_s"), json(m.tEndS)},
                                     {QStringLiteral("target_index"), json(m.targetIndex)},
                                     {QStringLiteral("max_shoulder_displacement_m"), json(m.maxShoulderDisplacementM)},
                                     {QStringLiteral("rom"), romJson(m.rom)}});
    }
    QJsonArray events;
    for (const CompensationEvent& e : r.compensationEvents) {
        events.append(QJsonObject{{QStringLiteral("t_start_s"), e.tStartS},
                                  {QStringLiteral("t_end_s"), e.tEndS},
                                  {QStringLiteral("peak_displacement_m"), e.peakDisplacementM},
                                  {QStringLiteral("movement_index"), json(e.movementIndex)}});
    }
    return QJsonObject{{QStringLiteral("movements_detected"), r.movementsDetected},
                       {QStringLiteral("max_shoulder_displacement_m"), json(r.maxShoulderDisplacementM)},
                       {QStringLiteral("source"), r.source},
                       {QStringLiteral("rom"), romJson(r.rom)},
                       {QStringLiteral("movements"), movements},
                       {QStringLiteral("compensation_events"), events}};
}

/// Copies the folder tree `from` into `to` (created). @return false on any failure.
bool copyTree(const QString& from, const QString& to) {
    if (!QDir().mkpath(to)) return false;
    QDirIterator it(from, QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot | QDir::Hidden,
                    QDirIterator::Subdirectories);
    const QDir source(from);
    while (it.hasNext()) {
        const QString path = it.next();
        const QString target = QDir(to).filePath(source.relativeFilePath(path));
        if (it.fileInfo().isDir()) {
            if (!QDir().mkpath(target)) return false;
        } else if (!QFile::copy(path, target)) {
            return false;
        }
    }
    return true;
}

}  // namespace

Repository::Repository(const Database& db, Actor actor) : m_db(db), m_actor(std::move(actor)) {}

void Repository::requireAdministrator(const QString& what) const {
    if (!m_actor.isAdministrator()) {
        throw PermissionError(
            QStringLiteral("%1 needs an administrator, got %2 (%3)").arg(what, m_actor.name, roleName(m_actor.role)).toStdString());
    }
}

void Repository::audit(const QString& action, const QString& entity, std::optional<qint64> entityId,
                       std::optional<qint64> patientId, const QString& details) {
    writeAudit(m_db, m_actor, action, entity, entityId, patientId, details);
}

// --- patients ------------------------------------------------------------------------

qint64 Repository::addPatient(const Patient& p) {
    validatePatient(p);
    Transaction tx(m_db);
    if (m_db.scalar(QStringLiteral("SELECT COUNT(*) FROM patients WHERE record_number = ?"), {p.recordNumber}).toInt() >
        0) {
        throw DatabaseError(
            QStringLiteral("a patient with record number '%1' already exists").arg(p.recordNumber).toStdString());
    }
    const QString now = nowUtcText();
    const qint64 id = m_db.insert(
        QStringLiteral("INSERT INTO patients (record_number, family_name, given_name, date_of_birth, sex, "
                       "affected_side, dominant_side, diagnosis, onset_date, notes, upper_arm_length_m, "
                       "forearm_length_m, created_at, updated_at, search_key, active, caution_displacement_m, "
                       "alert_displacement_m, alert_fraction) "
                       "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING id"),
        {p.recordNumber, p.familyName, p.givenName, dateValue(p.dateOfBirth), p.sex, p.affectedSide, p.dominantSide,
         p.diagnosis, dateValue(p.onsetDate), p.notes, nullable(p.upperArmLengthM), nullable(p.forearmLengthM), now,
         now, searchKeyOf(p), p.active ? 1 : 0, nullable(p.cautionDisplacementM), nullable(p.alertDisplacementM),
         nullable(p.alertFraction)});
    audit(QStringLiteral("create"), QStringLiteral("patient"), id, id);
    tx.commit();
    return id;
}

Patient Repository::patient(qint64 id) {
    auto p = loadPatient(m_db, id);
    if (!p) throw NotFoundError(QStringLiteral("no patient with id %1").arg(id).toStdString());
    audit(QStringLiteral("read"), QStringLiteral("patient"), id, id);
    return *p;
}

std::optional<Patient> Repository::findPatientByRecordNumber(const QString& recordNumber) {
    std::optional<Patient> p;
    {
        QSqlQuery q = m_db.exec(kPatientColumns + QStringLiteral("WHERE record_number = ?"), {recordNumber});
        if (q.next()) p = readPatient(q);
    }
    if (p) audit(QStringLiteral("read"), QStringLiteral("patient"), p->id, p->id);
    return p;
}

void Repository::updatePatient(const Patient& p) {
    validatePatient(p);
    Transaction tx(m_db);
    const auto before = loadPatient(m_db, p.id);
    if (!before) throw NotFoundError(QStringLiteral("no patient with id %1").arg(p.id).toStdString());
    const QSqlQuery q = m_db.exec(
        QStringLiteral("UPDATE patients SET record_number = ?, family_name = ?, given_name = ?, date_of_birth = ?, "
                       "sex = ?, affected_side = ?, dominant_side = ?, diagnosis = ?, onset_date = ?, notes = ?, "
                       "upper_arm_length_m = ?, forearm_length_m = ?, updated_at = ?, search_key = ?, "
                       "caution_displacement_m = ?, alert_displacement_m = ?, alert_fraction = ? WHERE id = ?"),
        {p.recordNumber, p.familyName, p.givenName, dateValue(p.dateOfBirth), p.sex, p.affectedSide, p.dominantSide,
         p.diagnosis, dateValue(p.onsetDate), p.notes, nullable(p.upperArmLengthM), nullable(p.forearmLengthM),
         nowUtcText(), searchKeyOf(p), nullable(p.cautionDisplacementM), nullable(p.alertDisplacementM),
         nullable(p.alertFraction), p.id});
    if (q.numRowsAffected() != 1) throw NotFoundError(QStringLiteral("no patient with id %1").arg(p.id).toStdString());
    // The levels change what alerts the therapist: the log says when they did
    // (names of fields only, never values of the record).
    audit(QStringLiteral("update"), QStringLiteral("patient"), p.id, p.id,
          sameLevels(*before, p) ? QString() : QStringLiteral("compensation levels"));
    tx.commit();
}

std::vector<PatientSummary> Repository::searchPatients(const PatientFilter& filter) {
    QString sql = QStringLiteral(
        "SELECT id, record_number, family_name, given_name, date_of_birth, affected_side, diagnosis, active "
        "FROM patients WHERE 1 = 1");
    std::vector<QVariant> params;
    const QStringList words = normaliseForSearch(filter.text).split(QLatin1Char(' '), Qt::SkipEmptyParts);
    for (const QString& w : words) {
        sql += QStringLiteral(" AND search_key LIKE ? ESCAPE '\\'");
        params.emplace_back(containsPattern(w));
    }
    if (!filter.affectedSide.isEmpty()) {
        sql += QStringLiteral(" AND affected_side = ?");
        params.emplace_back(filter.affectedSide);
    }
    if (filter.active) {
        sql += QStringLiteral(" AND active = ?");
        params.emplace_back(*filter.active ? 1 : 0);
    }
    sql += QStringLiteral(" ORDER BY family_name, given_name, id LIMIT ?");
    params.emplace_back(std::max(0, filter.limit));
    std::vector<PatientSummary> out;
    {
        QSqlQuery q = m_db.exec(sql, params);
        while (q.next()) {
            out.push_back({q.value(0).toLongLong(), q.value(1).toString(), q.value(2).toString(),
                           q.value(3).toString(), dateFromColumn(q.value(4)), q.value(5).toString(),
                           q.value(6).toString(), q.value(7).toInt() != 0});
        }
    }
    // The search words may be names: the log records only how many rows were shown.
    audit(QStringLiteral("list"), QStringLiteral("patient"), std::nullopt, std::nullopt,
          QStringLiteral("%1 rows").arg(out.size()));
    return out;
}

bool Repository::setPatientActive(qint64 id, bool active) {
    Transaction tx(m_db);
    const auto p = loadPatient(m_db, id);
    if (!p) throw NotFoundError(QStringLiteral("no patient with id %1").arg(id).toStdString());
    if (p->active == active) {
        tx.commit();  // nothing written; an enclosing transaction stays committable
        return false;
    }
    m_db.exec(QStringLiteral("UPDATE patients SET active = ?, updated_at = ? WHERE id = ?"),
              {active ? 1 : 0, nowUtcText(), id});
    audit(active ? QStringLiteral("reactivate") : QStringLiteral("deactivate"), QStringLiteral("patient"), id, id);
    tx.commit();
    return true;
}

// --- sessions and trials ---------------------------------------------------------------

qint64 Repository::addSession(const Session& s) {
    requireOneOf(QStringLiteral("session arm side"), s.armSide, {"left", "right", "unknown"});
    if (!s.startedAt.isValid()) throw DatabaseError("session start: expected a date and time, got none");
    Transaction tx(m_db);
    if (!loadPatient(m_db, s.patientId)) {
        throw NotFoundError(QStringLiteral("no patient with id %1").arg(s.patientId).toStdString());
    }
    const qint64 id = m_db.insert(
        QStringLiteral("INSERT INTO sessions (patient_id, therapist_id, started_at, session_date, arm_side, "
                       "recording_folder, notes, created_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?) RETURNING id"),
        {s.patientId, nullable(s.therapistId), timestampText(s.startedAt),
         s.startedAt.toUTC().date().toString(Qt::ISODate), s.armSide, textOrNull(s.recordingFolder), s.notes,
         nowUtcText()});
    for (const SessionDevice& d : s.devices) {
        m_db.exec(QStringLiteral("INSERT INTO session_devices (session_id, sensor_id, role, description) "
                                 "VALUES (?, ?, ?, ?)"),
                  {id, nullable(d.sensorId), d.role, d.description});
    }
    audit(QStringLiteral("create"), QStringLiteral("session"), id, s.patientId);
    tx.commit();
    return id;
}

qint64 Repository::addTrial(const Trial& t) {
    Transaction tx(m_db);
    const QVariant patientId = m_db.scalar(QStringLiteral("SELECT patient_id FROM sessions WHERE id = ?"), {t.sessionId});
    if (patientId.isNull()) throw NotFoundError(QStringLiteral("no session with id %1").arg(t.sessionId).toStdString());
    const qint64 id = m_db.insert(
        QStringLiteral("INSERT INTO trials (session_id, trial_index, trunk_restraint, exercise_kind, "
                       "planned_movements, status) VALUES (?, ?, ?, ?, ?, ?) RETURNING id"),
        {t.sessionId, t.trialIndex, t.trunkRestraint ? 1 : 0, t.exerciseKind, nullable(t.plannedMovements),
         t.status});
    audit(QStringLiteral("create"), QStringLiteral("trial"), id, patientId.toLongLong());
    tx.commit();
    return id;
}

std::vector<Trial> Repository::sessionTrials(qint64 sessionId) {
    const QVariant patientId = m_db.scalar(QStringLiteral("SELECT patient_id FROM sessions WHERE id = ?"), {sessionId});
    if (patientId.isNull()) throw NotFoundError(QStringLiteral("no session with id %1").arg(sessionId).toStdString());
    std::vector<Trial> out;
    QSqlQuery q = m_db.exec(QStringLiteral("SELECT id, trial_index, trunk_restraint, exercise_kind, planned_movements, "
                                           "status FROM trials WHERE session_id = ? ORDER BY trial_index"),
                            {sessionId});
    while (q.next()) {
        Trial t;
        t.id = q.value(0).toLongLong();
        t.sessionId = sessionId;
        t.trialIndex = q.value(1).toInt();
        t.trunkRestraint = q.value(2).toInt() != 0;
        t.exerciseKind = q.value(3).toString();
        t.plannedMovements = optInt(q.value(4));
        t.status = q.value(5).toString();
        out.push_back(t);
    }
    audit(QStringLiteral("read"), QStringLiteral("session"), sessionId, patientId.toLongLong());
    return out;
}

std::optional<qint64> Repository::findSessionByFolder(const QString& folder) {
    return optId(m_db.scalar(QStringLiteral("SELECT id FROM sessions WHERE recording_folder = ?"), {folder}));
}

std::vector<SessionSummary> Repository::sessionHistory(qint64 patientId) {
    std::vector<SessionSummary> out;
    {
        QSqlQuery q = m_db.exec(
            // One pass with joins (not a subquery per column and session): the
            // history of a patient with hundreds of sessions stays a few ms.
            QStringLiteral(
                "SELECT s.id, s.started_at, COALESCE(u.display_name, ''), s.arm_side, "
                "COALESCE(s.recording_folder, ''), COUNT(t.id), COALESCE(SUM(r.movements_detected), 0), "
                "COALESCE(MAX(t.trunk_restraint), 0), MAX(r.max_shoulder_displacement_m), COALESCE(SUM(ce.n), 0) "
                "FROM sessions s "
                "LEFT JOIN users u ON u.id = s.therapist_id "
                "LEFT JOIN trials t ON t.session_id = s.id "
                "LEFT JOIN trial_results r ON r.trial_id = t.id "
                "LEFT JOIN (SELECT c.trial_id, COUNT(*) AS n FROM compensation_events c "
                "  JOIN trials t2 ON t2.id = c.trial_id JOIN sessions s2 ON s2.id = t2.session_id "
                "  WHERE s2.patient_id = ? GROUP BY c.trial_id) ce ON ce.trial_id = t.id "
                "WHERE s.patient_id = ? "
                "GROUP BY s.id, s.started_at, u.display_name, s.arm_side, s.recording_folder "
                "ORDER BY s.started_at DESC, s.id DESC"),
            {patientId, patientId});
        while (q.next()) {
            SessionSummary s;
            s.id = q.value(0).toLongLong();
            s.startedAt = timestampFromColumn(q.value(1));
            s.therapist = q.value(2).toString();
            s.armSide = q.value(3).toString();
            s.recordingFolder = q.value(4).toString();
            s.trials = q.value(5).toInt();
            s.movements = q.value(6).toInt();
            s.anyTrunkRestraint = q.value(7).toInt() != 0;
            s.maxShoulderDisplacementM = optDouble(q.value(8));
            s.compensationEvents = q.value(9).toInt();
            out.push_back(std::move(s));
        }
    }
    audit(QStringLiteral("read"), QStringLiteral("session_history"), std::nullopt, patientId,
          QStringLiteral("%1 sessions").arg(out.size()));
    return out;
}

std::vector<RomPoint> Repository::romHistory(qint64 patientId, Joint joint) {
    std::vector<RomPoint> out;
    {
        QSqlQuery q = m_db.exec(
            QStringLiteral("SELECT s.id, t.id, s.started_at, t.trunk_restraint, j.min_rad, j.max_rad, j.range_rad "
                           "FROM sessions s JOIN trials t ON t.session_id = s.id "
                           "JOIN joint_rom j ON j.trial_id = t.id "
                           "WHERE s.patient_id = ? AND j.joint = ? AND j.movement_index IS NULL "
                           "ORDER BY s.started_at, s.id, t.trial_index"),
            {patientId, jointName(joint)});
        while (q.next()) {
            out.push_back({q.value(0).toLongLong(), q.value(1).toLongLong(), timestampFromColumn(q.value(2)),
                           q.value(3).toInt() != 0, q.value(4).toDouble(), q.value(5).toDouble(),
                           q.value(6).toDouble()});
        }
    }
    audit(QStringLiteral("read"), QStringLiteral("rom_history"), std::nullopt, patientId, jointName(joint));
    return out;
}

qint64 Repository::patientOfTrial(qint64 trialId) {
    const QVariant v = m_db.scalar(
        QStringLiteral("SELECT s.patient_id FROM trials t JOIN sessions s ON s.id = t.session_id WHERE t.id = ?"),
        {trialId});
    if (v.isNull()) throw NotFoundError(QStringLiteral("no trial with id %1").arg(trialId).toStdString());
    return v.toLongLong();
}

void Repository::storeTrialResults(qint64 trialId, const TrialResults& r) {
    validateTrialResults(r, QStringLiteral("results of trial %1").arg(trialId));
    Transaction tx(m_db);
    const qint64 patientId = patientOfTrial(trialId);
    for (const char* table : {"joint_rom", "movements", "compensation_events", "trial_results"}) {
        m_db.exec(QStringLiteral("DELETE FROM %1 WHERE trial_id = ?").arg(QLatin1String(table)), {trialId});
    }
    m_db.exec(QStringLiteral("INSERT INTO trial_results (trial_id, movements_detected, max_shoulder_displacement_m, "
                             "source, imported_at) VALUES (?, ?, ?, ?, ?)"),
              {trialId, r.movementsDetected, nullable(r.maxShoulderDisplacementM), r.source, nowUtcText()});
    const QString romSql = QStringLiteral(
        "INSERT INTO joint_rom (trial_id, movement_index, joint, min_rad, max_rad, range_rad) VALUES (?, ?, ?, ?, ?, ?)");
    for (const JointRange& j : r.rom) {
        m_db.exec(romSql, {trialId, QVariant(QMetaType::fromType<int>()), jointName(j.joint), j.minRad, j.maxRad,
                           j.rangeRad});
    }
    for (const MovementResult& m : r.movements) {
        m_db.exec(QStringLiteral("INSERT INTO movements (trial_id, movement_index, t_start_s, t_end_s, target_index, "
                                 "max_shoulder_displacement_m) VALUES (?, ?, ?, ?, ?, ?)"),
                  {trialId, m.index, nullable(m.tStartS), nullable(m.tEndS), nullable(m.targetIndex),
                   nullable(m.maxShoulderDisplacementM)});
        for (const JointRange& j : m.rom) {
            m_db.exec(romSql, {trialId, m.index, jointName(j.joint), j.minRad, j.maxRad, j.rangeRad});
        }
    }
    for (const CompensationEvent& e : r.compensationEvents) {
        m_db.exec(QStringLiteral("INSERT INTO compensation_events (trial_id, movement_index, t_start_s, t_end_s, "
                                 "peak_displacement_m) VALUES (?, ?, ?, ?, ?)"),
                  {trialId, nullable(e.movementIndex), e.tStartS, e.tEndS, e.peakDisplacementM});
    }
    audit(QStringLiteral("update"), QStringLiteral("results"), trialId, patientId, r.source);
    tx.commit();
}

TrialResults Repository::trialResults(qint64 trialId) {
    const qint64 patientId = patientOfTrial(trialId);
    auto r = loadResults(m_db, trialId);
    if (!r) throw NotFoundError(QStringLiteral("trial %1 has no results").arg(trialId).toStdString());
    audit(QStringLiteral("read"), QStringLiteral("results"), trialId, patientId);
    return *r;
}

// --- clinical scores ------------------------------------------------------------------------

qint64 Repository::addFuglMeyer(const FuglMeyerScore& s) {
    if (s.motorScore < 0 || s.motorScore > 66) {
        throw DatabaseError(
            QStringLiteral("Fugl-Meyer UE motor score: expected 0..66, got %1").arg(s.motorScore).toStdString());
    }
    if (!s.assessedOn.isValid()) throw DatabaseError("Fugl-Meyer assessment date: expected a date, got none");
    Transaction tx(m_db);
    if (!loadPatient(m_db, s.patientId)) {
        throw NotFoundError(QStringLiteral("no patient with id %1").arg(s.patientId).toStdString());
    }
    const qint64 id = m_db.insert(
        QStringLiteral("INSERT INTO fugl_meyer_ue (patient_id, assessed_on, motor_score, assessor_id, notes) "
                       "VALUES (?, ?, ?, ?, ?) RETURNING id"),
        {s.patientId, dateValue(s.assessedOn), s.motorScore, nullable(s.assessorId), s.notes});
    audit(QStringLiteral("create"), QStringLiteral("fugl_meyer"), id, s.patientId);
    tx.commit();
    return id;
}

std::vector<FuglMeyerScore> Repository::fuglMeyerHistory(qint64 patientId) {
    std::vector<FuglMeyerScore> out;
    {
        QSqlQuery q = m_db.exec(QStringLiteral("SELECT id, assessed_on, motor_score, assessor_id, notes "
                                               "FROM fugl_meyer_ue WHERE patient_id = ? ORDER BY assessed_on"),
                                {patientId});
        while (q.next()) {
            out.push_back({q.value(0).toLongLong(), patientId, dateFromColumn(q.value(1)), q.value(2).toInt(),
                           optId(q.value(3)), q.value(4).toString()});
        }
    }
    audit(QStringLiteral("read"), QStringLiteral("fugl_meyer"), std::nullopt, patientId);
    return out;
}

// --- privacy ----------------------------------------------------------------------------------

QJsonObject Repository::exportPatientJson(qint64 patientId) {
    requireAdministrator(QStringLiteral("exporting a patient"));
    const auto p = loadPatient(m_db, patientId);
    if (!p) throw NotFoundError(QStringLiteral("no patient with id %1").arg(patientId).toStdString());
    const QJsonObject patientJson{{QStringLiteral("id"), p->id},
                                  {QStringLiteral("record_number"), p->recordNumber},
                                  {QStringLiteral("family_name"), p->familyName},
                                  {QStringLiteral("given_name"), p->givenName},
                                  {QStringLiteral("date_of_birth"), json(p->dateOfBirth)},
                                  {QStringLiteral("sex"), p->sex},
                                  {QStringLiteral("affected_side"), p->affectedSide},
                                  {QStringLiteral("dominant_side"), p->dominantSide},
                                  {QStringLiteral("diagnosis"), p->diagnosis},
                                  {QStringLiteral("onset_date"), json(p->onsetDate)},
                                  {QStringLiteral("notes"), p->notes},
                                  {QStringLiteral("upper_arm_length_m"), json(p->upperArmLengthM)},
                                  {QStringLiteral("forearm_length_m"), json(p->forearmLengthM)},
                                  {QStringLiteral("active"), p->active},
                                  {QStringLiteral("caution_displacement_m"), json(p->cautionDisplacementM)},
                                  {QStringLiteral("alert_displacement_m"), json(p->alertDisplacementM)},
                                  {QStringLiteral("alert_fraction"), json(p->alertFraction)}};
    struct SessionRow {
        QJsonObject json;
        qint64 id;
    };
    std::vector<SessionRow> sessions;
    {
        QSqlQuery q = m_db.exec(
            QStringLiteral("SELECT s.id, s.started_at, s.session_date, s.arm_side, s.recording_folder, s.notes, "
                           "s.therapist_id, u.username, u.display_name FROM sessions s "
                           "LEFT JOIN users u ON u.id = s.therapist_id WHERE s.patient_id = ? ORDER BY s.started_at, s.id"),
            {patientId});
        while (q.next()) {
            sessions.push_back(
                {QJsonObject{{QStringLiteral("id"), q.value(0).toLongLong()},
                             {QStringLiteral("started_at"), json(timestampFromColumn(q.value(1)))},
                             {QStringLiteral("date"), json(dateFromColumn(q.value(2)))},
                             {QStringLiteral("arm_side"), q.value(3).toString()},
                             {QStringLiteral("recording_folder"),
                              q.value(4).isNull() ? QJsonValue() : QJsonValue(q.value(4).toString())},
                             {QStringLiteral("notes"), q.value(5).toString()},
                             {QStringLiteral("therapist_id"), json(optId(q.value(6)))},
                             {QStringLiteral("therapist_username"), q.value(7).toString()},
                             {QStringLiteral("therapist_name"), q.value(8).toString()}},
                 q.value(0).toLongLong()});
        }
    }
    QJsonArray sessionsJson;
    for (SessionRow& s : sessions) {
        QJsonArray devices;
        {
            QSqlQuery q = m_db.exec(QStringLiteral("SELECT d.role, d.description, d.sensor_id, x.kind, x.serial "
                                                   "FROM session_devices d LEFT JOIN sensors x ON x.id = d.sensor_id "
                                                   "WHERE d.session_id = ? ORDER BY d.id"),
                                    {s.id});
            while (q.next()) {
                devices.append(QJsonObject{{QStringLiteral("role"), q.value(0).toString()},
                                           {QStringLiteral("description"), q.value(1).toString()},
                                           {QStringLiteral("sensor_id"), json(optId(q.value(2)))},
                                           {QStringLiteral("sensor_kind"), q.value(3).toString()},
                                           {QStringLiteral("sensor_serial"), q.value(4).toString()}});
            }
        }
        std::vector<std::pair<qint64, QJsonObject>> trials;
        {
            QSqlQuery q = m_db.exec(QStringLiteral("SELECT id, trial_index, trunk_restraint, exercise_kind, "
                                                   "planned_movements, status FROM trials WHERE session_id = ? "
                                                   "ORDER BY trial_index"),
                                    {s.id});
            while (q.next()) {
                trials.emplace_back(q.value(0).toLongLong(),
                                    QJsonObject{{QStringLiteral("id"), q.value(0).toLongLong()},
                                                {QStringLiteral("trial_index"), q.value(1).toInt()},
                                                {QStringLiteral("trunk_restraint"), q.value(2).toInt() != 0},
                                                {QStringLiteral("exercise_kind"), q.value(3).toString()},
                                                {QStringLiteral("planned_movements"), json(optInt(q.value(4)))},
                                                {QStringLiteral("status"), q.value(5).toString()}});
            }
        }
        QJsonArray trialsJson;
        for (auto& [trialId, t] : trials) {
            const auto r = loadResults(m_db, trialId);
            t.insert(QStringLiteral("results"), r ? QJsonValue(resultsJson(*r)) : QJsonValue());
            trialsJson.append(t);
        }
        s.json.insert(QStringLiteral("devices"), devices);
        s.json.insert(QStringLiteral("trials"), trialsJson);
        sessionsJson.append(s.json);
    }
    QJsonArray scores;
    {
        QSqlQuery q = m_db.exec(QStringLiteral("SELECT assessed_on, motor_score, assessor_id, notes FROM fugl_meyer_ue "
                                               "WHERE patient_id = ? ORDER BY assessed_on"),
                                {patientId});
        while (q.next()) {
            scores.append(QJsonObject{{QStringLiteral("assessed_on"), json(dateFromColumn(q.value(0)))},
                                      {QStringLiteral("motor_score"), q.value(1).toInt()},
                                      {QStringLiteral("assessor_id"), json(optId(q.value(2)))},
                                      {QStringLiteral("notes"), q.value(3).toString()}});
        }
    }
    QJsonArray auditJson;
    for (const AuditEntry& e : readAudit(m_db, patientId)) {
        auditJson.append(QJsonObject{{QStringLiteral("at"), json(e.at)},
                                     {QStringLiteral("actor"), e.actor},
                                     {QStringLiteral("action"), e.action},
                                     {QStringLiteral("entity"), e.entity},
                                     {QStringLiteral("entity_id"), json(e.entityId)},
                                     {QStringLiteral("details"), e.details}});
    }
    audit(QStringLiteral("export"), QStringLiteral("patient"), patientId, patientId,
          QStringLiteral("%1 sessions").arg(sessions.size()));
    return QJsonObject{{QStringLiteral("format"), QStringLiteral("armrehab-patient-export")},
                       {QStringLiteral("version"), 1},
                       {QStringLiteral("exported_at"), nowUtcText()},
                       {QStringLiteral("exported_by"), m_actor.name},
                       {QStringLiteral("schema_version"), schemaVersion(m_db)},
                       {QStringLiteral("patient"), patientJson},
                       {QStringLiteral("sessions"), sessionsJson},
                       {QStringLiteral("fugl_meyer_ue"), scores},
                       {QStringLiteral("audit_log"), auditJson}};
}

ExportReport Repository::exportPatient(qint64 patientId, const QString& outDir) {
    requireAdministrator(QStringLiteral("exporting a patient"));
    QDir out(outDir);
    if (out.exists() && !out.isEmpty()) {
        throw DatabaseError(
            QStringLiteral("export folder %1: expected an empty or new folder, got one with files").arg(outDir).toStdString());
    }
    if (!QDir().mkpath(outDir)) {
        throw DatabaseError(QStringLiteral("cannot create the export folder %1").arg(outDir).toStdString());
    }
    QFile::setPermissions(outDir, QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
    const QJsonObject doc = exportPatientJson(patientId);
    ExportReport report;
    report.jsonFile = out.absoluteFilePath(QStringLiteral("patient.json"));
    QFile file(report.jsonFile);
    if (!file.open(QIODevice::WriteOnly) || file.write(QJsonDocument(doc).toJson(QJsonDocument::Indented)) < 0) {
        throw DatabaseError(QStringLiteral("cannot write %1: %2").arg(report.jsonFile, file.errorString()).toStdString());
    }
    file.close();
    QFile::setPermissions(report.jsonFile, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
    for (const QJsonValue& s : doc.value(QStringLiteral("sessions")).toArray()) {
        const QString folder = s.toObject().value(QStringLiteral("recording_folder")).toString();
        if (folder.isEmpty()) continue;
        if (!QFileInfo(folder).isDir()) {
            report.missingRecordings << folder;
            continue;
        }
        const QString target = out.absoluteFilePath(
            QStringLiteral("recordings/session-%1").arg(s.toObject().value(QStringLiteral("id")).toInteger()));
        if (!copyTree(folder, target)) {
            throw DatabaseError(QStringLiteral("cannot copy the recording %1 to %2").arg(folder, target).toStdString());
        }
        report.copiedRecordings << target;
    }
    return report;
}

EraseReport Repository::erasePatient(qint64 patientId, bool deleteRecordings) {
    requireAdministrator(QStringLiteral("erasing a patient"));
    EraseReport report;
    QStringList folders;
    {
        Transaction tx(m_db);
        if (!loadPatient(m_db, patientId)) {
            throw NotFoundError(QStringLiteral("no patient with id %1").arg(patientId).toStdString());
        }
        {
            QSqlQuery q = m_db.exec(
                QStringLiteral("SELECT recording_folder FROM sessions WHERE patient_id = ? AND recording_folder IS NOT NULL"),
                {patientId});
            while (q.next()) folders << q.value(0).toString();
        }
        report.sessionsDeleted =
            m_db.scalar(QStringLiteral("SELECT COUNT(*) FROM sessions WHERE patient_id = ?"), {patientId}).toInt();
        // Children first, explicitly, rather than trusting every older
        // database to have been created with ON DELETE CASCADE.
        const QString trialsOf = QStringLiteral(
            "trial_id IN (SELECT t.id FROM trials t JOIN sessions s ON s.id = t.session_id WHERE s.patient_id = ?)");
        for (const char* table : {"joint_rom", "movements", "compensation_events", "trial_results"}) {
            m_db.exec(QStringLiteral("DELETE FROM %1 WHERE %2").arg(QLatin1String(table), trialsOf), {patientId});
        }
        m_db.exec(QStringLiteral("DELETE FROM trials WHERE session_id IN (SELECT id FROM sessions WHERE patient_id = ?)"),
                  {patientId});
        m_db.exec(QStringLiteral("DELETE FROM session_devices WHERE session_id IN "
                                 "(SELECT id FROM sessions WHERE patient_id = ?)"),
                  {patientId});
        m_db.exec(QStringLiteral("DELETE FROM sessions WHERE patient_id = ?"), {patientId});
        m_db.exec(QStringLiteral("DELETE FROM fugl_meyer_ue WHERE patient_id = ?"), {patientId});
        m_db.exec(QStringLiteral("DELETE FROM patients WHERE id = ?"), {patientId});
        audit(QStringLiteral("erase"), QStringLiteral("patient"), patientId, patientId,
              QStringLiteral("%1 sessions, %2 recording folders%3")
                  .arg(report.sessionsDeleted)
                  .arg(folders.size())
                  .arg(deleteRecordings ? QString() : QStringLiteral(" (recordings kept on disk)")));
        tx.commit();
    }
    if (m_db.engine() == Engine::Sqlite) {
        // Move the change out of the WAL into the (securely overwritten) main file.
        (void)m_db.exec(QStringLiteral("PRAGMA wal_checkpoint(TRUNCATE)"));
    }
    if (deleteRecordings) {
        for (const QString& f : folders) {
            QDir dir(f);
            if (!dir.exists()) {
                report.recordingsMissing << f;
            } else if (dir.removeRecursively()) {
                report.recordingsDeleted << f;
            } else {
                throw DatabaseError(QStringLiteral("patient %1 was erased from the database, but the recording "
                                                   "folder %2 could not be deleted; delete it by hand")
                                        .arg(patientId)
                                        .arg(f)
                                        .toStdString());
            }
        }
    }
    return report;
}

std::vector<AuditEntry> Repository::auditTrail(qint64 patientId) {
    requireAdministrator(QStringLiteral("reading the audit log"));
    return readAudit(m_db, patientId);
}

}  // namespace armrehab::db
