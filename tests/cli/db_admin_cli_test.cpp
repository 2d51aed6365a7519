// SPDX-License-Identifier: GPL-3.0-or-later
// armrehab-cli db erase-patient and db restore as processes: the confirmation
// typed on standard input (or --yes), the administrator's password, the audit
// entry with that administrator as actor, and nothing changed on refusal.
#include "cli_runner.h"

#include "../db/session_fixture.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QUuid>

#include <gtest/gtest.h>

using armrehab::test::CliResult;

namespace {

const QString kPassword = QStringLiteral("a long admin password");

/// Runs the CLI with ARMREHAB_PASSWORD = `password` (when given) and `input`
/// on standard input.
CliResult run(const QStringList& args, const QString& input = {}, const QString& password = kPassword) {
    static QTemporaryDir home;
    QProcessEnvironment env = armrehab::test::isolatedEnvironment();
    env.insert(QStringLiteral("HOME"), home.path());
    if (!password.isNull()) env.insert(QStringLiteral("ARMREHAB_PASSWORD"), password);
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(armrehab::test::cliPath(), args);
    p.waitForStarted();
    p.write(input.toUtf8());
    p.closeWriteChannel();
    CliResult r;
    if (!p.waitForFinished(120000) || p.exitStatus() != QProcess::NormalExit) {
        p.kill();
        p.waitForFinished();
        r.crashed = true;
    } else {
        r.exitCode = p.exitCode();
    }
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

std::string show(const CliResult& r) {
    return (QStringLiteral("exit %1\n").arg(r.exitCode) + r.out + QStringLiteral("\n--- stderr:\n") + r.err)
        .toStdString();
}

QStringList withDb(const QString& file, QStringList args) {
    args << QStringLiteral("--database") << file;
    return args;
}

/// A query on the SQLite file, read by Qt's own driver (not the product's code).
QVariantList column(const QString& file, const QString& sql) {
    const QString name = QUuid::createUuid().toString();
    QVariantList values;
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(file);
        if (db.open()) {
            QSqlQuery q(db);
            if (q.exec(sql)) {
                while (q.next()) values << q.value(0);
            }
        }
    }
    QSqlDatabase::removeDatabase(name);
    return values;
}

class DbAdminCli : public ::testing::Test {
protected:
    void SetUp() override {
        file = dir.filePath(QStringLiteral("clinic.sqlite"));
        const CliResult init = run(withDb(file, {"db", "init", "--admin", "boss"}));
        ASSERT_EQ(init.exitCode, 0) << show(init);
    }
    QTemporaryDir dir;
    QString file;
};

}  // namespace

