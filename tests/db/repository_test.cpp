// SPDX-License-Identifier: GPL-3.0-or-later
// The repository on both engines: parameterised queries against injection and
// odd Unicode, search, histories, results, scores, auditing, export, erasure.
#include "db/repository.h"

#include "test_support.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSqlQuery>

#include <numbers>

using namespace armrehab::db;
using armrehab::test::EngineTest;

namespace {

class RepositoryTest : public EngineTest {};

Patient makePatient(const QString& record, const QString& family, const QString& given = QStringLiteral("Ann")) {
    Patient p;
    p.recordNumber = record;
    p.familyName = family;
    p.givenName = given;
    p.dateOfBirth = QDate(1948, 2, 29);
    p.sex = QStringLiteral("female");
    p.affectedSide = QStringLiteral("right");
    p.dominantSide = QStringLiteral("right");
    p.diagnosis = QStringLiteral("stroke");
    p.onsetDate = QDate(2025, 10, 1);
    p.upperArmLengthM = 0.30;
    p.forearmLengthM = 0.25;
    return p;
}

TrialResults makeResults(double elbowRange, double shoulderM) {
    TrialResults r;
    for (Joint j : kAllJoints) {
        const double min = -0.2 + 0.1 * static_cast<int>(j);
        const double range = j == Joint::ElbowFlexion ? elbowRange : 0.5;
        r.rom.push_back({j, min, min + range, range});
    }
    r.movementsDetected = 2;
    r.maxShoulderDisplacementM = shoulderM;
    MovementResult m0;
    m0.index = 0;
    m0.tStartS = 17.0;
    m0.tEndS = 19.0;
    m0.targetIndex = 3;
    m0.maxShoulderDisplacementM = 0.04;
    m0.rom = {{Joint::ElbowFlexion, 0.3, 1.2, 0.9}};
    MovementResult m1;
    m1.index = 1;
    m1.tStartS = 19.0;
    m1.tEndS = 21.5;
    r.movements = {m0, m1};
    r.compensationEvents = {{19.5, 20.25, shoulderM, 1}};
    r.source = QStringLiteral("test");
    return r;
}

Session makeSession(qint64 patientId, const QDateTime& t, const QString& folder = {}) {
    Session s;
    s.patientId = patientId;
    s.startedAt = t;
    s.armSide = QStringLiteral("right");
    s.recordingFolder = folder;
    s.devices = {{std::nullopt, QStringLiteral("robot"), QStringLiteral("robot")}};
    return s;
}

int countRows(const Database& db, const QString& table) {
    return db.scalar(QStringLiteral("SELECT COUNT(*) FROM %1").arg(table)).toInt();
}

}  // namespace

