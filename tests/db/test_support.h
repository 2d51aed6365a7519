// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Engine-parameterised database tests: every test derived from EngineTest runs
// once on a fresh SQLite file and once in a fresh schema of the PostgreSQL
// server named by ARMREHAB_TEST_PG_{HOST,PORT,USER,PASSWORD,DB}
// (scripts/test.d/pre-postgres.sh starts one). Without those variables the
// PostgreSQL cases are skipped, unless ARMREHAB_TEST_PG_REQUIRED=1 (set by
// scripts/test.sh), which turns a missing server into a failure.

#include "db/audit.h"
#include "db/database.h"
#include "db/schema.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace armrehab::test {

/// The test server's parameters, or empty when the variables are not set.
std::optional<db::PgParams> testPgParams();

class EngineTest : public ::testing::TestWithParam<db::Engine> {
protected:
    void SetUp() override;
    void TearDown() override;

    db::Engine engine() const { return GetParam(); }
    /// A private database: a file in a temporary folder, or a fresh schema.
    const db::ConnectionSpec& spec() const { return m_spec; }
    /// Opens `spec()` and migrates to the latest schema (backups into tempDir()).
    db::Database openMigrated() const;
    /// The connection spec as `armrehab-cli`/db_test_helper arguments
    /// (`--database FILE` or `--pg CONNINFO`).
    QStringList cliArgs() const;
    QString tempPath(const QString& name) const { return m_dir.filePath(name); }
    QString tempDir() const { return m_dir.path(); }

    static db::Actor admin() { return {1, QStringLiteral("admin"), db::Role::Administrator}; }
    static db::Actor therapist() { return {2, QStringLiteral("therapist"), db::Role::Therapist}; }

private:
    QTemporaryDir m_dir;
    db::ConnectionSpec m_spec;
};

/// "Sqlite" / "Postgres" for test names.
std::string engineName(const ::testing::TestParamInfo<db::Engine>& info);

/// Every test file instantiates its fixture on both engines with this.
#define ARMREHAB_ON_BOTH_ENGINES(Fixture)                                                                        \
    INSTANTIATE_TEST_SUITE_P(Engines, Fixture,                                                                  \
                             ::testing::Values(::armrehab::db::Engine::Sqlite, ::armrehab::db::Engine::Postgres), \
                             ::armrehab::test::engineName)

/// The helper executable's path (tests/db/db_test_helper.cpp).
QString helperPath();

}  // namespace armrehab::test
