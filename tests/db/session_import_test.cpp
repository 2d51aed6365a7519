// SPDX-License-Identifier: GPL-3.0-or-later
// Registering recorded session folders and their `rom` results.
#include "db/session_import.h"

#include "session_fixture.h"
#include "test_support.h"

#include <numbers>

using namespace armrehab::db;
using armrehab::test::EngineTest;
using armrehab::test::kContractMeta;
using armrehab::test::kRomJson;
using armrehab::test::makeSessionFolder;

namespace {

class SessionImportTest : public EngineTest {
protected:
    qint64 addPatient(Repository& repo) {
        Patient p;
        p.recordNumber = "IMP-1";
        p.familyName = "Import";
        return repo.addPatient(p);
    }
    /// The error message of importing `dir`, or "" when it succeeded.
    std::string importError(Repository& repo, const QString& dir) {
        try {
            importSessionFolder(repo, dir, "IMP-1");
        } catch (const DatabaseError& e) {
            return e.what();
        }
        return {};
    }
};

QByteArray replaced(const char* text, const char* from, const char* to) {
    QByteArray t(text);
    return t.replace(from, to);
}

}  // namespace

TEST_P(SessionImportTest, registers_a_contract_folder_with_its_rom_results) {
    const Database db = openMigrated();
    Repository repo(db, therapist());
    const qint64 patientId = addPatient(repo);
    const QString dir = tempPath("session-1");
    ASSERT_TRUE(makeSessionFolder(dir));
    const SessionImportResult r = importSessionFolder(repo, dir, "IMP-1");
    EXPECT_EQ(r.patientId, patientId);
    EXPECT_TRUE(r.resultsImported);
    const auto history = repo.sessionHistory(patientId);
    ASSERT_EQ(history.size(), 1u);
    EXPECT_EQ(history[0].startedAt, QDateTime(QDate(2026, 2, 3), QTime(10, 15), Qt::UTC));
    EXPECT_EQ(history[0].armSide, QStringLiteral("left"));
    EXPECT_EQ(history[0].movements, 24);
    EXPECT_EQ(history[0].compensationEvents, 2);
    EXPECT_EQ(history[0].recordingFolder, QDir(dir).canonicalPath());
    ASSERT_TRUE(history[0].maxShoulderDisplacementM.has_value());
    EXPECT_DOUBLE_EQ(*history[0].maxShoulderDisplacementM, 0.123);
    const TrialResults results = repo.trialResults(r.trialId);
    ASSERT_EQ(results.rom.size(), 5u);
    for (const JointRange& j : results.rom) {
        if (j.joint == Joint::ElbowFlexion) {  // q4
            EXPECT_DOUBLE_EQ(j.minRad, 0.20);
            EXPECT_DOUBLE_EQ(j.maxRad, 1.60);
        }
    }
    ASSERT_EQ(results.movements.size(), 2u);
    EXPECT_EQ(results.movements[0].rom.size(), 1u) << "a joint with null min/max has no data";
    EXPECT_DOUBLE_EQ(results.movements[1].rom.at(0).rangeRad, 1.2);
    EXPECT_DOUBLE_EQ(*results.movements[1].maxShoulderDisplacementM, 0.123);
    ASSERT_EQ(results.compensationEvents.size(), 2u);
    EXPECT_EQ(results.compensationEvents[0].movementIndex, std::optional<int>(1)) << "rom counts from 1";
    EXPECT_DOUBLE_EQ(results.compensationEvents[1].peakDisplacementM, 0.105);
    const auto rom = repo.romHistory(patientId, Joint::ShoulderFlexion);  // q2
    ASSERT_EQ(rom.size(), 1u);
    EXPECT_DOUBLE_EQ(rom[0].rangeRad, 1.20);
    EXPECT_EQ(db.scalar("SELECT planned_movements FROM trials WHERE id = ?", {r.trialId}).toInt(), 24);
    EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM session_devices WHERE session_id = ?", {r.sessionId}).toInt(), 3);

    const std::string again = importError(repo, dir);
    EXPECT_NE(again.find("already registered"), std::string::npos) << again;
    EXPECT_EQ(repo.sessionHistory(patientId).size(), 1u);
}

TEST_P(SessionImportTest, a_folder_without_results_is_registered_without_them) {
    const Database db = openMigrated();
    Repository repo(db, therapist());
    const qint64 patientId = addPatient(repo);
    const QString dir = tempPath("no-results");
    ASSERT_TRUE(makeSessionFolder(dir, kContractMeta, QByteArray()));
    SessionImportOptions options;
    options.trunkRestraint = true;
    const auto r = importSessionFolder(repo, dir, "IMP-1", options);
    EXPECT_FALSE(r.resultsImported);
    EXPECT_THROW(repo.trialResults(r.trialId), NotFoundError);
    EXPECT_TRUE(repo.sessionHistory(patientId).at(0).anyTrunkRestraint);
    // rom.json appears later: importing again adds the results to the same session.
    ASSERT_TRUE(armrehab::test::writeFile(dir + "/rom.json", kRomJson));
    const auto again = importSessionFolder(repo, dir, "IMP-1");
    EXPECT_EQ(again.sessionId, r.sessionId);
    EXPECT_EQ(again.trialId, r.trialId);
    EXPECT_TRUE(again.resultsImported);
    EXPECT_EQ(repo.trialResults(r.trialId).movementsDetected, 24);
    EXPECT_EQ(repo.sessionHistory(patientId).size(), 1u);
    EXPECT_THROW(importSessionFolder(repo, dir, "IMP-1"), DatabaseError) << "results are never imported twice";
}

