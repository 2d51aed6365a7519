// SPDX-License-Identifier: GPL-3.0-or-later
// The export dialog on a seeded SQLite database: the suggested destination
// follows the format (a folder for CSV and a patient's OpenSim files, a file
// otherwise), an empty destination or an unavailable recording disables
// Export with the reason shown, a CSV export writes what the database holds,
// pseudonymisation enables the pseudonym field and keeps the name out of the
// file. Screenshots in English and Spanish.
#include "widget_test_support.h"

#include "db/database.h"
#include "db/repository.h"
#include "db/schema.h"
#include "ui/export/export_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace armrehab;
using namespace armrehab::ui;
using armrehab::test::saveScreenshot;
using armrehab::test::ScopedLanguage;

namespace {

QPushButton* exportButton(ExportDialog& d) {
    for (auto* b : d.findChildren<QPushButton*>()) {
        if (d.findChild<QDialogButtonBox*>()->buttonRole(b) == QDialogButtonBox::AcceptRole) return b;
    }
    return nullptr;
}

QString readAll(const QString& file) {
    QFile f(file);
    return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

}  // namespace

class ExportDialogTest : public QObject {
    Q_OBJECT
    QTemporaryDir m_dir;
    std::unique_ptr<db::Database> m_db;
    std::unique_ptr<db::Repository> m_repo;
    qint64 m_patient = 0;
    qint64 m_session = 0;

private slots:
    void initTestCase() {
        m_db = std::make_unique<db::Database>(
            db::openClinicDatabase(db::ConnectionSpec::sqlite(m_dir.filePath(QStringLiteral("clinic.sqlite")))));
        m_repo = std::make_unique<db::Repository>(*m_db, db::Actor::tool(QStringLiteral("test")));
        db::Patient p;
        p.recordNumber = QStringLiteral("HC-12");
        p.familyName = QStringLiteral("Muñoz Ibáñez");
        p.givenName = QStringLiteral("Inés");
        m_patient = m_repo->addPatient(p);
        for (int i = 0; i < 2; ++i) {
            db::Session s;
            s.patientId = m_patient;
            s.startedAt = QDateTime(QDate(2026, 11, 3 + 7 * i), QTime(9, 0), Qt::UTC);
            s.armSide = QStringLiteral("left");
            m_session = m_repo->addSession(s);
            db::Trial t;
            t.sessionId = m_session;
            t.trialIndex = 1;
            const qint64 tid = m_repo->addTrial(t);
            db::TrialResults r;
            for (db::Joint j : db::kAllJoints) r.rom.push_back({j, 0.0, 0.5 + 0.1 * i, 0.5 + 0.1 * i});
            r.source = QStringLiteral("test");
            m_repo->storeTrialResults(tid, r);
        }
    }

    void destination_follows_the_format() {
        ExportDialog d(ExportDialogLogic::forPatient(*m_repo, m_patient));
        d.setBaseFolder(m_dir.path());
        auto* format = d.findChild<QComboBox*>();
        auto* dest = d.findChildren<QLineEdit*>().at(0);
        QCOMPARE(d.logic().format(), ExportFormat::Csv);
        QCOMPARE(dest->text(), m_dir.filePath(QStringLiteral("HC-12-csv")));
        QVERIFY(d.logic().destinationIsFolder());
        format->setCurrentIndex(4);  // FHIR
        QCOMPARE(d.logic().format(), ExportFormat::Fhir);
        QCOMPARE(dest->text(), m_dir.filePath(QStringLiteral("HC-12-fhir.json")));
        QVERIFY(!d.logic().destinationIsFolder());
        format->setCurrentIndex(1);  // .mot of a patient: one file per session in a folder
        QVERIFY(d.logic().destinationIsFolder());
        QCOMPARE(dest->text(), m_dir.filePath(QStringLiteral("HC-12-mot")));
    }

