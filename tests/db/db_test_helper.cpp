// SPDX-License-Identifier: GPL-3.0-or-later
// Child process for the crash-safety and concurrency tests (process_test.cpp).
//   db_test_helper (--database FILE | --pg CONNINFO) crash
//       commits 5 transactions of 20 sessions (printing "committed N" after
//       each), then opens one long transaction and keeps writing, printing
//       "in-transaction" once it has written 200 uncommitted rows; the test
//       kills it with SIGKILL.
//   db_test_helper (--database FILE | --pg CONNINFO) write TAG N
//       writes N sessions (each with a trial and results, one transaction
//       each) for the patient with record number "CONC", notes "TAG-i".
//   db_test_helper (--database FILE | --pg CONNINFO) migrate
//       opens (migrating) and prints "version N".
#include "db/repository.h"
#include "db/schema.h"

#include <QCoreApplication>
#include <QStringList>

#include <cstdio>
#include <exception>

using namespace armrehab::db;

namespace {

int usage() {
    std::fprintf(stderr, "usage: db_test_helper (--database FILE | --pg CONNINFO) (crash | write TAG N)\n");
    return 2;
}

void say(const QString& line) {
    std::fputs((line + QLatin1Char('\n')).toUtf8().constData(), stdout);
    std::fflush(stdout);
}

qint64 patientId(Repository& repo, const QString& record) {
    if (auto p = repo.findPatientByRecordNumber(record)) return p->id;
    Patient p;
    p.recordNumber = record;
    p.familyName = QStringLiteral("Helper");
    return repo.addPatient(p);
}

Session session(qint64 patient, const QString& notes, int i) {
    Session s;
    s.patientId = patient;
    s.startedAt = QDateTime(QDate(2026, 1, 1), QTime(8, 0), Qt::UTC).addSecs(60LL * i);
    s.notes = notes;
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const QStringList args = QCoreApplication::arguments().mid(1);
    if (args.size() < 3) return usage();
    ConnectionSpec spec;
    if (args[0] == QLatin1String("--database")) {
        spec = ConnectionSpec::sqlite(args[1]);
    } else if (args[0] == QLatin1String("--pg")) {
        spec = ConnectionSpec::postgres(PgParams::parse(args[1]));
    } else {
        return usage();
    }
    try {
        const Database db = openClinicDatabase(spec);
        Repository repo(db, Actor::tool(QStringLiteral("helper")));
        if (args[2] == QLatin1String("migrate")) {
            say(QStringLiteral("version %1").arg(schemaVersion(db)));
            return 0;
        }
        if (args[2] == QLatin1String("crash")) {
            const qint64 patient = patientId(repo, QStringLiteral("CRASH"));
            int committed = 0;
            for (int batch = 0; batch < 5; ++batch) {
                Transaction tx(db);
                for (int i = 0; i < 20; ++i, ++committed) {
                    repo.addSession(session(patient, QStringLiteral("c%1").arg(committed), committed));
                }
                tx.commit();
                say(QStringLiteral("committed %1").arg(committed));
            }
            Transaction tx(db);
            for (int i = 0; i < 10'000'000; ++i) {
                repo.addSession(session(patient, QStringLiteral("u%1").arg(i), committed + i));
                if (i == 200) say(QStringLiteral("in-transaction"));
            }
            say(QStringLiteral("not killed"));
            return 3;
        }
        if (args[2] == QLatin1String("write") && args.size() == 5) {
            const QString tag = args[3];
            const int n = args[4].toInt();
            const qint64 patient = patientId(repo, QStringLiteral("CONC"));
            for (int i = 0; i < n; ++i) {
                Transaction tx(db);
                const qint64 s = repo.addSession(session(patient, QStringLiteral("%1-%2").arg(tag).arg(i), i));
                const qint64 t = repo.addTrial({0, s, 0, false, QStringLiteral("roulette"), 24});
                TrialResults r;
                r.rom = {{Joint::ElbowFlexion, 0.1, 0.1 + 0.001 * i, 0.001 * i}};
                r.movementsDetected = i % 25;
                repo.storeTrialResults(t, r);
                tx.commit();
            }
            say(QStringLiteral("done %1").arg(n));
            return 0;
        }
        return usage();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "db_test_helper: %s\n", e.what());
        return 1;
    }
}
