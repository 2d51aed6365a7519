// SPDX-License-Identifier: GPL-3.0-or-later
#include "db/database.h"

#include <QAtomicInteger>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>
#include <QRegularExpression>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QTimeZone>

#include <utility>

namespace armrehab::db {
namespace {

QString nextConnectionName() {
    static QAtomicInteger<int> counter{0};
    return QStringLiteral("armrehab-%1").arg(counter.fetchAndAddRelaxed(1));
}

void execRaw(QSqlDatabase& db, const QString& sql, const QString& location) {
    QSqlQuery query(db);
    if (!query.exec(sql)) {
        throw DatabaseError(QStringLiteral("%1: '%2' failed: %3")
                                .arg(location, sql, query.lastError().text())
                                .toStdString());
    }
}

/// Quotes a libpq connection-string value.
QString pgQuote(const QString& value) {
    QString v = value;
    v.replace(QLatin1Char('\\'), QStringLiteral("\\\\"));
    v.replace(QLatin1Char('\''), QStringLiteral("\\'"));
    return QLatin1Char('\'') + v + QLatin1Char('\'');
}

/// Creates `path` empty with mode 0600, so a backup is private from its first byte.
void createPrivateEmptyFile(const QString& path) {
    const QFileInfo info(path);
    if (info.exists()) {
        throw DatabaseError(
            QStringLiteral("backup target %1 already exists; expected a new file name").arg(path).toStdString());
    }
    if (!QDir().mkpath(info.absolutePath())) {
        throw DatabaseError(QStringLiteral("cannot create the backup folder %1").arg(info.absolutePath()).toStdString());
    }
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::NewOnly)) {
        throw DatabaseError(QStringLiteral("cannot create %1: %2").arg(path, file.errorString()).toStdString());
    }
    file.close();
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
}

}  // namespace

// --- PgParams / ConnectionSpec ---------------------------------------------------

PgParams PgParams::parse(const QString& conninfo) {
    PgParams p;
    QStringList extra;
    qsizetype i = 0;
    const qsizetype n = conninfo.size();
    auto skipSpace = [&] {
        while (i < n && conninfo.at(i).isSpace()) ++i;
    };
    skipSpace();
    while (i < n) {
        const qsizetype keyStart = i;
        while (i < n && conninfo.at(i) != QLatin1Char('=') && !conninfo.at(i).isSpace()) ++i;
        const QString key = conninfo.mid(keyStart, i - keyStart);
        skipSpace();
        if (key.isEmpty() || i >= n || conninfo.at(i) != QLatin1Char('=')) {
            throw DatabaseError(QStringLiteral("PostgreSQL connection string: expected key=value, got '%1'")
                                    .arg(conninfo.mid(keyStart).section(QLatin1Char(' '), 0, 0))
                                    .toStdString());
        }
        ++i;  // '='
        skipSpace();
        QString value;
        if (i < n && conninfo.at(i) == QLatin1Char('\'')) {
            ++i;
            bool closed = false;
            while (i < n) {
                const QChar c = conninfo.at(i++);
                if (c == QLatin1Char('\\') && i < n) {
                    value += conninfo.at(i++);
                } else if (c == QLatin1Char('\'')) {
                    closed = true;
                    break;
                } else {
                    value += c;
                }
            }
            if (!closed) {
                throw DatabaseError(QStringLiteral("PostgreSQL connection string: expected a closing quote "
                                                   "after %1=, got the end of the string")
                                        .arg(key)
                                        .toStdString());
            }
        } else {
            const qsizetype valueStart = i;
            while (i < n && !conninfo.at(i).isSpace()) ++i;
            value = conninfo.mid(valueStart, i - valueStart);
        }
        if (key == QLatin1String("host") || key == QLatin1String("hostaddr")) {
            p.host = value;
        } else if (key == QLatin1String("port")) {
            bool ok = false;
            p.port = value.toInt(&ok);
            if (!ok || p.port <= 0 || p.port > 65535) {
                throw DatabaseError(QStringLiteral("PostgreSQL connection string: expected a port 1..65535, got '%1'")
                                        .arg(value)
                                        .toStdString());
            }
        } else if (key == QLatin1String("dbname")) {
            p.dbname = value;
        } else if (key == QLatin1String("user")) {
            p.user = value;
        } else if (key == QLatin1String("password")) {
            p.password = value;
        } else if (key == QLatin1String("schema")) {
            p.schema = value;
        } else {
            extra << key + QLatin1Char('=') + pgQuote(value);
        }
        skipSpace();
    }
    p.options = extra.join(QLatin1Char(' '));
    return p;
}

