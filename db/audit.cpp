// SPDX-License-Identifier: GPL-3.0-or-later
#include "db/audit.h"

#include <QSqlQuery>

namespace armrehab::db {
namespace {

QVariant optionalId(std::optional<qint64> v) { return v ? QVariant(*v) : QVariant(QMetaType::fromType<qint64>()); }

std::optional<qint64> idOrNull(const QVariant& v) {
    if (v.isNull()) return std::nullopt;
    return v.toLongLong();
}

}  // namespace

QString roleName(Role role) {
    return role == Role::Administrator ? QStringLiteral("administrator") : QStringLiteral("therapist");
}

Role roleFromName(const QString& name) {
    if (name == QLatin1String("administrator")) return Role::Administrator;
    if (name == QLatin1String("therapist")) return Role::Therapist;
    throw DatabaseError(
        QStringLiteral("expected the role therapist or administrator, got '%1'").arg(name).toStdString());
}

Actor Actor::tool(const QString& osUser) {
    Actor a;
    a.name = QStringLiteral("cli:") + osUser;
    a.role = Role::Therapist;
    return a;
}

void writeAudit(const Database& db, const Actor& actor, const QString& action, const QString& entity,
                std::optional<qint64> entityId, std::optional<qint64> patientId, const QString& details) {
    db.exec(QStringLiteral("INSERT INTO audit_log (at, user_id, actor, action, entity, entity_id, patient_id, details) "
                           "VALUES (?, ?, ?, ?, ?, ?, ?, ?)"),
            {nowUtcText(), optionalId(actor.userId), actor.name, action, entity, optionalId(entityId),
             optionalId(patientId), details});
}

std::vector<AuditEntry> readAudit(const Database& db, std::optional<qint64> patientId) {
    const QString columns =
        QStringLiteral("SELECT id, at, user_id, actor, action, entity, entity_id, patient_id, details FROM audit_log ");
    QSqlQuery q = patientId ? db.exec(columns + QStringLiteral("WHERE patient_id = ? ORDER BY id"), {*patientId})
                            : db.exec(columns + QStringLiteral("ORDER BY id"));
    std::vector<AuditEntry> out;
    while (q.next()) {
        AuditEntry e;
        e.id = q.value(0).toLongLong();
        e.at = timestampFromColumn(q.value(1));
        e.userId = idOrNull(q.value(2));
        e.actor = q.value(3).toString();
        e.action = q.value(4).toString();
        e.entity = q.value(5).toString();
        e.entityId = idOrNull(q.value(6));
        e.patientId = idOrNull(q.value(7));
        e.details = q.value(8).toString();
        out.push_back(std::move(e));
    }
    return out;
}

}  // namespace armrehab::db
