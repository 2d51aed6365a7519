// SPDX-License-Identifier: GPL-3.0-or-later
// The patients feature on a real SQLite file, driven as a therapist would:
// searching as they type (accents and case ignored), filtering by affected
// side, sorting, the editor's validation next to the fields (Save disabled),
// undo/redo of single field edits by keyboard, saving through the audited
// repository as the logged-in therapist, and the session history opening a
// session. Screenshots in English and Spanish.
#include "widget_test_support.h"

#include "ui/accounts/account_session.h"
#include "ui/accounts/accounts_logic.h"
#include "ui/patients/patient_browser.h"
#include "ui/patients/patient_editor.h"
#include "ui/patients/patient_widgets.h"

#include "db/audit.h"
#include "db/database.h"
#include "db/repository.h"
#include "db/schema.h"
#include "db/users.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QComboBox>
#include <QDateEdit>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTimeZone>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

using namespace armrehab;
using namespace armrehab::ui;
using armrehab::test::saveScreenshot;
using armrehab::test::ScopedLanguage;
using Field = PatientEditor::Field;

namespace {

/// A clinic database with one logged-in therapist (a real account, so the
/// audit log carries its user id).
struct Clinic {
    QTemporaryDir dir;
    std::optional<db::Database> database;
    db::Actor therapist;
    std::unique_ptr<db::Repository> repository;

    Clinic() {
        database.emplace(db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath(QStringLiteral("clinic.sqlite"))),
                                                {.targetVersion = -1, .backupBeforeMigration = false, .backupDir = {}}));
        db::UserStoreParams params;
        params.passwordLimits = db::PasswordHashLimits::minimum();  // fast hashes: the strength is db's concern
        db::UserStore store(*database, params);
        const qint64 adminId = store.createUser(std::nullopt, QStringLiteral("admin"), QStringLiteral("Admin"),
                                                db::Role::Administrator, QStringLiteral("Clinic-key-2026"));
        const db::Actor admin{adminId, QStringLiteral("admin"), db::Role::Administrator};
        store.createUser(admin, QStringLiteral("mgarcia"), QStringLiteral("María García"), db::Role::Therapist,
                         QStringLiteral("Therapy-pass-77"));
        therapist = store.authenticate(QStringLiteral("mgarcia"), QStringLiteral("Therapy-pass-77"));
        repository = std::make_unique<db::Repository>(*database, therapist);
    }

    qint64 add(const QString& record, const QString& family, const QString& given, const QString& side,
               QDate birth = {}) {
        db::Patient p;
        p.recordNumber = record;
        p.familyName = family;
        p.givenName = given;
        p.affectedSide = side;
        p.dateOfBirth = birth;
        return repository->addPatient(p);
    }

    void addSeveral() {
        add(QStringLiteral("HC-2"), QStringLiteral("Muñoz"), QStringLiteral("José"), QStringLiteral("left"),
            QDate(1950, 4, 12));
        add(QStringLiteral("HC-10"), QStringLiteral("García"), QStringLiteral("María"), QStringLiteral("right"),
            QDate(1962, 11, 3));
        add(QStringLiteral("HC-7"), QStringLiteral("Ortega"), QStringLiteral("Josefina"), QStringLiteral("left"),
            QDate(1971, 1, 30));
        add(QStringLiteral("HC-31"), QStringLiteral("Álvarez"), QStringLiteral("Íñigo"), QStringLiteral("both"));
        add(QStringLiteral("HC-5"), QStringLiteral("O'Brien"), QStringLiteral("Seán"), QStringLiteral("right"),
            QDate(1948, 7, 9));
    }

    std::vector<db::AuditEntry> audit(const QString& action, qint64 patientId) const {
        std::vector<db::AuditEntry> out;
        for (const auto& e : db::readAudit(*database, patientId)) {
            if (e.action == action && e.entity == QLatin1String("patient")) out.push_back(e);
        }
        return out;
    }
};

/// The family names shown in the view's order.
QStringList shownFamilies(const PatientListWidget& list) {
    QStringList out;
    const QAbstractItemModel* m = list.table()->model();
    for (int r = 0; r < m->rowCount(); ++r) out << m->index(r, db::PatientListModel::FamilyName).data().toString();
    return out;
}

/// Types like a user: ASCII as key presses, anything else as an input method inserts it.
void typeInto(QWidget* widget, const QString& text) {
    for (const QChar ch : text) {
        if (ch.unicode() < 128) {
            QTest::keyClicks(widget, QString(ch));
        } else if (auto* edit = qobject_cast<QLineEdit*>(widget)) {
            edit->insert(QString(ch));
            emit edit->textEdited(edit->text());
        }
    }
}

void replaceText(QLineEdit* edit, const QString& text) {
    edit->setFocus();
    edit->selectAll();
    QTest::keyClick(edit, Qt::Key_Delete);
    typeInto(edit, text);
}

}  // namespace

