// SPDX-License-Identifier: GPL-3.0-or-later
#include "test_support.h"

#include <QCoreApplication>
#include <QProcessEnvironment>
#include <QRandomGenerator>

namespace armrehab::test {

std::optional<db::PgParams> testPgParams() {
    const QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    const QString host = env.value(QStringLiteral("ARMREHAB_TEST_PG_HOST"));
    if (host.isEmpty()) return std::nullopt;
    db::PgParams p;
    p.host = host;
    p.port = env.value(QStringLiteral("ARMREHAB_TEST_PG_PORT"), QStringLiteral("5432")).toInt();
    p.user = env.value(QStringLiteral("ARMREHAB_TEST_PG_USER"));
    p.password = env.value(QStringLiteral("ARMREHAB_TEST_PG_PASSWORD"));
    p.dbname = env.value(QStringLiteral("ARMREHAB_TEST_PG_DB"));
    return p;
}

std::string engineName(const ::testing::TestParamInfo<db::Engine>& info) {
    return info.param == db::Engine::Sqlite ? "Sqlite" : "Postgres";
}

void EngineTest::SetUp() {
    ASSERT_TRUE(m_dir.isValid());
    if (engine() == db::Engine::Sqlite) {
        m_spec = db::ConnectionSpec::sqlite(m_dir.filePath(QStringLiteral("clinic.sqlite")));
        return;
    }
    auto pg = testPgParams();
    if (!pg) {
        if (qEnvironmentVariableIntValue("ARMREHAB_TEST_PG_REQUIRED") == 1) {
            FAIL() << "ARMREHAB_TEST_PG_REQUIRED=1 but ARMREHAB_TEST_PG_HOST is not set";
        }
        GTEST_SKIP() << "PostgreSQL tests skipped: set ARMREHAB_TEST_PG_HOST, _PORT, _USER, _PASSWORD, _DB "
                        "(scripts/test.sh starts a server through scripts/test.d/pre-postgres.sh)";
    }
    pg->schema = QStringLiteral("t_%1_%2")
                     .arg(QCoreApplication::applicationPid())
                     .arg(QRandomGenerator::global()->generate64() % 1000000000000ULL);
    m_spec = db::ConnectionSpec::postgres(*pg);
}

void EngineTest::TearDown() {
    if (engine() != db::Engine::Postgres || m_spec.pg.schema.isEmpty()) return;
    try {
        db::PgParams plain = m_spec.pg;
        plain.schema.clear();
        const db::Database admin = db::Database::openPostgres(plain);
        admin.exec(QStringLiteral("DROP SCHEMA IF EXISTS \"%1\" CASCADE").arg(m_spec.pg.schema));
    } catch (const std::exception& e) {
        ADD_FAILURE() << "could not drop the test schema: " << e.what();
    }
}

db::Database EngineTest::openMigrated() const {
    db::MigrationOptions options;
    options.backupDir = m_dir.filePath(QStringLiteral("backups"));
    return db::openClinicDatabase(m_spec, options);
}

QStringList EngineTest::cliArgs() const {
    if (m_spec.engine == db::Engine::Sqlite) return {QStringLiteral("--database"), m_spec.sqlitePath};
    const db::PgParams& p = m_spec.pg;
    return {QStringLiteral("--pg"), QStringLiteral("host=%1 port=%2 dbname=%3 user=%4 password='%5' schema=%6")
                                        .arg(p.host)
                                        .arg(p.port)
                                        .arg(p.dbname, p.user, p.password, p.schema)};
}

QString helperPath() { return QStringLiteral(ARMREHAB_DB_TEST_HELPER); }

}  // namespace armrehab::test
