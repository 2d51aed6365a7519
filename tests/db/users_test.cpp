// SPDX-License-Identifier: GPL-3.0-or-later
// Accounts, roles, lockout and login auditing on both engines.
#include "db/users.h"

#include "test_support.h"

#include <QSqlQuery>

using namespace armrehab::db;
using armrehab::test::EngineTest;

namespace {

class UsersTest : public EngineTest {
protected:
    UserStoreParams fastParams() const {
        UserStoreParams p;
        p.passwordLimits = PasswordHashLimits::minimum();  // production limits: password_test.cpp
        p.maxFailedLogins = 3;
        p.lockoutSeconds = 600;
        return p;
    }
    QDateTime m_now = QDateTime(QDate(2026, 3, 1), QTime(9, 0), Qt::UTC);
    std::function<QDateTime()> clock() {
        return [this] { return m_now; };
    }
};

const QString kAdminPassword = QStringLiteral("admin password 1");
const QString kTherapistPassword = QStringLiteral("therapist pw 22");

}  // namespace

TEST_P(UsersTest, first_account_must_be_an_administrator_and_later_ones_need_one) {
    const Database db = openMigrated();
    UserStore users(db, fastParams(), clock());
    EXPECT_THROW(users.createUser(std::nullopt, "t", "T", Role::Therapist, kTherapistPassword), PermissionError);
    const qint64 adminId = users.createUser(std::nullopt, "admin", "Admin", Role::Administrator, kAdminPassword);
    EXPECT_THROW(users.createUser(std::nullopt, "t", "T", Role::Therapist, kTherapistPassword), PermissionError);
    const Actor admin = users.authenticate("admin", kAdminPassword);
    EXPECT_EQ(admin.userId, adminId);
    EXPECT_TRUE(admin.isAdministrator());
    const qint64 tid = users.createUser(admin, "ana", "Ana Ruiz", Role::Therapist, kTherapistPassword);
    const Actor ana = users.authenticate("ana", kTherapistPassword);
    EXPECT_EQ(ana.userId, tid);
    EXPECT_FALSE(ana.isAdministrator());
    EXPECT_THROW(users.createUser(ana, "bob", "Bob", Role::Therapist, kTherapistPassword), PermissionError);
    EXPECT_THROW(users.createUser(admin, "ana", "Ana again", Role::Therapist, kTherapistPassword), DatabaseError);
    EXPECT_THROW(users.createUser(admin, "short", "S", Role::Therapist, "abc"), DatabaseError);
    EXPECT_EQ(users.userCount(), 2);
}

TEST_P(UsersTest, stores_only_a_salted_argon2id_hash) {
    const Database db = openMigrated();
    UserStore users(db, fastParams(), clock());
    users.createUser(std::nullopt, "admin", "Admin", Role::Administrator, kAdminPassword);
    const QString stored = db.scalar("SELECT password_hash FROM users WHERE username = ?", {"admin"}).toString();
    EXPECT_TRUE(stored.startsWith("$argon2id$v=19$m=8,t=1,p=1$")) << stored.toStdString();
    EXPECT_FALSE(stored.contains(kAdminPassword));
}

TEST_P(UsersTest, a_legacy_pbkdf2_account_logs_in_and_is_rehashed_with_argon2id_once) {
    const Database db = openMigrated();
    UserStore users(db, fastParams(), clock());
    const qint64 id = users.createUser(std::nullopt, "admin", "Admin", Role::Administrator, kAdminPassword);
    // The form older versions stored: PBKDF2-HMAC-SHA256, 1000 iterations;
    // key from Python: hashlib.pbkdf2_hmac('sha256', b'admin password 1', b'legacy-salt-0001', 1000, 32).
    const QString legacy = QStringLiteral("pbkdf2-sha256$1000$%1$%2")
                               .arg(QString::fromLatin1(QByteArray("legacy-salt-0001").toBase64()),
                                    QString::fromLatin1(QByteArray::fromHex("6b8cf26cf4c4dba46ed6e0f85d64fbeef3efa3455a35b4f55a82c2af6d9115fe").toBase64()));
    db.exec("UPDATE users SET password_hash = ? WHERE id = ?", {legacy, id});
    auto stored = [&] { return db.scalar("SELECT password_hash FROM users WHERE id = ?", {id}).toString(); };

    EXPECT_THROW(users.authenticate("admin", "wrong password 1"), AuthenticationError);
    EXPECT_EQ(stored(), legacy) << "a failed log-in must not touch the hash";
    EXPECT_EQ(users.authenticate("admin", kAdminPassword).userId, id);
    const QString rehashed = stored();
    EXPECT_TRUE(rehashed.startsWith("$argon2id$v=19$m=8,t=1,p=1$")) << rehashed.toStdString();
    EXPECT_TRUE(verifyPassword(kAdminPassword, rehashed));
    EXPECT_EQ(users.authenticate("admin", kAdminPassword).userId, id);
    EXPECT_EQ(stored(), rehashed) << "a current hash is not rewritten at every log-in";

    int rehashes = 0;
    for (const AuditEntry& e : readAudit(db, std::nullopt)) {
        if (e.action == "login" && e.details.contains("re-hashed")) {
            ++rehashes;
            EXPECT_EQ(e.details, "password re-hashed (pbkdf2-sha256 -> argon2id)");
        }
    }
    EXPECT_EQ(rehashes, 1);
}