TEST_P(RepositoryTest, sql_injection_attempts_and_odd_unicode_are_stored_verbatim) {
    const Database db = openMigrated();
    Repository repo(db, admin());
    const QStringList names = {
        QStringLiteral("O'Brien"),
        QStringLiteral("李"),
        QStringLiteral("🙂🧠 Ærøskøbing"),
        QStringLiteral("Robert'); DROP TABLE patients; --"),
        QStringLiteral("x' OR '1'='1"),
        QStringLiteral("\" ; DELETE FROM audit_log; --"),
        QStringLiteral("100% _under_ \\back\\slash ? $1 :name"),
        QStringLiteral("e\u0301 (combining) and \u200b zero-width"),
    };
    std::vector<qint64> ids;
    for (int i = 0; i < names.size(); ++i) {
        Patient p = makePatient(QStringLiteral("R-%1-'\"").arg(i), names[i], names[names.size() - 1 - i]);
        p.notes = names[i] + QStringLiteral("\nsecond line\t") + names[0];
        p.diagnosis = names[i];
        ids.push_back(repo.addPatient(p));
    }
    EXPECT_EQ(countRows(db, "patients"), names.size()) << "no statement was injected";
    EXPECT_GT(countRows(db, "audit_log"), 0);
    for (int i = 0; i < names.size(); ++i) {
        const Patient p = repo.patient(ids[static_cast<std::size_t>(i)]);
        EXPECT_EQ(p.familyName, names[i]);
        EXPECT_EQ(p.givenName, names[names.size() - 1 - i]);
        EXPECT_EQ(p.recordNumber, QStringLiteral("R-%1-'\"").arg(i));
        EXPECT_EQ(p.notes, names[i] + QStringLiteral("\nsecond line\t") + names[0]);
        ASSERT_TRUE(repo.findPatientByRecordNumber(p.recordNumber).has_value());
    }
    // Searching with injection text and LIKE wildcards matches literally: each
    // name is the family name of one patient and the given name of another.
    EXPECT_EQ(repo.searchPatients({QStringLiteral("' OR '1'='1"), {}, 100}).size(), 2u);
    EXPECT_EQ(repo.searchPatients({QStringLiteral("100%"), {}, 100}).size(), 2u);
    EXPECT_EQ(repo.searchPatients({QStringLiteral("%"), {}, 100}).size(), 2u) << "% is not a wildcard (it would match all 8)";
    EXPECT_EQ(repo.searchPatients({QStringLiteral("_under_"), {}, 100}).size(), 2u);
    EXPECT_EQ(repo.searchPatients({QStringLiteral("\\back\\"), {}, 100}).size(), 2u);
    EXPECT_EQ(repo.searchPatients({QStringLiteral("o'brien"), {}, 100}).size(), 2u);
    EXPECT_EQ(repo.searchPatients({QStringLiteral("李"), {}, 100}).size(), 2u) << "family of one, given of another";
    EXPECT_EQ(repo.searchPatients({QStringLiteral("🧠"), {}, 100}).size(), 2u);
    EXPECT_EQ(repo.searchPatients({QStringLiteral("AERØSKØBING"), {}, 100}).size(), 0u) << "Æ is not AE";
    EXPECT_EQ(repo.searchPatients({QStringLiteral("ÆRØSKØBING"), {}, 100}).size(), 2u);
    EXPECT_EQ(repo.searchPatients({QStringLiteral("DROP TABLE"), {}, 100}).size(), 2u);
    EXPECT_EQ(countRows(db, "patients"), names.size());
}

TEST_P(RepositoryTest, search_ignores_case_and_accents_combines_words_and_filters_by_side) {
    const Database db = openMigrated();
    Repository repo(db, therapist());
    repo.addPatient(makePatient("A1", "Muñoz", "José"));
    Patient left = makePatient("A2", "Muller", "Jose");
    left.affectedSide = "left";
    repo.addPatient(left);
    repo.addPatient(makePatient("B7", "Smith", "Anna"));
    EXPECT_EQ(repo.searchPatients({"jose", {}, 100}).size(), 2u);
    EXPECT_EQ(repo.searchPatients({"MUNOZ", {}, 100}).size(), 1u);
    EXPECT_EQ(repo.searchPatients({"  jose   mu  ", {}, 100}).size(), 2u);
    EXPECT_EQ(repo.searchPatients({"jose smith", {}, 100}).size(), 0u);
    EXPECT_EQ(repo.searchPatients({"b7", {}, 100}).size(), 1u);
    EXPECT_EQ(repo.searchPatients({"jose", "left", 100}).size(), 1u);
    EXPECT_EQ(repo.searchPatients({{}, "right", 100}).size(), 2u);
    const auto all = repo.searchPatients({{}, {}, 100});
    ASSERT_EQ(all.size(), 3u);
    EXPECT_EQ(all[0].familyName, QStringLiteral("Muller")) << "ordered by family name";
    EXPECT_EQ(repo.searchPatients({{}, {}, 2}).size(), 2u) << "limit";
}

TEST_P(RepositoryTest, invalid_patients_are_refused_with_a_message_naming_the_field) {
    const Database db = openMigrated();
    Repository repo(db, therapist());
    repo.addPatient(makePatient("DUP", "First"));
    auto expectError = [&](Patient p, const char* fragment) {
        try {
            repo.addPatient(p);
            ADD_FAILURE() << "accepted a patient, expected an error containing " << fragment;
        } catch (const DatabaseError& e) {
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        }
    };
    expectError(makePatient("DUP", "Second"), "DUP");
    expectError(makePatient("", "NoRecord"), "record number");
    Patient side = makePatient("S", "Side");
    side.affectedSide = "up";
    expectError(side, "affected side");
    Patient arm = makePatient("L", "Long");
    arm.upperArmLengthM = 32.0;  // centimetres by mistake
    expectError(arm, "upper arm length");
    EXPECT_EQ(countRows(db, "patients"), 1);
}

