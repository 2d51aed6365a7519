// SPDX-License-Identifier: GPL-3.0-or-later
// CSV (RFC 4180) and FHIR R4 exports of a hand-made dataset with known values
// — a patient with a non-ASCII name, a joint never observed, an aborted trial —
// and the per-trial split of a simulated session by its events. (The FHIR
// bundle is validated against the official R4 JSON schema in the CLI tests,
// which run node.)
#include "core/export/csv_export.h"
#include "core/export/fhir_export.h"
#include "core/export/session_export.h"
#include "core/io/json.h"
#include "core/simulation/scenario.h"
#include "core/simulation/virtual_patient.h"
#include "export_test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>

namespace armrehab::core {
namespace {

using namespace exporttest;
constexpr double kRad = EIGEN_PI / 180.0;

ExportDataset dataset() {
    ExportDataset d;
    d.patient.id = "p7";
    d.patient.recordNumber = "HC-0042";
    d.patient.familyName = "Núñez Øvrebø";
    d.patient.givenName = "José María";
    d.patient.birthDate = "1950-03-04";
    d.patient.sex = "male";
    ExportSession s;
    s.id = "12";
    s.startedAtUtc = "2026-12-01T10:15:00Z";
    s.side = ArmSide::Right;
    ExportTrial t;
    t.trialIndex = 1;
    t.trunkRestraint = true;
    t.startS = 20.0;
    t.endS = 80.5;
    t.movementsDetected = 2;
    t.maxShoulderDisplacementM = 0.123;
    t.validSamples = 5000;
    t.totalSamples = 6050;
    t.rom[0] = JointRange{-5.0 * kRad, 40.0 * kRad};   // abduction 40°, adduction 5°
    t.rom[1] = JointRange{-10.0 * kRad, 95.0 * kRad};  // flexion 95°, extension 10°
    t.rom[3] = JointRange{-60.0 * kRad, 30.0 * kRad};  // elbow 30°..120° clinically
    // q3 and q5 never observed
    ExportMovement m;
    m.index = 0;
    m.startS = 21.0;
    m.endS = 25.5;
    m.target = 3;
    m.maxShoulderDisplacementM = 0.123;
    m.rom[1] = JointRange{0.0, 60.0 * kRad};
    m.compensation = "alert";
    t.movements.push_back(m);
    m.index = 1;
    m.target.reset();
    m.compensation.clear();
    t.movements.push_back(m);
    t.compensationEvents.push_back({22.0, 24.0, 0.123, 0, "alert"});
    s.trials.push_back(t);
    ExportTrial aborted;
    aborted.trialIndex = 2;
    aborted.status = "aborted";
    aborted.rom[1] = JointRange{0.0, 50.0 * kRad};
    s.trials.push_back(aborted);
    d.sessions.push_back(s);
    return d;
}

std::filesystem::path tempDir(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() / "armrehab-export-tests" / name;
    std::filesystem::remove_all(dir);
    return dir;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw std::runtime_error("no column " + name);
    return static_cast<std::size_t>(it - header.begin());
}

TEST(CsvExport, rfc4180_quoting) {
    EXPECT_EQ(csvField("plain"), "plain");
    EXPECT_EQ(csvField("a,b"), "\"a,b\"");
    EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(csvField("two\r\nlines"), "\"two\r\nlines\"");
}

TEST(CsvExport, trials_and_movements_files_with_units_counts_and_values) {
    const auto dir = tempDir("csv");
    const CsvExportCounts counts = writeSummaryCsv(dir, dataset());
    EXPECT_EQ(counts.trials, 2U);
    EXPECT_EQ(counts.movements, 2U);
    const auto trials = readCsv((dir / "trials.csv").string());
    ASSERT_EQ(trials.size(), 3U) << "header + 2 trials";
    EXPECT_EQ(trials[0], trialsCsvHeader());
    for (const auto& r : trials) EXPECT_EQ(r.size(), trials[0].size());
    const auto& h = trials[0];
    const auto& t1 = trials[1];
    EXPECT_EQ(t1[column(h, "session_start_utc")], "2026-12-01T10:15:00Z");
    EXPECT_EQ(t1[column(h, "trunk_restraint")], "1");
    EXPECT_DOUBLE_EQ(std::stod(t1[column(h, "duration_s")]), 60.5);
    EXPECT_DOUBLE_EQ(std::stod(t1[column(h, "shoulder_flexion_max_deg")]), 95.0);
    EXPECT_DOUBLE_EQ(std::stod(t1[column(h, "shoulder_flexion_min_deg")]), -10.0);
    EXPECT_DOUBLE_EQ(std::stod(t1[column(h, "shoulder_flexion_rom_deg")]), 105.0);
    EXPECT_DOUBLE_EQ(std::stod(t1[column(h, "shoulder_abduction_rom_deg")]), 45.0);
    EXPECT_EQ(t1[column(h, "shoulder_rotation_rom_deg")], "") << "a joint never observed is an empty field";
    EXPECT_EQ(t1[column(h, "valid_samples")], "5000");
    EXPECT_DOUBLE_EQ(std::stod(t1[column(h, "max_shoulder_displacement_m")]), 0.123);
    EXPECT_EQ(t1[column(h, "compensation_alerts")], "1");
    EXPECT_EQ(trials[2][column(h, "status")], "aborted");
    EXPECT_EQ(trials[2][column(h, "start_s")], "");

    const auto moves = readCsv((dir / "movements.csv").string());
    ASSERT_EQ(moves.size(), 3U);
    EXPECT_EQ(moves[0], movementsCsvHeader());
    const auto& mh = moves[0];
    EXPECT_EQ(moves[1][column(mh, "movement")], "1");
    EXPECT_EQ(moves[1][column(mh, "target")], "3");
    EXPECT_DOUBLE_EQ(std::stod(moves[1][column(mh, "duration_s")]), 4.5);
    EXPECT_EQ(moves[1][column(mh, "compensation")], "alert");
    EXPECT_EQ(moves[2][column(mh, "target")], "");
    EXPECT_EQ(moves[2][column(mh, "compensation")], "none");
    for (const auto& name : h) {
        if (name.find("_deg") != std::string::npos || name.find("_m") != std::string::npos ||
            name.find("_s") != std::string::npos) {
            continue;
        }
        // Every numeric quantity carries its unit in the name; the rest are ids, counts and flags.
        static const std::set<std::string> unitless{"patient_id", "session_id", "arm_side", "trial",
                                                    "trunk_restraint", "status", "movements",
                                                    "compensation_events", "compensation_alerts",
                                                    "compensation_cautions"};
        EXPECT_TRUE(unitless.count(name) == 1 || name.find("_utc") != std::string::npos) << name;
    }
}

const io::JsonValue* findResource(const io::JsonValue& bundle, const std::string& id) {
    for (const auto& e : bundle.at("entry").asArray()) {
        if (e.at("resource").at("id").asString() == id) return &e.at("resource");
    }
    return nullptr;
}

TEST(FhirExport, bundle_of_observations_with_loinc_ucum_and_a_patient_reference) {
    const auto dir = tempDir("fhir");
    std::filesystem::create_directories(dir);
    const auto file = dir / "bundle.json";
    const std::size_t n = writeFhirBundle(file, dataset());
    // trial 1: 3 observed joints + displacement; trial 2: 1 joint
    EXPECT_EQ(n, 5U);
    const io::JsonValue bundle = io::readJsonFile(file);  // parses back as strict JSON (UTF-8)
    EXPECT_EQ(bundle.at("resourceType").asString(), "Bundle");
    EXPECT_EQ(bundle.at("type").asString(), "collection");
    const auto& entries = bundle.at("entry").asArray();
    ASSERT_EQ(entries.size(), 6U);
    const io::JsonValue& patient = entries[0].at("resource");
    EXPECT_EQ(patient.at("resourceType").asString(), "Patient");
    EXPECT_EQ(patient.at("name").at(std::size_t{0}).at("family").asString(), "Núñez Øvrebø");
    EXPECT_EQ(patient.at("name").at(std::size_t{0}).at("given").at(std::size_t{0}).asString(), "José María");
    EXPECT_EQ(patient.at("identifier").at(std::size_t{0}).at("value").asString(), "HC-0042");
    EXPECT_EQ(patient.at("birthDate").asString(), "1950-03-04");
    EXPECT_NE(readText(file.string()).find("Núñez"), std::string::npos) << "UTF-8 in the file";
    std::set<std::string> fullUrls;
    for (const auto& e : entries) {
        EXPECT_TRUE(fullUrls.insert(e.at("fullUrl").asString()).second) << "fullUrl unique";
        const auto& r = e.at("resource");
        if (r.at("resourceType").asString() != "Observation") continue;
        EXPECT_EQ(r.at("status").asString(), "final");
        EXPECT_EQ(r.at("subject").at("reference").asString(), "Patient/p7");
        EXPECT_EQ(r.at("effectiveDateTime").asString(), "2026-12-01T10:15:00Z");
        EXPECT_EQ(r.at("valueQuantity").at("system").asString(), "http://unitsofmeasure.org");
    }
    const io::JsonValue* flex = findResource(bundle, "rom-p7-s12-t1-q2");
    ASSERT_NE(flex, nullptr);
    EXPECT_EQ(flex->at("valueQuantity").at("code").asString(), "deg");
    EXPECT_DOUBLE_EQ(flex->at("valueQuantity").at("value").asNumber(), 105.0);
    const auto& comps = flex->at("component").asArray();
    ASSERT_EQ(comps.size(), 2U);
    EXPECT_EQ(comps[0].at("code").at("coding").at(std::size_t{0}).at("code").asString(), "41389-8");
    EXPECT_EQ(comps[0].at("code").at("coding").at(std::size_t{0}).at("system").asString(), "http://loinc.org");
    EXPECT_DOUBLE_EQ(comps[0].at("valueQuantity").at("value").asNumber(), 95.0);
    EXPECT_EQ(comps[1].at("code").at("coding").at(std::size_t{0}).at("code").asString(), "41385-6");
    EXPECT_DOUBLE_EQ(comps[1].at("valueQuantity").at("value").asNumber(), 10.0) << "extension as a positive angle";
    const io::JsonValue* elbow = findResource(bundle, "rom-p7-s12-t1-q4");
    ASSERT_NE(elbow, nullptr);
    const auto& ec = elbow->at("component").asArray();
    EXPECT_EQ(ec[0].at("code").at("coding").at(std::size_t{0}).at("code").asString(), "41355-9");
    EXPECT_DOUBLE_EQ(ec[0].at("valueQuantity").at("value").asNumber(), 120.0) << "clinical elbow flexion";
    EXPECT_DOUBLE_EQ(ec[1].at("valueQuantity").at("value").asNumber(), 30.0);
    EXPECT_EQ(findResource(bundle, "rom-p7-s12-t1-q3"), nullptr) << "no Observation for a joint never observed";
    const io::JsonValue* disp = findResource(bundle, "rom-p7-s12-t1-shoulder-displacement");
    ASSERT_NE(disp, nullptr);
    EXPECT_EQ(disp->at("valueQuantity").at("code").asString(), "cm");
    EXPECT_DOUBLE_EQ(disp->at("valueQuantity").at("value").asNumber(), 12.3);
    EXPECT_EQ(elbow->at("extension").at(std::size_t{0}).at("valueCodeableConcept").at("coding").at(std::size_t{0})
                  .at("code").asString(),
              "24028007");
}

TEST(FhirExport, pseudonymised_bundle_names_nobody) {
    ExportDataset d = dataset();
    d.patient.id = "pseudo-9f2c";
    d.patient.pseudonymised = true;
    const std::string text = io::writeJson(buildFhirBundle(d));
    EXPECT_EQ(text.find("Núñez"), std::string::npos);
    EXPECT_EQ(text.find("José"), std::string::npos);
    EXPECT_EQ(text.find("HC-0042"), std::string::npos);
    EXPECT_EQ(text.find("1950-03-04"), std::string::npos);
    const io::JsonValue b = io::parseJson(text, "bundle");
    EXPECT_EQ(b.at("entry").at(std::size_t{0}).at("resource").at("birthDate").asString(), "1950");
    EXPECT_EQ(b.at("entry").at(std::size_t{1}).at("resource").at("subject").at("reference").asString(),
              "Patient/pseudo-9f2c");
}

TEST(FhirExport, an_id_that_is_not_a_fhir_id_is_refused_by_name) {
    ExportDataset d = dataset();
    d.patient.id = "José";
    try {
        (void)buildFhirBundle(d);
        FAIL() << "expected std::invalid_argument";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("got 'José'"), std::string::npos) << e.what();
    }
}

TEST(SessionExport, events_split_a_session_into_its_trials_and_movements) {
    sim::Scenario sc = sim::parseScenario(io::parseJson(R"({
      "seed": 11,
      "timeline": { "dock_s": 2, "carry_s": 3, "settle_s": 1, "reference_s": 2 },
      "exercise": { "movements": 4, "tail_s": 0.5 }
    })", "split.json"));
    const sim::SimulationOutput out = sim::simulate(sc);
    const ReconstructionResult result = reconstructSession(out.session);
    // The game's events of two trials of two movements each, from the simulator's movement truth.
    using K = SessionEventKind;
    std::vector<SessionEvent> events;
    for (int trial = 1; trial <= 2; ++trial) {
        const auto& first = out.movements[static_cast<std::size_t>(2 * (trial - 1))];
        const auto& second = out.movements[static_cast<std::size_t>(2 * trial - 1)];
        events.push_back({first.tStartS - 0.3, K::TrialStart, -1, trial});
        for (const auto* m : {&first, &second}) {
            events.push_back({m->tStartS - 0.2, K::TargetShown, m->target, trial});
            events.push_back({m->tAtCenterS + 0.1, K::TargetDelivered, m->target, trial});
        }
        events.push_back({second.tEndS - 0.05, trial == 1 ? K::TrialEnd : K::TrialAbort, -1, trial});
    }
    const auto trials = trialsFromReconstruction(out.session.meta, result, events);
    ASSERT_EQ(trials.size(), 2U);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(trials[i].trialIndex, static_cast<int>(i + 1));
        EXPECT_EQ(trials[i].movementsDetected, 2);
        ASSERT_EQ(trials[i].movements.size(), 2U);
        for (std::size_t k = 0; k < 2; ++k) {
            const auto& truth = out.movements[2 * i + k];
            ASSERT_TRUE(trials[i].movements[k].target);
            EXPECT_EQ(*trials[i].movements[k].target, truth.target) << "target from the movement's direction";
            EXPECT_NEAR(*trials[i].movements[k].startS, truth.tStartS - 0.2, 1e-9);
        }
        ASSERT_TRUE(trials[i].rom[kShoulderFlexion]);
        EXPECT_GT(trials[i].rom[kShoulderFlexion]->rangeRad(), 5.0 * kRad);
    }
    EXPECT_EQ(trials[0].status, "complete");
    EXPECT_EQ(trials[1].status, "aborted");
    // Without events: one trial over the whole exercise, movements from the hand's path.
    const auto whole = trialsFromReconstruction(out.session.meta, result, std::nullopt);
    ASSERT_EQ(whole.size(), 1U);
    EXPECT_EQ(whole[0].movementsDetected, 4);
}

}  // namespace
}  // namespace armrehab::core
