// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The accounts feature's rules, without widgets: logging in (and unlocking a
// locked screen), creating the first administrator, and the administrators'
// management of accounts. Messages are translated and never say whether the
// user name or the password was wrong.

#include "ui/accounts/account_session.h"

#include "db/users.h"

#include <QAbstractTableModel>
#include <QCoreApplication>
#include <QDateTime>
#include <QObject>
#include <QString>

#include <functional>
#include <optional>
#include <vector>

namespace armrehab::ui {

/// The result of an account operation: ok, or a message for the user.
struct AccountOutcome {
    bool ok = false;
    QString message;  ///< translated; empty when ok
    /// For a failed log-in: why (BadCredentials, Locked, Inactive).
    std::optional<db::AuthenticationError::Reason> reason;
};

/// A field of an account form with a problem, and the message shown next to it.
struct AccountFieldProblem {
    enum class Field { UserName, DisplayName, Password, Confirmation };
    Field field;
    QString message;
};

/// The password rule as stated next to password fields ("At least 10 characters, ...").
QString passwordRuleText(const db::UserStoreParams& params);
/// Problems of a new account's fields (user name, display name, password and
/// its confirmation) under `params`' password rule.
std::vector<AccountFieldProblem> newAccountProblems(const db::UserStoreParams& params, const QString& username,
                                                    const QString& displayName, const QString& password,
                                                    const QString& confirmation);
/// Problems of a new password and its confirmation.
std::vector<AccountFieldProblem> passwordProblems(const db::UserStoreParams& params, const QString& username,
                                                  const QString& password, const QString& confirmation);

/// Logging in, and unlocking a locked session.
class LoginLogic : public QObject {
    Q_OBJECT
public:
    enum class Mode {
        LogIn,   ///< nobody is logged in
        Unlock,  ///< the screen is locked: the same user resumes, another user logs the first out
    };

    /// `params` must be those of `store` (the lockout count and duration
    /// are shown to the user). `clock` returns the current UTC time, as the store's.
    LoginLogic(db::UserStore& store, db::UserStoreParams params, AccountSession& session,
               std::function<QDateTime()> clock = &QDateTime::currentDateTimeUtc, QObject* parent = nullptr);

    Mode mode() const { return m_session.isLocked() ? Mode::Unlock : Mode::LogIn; }
    /// The user whose session is locked (empty in LogIn mode).
    QString lockedUserName() const;

    /// Checks the credentials. On success the session is started (or
    /// unlocked, or switched to the new user). On failure a message:
    /// bad credentials (never which of the two was wrong), locked (with the
    /// time left) or deactivated.
    AccountOutcome attempt(const QString& username, const QString& password);

signals:
    /// A different user unlocked the screen: the previous user was logged out.
    void userSwitched(const QString& previousUser, const QString& newUser);

private:
    QString lockedMessage(const QString& username) const;

    db::UserStore& m_store;
    db::UserStoreParams m_params;
    AccountSession& m_session;
    std::function<QDateTime()> m_clock;
};

/// The first start on a database without accounts: create the administrator.
class FirstRunLogic {
    Q_DECLARE_TR_FUNCTIONS(armrehab::ui::FirstRunLogic)
public:
    FirstRunLogic(db::UserStore& store, db::UserStoreParams params, AccountSession& session);

    /// True when the database has no account at all.
    bool isNeeded() const;
    const db::UserStoreParams& params() const { return m_params; }
    std::vector<AccountFieldProblem> problems(const QString& username, const QString& displayName,
                                              const QString& password, const QString& confirmation) const;
    /// Creates the administrator and logs them in.
    AccountOutcome createAdministrator(const QString& username, const QString& displayName, const QString& password,
                                       const QString& confirmation);

private:
    db::UserStore& m_store;
    db::UserStoreParams m_params;
    AccountSession& m_session;
};

/// The accounts of the clinic as a table, and what an administrator does
/// with them. Every operation acts as the session's actor (audited by the store).
class UserAdminModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { UserName, DisplayName, Role, Status, ColumnCount };

    UserAdminModel(db::UserStore& store, db::UserStoreParams params, AccountSession& session,
                   std::function<QDateTime()> clock = &QDateTime::currentDateTimeUtc, QObject* parent = nullptr);

    void refresh();
    const db::User& userAt(int row) const { return m_users.at(static_cast<std::size_t>(row)); }
    /// Row of `username`, or -1.
    int rowOf(const QString& username) const;
    const db::UserStoreParams& params() const { return m_params; }

    AccountOutcome createTherapist(const QString& username, const QString& displayName, const QString& password,
                                   const QString& confirmation);
    /// Deactivates or reactivates; an administrator cannot deactivate their own account.
    AccountOutcome setActive(int row, bool active);
    AccountOutcome resetPassword(int row, const QString& password, const QString& confirmation);
    AccountOutcome unlock(int row);
    bool isLocked(int row) const;

    int rowCount(const QModelIndex& parent = QModelIndex()) const override;
    int columnCount(const QModelIndex& parent = QModelIndex()) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    AccountOutcome requireAdministrator() const;
    AccountOutcome failure(const std::exception& error) const;

    db::UserStore& m_store;
    db::UserStoreParams m_params;
    AccountSession& m_session;
    std::function<QDateTime()> m_clock;
    std::vector<db::User> m_users;
};

}  // namespace armrehab::ui