TEST_P(RepositoryTest, every_read_and_write_of_a_patient_is_audited_with_user_and_time) {
    const Database db = openMigrated();
    Repository repo(db, therapist());
    const QDateTime before = QDateTime::currentDateTimeUtc().addSecs(-1);
    const qint64 id = repo.addPatient(makePatient("AU-1", "Audited"));
    (void)repo.patient(id);
    Patient p = repo.patient(id);
    p.notes = "changed";
    repo.updatePatient(p);
    const qint64 s = repo.addSession(makeSession(id, QDateTime::currentDateTimeUtc()));
    const qint64 t = repo.addTrial({0, s, 0, false, "roulette", 24});
    repo.storeTrialResults(t, makeResults(1.0, 0.05));
    (void)repo.sessionHistory(id);
    (void)repo.romHistory(id, Joint::ElbowFlexion);
    (void)repo.trialResults(t);
    const auto log = readAudit(db, id);
    QStringList actions;
    for (const AuditEntry& e : log) {
        actions << e.action + QLatin1Char('/') + e.entity;
        EXPECT_EQ(e.actor, QStringLiteral("therapist"));
        EXPECT_EQ(e.userId, std::optional<qint64>(2));
        EXPECT_TRUE(e.at >= before && e.at <= QDateTime::currentDateTimeUtc().addSecs(1)) << e.at.toString().toStdString();
        EXPECT_FALSE(e.details.contains("Audited")) << "no names in the audit log";
    }
    EXPECT_EQ(actions, (QStringList{"create/patient", "read/patient", "read/patient", "update/patient",
                                    "create/session", "create/trial", "update/results", "read/session_history",
                                    "read/rom_history", "read/results"}));
    EXPECT_THROW(repo.auditTrail(id), PermissionError);
    EXPECT_EQ(Repository(db, admin()).auditTrail(id).size(), log.size());
}

TEST_P(RepositoryTest, results_round_trip_and_replace_earlier_results) {
    const Database db = openMigrated();
    Repository repo(db, therapist());
    const qint64 id = repo.addPatient(makePatient("R-1", "Results"));
    const qint64 s = repo.addSession(makeSession(id, QDateTime::currentDateTimeUtc()));
    const qint64 t = repo.addTrial({0, s, 0, true, "roulette", 24});
    repo.storeTrialResults(t, makeResults(1.25, 0.11));
    repo.storeTrialResults(t, makeResults(1.5, 0.12));
    const TrialResults r = repo.trialResults(t);
    ASSERT_EQ(r.rom.size(), 5u);
    EXPECT_DOUBLE_EQ(r.rom[3].rangeRad, 1.5);
    EXPECT_EQ(r.rom[3].joint, Joint::ElbowFlexion);
    EXPECT_EQ(r.movementsDetected, 2);
    ASSERT_EQ(r.movements.size(), 2u);
    EXPECT_EQ(r.movements[0].targetIndex, std::optional<int>(3));
    ASSERT_EQ(r.movements[0].rom.size(), 1u);
    EXPECT_DOUBLE_EQ(r.movements[0].rom[0].maxRad, 1.2);
    EXPECT_FALSE(r.movements[1].targetIndex.has_value());
    ASSERT_EQ(r.compensationEvents.size(), 1u);
    EXPECT_DOUBLE_EQ(r.compensationEvents[0].peakDisplacementM, 0.12);
    EXPECT_EQ(r.compensationEvents[0].movementIndex, std::optional<int>(1));
    EXPECT_EQ(countRows(db, "joint_rom"), 6) << "the second store replaced the first";
    TrialResults bad = makeResults(1.0, 0.1);
    bad.rom[0].maxRad = bad.rom[0].minRad - 1.0;
    EXPECT_THROW(repo.storeTrialResults(t, bad), DatabaseError);
    TrialResults degrees = makeResults(1.0, 0.1);
    degrees.rom[1] = {Joint::ShoulderFlexion, 10.0, 100.0, 90.0};
    EXPECT_THROW(repo.storeTrialResults(t, degrees), DatabaseError);
    EXPECT_DOUBLE_EQ(repo.trialResults(t).rom[3].rangeRad, 1.5) << "a refused store leaves the old results";
}

