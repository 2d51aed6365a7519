// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/accounts/accounts_controller.h"

#include "ui/accounts/account_dialogs.h"

#include <QAction>
#include <QKeySequence>

namespace armrehab::ui {

AccountsController::AccountsController(const db::Database& database, db::UserStoreParams params, QWidget* window,
                                       IdleMonitor::Clock idleClock, QObject* parent)
    : QObject(parent),
      m_window(window),
      m_params(params),
      m_store(std::make_unique<db::UserStore>(database, params)),
      m_session(new AccountSession(database, this)),
      m_login(new LoginLogic(*m_store, params, *m_session, &QDateTime::currentDateTimeUtc, this)),
      m_firstRun(std::make_unique<FirstRunLogic>(*m_store, params, *m_session)),
      m_idle(new IdleMonitor(std::move(idleClock), this)),
      m_logOut(new QAction(tr("Log &out"), this)),
      m_lock(new QAction(tr("&Lock screen"), this)),
      m_manageUsers(new QAction(tr("&Accounts…"), this)) {
    m_logOut->setObjectName(QStringLiteral("actionLogOut"));
    m_logOut->setStatusTip(tr("End your session; the next user logs in"));
    m_lock->setObjectName(QStringLiteral("actionLock"));
    m_lock->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    m_lock->setStatusTip(tr("Hide patient data until you enter your password again"));
    m_manageUsers->setObjectName(QStringLiteral("actionManageUsers"));
    m_manageUsers->setStatusTip(tr("Create therapist accounts, reset passwords, deactivate accounts"));
    connect(m_logOut, &QAction::triggered, this, [this] { logOutAndLogIn(); });
    connect(m_lock, &QAction::triggered, this, &AccountsController::lockNow);
    connect(m_manageUsers, &QAction::triggered, this, &AccountsController::manageUsers);
    connect(m_idle, &IdleMonitor::idleTimeout, this, &AccountsController::lockNow);
    connect(m_session, &AccountSession::loggedIn, this, [this] {
        m_idle->start();
        updateActions();
    });
    connect(m_session, &AccountSession::loggedOut, this, [this] {
        m_idle->stop();
        updateActions();
    });
    connect(m_session, &AccountSession::unlocked, this, [this] { m_idle->start(); });
    updateActions();
}

AccountsController::~AccountsController() = default;

void AccountsController::updateActions() {
    const bool in = m_session->isLoggedIn();
    m_logOut->setEnabled(in);
    m_lock->setEnabled(in);
    m_manageUsers->setEnabled(m_session->isAdministrator());
    m_manageUsers->setVisible(m_session->isAdministrator());
}

bool AccountsController::logInAtStart() {
    if (m_firstRun->isNeeded()) {
        FirstRunDialog dialog(*m_firstRun, m_window);
        return dialog.exec() == QDialog::Accepted;
    }
    LoginDialog dialog(*m_login, m_window);
    return dialog.exec() == QDialog::Accepted;
}

bool AccountsController::logOutAndLogIn() {
    m_session->logOut();
    return logInAtStart();
}

void AccountsController::lockNow() {
    if (!m_session->isLoggedIn() || m_session->isLocked()) return;
    m_idle->stop();
    m_session->lock();
    LoginDialog dialog(*m_login, m_window);
    dialog.exec();  // cannot be dismissed while locked
}

void AccountsController::manageUsers() {
    if (!m_session->isAdministrator()) return;
    UserAdminModel model(*m_store, m_params, *m_session);
    UserManagementDialog dialog(model, m_window);
    dialog.exec();
}

}  // namespace armrehab::ui
