// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Connection to the clinic database. The embedded default is one SQLite file
// in the user's data directory; clinics where several workstations share one
// patient base use a PostgreSQL server. The same repository code runs on both
// (Qt SQL, QSQLITE / QPSQL); see docs/database.md.

#include <QDateTime>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QString>
#include <QVariant>

#include <initializer_list>
#include <stdexcept>
#include <vector>

namespace armrehab::db {

/// Any failure to open, check or use the database. The message names the
/// file (or server) and what went wrong, in words a clinic administrator can act on.
class DatabaseError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class Engine { Sqlite, Postgres };

/// Where a PostgreSQL server is and who connects. Parsed from a libpq-style
/// connection string: space-separated `key=value` pairs, values optionally in
/// single quotes (`\'` and `\\` escapes inside). Keys: host, port, dbname,
/// user, password, schema (an ArmRehab key: the tables live in this schema,
/// created if missing; default `public`); any other key (sslmode, sslrootcert,
/// connect_timeout, ...) is passed on to libpq unchanged.
struct PgParams {
    QString host = QStringLiteral("localhost");
    int port = 5432;
    QString dbname;
    QString user;
    QString password;  ///< empty: libpq looks at PGPASSWORD / ~/.pgpass
    QString schema;    ///< empty: the server's default search_path
    QString options;   ///< extra libpq options, "key=value key=value"

    /// @throws DatabaseError "expected key=value, got ..." on malformed input.
    static PgParams parse(const QString& conninfo);
    /// "host:port/dbname" (and "#schema"), never the password.
    QString describe() const;
};

/// Which database to open: an SQLite file or a PostgreSQL server.
struct ConnectionSpec {
    Engine engine = Engine::Sqlite;
    QString sqlitePath;  ///< Engine::Sqlite
    PgParams pg;         ///< Engine::Postgres

    static ConnectionSpec sqlite(const QString& path);
    static ConnectionSpec postgres(const PgParams& params);
};

/// An open connection. Not copyable; one per thread (Qt SQL rule).
class Database {
public:
    /// Opens (creating if needed) the SQLite file at `path`: parent folders are
    /// created, the file is made private to the user (mode 0600), WAL journal,
    /// synchronous=FULL (a committed transaction survives power loss),
    /// foreign keys on, a 5 s busy timeout, and `PRAGMA quick_check` must pass.
    /// @throws DatabaseError naming the file when any of these fails.
    static Database openSqlite(const QString& path);
    /// Connects to a PostgreSQL server (QPSQL). Session time zone UTC, UTF-8;
    /// with `params.schema` set, the schema is created if missing and becomes
    /// the search path.
    /// @throws DatabaseError naming the server when the connection fails.
    static Database openPostgres(const PgParams& params);
    /// Dispatches to openSqlite or openPostgres. Does not migrate (see schema.h).
    static Database open(const ConnectionSpec& spec);

    Database(Database&& other) noexcept;
    Database& operator=(Database&& other) noexcept;
    Database(const Database&) = delete;
    Database& operator=(const Database&) = delete;
    ~Database();

    /// The Qt connection, for repositories and models.
    QSqlDatabase connection() const;
    /// "QSQLITE" or "QPSQL".
    QString driverName() const;
    Engine engine() const { return m_spec.engine; }
    const ConnectionSpec& spec() const { return m_spec; }
    /// File path (SQLite) or "host:port/dbname" (PostgreSQL).
    QString location() const { return m_location; }

    /// Prepares `sql` (with `?` placeholders) and binds `params` in order.
    /// Every value reaches the server as a bound parameter, never as SQL text.
    /// @throws DatabaseError naming the location, the statement and the error.
    QSqlQuery prepare(const QString& sql, std::initializer_list<QVariant> params = {}) const;
    QSqlQuery prepare(const QString& sql, const std::vector<QVariant>& params) const;
    /// prepare() + exec(); the query is positioned before the first row.
    QSqlQuery exec(const QString& sql, std::initializer_list<QVariant> params = {}) const;
    QSqlQuery exec(const QString& sql, const std::vector<QVariant>& params) const;
    /// exec() and the first column of the first row (null QVariant if no row).
    QVariant scalar(const QString& sql, std::initializer_list<QVariant> params = {}) const;
    QVariant scalar(const QString& sql, const std::vector<QVariant>& params) const;
    /// Runs an `INSERT ... RETURNING id` and returns the new id.
    qint64 insert(const QString& sql, const std::vector<QVariant>& params) const;

    /// Full consistency check: SQLite `integrity_check` + `foreign_key_check`;
    /// PostgreSQL: the server answers and no foreign-key orphan exists in the
    /// ArmRehab tables (the server keeps its own pages consistent).
    /// @return an empty list when healthy, otherwise one line per problem.
    QStringList integrityProblems() const;

    /// Online backup while the database is in use. SQLite: `VACUUM INTO`
    /// (a consistent, compacted copy; file mode 0600). PostgreSQL: `pg_dump
    /// --format=custom` (restore with pg_restore). The file must not exist.
    /// @throws DatabaseError naming the target when the backup fails.
    void backupTo(const QString& targetFile) const;

private:
    Database(QString connectionName, QString location, ConnectionSpec spec);
    void close() noexcept;

    friend class Transaction;
    QString m_connectionName;
    QString m_location;
    ConnectionSpec m_spec;
    mutable int m_transactionDepth = 0;     ///< open Transaction objects (nesting)
    mutable bool m_rollbackOnly = false;    ///< an inner Transaction ended without commit
};

/// A write transaction, rolled back unless commit() is called. On SQLite it
/// is `BEGIN IMMEDIATE`, so a writer waits for the busy timeout instead of
/// failing half-way when another process writes at the same time.
/// Transactions nest: an inner one joins the outer one; if an inner one ends
/// without commit, the outer commit fails and everything is rolled back.
class Transaction {
public:
    explicit Transaction(const Database& db);
    Transaction(const Transaction&) = delete;
    Transaction& operator=(const Transaction&) = delete;
    ~Transaction();
    /// @throws DatabaseError when the commit fails (the transaction is then rolled back).
    void commit();

private:
    const Database& m_db;
    bool m_open = false;
    bool m_outer = false;
};

/// Where the embedded database lives by default:
/// `QStandardPaths::AppDataLocation/armrehab.sqlite`.
QString defaultSqlitePath();

/// Current UTC time as stored in timestamp columns ("yyyy-MM-ddThh:mm:ss.zzzZ").
QString nowUtcText();
/// A timestamp column read back (QString on SQLite, QDateTime on PostgreSQL)
/// as a UTC QDateTime; invalid for NULL.
QDateTime timestampFromColumn(const QVariant& value);
/// `t` in the stored timestamp form (UTC, milliseconds, trailing Z).
QString timestampText(const QDateTime& t);

}  // namespace armrehab::db