TEST_P(RepositoryTest, session_and_rom_histories_follow_the_stored_sessions) {
    const Database db = openMigrated();
    Repository repo(db, therapist());
    const qint64 id = repo.addPatient(makePatient("H-1", "History"));
    const qint64 other = repo.addPatient(makePatient("H-2", "Other"));
    const QDateTime t0(QDate(2026, 1, 1), QTime(9, 0), Qt::UTC);
    std::vector<double> ranges;
    for (int i = 0; i < 6; ++i) {
        const qint64 s = repo.addSession(makeSession(id, t0.addDays(7 * i)));
        const qint64 t = repo.addTrial({0, s, 0, i % 2 == 1, "roulette", 24});
        ranges.push_back(0.8 + 0.1 * i);
        repo.storeTrialResults(t, makeResults(ranges.back(), 0.02 * i));
    }
    const qint64 s2 = repo.addSession(makeSession(other, t0));
    repo.storeTrialResults(repo.addTrial({0, s2, 0, false, "", {}}), makeResults(2.5, 0.3));
    repo.addSession(makeSession(id, t0.addDays(100)));  // no trials yet

    const auto rom = repo.romHistory(id, Joint::ElbowFlexion);
    ASSERT_EQ(rom.size(), 6u);
    for (std::size_t i = 0; i < rom.size(); ++i) {
        EXPECT_DOUBLE_EQ(rom[i].rangeRad, ranges[i]);
        EXPECT_EQ(rom[i].startedAt, t0.addDays(7 * static_cast<int>(i)));
        EXPECT_EQ(rom[i].trunkRestraint, i % 2 == 1);
    }
    const auto history = repo.sessionHistory(id);
    ASSERT_EQ(history.size(), 7u);
    EXPECT_EQ(history[0].startedAt, t0.addDays(100)) << "newest first";
    EXPECT_EQ(history[0].trials, 0);
    EXPECT_FALSE(history[0].maxShoulderDisplacementM.has_value());
    EXPECT_EQ(history[1].trials, 1);
    EXPECT_EQ(history[1].movements, 2);
    EXPECT_EQ(history[1].compensationEvents, 1);
    EXPECT_TRUE(history[1].anyTrunkRestraint);
    ASSERT_TRUE(history[1].maxShoulderDisplacementM.has_value());
    EXPECT_NEAR(*history[1].maxShoulderDisplacementM, 0.10, 1e-12);
}

TEST_P(RepositoryTest, fugl_meyer_scores_are_kept_per_date_within_the_scale) {
    const Database db = openMigrated();
    Repository repo(db, therapist());
    const qint64 id = repo.addPatient(makePatient("F-1", "Fugl"));
    repo.addFuglMeyer({0, id, QDate(2026, 2, 1), 40, std::nullopt, "after"});
    repo.addFuglMeyer({0, id, QDate(2026, 1, 1), 31, std::nullopt, "before"});
    EXPECT_THROW(repo.addFuglMeyer({0, id, QDate(2026, 3, 1), 67, std::nullopt, {}}), DatabaseError);
    EXPECT_THROW(repo.addFuglMeyer({0, id, QDate(2026, 1, 1), 33, std::nullopt, {}}), DatabaseError) << "one per date";
    const auto fm = repo.fuglMeyerHistory(id);
    ASSERT_EQ(fm.size(), 2u);
    EXPECT_EQ(fm[0].motorScore, 31);
    EXPECT_EQ(fm[1].assessedOn, QDate(2026, 2, 1));
}

