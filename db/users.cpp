// SPDX-License-Identifier: GPL-3.0-or-later
#include "db/users.h"

#include <QSqlQuery>

namespace armrehab::db {
namespace {

const QString kUserColumns = QStringLiteral(
    "SELECT id, username, display_name, role, active, failed_logins, locked_until, password_hash FROM users ");

struct UserRow {
    User user;
    QString hash;
};

std::optional<UserRow> readUser(const Database& db, const QString& where, const QVariant& key) {
    QSqlQuery q = db.exec(kUserColumns + where, {key});
    if (!q.next()) return std::nullopt;
    UserRow r;
    r.user.id = q.value(0).toLongLong();
    r.user.username = q.value(1).toString();
    r.user.displayName = q.value(2).toString();
    r.user.role = roleFromName(q.value(3).toString());
    r.user.active = q.value(4).toInt() != 0;
    r.user.failedLogins = q.value(5).toInt();
    r.user.lockedUntil = timestampFromColumn(q.value(6));
    r.hash = q.value(7).toString();
    return r;
}

}  // namespace

UserStore::UserStore(const Database& db, UserStoreParams params, std::function<QDateTime()> clock)
    : m_db(db), m_params(params), m_clock(std::move(clock)) {
    const PasswordHashLimits lowest = PasswordHashLimits::minimum();
    if (m_params.passwordLimits.opsLimit < lowest.opsLimit ||
        m_params.passwordLimits.memLimitBytes < lowest.memLimitBytes) {
        throw DatabaseError(QStringLiteral("expected Argon2id limits of at least %1 pass(es) and %2 bytes, got %3 and %4")
                                .arg(lowest.opsLimit)
                                .arg(lowest.memLimitBytes)
                                .arg(m_params.passwordLimits.opsLimit)
                                .arg(m_params.passwordLimits.memLimitBytes)
                                .toStdString());
    }
}

void UserStore::checkPassword(const QString& password) const {
    const qsizetype codePoints = password.toUcs4().size();
    if (codePoints < m_params.minPasswordLength) {
        throw DatabaseError(QStringLiteral("expected a password of at least %1 characters, got %2")
                                .arg(m_params.minPasswordLength)
                                .arg(codePoints)
                                .toStdString());
    }
}

int UserStore::userCount() const { return m_db.scalar(QStringLiteral("SELECT COUNT(*) FROM users")).toInt(); }

std::optional<User> UserStore::findUser(const QString& username) const {
    auto r = readUser(m_db, QStringLiteral("WHERE username = ?"), username);
    if (!r) return std::nullopt;
    return r->user;
}

qint64 UserStore::createUser(const std::optional<Actor>& by, const QString& username, const QString& displayName,
                             Role role, const QString& password) {
    if (username.trimmed().isEmpty() || username != username.trimmed()) {
        throw DatabaseError(
            QStringLiteral("expected a user name without surrounding spaces, got '%1'").arg(username).toStdString());
    }
    checkPassword(password);
    const QString hash = hashPassword(password, m_params.passwordLimits);
    Transaction tx(m_db);
    const bool first = userCount() == 0;
    if (first) {
        if (role != Role::Administrator) {
            throw PermissionError("the first account must be an administrator, got a therapist");
        }
    } else if (!by || !by->isAdministrator()) {
        throw PermissionError(QStringLiteral("creating accounts needs an administrator, got %1")
                                  .arg(by ? by->name : QStringLiteral("nobody"))
                                  .toStdString());
    }
    if (findUser(username)) {
        throw DatabaseError(QStringLiteral("a user named '%1' already exists").arg(username).toStdString());
    }
    const qint64 id = m_db.insert(
        QStringLiteral("INSERT INTO users (username, display_name, role, password_hash, created_at) "
                       "VALUES (?, ?, ?, ?, ?) RETURNING id"),
        {username, displayName, roleName(role), hash, nowUtcText()});
    Actor actor = by ? *by : Actor{id, username, role};
    writeAudit(m_db, actor, QStringLiteral("create"), QStringLiteral("user"), id, std::nullopt,
               QStringLiteral("role=%1").arg(roleName(role)));
    tx.commit();
    return id;
}

Actor UserStore::authenticate(const QString& username, const QString& password) {
    const QDateTime now = m_clock();
    auto row = readUser(m_db, QStringLiteral("WHERE username = ?"), username);
    const Actor unknown{std::nullopt, username, Role::Therapist};
    if (!row) {
        // Same cost as a real check, so timing does not reveal which names exist.
        (void)hashPassword(password, m_params.passwordLimits);
        writeAudit(m_db, unknown, QStringLiteral("login_failed"), QStringLiteral("user"), std::nullopt, std::nullopt,
                   QStringLiteral("unknown user"));
        throw AuthenticationError(AuthenticationError::Reason::BadCredentials, "wrong user name or password");
    }
    const Actor who{row->user.id, row->user.username, row->user.role};
    if (row->user.lockedUntil.isValid() && row->user.lockedUntil > now) {
        writeAudit(m_db, who, QStringLiteral("login_locked"), QStringLiteral("user"), row->user.id, std::nullopt);
        throw AuthenticationError(AuthenticationError::Reason::Locked,
                                  QStringLiteral("the account is locked after repeated failed logins until %1 UTC; "
                                                 "an administrator can unlock it")
                                      .arg(row->user.lockedUntil.toString(Qt::ISODate))
                                      .toStdString());
    }
    if (!row->user.active) {
        writeAudit(m_db, who, QStringLiteral("login_failed"), QStringLiteral("user"), row->user.id, std::nullopt,
                   QStringLiteral("inactive account"));
        throw AuthenticationError(AuthenticationError::Reason::Inactive, "the account is deactivated");
    }
    if (!verifyPassword(password, row->hash)) {
        Transaction tx(m_db);
        // Count in the database (not from the value read above) so that
        // parallel attempts from two workstations cannot undercount.
        m_db.exec(QStringLiteral("UPDATE users SET failed_logins = failed_logins + 1 WHERE id = ?"), {row->user.id});
        const int failures =
            m_db.scalar(QStringLiteral("SELECT failed_logins FROM users WHERE id = ?"), {row->user.id}).toInt();
        QString details = QStringLiteral("failure %1 of %2").arg(failures).arg(m_params.maxFailedLogins);
        if (failures >= m_params.maxFailedLogins) {
            m_db.exec(QStringLiteral("UPDATE users SET failed_logins = 0, locked_until = ? WHERE id = ?"),
                      {timestampText(now.addSecs(m_params.lockoutSeconds)), row->user.id});
            details += QStringLiteral("; locked for %1 s").arg(m_params.lockoutSeconds);
        }
        writeAudit(m_db, who, QStringLiteral("login_failed"), QStringLiteral("user"), row->user.id, std::nullopt,
                   details);
        tx.commit();
        throw AuthenticationError(AuthenticationError::Reason::BadCredentials, "wrong user name or password");
    }
    // A hash of an older kind or cost is replaced now, while the password is
    // known: legacy PBKDF2 accounts move to Argon2id by logging in once.
    QString rehash;
    if (needsRehash(row->hash, m_params.passwordLimits)) rehash = hashPassword(password, m_params.passwordLimits);
    Transaction tx(m_db);
    m_db.exec(QStringLiteral("UPDATE users SET failed_logins = 0, locked_until = NULL WHERE id = ?"), {row->user.id});
    QString details;
    if (!rehash.isEmpty()) {
        // Only if nobody changed the password meanwhile (another workstation).
        m_db.exec(QStringLiteral("UPDATE users SET password_hash = ? WHERE id = ? AND password_hash = ?"),
                  {rehash, row->user.id, row->hash});
        details = QStringLiteral("password re-hashed (%1 -> argon2id)").arg(hashScheme(row->hash));
    }
    writeAudit(m_db, who, QStringLiteral("login"), QStringLiteral("user"), row->user.id, std::nullopt, details);
    tx.commit();
    return who;
}

void UserStore::setPassword(const Actor& by, qint64 userId, const QString& newPassword) {
    if (!by.isAdministrator() && by.userId != userId) {
        throw PermissionError(
            QStringLiteral("changing another user's password needs an administrator, got %1").arg(by.name).toStdString());
    }
    checkPassword(newPassword);
    const QString hash = hashPassword(newPassword, m_params.passwordLimits);
    Transaction tx(m_db);
    m_db.exec(QStringLiteral("UPDATE users SET password_hash = ?, failed_logins = 0 WHERE id = ?"), {hash, userId});
    writeAudit(m_db, by, QStringLiteral("update"), QStringLiteral("user"), userId, std::nullopt,
               QStringLiteral("password changed"));
    tx.commit();
}

void UserStore::unlock(const Actor& by, qint64 userId) {
    if (!by.isAdministrator()) {
        throw PermissionError(QStringLiteral("unlocking needs an administrator, got %1").arg(by.name).toStdString());
    }
    Transaction tx(m_db);
    m_db.exec(QStringLiteral("UPDATE users SET failed_logins = 0, locked_until = NULL WHERE id = ?"), {userId});
    writeAudit(m_db, by, QStringLiteral("update"), QStringLiteral("user"), userId, std::nullopt,
               QStringLiteral("unlocked"));
    tx.commit();
}

void UserStore::setActive(const Actor& by, qint64 userId, bool active) {
    if (!by.isAdministrator()) {
        throw PermissionError(
            QStringLiteral("(de)activating accounts needs an administrator, got %1").arg(by.name).toStdString());
    }
    Transaction tx(m_db);
    m_db.exec(QStringLiteral("UPDATE users SET active = ? WHERE id = ?"), {active ? 1 : 0, userId});
    writeAudit(m_db, by, QStringLiteral("update"), QStringLiteral("user"), userId, std::nullopt,
               active ? QStringLiteral("activated") : QStringLiteral("deactivated"));
    tx.commit();
}

}  // namespace armrehab::db
