// SPDX-License-Identifier: GPL-3.0-or-later
// The embedded SQLite connection against real files.
#include "db/database.h"

#include <QFile>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QVariant>

#include <gtest/gtest.h>

using armrehab::db::Database;
using armrehab::db::DatabaseError;

namespace {

QVariant scalar(const Database& db, const QString& sql) {
    QSqlQuery q(db.connection());
    EXPECT_TRUE(q.exec(sql)) << sql.toStdString();
    EXPECT_TRUE(q.next());
    return q.value(0);
}

}  // namespace

TEST(SqliteDatabase, creates_a_private_file_in_missing_folders_with_wal_and_foreign_keys) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("a/b/clinic.sqlite"));
    const Database db = Database::openSqlite(path);
    EXPECT_TRUE(QFile::exists(path));
    EXPECT_EQ(QFile::permissions(path) & (QFileDevice::ReadGroup | QFileDevice::ReadOther |
                                          QFileDevice::WriteGroup | QFileDevice::WriteOther),
              QFileDevice::Permissions());
    EXPECT_EQ(scalar(db, QStringLiteral("PRAGMA journal_mode")).toString(), QStringLiteral("wal"));
    EXPECT_EQ(scalar(db, QStringLiteral("PRAGMA foreign_keys")).toInt(), 1);
    EXPECT_EQ(db.driverName(), QStringLiteral("QSQLITE"));
}

TEST(SqliteDatabase, keeps_committed_rows_across_reopen) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("clinic.sqlite"));
    {
        const Database db = Database::openSqlite(path);
        QSqlQuery q(db.connection());
        ASSERT_TRUE(q.exec(QStringLiteral("CREATE TABLE t(x TEXT)")));
        ASSERT_TRUE(q.exec(QStringLiteral("INSERT INTO t VALUES ('O''Brien 李 🙂')")));
    }
    const Database db = Database::openSqlite(path);
    EXPECT_EQ(scalar(db, QStringLiteral("SELECT x FROM t")).toString(), QStringLiteral("O'Brien 李 🙂"));
}

TEST(SqliteDatabase, refuses_a_file_that_is_not_a_database_and_names_it) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("notes.sqlite"));
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(QByteArray(8192, 'x'));
    file.close();
    try {
        (void)Database::openSqlite(path);
        FAIL() << "expected DatabaseError";
    } catch (const DatabaseError& e) {
        EXPECT_NE(std::string(e.what()).find("notes.sqlite"), std::string::npos) << e.what();
    }
}

TEST(SqliteDatabase, rejects_an_empty_path_with_expected_got_message) {
    try {
        (void)Database::openSqlite(QString());
        FAIL() << "expected DatabaseError";
    } catch (const DatabaseError& e) {
        EXPECT_NE(std::string(e.what()).find("expected"), std::string::npos) << e.what();
    }
}

TEST(SqliteDatabase, two_open_connections_to_one_file_see_each_others_commits) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("clinic.sqlite"));
    const Database a = Database::openSqlite(path);
    const Database b = Database::openSqlite(path);
    QSqlQuery qa(a.connection());
    ASSERT_TRUE(qa.exec(QStringLiteral("CREATE TABLE t(x INTEGER)")));
    ASSERT_TRUE(qa.exec(QStringLiteral("INSERT INTO t VALUES (42)")));
    EXPECT_EQ(scalar(b, QStringLiteral("SELECT x FROM t")).toInt(), 42);
}
