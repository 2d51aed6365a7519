// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Analysis results of one trial as the database stores them, and the reader
// of the JSON printed by `armrehab-cli rom` (shared/spec/session-format.md,
// "Reconstruction output"). Repository::storeTrialResults() is the one entry
// point that writes results, so core's analysis can later feed it directly.

#include <QByteArray>
#include <QString>

#include <optional>
#include <vector>

namespace armrehab::db {

/// The five joints of the arm model (docs/conventions.md, Table 1): q1..q5.
enum class Joint { ShoulderAbduction, ShoulderFlexion, ShoulderRotation, ElbowFlexion, ForearmPronation };

inline constexpr Joint kAllJoints[] = {Joint::ShoulderAbduction, Joint::ShoulderFlexion, Joint::ShoulderRotation,
                                       Joint::ElbowFlexion, Joint::ForearmPronation};

/// Stored name: shoulder_abduction, shoulder_flexion, shoulder_rotation, elbow_flexion, forearm_pronation.
QString jointName(Joint joint);
/// Accepts the stored name or the model name q1..q5.
/// @return empty for anything else.
std::optional<Joint> jointFromName(const QString& name);

/// Range of motion of one joint, radians (joint angles as in conventions.md).
struct JointRange {
    Joint joint = Joint::ShoulderAbduction;
    double minRad = 0.0;
    double maxRad = 0.0;
    double rangeRad = 0.0;  ///< maxRad - minRad, ≥ 0
};

struct MovementResult {
    int index = 0;  ///< 0-based order within the trial
    std::optional<double> tStartS;
    std::optional<double> tEndS;
    std::optional<int> targetIndex;
    std::optional<double> maxShoulderDisplacementM;
    std::vector<JointRange> rom;  ///< may be empty
};

struct CompensationEvent {
    double tStartS = 0.0;  ///< session clock, s
    double tEndS = 0.0;
    double peakDisplacementM = 0.0;  ///< shoulder displacement from its reference position, m
    std::optional<int> movementIndex;
};

struct TrialResults {
    std::vector<JointRange> rom;  ///< over the whole trial, one per joint
    int movementsDetected = 0;
    std::optional<double> maxShoulderDisplacementM;
    std::vector<MovementResult> movements;
    std::vector<CompensationEvent> compensationEvents;
    QString source;  ///< where the results came from, e.g. "rom.json"
};

/// Reads the JSON of `armrehab-cli rom` ("format": "armrehab-rom"; extra
/// keys are ignored):
/// ```
/// { "joints": { "q1": {"min": r, "max": r, "range": r}, ... },   (null min/max: joint not observed)
///   "movements": 24,
///   "max_shoulder_displacement": m,
///   "compensation_events": [ {"start": s, "end": s, "peak_displacement": m, "movement": 1-based} ],
///   "per_movement": [ {"index": 1-based, "start": s, "end": s, "joints": {...},
///                      "max_shoulder_displacement": m} ] }
/// ```
/// Also accepted: joints as an array of {"joint": "q1"|"shoulder_abduction", ...},
/// "_rad"/"_m" suffixed keys, "movements" as the per-movement array.
/// @throws DatabaseError naming `fileName`, the JSON path and the problem
///   (e.g. "rom.json: joints.q2.max: expected a number, got a string").
TrialResults parseRomJson(const QByteArray& json, const QString& fileName);

/// Checks ranges and finiteness. @throws DatabaseError naming `context`.
void validateTrialResults(const TrialResults& results, const QString& context);

}  // namespace armrehab::db
