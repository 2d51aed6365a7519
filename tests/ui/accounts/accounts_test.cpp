// SPDX-License-Identifier: GPL-3.0-or-later
// The accounts feature as a clinic uses it, on a real SQLite file: the first
// start creates the administrator, the administrator creates a therapist, the
// therapist logs in; wrong passwords lock the account (with the time left),
// a deactivated account cannot log in, the idle lock fires after the set time
// (a test clock, never a real wait) and a different user unlocking logs the
// first out. Screenshots of every dialog in English and Spanish.
#include "widget_test_support.h"

#include "ui/accounts/account_dialogs.h"
#include "ui/accounts/account_session.h"
#include "ui/accounts/accounts_controller.h"
#include "ui/accounts/accounts_logic.h"
#include "ui/accounts/idle_monitor.h"

#include "db/audit.h"
#include "db/database.h"
#include "db/schema.h"
#include "db/users.h"

#include <QAbstractItemModelTester>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTimeZone>
#include <QTimer>
#include <QApplication>

#include <memory>
#include <optional>

using namespace armrehab;
using namespace armrehab::ui;
using armrehab::test::saveScreenshot;
using armrehab::test::ScopedLanguage;

namespace {

const QString kAdminPassword = QStringLiteral("Clinic-key-2026");
const QString kTherapistPassword = QStringLiteral("Therapy-pass-77");

/// A fresh clinic database in a temporary folder, a controllable UTC clock,
/// and the accounts objects on top.
struct Clinic {
    QTemporaryDir dir;
    std::optional<db::Database> database;
    QDateTime now = QDateTime(QDate(2026, 3, 2), QTime(9, 0), Qt::UTC);
    db::UserStoreParams params;
    std::unique_ptr<db::UserStore> store;
    std::unique_ptr<AccountSession> session;
    std::unique_ptr<LoginLogic> login;
    std::unique_ptr<FirstRunLogic> firstRun;

    Clinic() {
        params.passwordLimits = db::PasswordHashLimits::minimum();  // the hash's strength is db's concern; keep the test fast
        params.maxFailedLogins = 3;
        params.lockoutSeconds = 15 * 60;
        database.emplace(db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath(QStringLiteral("clinic.sqlite"))),
                                                {.targetVersion = -1, .backupBeforeMigration = false, .backupDir = {}}));
        auto clock = [this] { return now; };
        store = std::make_unique<db::UserStore>(*database, params, clock);
        session = std::make_unique<AccountSession>(*database);
        login = std::make_unique<LoginLogic>(*store, params, *session, clock);
        firstRun = std::make_unique<FirstRunLogic>(*store, params, *session);
    }

    void createAdministrator() {
        const AccountOutcome made = firstRun->createAdministrator(QStringLiteral("admin"), QStringLiteral("Ana Admin"),
                                                                  kAdminPassword, kAdminPassword);
        QVERIFY2(made.ok, qPrintable(made.message));
    }

    void createTherapist(const QString& name = QStringLiteral("mgarcia"),
                         const QString& fullName = QStringLiteral("María García")) {
        UserAdminModel model(*store, params, *session, [this] { return now; });
        const AccountOutcome made = model.createTherapist(name, fullName, kTherapistPassword,
                                                          kTherapistPassword);
        QVERIFY2(made.ok, qPrintable(made.message));
    }

    int auditCount(const QString& action) const {
        int n = 0;
        for (const auto& e : db::readAudit(*database, std::nullopt)) n += e.action == action ? 1 : 0;
        return n;
    }
};

/// Types `text` as keys (QTest sends ASCII only; other characters are inserted
/// as an input method would).
void typeInto(QLineEdit* edit, const QString& text) {
    edit->clear();
    for (const QChar ch : text) {
        if (ch.unicode() < 128) {
            QTest::keyClicks(edit, QString(ch));
        } else {
            edit->insert(QString(ch));
        }
    }
}

}  // namespace