TEST_F(DbAdminCli, erase_patient_asks_for_the_record_number_and_audits_the_administrator) {
    const QString session = dir.filePath(QStringLiteral("rec/s1"));
    ASSERT_TRUE(armrehab::test::makeSessionFolder(session));
    ASSERT_EQ(run(withDb(file, {"db", "add-patient", "MRN-1", "--family-name", "Erased"})).exitCode, 0);
    ASSERT_EQ(run(withDb(file, {"db", "add-patient", "MRN-2", "--family-name", "Kept"})).exitCode, 0);
    ASSERT_EQ(run(withDb(file, {"db", "import-session", session, "--patient", "MRN-1"})).exitCode, 0);

    const CliResult noUser = run(withDb(file, {"db", "erase-patient", "MRN-1"}));
    EXPECT_EQ(noUser.exitCode, 2) << show(noUser);
    const CliResult wrongPassword = run(withDb(file, {"db", "erase-patient", "MRN-1", "--user", "boss", "--yes"}), {},
                                        QStringLiteral("not the password"));
    EXPECT_EQ(wrongPassword.exitCode, 1) << show(wrongPassword);
    const CliResult wrongAnswer = run(withDb(file, {"db", "erase-patient", "MRN-1", "--user", "boss"}), "MRN-2\n");
    EXPECT_EQ(wrongAnswer.exitCode, 1) << show(wrongAnswer);
    EXPECT_TRUE(wrongAnswer.err.contains("This erases patient MRN-1 and 1 session(s)")) << show(wrongAnswer);
    EXPECT_TRUE(wrongAnswer.err.contains("not confirmed (expected 'MRN-1', got 'MRN-2'); nothing was changed"))
        << show(wrongAnswer);
    const CliResult noAnswer = run(withDb(file, {"db", "erase-patient", "MRN-1", "--user", "boss"}));
    EXPECT_EQ(noAnswer.exitCode, 1) << show(noAnswer);
    EXPECT_EQ(column(file, "SELECT COUNT(*) FROM patients").value(0).toInt(), 2);
    EXPECT_TRUE(QFileInfo::exists(session + "/meta.json"));

    const CliResult ok = run(withDb(file, {"db", "erase-patient", "MRN-1", "--user", "boss"}), "MRN-1\n");
    ASSERT_EQ(ok.exitCode, 0) << show(ok);
    EXPECT_EQ(ok.out, "patient MRN-1 erased: 1 session(s), 1 recording folder(s) deleted\n") << show(ok);
    EXPECT_EQ(column(file, "SELECT record_number FROM patients"), QVariantList{"MRN-2"});
    EXPECT_EQ(column(file, "SELECT COUNT(*) FROM sessions").value(0).toInt(), 0);
    EXPECT_FALSE(QFileInfo::exists(session)) << "the recording folder is erased with the patient";
    const QVariantList actors = column(file, "SELECT actor FROM audit_log WHERE action = 'erase'");
    EXPECT_EQ(actors, QVariantList{"boss"}) << "the erase is audited under the administrator who confirmed it";
    const QVariantList details = column(file, "SELECT details FROM audit_log WHERE action = 'erase'");
    ASSERT_EQ(details.size(), 1);
    EXPECT_FALSE(details.first().toString().contains("Erased")) << "the audit log holds no names";

    const CliResult again = run(withDb(file, {"db", "erase-patient", "MRN-1", "--user", "boss", "--yes"}));
    EXPECT_EQ(again.exitCode, 1) << show(again);
    EXPECT_TRUE(again.err.contains("no patient with record number 'MRN-1'")) << show(again);
    const CliResult keep =
        run(withDb(file, {"db", "erase-patient", "MRN-2", "--user", "boss", "--yes", "--keep-recordings"}));
    EXPECT_EQ(keep.exitCode, 0) << show(keep);
    EXPECT_EQ(keep.out, "patient MRN-2 erased: 0 session(s)\n") << show(keep);
}

TEST_F(DbAdminCli, erase_patient_needs_an_administrator) {
    ASSERT_EQ(run(withDb(file, {"db", "add-patient", "MRN-1", "--family-name", "X"})).exitCode, 0);
    // A therapist account, written with the product's own API through the CLI is
    // not possible (only the first account); demote the administrator instead.
    ASSERT_EQ(column(file, "SELECT COUNT(*) FROM users").value(0).toInt(), 1);
    {
        const QString name = QUuid::createUuid().toString();
        {
            QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
            db.setDatabaseName(file);
            ASSERT_TRUE(db.open());
            QSqlQuery q(db);
            ASSERT_TRUE(q.exec("UPDATE users SET role = 'therapist'"));
        }
        QSqlDatabase::removeDatabase(name);
    }
    const CliResult r = run(withDb(file, {"db", "erase-patient", "MRN-1", "--user", "boss", "--yes"}));
    EXPECT_EQ(r.exitCode, 1) << show(r);
    EXPECT_TRUE(r.err.contains("not an administrator")) << show(r);
    EXPECT_EQ(column(file, "SELECT COUNT(*) FROM patients").value(0).toInt(), 1);
}

