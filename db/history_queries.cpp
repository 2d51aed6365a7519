// SPDX-License-Identifier: GPL-3.0-or-later
#include "db/history_queries.h"

#include <QSqlQuery>

namespace armrehab::db {
namespace {

std::optional<int> optInt(const QVariant& v) {
    if (v.isNull()) return std::nullopt;
    return v.toInt();
}

QDate dateFromColumn(const QVariant& v) {
    if (v.isNull()) return {};
    if (v.typeId() == QMetaType::QDate) return v.toDate();
    return QDate::fromString(v.toString().left(10), Qt::ISODate);
}

void auditAs(Repository& repository, const QString& action, const QString& entity, std::optional<qint64> entityId,
             qint64 patientId, const QString& details = {}) {
    writeAudit(repository.database(), repository.actor(), action, entity, entityId, patientId, details);
}

void validateScore(const FuglMeyerScore& s) {
    if (s.motorScore < 0 || s.motorScore > 66) {
        throw DatabaseError(
            QStringLiteral("Fugl-Meyer UE motor score: expected 0..66, got %1").arg(s.motorScore).toStdString());
    }
    if (!s.assessedOn.isValid()) throw DatabaseError("Fugl-Meyer assessment date: expected a date, got none");
}

}  // namespace

std::vector<TrialOverview> trialOverview(Repository& repository, qint64 patientId) {
    std::vector<TrialOverview> out;
    {
        QSqlQuery q = repository.database().exec(
            QStringLiteral("SELECT s.id, t.id, t.trial_index, t.trunk_restraint, t.status, r.movements_detected "
                           "FROM sessions s JOIN trials t ON t.session_id = s.id "
                           "LEFT JOIN trial_results r ON r.trial_id = t.id "
                           "WHERE s.patient_id = ? ORDER BY s.started_at, s.id, t.trial_index"),
            {patientId});
        while (q.next()) {
            out.push_back({q.value(0).toLongLong(), q.value(1).toLongLong(), q.value(2).toInt(),
                           q.value(3).toInt() != 0, q.value(4).toString(), optInt(q.value(5))});
        }
    }
    auditAs(repository, QStringLiteral("read"), QStringLiteral("trial_overview"), std::nullopt, patientId,
            QStringLiteral("%1 trials").arg(out.size()));
    return out;
}

std::vector<CompensationRecord> compensationHistory(Repository& repository, qint64 patientId) {
    std::vector<CompensationRecord> out;
    {
        QSqlQuery q = repository.database().exec(
            QStringLiteral("SELECT s.id, t.id, t.trunk_restraint, c.movement_index, m.target_index, "
                           "c.peak_displacement_m "
                           "FROM sessions s JOIN trials t ON t.session_id = s.id "
                           "JOIN compensation_events c ON c.trial_id = t.id "
                           "LEFT JOIN movements m ON m.trial_id = t.id AND m.movement_index = c.movement_index "
                           "WHERE s.patient_id = ? ORDER BY s.started_at, s.id, t.trial_index, c.t_start_s"),
            {patientId});
        while (q.next()) {
            out.push_back({q.value(0).toLongLong(), q.value(1).toLongLong(), q.value(2).toInt() != 0,
                           optInt(q.value(3)), optInt(q.value(4)), q.value(5).toDouble()});
        }
    }
    auditAs(repository, QStringLiteral("read"), QStringLiteral("compensation_history"), std::nullopt, patientId,
            QStringLiteral("%1 events").arg(out.size()));
    return out;
}

FuglMeyerScore fuglMeyerScore(Repository& repository, qint64 scoreId) {
    QSqlQuery q = repository.database().exec(
        QStringLiteral("SELECT patient_id, assessed_on, motor_score, assessor_id, notes FROM fugl_meyer_ue WHERE id = ?"),
        {scoreId});
    if (!q.next()) throw NotFoundError(QStringLiteral("no Fugl-Meyer score with id %1").arg(scoreId).toStdString());
    FuglMeyerScore s;
    s.id = scoreId;
    s.patientId = q.value(0).toLongLong();
    s.assessedOn = dateFromColumn(q.value(1));
    s.motorScore = q.value(2).toInt();
    if (!q.value(3).isNull()) s.assessorId = q.value(3).toLongLong();
    s.notes = q.value(4).toString();
    auditAs(repository, QStringLiteral("read"), QStringLiteral("fugl_meyer"), scoreId, s.patientId);
    return s;
}

void updateFuglMeyer(Repository& repository, const FuglMeyerScore& score) {
    validateScore(score);
    const Database& db = repository.database();
    Transaction tx(db);
    const QVariant patientId = db.scalar(QStringLiteral("SELECT patient_id FROM fugl_meyer_ue WHERE id = ?"), {score.id});
    if (patientId.isNull()) {
        throw NotFoundError(QStringLiteral("no Fugl-Meyer score with id %1").arg(score.id).toStdString());
    }
    const QString day = score.assessedOn.toString(Qt::ISODate);
    if (db.scalar(QStringLiteral("SELECT COUNT(*) FROM fugl_meyer_ue WHERE patient_id = ? AND assessed_on = ? "
                                 "AND id <> ?"),
                  {patientId, day, score.id})
            .toInt() > 0) {
        throw DatabaseError(
            QStringLiteral("Fugl-Meyer assessment date: expected one score per day, %1 already has one").arg(day).toStdString());
    }
    db.exec(QStringLiteral("UPDATE fugl_meyer_ue SET assessed_on = ?, motor_score = ?, notes = ? WHERE id = ?"),
            {day, score.motorScore, score.notes, score.id});
    auditAs(repository, QStringLiteral("update"), QStringLiteral("fugl_meyer"), score.id, patientId.toLongLong());
    tx.commit();
}

void deleteFuglMeyer(Repository& repository, qint64 scoreId) {
    const Database& db = repository.database();
    Transaction tx(db);
    const QVariant patientId = db.scalar(QStringLiteral("SELECT patient_id FROM fugl_meyer_ue WHERE id = ?"), {scoreId});
    if (patientId.isNull()) {
        throw NotFoundError(QStringLiteral("no Fugl-Meyer score with id %1").arg(scoreId).toStdString());
    }
    db.exec(QStringLiteral("DELETE FROM fugl_meyer_ue WHERE id = ?"), {scoreId});
    auditAs(repository, QStringLiteral("delete"), QStringLiteral("fugl_meyer"), scoreId, patientId.toLongLong());
    tx.commit();
}

}  // namespace armrehab::db
