// SPDX-License-Identifier: GPL-3.0-or-later
#include "db/database.h"

#include <QAtomicInteger>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>

#include <utility>

namespace armrehab::db {
namespace {

QString nextConnectionName() {
    static QAtomicInteger<int> counter{0};
    return QStringLiteral("armrehab-%1").arg(counter.fetchAndAddRelaxed(1));
}

void exec(QSqlDatabase& db, const QString& sql, const QString& location) {
    QSqlQuery query(db);
    if (!query.exec(sql)) {
        throw DatabaseError(QStringLiteral("%1: '%2' failed: %3")
                                .arg(location, sql, query.lastError().text())
                                .toStdString());
    }
}

}  // namespace

Database::Database(QString connectionName, QString location)
    : m_connectionName(std::move(connectionName)), m_location(std::move(location)) {}

Database::Database(Database&& other) noexcept
    : m_connectionName(std::exchange(other.m_connectionName, QString())),
      m_location(std::move(other.m_location)) {}

Database& Database::operator=(Database&& other) noexcept {
    if (this != &other) {
        close();
        m_connectionName = std::exchange(other.m_connectionName, QString());
        m_location = std::move(other.m_location);
    }
    return *this;
}

Database::~Database() { close(); }

void Database::close() noexcept {
    if (m_connectionName.isEmpty()) return;
    {
        QSqlDatabase db = QSqlDatabase::database(m_connectionName, false);
        if (db.isValid()) db.close();
    }
    QSqlDatabase::removeDatabase(m_connectionName);
    m_connectionName.clear();
}

QSqlDatabase Database::connection() const { return QSqlDatabase::database(m_connectionName, false); }

QString Database::driverName() const { return connection().driverName(); }

Database Database::openSqlite(const QString& path) {
    if (path.isEmpty()) throw DatabaseError("expected a SQLite file path, got an empty string");
    const QFileInfo info(path);
    if (!QDir().mkpath(info.absolutePath())) {
        throw DatabaseError(QStringLiteral("cannot create the database folder %1")
                                .arg(info.absolutePath())
                                .toStdString());
    }
    // Create the file ourselves first so that it is private from its first byte.
    if (!info.exists()) {
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly)) {
            throw DatabaseError(QStringLiteral("cannot create %1: %2").arg(path, file.errorString()).toStdString());
        }
        file.close();
    }
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);

    Database result(nextConnectionName(), info.absoluteFilePath());
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), result.m_connectionName);
    db.setDatabaseName(info.absoluteFilePath());
    db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=5000"));
    if (!db.open()) {
        throw DatabaseError(QStringLiteral("cannot open %1: %2").arg(path, db.lastError().text()).toStdString());
    }
    exec(db, QStringLiteral("PRAGMA foreign_keys = ON"), result.m_location);
    exec(db, QStringLiteral("PRAGMA journal_mode = WAL"), result.m_location);
    exec(db, QStringLiteral("PRAGMA synchronous = NORMAL"), result.m_location);

    QSqlQuery check(db);
    if (!check.exec(QStringLiteral("PRAGMA quick_check")) || !check.next()) {
        throw DatabaseError(QStringLiteral("%1: integrity check could not run: %2")
                                .arg(path, check.lastError().text())
                                .toStdString());
    }
    const QString verdict = check.value(0).toString();
    if (verdict != QLatin1String("ok")) {
        throw DatabaseError(QStringLiteral("%1 is damaged (quick_check: %2); restore it from a backup")
                                .arg(path, verdict)
                                .toStdString());
    }
    return result;
}

QString defaultSqlitePath() {
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("armrehab.sqlite"));
}

}  // namespace armrehab::db
