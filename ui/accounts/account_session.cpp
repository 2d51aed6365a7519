// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/accounts/account_session.h"

namespace armrehab::ui {

AccountSession::AccountSession(const db::Database& database, QObject* parent)
    : QObject(parent), m_database(database) {}

AccountSession::~AccountSession() = default;

void AccountSession::logIn(const db::Actor& actor, const QString& displayName) {
    if (isLoggedIn()) logOut();
    m_actor = actor;
    m_displayName = displayName.isEmpty() ? actor.name : displayName;
    m_repository = std::make_unique<db::Repository>(m_database, m_actor);
    m_locked = false;
    emit loggedIn(m_actor);
}

void AccountSession::logOut() {
    if (!isLoggedIn()) return;
    emit aboutToLogOut();
    m_repository.reset();
    m_actor = {};
    m_displayName.clear();
    m_locked = false;
    emit loggedOut();
}

void AccountSession::lock() {
    if (!isLoggedIn() || m_locked) return;
    m_locked = true;
    emit locked();
}

void AccountSession::unlock() {
    if (!m_locked) return;
    m_locked = false;
    emit unlocked();
}

}  // namespace armrehab::ui