TEST_P(SessionImportTest, bad_folders_give_errors_naming_the_file_and_the_problem_and_store_nothing) {
    const Database db = openMigrated();
    Repository repo(db, therapist());
    addPatient(repo);
    struct Case {
        const char* name;
        QByteArray meta;
        QByteArray rom;
        std::vector<const char*> fragments;
    };
    const std::vector<Case> cases = {
        {"syntax", "{ \"format\": \"armrehab-session\",\n  \"version\": 1,\n  oops }", kRomJson, {"meta.json", "line 3"}},
        {"format", replaced(kContractMeta, "armrehab-session", "other"), kRomJson, {"meta.json", "format"}},
        {"version", replaced(kContractMeta, "\"version\": 1", "\"version\": 2"), kRomJson, {"meta.json", "version"}},
        {"side", replaced(kContractMeta, "\"left\"", "\"up\""), kRomJson, {"meta.json", "subject.side", "up"}},
        {"length", replaced(kContractMeta, "0.32", "32"), kRomJson, {"subject.upper_arm_length_m", "32"}},
        {"matrix", replaced(kContractMeta, "[[1,0,0],[0,1,0],[0,0,1]],\n  \"marg", "[[1,0],[0,1]],\n  \"marg"), kRomJson,
         {"meta.json", "R_e_acc"}},
        {"dock", replaced(kContractMeta, "\"t_end\": 5.0", "\"t_end\": -1"), kRomJson, {"marg_dock", "t_start < t_end"}},
        {"rom-type", kContractMeta, replaced(kRomJson, "\"max\": 1.25", "\"max\": \"1.25\""),
         {"rom.json", "joints.q2.max", "expected a number"}},
        {"rom-degrees", kContractMeta, replaced(kRomJson, "\"max\": 1.60", "\"max\": 92.0"), {"rom.json", "radians"}},
        {"rom-syntax", kContractMeta, "{\n\"joints\": [\n", {"rom.json", "line"}},
        {"rom-empty", kContractMeta, "{\"movements\": 3}", {"rom.json", "joints"}},
        {"rom-format", kContractMeta, replaced(kRomJson, "armrehab-rom", "something-else"), {"rom.json", "format"}},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const QString dir = tempPath(QString::fromLatin1(c.name));
        ASSERT_TRUE(makeSessionFolder(dir, c.meta, c.rom));
        const std::string error = importError(repo, dir);
        ASSERT_FALSE(error.empty()) << "accepted a bad folder";
        for (const char* f : c.fragments) EXPECT_NE(error.find(f), std::string::npos) << error;
    }
    const QString missing = tempPath("missing-stream");
    ASSERT_TRUE(makeSessionFolder(missing));
    QFile::remove(missing + "/arm_acc.csv");
    EXPECT_NE(importError(repo, missing).find("arm_acc.csv"), std::string::npos);
    EXPECT_NE(importError(repo, tempPath("nowhere")).find("nowhere"), std::string::npos);
    const QString ok = tempPath("ok");
    ASSERT_TRUE(makeSessionFolder(ok));
    try {
        importSessionFolder(repo, ok, "NO-SUCH");
        FAIL() << "expected NotFoundError";
    } catch (const NotFoundError& e) {
        EXPECT_NE(std::string(e.what()).find("NO-SUCH"), std::string::npos);
    }
    EXPECT_EQ(db.scalar("SELECT COUNT(*) FROM sessions").toInt(), 0) << "failed imports leave nothing behind";
}

TEST(RomJson, accepts_the_array_form_and_per_movement_detail) {
    const QByteArray json = R"({
      "joints": [ {"joint": "elbow_flexion", "min_rad": 0.1, "max_rad": 1.1} ],
      "movements": [ {"start": 17, "end": 19, "target": 2, "max_shoulder_displacement_m": 0.02,
                      "joints": {"q4": {"min": 0.2, "max": 1.0}}},
                     {"start": 19, "end": 21} ],
      "compensation_events": []
    })";
    const TrialResults r = parseRomJson(json, "x.json");
    ASSERT_EQ(r.rom.size(), 1u);
    EXPECT_DOUBLE_EQ(r.rom[0].rangeRad, 1.0) << "range = max - min when not given";
    EXPECT_EQ(r.movementsDetected, 2);
    ASSERT_EQ(r.movements.size(), 2u);
    EXPECT_EQ(r.movements[0].targetIndex, std::optional<int>(2));
    ASSERT_EQ(r.movements[0].rom.size(), 1u);
    EXPECT_NEAR(r.movements[0].rom[0].rangeRad, 0.8, 1e-12);
    EXPECT_FALSE(r.maxShoulderDisplacementM.has_value());
}

ARMREHAB_ON_BOTH_ENGINES(SessionImportTest);
