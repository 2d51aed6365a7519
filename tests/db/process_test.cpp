// SPDX-License-Identifier: GPL-3.0-or-later
// Several processes on one database: a writer killed with SIGKILL in the
// middle of a long transaction, and two writers at once.
#include "db/repository.h"
#include "db/schema.h"

#include "test_support.h"

#include <QElapsedTimer>
#include <QProcess>
#include <QThread>

#include <memory>
#include <vector>

using namespace armrehab::db;
using armrehab::test::EngineTest;
using armrehab::test::helperPath;

namespace {

class ProcessTest : public EngineTest {};

}  // namespace

TEST_P(ProcessTest, kill_9_during_a_long_write_transaction_loses_only_the_uncommitted_rows) {
    { const Database db = openMigrated(); }
    QProcess child;
    child.setProcessChannelMode(QProcess::SeparateChannels);
    child.start(helperPath(), cliArgs() << QStringLiteral("crash"));
    ASSERT_TRUE(child.waitForStarted(10000));
    int committed = -1;
    bool inTransaction = false;
    QElapsedTimer timer;
    timer.start();
    while (!inTransaction && timer.elapsed() < 60000) {
        if (!child.canReadLine() && !child.waitForReadyRead(1000)) {
            if (child.state() == QProcess::NotRunning) break;
            continue;
        }
        while (child.canReadLine()) {
            const QString line = QString::fromUtf8(child.readLine()).trimmed();
            if (line.startsWith(QLatin1String("committed "))) committed = line.mid(10).toInt();
            if (line == QLatin1String("in-transaction")) inTransaction = true;
        }
    }
    ASSERT_TRUE(inTransaction) << "helper did not reach its long transaction: "
                               << child.readAllStandardError().toStdString();
    QThread::msleep(150);  // let it write more uncommitted rows
    child.kill();          // SIGKILL
    ASSERT_TRUE(child.waitForFinished(10000));
    EXPECT_EQ(child.exitStatus(), QProcess::CrashExit);
    ASSERT_EQ(committed, 100);

    const Database db = openMigrated();  // quick_check on open (SQLite)
    EXPECT_TRUE(db.integrityProblems().isEmpty()) << db.integrityProblems().join("; ").toStdString();
    EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM sessions WHERE notes LIKE 'c%'").toInt(), committed);
    EXPECT_EQ(db.scalar("SELECT COUNT(DISTINCT notes) FROM sessions WHERE notes LIKE 'c%'").toInt(), committed);
    EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM sessions WHERE notes LIKE 'u%'").toInt(), 0);
    // The database keeps working after the crash.
    Repository repo(db, therapist());
    const auto p = repo.findPatientByRecordNumber("CRASH");
    ASSERT_TRUE(p.has_value());
    Session s;
    s.patientId = p->id;
    s.startedAt = QDateTime::currentDateTimeUtc();
    EXPECT_NO_THROW(repo.addSession(s));
}

TEST_P(ProcessTest, two_processes_writing_sessions_at_once_lose_nothing) {
    {
        const Database db = openMigrated();
        Repository repo(db, therapist());
        Patient p;
        p.recordNumber = "CONC";
        p.familyName = "Concurrent";
        repo.addPatient(p);
    }
    constexpr int kPerProcess = 120;
    QProcess a;
    QProcess b;
    a.start(helperPath(), cliArgs() << "write" << "A" << QString::number(kPerProcess));
    b.start(helperPath(), cliArgs() << "write" << "B" << QString::number(kPerProcess));
    ASSERT_TRUE(a.waitForFinished(120000));
    ASSERT_TRUE(b.waitForFinished(120000));
    EXPECT_EQ(a.exitCode(), 0) << a.readAllStandardError().toStdString();
    EXPECT_EQ(b.exitCode(), 0) << b.readAllStandardError().toStdString();

    const Database db = openMigrated();
    EXPECT_TRUE(db.integrityProblems().isEmpty());
    for (const char* tag : {"A-%", "B-%"}) {
        EXPECT_EQ(db.scalar("SELECT COUNT(DISTINCT notes) FROM sessions WHERE notes LIKE ?", {tag}).toInt(), kPerProcess)
            << tag;
    }
    EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM sessions").toInt(), 2 * kPerProcess);
    EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM trial_results").toInt(), 2 * kPerProcess);
    EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM joint_rom").toInt(), 2 * kPerProcess);
    EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM patients").toInt(), 1);
    // Each writer's sessions carry their own results (no cross-wiring).
    EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM sessions s JOIN trials t ON t.session_id = s.id "
                        "JOIN trial_results r ON r.trial_id = t.id WHERE s.notes = ? AND r.movements_detected = ?",
                        {"B-37", 37 % 25})
                  .toInt(),
              1);
}

TEST_P(ProcessTest, three_processes_opening_a_new_database_at_once_migrate_it_once) {
    std::vector<std::unique_ptr<QProcess>> children;
    for (int i = 0; i < 3; ++i) {
        children.push_back(std::make_unique<QProcess>());
        children.back()->start(helperPath(), cliArgs() << "migrate");
    }
    for (auto& c : children) {
        ASSERT_TRUE(c->waitForFinished(60000));
        EXPECT_EQ(c->exitCode(), 0) << c->readAllStandardError().toStdString();
        EXPECT_EQ(QString::fromUtf8(c->readAllStandardOutput()).trimmed(),
                  QStringLiteral("version %1").arg(latestSchemaVersion()));
    }
    const Database db = openMigrated();
    EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM schema_migrations").toInt(), latestSchemaVersion());
    EXPECT_TRUE(db.integrityProblems().isEmpty());
}

ARMREHAB_ON_BOTH_ENGINES(ProcessTest);