QString PgParams::describe() const {
    QString d = QStringLiteral("postgresql://%1:%2/%3").arg(host).arg(port).arg(dbname);
    if (!schema.isEmpty()) d += QLatin1Char('#') + schema;
    return d;
}

ConnectionSpec ConnectionSpec::sqlite(const QString& path) {
    ConnectionSpec s;
    s.engine = Engine::Sqlite;
    s.sqlitePath = path;
    return s;
}

ConnectionSpec ConnectionSpec::postgres(const PgParams& params) {
    ConnectionSpec s;
    s.engine = Engine::Postgres;
    s.pg = params;
    return s;
}

// --- Database ----------------------------------------------------------------------

Database::Database(QString connectionName, QString location, ConnectionSpec spec)
    : m_connectionName(std::move(connectionName)), m_location(std::move(location)), m_spec(std::move(spec)) {}

Database::Database(Database&& other) noexcept
    : m_connectionName(std::exchange(other.m_connectionName, QString())),
      m_location(std::move(other.m_location)),
      m_spec(std::move(other.m_spec)),
      m_transactionDepth(std::exchange(other.m_transactionDepth, 0)),
      m_rollbackOnly(std::exchange(other.m_rollbackOnly, false)) {}

Database& Database::operator=(Database&& other) noexcept {
    if (this != &other) {
        close();
        m_connectionName = std::exchange(other.m_connectionName, QString());
        m_location = std::move(other.m_location);
        m_spec = std::move(other.m_spec);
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
    // Create the file ourselves first so that it is private from its first
    // byte. NewOnly: never truncate a database another process has just
    // created between our check and our open.
    if (!info.exists()) {
        QFile file(path);
        if (!file.open(QIODevice::WriteOnly | QIODevice::NewOnly) && !QFileInfo::exists(path)) {
            throw DatabaseError(QStringLiteral("cannot create %1: %2").arg(path, file.errorString()).toStdString());
        }
        file.close();
    }
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);

    Database result(nextConnectionName(), info.absoluteFilePath(), ConnectionSpec::sqlite(info.absoluteFilePath()));
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), result.m_connectionName);
    db.setDatabaseName(info.absoluteFilePath());
    db.setConnectOptions(QStringLiteral("QSQLITE_BUSY_TIMEOUT=5000"));
    if (!db.open()) {
        throw DatabaseError(QStringLiteral("cannot open %1: %2").arg(path, db.lastError().text()).toStdString());
    }
    execRaw(db, QStringLiteral("PRAGMA foreign_keys = ON"), result.m_location);
    execRaw(db, QStringLiteral("PRAGMA journal_mode = WAL"), result.m_location);
    // Deleted rows are overwritten with zeros, so an erased patient does not
    // linger in free pages of the file.
    execRaw(db, QStringLiteral("PRAGMA secure_delete = ON"), result.m_location);
    // FULL: a commit is on disk before it is reported (clinical records must
    // survive a power cut, not only a process crash); the cost is one fsync
    // per transaction, negligible at clinic write rates.
    execRaw(db, QStringLiteral("PRAGMA synchronous = FULL"), result.m_location);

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

Database Database::openPostgres(const PgParams& params) {
    if (params.dbname.isEmpty()) {
        throw DatabaseError("PostgreSQL: expected a database name (dbname=...), got none");
    }
    static const QRegularExpression kSchemaName(QStringLiteral("^[a-z_][a-z0-9_]{0,62}$"));
    if (!params.schema.isEmpty() && !kSchemaName.match(params.schema).hasMatch()) {
        throw DatabaseError(QStringLiteral("PostgreSQL: expected a schema name of lower-case letters, digits "
                                           "and '_', got '%1'")
                                .arg(params.schema)
                                .toStdString());
    }
    const QString location = params.describe();
    Database result(nextConnectionName(), location, ConnectionSpec::postgres(params));
    QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QPSQL"), result.m_connectionName);
    if (!db.isValid()) {
        throw DatabaseError("the Qt PostgreSQL driver (QPSQL) is not installed (Debian package libqt6sql6-psql)");
    }
    db.setHostName(params.host);
    db.setPort(params.port);
    db.setDatabaseName(params.dbname);
    db.setUserName(params.user);
    db.setPassword(params.password);
    QString options = params.options;
    if (!options.contains(QLatin1String("connect_timeout="))) options += QStringLiteral(" connect_timeout=10");
    db.setConnectOptions(options.trimmed());
    if (!db.open()) {
        throw DatabaseError(
            QStringLiteral("cannot connect to %1: %2").arg(location, db.lastError().text()).toStdString());
    }
    execRaw(db, QStringLiteral("SET client_min_messages TO WARNING"), location);
    execRaw(db, QStringLiteral("SET TIME ZONE 'UTC'"), location);
    if (!params.schema.isEmpty()) {
        // The name was validated above: identifiers cannot be bound parameters.
        try {
            execRaw(db, QStringLiteral("CREATE SCHEMA IF NOT EXISTS \"%1\"").arg(params.schema), location);
        } catch (const DatabaseError&) {
            // Two first-time opens at once: IF NOT EXISTS is not atomic in
            // PostgreSQL, the loser gets a unique violation. Fine if it exists now.
            QSqlQuery exists(db);
            exists.prepare(QStringLiteral("SELECT COUNT(*) FROM pg_namespace WHERE nspname = ?"));
            exists.addBindValue(params.schema);
            if (!exists.exec() || !exists.next() || exists.value(0).toInt() != 1) throw;
        }
        execRaw(db, QStringLiteral("SET search_path TO \"%1\"").arg(params.schema), location);
    }
    return result;
}

