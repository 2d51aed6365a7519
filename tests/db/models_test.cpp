// SPDX-License-Identifier: GPL-3.0-or-later
// The Qt models pass QAbstractItemModelTester while they load, filter and
// reset, and show what the repository holds.
#include "db/models.h"

#include "test_support.h"

#include <QAbstractItemModelTester>
#include <QLoggingCategory>

#include <numbers>

using namespace armrehab::db;
using armrehab::test::EngineTest;

namespace {

QStringList g_modelTestMessages;
QtMessageHandler g_previousHandler = nullptr;

void captureModelTest(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    if (context.category != nullptr && QLatin1String(context.category) == QLatin1String("qt.modeltest")) {
        g_modelTestMessages << message;
        return;
    }
    if (g_previousHandler != nullptr) g_previousHandler(type, context, message);
}

class ModelsTest : public EngineTest {
protected:
    void SetUp() override {
        EngineTest::SetUp();
        g_modelTestMessages.clear();
        g_previousHandler = qInstallMessageHandler(captureModelTest);
    }
    void TearDown() override {
        qInstallMessageHandler(g_previousHandler);
        EXPECT_TRUE(g_modelTestMessages.isEmpty()) << g_modelTestMessages.join("\n").toStdString();
        EngineTest::TearDown();
    }

    qint64 populate(Repository& repo) {
        qint64 first = 0;
        for (int i = 0; i < 12; ++i) {
            Patient p;
            p.recordNumber = QStringLiteral("M-%1").arg(i, 2, 10, QLatin1Char('0'));
            p.familyName = i % 3 == 0 ? QStringLiteral("García") : QStringLiteral("Lee %1").arg(i);
            p.givenName = QStringLiteral("P%1").arg(i);
            p.affectedSide = i % 2 == 0 ? QStringLiteral("left") : QStringLiteral("right");
            p.dateOfBirth = QDate(1950 + i, 1, 1);
            const qint64 id = repo.addPatient(p);
            if (i == 0) first = id;
        }
        const QDateTime t0(QDate(2026, 1, 1), QTime(9, 0), Qt::UTC);
        for (int s = 0; s < 4; ++s) {
            Session session;
            session.patientId = first;
            session.startedAt = t0.addDays(s);
            const qint64 sid = repo.addSession(session);
            const qint64 tid = repo.addTrial({0, sid, 0, s == 2, "roulette", 24});
            TrialResults r;
            r.rom = {{Joint::ElbowFlexion, 0.0, std::numbers::pi / 2 + 0.1 * s, std::numbers::pi / 2 + 0.1 * s}};
            r.movementsDetected = 24;
            r.maxShoulderDisplacementM = 0.05;
            repo.storeTrialResults(tid, r);
        }
        return first;
    }
};

}  // namespace

TEST_P(ModelsTest, patient_list_model_passes_the_tester_through_filtering) {
    const Database db = openMigrated();
    Repository repo(db, therapist());
    populate(repo);
    PatientListModel model(repo);
    QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::Warning);
    model.refresh();
    EXPECT_EQ(model.rowCount(), 12);
    EXPECT_EQ(model.columnCount(), PatientListModel::ColumnCount);
    model.setFilter({QStringLiteral("garcia"), {}, 100});
    EXPECT_EQ(model.rowCount(), 4);
    EXPECT_EQ(model.data(model.index(0, PatientListModel::FamilyName)).toString(), QStringLiteral("García"));
    EXPECT_TRUE(model.data(model.index(0, 0), kIdRole).toLongLong() > 0);
    EXPECT_EQ(model.data(model.index(0, PatientListModel::DateOfBirth), kRawValueRole).toDate().year() % 3, 1950 % 3);
    model.setFilter({QStringLiteral("garcia"), QStringLiteral("right"), 100});
    EXPECT_EQ(model.rowCount(), 2);  // i = 3, 9
    model.setFilter({QStringLiteral("nobody"), {}, 100});
    EXPECT_EQ(model.rowCount(), 0);
    EXPECT_FALSE(model.data(model.index(0, 0)).isValid());
    EXPECT_EQ(model.headerData(PatientListModel::RecordNumber, Qt::Horizontal).toString(), QStringLiteral("Record no."));
}

TEST_P(ModelsTest, session_and_rom_history_models_pass_the_tester_and_show_degrees) {
    const Database db = openMigrated();
    Repository repo(db, therapist());
    const qint64 patientId = populate(repo);
    SessionHistoryModel sessions(repo);
    QAbstractItemModelTester t1(&sessions, QAbstractItemModelTester::FailureReportingMode::Warning);
    RomHistoryModel rom(repo);
    QAbstractItemModelTester t2(&rom, QAbstractItemModelTester::FailureReportingMode::Warning);
    EXPECT_EQ(sessions.rowCount(), 0);
    sessions.setPatient(patientId);
    ASSERT_EQ(sessions.rowCount(), 4);
    EXPECT_EQ(sessions.data(sessions.index(0, SessionHistoryModel::StartedAt), kRawValueRole).toDateTime(),
              QDateTime(QDate(2026, 1, 4), QTime(9, 0), Qt::UTC));
    EXPECT_EQ(sessions.data(sessions.index(1, SessionHistoryModel::TrunkRestraint), kRawValueRole).toBool(), true);
    EXPECT_EQ(sessions.data(sessions.index(0, SessionHistoryModel::MaxShoulderDisplacement)).toString(),
              QStringLiteral("5.0 cm"));
    rom.setQuery(patientId, Joint::ElbowFlexion);
    ASSERT_EQ(rom.rowCount(), 4);
    EXPECT_EQ(rom.data(rom.index(0, RomHistoryModel::Range)).toString(), QStringLiteral("90.0"));
    EXPECT_DOUBLE_EQ(rom.data(rom.index(3, RomHistoryModel::Range), kRawValueRole).toDouble(),
                     std::numbers::pi / 2 + 0.3);
    rom.setQuery(patientId, Joint::ShoulderFlexion);
    EXPECT_EQ(rom.rowCount(), 0);
    sessions.setPatient(0);
    EXPECT_EQ(sessions.rowCount(), 0);
}

ARMREHAB_ON_BOTH_ENGINES(ModelsTest);
