// SPDX-License-Identifier: GPL-3.0-or-later
// Issue 10: the workstation applies the levels of the patient in focus. With
// the whole window (offscreen, a real SQLite file): a patient with their own
// levels puts them in the live compensation monitor when chosen in the list,
// a patient without them gets the settings' levels, a change of the settings
// reaches only what the patient did not set, and saving new levels in the
// editor applies them at once.
#include "qtest_main.h"

#include "db/database.h"
#include "db/repository.h"
#include "db/schema.h"
#include "ui/alerts/compensation_monitor.h"
#include "ui/main_window.h"
#include "ui/patients/patient_editor.h"
#include "ui/patients/patient_widgets.h"
#include "ui/settings/app_settings.h"

#include <QTableView>
#include <QTemporaryDir>
#include <QTest>

using namespace armrehab;

class PatientLevelsWindowTest : public QObject {
    Q_OBJECT

private slots:
    void the_monitor_uses_the_chosen_patients_levels() {
        QTemporaryDir dir;
        db::Database database =
            db::openClinicDatabase(db::ConnectionSpec::sqlite(dir.filePath(QStringLiteral("clinic.sqlite"))));
        const db::Actor therapist{0, QStringLiteral("ana"), db::Role::Therapist};
        db::Repository repo(database, therapist);
        db::Patient own;
        own.recordNumber = QStringLiteral("HC-1");
        own.familyName = QStringLiteral("Alonso");
        own.cautionDisplacementM = 0.03;
        own.alertDisplacementM = 0.07;
        own.alertFraction = 0.6;
        const qint64 ownId = repo.addPatient(own);
        db::Patient plain;
        plain.recordNumber = QStringLiteral("HC-2");
        plain.familyName = QStringLiteral("Blanco");
        const qint64 plainId = repo.addPatient(plain);

        ui::MainWindow window(database);
        window.resize(1366, 768);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        // The test-mode settings are shared by every test program: put back what was there.
        struct Restore {
            ui::AppSettings* settings;
            ui::SettingsValues before;
            ~Restore() { settings->apply(before); }
        } restore{window.settings(), window.settings()->values()};
        ui::SettingsValues values = window.settings()->values();
        values.cautionDisplacementM = 0.05;
        values.alertDisplacementM = 0.10;
        values.alertFractionOfMovement = 0.20;
        QVERIFY(window.settings()->apply(values).empty());
        window.logInAs(therapist, QStringLiteral("Ana García"));
        ui::CompensationMonitor* monitor = window.compensationMonitor();
        QVERIFY(monitor != nullptr && window.patientList() != nullptr);
        QCOMPARE(monitor->params().alertM, 0.10);  // nobody chosen: the settings

        auto choose = [&window](qint64 id) {
            QTableView* table = window.patientList()->table();
            for (int r = 0; r < table->model()->rowCount(); ++r) {
                if (table->model()->index(r, 0).data(db::kIdRole).toLongLong() == id) {
                    table->selectRow(r);
                    return true;
                }
            }
            return false;
        };
        QVERIFY(choose(ownId));
        QCOMPARE(window.patientEditor()->patientId(), ownId);
        QCOMPARE(monitor->params().cautionM, 0.03);
        QCOMPARE(monitor->params().alertM, 0.07);
        QCOMPARE(monitor->params().ruleFraction, 0.6);

        QVERIFY(choose(plainId));
        QCOMPARE(monitor->params().cautionM, 0.05);
        QCOMPARE(monitor->params().alertM, 0.10);
        QCOMPARE(monitor->params().ruleFraction, 0.20);

        // The settings change: the plain patient follows them...
        values.alertDisplacementM = 0.12;
        QVERIFY(window.settings()->apply(values).empty());
        QCOMPARE(monitor->params().alertM, 0.12);
        // ...the other keeps their own.
        QVERIFY(choose(ownId));
        QCOMPARE(monitor->params().alertM, 0.07);
        QCOMPARE(monitor->params().cautionM, 0.03);

        // New levels saved in the editor apply at once (an unsaved edit does not).
        QVERIFY(choose(plainId));
        ui::PatientEditor* editor = window.patientEditor();
        QCOMPARE(editor->workstationLevels().alertM, 0.12);  // the editor's placeholders follow the settings
        editor->edit(ui::PatientEditor::Field::AlertCm, QStringLiteral("8"));
        QCOMPARE(monitor->params().alertM, 0.12);
        QVERIFY(editor->save());
        QCOMPARE(monitor->params().alertM, 0.08);
        QCOMPARE(monitor->params().cautionM, 0.05);
    }
};

ARMREHAB_QTEST_MAIN(PatientLevelsWindowTest)
#include "patient_levels_window_test.moc"