TEST_P(RepositoryTest, export_is_for_administrators_and_holds_everything_about_the_patient) {
    const Database db = openMigrated();
    Repository therapistRepo(db, therapist());
    const qint64 id = therapistRepo.addPatient(makePatient("E-1", "Exported", "李 🙂"));
    const qint64 keep = therapistRepo.addPatient(makePatient("E-2", "Unrelated"));
    const QString rec = tempPath("recordings/s1");
    QDir().mkpath(rec);
    QFile f(rec + "/robot.csv");
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("t,px\n0,1\n");
    f.close();
    const qint64 s = therapistRepo.addSession(makeSession(id, QDateTime::currentDateTimeUtc(), rec));
    therapistRepo.storeTrialResults(therapistRepo.addTrial({0, s, 0, true, "roulette", 24}), makeResults(1.1, 0.09));
    therapistRepo.addSession(makeSession(keep, QDateTime::currentDateTimeUtc()));
    therapistRepo.addFuglMeyer({0, id, QDate(2026, 1, 1), 31, std::nullopt, {}});

    EXPECT_THROW(therapistRepo.exportPatientJson(id), PermissionError);
    EXPECT_THROW(therapistRepo.exportPatient(id, tempPath("out-denied")), PermissionError);
    Repository adminRepo(db, admin());
    const ExportReport report = adminRepo.exportPatient(id, tempPath("out"));
    QFile json(report.jsonFile);
    ASSERT_TRUE(json.open(QIODevice::ReadOnly));
    const QJsonObject doc = QJsonDocument::fromJson(json.readAll()).object();
    EXPECT_EQ(doc["format"].toString(), QStringLiteral("armrehab-patient-export"));
    EXPECT_EQ(doc["patient"]["given_name"].toString(), QStringLiteral("李 🙂"));
    EXPECT_EQ(doc["patient"]["date_of_birth"].toString(), QStringLiteral("1948-02-29"));
    const QJsonArray sessions = doc["sessions"].toArray();
    ASSERT_EQ(sessions.size(), 1) << "only this patient's sessions";
    const QJsonObject trial = sessions.at(0).toObject().value("trials").toArray().at(0).toObject();
    EXPECT_TRUE(trial["trunk_restraint"].toBool());
    EXPECT_EQ(trial["results"]["rom"].toArray().size(), 5);
    EXPECT_DOUBLE_EQ(trial["results"]["max_shoulder_displacement_m"].toDouble(), 0.09);
    EXPECT_EQ(doc["fugl_meyer_ue"].toArray().size(), 1);
    EXPECT_GE(doc["audit_log"].toArray().size(), 4);
    ASSERT_EQ(report.copiedRecordings.size(), 1);
    EXPECT_TRUE(QFile::exists(report.copiedRecordings[0] + "/robot.csv"));
    EXPECT_THROW(adminRepo.exportPatient(id, tempPath("out")), DatabaseError) << "never into a non-empty folder";
    const auto log = readAudit(db, id);
    int exports = 0;
    for (const AuditEntry& e : log) exports += e.action == "export" && e.actor == "admin" ? 1 : 0;
    EXPECT_EQ(exports, 1);
}

TEST_P(RepositoryTest, erase_removes_every_trace_of_the_patient_but_keeps_the_nameless_audit) {
    const Database db = openMigrated();
    Repository therapistRepo(db, therapist());
    const QString marker = QStringLiteral("Zyxwvutsrq");  // a name found nowhere else
    const qint64 id = therapistRepo.addPatient(makePatient("ER-1", marker, marker + "given"));
    const qint64 keep = therapistRepo.addPatient(makePatient("ER-2", "Kept"));
    const QString rec = tempPath("recordings/erase-me");
    QDir().mkpath(rec);
    for (int i = 0; i < 3; ++i) {
        const qint64 s = therapistRepo.addSession(
            makeSession(id, QDateTime::currentDateTimeUtc().addDays(i), i == 0 ? rec : QString()));
        therapistRepo.storeTrialResults(therapistRepo.addTrial({0, s, 0, false, "", {}}), makeResults(1.0, 0.1));
    }
    const qint64 ks = therapistRepo.addSession(makeSession(keep, QDateTime::currentDateTimeUtc()));
    therapistRepo.storeTrialResults(therapistRepo.addTrial({0, ks, 0, false, "", {}}), makeResults(1.0, 0.1));
    therapistRepo.addFuglMeyer({0, id, QDate(2026, 1, 1), 20, std::nullopt, marker});

    EXPECT_THROW(therapistRepo.erasePatient(id), PermissionError);
    Repository adminRepo(db, admin());
    const EraseReport report = adminRepo.erasePatient(id);
    EXPECT_EQ(report.sessionsDeleted, 3);
    EXPECT_EQ(report.recordingsDeleted, QStringList{rec});
    EXPECT_FALSE(QDir(rec).exists());
    EXPECT_THROW(adminRepo.patient(id), NotFoundError);
    EXPECT_EQ(countRows(db, "patients"), 1);
    EXPECT_EQ(countRows(db, "sessions"), 1);
    EXPECT_EQ(countRows(db, "trials"), 1);
    EXPECT_EQ(countRows(db, "trial_results"), 1);
    EXPECT_EQ(countRows(db, "joint_rom"), 5 + 1);
    EXPECT_EQ(countRows(db, "movements"), 2);
    EXPECT_EQ(countRows(db, "compensation_events"), 1);
    EXPECT_EQ(countRows(db, "session_devices"), 1);
    EXPECT_EQ(countRows(db, "fugl_meyer_ue"), 0);
    EXPECT_EQ(adminRepo.sessionHistory(keep).size(), 1u) << "the other patient is untouched";
    const auto log = readAudit(db, id);
    ASSERT_FALSE(log.empty());
    EXPECT_EQ(log.back().action, QStringLiteral("erase"));
    EXPECT_EQ(log.back().actor, QStringLiteral("admin"));
    for (const AuditEntry& e : log) EXPECT_FALSE(e.details.contains(marker));
    if (engine() == Engine::Sqlite) {
        // secure_delete + WAL truncation: the name is gone from the bytes on disk.
        QFile file(spec().sqlitePath);
        ASSERT_TRUE(file.open(QIODevice::ReadOnly));
        const QByteArray bytes = file.readAll();
        EXPECT_FALSE(bytes.contains(marker.toUtf8())) << "the erased name is still in the database file";
        EXPECT_TRUE(bytes.contains(QByteArrayLiteral("Kept")));
        QFile wal(spec().sqlitePath + "-wal");
        if (wal.open(QIODevice::ReadOnly)) {
            EXPECT_FALSE(wal.readAll().contains(marker.toUtf8()));
        }
    }
}