class AccountsTest : public QObject {
    Q_OBJECT

private slots:
    void first_run_creates_the_administrator_and_logs_them_in() {
        Clinic c;
        QVERIFY(c.firstRun->isNeeded());
        FirstRunDialog dialog(*c.firstRun);
        AccountForm* form = dialog.form();
        QVERIFY(!dialog.createButton()->isEnabled());

        typeInto(form->userNameEdit(), QStringLiteral("admin"));
        typeInto(form->displayNameEdit(), QStringLiteral("Ana Admin"));
        typeInto(form->passwordEdit(), QStringLiteral("short"));
        auto* passwordError = form->findChild<QLabel*>(QStringLiteral("passwordError"));
        QVERIFY(passwordError != nullptr);
        QVERIFY2(passwordError->text().contains(QStringLiteral("5 of at least 10")),
                 qPrintable(QStringLiteral("expected the length message, got '%1'").arg(passwordError->text())));
        auto* rule = form->findChild<QLabel*>(QStringLiteral("passwordRule"));
        QVERIFY(rule->text().contains(QStringLiteral("At least 10 characters")));
        QVERIFY(!dialog.createButton()->isEnabled());

        typeInto(form->passwordEdit(), kAdminPassword);
        typeInto(form->confirmationEdit(), kAdminPassword + QStringLiteral("x"));
        QVERIFY(!dialog.createButton()->isEnabled());
        typeInto(form->confirmationEdit(), kAdminPassword);
        QVERIFY(dialog.createButton()->isEnabled());

        QTest::mouseClick(dialog.createButton(), Qt::LeftButton);
        QCOMPARE(dialog.result(), int(QDialog::Accepted));
        QVERIFY(c.session->isLoggedIn());
        QCOMPARE(c.session->actor().name, QStringLiteral("admin"));
        QVERIFY(c.session->isAdministrator());
        QCOMPARE(c.session->displayName(), QStringLiteral("Ana Admin"));
        QVERIFY(c.session->repository() != nullptr);
        QVERIFY(!c.firstRun->isNeeded());
        QCOMPARE(c.store->userCount(), 1);
        const auto admin = c.store->findUser(QStringLiteral("admin"));
        QVERIFY(admin.has_value());
        QCOMPARE(admin->role, db::Role::Administrator);
        QCOMPARE(c.session->actor().userId, std::optional<qint64>(admin->id));
        QCOMPARE(c.auditCount(QStringLiteral("login")), 1);
    }

    void first_run_is_refused_once_an_account_exists() {
        Clinic c;
        c.createAdministrator();
        c.session->logOut();
        const AccountOutcome again = c.firstRun->createAdministrator(QStringLiteral("other"), QStringLiteral("Other"),
                                                                     kAdminPassword, kAdminPassword);
        QVERIFY(!again.ok);
        QCOMPARE(c.store->userCount(), 1);
    }

    void administrator_creates_a_therapist_who_then_logs_in() {
        Clinic c;
        c.createAdministrator();
        UserAdminModel model(*c.store, c.params, *c.session, [&c] { return c.now; });
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        UserManagementDialog dialog(model);
        QCOMPARE(model.rowCount(), 1);

        AccountFormDialog* form = dialog.newTherapist();
        QVERIFY(form != nullptr);
        QVERIFY(!form->okButton()->isEnabled());
        typeInto(form->form()->userNameEdit(), QStringLiteral("mgarcia"));
        typeInto(form->form()->displayNameEdit(), QStringLiteral("María García"));
        typeInto(form->form()->passwordEdit(), kTherapistPassword);
        typeInto(form->form()->confirmationEdit(), kTherapistPassword);
        QVERIFY(form->okButton()->isEnabled());
        QTest::mouseClick(form->okButton(), Qt::LeftButton);
        QCOMPARE(form->result(), int(QDialog::Accepted));

        QCOMPARE(model.rowCount(), 2);
        const int row = model.rowOf(QStringLiteral("mgarcia"));
        QVERIFY(row >= 0);
        QCOMPARE(model.data(model.index(row, UserAdminModel::Role)).toString(), QStringLiteral("Therapist"));
        QCOMPARE(model.data(model.index(row, UserAdminModel::Status)).toString(), QStringLiteral("Active"));
        QCOMPARE(dialog.currentRow(), row);
        QVERIFY(dialog.message().contains(QStringLiteral("mgarcia")));

        // A second account with the same name is refused with its own message.
        const AccountOutcome duplicate = model.createTherapist(QStringLiteral("mgarcia"), QStringLiteral("Other"),
                                                               kTherapistPassword, kTherapistPassword);
        QVERIFY(!duplicate.ok);
        QVERIFY(duplicate.message.contains(QStringLiteral("taken")));

        c.session->logOut();
        LoginDialog login(*c.login);
        login.show();
        QVERIFY(QTest::qWaitForWindowExposed(&login));
        QCOMPARE(QApplication::focusWidget(), login.userNameEdit());  // ready to type
        typeInto(login.userNameEdit(), QStringLiteral("mgarcia"));
        QTest::keyClick(login.userNameEdit(), Qt::Key_Tab);
        QCOMPARE(QApplication::focusWidget(), login.passwordEdit());
        typeInto(login.passwordEdit(), kTherapistPassword);
        QTest::keyClick(login.passwordEdit(), Qt::Key_Return);  // the default button
        QCOMPARE(login.result(), int(QDialog::Accepted));
        QVERIFY(c.session->isLoggedIn());
        QCOMPARE(c.session->actor().name, QStringLiteral("mgarcia"));
        QCOMPARE(c.session->actor().role, db::Role::Therapist);
        QVERIFY(!c.session->isAdministrator());
        QCOMPARE(c.session->repository()->actor().name, QStringLiteral("mgarcia"));
    }

