// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/accounts/account_dialogs.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QKeySequence>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

namespace armrehab::ui {
namespace {

QLabel* makeErrorLabel(QWidget* parent, const QString& objectName) {
    auto* label = new QLabel(parent);
    label->setObjectName(objectName);
    label->setWordWrap(true);
    label->setStyleSheet(QStringLiteral("color: #b00020;"));
    label->setVisible(false);
    return label;
}

QWidget* stacked(QWidget* parent, std::initializer_list<QWidget*> widgets) {
    auto* box = new QWidget(parent);
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    for (QWidget* w : widgets) layout->addWidget(w);
    return box;
}

void setMessage(QLabel* label, const QString& text) {
    label->setText(text);
    label->setVisible(!text.isEmpty());
}

}  // namespace

// --- AccountForm --------------------------------------------------------------------------

AccountForm::AccountForm(const db::UserStoreParams& params, bool withIdentity, QWidget* parent)
    : QWidget(parent), m_params(params), m_withIdentity(withIdentity) {
    auto* form = new QFormLayout(this);
    form->setContentsMargins(0, 0, 0, 0);
    m_userName = new QLineEdit(this);
    m_userName->setObjectName(QStringLiteral("userName"));
    m_displayName = new QLineEdit(this);
    m_displayName->setObjectName(QStringLiteral("displayName"));
    m_password = new QLineEdit(this);
    m_password->setObjectName(QStringLiteral("password"));
    m_password->setEchoMode(QLineEdit::Password);
    m_confirmation = new QLineEdit(this);
    m_confirmation->setObjectName(QStringLiteral("confirmation"));
    m_confirmation->setEchoMode(QLineEdit::Password);
    m_userNameError = makeErrorLabel(this, QStringLiteral("userNameError"));
    m_displayNameError = makeErrorLabel(this, QStringLiteral("displayNameError"));
    m_passwordError = makeErrorLabel(this, QStringLiteral("passwordError"));
    m_confirmationError = makeErrorLabel(this, QStringLiteral("confirmationError"));
    auto* rule = new QLabel(passwordRuleText(params), this);
    rule->setObjectName(QStringLiteral("passwordRule"));
    rule->setWordWrap(true);

    if (withIdentity) {
        m_userName->setPlaceholderText(tr("e.g. mgarcia"));
        form->addRow(tr("&User name:"), stacked(this, {m_userName, m_userNameError}));
        form->addRow(tr("&Full name:"), stacked(this, {m_displayName, m_displayNameError}));
    } else {
        m_userName->hide();
        m_displayName->hide();
        m_userNameError->hide();
        m_displayNameError->hide();
    }
    form->addRow(tr("&Password:"), stacked(this, {m_password, rule, m_passwordError}));
    form->addRow(tr("&Repeat password:"), stacked(this, {m_confirmation, m_confirmationError}));
    if (withIdentity) {
        setTabOrder(m_userName, m_displayName);
        setTabOrder(m_displayName, m_password);
    }
    setTabOrder(m_password, m_confirmation);

    for (QLineEdit* edit : {m_userName, m_displayName, m_password, m_confirmation}) {
        connect(edit, &QLineEdit::textChanged, this, [this, edit] {
            edit->setProperty("edited", true);
            revalidate();
        });
    }
    revalidate();
}

QString AccountForm::userName() const { return m_withIdentity ? m_userName->text().trimmed() : m_fixedUserName; }
QString AccountForm::displayName() const { return m_displayName->text().trimmed(); }
QString AccountForm::password() const { return m_password->text(); }
QString AccountForm::confirmation() const { return m_confirmation->text(); }

void AccountForm::showAllProblems() {
    m_showAll = true;
    revalidate();
}

void AccountForm::revalidate() {
    const bool wasValid = m_problems.empty();
    m_problems = m_withIdentity
                     ? newAccountProblems(m_params, m_userName->text(), displayName(), password(), confirmation())
                     : passwordProblems(m_params, m_fixedUserName, password(), confirmation());
    using F = AccountFieldProblem::Field;
    const std::pair<F, std::pair<QLabel*, QLineEdit*>> rows[] = {
        {F::UserName, {m_userNameError, m_userName}},
        {F::DisplayName, {m_displayNameError, m_displayName}},
        {F::Password, {m_passwordError, m_password}},
        // The confirmation's message waits until something was typed in it.
        {F::Confirmation, {m_confirmationError, m_confirmation}}};
    for (const auto& [field, widgets] : rows) {
        const auto& [label, edit] = widgets;
        QString text;
        for (const auto& p : m_problems) {
            if (p.field == field) text = p.message;
        }
        const bool show = m_showAll || edit->property("edited").toBool();
        setMessage(label, show ? text : QString());
    }
    if (wasValid != m_problems.empty()) emit validityChanged(m_problems.empty());
}

// --- LoginDialog ----------------------------------------------------------------------------

LoginDialog::LoginDialog(LoginLogic& logic, QWidget* parent) : QDialog(parent), m_logic(logic) {
    setObjectName(QStringLiteral("loginDialog"));
    const bool unlock = logic.mode() == LoginLogic::Mode::Unlock;
    setWindowTitle(unlock ? tr("Screen locked — ArmRehab") : tr("Log in — ArmRehab"));
    auto* intro = new QLabel(this);
    intro->setObjectName(QStringLiteral("introduction"));
    intro->setWordWrap(true);
    intro->setText(unlock ? tr("The session of %1 is locked. Enter the password to continue, or log in as another "
                               "user (this logs %1 out).")
                                .arg(logic.lockedUserName())
                          : tr("Log in with your ArmRehab account."));
    m_userName = new QLineEdit(this);
    m_userName->setObjectName(QStringLiteral("userName"));
    m_password = new QLineEdit(this);
    m_password->setObjectName(QStringLiteral("password"));
    m_password->setEchoMode(QLineEdit::Password);
    m_message = makeErrorLabel(this, QStringLiteral("message"));
    m_message->setAccessibleName(tr("Log-in message"));

    auto* form = new QFormLayout;
    form->addRow(tr("&User name:"), m_userName);
    form->addRow(tr("&Password:"), m_password);

    auto* buttons = new QDialogButtonBox(this);
    m_logIn = buttons->addButton(unlock ? tr("&Unlock") : tr("&Log in"), QDialogButtonBox::AcceptRole);
    m_logIn->setObjectName(QStringLiteral("logIn"));
    m_logIn->setDefault(true);
    if (!unlock) buttons->addButton(QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(intro);
    layout->addLayout(form);
    layout->addWidget(m_message);
    layout->addWidget(buttons);
    setTabOrder(m_userName, m_password);
    setTabOrder(m_password, buttons);

    setMinimumWidth(fontMetrics().averageCharWidth() * 55);
    if (unlock) {
        m_userName->setText(logic.lockedUserName());
        m_password->setFocus();
    } else {
        m_userName->setFocus();
    }
}

QString LoginDialog::message() const { return m_message->text(); }

void LoginDialog::accept() {
    const AccountOutcome outcome = m_logic.attempt(m_userName->text(), m_password->text());
    if (outcome.ok) {
        m_password->clear();
        setMessage(m_message, {});
        QDialog::accept();
        return;
    }
    setMessage(m_message, outcome.message);
    m_password->clear();
    m_password->setFocus();
}

void LoginDialog::reject() {
    if (m_logic.mode() == LoginLogic::Mode::Unlock) return;
    QDialog::reject();
}

// --- FirstRunDialog ---------------------------------------------------------------------------

FirstRunDialog::FirstRunDialog(FirstRunLogic& logic, QWidget* parent) : QDialog(parent), m_logic(logic) {
    setObjectName(QStringLiteral("firstRunDialog"));
    setWindowTitle(tr("Welcome to ArmRehab"));
    auto* intro = new QLabel(
        tr("This database has no accounts yet. Create the administrator: the administrator adds the therapists "
           "and can reset their passwords."),
        this);
    intro->setObjectName(QStringLiteral("introduction"));
    intro->setWordWrap(true);
    m_form = new AccountForm(logic.params(), true, this);
    m_message = makeErrorLabel(this, QStringLiteral("message"));
    auto* buttons = new QDialogButtonBox(this);
    m_create = buttons->addButton(tr("&Create administrator"), QDialogButtonBox::AcceptRole);
    m_create->setObjectName(QStringLiteral("create"));
    m_create->setDefault(true);
    buttons->addButton(QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    m_create->setEnabled(m_form->isValid());
    connect(m_form, &AccountForm::validityChanged, m_create, &QPushButton::setEnabled);

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(intro);
    layout->addWidget(m_form);
    layout->addWidget(m_message);
    layout->addWidget(buttons);
    setMinimumWidth(fontMetrics().averageCharWidth() * 60);
    m_form->userNameEdit()->setFocus();
}

QString FirstRunDialog::message() const { return m_message->text(); }

void FirstRunDialog::accept() {
    if (!m_form->isValid()) {
        m_form->showAllProblems();
        return;
    }
    const AccountOutcome outcome = m_logic.createAdministrator(m_form->userName(), m_form->displayName(),
                                                               m_form->password(), m_form->confirmation());
    if (!outcome.ok) {
        setMessage(m_message, outcome.message);
        return;
    }
    QDialog::accept();
}

// --- AccountFormDialog ----------------------------------------------------------------------------

AccountFormDialog::AccountFormDialog(const db::UserStoreParams& params, bool withIdentity, const QString& title,
                                     const QString& introduction, const QString& okText, Apply apply,
                                     QWidget* parent)
    : QDialog(parent), m_apply(std::move(apply)) {
    setObjectName(QStringLiteral("accountFormDialog"));
    setWindowTitle(title);
    auto* intro = new QLabel(introduction, this);
    intro->setWordWrap(true);
    m_form = new AccountForm(params, withIdentity, this);
    m_message = makeErrorLabel(this, QStringLiteral("message"));
    auto* buttons = new QDialogButtonBox(this);
    m_ok = buttons->addButton(okText, QDialogButtonBox::AcceptRole);
    m_ok->setDefault(true);
    buttons->addButton(QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    m_ok->setEnabled(m_form->isValid());
    connect(m_form, &AccountForm::validityChanged, m_ok, &QPushButton::setEnabled);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(intro);
    layout->addWidget(m_form);
    layout->addWidget(m_message);
    layout->addWidget(buttons);
    (withIdentity ? m_form->userNameEdit() : m_form->passwordEdit())->setFocus();
}

QString AccountFormDialog::message() const { return m_message->text(); }

void AccountFormDialog::accept() {
    if (!m_form->isValid()) {
        m_form->showAllProblems();
        return;
    }
    const AccountOutcome outcome = m_apply(*m_form);
    if (!outcome.ok) {
        setMessage(m_message, outcome.message);
        return;
    }
    QDialog::accept();
}

// --- UserManagementDialog -----------------------------------------------------------------------

UserManagementDialog::UserManagementDialog(UserAdminModel& model, QWidget* parent)
    : QDialog(parent), m_model(model) {
    setObjectName(QStringLiteral("userManagementDialog"));
    setWindowTitle(tr("Accounts — ArmRehab"));
    m_table = new QTableView(this);
    m_table->setObjectName(QStringLiteral("users"));
    m_table->setModel(&m_model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->setAccessibleName(tr("Accounts"));

    m_new = new QPushButton(tr("&New therapist…"), this);
    m_new->setObjectName(QStringLiteral("newTherapist"));
    m_new->setToolTip(tr("Create a therapist account (%1)").arg(QKeySequence(QKeySequence::New).toString(QKeySequence::NativeText)));
    m_password = new QPushButton(tr("&Reset password…"), this);
    m_password->setObjectName(QStringLiteral("resetPassword"));
    m_active = new QPushButton(tr("&Deactivate"), this);
    m_active->setObjectName(QStringLiteral("toggleActive"));
    m_unlock = new QPushButton(tr("Un&lock"), this);
    m_unlock->setObjectName(QStringLiteral("unlock"));
    auto* newAction = new QAction(this);
    newAction->setShortcut(QKeySequence::New);
    connect(newAction, &QAction::triggered, this, [this] { newTherapist(); });
    addAction(newAction);

    m_message = new QLabel(this);
    m_message->setObjectName(QStringLiteral("message"));
    m_message->setWordWrap(true);

    auto* side = new QVBoxLayout;
    side->addWidget(m_new);
    side->addWidget(m_password);
    side->addWidget(m_active);
    side->addWidget(m_unlock);
    side->addStretch(1);
    auto* body = new QHBoxLayout;
    body->addWidget(m_table, 1);
    body->addLayout(side);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(body, 1);
    layout->addWidget(m_message);
    layout->addWidget(buttons);

    connect(m_new, &QPushButton::clicked, this, [this] { newTherapist(); });
    connect(m_password, &QPushButton::clicked, this, [this] { resetPassword(); });
    connect(m_active, &QPushButton::clicked, this, &UserManagementDialog::toggleActive);
    connect(m_unlock, &QPushButton::clicked, this, &UserManagementDialog::unlockSelected);
    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            &UserManagementDialog::updateButtons);
    connect(&m_model, &QAbstractItemModel::modelReset, this, &UserManagementDialog::updateButtons);
    setTabOrder(m_table, m_new);
    setTabOrder(m_new, m_password);
    setTabOrder(m_password, m_active);
    setTabOrder(m_active, m_unlock);
    if (m_model.rowCount() > 0) m_table->selectRow(0);
    updateButtons();
    // Room for the four columns (Spanish is longer), in font units.
    m_table->setMinimumSize(fontMetrics().averageCharWidth() * 75, fontMetrics().height() * 14);
}

QString UserManagementDialog::message() const { return m_message->text(); }

int UserManagementDialog::currentRow() const {
    const QModelIndex current = m_table->selectionModel()->currentIndex();
    return current.isValid() ? current.row() : -1;
}

void UserManagementDialog::selectUser(const QString& username) {
    const int row = m_model.rowOf(username);
    if (row >= 0) {
        m_table->selectRow(row);
        m_table->selectionModel()->setCurrentIndex(m_model.index(row, 0),
                                                   QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    }
    updateButtons();
}

void UserManagementDialog::updateButtons() {
    const int row = currentRow();
    const bool any = row >= 0 && row < m_model.rowCount();
    m_password->setEnabled(any);
    m_active->setEnabled(any);
    m_unlock->setEnabled(any && m_model.isLocked(row));
    m_active->setText(any && !m_model.userAt(row).active ? tr("Re&activate") : tr("&Deactivate"));
}

void UserManagementDialog::showOutcome(const AccountOutcome& outcome, const QString& success) {
    m_message->setStyleSheet(outcome.ok ? QString() : QStringLiteral("color: #b00020;"));
    m_message->setText(outcome.ok ? success : outcome.message);
}

AccountFormDialog* UserManagementDialog::newTherapist() {
    auto* dialog = new AccountFormDialog(
        m_model.params(), true, tr("New therapist — ArmRehab"),
        tr("The therapist logs in with this user name and password; tell them the password in person."),
        tr("&Create account"),
        [this](const AccountForm& form) {
            const AccountOutcome outcome =
                m_model.createTherapist(form.userName(), form.displayName(), form.password(), form.confirmation());
            if (outcome.ok) {
                selectUser(form.userName());
                showOutcome(outcome, tr("Account %1 created.").arg(form.userName()));
            }
            return outcome;
        },
        this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open();
    return dialog;
}

AccountFormDialog* UserManagementDialog::resetPassword() {
    const int row = currentRow();
    if (row < 0) {
        showOutcome({false, tr("Select an account first."), std::nullopt}, {});
        return nullptr;
    }
    const QString username = m_model.userAt(row).username;
    auto* dialog = new AccountFormDialog(
        m_model.params(), false, tr("Reset password — ArmRehab"),
        tr("New password for %1. Their failed log-ins are cleared.").arg(username), tr("&Set password"),
        [this, username](const AccountForm& form) {
            const AccountOutcome outcome =
                m_model.resetPassword(m_model.rowOf(username), form.password(), form.confirmation());
            if (outcome.ok) {
                selectUser(username);
                showOutcome(outcome, tr("Password of %1 changed.").arg(username));
            }
            return outcome;
        },
        this);
    dialog->form()->setFixedUserName(username);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->open();
    return dialog;
}

void UserManagementDialog::toggleActive() {
    const int row = currentRow();
    if (row < 0) return;
    const QString username = m_model.userAt(row).username;
    const bool activate = !m_model.userAt(row).active;
    const AccountOutcome outcome = m_model.setActive(row, activate);
    selectUser(username);
    showOutcome(outcome, activate ? tr("Account %1 reactivated.").arg(username)
                                  : tr("Account %1 deactivated: it can no longer log in.").arg(username));
}

void UserManagementDialog::unlockSelected() {
    const int row = currentRow();
    if (row < 0) return;
    const QString username = m_model.userAt(row).username;
    const AccountOutcome outcome = m_model.unlock(row);
    selectUser(username);
    showOutcome(outcome, tr("Account %1 unlocked.").arg(username));
}

}  // namespace armrehab::ui
