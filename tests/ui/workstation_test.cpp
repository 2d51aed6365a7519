// SPDX-License-Identifier: GPL-3.0-or-later
// A therapist's day on the workstation, end to end on the offscreen platform:
// the first run creates the administrator, the administrator creates a
// therapist, the therapist logs in, creates a patient (undoing one edit),
// runs a session of two roulette trials on the virtual patient at an
// accelerated clock (the second without trunk restraint, with strong
// compensation), and the clinic database then holds both trials with 24
// movements each, ROM per joint within 2° of the simulator's own truth and
// compensation events only in the compensating trial; the summary on screen
// shows the stored numbers. Every screen on the way is saved in English and
// Spanish under the build's screenshots/.

#include "qtest_main.h"
#include "../common/wait_for.h"
#include "widget_test_support.h"

#include "db/database.h"
#include "db/repository.h"
#include "db/schema.h"
#include "ui/accounts/account_dialogs.h"
#include "ui/accounts/accounts_controller.h"
#include "ui/main_window.h"
#include "ui/patients/patient_editor.h"
#include "ui/patients/patient_widgets.h"
#include "ui/session/session_summary_dialog.h"
#include "ui/session/session_page.h"
#include "ui/calibration/calibration_wizard_logic.h"
#include "ui/session/session_runner.h"
#include "ui/session/trial_summary_widget.h"
#include "ui/session/virtual_session.h"
#include "ui/history/history_view.h"
#include "ui/settings/app_settings.h"

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QLocale>
#include <QMainWindow>
#include <QMenuBar>
#include <QProcess>
#include <QPushButton>
#include <QFile>
#include <QRegularExpression>
#include <QScrollArea>
#include <QStackedWidget>
#include <QChart>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QSet>
#include <QSettings>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QWizard>

#include <cmath>

using namespace armrehab;
using armrehab::ui::SessionPhase;
// Every wait below stretches under the sanitizers (ARMREHAB_TEST_TIMEOUT_SCALE).
using armrehab::test::scaledTimeoutMs;

namespace {

constexpr double kDeg = M_PI / 180.0;

/// The language the day runs in (installed before the window exists, as the
/// application does at start-up), for the screenshots' names.
QString g_language = QStringLiteral("en");

/// The client height of a maximised window on a 1366 × 768 screen: 768 px
/// less a 40 px taskbar and a 28 px title bar.
constexpr int kSmallScreenClientHeight = 700;

/// The screen as it is now: `<name>-<language>.png`. The main window must
/// fit a 1366 × 768 screen whatever it shows (#10: it needed 1044 px).
void shoot(QWidget* widget, const QString& name) {
    QCoreApplication::processEvents();
    if (qobject_cast<QMainWindow*>(widget) != nullptr) {
        QVERIFY2(widget->minimumSizeHint().height() <= kSmallScreenClientHeight &&
                     widget->minimumSizeHint().width() <= 1366,
                 qPrintable(QStringLiteral("%1: the window needs %2 x %3 px")
                                .arg(name)
                                .arg(widget->minimumSizeHint().width())
                                .arg(widget->minimumSizeHint().height())));
    }
    QVERIFY(!test::saveScreenshot(widget, name + QLatin1Char('-') + g_language).isEmpty());
}

QString trSummary(const char* source) {
    return QCoreApplication::translate("armrehab::ui::TrialSummaryWidget", source);
}

void type(QLineEdit* edit, const QString& text) {
    QVERIFY(edit != nullptr);
    edit->clear();
    QTest::keyClicks(edit, text);
}

}  // namespace