TEST_P(UsersTest, raised_limits_rehash_an_argon2id_account_at_its_next_log_in) {
    const Database db = openMigrated();
    const qint64 id = UserStore(db, fastParams(), clock())
                          .createUser(std::nullopt, "admin", "Admin", Role::Administrator, kAdminPassword);
    UserStoreParams raised = fastParams();
    raised.passwordLimits = {2, 16 * 1024};
    UserStore users(db, raised, clock());
    EXPECT_EQ(users.authenticate("admin", kAdminPassword).userId, id);
    const QString stored = db.scalar("SELECT password_hash FROM users WHERE id = ?", {id}).toString();
    EXPECT_TRUE(stored.startsWith("$argon2id$v=19$m=16,t=2,p=1$")) << stored.toStdString();
    EXPECT_THROW(UserStore(db, UserStoreParams{.passwordLimits = {0, 0}}), DatabaseError);
}

TEST_P(UsersTest, wrong_password_and_unknown_user_give_the_same_error_and_are_audited) {
    const Database db = openMigrated();
    UserStore users(db, fastParams(), clock());
    users.createUser(std::nullopt, "admin", "Admin", Role::Administrator, kAdminPassword);
    std::string wrong;
    std::string unknown;
    try {
        users.authenticate("admin", "not the password");
    } catch (const AuthenticationError& e) {
        wrong = e.what();
        EXPECT_EQ(e.reason(), AuthenticationError::Reason::BadCredentials);
    }
    try {
        users.authenticate("nobody", "not the password");
    } catch (const AuthenticationError& e) {
        unknown = e.what();
    }
    EXPECT_FALSE(wrong.empty());
    EXPECT_EQ(wrong, unknown);
    const auto log = readAudit(db, std::nullopt);
    int failures = 0;
    for (const AuditEntry& e : log) failures += e.action == "login_failed" ? 1 : 0;
    EXPECT_EQ(failures, 2);
}

TEST_P(UsersTest, locks_after_repeated_failures_refuses_even_the_right_password_then_expires) {
    const Database db = openMigrated();
    UserStore users(db, fastParams(), clock());
    const qint64 adminId = users.createUser(std::nullopt, "admin", "Admin", Role::Administrator, kAdminPassword);
    for (int i = 0; i < 3; ++i) EXPECT_THROW(users.authenticate("admin", "guess"), AuthenticationError);
    try {
        users.authenticate("admin", kAdminPassword);
        FAIL() << "a locked account accepted its password";
    } catch (const AuthenticationError& e) {
        EXPECT_EQ(e.reason(), AuthenticationError::Reason::Locked);
        EXPECT_NE(std::string(e.what()).find("locked"), std::string::npos);
    }
    EXPECT_TRUE(users.findUser("admin")->lockedUntil.isValid());
    m_now = m_now.addSecs(599);
    EXPECT_THROW(users.authenticate("admin", kAdminPassword), AuthenticationError);
    m_now = m_now.addSecs(2);
    EXPECT_EQ(users.authenticate("admin", kAdminPassword).userId, adminId);
    EXPECT_EQ(users.findUser("admin")->failedLogins, 0);
}

TEST_P(UsersTest, success_resets_the_failure_count_and_an_administrator_can_unlock) {
    const Database db = openMigrated();
    UserStore users(db, fastParams(), clock());
    users.createUser(std::nullopt, "admin", "Admin", Role::Administrator, kAdminPassword);
    const Actor admin = users.authenticate("admin", kAdminPassword);
    const qint64 tid = users.createUser(admin, "ana", "Ana", Role::Therapist, kTherapistPassword);
    EXPECT_THROW(users.authenticate("ana", "x"), AuthenticationError);
    EXPECT_THROW(users.authenticate("ana", "x"), AuthenticationError);
    const Actor ana = users.authenticate("ana", kTherapistPassword);
    EXPECT_THROW(users.authenticate("ana", "x"), AuthenticationError);
    EXPECT_THROW(users.authenticate("ana", "x"), AuthenticationError);
    EXPECT_NO_THROW(users.authenticate("ana", kTherapistPassword)) << "two failures after a success must not lock";
    for (int i = 0; i < 3; ++i) EXPECT_THROW(users.authenticate("ana", "x"), AuthenticationError);
    EXPECT_THROW(users.authenticate("ana", kTherapistPassword), AuthenticationError);
    EXPECT_THROW(users.unlock(ana, tid), PermissionError);
    users.unlock(admin, tid);
    EXPECT_NO_THROW(users.authenticate("ana", kTherapistPassword));
    users.setActive(admin, tid, false);
    try {
        users.authenticate("ana", kTherapistPassword);
        FAIL() << "a deactivated account logged in";
    } catch (const AuthenticationError& e) {
        EXPECT_EQ(e.reason(), AuthenticationError::Reason::Inactive);
    }
}

TEST_P(UsersTest, password_change_by_self_or_administrator_only) {
    const Database db = openMigrated();
    UserStore users(db, fastParams(), clock());
    users.createUser(std::nullopt, "admin", "Admin", Role::Administrator, kAdminPassword);
    const Actor admin = users.authenticate("admin", kAdminPassword);
    const qint64 a = users.createUser(admin, "ana", "Ana", Role::Therapist, kTherapistPassword);
    const qint64 b = users.createUser(admin, "bea", "Bea", Role::Therapist, kTherapistPassword);
    const Actor ana = users.authenticate("ana", kTherapistPassword);
    EXPECT_THROW(users.setPassword(ana, b, "hijacked password"), PermissionError);
    users.setPassword(ana, a, "a new password 1");
    EXPECT_THROW(users.authenticate("ana", kTherapistPassword), AuthenticationError);
    EXPECT_NO_THROW(users.authenticate("ana", "a new password 1"));
    users.setPassword(admin, b, "reset by admin 1");
    EXPECT_NO_THROW(users.authenticate("bea", "reset by admin 1"));
}

ARMREHAB_ON_BOTH_ENGINES(UsersTest);
