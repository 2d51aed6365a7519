// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Therapist and administrator accounts: Argon2id password hashes (libsodium;
// legacy PBKDF2 hashes verify and are re-hashed at the next log-in), lockout
// after repeated failures, roles. Logins are audited.

#include "db/audit.h"
#include "db/database.h"
#include "db/password_hash.h"

#include <QDateTime>
#include <QString>

#include <functional>
#include <optional>

namespace armrehab::db {

struct User {
    qint64 id = 0;
    QString username;
    QString displayName;
    Role role = Role::Therapist;
    bool active = true;
    int failedLogins = 0;   ///< consecutive failures since the last success or lock
    QDateTime lockedUntil;  ///< UTC; invalid when not locked
};

struct UserStoreParams {
    /// Argon2id cost of new hashes; a successful log-in re-hashes a stored hash
    /// with other limits (or a legacy PBKDF2 one). Tests may use minimum().
    PasswordHashLimits passwordLimits = PasswordHashLimits::interactive();
    /// Ignored since the move to Argon2id (kept so that older callers compile;
    /// set passwordLimits instead).
    int kdfIterations = kDefaultPbkdf2Iterations;
    int maxFailedLogins = 5;                       ///< consecutive failures that lock an account
    int lockoutSeconds = 15 * 60;                  ///< how long a locked account stays locked, s
    int minPasswordLength = 10;                    ///< characters (Unicode code points)
};

/// Why a login failed. The message never says whether the user exists.
class AuthenticationError : public DatabaseError {
public:
    enum class Reason { BadCredentials, Locked, Inactive };
    AuthenticationError(Reason reason, const std::string& message) : DatabaseError(message), m_reason(reason) {}
    Reason reason() const { return m_reason; }

private:
    Reason m_reason;
};

class UserStore {
public:
    /// `clock` returns the current UTC time (tests move it forward).
    explicit UserStore(const Database& db, UserStoreParams params = {},
                       std::function<QDateTime()> clock = &QDateTime::currentDateTimeUtc);

    /// Creates an account. Needs an administrator `by`, except for the very
    /// first account, which must itself be an administrator (bootstrap).
    /// @throws PermissionError, DatabaseError (duplicate name, short password).
    qint64 createUser(const std::optional<Actor>& by, const QString& username, const QString& displayName, Role role,
                      const QString& password);

    /// Checks the password. After `maxFailedLogins` consecutive failures the
    /// account is locked for `lockoutSeconds`, during which even the right
    /// password is refused. Success resets the counter.
    /// @return the actor to hand to the Repository.
    /// @throws AuthenticationError.
    Actor authenticate(const QString& username, const QString& password);

    /// Sets a new password (the user themself or an administrator).
    void setPassword(const Actor& by, qint64 userId, const QString& newPassword);
    /// Lifts a lockout (administrator).
    void unlock(const Actor& by, qint64 userId);
    /// Deactivates or reactivates an account (administrator); accounts are never deleted.
    void setActive(const Actor& by, qint64 userId, bool active);

    std::optional<User> findUser(const QString& username) const;
    int userCount() const;

private:
    void checkPassword(const QString& password) const;

    const Database& m_db;
    UserStoreParams m_params;
    std::function<QDateTime()> m_clock;
};

}  // namespace armrehab::db
