// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The accounts feature's widgets; they only show the logic of accounts_logic.h.
//  * LoginDialog: log in, or unlock a locked screen (same user resumes,
//    another user logs the first out; cannot be dismissed while locked).
//  * FirstRunDialog: creates the administrator on a database without accounts.
//  * UserManagementDialog: administrators create therapists, deactivate or
//    reactivate accounts, reset passwords and lift lockouts.

#include "ui/accounts/accounts_logic.h"

#include <QDialog>

#include <functional>

class QDialogButtonBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QTableView;

namespace armrehab::ui {

/// User name, full name, password (with the rule next to it) and its
/// confirmation, with each field's message underneath. `withIdentity` false
/// shows the two password fields only (resetting a password).
class AccountForm : public QWidget {
    Q_OBJECT
public:
    AccountForm(const db::UserStoreParams& params, bool withIdentity, QWidget* parent = nullptr);

    QString userName() const;
    QString displayName() const;
    QString password() const;
    QString confirmation() const;
    /// For a password reset: the account's name (the password may not contain it).
    void setFixedUserName(const QString& username) { m_fixedUserName = username; revalidate(); }

    /// The problems of the fields; messages appear under fields already edited
    /// (or under all after showAllProblems()).
    const std::vector<AccountFieldProblem>& problems() const { return m_problems; }
    bool isValid() const { return m_problems.empty(); }
    void showAllProblems();

    QLineEdit* userNameEdit() const { return m_userName; }
    QLineEdit* displayNameEdit() const { return m_displayName; }
    QLineEdit* passwordEdit() const { return m_password; }
    QLineEdit* confirmationEdit() const { return m_confirmation; }

signals:
    void validityChanged(bool valid);

private:
    void revalidate();

    db::UserStoreParams m_params;
    bool m_withIdentity;
    QString m_fixedUserName;
    bool m_showAll = false;
    std::vector<AccountFieldProblem> m_problems;
    QLineEdit* m_userName = nullptr;
    QLineEdit* m_displayName = nullptr;
    QLineEdit* m_password = nullptr;
    QLineEdit* m_confirmation = nullptr;
    QLabel* m_userNameError = nullptr;
    QLabel* m_displayNameError = nullptr;
    QLabel* m_passwordError = nullptr;
    QLabel* m_confirmationError = nullptr;
};

class LoginDialog : public QDialog {
    Q_OBJECT
public:
    explicit LoginDialog(LoginLogic& logic, QWidget* parent = nullptr);

    QLineEdit* userNameEdit() const { return m_userName; }
    QLineEdit* passwordEdit() const { return m_password; }
    /// The message of the last failed attempt (empty before any).
    QString message() const;
    QPushButton* logInButton() const { return m_logIn; }

    void accept() override;
    /// In unlock mode the dialog cannot be dismissed (the screen stays locked).
    void reject() override;

private:
    LoginLogic& m_logic;
    QLineEdit* m_userName = nullptr;
    QLineEdit* m_password = nullptr;
    QLabel* m_message = nullptr;
    QPushButton* m_logIn = nullptr;
};

class FirstRunDialog : public QDialog {
    Q_OBJECT
public:
    explicit FirstRunDialog(FirstRunLogic& logic, QWidget* parent = nullptr);

    AccountForm* form() const { return m_form; }
    QPushButton* createButton() const { return m_create; }
    QString message() const;
    void accept() override;

private:
    FirstRunLogic& m_logic;
    AccountForm* m_form = nullptr;
    QLabel* m_message = nullptr;
    QPushButton* m_create = nullptr;
};

/// A new therapist's account, or a new password: an AccountForm with OK/Cancel.
class AccountFormDialog : public QDialog {
    Q_OBJECT
public:
    using Apply = std::function<AccountOutcome(const AccountForm&)>;
    /// `apply` runs on OK; the dialog closes when it succeeds and otherwise
    /// shows its message and stays open.
    AccountFormDialog(const db::UserStoreParams& params, bool withIdentity, const QString& title,
                      const QString& introduction, const QString& okText, Apply apply, QWidget* parent = nullptr);
    AccountForm* form() const { return m_form; }
    QPushButton* okButton() const { return m_ok; }
    QString message() const;
    void accept() override;

private:
    Apply m_apply;
    AccountForm* m_form = nullptr;
    QLabel* m_message = nullptr;
    QPushButton* m_ok = nullptr;
};

class UserManagementDialog : public QDialog {
    Q_OBJECT
public:
    explicit UserManagementDialog(UserAdminModel& model, QWidget* parent = nullptr);

    QTableView* table() const { return m_table; }
    QString message() const;
    QPushButton* newButton() const { return m_new; }
    QPushButton* activeButton() const { return m_active; }
    QPushButton* passwordButton() const { return m_password; }
    QPushButton* unlockButton() const { return m_unlock; }

    /// Selected row, or -1.
    int currentRow() const;
    void selectUser(const QString& username);

    /// The actions behind the buttons. The two with a form open it
    /// (window-modal, deleted on close) and return it.
    AccountFormDialog* newTherapist();
    AccountFormDialog* resetPassword();
    void toggleActive();
    void unlockSelected();

private:
    void updateButtons();
    void showOutcome(const AccountOutcome& outcome, const QString& success);

    UserAdminModel& m_model;
    QTableView* m_table = nullptr;
    QLabel* m_message = nullptr;
    QPushButton* m_new = nullptr;
    QPushButton* m_active = nullptr;
    QPushButton* m_password = nullptr;
    QPushButton* m_unlock = nullptr;
};

}  // namespace armrehab::ui
