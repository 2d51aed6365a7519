// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Connection to the clinic database. The embedded default is one SQLite file
// in the user's data directory; see docs/architecture.md ("Database").

#include <QSqlDatabase>
#include <QString>

#include <stdexcept>

namespace armrehab::db {

/// Any failure to open, check or use the database. The message names the
/// file (or server) and what went wrong, in words a clinic administrator can act on.
class DatabaseError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// An open connection. Not copyable; one per thread (Qt SQL rule).
class Database {
public:
    /// Opens (creating if needed) the SQLite file at `path`: parent folders are
    /// created, the file is made private to the user (mode 0600), WAL journal,
    /// foreign keys on, a 5 s busy timeout, and `PRAGMA quick_check` must pass.
    /// @throws DatabaseError naming the file when any of these fails.
    static Database openSqlite(const QString& path);

    Database(Database&& other) noexcept;
    Database& operator=(Database&& other) noexcept;
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;
    ~Database();

    /// The Qt connection, for repositories and models.
    QSqlDatabase connection() const;
    /// "QSQLITE" or "QPSQL".
    QString driverName() const;
    /// File path (SQLite) or "host:port/dbname" (PostgreSQL).
    QString location() const { return m_location; }

private:
    Database(QString connectionName, QString location);
    void close() noexcept;

    QString m_connectionName;
    QString m_location;
};

/// Where the embedded database lives by default:
/// `QStandardPaths::AppDataLocation/armrehab.sqlite`.
QString defaultSqlitePath();

}  // namespace armrehab::db