    void empty_destination_disables_export_with_the_reason() {
        ExportDialog d(ExportDialogLogic::forPatient(*m_repo, m_patient));
        auto* dest = d.findChildren<QLineEdit*>().at(0);
        QVERIFY(exportButton(d)->isEnabled());
        dest->clear();
        QVERIFY(!exportButton(d)->isEnabled());
        QVERIFY2(d.statusText().contains(QStringLiteral("Choose where")), qPrintable(d.statusText()));
    }

    void a_session_without_recording_offers_only_csv_and_fhir() {
        ExportDialog d(ExportDialogLogic::forStoredSession(*m_repo, m_patient, m_session));
        d.setBaseFolder(m_dir.path());
        d.findChild<QComboBox*>()->setCurrentIndex(3);  // .trc
        QVERIFY(!exportButton(d)->isEnabled());
        QVERIFY2(d.statusText().contains(QStringLiteral("recording is not available")), qPrintable(d.statusText()));
        d.findChild<QComboBox*>()->setCurrentIndex(4);
        QVERIFY(exportButton(d)->isEnabled());
    }

    void csv_export_writes_the_stored_results() {
        ExportDialog d(ExportDialogLogic::forPatient(*m_repo, m_patient));
        d.setBaseFolder(m_dir.path());
        QVERIFY(d.exportNow());
        QVERIFY2(d.statusText().startsWith(QStringLiteral("Exported 2 file(s)")), qPrintable(d.statusText()));
        const QStringList rows =
            readAll(m_dir.filePath(QStringLiteral("HC-12-csv/trials.csv"))).split(QStringLiteral("\r\n"), Qt::SkipEmptyParts);
        QCOMPARE(rows.size(), 3);  // header + one trial in each session
        const QStringList header = rows[0].split(QLatin1Char(','));
        const auto col = header.indexOf(QStringLiteral("elbow_flexion_rom_deg"));
        QVERIFY(col >= 0);
        QCOMPARE(rows[1].split(QLatin1Char(','))[col].toDouble(), 28.648);  // 0.5 rad, 3 decimals
        QCOMPARE(rows[2].split(QLatin1Char(','))[col].toDouble(), 34.377);  // 0.6 rad
        QVERIFY(rows[1].contains(QStringLiteral(",left,")));
    }

    void pseudonymised_fhir_keeps_the_name_out() {
        ExportDialog d(ExportDialogLogic::forPatient(*m_repo, m_patient));
        d.setBaseFolder(m_dir.path());
        d.findChild<QComboBox*>()->setCurrentIndex(4);
        auto* pseudonym = d.findChildren<QLineEdit*>().at(1);
        QVERIFY(!pseudonym->isEnabled());
        d.findChild<QCheckBox*>()->setChecked(true);
        QVERIFY(pseudonym->isEnabled());
        pseudonym->setText(QStringLiteral("trial-a-03"));
        QVERIFY(d.exportNow());
        const QString text = readAll(d.logic().destination());
        QVERIFY(text.contains(QStringLiteral("\"Patient/trial-a-03\"")));
        QVERIFY(!text.contains(QStringLiteral("Muñoz")));
        QVERIFY(!text.contains(QStringLiteral("HC-12")));
    }

    void a_period_after_its_end_is_refused() {
        auto* logic = ExportDialogLogic::forPatient(*m_repo, m_patient);
        ExportDialog d(logic);
        logic->setPeriod(QDate(2026, 12, 1), QDate(2026, 11, 1));
        QVERIFY(!exportButton(d)->isEnabled());
        QVERIFY(d.statusText().contains(QStringLiteral("after the last")));
    }

    void screenshots() {
        for (const QString& lang : {QStringLiteral("en"), QStringLiteral("es")}) {
            ScopedLanguage language(lang);
            ExportDialog d(ExportDialogLogic::forPatient(*m_repo, m_patient));
            d.setBaseFolder(QStringLiteral("/home/therapist/Documents"));
            d.findChild<QComboBox*>()->setCurrentIndex(1);
            d.resize(d.sizeHint());
            QVERIFY(!saveScreenshot(&d, QStringLiteral("export-dialog-") + lang).isEmpty());
        }
    }
};

ARMREHAB_WIDGET_QTEST_MAIN(ExportDialogTest)
#include "export_dialog_test.moc"