    void a_therapist_cannot_manage_accounts() {
        Clinic c;
        c.createAdministrator();
        c.createTherapist();
        QVERIFY(c.login->attempt(QStringLiteral("mgarcia"), kTherapistPassword).ok);
        UserAdminModel model(*c.store, c.params, *c.session);
        const AccountOutcome made = model.createTherapist(QStringLiteral("x"), QStringLiteral("X"), kTherapistPassword,
                                                          kTherapistPassword);
        QVERIFY(!made.ok);
        QVERIFY(!c.store->findUser(QStringLiteral("x")).has_value());
    }

    void a_wrong_password_and_an_unknown_user_get_the_same_message() {
        Clinic c;
        c.createAdministrator();
        c.session->logOut();
        const AccountOutcome wrongPassword = c.login->attempt(QStringLiteral("admin"), QStringLiteral("not-the-password"));
        const AccountOutcome unknownUser = c.login->attempt(QStringLiteral("nobody"), kAdminPassword);
        QVERIFY(!wrongPassword.ok);
        QVERIFY(!unknownUser.ok);
        QCOMPARE(wrongPassword.message, unknownUser.message);
        QVERIFY(!wrongPassword.message.contains(QStringLiteral("admin")));
        QVERIFY(!c.session->isLoggedIn());
    }

    void repeated_failures_lock_the_account_with_the_time_left() {
        Clinic c;
        c.createAdministrator();
        c.createTherapist();
        c.session->logOut();
        LoginDialog login(*c.login);
        auto attempt = [&login](const QString& password) {
            typeInto(login.userNameEdit(), QStringLiteral("mgarcia"));
            typeInto(login.passwordEdit(), password);
            QTest::mouseClick(login.logInButton(), Qt::LeftButton);
        };
        // params.maxFailedLogins = 3: two failures are plain failures...
        for (int i = 0; i < 2; ++i) {
            attempt(QStringLiteral("wrong-password-%1").arg(i));
            QVERIFY2(login.message().contains(QStringLiteral("not correct")), qPrintable(login.message()));
            QVERIFY(login.passwordEdit()->text().isEmpty());
        }
        // ...the third locks, for lockoutSeconds = 15 min.
        attempt(QStringLiteral("wrong-password-2"));
        QVERIFY2(login.message().contains(QStringLiteral("locked after 3 failed log-ins")) &&
                     login.message().contains(QStringLiteral("15 min")),
                 qPrintable(QStringLiteral("expected the locked message with 15 min, got '%1'").arg(login.message())));
        // Even the right password is refused while locked; the time left shrinks.
        c.now = c.now.addSecs(10 * 60);
        attempt(kTherapistPassword);
        QVERIFY2(login.message().contains(QStringLiteral("5 min")), qPrintable(login.message()));
        QVERIFY(!c.session->isLoggedIn());
        QCOMPARE(login.result(), int(QDialog::Rejected));
        // After the lockout the right password works.
        c.now = c.now.addSecs(5 * 60 + 1);
        attempt(kTherapistPassword);
        QVERIFY2(c.session->isLoggedIn(), qPrintable(login.message()));
        QCOMPARE(c.session->actor().name, QStringLiteral("mgarcia"));
    }

