// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// HL7 FHIR R4 Bundle (type "collection") of a patient's ROM results:
//  - one Patient (identifier = record number, name, gender, birthDate; when
//    pseudonymised only the pseudonym id, gender and birth year);
//  - per trial and joint one Observation (status final, category exam,
//    effectiveDateTime = session start): code = the arc (max − min) of the
//    joint in the trial under an ArmRehab code, valueQuantity in UCUM "deg",
//    components with the extremes — under their LOINC active-ROM code where
//    one exists (shoulder flexion 41389-8, extension 41385-6, abduction
//    41381-5, internal rotation 41391-4, external rotation 41387-2, right
//    elbow flexion 41355-9; docs/exports.md) and an ArmRehab code otherwise;
//    bodySite SNOMED CT with laterality;
//  - per trial one Observation of the largest shoulder displacement (UCUM
//    "cm") with the number of compensation events.
// Every Observation's subject is a reference to the Patient ("Patient/<id>",
// resolved against the entries' fullUrl base).
#include "core/export/export_data.h"
#include "core/io/json.h"

#include <filesystem>
#include <string>

namespace armrehab::core {

struct FhirExportOptions {
    /// Base of the entries' fullUrl ("<base>/Patient/<id>"). RFC 2606's
    /// reserved .invalid domain: the bundle is not served from anywhere.
    std::string baseUrl = "https://armrehab.invalid/fhir";
    /// The Bundle's timestamp (ISO 8601 with zone); empty: left out.
    std::string timestampUtc;
};

/// The code system of ArmRehab's own codes (joint arcs and extremes without a LOINC code).
inline constexpr const char* kArmRehabCodeSystem = "https://armrehab.invalid/fhir/CodeSystem/arm-kinematics";
inline constexpr const char* kLoincSystem = "http://loinc.org";
inline constexpr const char* kUcumSystem = "http://unitsofmeasure.org";
inline constexpr const char* kSnomedSystem = "http://snomed.info/sct";

/// The LOINC active-ROM code of a joint's extreme, or "" when none exists.
/// `joint` 0..4 = q1..q5, `positive` the extreme of q > 0 (abduction,
/// flexion, external rotation, elbow flexion, supination), else q < 0.
std::string loincRomCode(int joint, bool positive, ArmSide side);

/// @throws std::invalid_argument when the patient id or a session id is not
///         a valid FHIR id ([A-Za-z0-9-.]{1,64}), naming it.
io::JsonValue buildFhirBundle(const ExportDataset& data, const FhirExportOptions& options = {});

/// Writes the bundle as UTF-8 JSON. @return the number of Observations.
std::size_t writeFhirBundle(const std::filesystem::path& file, const ExportDataset& data,
                            const FhirExportOptions& options = {});

}  // namespace armrehab::core