Database Database::open(const ConnectionSpec& spec) {
    return spec.engine == Engine::Sqlite ? openSqlite(spec.sqlitePath) : openPostgres(spec.pg);
}

QSqlQuery Database::prepare(const QString& sql, const std::vector<QVariant>& params) const {
    QSqlQuery query(connection());
    if (!query.prepare(sql)) {
        throw DatabaseError(QStringLiteral("%1: cannot prepare '%2': %3")
                                .arg(m_location, sql, query.lastError().text())
                                .toStdString());
    }
    for (const QVariant& p : params) {
        // QSQLITE binds a null QString as SQL NULL; an empty text is meant.
        // A deliberate NULL is a null QVariant (isNull()), never a null string.
        if (!p.isNull() && p.typeId() == QMetaType::QString && p.toString().isNull()) {
            query.addBindValue(QString(QLatin1String("")));
        } else {
            query.addBindValue(p);
        }
    }
    return query;
}

QSqlQuery Database::prepare(const QString& sql, std::initializer_list<QVariant> params) const {
    return prepare(sql, std::vector<QVariant>(params));
}

QSqlQuery Database::exec(const QString& sql, const std::vector<QVariant>& params) const {
    if (params.empty()) {
        // No values: run the text directly. PostgreSQL cannot PREPARE
        // utility statements (BEGIN, DDL, SET).
        QSqlQuery query(connection());
        if (!query.exec(sql)) {
            throw DatabaseError(QStringLiteral("%1: '%2' failed: %3")
                                    .arg(m_location, sql, query.lastError().text())
                                    .toStdString());
        }
        return query;
    }
    QSqlQuery query = prepare(sql, params);
    if (!query.exec()) {
        throw DatabaseError(QStringLiteral("%1: '%2' failed: %3")
                                .arg(m_location, sql, query.lastError().text())
                                .toStdString());
    }
    return query;
}

QSqlQuery Database::exec(const QString& sql, std::initializer_list<QVariant> params) const {
    return exec(sql, std::vector<QVariant>(params));
}

QVariant Database::scalar(const QString& sql, const std::vector<QVariant>& params) const {
    QSqlQuery query = exec(sql, params);
    return query.next() ? query.value(0) : QVariant();
}

QVariant Database::scalar(const QString& sql, std::initializer_list<QVariant> params) const {
    return scalar(sql, std::vector<QVariant>(params));
}

qint64 Database::insert(const QString& sql, const std::vector<QVariant>& params) const {
    QSqlQuery query = exec(sql, params);
    if (!query.next()) {
        throw DatabaseError(QStringLiteral("%1: '%2' returned no id").arg(m_location, sql).toStdString());
    }
    return query.value(0).toLongLong();
}

QStringList Database::integrityProblems() const {
    QStringList problems;
    if (m_spec.engine == Engine::Sqlite) {
        QSqlQuery check = exec(QStringLiteral("PRAGMA integrity_check"));
        while (check.next()) {
            const QString line = check.value(0).toString();
            if (line != QLatin1String("ok")) problems << line;
        }
        QSqlQuery fk = exec(QStringLiteral("PRAGMA foreign_key_check"));
        while (fk.next()) {
            problems << QStringLiteral("foreign key: row %1 of table %2 refers to a missing row of %3")
                            .arg(fk.value(1).toString(), fk.value(0).toString(), fk.value(2).toString());
        }
    } else {
        // The server guarantees page and constraint consistency; a failure to
        // answer is the one thing a client can observe.
        if (scalar(QStringLiteral("SELECT 1")).toInt() != 1) problems << QStringLiteral("server did not answer");
    }
    return problems;
}

