// SPDX-License-Identifier: GPL-3.0-or-later
// Clinic-sized database: 10 000 patients, 200 000 sessions (one trial, five
// joint ROMs and one results row each; 500 sessions belong to patient 1).
// Measures the repository calls behind the UI on both engines:
//   patient search (substring over all patients), ROM history of the patient
//   with 500 sessions, session history of that patient.
// Each call includes its audit-log insert (an autocommitted write), as in the UI.
//
//   db_bench [--sqlite FILE] [benchmark flags]
// PostgreSQL: ARMREHAB_BENCH_PG="host=... port=... dbname=... user=... password=..."
// or the ARMREHAB_TEST_PG_* variables; without either only SQLite runs.
// The data is generated with server-side INSERT ... SELECT, so setting up takes
// seconds; a fresh file / schema is used every run.
#include "db/repository.h"
#include "db/schema.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QProcessEnvironment>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>
#include <vector>

using namespace armrehab::db;

namespace {

constexpr int kPatients = 10'000;
constexpr int kSessions = 200'000;
constexpr int kSessionsOfPatientOne = 500;

struct Fixture {
    QString label;
    std::unique_ptr<Database> db;
    std::unique_ptr<Repository> repo;
    QString dropSchema;  // PostgreSQL: schema to drop at exit
    PgParams pg;
};

std::vector<std::unique_ptr<Fixture>>& fixtures() {
    static std::vector<std::unique_ptr<Fixture>> f;
    return f;
}

void populate(const Database& db) {
    const bool pg = db.engine() == Engine::Postgres;
    const QString ts = pg ? QStringLiteral("TIMESTAMPTZ '2020-01-01 00:00:00+00' + i * INTERVAL '1 hour'")
                          : QStringLiteral("strftime('%Y-%m-%dT%H:%M:%fZ', '2020-01-01', '+' || i || ' hours')");
    const QString seq = QStringLiteral("WITH RECURSIVE n(i) AS (SELECT 0 UNION ALL SELECT i + 1 FROM n WHERE i < %1) ");
    Transaction tx(db);
    db.exec(seq.arg(kPatients - 1) +
            QStringLiteral("INSERT INTO patients (id, record_number, family_name, given_name, sex, affected_side, "
                           "dominant_side, diagnosis, notes, created_at, updated_at, search_key) "
                           "SELECT i + 1, 'MRN-' || i, 'Family' || (i % 1000), 'Given' || (i % 97), 'unknown', "
                           "CASE WHEN i % 2 = 0 THEN 'left' ELSE 'right' END, 'right', 'stroke', '', "
                           "'2020-01-01T00:00:00.000Z', '2020-01-01T00:00:00.000Z', "
                           "'mrn-' || i || ' family' || (i % 1000) || ' given' || (i % 97) FROM n"));
    db.exec(seq.arg(kSessions - 1) +
            QStringLiteral("INSERT INTO sessions (id, patient_id, started_at, session_date, arm_side, notes, "
                           "created_at) SELECT i + 1, CASE WHEN i < %1 THEN 1 ELSE 2 + (i % %2) END, %3, "
                           "'2020-01-01', 'right', '', '2020-01-01T00:00:00.000Z' FROM n")
                .arg(kSessionsOfPatientOne)
                .arg(kPatients - 1)
                .arg(ts));
    db.exec(QStringLiteral("INSERT INTO trials (id, session_id, trial_index, trunk_restraint, exercise_kind, "
                           "planned_movements) SELECT id, id, 0, id % 2, 'roulette', 24 FROM sessions"));
    db.exec(QStringLiteral("INSERT INTO trial_results (trial_id, movements_detected, max_shoulder_displacement_m, "
                           "source, imported_at) SELECT id, 24, 0.05 + (id % 10) * 0.01, 'bench', "
                           "'2020-01-01T00:00:00.000Z' FROM trials"));
    db.exec(QStringLiteral("INSERT INTO joint_rom (trial_id, joint, min_rad, max_rad, range_rad) "
                           "SELECT t.id, j.name, 0.1, 1.0 + (t.id % 7) * 0.01, 0.9 + (t.id % 7) * 0.01 FROM trials t "
                           "CROSS JOIN (SELECT 'shoulder_abduction' AS name UNION ALL SELECT 'shoulder_flexion' "
                           "UNION ALL SELECT 'shoulder_rotation' UNION ALL SELECT 'elbow_flexion' "
                           "UNION ALL SELECT 'forearm_pronation') j"));
    tx.commit();
    // Planner statistics, as a maintained clinic database has them.
    for (const char* table : {"patients", "sessions", "trials", "trial_results", "joint_rom"}) {
        db.exec(QStringLiteral("ANALYZE %1").arg(QLatin1String(table)));
    }
}

void addFixture(const QString& label, const ConnectionSpec& spec, const QString& dropSchema) {
    auto f = std::make_unique<Fixture>();
    f->label = label;
    f->dropSchema = dropSchema;
    f->pg = spec.pg;
    MigrationOptions options;
    options.backupBeforeMigration = false;
    f->db = std::make_unique<Database>(openClinicDatabase(spec, options));
    QElapsedTimer timer;
    timer.start();
    populate(*f->db);
    std::fprintf(stderr, "db_bench: %s populated (%d patients, %d sessions) in %.1f s\n", qPrintable(label), kPatients,
                 kSessions, static_cast<double>(timer.elapsed()) / 1000.0);
    f->repo = std::make_unique<Repository>(*f->db, Actor::tool(QStringLiteral("bench")));
    fixtures().push_back(std::move(f));
}

void BM_PatientSearch(benchmark::State& state, Fixture* f) {
    // Substring of a family name shared by 10 patients: scans every search key.
    const PatientFilter filter{QStringLiteral("family421"), {}, 500};
    std::size_t rows = 0;
    for (auto _ : state) {
        const auto result = f->repo->searchPatients(filter);
        rows = result.size();
        benchmark::DoNotOptimize(rows);
    }
    state.counters["rows"] = static_cast<double>(rows);
}

void BM_PatientSearchTwoWordsWithSideFilter(benchmark::State& state, Fixture* f) {
    const PatientFilter filter{QStringLiteral("given5 family4"), QStringLiteral("left"), 500};
    std::size_t rows = 0;
    for (auto _ : state) {
        rows = f->repo->searchPatients(filter).size();
        benchmark::DoNotOptimize(rows);
    }
    state.counters["rows"] = static_cast<double>(rows);
}

void BM_RomHistory500Sessions(benchmark::State& state, Fixture* f) {
    std::size_t rows = 0;
    for (auto _ : state) {
        rows = f->repo->romHistory(1, Joint::ElbowFlexion).size();
        benchmark::DoNotOptimize(rows);
    }
    state.counters["rows"] = static_cast<double>(rows);
}

void BM_SessionHistory500Sessions(benchmark::State& state, Fixture* f) {
    std::size_t rows = 0;
    for (auto _ : state) {
        rows = f->repo->sessionHistory(1).size();
        benchmark::DoNotOptimize(rows);
    }
    state.counters["rows"] = static_cast<double>(rows);
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QString sqliteFile;
    std::vector<char*> rest{argv[0]};
    for (int i = 1; i < argc; ++i) {
        if (QLatin1String(argv[i]) == QLatin1String("--sqlite") && i + 1 < argc) {
            sqliteFile = QString::fromLocal8Bit(argv[++i]);
        } else {
            rest.push_back(argv[i]);
        }
    }
    QTemporaryDir dir;
    if (sqliteFile.isEmpty()) sqliteFile = dir.filePath(QStringLiteral("bench.sqlite"));
    try {
        addFixture(QStringLiteral("Sqlite"), ConnectionSpec::sqlite(sqliteFile), {});
        const QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        std::optional<PgParams> pg;
        if (env.contains(QStringLiteral("ARMREHAB_BENCH_PG"))) {
            pg = PgParams::parse(env.value(QStringLiteral("ARMREHAB_BENCH_PG")));
        } else if (env.contains(QStringLiteral("ARMREHAB_TEST_PG_HOST"))) {
            PgParams p;
            p.host = env.value(QStringLiteral("ARMREHAB_TEST_PG_HOST"));
            p.port = env.value(QStringLiteral("ARMREHAB_TEST_PG_PORT")).toInt();
            p.user = env.value(QStringLiteral("ARMREHAB_TEST_PG_USER"));
            p.password = env.value(QStringLiteral("ARMREHAB_TEST_PG_PASSWORD"));
            p.dbname = env.value(QStringLiteral("ARMREHAB_TEST_PG_DB"));
            pg = p;
        }
        if (pg) {
            pg->schema = QStringLiteral("bench_%1").arg(QCoreApplication::applicationPid());
            addFixture(QStringLiteral("Postgres"), ConnectionSpec::postgres(*pg), pg->schema);
        } else {
            std::fprintf(stderr, "db_bench: PostgreSQL skipped (set ARMREHAB_BENCH_PG or ARMREHAB_TEST_PG_*)\n");
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "db_bench: %s\n", e.what());
        return 1;
    }
    for (const auto& f : fixtures()) {
        const std::string l = f->label.toStdString();
        benchmark::RegisterBenchmark(("PatientSearch/" + l).c_str(), BM_PatientSearch, f.get())
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("PatientSearchTwoWordsSideFilter/" + l).c_str(),
                                     BM_PatientSearchTwoWordsWithSideFilter, f.get())
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("RomHistory500Sessions/" + l).c_str(), BM_RomHistory500Sessions, f.get())
            ->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("SessionHistory500Sessions/" + l).c_str(), BM_SessionHistory500Sessions,
                                     f.get())
            ->Unit(benchmark::kMillisecond);
    }
    int n = static_cast<int>(rest.size());
    benchmark::Initialize(&n, rest.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    for (auto& f : fixtures()) {
        f->repo.reset();
        f->db.reset();
        if (!f->dropSchema.isEmpty()) {
            PgParams plain = f->pg;
            plain.schema.clear();
            const Database admin = Database::openPostgres(plain);
            admin.exec(QStringLiteral("DROP SCHEMA IF EXISTS \"%1\" CASCADE").arg(f->dropSchema));
        }
    }
    return 0;
}