    void an_administrator_lifts_a_lockout() {
        Clinic c;
        c.createAdministrator();
        c.createTherapist();
        for (int i = 0; i < 3; ++i) (void)c.login->attempt(QStringLiteral("mgarcia"), QStringLiteral("wrong-one-xx"));
        UserAdminModel model(*c.store, c.params, *c.session, [&c] { return c.now; });
        const int row = model.rowOf(QStringLiteral("mgarcia"));
        QVERIFY(model.isLocked(row));
        QVERIFY(model.data(model.index(row, UserAdminModel::Status)).toString().startsWith(QStringLiteral("Locked")));
        UserManagementDialog dialog(model);
        dialog.selectUser(QStringLiteral("mgarcia"));
        QVERIFY(dialog.unlockButton()->isEnabled());
        QTest::mouseClick(dialog.unlockButton(), Qt::LeftButton);
        QVERIFY(!model.isLocked(model.rowOf(QStringLiteral("mgarcia"))));
        c.session->logOut();
        QVERIFY(c.login->attempt(QStringLiteral("mgarcia"), kTherapistPassword).ok);
    }

    void a_deactivated_account_cannot_log_in_until_reactivated() {
        Clinic c;
        c.createAdministrator();
        c.createTherapist();
        UserAdminModel model(*c.store, c.params, *c.session, [&c] { return c.now; });
        UserManagementDialog dialog(model);
        dialog.selectUser(QStringLiteral("mgarcia"));
        QCOMPARE(dialog.activeButton()->text(), QStringLiteral("&Deactivate"));
        QTest::mouseClick(dialog.activeButton(), Qt::LeftButton);
        const int row = model.rowOf(QStringLiteral("mgarcia"));
        QCOMPARE(model.data(model.index(row, UserAdminModel::Status)).toString(), QStringLiteral("Deactivated"));
        QCOMPARE(dialog.activeButton()->text(), QStringLiteral("Re&activate"));
        QVERIFY(!c.store->findUser(QStringLiteral("mgarcia"))->active);

        const db::Actor admin = c.session->actor();
        c.session->logOut();
        const AccountOutcome refused = c.login->attempt(QStringLiteral("mgarcia"), kTherapistPassword);
        QVERIFY(!refused.ok);
        QCOMPARE(refused.reason, std::optional(db::AuthenticationError::Reason::Inactive));
        QVERIFY2(refused.message.contains(QStringLiteral("deactivated")), qPrintable(refused.message));
        QVERIFY(!c.session->isLoggedIn());

        c.session->logIn(admin, QStringLiteral("Ana Admin"));
        QCOMPARE(model.setActive(model.rowOf(QStringLiteral("mgarcia")), true).ok, true);
        c.session->logOut();
        QVERIFY(c.login->attempt(QStringLiteral("mgarcia"), kTherapistPassword).ok);
    }

    void an_administrator_cannot_deactivate_their_own_account() {
        Clinic c;
        c.createAdministrator();
        UserAdminModel model(*c.store, c.params, *c.session);
        const AccountOutcome self = model.setActive(model.rowOf(QStringLiteral("admin")), false);
        QVERIFY(!self.ok);
        QVERIFY(c.store->findUser(QStringLiteral("admin"))->active);
    }

