// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Who does what: actors, roles and the audit log. Every read and write of a
// patient record is logged with the actor and the UTC time. The log holds ids
// and logins only, never patient names, so it may outlive an erased patient.

#include "db/database.h"

#include <QDateTime>
#include <QString>

#include <optional>
#include <vector>

namespace armrehab::db {

enum class Role { Therapist, Administrator };

/// "therapist" / "administrator" (the stored form).
QString roleName(Role role);
/// @throws DatabaseError "expected therapist or administrator, got ...".
Role roleFromName(const QString& name);

/// The person (or tool) on whose behalf the repository works.
struct Actor {
    std::optional<qint64> userId;  ///< the users row; empty for a tool
    QString name;                  ///< login, or e.g. "cli:alice" for the command line
    Role role = Role::Therapist;

    bool isAdministrator() const { return role == Role::Administrator; }
    /// A command-line tool acting as the operating-system user `osUser`
    /// with therapist rights (no export, no erase).
    static Actor tool(const QString& osUser);
};

/// Thrown when the actor's role does not allow an operation.
class PermissionError : public DatabaseError {
public:
    using DatabaseError::DatabaseError;
};

struct AuditEntry {
    qint64 id = 0;
    QDateTime at;  ///< UTC
    std::optional<qint64> userId;
    QString actor;
    QString action;  ///< read, list, create, update, delete, export, erase, login, login_failed, login_locked
    QString entity;  ///< patient, session, trial, results, fugl_meyer, user
    std::optional<qint64> entityId;
    std::optional<qint64> patientId;
    QString details;
};

/// Appends one entry, stamped now (UTC). Run it inside the transaction of the
/// change it records so that both commit or neither does.
void writeAudit(const Database& db, const Actor& actor, const QString& action, const QString& entity,
                std::optional<qint64> entityId, std::optional<qint64> patientId, const QString& details = {});

/// Entries about one patient (or all when `patientId` is empty), oldest first.
std::vector<AuditEntry> readAudit(const Database& db, std::optional<qint64> patientId);

}  // namespace armrehab::db