TEST_F(DbAdminCli, restore_replaces_the_database_keeps_the_old_one_aside_and_audits) {
    ASSERT_EQ(run(withDb(file, {"db", "add-patient", "MRN-A", "--family-name", "Before"})).exitCode, 0);
    const QString backup = dir.filePath(QStringLiteral("b.sqlite"));
    ASSERT_EQ(run(withDb(file, {"db", "backup", "--out", backup})).exitCode, 0);
    ASSERT_EQ(run(withDb(file, {"db", "add-patient", "MRN-B", "--family-name", "After"})).exitCode, 0);
    const QByteArray backupBytes = [&] {
        QFile f(backup);
        return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
    }();

    const CliResult no = run(withDb(file, {"db", "restore", backup, "--user", "boss"}), "yes\n");
    EXPECT_EQ(no.exitCode, 1) << show(no);
    EXPECT_TRUE(no.err.contains("not confirmed (expected 'restore', got 'yes')")) << show(no);
    EXPECT_EQ(column(file, "SELECT COUNT(*) FROM patients").value(0).toInt(), 2) << "refused: nothing changed";
    EXPECT_EQ(QDir(dir.path()).entryList({"*restoring*"}, QDir::Files), QStringList{}) << "no staged copy is left";

    const CliResult ok = run(withDb(file, {"db", "restore", backup, "--user", "boss"}), "restore\n");
    ASSERT_EQ(ok.exitCode, 0) << show(ok);
    EXPECT_TRUE(ok.out.contains("(1 patient(s), schema version")) << show(ok);
    EXPECT_EQ(column(file, "SELECT record_number FROM patients"), QVariantList{"MRN-A"});
    EXPECT_EQ(column(file, "SELECT actor FROM audit_log WHERE action = 'restore'"), QVariantList{"boss"});
    const QStringList aside = QDir(dir.path()).entryList({"clinic.sqlite.before-restore-*"}, QDir::Files);
    ASSERT_EQ(aside.size(), 1) << aside.join(' ').toStdString();
    EXPECT_EQ(column(dir.filePath(aside.first()), "SELECT COUNT(*) FROM patients").value(0).toInt(), 2)
        << "the replaced database is kept whole";
    EXPECT_EQ(QFileInfo(file).permissions() & (QFileDevice::ReadGroup | QFileDevice::ReadOther), 0);
    QFile after(backup);
    ASSERT_TRUE(after.open(QIODevice::ReadOnly));
    EXPECT_EQ(after.readAll(), backupBytes) << "the backup file itself is never changed";
    const CliResult check = run(withDb(file, {"db", "check"}));
    EXPECT_EQ(check.exitCode, 0) << show(check);
}

TEST_F(DbAdminCli, restore_refuses_a_damaged_or_missing_backup_and_a_wrong_password) {
    const QString junk = dir.filePath(QStringLiteral("junk.sqlite"));
    {
        QFile f(junk);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(8192, '\x5a'));
    }
    const CliResult damaged = run(withDb(file, {"db", "restore", junk, "--user", "boss", "--yes"}));
    EXPECT_EQ(damaged.exitCode, 1) << show(damaged);
    EXPECT_TRUE(damaged.err.contains("junk.sqlite")) << show(damaged);
    const CliResult missing = run(withDb(file, {"db", "restore", dir.filePath("none.sqlite"), "--user", "boss", "--yes"}));
    EXPECT_EQ(missing.exitCode, 1) << show(missing);
    EXPECT_TRUE(missing.err.contains("no such backup file")) << show(missing);
    const QString backup = dir.filePath(QStringLiteral("b.sqlite"));
    ASSERT_EQ(run(withDb(file, {"db", "backup", "--out", backup})).exitCode, 0);
    const CliResult wrong =
        run(withDb(file, {"db", "restore", backup, "--user", "boss", "--yes"}), {}, QStringLiteral("wrong password"));
    EXPECT_EQ(wrong.exitCode, 1) << show(wrong);
    const CliResult noUser = run(withDb(file, {"db", "restore", backup}));
    EXPECT_EQ(noUser.exitCode, 2) << show(noUser);
    EXPECT_TRUE(QDir(dir.path()).entryList({"clinic.sqlite.*"}, QDir::Files).isEmpty())
        << "nothing moved aside or staged after a refusal";
    EXPECT_EQ(run(withDb(file, {"db", "check"})).exitCode, 0);
}