// Issue 10: "per-patient settings" of the compensation levels. Stored as
// given (nullable = the workstation's), read back exactly, refused with the
// field named when impossible, and a change of them is named in the audit.
TEST_P(RepositoryTest, per_patient_compensation_levels_round_trip_and_are_checked) {
    const Database db = openMigrated();
    Repository repo(db, therapist());
    Patient p = makePatient("L-1", "Levels");
    const qint64 id = repo.addPatient(p);
    Patient stored = repo.patient(id);
    EXPECT_FALSE(stored.cautionDisplacementM.has_value()) << "a new record uses the workstation's levels";
    EXPECT_FALSE(stored.alertDisplacementM.has_value());
    EXPECT_FALSE(stored.alertFraction.has_value());
    EXPECT_TRUE(stored.active);

    stored.cautionDisplacementM = 0.04;
    stored.alertDisplacementM = 0.075;
    stored.alertFraction = 0.35;
    repo.updatePatient(stored);
    Patient again = repo.patient(id);
    ASSERT_TRUE(again.cautionDisplacementM && again.alertDisplacementM && again.alertFraction);
    EXPECT_DOUBLE_EQ(*again.cautionDisplacementM, 0.04);
    EXPECT_DOUBLE_EQ(*again.alertDisplacementM, 0.075);
    EXPECT_DOUBLE_EQ(*again.alertFraction, 0.35);
    // Only the alert level set: the caution stays the workstation's.
    again.cautionDisplacementM.reset();
    again.alertFraction.reset();
    repo.updatePatient(again);
    const Patient partial = repo.patient(id);
    EXPECT_FALSE(partial.cautionDisplacementM.has_value());
    ASSERT_TRUE(partial.alertDisplacementM.has_value());
    EXPECT_DOUBLE_EQ(*partial.alertDisplacementM, 0.075);
    EXPECT_FALSE(partial.alertFraction.has_value());
    // An unrelated edit is an update without the levels in its details.
    Patient renamed = partial;
    renamed.diagnosis = QStringLiteral("ictus");
    repo.updatePatient(renamed);

    std::vector<QString> updateDetails;
    for (const AuditEntry& e : readAudit(db, id)) {
        if (e.action == QLatin1String("update")) updateDetails.push_back(e.details);
    }
    ASSERT_EQ(updateDetails.size(), 3u);
    EXPECT_EQ(updateDetails[0], QStringLiteral("compensation levels"));
    EXPECT_EQ(updateDetails[1], QStringLiteral("compensation levels"));
    EXPECT_EQ(updateDetails[2], QString());

    auto refused = [&](const Patient& bad, const char* expected) {
        try {
            repo.updatePatient(bad);
            ADD_FAILURE() << "expected a refusal mentioning " << expected;
        } catch (const DatabaseError& e) {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
        }
    };
    Patient bad = renamed;
    bad.cautionDisplacementM = 0.08;
    bad.alertDisplacementM = 0.08;
    refused(bad, "alert displacement: expected more than the caution level");
    bad = renamed;
    bad.alertDisplacementM = 0.9;
    refused(bad, "alert displacement: expected more than 0 and at most 0.5 m, got 0.9 m");
    bad = renamed;
    bad.cautionDisplacementM = -0.01;
    refused(bad, "caution displacement");
    bad = renamed;
    bad.alertFraction = 1.5;
    refused(bad, "alert fraction: expected more than 0 and at most 1, got 1.5");
    const Patient unchanged = repo.patient(id);
    EXPECT_EQ(unchanged.alertDisplacementM, partial.alertDisplacementM) << "a refused update changes nothing";
    // The database's own checks hold against writers that bypass the repository.
    EXPECT_THROW(db.exec("UPDATE patients SET alert_fraction = 2 WHERE id = ?", {id}), DatabaseError);
    EXPECT_THROW(db.exec("UPDATE patients SET active = 5 WHERE id = ?", {id}), DatabaseError);
}

