// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/export/fhir_export.h"

#include <cmath>
#include <stdexcept>

namespace armrehab::core {
namespace {

using io::JsonValue;
constexpr double kRadToDeg = 180.0 / EIGEN_PI;

struct JointText {
    const char* code;      ///< ArmRehab code of the arc
    const char* display;   ///< English display
    const char* positive;  ///< motion of q > 0
    const char* negative;  ///< motion of q < 0
    const char* snomed;    ///< body structure
    const char* structure;
};
// q4's angle is written clinically (0 = full extension); the others as Table 1's (0 = reference posture).
const JointText kJoints[kArmDof] = {
    {"shoulder-abduction-adduction-arc", "Shoulder abduction-adduction arc of motion", "abduction", "adduction",
     "91774008", "Shoulder joint structure"},
    {"shoulder-flexion-extension-arc", "Shoulder flexion-extension arc of motion", "flexion", "extension", "91774008",
     "Shoulder joint structure"},
    {"shoulder-rotation-arc", "Shoulder internal-external rotation arc of motion", "external-rotation",
     "internal-rotation", "91774008", "Shoulder joint structure"},
    {"elbow-flexion-extension-arc", "Elbow flexion-extension arc of motion", "flexion", "extension", "16953009",
     "Elbow joint structure"},
    {"forearm-pronation-supination-arc", "Forearm pronation-supination arc of motion", "supination", "pronation",
     "14975008", "Forearm structure"},
};
const char* const kJointStems[kArmDof] = {"shoulder", "shoulder", "shoulder", "elbow", "forearm"};

bool validFhirId(const std::string& id) {
    if (id.empty() || id.size() > 64) return false;
    for (char c : id) {
        const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' ||
                        c == '.';
        if (!ok) return false;
    }
    return true;
}

void requireId(const std::string& id, const std::string& what) {
    if (!validFhirId(id)) {
        throw std::invalid_argument("FHIR export: expected " + what + " to be a FHIR id ([A-Za-z0-9-.]{1,64}), got '" +
                                    id + "'");
    }
}

JsonValue coding(const std::string& system, const std::string& code, const std::string& display) {
    JsonValue c = JsonValue::object();
    c.set("system", system);
    c.set("code", code);
    if (!display.empty()) c.set("display", display);
    return c;
}

JsonValue codeableConcept(JsonValue codingValue, const std::string& text = {}) {
    JsonValue cc = JsonValue::object();
    JsonValue arr = JsonValue::array();
    arr.push(std::move(codingValue));
    cc.set("coding", std::move(arr));
    if (!text.empty()) cc.set("text", text);
    return cc;
}

JsonValue quantity(double value, const std::string& unit, int decimals) {
    const double scale = std::pow(10.0, decimals);
    JsonValue q = JsonValue::object();
    q.set("value", std::round(value * scale) / scale);
    q.set("unit", unit);
    q.set("system", kUcumSystem);
    q.set("code", unit);
    return q;
}

std::string sideWord(ArmSide side) { return side == ArmSide::Left ? "Left" : "Right"; }

JsonValue bodySite(int joint, ArmSide side) {
    const JointText& j = kJoints[joint];
    return codeableConcept(coding(kSnomedSystem, j.snomed, j.structure), sideWord(side) + " " + kJointStems[joint]);
}

/// The FHIR extensions pack's laterality of the observed structure (SNOMED CT qualifier).
JsonValue laterality(ArmSide side) {
    JsonValue ext = JsonValue::object();
    ext.set("url", "http://hl7.org/fhir/StructureDefinition/observation-structureLaterality");
    ext.set("valueCodeableConcept", side == ArmSide::Left ? codeableConcept(coding(kSnomedSystem, "7771000", "Left"))
                                                          : codeableConcept(coding(kSnomedSystem, "24028007", "Right")));
    JsonValue arr = JsonValue::array();
    arr.push(std::move(ext));
    return arr;
}

JsonValue categoryExam() {
    JsonValue arr = JsonValue::array();
    arr.push(codeableConcept(coding("http://terminology.hl7.org/CodeSystem/observation-category", "exam", "Exam")));
    return arr;
}

JsonValue method() {
    return codeableConcept(coding(kArmRehabCodeSystem, "imu-robot-reconstruction",
                          "Inertial sensors and end-effector robot, offline kinematic reconstruction"),
                   "Active movement in a robot-assisted reaching exercise (not a goniometric maximum)");
}

}  // namespace

std::string loincRomCode(int joint, bool positive, ArmSide side) {
    switch (joint) {
        case kShoulderAbduction: return positive ? "41381-5" : "";
        case kShoulderFlexion: return positive ? "41389-8" : "41385-6";
        case kShoulderRotation: return positive ? "41387-2" : "41391-4";
        case kElbowFlexion: return (positive && side == ArmSide::Right) ? "41355-9" : "";
        default: return "";
    }
}

JsonValue buildFhirBundle(const ExportDataset& data, const FhirExportOptions& options) {
    const ExportPatient& p = data.patient;
    requireId(p.id, "the patient id");
    const std::string patientRef = "Patient/" + p.id;

    JsonValue bundle = JsonValue::object();
    bundle.set("resourceType", "Bundle");
    bundle.set("type", "collection");
    if (!options.timestampUtc.empty()) bundle.set("timestamp", options.timestampUtc);
    JsonValue entries = JsonValue::array();

    // --- Patient
    JsonValue patient = JsonValue::object();
    patient.set("resourceType", "Patient");
    patient.set("id", p.id);
    if (!p.recordNumber.empty() && !p.pseudonymised) {
        JsonValue ids = JsonValue::array();
        JsonValue id = JsonValue::object();
        id.set("use", "usual");
        id.set("system", "urn:armrehab:medical-record-number");
        id.set("value", p.recordNumber);
        ids.push(std::move(id));
        patient.set("identifier", std::move(ids));
    }
    if (!p.pseudonymised && (!p.familyName.empty() || !p.givenName.empty())) {
        JsonValue name = JsonValue::object();
        name.set("use", "official");
        if (!p.familyName.empty()) name.set("family", p.familyName);
        if (!p.givenName.empty()) {
            JsonValue given = JsonValue::array();
            given.push(p.givenName);
            name.set("given", std::move(given));
        }
        JsonValue names = JsonValue::array();
        names.push(std::move(name));
        patient.set("name", std::move(names));
    }
    if (p.sex == "female" || p.sex == "male" || p.sex == "other" || p.sex == "unknown") patient.set("gender", p.sex);
    if (!p.birthDate.empty()) patient.set("birthDate", p.pseudonymised ? p.birthDate.substr(0, 4) : p.birthDate);
    {
        JsonValue e = JsonValue::object();
        e.set("fullUrl", options.baseUrl + "/" + patientRef);
        e.set("resource", std::move(patient));
        entries.push(std::move(e));
    }

    std::size_t observations = 0;
    auto addObservation = [&](JsonValue obs) {
        const std::string id = obs.at("id").asString();
        JsonValue e = JsonValue::object();
        e.set("fullUrl", options.baseUrl + "/Observation/" + id);
        e.set("resource", std::move(obs));
        entries.push(std::move(e));
        ++observations;
    };

    for (const ExportSession& s : data.sessions) {
        requireId(s.id, "session id");
        for (const ExportTrial& t : s.trials) {
            const std::string stem = "rom-" + p.id.substr(0, 20) + "-s" + s.id.substr(0, 20) + "-t" +
                                     std::to_string(t.trialIndex);
            auto base = [&](const std::string& id) {
                JsonValue obs = JsonValue::object();
                obs.set("resourceType", "Observation");
                obs.set("id", id);
                obs.set("status", "final");
                obs.set("category", categoryExam());
                JsonValue subject = JsonValue::object();
                subject.set("reference", patientRef);
                obs.set("subject", std::move(subject));
                if (!s.startedAtUtc.empty()) obs.set("effectiveDateTime", s.startedAtUtc);
                return obs;
            };
            const std::string context = std::string(" (session ") + s.id + ", trial " + std::to_string(t.trialIndex) +
                                        (t.trunkRestraint ? ", trunk restrained" : ", trunk free") +
                                        (t.status == "aborted" ? ", aborted" : "") + ")";
            for (int j = 0; j < kArmDof; ++j) {
                const auto& rom = t.rom[static_cast<std::size_t>(j)];
                if (!rom) continue;
                const double offset = j == kElbowFlexion ? 90.0 : 0.0;  // clinical elbow angle
                const double minDeg = rom->minRad * kRadToDeg + offset;
                const double maxDeg = rom->maxRad * kRadToDeg + offset;
                JsonValue obs = base(stem + "-q" + std::to_string(j + 1));
                const JointText& jt = kJoints[j];
                obs.set("code", codeableConcept(coding(kArmRehabCodeSystem, jt.code, jt.display), jt.display));
                obs.set("valueQuantity", quantity(maxDeg - minDeg, "deg", 1));
                obs.set("extension", laterality(s.side));
                obs.set("bodySite", bodySite(j, s.side));
                obs.set("method", method());
                obs.set("note", [&] {
                    JsonValue notes = JsonValue::array();
                    JsonValue n = JsonValue::object();
                    n.set("text", std::string("Range over the trial") + context +
                                      "; joint angles of the Bertomeu-Motos 2015 arm model" +
                                      (j == kElbowFlexion ? ", elbow 0 deg = full extension" : ""));
                    notes.push(std::move(n));
                    return notes;
                }());
                JsonValue components = JsonValue::array();
                // The extreme reached in the positive and in the negative direction of the joint.
                for (const bool positive : {true, false}) {
                    double value = positive ? maxDeg - offset : -(minDeg - offset);
                    if (j == kElbowFlexion) value = positive ? maxDeg : minDeg;  // elbow: clinical angle either way
                    const std::string motion = positive ? jt.positive : jt.negative;
                    const std::string loinc = loincRomCode(j, positive, s.side);
                    const std::string display = std::string(kJointStems[j]) + " " + motion + " active range of motion";
                    JsonValue c = JsonValue::object();
                    if (!loinc.empty()) {
                        c.set("code", codeableConcept(coding(kLoincSystem, loinc, ""), display));
                    } else {
                        c.set("code", codeableConcept(coding(kArmRehabCodeSystem, std::string(kJointStems[j]) + "-" + motion +
                                                                              "-active",
                                                     display),
                                              display));
                    }
                    c.set("valueQuantity", quantity(value, "deg", 1));
                    components.push(std::move(c));
                }
                obs.set("component", std::move(components));
                addObservation(std::move(obs));
            }
            if (t.maxShoulderDisplacementM) {
                JsonValue obs = base(stem + "-shoulder-displacement");
                obs.set("code", codeableConcept(coding(kArmRehabCodeSystem, "max-shoulder-displacement",
                                               "Largest shoulder displacement from the reference position"),
                                        "Largest shoulder displacement (trunk compensation)"));
                obs.set("valueQuantity", quantity(*t.maxShoulderDisplacementM * 100.0, "cm", 1));
                JsonValue components = JsonValue::array();
                JsonValue c = JsonValue::object();
                c.set("code", codeableConcept(coding(kArmRehabCodeSystem, "compensation-events",
                                             "Trunk-compensation events in the trial")));
                c.set("valueInteger", static_cast<int>(t.compensationEvents.size()));
                components.push(std::move(c));
                obs.set("component", std::move(components));
                addObservation(std::move(obs));
            }
        }
    }
    bundle.set("entry", std::move(entries));
    return bundle;
}

std::size_t writeFhirBundle(const std::filesystem::path& file, const ExportDataset& data,
                            const FhirExportOptions& options) {
    const JsonValue bundle = buildFhirBundle(data, options);
    io::writeJsonFile(file, bundle, {1, -1});
    std::size_t n = 0;
    for (const auto& e : bundle.at("entry").asArray()) {
        n += e.at("resource").at("resourceType").asString() == "Observation" ? 1 : 0;
    }
    return n;
}

}  // namespace armrehab::core