class WorkstationTest : public QObject {
    Q_OBJECT

private slots:
    void the_language_changes_at_once_from_the_settings() {
        // English at start; the therapist picks Español in the settings and the
        // open window speaks Spanish at once (menus, tabs, the rebuilt patient
        // page), then English again.
        QTemporaryDir dir;
        db::Database database =
            db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath(QStringLiteral("clinic.sqlite"))));
        ui::MainWindow window(database);
        window.resize(1366, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        db::Actor actor;
        actor.name = QStringLiteral("ana");
        window.logInAs(actor, QStringLiteral("Ana García"));
        auto* tabs = window.findChild<QTabWidget*>(QStringLiteral("workspace"));
        QVERIFY(tabs != nullptr);
        const QString mw = QStringLiteral("armrehab::ui::MainWindow");
        auto tabTexts = [&] {
            QStringList t;
            for (int i = 0; i < tabs->count(); ++i) t << tabs->tabText(i);
            return t;
        };
        auto startButtonText = [&] {
            auto* b = window.findChild<QPushButton*>(QStringLiteral("startSessionForPatient"));
            return b ? b->text() : QString();
        };
        QVERIFY(tabTexts().contains(QStringLiteral("&Patients")));
        QCOMPARE(startButtonText(), QStringLiteral("Start a session for this patient"));

        ui::SettingsValues values = window.settings()->values();
        values.language = QStringLiteral("es");
        QVERIFY(window.settings()->apply(values).empty());
        QTRY_VERIFY(tabTexts().contains(QStringLiteral("&Pacientes")));
        QTRY_COMPARE(startButtonText(), QStringLiteral("Iniciar una sesión para este paciente"));
        QVERIFY(!window.menuBar()->actions().isEmpty());
        QCOMPARE(window.menuBar()->actions().first()->text(),
                 QCoreApplication::translate(qPrintable(mw), "&File"));
        QVERIFY(window.menuBar()->actions().first()->text() != QStringLiteral("&File"));
        g_language = QStringLiteral("es");
        shoot(&window, QStringLiteral("workstation-language-switched"));

        values.language = QStringLiteral("en");
        QVERIFY(window.settings()->apply(values).empty());
        QTRY_VERIFY(tabTexts().contains(QStringLiteral("&Patients")));
        QTRY_COMPARE(startButtonText(), QStringLiteral("Start a session for this patient"));
        QCOMPARE(window.menuBar()->actions().first()->text(), QStringLiteral("&File"));
        g_language = QStringLiteral("en");
    }

    void a_therapists_day_from_first_run_to_stored_results_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << QStringLiteral("en");
        QTest::newRow("es") << QStringLiteral("es");
    }

    void a_therapists_day_from_first_run_to_stored_results() {
        QFETCH(QString, language);
        g_language = language;
        const test::ScopedLanguage scopedLanguage(language);
        QVERIFY(scopedLanguage.loaded());
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        db::Database database =
            db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath(QStringLiteral("clinic.sqlite"))));
        ui::MainWindow window(database);
        // A maximised window on a 1366 × 768 screen (the smallest the clinic uses).
        window.resize(1366, kSmallScreenClientHeight);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        shoot(&window, QStringLiteral("workstation-locked"));
        ui::AccountsController& accounts = *window.accounts();

        // 1. First run: the database has no account, the administrator is created.
        QVERIFY(accounts.firstRunLogic().isNeeded());
        {
            ui::FirstRunDialog first(accounts.firstRunLogic(), &window);
            first.show();
            QVERIFY(QTest::qWaitForWindowExposed(&first));
            type(first.form()->userNameEdit(), QStringLiteral("admin"));
            type(first.form()->displayNameEdit(), QStringLiteral("Clinic Administrator"));
            type(first.form()->passwordEdit(), QStringLiteral("Correct-Horse-42"));
            type(first.form()->confirmationEdit(), QStringLiteral("Correct-Horse-42"));
            shoot(&first, QStringLiteral("first-run"));
            QVERIFY(first.createButton()->isEnabled());
            QTest::mouseClick(first.createButton(), Qt::LeftButton);
            QVERIFY2(accounts.session().isLoggedIn(), qPrintable(first.message()));
        }
        QVERIFY(accounts.session().isAdministrator());
        QVERIFY(!accounts.firstRunLogic().isNeeded());

        // 2. The administrator creates a therapist.
        {
            ui::UserAdminModel model(accounts.store(), accounts.firstRunLogic().params(), accounts.session());
            const ui::AccountOutcome created = model.createTherapist(
                QStringLiteral("ana"), QStringLiteral("Ana García"), QStringLiteral("Blue-Sky-Rehab-7"),
                QStringLiteral("Blue-Sky-Rehab-7"));
            QVERIFY2(created.ok, qPrintable(created.message));
            ui::UserManagementDialog users(model, &window);
            users.resize(800, 400);
            users.show();
            QVERIFY(QTest::qWaitForWindowExposed(&users));
            QVERIFY(model.rowOf(QStringLiteral("ana")) >= 0);
            shoot(&users, QStringLiteral("user-management"));
        }

        // 3. The therapist logs in (the administrator logs out first).
        accounts.session().logOut();
        QVERIFY(!accounts.session().isLoggedIn());
        {
            ui::LoginDialog login(accounts.loginLogic(), &window);
            login.show();
            QVERIFY(QTest::qWaitForWindowExposed(&login));
            type(login.userNameEdit(), QStringLiteral("ana"));
            type(login.passwordEdit(), QStringLiteral("Blue-Sky-Rehab-7"));
            shoot(&login, QStringLiteral("login"));
            QTest::mouseClick(login.logInButton(), Qt::LeftButton);
            QVERIFY2(accounts.session().isLoggedIn(), qPrintable(login.message()));
        }
        QVERIFY(!accounts.session().isAdministrator());
        QCOMPARE(accounts.session().actor().name, QStringLiteral("ana"));
        db::Repository& repo = *accounts.session().repository();

        // 4. A new patient in the record editor, with one edit undone.
        window.workspace()->setCurrentWidget(window.patientsTab());
        ui::PatientListWidget* list = window.patientList();
        QVERIFY(list != nullptr);
        QVERIFY(list->showsEmptyState());
        shoot(&window, QStringLiteral("patients-empty"));
        list->newPatientAction()->trigger();
        ui::PatientEditor* editor = window.patientEditor();
        using Field = ui::PatientEditor::Field;
        const auto set = [&](Field f, const QVariant& v) {
            editor->edit(f, v);
            editor->finishEdit();
        };
        set(Field::RecordNumber, QStringLiteral("HC-2026-0042"));
        set(Field::FamilyName, QStringLiteral("Muñoz"));
        set(Field::GivenName, QStringLiteral("José"));
        set(Field::AffectedSide, QStringLiteral("right"));
        set(Field::UpperArmCm, QLocale().toString(31.0, 'f', 1));
        set(Field::ForearmCm, QLocale().toString(26.0, 'f', 1));
        // A forearm of 99 cm is refused next to the field; undo restores 26 cm.
        set(Field::ForearmCm, QLocale().toString(99.0, 'f', 1));
        QVERIFY(!editor->problem(Field::ForearmCm).isEmpty());
        QVERIFY(!window.patientEditorWidget()->saveButton()->isEnabled());
        shoot(&window, QStringLiteral("patient-editor-invalid"));
        editor->undoStack()->undo();
        QCOMPARE(editor->value(Field::ForearmCm).toString(), QLocale().toString(26.0, 'f', 1));
        QVERIFY(editor->problem(Field::ForearmCm).isEmpty());
        QVERIFY(window.patientEditorWidget()->saveButton()->isEnabled());
        QTest::mouseClick(window.patientEditorWidget()->saveButton(), Qt::LeftButton);
        const qint64 patientId = editor->patientId();
        QVERIFY2(patientId > 0, qPrintable(editor->saveError()));
        const db::Patient savedPatient = repo.patient(patientId);
        QCOMPARE(savedPatient.familyName, QStringLiteral("Muñoz"));
        QVERIFY(savedPatient.forearmLengthM && std::abs(*savedPatient.forearmLengthM - 0.26) < 1e-9);
        QVERIFY(!list->showsEmptyState());
        // The search field shows its whole hint beside the patient record.
        auto* search = window.findChild<QLineEdit*>(QStringLiteral("patientSearch"));
        QVERIFY(search != nullptr && search->isVisible());
        QVERIFY2(search->width() > search->fontMetrics().horizontalAdvance(search->placeholderText()),
                 qPrintable(QStringLiteral("%1 px for '%2'").arg(search->width()).arg(search->placeholderText())));
        shoot(&window, QStringLiteral("patients-list"));

        // 5. The session: two trials on the virtual patient at 40×.
        ui::SessionPage* page = window.sessionPage();
        ui::SessionRunner* runner = window.sessionRunner();
        window.workspace()->setCurrentWidget(page);  // the saved patient is the session's patient
        auto* speed = page->findChild<QDoubleSpinBox*>(QStringLiteral("setupSpeed"));
        QVERIFY(speed != nullptr);
        speed->setValue(40.0);
        auto* restraint1 = page->findChild<QCheckBox*>(QStringLiteral("setupRestraint1"));
        auto* restraint2 = page->findChild<QCheckBox*>(QStringLiteral("setupRestraint2"));
        QVERIFY(restraint1 && restraint2);
        QVERIFY(restraint1->isChecked());   // default plan: restrained first …
        QVERIFY(!restraint2->isChecked());  // … then without restraint
        shoot(&window, QStringLiteral("session-setup"));

        // One screenshot of each phase as it comes.
        QSet<SessionPhase> shot;
        connect(runner, &ui::SessionRunner::phaseChanged, this, [&](SessionPhase phase) {
            if (shot.contains(phase)) return;
            shot.insert(phase);
            shoot(&window, QStringLiteral("session-%1").arg(QString::fromLatin1(ui::phaseName(phase)).replace(' ', '-')));
        });
        auto* start = page->findChild<QPushButton*>(QStringLiteral("setupStart"));
        QVERIFY(start != nullptr);
        QTest::mouseClick(start, Qt::LeftButton);
        QVERIFY2(QTest::qWaitForWindowExposed(&window) && runner->phase() != SessionPhase::Failed,
                 qPrintable(runner->lastProblem()));
        const auto waitFor = [&](SessionPhase phase) {
            return QTest::qWaitFor([&] { return runner->phase() == phase || runner->phase() == SessionPhase::Failed; },
                                   scaledTimeoutMs(300000)) &&
                   runner->phase() == phase;
        };
        // The calibration wizard opens on the session page; the therapist goes
        // through its pages as each allows (the virtual patient does what the
        // page asks: the unit at rest, turned by hand for a whole turn, docked,
        // carried to the shoulder, the reference pose) and finishes it.
        QVERIFY2(waitFor(SessionPhase::Calibrating), qPrintable(runner->lastProblem()));
        auto* wizard = qobject_cast<QWizard*>(page->calibrationWizard());
        QVERIFY(wizard != nullptr && wizard->isVisible());
        for (int step = 0; step < 7; ++step) {
            const int id = wizard->currentId();
            const double t0 = runner->progress().sessionTimeS;
            const double dwell = id == int(ui::calibration::WizardStep::MagCalibration) ? 20.0
                                 : id == int(ui::calibration::WizardStep::Placement)    ? 4.5
                                                                                        : 0.0;
            QVERIFY2(QTest::qWaitFor([&] { return wizard->currentPage()->isComplete() &&
                                                  runner->progress().sessionTimeS >= t0 + dwell; }, scaledTimeoutMs(120000)),
                     qPrintable(runner->calibration()->blockingReason()));
            if (step == 2) shoot(wizard, QStringLiteral("session-calibration-wizard-magnetometer"));
            wizard->next();
            QVERIFY(wizard->currentId() != id);
        }
        QCOMPARE(wizard->currentId(), int(ui::calibration::WizardStep::Summary));
        QVERIFY(wizard->currentPage()->isComplete());
        shoot(wizard, QStringLiteral("session-calibration-wizard-summary"));
        wizard->accept();
        QVERIFY2(runner->calibratedByWizard(), qPrintable(wizard->windowTitle()));
        for (int trial = 1; trial <= 2; ++trial) {
            QVERIFY2(waitFor(SessionPhase::ReadyForTrial), qPrintable(runner->lastProblem()));
            page->startTrialAction()->trigger();
            QCOMPARE(runner->phase(), SessionPhase::TrialRunning);
            QVERIFY2(waitFor(SessionPhase::TrialSummary), qPrintable(runner->lastProblem()));
            // The summary shows what the database holds.
            const ui::TrialRecord& record = runner->trials()[static_cast<std::size_t>(trial - 1)];
            QVERIFY2(record.analysis.has_value(), qPrintable(record.analysisError));
            const db::TrialResults stored = repo.trialResults(record.trialId);
            ui::TrialSummaryWidget* summary = page->summary();
            for (const db::JointRange& j : stored.rom) {
                QCOMPARE(summary->romText(j.joint), QLocale().toString(j.rangeRad * 180.0 / M_PI, 'f', 1));
            }
            QVERIFY(summary->headline().startsWith(
                trSummary("%1 of %2 movements").arg(stored.movementsDetected).arg(24)));
            QCOMPARE(summary->compensationEventsShown(), static_cast<int>(stored.compensationEvents.size()));
            // The movements table: one row per stored movement, each joint's
            // range as stored (all five observed: the patient's sensors stream
            // through the whole trial).
            auto* table = summary->findChild<QTableWidget*>(QStringLiteral("summaryMovements"));
            QVERIFY(table != nullptr);
            QCOMPARE(table->rowCount(), static_cast<int>(stored.movements.size()));
            QCOMPARE(table->columnCount(), 9);
            for (int row = 0; row < table->rowCount(); ++row) {
                const db::MovementResult& m = stored.movements[static_cast<std::size_t>(row)];
                QCOMPARE(m.rom.size(), std::size_t(5));
                for (const db::JointRange& j : m.rom) {
                    QCOMPARE(table->item(row, 4 + static_cast<int>(j.joint))->text(),
                             QLocale().toString(j.rangeRad * 180.0 / M_PI, 'f', 1));
                }
            }
            // On the smallest screen (the window is 1366 × 700) the therapist
            // sees at least five whole movements without scrolling (it was two).
            QCOMPARE(window.height(), kSmallScreenClientHeight);
            QVERIFY(table->rowCount() >= 5 && table->isVisible());
            const int wholeRows = table->viewport()->height() / table->rowHeight(0);
            QVERIFY2(wholeRows >= 5, qPrintable(QStringLiteral("%1 whole rows shown").arg(wholeRows)));
            shoot(&window, QStringLiteral("session-summary-trial%1").arg(trial));
            page->nextTrialAction()->trigger();
        }
        QCOMPARE(runner->phase(), SessionPhase::Finished);

        // 6. What the clinic database holds, against the simulator's truth.
        const std::vector<db::Trial> trials = repo.sessionTrials(runner->sessionId());
        QCOMPARE(trials.size(), std::size_t(2));
        const ui::VirtualSession* truth = runner->virtualSession();
        QVERIFY(truth != nullptr);
        for (std::size_t k = 0; k < 2; ++k) {
            QCOMPARE(trials[k].status, QStringLiteral("complete"));
            QCOMPARE(trials[k].trunkRestraint, k == 0);
            const db::TrialResults r = repo.trialResults(trials[k].id);
            QCOMPARE(r.movementsDetected, 24);
            const core::JointVector rom = ui::truthRangeOfMotion(truth->trials[k]);
            QCOMPARE(r.rom.size(), std::size_t(5));
            for (const db::JointRange& j : r.rom) {
                const double err = std::abs(j.rangeRad - rom[static_cast<int>(j.joint)]);
                QVERIFY2(err < 2.0 * kDeg, qPrintable(QStringLiteral("trial %1 q%2: %3° stored vs %4° true")
                                                          .arg(k + 1)
                                                          .arg(static_cast<int>(j.joint) + 1)
                                                          .arg(j.rangeRad / kDeg, 0, 'f', 2)
                                                          .arg(rom[static_cast<int>(j.joint)] / kDeg, 0, 'f', 2)));
            }
            if (k == 0) QVERIFY2(r.compensationEvents.empty(), "compensation in the restrained trial");
            else QVERIFY2(!r.compensationEvents.empty(), "no compensation in the compensating trial");
        }
        const std::vector<db::SessionSummary> history = repo.sessionHistory(patientId);
        QCOMPARE(history.size(), std::size_t(1));
        QCOMPARE(history[0].trials, 2);
        QCOMPARE(history[0].movements, 48);
        // The patient's history lists the session and opens its summary.
        window.workspace()->setCurrentWidget(window.patientsTab());
        QCOMPARE(window.sessionHistory()->model()->rowCount(), 1);
        shoot(&window, QStringLiteral("patient-history"));
        ui::SessionSummaryDialog summaryDialog(repo, runner->sessionId(), &window, patientId);
        QCOMPARE(summaryDialog.trialCount(), 2);
        QVERIFY(summaryDialog.findChild<QPushButton*>(QStringLiteral("exportSession")) != nullptr);
        summaryDialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&summaryDialog));
        shoot(&summaryDialog, QStringLiteral("session-summary-dialog"));

        // 7. Progress on the patient page and the printed report of the day.
        QVERIFY(window.progressView() != nullptr);
        QVERIFY(window.printReportAction()->isEnabled());
        QVERIFY(window.exportResearchAction()->isEnabled());
        const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
        window.writeProgressReport(pdf);
        QFile file(pdf);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.read(5), QByteArray("%PDF-"));
        QProcess text;
        text.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
        QVERIFY2(text.waitForFinished(scaledTimeoutMs(60000)), "pdftotext (poppler-utils) is needed");
        const QString body = QString::fromUtf8(text.readAllStandardOutput());
        QVERIFY2(body.contains(QStringLiteral("Muñoz")) && body.contains(QStringLiteral("HC-2026-0042")),
                 qPrintable(body.left(600)));
        // Today's two sessions on the progress page: whole (nothing cut off
        // at the right), and each date on the axes once (a day's period had
        // five ticks reading the same day).
        ui::HistoryView* progress = window.progressView();
        // The therapist opens the patient's Progress tab (each tab stack on
        // the way shows its page).
        for (QWidget* w = progress; w->parentWidget() != nullptr; w = w->parentWidget()) {
            if (auto* stack = qobject_cast<QStackedWidget*>(w->parentWidget())) stack->setCurrentWidget(w);
        }
        QCoreApplication::processEvents();
        QVERIFY(progress->isVisible());
        QScrollArea* charts = progress->chartsScrollArea();
        QVERIFY2(charts->widget()->width() <= charts->viewport()->width(),
                 qPrintable(QStringLiteral("the charts need %1 px, %2 shown").arg(charts->widget()->width()).arg(charts->viewport()->width())));
        for (QChart* chart : {progress->romChart(), progress->fuglMeyerChart()}) {
            QStringList dates;
            for (QGraphicsItem* item : chart->scene()->items()) {
                auto* label = dynamic_cast<QGraphicsTextItem*>(item);
                static const QRegularExpression dayMonth(QStringLiteral("^\\d{1,2} \\D+$"));  // "24 dic"
                if (label != nullptr && label->isVisible() && dayMonth.match(label->toPlainText()).hasMatch())
                    dates << label->toPlainText();
            }
            QVERIFY2(!dates.isEmpty() && QSet<QString>(dates.begin(), dates.end()).size() == dates.size(),
                     qPrintable(dates.join(QStringLiteral(" | "))));
        }
        test::saveScreenshot(progress, QStringLiteral("patient-progress-") + g_language);
    }
};

ARMREHAB_QTEST_MAIN(WorkstationTest)
#include "workstation_test.moc"