TEST_P(RepositoryTest, deactivation_is_audited_kept_on_update_and_filters_the_search) {
    const Database db = openMigrated();
    Repository repo(db, therapist());
    const qint64 a = repo.addPatient(makePatient("A-1", "Active"));
    const qint64 b = repo.addPatient(makePatient("A-2", "Leaving"));
    EXPECT_TRUE(repo.setPatientActive(b, false));
    EXPECT_FALSE(repo.setPatientActive(b, false)) << "already inactive: nothing to do";
    EXPECT_FALSE(repo.patient(b).active);
    // An edit of the record never reactivates it by the way.
    Patient edited = repo.patient(b);
    edited.active = true;
    edited.notes = QStringLiteral("moved to another clinic");
    repo.updatePatient(edited);
    EXPECT_FALSE(repo.patient(b).active);

    PatientFilter onlyActive;
    onlyActive.active = true;
    const auto active = repo.searchPatients(onlyActive);
    ASSERT_EQ(active.size(), 1u);
    EXPECT_EQ(active[0].id, a);
    EXPECT_TRUE(active[0].active);
    PatientFilter onlyInactive;
    onlyInactive.active = false;
    const auto inactive = repo.searchPatients(onlyInactive);
    ASSERT_EQ(inactive.size(), 1u);
    EXPECT_EQ(inactive[0].id, b);
    EXPECT_FALSE(inactive[0].active);
    EXPECT_EQ(repo.searchPatients({}).size(), 2u) << "no filter: both";

    // An administrator reactivates; both changes are in the patient's trail.
    Repository adminRepo(db, admin());
    EXPECT_TRUE(adminRepo.setPatientActive(b, true));
    EXPECT_TRUE(repo.patient(b).active);
    std::vector<std::pair<QString, QString>> changes;
    for (const AuditEntry& e : adminRepo.auditTrail(b)) {
        if (e.action == QLatin1String("deactivate") || e.action == QLatin1String("reactivate"))
            changes.emplace_back(e.action, e.actor);
    }
    ASSERT_EQ(changes.size(), 2u);
    EXPECT_EQ(changes[0], std::make_pair(QStringLiteral("deactivate"), QStringLiteral("therapist")));
    EXPECT_EQ(changes[1], std::make_pair(QStringLiteral("reactivate"), QStringLiteral("admin")));
    EXPECT_THROW(repo.setPatientActive(9999, false), NotFoundError);
    // The export carries the state and the levels.
    const QJsonObject exported = adminRepo.exportPatientJson(b).value("patient").toObject();
    EXPECT_TRUE(exported.value("active").toBool());
    EXPECT_TRUE(exported.value("alert_displacement_m").isNull());
}

TEST_P(RepositoryTest, nested_transactions_are_all_or_nothing) {
    const Database db = openMigrated();
    Repository repo(db, therapist());
    {
        Transaction outer(db);
        repo.addPatient(makePatient("N-1", "Nested"));
        EXPECT_THROW(repo.addPatient(makePatient("N-1", "Duplicate")), DatabaseError);
        EXPECT_THROW(outer.commit(), DatabaseError) << "an inner failure poisons the outer transaction";
    }
    EXPECT_EQ(countRows(db, "patients"), 0);
    {
        Transaction outer(db);
        repo.addPatient(makePatient("N-2", "Nested"));
        outer.commit();
    }
    EXPECT_EQ(countRows(db, "patients"), 1);
}

ARMREHAB_ON_BOTH_ENGINES(RepositoryTest);