    void a_reset_password_replaces_the_old_one() {
        Clinic c;
        c.createAdministrator();
        c.createTherapist();
        UserAdminModel model(*c.store, c.params, *c.session);
        UserManagementDialog dialog(model);
        dialog.selectUser(QStringLiteral("mgarcia"));
        AccountFormDialog* reset = dialog.resetPassword();
        QVERIFY(reset != nullptr);
        // The password may not contain the account's name.
        typeInto(reset->form()->passwordEdit(), QStringLiteral("mgarcia-2026-x"));
        typeInto(reset->form()->confirmationEdit(), QStringLiteral("mgarcia-2026-x"));
        QVERIFY(!reset->okButton()->isEnabled());
        const QString fresh = QStringLiteral("Fresh-secret-42");
        typeInto(reset->form()->passwordEdit(), fresh);
        typeInto(reset->form()->confirmationEdit(), fresh);
        QVERIFY(reset->okButton()->isEnabled());
        QTest::mouseClick(reset->okButton(), Qt::LeftButton);
        c.session->logOut();
        QVERIFY(!c.login->attempt(QStringLiteral("mgarcia"), kTherapistPassword).ok);
        QVERIFY(c.login->attempt(QStringLiteral("mgarcia"), fresh).ok);
    }

    void the_idle_lock_fires_after_the_idle_time_and_not_before() {
        qint64 nowMs = 1'000'000;
        IdleMonitor monitor([&nowMs] { return nowMs; });
        monitor.setTimeoutMinutes(10);  // the settings' default
        QSignalSpy fired(&monitor, &IdleMonitor::idleTimeout);
        monitor.start();
        nowMs += 10 * 60'000 - 1;
        monitor.check();
        QCOMPARE(fired.count(), 0);

        // Input anywhere in the application restarts the idle time.
        QLineEdit field;
        field.show();
        const qint64 before = monitor.activityCount();
        QTest::keyClick(&field, Qt::Key_A);
        QVERIFY2(monitor.activityCount() > before, "expected the key press to count as activity");
        QCOMPARE(monitor.idleMs(), 0);
        nowMs += 10 * 60'000 - 1;
        monitor.check();
        QCOMPARE(fired.count(), 0);
        nowMs += 1;
        monitor.check();
        QCOMPARE(fired.count(), 1);
        // Once per start: no repeated signals while the lock is shown.
        nowMs += 60'000;
        monitor.check();
        QCOMPARE(fired.count(), 1);
        QVERIFY(!monitor.isRunning());
    }

    void the_idle_lock_is_driven_by_its_timer() {
        qint64 nowMs = 0;
        IdleMonitor monitor([&nowMs] { return nowMs; });
        monitor.setTimeoutMinutes(10);
        monitor.setCheckIntervalMs(5);
        QSignalSpy fired(&monitor, &IdleMonitor::idleTimeout);
        monitor.start();
        // Many timer ticks without the test clock moving: nothing fires.
        QTest::qWait(50);
        QCOMPARE(fired.count(), 0);
        nowMs = 10 * 60'000;
        QTRY_COMPARE(fired.count(), 1);
    }

    void locking_and_unlocking_keeps_or_switches_the_user() {
        Clinic c;
        c.createAdministrator();
        c.createTherapist();
        const db::Actor admin = c.session->actor();
        QSignalSpy loggedOut(c.session.get(), &AccountSession::loggedOut);
        c.session->lock();
        QCOMPARE(c.login->mode(), LoginLogic::Mode::Unlock);
        {
            LoginDialog dialog(*c.login);
            dialog.show();
            QCOMPARE(dialog.userNameEdit()->text(), QStringLiteral("admin"));
            dialog.reject();  // Escape must not bypass the lock
            QVERIFY(dialog.isVisible());
            typeInto(dialog.passwordEdit(), kAdminPassword);
            QTest::mouseClick(dialog.logInButton(), Qt::LeftButton);
            QCOMPARE(dialog.result(), int(QDialog::Accepted));
        }
        QVERIFY(!c.session->isLocked());
        QCOMPARE(c.session->actor().userId, admin.userId);
        QCOMPARE(loggedOut.count(), 0);

        // A different user at the locked screen logs the first one out.
        c.session->lock();
        QSignalSpy switched(c.login.get(), &LoginLogic::userSwitched);
        QVERIFY(c.login->attempt(QStringLiteral("mgarcia"), kTherapistPassword).ok);
        QCOMPARE(loggedOut.count(), 1);
        QCOMPARE(switched.count(), 1);
        QCOMPARE(switched.at(0).at(0).toString(), QStringLiteral("admin"));
        QCOMPARE(c.session->actor().name, QStringLiteral("mgarcia"));
        QVERIFY(!c.session->isLocked());
    }

