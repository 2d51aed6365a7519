// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Who is logged in. Holds the actor (user id, login, role) and display name,
// and the audited Repository that works for that actor: every patient read
// and write of the window goes through repository(). Observable: the window
// and every feature that holds a Repository& listen to aboutToLogOut() (drop
// models built on the repository) and loggedIn() (build them again).

#include "db/audit.h"
#include "db/database.h"
#include "db/repository.h"

#include <QObject>
#include <QString>

#include <memory>

namespace armrehab::ui {

class AccountSession : public QObject {
    Q_OBJECT
public:
    explicit AccountSession(const db::Database& database, QObject* parent = nullptr);
    ~AccountSession() override;

    bool isLoggedIn() const { return m_repository != nullptr; }
    /// The logged-in actor. Only valid while isLoggedIn().
    const db::Actor& actor() const { return m_actor; }
    QString displayName() const { return m_displayName; }
    bool isAdministrator() const { return isLoggedIn() && m_actor.isAdministrator(); }
    /// The audited repository for the logged-in actor; null when logged out.
    db::Repository* repository() const { return m_repository.get(); }
    const db::Database& database() const { return m_database; }

    /// True while the screen is locked (the actor stays logged in; nothing
    /// may be shown until unlock()).
    bool isLocked() const { return m_locked; }

    /// Starts a session for `actor` (an earlier one is logged out first).
    void logIn(const db::Actor& actor, const QString& displayName);
    /// Ends the session: aboutToLogOut(), then the repository is destroyed, then loggedOut().
    void logOut();
    /// Locks / unlocks the screen for the same actor.
    void lock();
    void unlock();

signals:
    void loggedIn(const armrehab::db::Actor& actor);
    /// Before the repository goes away: drop every model that uses it.
    void aboutToLogOut();
    void loggedOut();
    void locked();
    void unlocked();

private:
    const db::Database& m_database;
    db::Actor m_actor;
    QString m_displayName;
    std::unique_ptr<db::Repository> m_repository;
    bool m_locked = false;
};

}  // namespace armrehab::ui
