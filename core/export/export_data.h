// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the research exports write (docs/exports.md), independent of where it
// came from: a session folder reconstructed now (exportFromSession) or the
// clinic database (the ui layer fills these from db::Repository). STL and
// Eigen only. Units as in docs/conventions.md: seconds, radians, metres; the
// writers convert (degrees, millimetres) and say so in their headers.
#include "core/analysis/movement_analysis.h"
#include "core/kinematics/arm_model.h"
#include "core/kinematics/arm_side.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace armrehab::core {

/// The patient as an export names them. Empty fields are left out.
struct ExportPatient {
    std::string id;            ///< stable id in the export (FHIR Patient.id): [A-Za-z0-9-.]{1,64}
    std::string recordNumber;  ///< the clinic's record number (FHIR identifier); empty when pseudonymised
    std::string familyName;    ///< UTF-8
    std::string givenName;     ///< UTF-8
    std::string birthDate;     ///< "YYYY-MM-DD", "YYYY" (pseudonymised) or empty
    std::string sex;           ///< female, male, other, unknown
    bool pseudonymised = false;
};

/// Whole-trial or per-movement ROM of one joint (radians, joint angles of
/// Table 1, conventions.md). Missing: the joint was never observed.
using ExportRom = std::array<std::optional<JointRange>, kArmDof>;

struct ExportMovement {
    int index = 0;                    ///< 0-based within the trial
    std::optional<double> startS;     ///< session clock, s
    std::optional<double> endS;
    std::optional<int> target;        ///< roulette target, 0-based
    std::optional<double> maxShoulderDisplacementM;
    ExportRom rom;
    /// Compensation in this movement: "", "caution" or "alert".
    std::string compensation;
};

struct ExportCompensationEvent {
    double startS = 0.0;
    double endS = 0.0;
    double peakDisplacementM = 0.0;
    std::optional<int> movement;  ///< 0-based movement index
    std::string level;            ///< "caution", "alert" or "" (unknown, e.g. from the database)
};

struct ExportTrial {
    int trialIndex = 1;  ///< 1-based, as events.csv
    bool trunkRestraint = false;
    std::string status = "complete";  ///< complete | aborted
    std::optional<double> startS;     ///< session clock, s (first and last sample or event)
    std::optional<double> endS;
    int movementsDetected = 0;
    std::optional<double> maxShoulderDisplacementM;
    ExportRom rom;
    std::vector<ExportMovement> movements;
    std::vector<ExportCompensationEvent> compensationEvents;
    std::optional<std::size_t> validSamples;  ///< when known (a reconstruction)
    std::optional<std::size_t> totalSamples;
};

/// The reconstructed time series of a session, as the OpenSim files need it.
/// One row per reconstructed (robot) sample; invalid rows (a sensor missing
/// longer than the gap limit) have valid = false and their values are not used.
struct ExportSeries {
    struct Row {
        double tS = 0.0;
        bool valid = true;
        JointVector qRad = JointVector::Zero();
        Eigen::Vector3d p_shoulder_r = Eigen::Vector3d::Zero();  ///< m, robot frame
        Eigen::Vector3d p_elbow_r = Eigen::Vector3d::Zero();
        Eigen::Vector3d p_wrist_r = Eigen::Vector3d::Zero();
        Eigen::Quaterniond q_r_marg = Eigen::Quaterniond::Identity();     ///< shoulder MARG in r
        Eigen::Quaterniond q_r_armAcc = Eigen::Quaterniond::Identity();   ///< upper-arm sensor in r
    };
    std::vector<Row> rows;
    /// The reference pose (calibration): shoulder frame in r and the sensors'
    /// orientations there (the one-row OpenSense calibration file).
    Eigen::Matrix3d R_r_s0_ref = Eigen::Matrix3d::Identity();
    Eigen::Quaterniond q_r_marg_ref = Eigen::Quaterniond::Identity();
    Eigen::Quaterniond q_r_armAcc_ref = Eigen::Quaterniond::Identity();
    double referenceTimeS = 0.0;  ///< middle of the reference pose
    /// Robot sampling rate, Hz (median interval of the rows).
    double dataRateHz = 0.0;
};

struct ExportSession {
    std::string id;            ///< stable id in the export ([A-Za-z0-9-.], e.g. "12" or "S1")
    std::string startedAtUtc;  ///< ISO 8601 with Z, e.g. "2026-12-16T09:30:00Z"; empty if unknown
    ArmSide side = ArmSide::Right;
    std::vector<ExportTrial> trials;
    std::optional<ExportSeries> series;  ///< only when reconstructed from a recording
};

/// Everything one export call writes: a patient and their sessions (oldest first).
struct ExportDataset {
    ExportPatient patient;
    std::vector<ExportSession> sessions;
};

}  // namespace armrehab::core
