// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/accounts/accounts_logic.h"

#include <QCoreApplication>
#include <QLocale>
#include <QSqlQuery>

#include <cmath>

namespace armrehab::ui {
namespace {

using Field = AccountFieldProblem::Field;

bool hasProblem(const std::vector<AccountFieldProblem>& problems) { return !problems.empty(); }

QString firstMessage(const std::vector<AccountFieldProblem>& problems) {
    return problems.empty() ? QString() : problems.front().message;
}

}  // namespace

QString passwordRuleText(const db::UserStoreParams& params) {
    return QCoreApplication::translate("armrehab::ui::AccountsLogic",
                                       "At least %1 characters, not containing the user name.")
        .arg(params.minPasswordLength);
}

std::vector<AccountFieldProblem> passwordProblems(const db::UserStoreParams& params, const QString& username,
                                                  const QString& password, const QString& confirmation) {
    std::vector<AccountFieldProblem> out;
    const qsizetype length = password.toUcs4().size();
    if (length < params.minPasswordLength) {
        out.push_back({Field::Password, QCoreApplication::translate("armrehab::ui::AccountsLogic",
                                                                    "Too short: %1 of at least %2 characters.")
                                            .arg(length)
                                            .arg(params.minPasswordLength)});
    } else if (!username.trimmed().isEmpty() && password.contains(username.trimmed(), Qt::CaseInsensitive)) {
        out.push_back({Field::Password, QCoreApplication::translate("armrehab::ui::AccountsLogic",
                                                                    "The password must not contain the user name.")});
    }
    if (confirmation != password) {
        out.push_back({Field::Confirmation,
                       QCoreApplication::translate("armrehab::ui::AccountsLogic", "The two passwords differ.")});
    }
    return out;
}

std::vector<AccountFieldProblem> newAccountProblems(const db::UserStoreParams& params, const QString& username,
                                                    const QString& displayName, const QString& password,
                                                    const QString& confirmation) {
    std::vector<AccountFieldProblem> out;
    if (username.trimmed().isEmpty()) {
        out.push_back({Field::UserName, QCoreApplication::translate("armrehab::ui::AccountsLogic",
                                                                    "Enter a user name.")});
    } else if (username != username.trimmed() || username.contains(QLatin1Char(' '))) {
        out.push_back({Field::UserName, QCoreApplication::translate("armrehab::ui::AccountsLogic",
                                                                    "A user name has no spaces.")});
    }
    if (displayName.trimmed().isEmpty()) {
        out.push_back({Field::DisplayName, QCoreApplication::translate("armrehab::ui::AccountsLogic",
                                                                       "Enter the person's full name.")});
    }
    auto pw = passwordProblems(params, username, password, confirmation);
    out.insert(out.end(), pw.begin(), pw.end());
    return out;
}

// --- LoginLogic ---------------------------------------------------------------------------

LoginLogic::LoginLogic(db::UserStore& store, db::UserStoreParams params, AccountSession& session,
                       std::function<QDateTime()> clock, QObject* parent)
    : QObject(parent), m_store(store), m_params(params), m_session(session), m_clock(std::move(clock)) {}

QString LoginLogic::lockedUserName() const { return m_session.isLocked() ? m_session.actor().name : QString(); }

QString LoginLogic::lockedMessage(const QString& username) const {
    const auto user = m_store.findUser(username);
    qint64 secondsLeft = 0;
    if (user && user->lockedUntil.isValid()) secondsLeft = std::max<qint64>(0, m_clock().secsTo(user->lockedUntil));
    const qint64 minutesLeft = std::max<qint64>(1, (secondsLeft + 59) / 60);
    return tr("This account is locked after %1 failed log-ins. Try again in %2 min, or ask an administrator to "
              "unlock it.")
        .arg(m_params.maxFailedLogins)
        .arg(minutesLeft);
}

AccountOutcome LoginLogic::attempt(const QString& username, const QString& password) {
    const QString name = username.trimmed();
    if (name.isEmpty() || password.isEmpty()) {
        return {false, tr("Enter your user name and password."), db::AuthenticationError::Reason::BadCredentials};
    }
    db::Actor actor;
    try {
        actor = m_store.authenticate(name, password);
    } catch (const db::AuthenticationError& error) {
        using R = db::AuthenticationError::Reason;
        switch (error.reason()) {
            case R::Locked: return {false, lockedMessage(name), R::Locked};
            case R::Inactive:
                return {false, tr("This account is deactivated. Ask an administrator to reactivate it."), R::Inactive};
            case R::BadCredentials: break;
        }
        // The failure that reached the limit has just locked the account.
        const auto user = m_store.findUser(name);
        if (user && user->lockedUntil.isValid() && user->lockedUntil > m_clock()) {
            return {false, lockedMessage(name), R::Locked};
        }
        return {false, tr("The user name or password is not correct."), R::BadCredentials};
    } catch (const db::DatabaseError& error) {
        return {false, tr("The database could not check the log-in: %1").arg(QString::fromStdString(error.what())),
                std::nullopt};
    }
    const auto user = m_store.findUser(actor.name);
    const QString displayName = user ? user->displayName : actor.name;
    if (m_session.isLocked()) {
        if (m_session.actor().userId == actor.userId) {
            m_session.unlock();
            return {true, {}, std::nullopt};
        }
        const QString previous = m_session.actor().name;
        m_session.logIn(actor, displayName);  // logs the locked user out first
        emit userSwitched(previous, actor.name);
        return {true, {}, std::nullopt};
    }
    m_session.logIn(actor, displayName);
    return {true, {}, std::nullopt};
}

// --- FirstRunLogic -------------------------------------------------------------------------

FirstRunLogic::FirstRunLogic(db::UserStore& store, db::UserStoreParams params, AccountSession& session)
    : m_store(store), m_params(params), m_session(session) {}

bool FirstRunLogic::isNeeded() const { return m_store.userCount() == 0; }

std::vector<AccountFieldProblem> FirstRunLogic::problems(const QString& username, const QString& displayName,
                                                         const QString& password, const QString& confirmation) const {
    return newAccountProblems(m_params, username, displayName, password, confirmation);
}

AccountOutcome FirstRunLogic::createAdministrator(const QString& username, const QString& displayName,
                                                  const QString& password, const QString& confirmation) {
    const auto found = problems(username, displayName, password, confirmation);
    if (hasProblem(found)) return {false, firstMessage(found), std::nullopt};
    try {
        if (!isNeeded()) return {false, tr("An administrator already exists: log in instead."), std::nullopt};
        m_store.createUser(std::nullopt, username, displayName.trimmed(), db::Role::Administrator, password);
        // A real log-in, so the audit log shows the administrator's first session.
        const db::Actor actor = m_store.authenticate(username, password);
        m_session.logIn(actor, displayName.trimmed());
    } catch (const db::DatabaseError& error) {
        return {false, tr("The administrator could not be created: %1").arg(QString::fromStdString(error.what())),
                std::nullopt};
    }
    return {true, {}, std::nullopt};
}

// --- UserAdminModel --------------------------------------------------------------------------

UserAdminModel::UserAdminModel(db::UserStore& store, db::UserStoreParams params, AccountSession& session,
                               std::function<QDateTime()> clock, QObject* parent)
    : QAbstractTableModel(parent), m_store(store), m_params(params), m_session(session), m_clock(std::move(clock)) {
    refresh();
}

void UserAdminModel::refresh() {
    beginResetModel();
    m_users.clear();
    // UserStore has no list call: read the names, then each account through the store.
    QStringList names;
    {
        QSqlQuery q = m_session.database().exec(QStringLiteral("SELECT username FROM users ORDER BY username"));
        while (q.next()) names << q.value(0).toString();
    }
    for (const QString& name : names) {
        if (auto user = m_store.findUser(name)) m_users.push_back(*user);
    }
    endResetModel();
}

int UserAdminModel::rowOf(const QString& username) const {
    for (std::size_t i = 0; i < m_users.size(); ++i) {
        if (m_users[i].username == username) return static_cast<int>(i);
    }
    return -1;
}

bool UserAdminModel::isLocked(int row) const {
    if (row < 0 || row >= rowCount()) return false;
    const db::User& u = userAt(row);
    return u.lockedUntil.isValid() && u.lockedUntil > m_clock();
}

AccountOutcome UserAdminModel::requireAdministrator() const {
    if (!m_session.isAdministrator()) return {false, tr("Only an administrator can manage accounts."), std::nullopt};
    return {true, {}, std::nullopt};
}

AccountOutcome UserAdminModel::failure(const std::exception& error) const {
    return {false, tr("The change could not be saved: %1").arg(QString::fromStdString(error.what())), std::nullopt};
}

AccountOutcome UserAdminModel::createTherapist(const QString& username, const QString& displayName,
                                               const QString& password, const QString& confirmation) {
    if (auto check = requireAdministrator(); !check.ok) return check;
    const auto found = newAccountProblems(m_params, username, displayName, password, confirmation);
    if (!found.empty()) return {false, firstMessage(found), std::nullopt};
    if (m_store.findUser(username)) return {false, tr("The user name '%1' is taken.").arg(username), std::nullopt};
    try {
        m_store.createUser(m_session.actor(), username, displayName.trimmed(), db::Role::Therapist, password);
    } catch (const db::DatabaseError& error) {
        return failure(error);
    }
    refresh();
    return {true, {}, std::nullopt};
}

AccountOutcome UserAdminModel::setActive(int row, bool active) {
    if (auto check = requireAdministrator(); !check.ok) return check;
    if (row < 0 || row >= rowCount()) return {false, tr("Select an account first."), std::nullopt};
    const db::User user = userAt(row);
    if (!active && m_session.actor().userId == user.id) {
        return {false, tr("You cannot deactivate your own account."), std::nullopt};
    }
    try {
        m_store.setActive(m_session.actor(), user.id, active);
    } catch (const db::DatabaseError& error) {
        return failure(error);
    }
    refresh();
    return {true, {}, std::nullopt};
}

AccountOutcome UserAdminModel::resetPassword(int row, const QString& password, const QString& confirmation) {
    if (auto check = requireAdministrator(); !check.ok) return check;
    if (row < 0 || row >= rowCount()) return {false, tr("Select an account first."), std::nullopt};
    const db::User user = userAt(row);
    const auto found = passwordProblems(m_params, user.username, password, confirmation);
    if (!found.empty()) return {false, firstMessage(found), std::nullopt};
    try {
        m_store.setPassword(m_session.actor(), user.id, password);
    } catch (const db::DatabaseError& error) {
        return failure(error);
    }
    refresh();
    return {true, {}, std::nullopt};
}

AccountOutcome UserAdminModel::unlock(int row) {
    if (auto check = requireAdministrator(); !check.ok) return check;
    if (row < 0 || row >= rowCount()) return {false, tr("Select an account first."), std::nullopt};
    try {
        m_store.unlock(m_session.actor(), userAt(row).id);
    } catch (const db::DatabaseError& error) {
        return failure(error);
    }
    refresh();
    return {true, {}, std::nullopt};
}

int UserAdminModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(m_users.size());
}

int UserAdminModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant UserAdminModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.parent().isValid() || index.row() < 0 || index.row() >= rowCount() ||
        index.column() < 0 || index.column() >= ColumnCount) {
        return {};
    }
    const db::User& u = m_users[static_cast<std::size_t>(index.row())];
    if (role == Qt::UserRole) return u.id;
    if (role != Qt::DisplayRole) return {};
    switch (index.column()) {
        case UserName: return u.username;
        case DisplayName: return u.displayName;
        case Role: return u.role == db::Role::Administrator ? tr("Administrator") : tr("Therapist");
        case Status:
            if (!u.active) return tr("Deactivated");
            if (isLocked(index.row())) {
                return tr("Locked until %1").arg(QLocale().toString(u.lockedUntil.toLocalTime().time(), QLocale::ShortFormat));
            }
            return tr("Active");
        default: return {};
    }
}

QVariant UserAdminModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole) {
        return QAbstractTableModel::headerData(section, orientation, role);
    }
    switch (section) {
        case UserName: return tr("User name");
        case DisplayName: return tr("Name");
        case Role: return tr("Role");
        case Status: return tr("Status");
        default: return {};
    }
}

}  // namespace armrehab::ui