    void the_controller_locks_when_idle() {
        Clinic c;
        c.createAdministrator();
        c.session->logOut();
        qint64 nowMs = 0;
        AccountsController controller(*c.database, c.params, nullptr, [&nowMs] { return nowMs; });
        QVERIFY(controller.loginLogic().attempt(QStringLiteral("admin"), kAdminPassword).ok);
        QVERIFY(controller.idleMonitor().isRunning());
        QVERIFY(controller.manageUsersAction()->isEnabled());
        controller.setIdleLockMinutes(3);
        controller.idleMonitor().start();
        QSignalSpy locked(&controller.session(), &AccountSession::locked);
        // lockNow() shows a modal dialog: answer it once it is up.
        QTimer::singleShot(0, [&] {
            auto* dialog = qobject_cast<LoginDialog*>(QApplication::activeModalWidget());
            QVERIFY(dialog != nullptr);
            QCOMPARE(locked.count(), 1);
            typeInto(dialog->passwordEdit(), kAdminPassword);
            QTest::mouseClick(dialog->logInButton(), Qt::LeftButton);
        });
        nowMs = 3 * 60'000 - 1;
        controller.idleMonitor().check();
        QCOMPARE(locked.count(), 0);
        nowMs = 3 * 60'000;
        controller.idleMonitor().check();  // fires → lockNow() → the dialog → unlocked
        QCOMPARE(locked.count(), 1);
        QVERIFY(!controller.session().isLocked());
        QVERIFY(controller.idleMonitor().isRunning());
    }

    void screenshots() {
        for (const QString& language : {QStringLiteral("en"), QStringLiteral("es")}) {
            ScopedLanguage scoped(language);
            Clinic c;
            {
                FirstRunDialog dialog(*c.firstRun);
                typeInto(dialog.form()->userNameEdit(), QStringLiteral("admin"));
                typeInto(dialog.form()->displayNameEdit(), QStringLiteral("Ana Admin"));
                typeInto(dialog.form()->passwordEdit(), QStringLiteral("short"));
                QVERIFY(!saveScreenshot(&dialog, QStringLiteral("accounts-first-run-") + language).isEmpty());
            }
            c.createAdministrator();
            c.createTherapist();
            c.createTherapist(QStringLiteral("jlopez"), QStringLiteral("José López Muñoz"));
            for (int i = 0; i < 3; ++i) (void)c.login->attempt(QStringLiteral("jlopez"), QStringLiteral("wrong-pw-xxxx"));
            {
                UserAdminModel model(*c.store, c.params, *c.session, [&c] { return c.now; });
                QVERIFY(model.setActive(model.rowOf(QStringLiteral("mgarcia")), false).ok);
                UserManagementDialog dialog(model);
                dialog.selectUser(QStringLiteral("jlopez"));
                QVERIFY(!saveScreenshot(&dialog, QStringLiteral("accounts-user-management-") + language).isEmpty());
            }
            c.session->logOut();
            {
                LoginDialog dialog(*c.login);
                QVERIFY(!saveScreenshot(&dialog, QStringLiteral("accounts-login-") + language).isEmpty());
                typeInto(dialog.userNameEdit(), QStringLiteral("jlopez"));
                typeInto(dialog.passwordEdit(), QStringLiteral("x"));
                dialog.accept();
                QVERIFY(!saveScreenshot(&dialog, QStringLiteral("accounts-login-locked-") + language).isEmpty());
            }
            QVERIFY(c.login->attempt(QStringLiteral("admin"), kAdminPassword).ok);
            c.session->lock();
            {
                LoginDialog dialog(*c.login);
                QVERIFY(!saveScreenshot(&dialog, QStringLiteral("accounts-unlock-") + language).isEmpty());
            }
        }
    }
};

ARMREHAB_WIDGET_QTEST_MAIN(AccountsTest)
#include "accounts_test.moc"