void Database::backupTo(const QString& targetFile) const {
    createPrivateEmptyFile(targetFile);
    if (m_spec.engine == Engine::Sqlite) {
        try {
            exec(QStringLiteral("VACUUM INTO ?"), {QFileInfo(targetFile).absoluteFilePath()});
        } catch (const DatabaseError& e) {
            QFile::remove(targetFile);
            throw DatabaseError(
                QStringLiteral("backup of %1 to %2 failed: %3").arg(m_location, targetFile, e.what()).toStdString());
        }
        QFile::setPermissions(targetFile, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        return;
    }
    // PostgreSQL: pg_dump of the database (or of our schema only).
    const PgParams& p = m_spec.pg;
    QString conninfo = QStringLiteral("host=%1 port=%2 dbname=%3").arg(pgQuote(p.host)).arg(p.port).arg(pgQuote(p.dbname));
    if (!p.user.isEmpty()) conninfo += QStringLiteral(" user=") + pgQuote(p.user);
    if (!p.options.isEmpty()) conninfo += QLatin1Char(' ') + p.options;
    QStringList args{QStringLiteral("--format=custom"), QStringLiteral("--file=") + targetFile,
                     QStringLiteral("--dbname=") + conninfo};
    if (!p.schema.isEmpty()) args << QStringLiteral("--schema=") + p.schema;
    QProcess dump;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    if (!p.password.isEmpty()) env.insert(QStringLiteral("PGPASSWORD"), p.password);
    dump.setProcessEnvironment(env);
    dump.start(QStringLiteral("pg_dump"), args);
    if (!dump.waitForStarted(10000)) {
        QFile::remove(targetFile);
        throw DatabaseError(QStringLiteral("backup of %1 failed: cannot run pg_dump (Debian package "
                                           "postgresql-client): %2")
                                .arg(m_location, dump.errorString())
                                .toStdString());
    }
    dump.waitForFinished(30 * 60 * 1000);
    if (dump.exitStatus() != QProcess::NormalExit || dump.exitCode() != 0) {
        const QString err = QString::fromLocal8Bit(dump.readAllStandardError()).trimmed();
        QFile::remove(targetFile);
        throw DatabaseError(
            QStringLiteral("backup of %1 to %2 failed: pg_dump: %3").arg(m_location, targetFile, err).toStdString());
    }
}

// --- Transaction ---------------------------------------------------------------------

Transaction::Transaction(const Database& db) : m_db(db) {
    if (m_db.m_transactionDepth == 0) {
        m_db.exec(m_db.engine() == Engine::Sqlite ? QStringLiteral("BEGIN IMMEDIATE") : QStringLiteral("BEGIN"));
        m_db.m_rollbackOnly = false;
        m_outer = true;
    }
    ++m_db.m_transactionDepth;
    m_open = true;
}

Transaction::~Transaction() {
    if (!m_open) return;
    --m_db.m_transactionDepth;
    if (!m_outer) {
        m_db.m_rollbackOnly = true;
        return;
    }
    QSqlQuery rollback(m_db.connection());
    (void)rollback.exec(QStringLiteral("ROLLBACK"));
}

void Transaction::commit() {
    if (!m_open) throw DatabaseError("commit: expected an open transaction, got a finished one");
    m_open = false;
    --m_db.m_transactionDepth;
    if (!m_outer) return;
    if (m_db.m_rollbackOnly) {
        QSqlQuery rollback(m_db.connection());
        (void)rollback.exec(QStringLiteral("ROLLBACK"));
        throw DatabaseError(QStringLiteral("%1: commit refused: a nested step failed, everything was rolled back")
                                .arg(m_db.location())
                                .toStdString());
    }
    QSqlQuery commitQuery(m_db.connection());
    if (!commitQuery.exec(QStringLiteral("COMMIT"))) {
        const QString error = commitQuery.lastError().text();
        QSqlQuery rollback(m_db.connection());
        (void)rollback.exec(QStringLiteral("ROLLBACK"));
        throw DatabaseError(QStringLiteral("%1: commit failed: %2").arg(m_db.location(), error).toStdString());
    }
}

// --- helpers -------------------------------------------------------------------------

QString defaultSqlitePath() {
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("armrehab.sqlite"));
}

QString timestampText(const QDateTime& t) {
    return t.toUTC().toString(QStringLiteral("yyyy-MM-ddTHH:mm:ss.zzzZ"));
}

QString nowUtcText() { return timestampText(QDateTime::currentDateTimeUtc()); }

QDateTime timestampFromColumn(const QVariant& value) {
    if (value.isNull()) return {};
    if (value.typeId() == QMetaType::QDateTime) return value.toDateTime().toUTC();
    QDateTime t = QDateTime::fromString(value.toString(), Qt::ISODateWithMs);
    if (!t.isValid()) t = QDateTime::fromString(value.toString(), Qt::ISODate);
    return t.toUTC();
}

}  // namespace armrehab::db
