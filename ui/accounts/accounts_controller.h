// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Puts the accounts feature together for the main window: the store, the
// session, the log-in / first-run / user-management dialogs, log-out, and the
// idle lock (IdleMonitor → AccountSession::lock() → the log-in dialog in
// unlock mode). The window adds actions() to its menu and listens to the
// session's signals to show or hide patient data.

#include "ui/accounts/account_session.h"
#include "ui/accounts/accounts_logic.h"
#include "ui/accounts/idle_monitor.h"

#include "db/users.h"

#include <QObject>

#include <memory>

class QAction;
class QWidget;

namespace armrehab::ui {

class AccountsController : public QObject {
    Q_OBJECT
public:
    /// `window` parents the dialogs (may be null). `idleClock` as IdleMonitor's.
    AccountsController(const db::Database& database, db::UserStoreParams params = {}, QWidget* window = nullptr,
                       IdleMonitor::Clock idleClock = {}, QObject* parent = nullptr);
    ~AccountsController() override;

    AccountSession& session() { return *m_session; }
    db::UserStore& store() { return *m_store; }
    LoginLogic& loginLogic() { return *m_login; }
    FirstRunLogic& firstRunLogic() { return *m_firstRun; }
    IdleMonitor& idleMonitor() { return *m_idle; }

    /// The first-run dialog on an empty database, otherwise the log-in
    /// dialog (modal). @return false when the user cancelled (the window quits).
    bool logInAtStart();
    /// Logs out and shows the log-in dialog again; false when cancelled.
    bool logOutAndLogIn();
    /// Locks now and shows the log-in dialog in unlock mode (modal; returns
    /// once the same or another user has logged in).
    void lockNow();
    /// The accounts dialog (administrators only; modal).
    void manageUsers();
    /// Idle minutes from the settings.
    void setIdleLockMinutes(int minutes) { m_idle->setTimeoutMinutes(minutes); }

    QAction* logOutAction() const { return m_logOut; }
    QAction* lockAction() const { return m_lock; }
    QAction* manageUsersAction() const { return m_manageUsers; }

private:
    void updateActions();

    QWidget* m_window;
    db::UserStoreParams m_params;
    std::unique_ptr<db::UserStore> m_store;
    AccountSession* m_session;
    LoginLogic* m_login;
    std::unique_ptr<FirstRunLogic> m_firstRun;
    IdleMonitor* m_idle;
    QAction* m_logOut;
    QAction* m_lock;
    QAction* m_manageUsers;
};

}  // namespace armrehab::ui