class PatientsTest : public QObject {
    Q_OBJECT

private slots:
    void search_ignores_accents_and_case() {
        Clinic c;
        c.addSeveral();
        PatientBrowser browser(*c.repository);
        QAbstractItemModelTester tester(browser.model(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        PatientListWidget list(browser);
        QCOMPARE(browser.totalCount(), 5);

        // Typing into the search field filters as it goes.
        typeInto(list.searchField(), QStringLiteral("jose"));
        QCOMPARE(shownFamilies(list), QStringList({QStringLiteral("Muñoz"), QStringLiteral("Ortega")}));  // José, Josefina
        list.searchField()->clear();
        typeInto(list.searchField(), QStringLiteral("MUNOZ"));
        QCOMPARE(shownFamilies(list), QStringList({QStringLiteral("Muñoz")}));
        // Accents in the query are ignored too; every word must match.
        list.searchField()->setText(QStringLiteral("josé muñoz"));
        QCOMPARE(shownFamilies(list), QStringList({QStringLiteral("Muñoz")}));
        list.searchField()->setText(QStringLiteral("inigo ALVAREZ"));
        QCOMPARE(shownFamilies(list), QStringList({QStringLiteral("Álvarez")}));
        // The record number is searched as well.
        list.searchField()->setText(QStringLiteral("hc-3"));
        QCOMPARE(shownFamilies(list), QStringList({QStringLiteral("Álvarez")}));  // HC-31
        list.searchField()->setText(QStringLiteral("o'brien"));
        QCOMPARE(shownFamilies(list), QStringList({QStringLiteral("O'Brien")}));
        // No match says so.
        list.searchField()->setText(QStringLiteral("zzz"));
        QCOMPARE(browser.visibleCount(), 0);
        QVERIFY(!list.findChild<QLabel*>(QStringLiteral("noMatch"))->isHidden());
        QVERIFY(list.countLabel()->text().contains(QStringLiteral("0 of 5")));
        list.searchField()->clear();
        QCOMPARE(browser.visibleCount(), 5);
    }

    void filters_by_affected_side_together_with_the_search() {
        Clinic c;
        c.addSeveral();
        PatientBrowser browser(*c.repository);
        PatientListWidget list(browser);
        QComboBox* side = list.sideFilter();
        side->setCurrentIndex(side->findData(QStringLiteral("left")));
        QCOMPARE(shownFamilies(list), QStringList({QStringLiteral("Muñoz"), QStringLiteral("Ortega")}));
        side->setCurrentIndex(side->findData(QStringLiteral("right")));
        QCOMPARE(shownFamilies(list), QStringList({QStringLiteral("García"), QStringLiteral("O'Brien")}));
        list.searchField()->setText(QStringLiteral("maria"));
        QCOMPARE(shownFamilies(list), QStringList({QStringLiteral("García")}));
        side->setCurrentIndex(side->findData(QStringLiteral("left")));
        QCOMPARE(browser.visibleCount(), 0);
        side->setCurrentIndex(0);  // any side
        QCOMPARE(shownFamilies(list), QStringList({QStringLiteral("García")}));
        // The side is shown in words, not as the stored code.
        QCOMPARE(list.table()->model()->index(0, db::PatientListModel::AffectedSide).data().toString(),
                 QStringLiteral("Right"));
    }

    void sorts_by_the_clicked_column() {
        Clinic c;
        c.addSeveral();
        PatientBrowser browser(*c.repository);
        PatientListWidget list(browser);
        list.show();
        QVERIFY(QTest::qWaitForWindowExposed(&list));
        // Family names by the locale's collation: accents do not send Á to the end.
        QCOMPARE(shownFamilies(list), QStringList({QStringLiteral("Álvarez"), QStringLiteral("García"),
                                                   QStringLiteral("Muñoz"), QStringLiteral("O'Brien"),
                                                   QStringLiteral("Ortega")}));
        list.table()->sortByColumn(db::PatientListModel::FamilyName, Qt::DescendingOrder);
        QCOMPARE(shownFamilies(list).first(), QStringLiteral("Ortega"));
        // Record numbers numerically: HC-2 < HC-5 < HC-7 < HC-10 < HC-31.
        list.table()->sortByColumn(db::PatientListModel::RecordNumber, Qt::AscendingOrder);
        QStringList records;
        for (int r = 0; r < 5; ++r) records << list.table()->model()->index(r, 0).data().toString();
        QCOMPARE(records, QStringList({QStringLiteral("HC-2"), QStringLiteral("HC-5"), QStringLiteral("HC-7"),
                                       QStringLiteral("HC-10"), QStringLiteral("HC-31")}));
        // Dates of birth by date, unknown last.
        list.table()->sortByColumn(db::PatientListModel::DateOfBirth, Qt::AscendingOrder);
        QCOMPARE(shownFamilies(list), QStringList({QStringLiteral("O'Brien"), QStringLiteral("Muñoz"),
                                                   QStringLiteral("García"), QStringLiteral("Ortega"),
                                                   QStringLiteral("Álvarez")}));
    }

    void keyboard_find_and_new_patient_and_activation() {
        Clinic c;
        c.addSeveral();
        PatientBrowser browser(*c.repository);
        PatientListWidget list(browser);
        list.show();
        QVERIFY(QTest::qWaitForWindowExposed(&list));
        list.table()->setFocus();
        QTest::keySequence(list.table(), QKeySequence::Find);
        QCOMPARE(QApplication::focusWidget(), list.searchField());
        QSignalSpy activated(&list, &PatientListWidget::patientActivated);
        QSignalSpy newRequested(&list, &PatientListWidget::newPatientRequested);
        typeInto(list.searchField(), QStringLiteral("ortega"));
        QTest::keyClick(list.searchField(), Qt::Key_Return);
        QCOMPARE(activated.count(), 1);
        const auto ortega = c.repository->findPatientByRecordNumber(QStringLiteral("HC-7"));
        QCOMPARE(activated.at(0).at(0).toLongLong(), ortega->id);
        QTest::keySequence(list.searchField(), QKeySequence::New);
        QCOMPARE(newRequested.count(), 1);
    }

    void an_empty_database_offers_to_create_the_first_patient() {
        Clinic c;
        PatientBrowser browser(*c.repository);
        PatientListWidget list(browser);
        QVERIFY(list.showsEmptyState());
        QSignalSpy newRequested(&list, &PatientListWidget::newPatientRequested);
        QTest::mouseClick(list.createFirstButton(), Qt::LeftButton);
        QCOMPARE(newRequested.count(), 1);
        c.add(QStringLiteral("HC-1"), QStringLiteral("Pérez"), QStringLiteral("Ana"), QStringLiteral("left"));
        browser.refresh();
        QVERIFY(!list.showsEmptyState());
        QCOMPARE(browser.visibleCount(), 1);
    }

    void an_out_of_range_segment_length_shows_its_message_and_disables_save() {
        Clinic c;
        const qint64 id = c.add(QStringLiteral("HC-1"), QStringLiteral("Pérez"), QStringLiteral("Ana"),
                                QStringLiteral("left"));
        PatientEditor editor(*c.repository, [] { return QDate(2026, 3, 2); });
        PatientEditorWidget widget(editor);
        QVERIFY(editor.load(id));
        auto* upperArm = qobject_cast<QLineEdit*>(widget.fieldWidget(Field::UpperArmCm));
        QLabel* message = widget.messageLabel(Field::UpperArmCm);
        replaceText(upperArm, QStringLiteral("75"));
        // core's plausible upper arm: (0.15, 0.60) m.
        QVERIFY(!message->isHidden());
        QVERIFY2(message->text().contains(QStringLiteral("between 15 and 60 cm")) &&
                     message->text().contains(QStringLiteral("75.0")),
                 qPrintable(QStringLiteral("expected the range message, got '%1'").arg(message->text())));
        QVERIFY(!widget.saveButton()->isEnabled());
        QVERIFY(!widget.saveAction()->isEnabled());
        // Just inside the limits is accepted; just outside is not.
        replaceText(upperArm, QStringLiteral("59.9"));
        QVERIFY(message->isHidden());
        QVERIFY(widget.saveButton()->isEnabled());
        replaceText(upperArm, QStringLiteral("15"));
        QVERIFY(!message->isHidden());
        replaceText(upperArm, QStringLiteral("abc"));
        QVERIFY(message->text().contains(QStringLiteral("Enter a number")));
        auto* forearm = qobject_cast<QLineEdit*>(widget.fieldWidget(Field::ForearmCm));
        replaceText(upperArm, QStringLiteral("31.5"));
        replaceText(forearm, QStringLiteral("11"));  // forearm: (0.12, 0.50) m
        QVERIFY(!widget.messageLabel(Field::ForearmCm)->isHidden());
        QVERIFY(widget.messageLabel(Field::UpperArmCm)->isHidden());
        QVERIFY(!widget.saveButton()->isEnabled());
    }

    void dates_are_checked_against_today_and_each_other() {
        Clinic c;
        PatientEditor editor(*c.repository, [] { return QDate(2026, 3, 2); });
        editor.edit(Field::RecordNumber, QStringLiteral("HC-9"));
        editor.edit(Field::FamilyName, QStringLiteral("Ruiz"));
        QVERIFY(editor.isValid());
        editor.edit(Field::DateOfBirth, QDate(1960, 5, 1));
        editor.edit(Field::OnsetDate, QDate(1959, 1, 1));
        QVERIFY(editor.problem(Field::OnsetDate).contains(QStringLiteral("before the date of birth")));
        editor.edit(Field::OnsetDate, QDate(2026, 3, 3));
        QVERIFY(editor.problem(Field::OnsetDate).contains(QStringLiteral("future")));
        editor.edit(Field::OnsetDate, QDate(2025, 12, 1));
        QVERIFY(editor.isValid());
    }

    void undo_of_one_edit_restores_the_old_value() {
        Clinic c;
        const qint64 id = c.add(QStringLiteral("HC-1"), QStringLiteral("Pérez"), QStringLiteral("Ana"),
                                QStringLiteral("left"));
        PatientEditor editor(*c.repository, [] { return QDate(2026, 3, 2); });
        PatientEditorWidget widget(editor);
        widget.show();
        QVERIFY(QTest::qWaitForWindowExposed(&widget));
        QVERIFY(editor.load(id));
        QVERIFY(!widget.undoAction()->isEnabled());

        auto* family = qobject_cast<QLineEdit*>(widget.fieldWidget(Field::FamilyName));
        auto* diagnosis = qobject_cast<QLineEdit*>(widget.fieldWidget(Field::Diagnosis));
        // Typing a whole word is one edit of one field.
        family->setFocus();
        family->end(false);
        QTest::keyClicks(family, QStringLiteral(" Gil"));
        QTest::keyClick(family, Qt::Key_Tab);  // leaves the field: the edit is complete
        QCOMPARE(editor.value(Field::FamilyName).toString(), QStringLiteral("Pérez Gil"));
        diagnosis->setFocus();
        QTest::keyClicks(diagnosis, QStringLiteral("stroke"));
        QCOMPARE(editor.undoStack()->count(), 2);
        QVERIFY(widget.saveButton()->isEnabled());

        // Ctrl+Z in the line edit reaches the record's history: the diagnosis goes first...
        QTest::keySequence(diagnosis, QKeySequence::Undo);
        QCOMPARE(diagnosis->text(), QString());
        QCOMPARE(family->text(), QStringLiteral("Pérez Gil"));
        // ...then the family name, back to what was stored.
        QTest::keySequence(diagnosis, QKeySequence::Undo);
        QCOMPARE(family->text(), QStringLiteral("Pérez"));
        QCOMPARE(editor.value(Field::FamilyName).toString(), QStringLiteral("Pérez"));
        QVERIFY(!editor.isModified());
        QVERIFY(!widget.saveButton()->isEnabled());
        // Ctrl+Shift+Z redoes.
        QTest::keyClick(diagnosis, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(family->text(), QStringLiteral("Pérez Gil"));
        QVERIFY(widget.undoAction()->text().contains(QStringLiteral("family name")));
    }

    void save_writes_an_audited_record_with_the_actor() {
        Clinic c;
        PatientEditor editor(*c.repository, [] { return QDate(2026, 3, 2); });
        PatientEditorWidget widget(editor);
        widget.show();
        QVERIFY(QTest::qWaitForWindowExposed(&widget));
        QVERIFY(!widget.saveButton()->isEnabled());  // a blank record cannot be saved
        QSignalSpy saved(&editor, &PatientEditor::saved);

        replaceText(qobject_cast<QLineEdit*>(widget.fieldWidget(Field::RecordNumber)), QStringLiteral("HC-100"));
        replaceText(qobject_cast<QLineEdit*>(widget.fieldWidget(Field::FamilyName)), QStringLiteral("Muñoz"));
        replaceText(qobject_cast<QLineEdit*>(widget.fieldWidget(Field::GivenName)), QStringLiteral("José"));
        auto* affected = qobject_cast<QComboBox*>(widget.fieldWidget(Field::AffectedSide));
        affected->setFocus();
        affected->setCurrentIndex(affected->findData(QStringLiteral("left")));
        emit affected->activated(affected->currentIndex());
        replaceText(qobject_cast<QLineEdit*>(widget.fieldWidget(Field::UpperArmCm)), QStringLiteral("31.5"));
        replaceText(qobject_cast<QLineEdit*>(widget.fieldWidget(Field::ForearmCm)), QStringLiteral("24"));
        QVERIFY(widget.saveButton()->isEnabled());
        QTest::keySequence(&widget, QKeySequence::Save);
        QCOMPARE(saved.count(), 1);
        const qint64 id = editor.patientId();
        QVERIFY(id > 0);
        QVERIFY(!widget.saveButton()->isEnabled());  // nothing left to save

        // Read back through a repository of its own: what was stored, in metres.
        db::Repository reader(*c.database, c.therapist);
        const db::Patient p = reader.patient(id);
        QCOMPARE(p.recordNumber, QStringLiteral("HC-100"));
        QCOMPARE(p.familyName, QStringLiteral("Muñoz"));
        QCOMPARE(p.givenName, QStringLiteral("José"));
        QCOMPARE(p.affectedSide, QStringLiteral("left"));
        QVERIFY(p.upperArmLengthM && std::abs(*p.upperArmLengthM - 0.315) < 1e-12);
        QVERIFY(p.forearmLengthM && std::abs(*p.forearmLengthM - 0.24) < 1e-12);
        QVERIFY(!p.dateOfBirth.isValid());

        const auto created = c.audit(QStringLiteral("create"), id);
        QCOMPARE(created.size(), std::size_t(1));
        QCOMPARE(created[0].actor, QStringLiteral("mgarcia"));
        QCOMPARE(created[0].userId, c.therapist.userId);

        // An edit and a second save: an audited update by the same actor.
        replaceText(qobject_cast<QLineEdit*>(widget.fieldWidget(Field::Diagnosis)), QStringLiteral("ictus"));
        QTest::mouseClick(widget.saveButton(), Qt::LeftButton);
        QCOMPARE(saved.count(), 2);
        QCOMPARE(reader.patient(id).diagnosis, QStringLiteral("ictus"));
        const auto updated = c.audit(QStringLiteral("update"), id);
        QCOMPARE(updated.size(), std::size_t(1));
        QCOMPARE(updated[0].actor, QStringLiteral("mgarcia"));
    }

    void the_logged_in_therapist_is_the_actor_of_every_save() {
        Clinic c;
        db::UserStoreParams params;
        params.passwordLimits = db::PasswordHashLimits::minimum();  // fast hashes: the strength is db's concern
        db::UserStore store(*c.database, params);
        AccountSession session(*c.database);
        LoginLogic login(store, params, session);
        QVERIFY(login.attempt(QStringLiteral("mgarcia"), QStringLiteral("Therapy-pass-77")).ok);
        {
            PatientEditor editor(*session.repository());
            editor.edit(Field::RecordNumber, QStringLiteral("HC-77"));
            editor.edit(Field::FamilyName, QStringLiteral("Núñez"));
            QVERIFY(editor.save());
            const auto created = c.audit(QStringLiteral("create"), editor.patientId());
            QCOMPARE(created.size(), std::size_t(1));
            QCOMPARE(created[0].actor, QStringLiteral("mgarcia"));
            QCOMPARE(created[0].userId, store.findUser(QStringLiteral("mgarcia"))->id);
            // The list's load is audited for the same actor.
            PatientBrowser browser(*session.repository());
            QCOMPARE(browser.totalCount(), 1);
        }
        int lists = 0;
        for (const auto& e : db::readAudit(*c.database, std::nullopt)) {
            if (e.action == QLatin1String("list")) {
                QCOMPARE(e.actor, QStringLiteral("mgarcia"));
                ++lists;
            }
        }
        QCOMPARE(lists, 1);
        session.logOut();
        QVERIFY(session.repository() == nullptr);
    }

    void a_duplicate_record_number_is_shown_next_to_the_field() {
        Clinic c;
        c.add(QStringLiteral("HC-1"), QStringLiteral("Pérez"), QStringLiteral("Ana"), QStringLiteral("left"));
        PatientEditor editor(*c.repository);
        PatientEditorWidget widget(editor);
        editor.edit(Field::RecordNumber, QStringLiteral("HC-1"));
        editor.edit(Field::FamilyName, QStringLiteral("Otro"));
        QVERIFY(!editor.save());
        QVERIFY(editor.isNew());
        QVERIFY(!widget.messageLabel(Field::RecordNumber)->isHidden());
        QVERIFY(widget.messageLabel(Field::RecordNumber)->text().contains(QStringLiteral("Another patient")));
        QVERIFY(!widget.saveButton()->isEnabled());
        editor.edit(Field::RecordNumber, QStringLiteral("HC-2"));
        QVERIFY(widget.messageLabel(Field::RecordNumber)->isHidden());
        QVERIFY(editor.save());
    }

    void session_history_opens_the_chosen_session() {
        Clinic c;
        const qint64 patient = c.add(QStringLiteral("HC-1"), QStringLiteral("Pérez"), QStringLiteral("Ana"),
                                     QStringLiteral("left"));
        const qint64 other = c.add(QStringLiteral("HC-2"), QStringLiteral("Ruiz"), QStringLiteral("Luis"),
                                   QStringLiteral("right"));
        qint64 older = 0;
        qint64 newer = 0;
        for (int i = 0; i < 2; ++i) {
            db::Session s;
            s.patientId = patient;
            s.therapistId = c.therapist.userId;
            s.startedAt = QDateTime(QDate(2026, 2, 10 + 7 * i), QTime(10, 30), Qt::UTC);
            s.armSide = QStringLiteral("left");
            const qint64 id = c.repository->addSession(s);
            (i == 0 ? older : newer) = id;
            for (int t = 0; t < 2; ++t) {
                db::Trial trial;
                trial.sessionId = id;
                trial.trialIndex = t;
                trial.trunkRestraint = t == 1;
                trial.exerciseKind = QStringLiteral("roulette");
                trial.plannedMovements = 24;
                c.repository->addTrial(trial);
            }
        }
        SessionHistoryWidget history(*c.repository);
        QAbstractItemModelTester tester(history.model(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        history.show();
        QVERIFY(QTest::qWaitForWindowExposed(&history));
        history.setPatient(other, QStringLiteral("Ruiz, Luis"));
        QVERIFY(history.showsEmptyState());
        history.setPatient(patient, QStringLiteral("Pérez, Ana"));
        QVERIFY(!history.showsEmptyState());
        QCOMPARE(history.model()->rowCount(), 2);
        QCOMPARE(history.model()->index(0, db::SessionHistoryModel::Trials).data().toInt(), 2);

        QSignalSpy activated(&history, &SessionHistoryWidget::sessionActivated);
        // Newest first: the first row is the newer session; Down then Enter opens the older one.
        history.table()->setFocus();
        QTest::keyClick(history.table(), Qt::Key_Down);
        QTest::keyClick(history.table(), Qt::Key_Return);
        QCOMPARE(activated.count(), 1);
        QCOMPARE(activated.at(0).at(0).toLongLong(), older);
        history.table()->selectRow(0);
        QTest::mouseClick(history.openButton(), Qt::LeftButton);
        QCOMPARE(activated.at(1).at(0).toLongLong(), newer);
    }

    // Issue 10: per-patient caution/alert levels in the record editor, with
    // the settings' ranges, alert above caution (the workstation's value
    // standing in for an empty field), undo/redo, and an audited save in metres.
    void per_patient_levels_are_checked_next_to_the_fields_undone_and_saved() {
        Clinic c;
        const qint64 id = c.add(QStringLiteral("HC-1"), QStringLiteral("Pérez"), QStringLiteral("Ana"),
                                QStringLiteral("left"));
        PatientEditor editor(*c.repository, [] { return QDate(2026, 3, 2); });
        editor.setWorkstationLevels({0.05, 0.10, 0.20});
        PatientEditorWidget widget(editor);
        widget.show();
        QVERIFY(QTest::qWaitForWindowExposed(&widget));
        QVERIFY(editor.load(id));
        auto* caution = qobject_cast<QLineEdit*>(widget.fieldWidget(Field::CautionCm));
        auto* alert = qobject_cast<QLineEdit*>(widget.fieldWidget(Field::AlertCm));
        auto* share = qobject_cast<QLineEdit*>(widget.fieldWidget(Field::AlertPercent));
        QVERIFY(caution && alert && share);
        // Empty fields show what they stand for.
        QVERIFY2(caution->placeholderText().contains(QStringLiteral("5.0")), qPrintable(caution->placeholderText()));
        QVERIFY(alert->placeholderText().contains(QStringLiteral("10.0")));
        QVERIFY(widget.levelsSummary()->text().contains(QStringLiteral("workstation")));

        auto messageOf = [&](Field f) { return widget.messageLabel(f)->isHidden() ? QString() : widget.messageLabel(f)->text(); };
        replaceText(caution, QStringLiteral("8"));
        replaceText(alert, QStringLiteral("6"));
        QVERIFY2(messageOf(Field::AlertCm).contains(QStringLiteral("above the caution level (8.0 cm)")),
                 qPrintable(messageOf(Field::AlertCm)));
        QVERIFY(messageOf(Field::CautionCm).isEmpty());
        QVERIFY(!widget.saveButton()->isEnabled());
        replaceText(alert, QStringLiteral("12"));
        QVERIFY(messageOf(Field::AlertCm).isEmpty());
        QVERIFY(widget.saveButton()->isEnabled());
        // Only a caution: it must stay below the workstation's alert (10 cm).
        replaceText(alert, QString());
        replaceText(caution, QStringLiteral("10"));
        QVERIFY2(messageOf(Field::CautionCm).contains(QStringLiteral("workstation's alert level (10.0 cm)")),
                 qPrintable(messageOf(Field::CautionCm)));
        QVERIFY(!widget.saveButton()->isEnabled());
        // Only an alert: above the workstation's caution (5 cm).
        replaceText(caution, QString());
        replaceText(alert, QStringLiteral("5"));
        QVERIFY(messageOf(Field::AlertCm).contains(QStringLiteral("workstation's caution level (5.0 cm)")));
        // The settings' ranges, inclusive: caution 1–30 cm, alert 2–40 cm, share 5–100 %.
        replaceText(alert, QStringLiteral("40.5"));
        QVERIFY(messageOf(Field::AlertCm).contains(QStringLiteral("between 2 and 40 cm")));
        replaceText(alert, QStringLiteral("40"));
        QVERIFY(messageOf(Field::AlertCm).isEmpty());
        replaceText(caution, QStringLiteral("0.5"));
        QVERIFY(messageOf(Field::CautionCm).contains(QStringLiteral("between 1 and 30 cm")));
        replaceText(caution, QStringLiteral("1"));
        QVERIFY(messageOf(Field::CautionCm).isEmpty());
        replaceText(share, QStringLiteral("150"));
        QVERIFY2(messageOf(Field::AlertPercent).contains(QStringLiteral("between 5 and 100 %")),
                 qPrintable(messageOf(Field::AlertPercent)));
        replaceText(share, QStringLiteral("abc"));
        QVERIFY(messageOf(Field::AlertPercent).contains(QStringLiteral("Enter a number in %")));

        // The edit to keep: caution 4, alert 7.5, 30 %. Then one more change, undone.
        replaceText(caution, QStringLiteral("4"));
        replaceText(alert, QStringLiteral("7.5"));
        replaceText(share, QStringLiteral("30"));
        QVERIFY(editor.isValid());
        QVERIFY(widget.levelsSummary()->text().contains(QStringLiteral("caution 4.0 cm (this patient)")));
        replaceText(alert, QStringLiteral("9"));
        QTest::keySequence(alert, QKeySequence::Undo);
        QCOMPARE(alert->text(), QStringLiteral("7.5"));
        QVERIFY2(widget.redoAction()->text().contains(QStringLiteral("alert level")), qPrintable(widget.redoAction()->text()));
        QTest::keyClick(alert, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(alert->text(), QStringLiteral("9"));
        QTest::keySequence(alert, QKeySequence::Undo);
        QCOMPARE(editor.value(Field::AlertCm).toString(), QStringLiteral("7.5"));

        QTest::keySequence(&widget, QKeySequence::Save);
        db::Repository reader(*c.database, c.therapist);
        const db::Patient p = reader.patient(id);
        QVERIFY(p.cautionDisplacementM && std::abs(*p.cautionDisplacementM - 0.04) < 1e-12);
        QVERIFY(p.alertDisplacementM && std::abs(*p.alertDisplacementM - 0.075) < 1e-12);
        QVERIFY(p.alertFraction && std::abs(*p.alertFraction - 0.30) < 1e-12);
        QVERIFY(editor.stored().alertDisplacementM == p.alertDisplacementM);
        const auto updated = c.audit(QStringLiteral("update"), id);
        QCOMPARE(updated.size(), std::size_t(1));
        QCOMPARE(updated[0].details, QStringLiteral("compensation levels"));
        QCOMPARE(updated[0].actor, QStringLiteral("mgarcia"));
        // Reloaded, the fields show the stored levels in the user's units.
        QVERIFY(editor.load(id));
        QCOMPARE(caution->text(), QStringLiteral("4"));
        QCOMPARE(alert->text(), QStringLiteral("7.5"));
        QCOMPARE(share->text(), QStringLiteral("30"));
        // Emptied again: the workstation's levels, stored as NULL.
        replaceText(caution, QString());
        replaceText(alert, QString());
        replaceText(share, QString());
        QVERIFY(editor.save());
        const db::Patient cleared = reader.patient(id);
        QVERIFY(!cleared.cautionDisplacementM && !cleared.alertDisplacementM && !cleared.alertFraction);
        // With these rows the record is taller than the patient page of a
        // 1366×768 screen (≈ 620 px under the menu, tabs and status bar):
        // the fields scroll, the editor itself still fits.
        QVERIFY2(widget.minimumSizeHint().height() <= 768 - 150,
                 qPrintable(QStringLiteral("the editor needs %1 px of height").arg(widget.minimumSizeHint().height())));
        QVERIFY(widget.fieldsScrollArea()->widget()->isAncestorOf(caution));
    }

    // Issue 10: the list's "active" filter (active patients by default) and
    // deactivation / reactivation of the current patient, audited with the
    // logged-in therapist; an administrator may too.
    void the_list_shows_active_patients_and_deactivation_is_audited() {
        Clinic c;
        c.addSeveral();
        PatientBrowser browser(*c.repository);
        QAbstractItemModelTester tester(browser.model(), QAbstractItemModelTester::FailureReportingMode::QtTest);
        PatientListWidget list(browser);
        list.show();
        QVERIFY(QTest::qWaitForWindowExposed(&list));
        QCOMPARE(static_cast<ActiveFilter>(list.activeFilter()->currentData().toInt()), ActiveFilter::Active);
        QCOMPARE(browser.visibleCount(), 5);
        QVERIFY(!list.toggleActiveAction()->isEnabled());  // no current patient yet

        const qint64 ortega = c.repository->findPatientByRecordNumber(QStringLiteral("HC-7"))->id;
        list.searchField()->setText(QStringLiteral("ortega"));
        list.table()->selectRow(0);
        QCOMPARE(list.currentPatientId(), ortega);
        QVERIFY(list.toggleActiveAction()->text().contains(QStringLiteral("Deactivate")));
        list.table()->setFocus();
        QTest::keyClick(list.table(), Qt::Key_D, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY2(list.noticeLabel()->text().contains(QStringLiteral("deactivated")), qPrintable(list.noticeLabel()->text()));
        QCOMPARE(browser.visibleCount(), 0);  // searched for her, but she is no longer active
        list.searchField()->clear();
        QCOMPARE(shownFamilies(list), QStringList({QStringLiteral("Álvarez"), QStringLiteral("García"),
                                                   QStringLiteral("Muñoz"), QStringLiteral("O'Brien")}));
        QVERIFY(list.countLabel()->text().contains(QStringLiteral("4 of 5")));
        db::Repository reader(*c.database, c.therapist);
        QVERIFY(!reader.patient(ortega).active);

        QComboBox* filter = list.activeFilter();
        filter->setCurrentIndex(filter->findData(static_cast<int>(ActiveFilter::Inactive)));
        QCOMPARE(browser.visibleCount(), 1);
        QCOMPARE(list.table()->model()->index(0, db::PatientListModel::FamilyName).data().toString(),
                 QStringLiteral("Ortega (inactive)"));
        filter->setCurrentIndex(filter->findData(static_cast<int>(ActiveFilter::All)));
        QCOMPARE(browser.visibleCount(), 5);
        // Sorting still uses the stored name: "Ortega (inactive)" sorts as Ortega.
        QCOMPARE(shownFamilies(list).last(), QStringLiteral("Ortega (inactive)"));
        // Filters combine: the left side among all patients.
        list.sideFilter()->setCurrentIndex(list.sideFilter()->findData(QStringLiteral("left")));
        QCOMPARE(browser.visibleCount(), 2);
        list.sideFilter()->setCurrentIndex(0);

        list.table()->selectRow(4);
        QCOMPARE(list.currentPatientId(), ortega);
        QVERIFY(list.toggleActiveAction()->text().contains(QStringLiteral("Reactivate")));
        list.toggleActiveAction()->trigger();
        QVERIFY(reader.patient(ortega).active);
        QVERIFY(list.noticeLabel()->text().contains(QStringLiteral("active again")));

        const auto deactivated = c.audit(QStringLiteral("deactivate"), ortega);
        const auto reactivated = c.audit(QStringLiteral("reactivate"), ortega);
        QCOMPARE(deactivated.size(), std::size_t(1));
        QCOMPARE(reactivated.size(), std::size_t(1));
        QCOMPARE(deactivated[0].actor, QStringLiteral("mgarcia"));
        QCOMPARE(deactivated[0].userId, c.therapist.userId);

        // An administrator's list deactivates as well (the role's rights: both may).
        db::Repository adminRepo(*c.database, {1, QStringLiteral("admin"), db::Role::Administrator});
        PatientBrowser adminBrowser(adminRepo);
        QVERIFY(adminBrowser.setPatientActive(ortega, false));
        QCOMPARE(c.audit(QStringLiteral("deactivate"), ortega).back().actor, QStringLiteral("admin"));
        // A patient that does not exist: refused with a message, nothing else changes.
        QVERIFY(!adminBrowser.setPatientActive(99999, false));
        QVERIFY(adminBrowser.lastError().contains(QStringLiteral("no patient")));
    }

    void screenshots() {
        for (const QString& language : {QStringLiteral("en"), QStringLiteral("es")}) {
            ScopedLanguage scoped(language);
            Clinic c;
            {
                PatientBrowser browser(*c.repository);
                PatientListWidget list(browser);
                list.resize(list.fontMetrics().averageCharWidth() * 110, list.fontMetrics().height() * 20);
                list.show();
                QVERIFY(QTest::qWaitForWindowExposed(&list));
                QVERIFY(!saveScreenshot(&list, QStringLiteral("patients-list-empty-") + language).isEmpty());
            }
            c.addSeveral();
            {
                PatientBrowser browser(*c.repository);
                PatientListWidget list(browser);
                list.resize(list.fontMetrics().averageCharWidth() * 110, list.fontMetrics().height() * 20);
                list.show();
                QVERIFY(QTest::qWaitForWindowExposed(&list));
                QVERIFY(!saveScreenshot(&list, QStringLiteral("patients-list-") + language).isEmpty());
                list.searchField()->setText(QStringLiteral("jose"));
                QVERIFY(!saveScreenshot(&list, QStringLiteral("patients-list-search-") + language).isEmpty());
                list.searchField()->clear();
                // One patient deactivated, the list showing all: the inactive one marked.
                QVERIFY(browser.setPatientActive(c.repository->findPatientByRecordNumber(QStringLiteral("HC-7"))->id, false));
                list.activeFilter()->setCurrentIndex(list.activeFilter()->findData(static_cast<int>(ActiveFilter::All)));
                list.table()->selectRow(4);
                QVERIFY(!saveScreenshot(&list, QStringLiteral("patients-list-all-") + language).isEmpty());
                list.activeFilter()->setCurrentIndex(list.activeFilter()->findData(static_cast<int>(ActiveFilter::Active)));
                QVERIFY(!saveScreenshot(&list, QStringLiteral("patients-list-active-") + language).isEmpty());
                QVERIFY(browser.setPatientActive(c.repository->findPatientByRecordNumber(QStringLiteral("HC-7"))->id, true));
            }
            const qint64 id = c.repository->findPatientByRecordNumber(QStringLiteral("HC-2"))->id;
            {
                PatientEditor editor(*c.repository, [] { return QDate(2026, 3, 2); });
                PatientEditorWidget widget(editor);
                QVERIFY(editor.load(id));
                editor.edit(Field::Diagnosis, QStringLiteral("Ictus isquémico ACM derecha"));
                editor.edit(Field::OnsetDate, QDate(2025, 11, 20));
                editor.edit(Field::UpperArmCm, QStringLiteral("31.5"));
                editor.edit(Field::ForearmCm, QStringLiteral("24"));
                editor.edit(Field::DominantSide, QStringLiteral("right"));
                QVERIFY(editor.save());
                widget.show();
                QVERIFY(QTest::qWaitForWindowExposed(&widget));
                QVERIFY(!saveScreenshot(&widget, QStringLiteral("patients-editor-") + language).isEmpty());
                editor.edit(Field::UpperArmCm, QStringLiteral("75"));
                QVERIFY(!saveScreenshot(&widget, QStringLiteral("patients-editor-invalid-") + language).isEmpty());
                editor.undoStack()->undo();
                editor.edit(Field::CautionCm, QStringLiteral("4"));
                editor.edit(Field::AlertCm, QStringLiteral("7.5"));
                editor.edit(Field::AlertPercent, QStringLiteral("30"));
                QVERIFY(editor.save());
                // Tall enough to show every field without scrolling, for review.
                const auto showAll = [&widget] {
                    QCoreApplication::processEvents();  // pending layout requests (messages shown)
                    widget.resize(std::max(widget.width(), widget.fontMetrics().averageCharWidth() * 84),
                                  widget.fieldsScrollArea()->widget()->sizeHint().height() +
                                      widget.fontMetrics().height() * 8);
                };
                showAll();
                QVERIFY(!saveScreenshot(&widget, QStringLiteral("patients-editor-levels-") + language).isEmpty());
                editor.edit(Field::AlertCm, QStringLiteral("3"));
                showAll();
                QVERIFY(!saveScreenshot(&widget, QStringLiteral("patients-editor-levels-invalid-") + language).isEmpty());
            }
            {
                PatientEditor editor(*c.repository, [] { return QDate(2026, 3, 2); });
                PatientEditorWidget widget(editor);
                QVERIFY(!saveScreenshot(&widget, QStringLiteral("patients-editor-new-") + language).isEmpty());
            }
            {
                for (int i = 0; i < 3; ++i) {
                    db::Session s;
                    s.patientId = id;
                    s.therapistId = c.therapist.userId;
                    s.startedAt = QDateTime(QDate(2026, 2, 2 + 7 * i), QTime(10, 30), Qt::UTC);
                    s.armSide = QStringLiteral("left");
                    const qint64 sid = c.repository->addSession(s);
                    for (int t = 0; t < 2; ++t) {
                        db::Trial trial;
                        trial.sessionId = sid;
                        trial.trialIndex = t;
                        trial.trunkRestraint = t == 1;
                        trial.exerciseKind = QStringLiteral("roulette");
                        trial.plannedMovements = 24;
                        c.repository->addTrial(trial);
                    }
                }
                SessionHistoryWidget history(*c.repository);
                history.setPatient(id, QStringLiteral("Muñoz, José"));
                history.resize(history.fontMetrics().averageCharWidth() * 150, history.fontMetrics().height() * 14);
                history.show();
                QVERIFY(QTest::qWaitForWindowExposed(&history));
                QVERIFY(!saveScreenshot(&history, QStringLiteral("patients-session-history-") + language).isEmpty());
                history.setPatient(c.repository->findPatientByRecordNumber(QStringLiteral("HC-5"))->id,
                                   QStringLiteral("O'Brien, Seán"));
                QVERIFY(!saveScreenshot(&history, QStringLiteral("patients-session-history-empty-") + language)
                             .isEmpty());
            }
        }
    }
};

ARMREHAB_WIDGET_QTEST_MAIN(PatientsTest)
#include "patients_test.moc"
