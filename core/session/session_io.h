// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Reading and writing session folders in the contract format
// (../shared/spec/session-format.md; details in docs/session-io.md).
//
// Reading is strict: every problem throws io::FileFormatError whose message
// names the file (path as given + file name), the line (and for JSON the
// column) and the problem. Extra CSV columns and extra JSON keys are ignored;
// `exercise` is optional.

#include "core/io/csv_reader.h"
#include "core/io/json.h"
#include "core/session/session_data.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace armrehab::core {

/// Tolerances of the meta.json checks.
struct MetaTolerances {
    /// max |RᵀR − I| entry and |det R − 1| accepted for a rotation (JSON files
    /// written with 6 decimals are ~1e-6 off).
    double rotation = 1e-4;
    /// max |bottom row of T − (0 0 0 1)| accepted for a rigid transform.
    double transformRow = 1e-9;
};

/// Plausible segment lengths (m); outside is an error ("expected … in (a, b) m").
inline constexpr double kMinUpperArmLengthM = 0.15;
inline constexpr double kMaxUpperArmLengthM = 0.60;
inline constexpr double kMinForearmLengthM = 0.12;
inline constexpr double kMaxForearmLengthM = 0.50;
/// Robot quaternions whose norm differs from 1 by more than this are errors;
/// others are normalised.
inline constexpr double kQuaternionNormTolerance = 1e-2;

/// Parses and validates a parsed meta.json document.
/// Checks: format "armrehab-session" and version 1 when present; lengths in
/// the plausible ranges; side "right"/"left"; R_e_acc, marg_dock.R_r_m,
/// reference_pose.R_r_s0 rotations; T_ee_w rigid; each interval
/// t_start < t_end; marg_dock ends no later than reference_pose starts; the
/// exercise (if any) starts no earlier than the reference pose ends.
/// @throws io::FileFormatError at the offending value's position.
SessionMeta parseSessionMeta(const io::JsonValue& doc, const MetaTolerances& tolerances = {});
/// Reads and validates `file` (meta.json).
SessionMeta readSessionMeta(const std::filesystem::path& file, const MetaTolerances& tolerances = {});
/// The meta.json document of the contract (keys in the contract's order,
/// numbers exact). An exercise other than "roulette" gets only the geometry
/// fields that differ from their zero defaults, so what parseSessionMeta
/// returns is written to a document that it reads back.
io::JsonValue sessionMetaToJson(const SessionMeta& meta);

/// robot.csv: t,px,py,pz,qw,qx,qy,qz (strictly increasing t, ≥ 1 row,
/// quaternion norm within kQuaternionNormTolerance of 1, then normalised).
std::vector<RobotSample> readRobotCsv(const std::filesystem::path& file);
/// arm_acc.csv: t,ax,ay,az.
std::vector<AccSample> readArmAccCsv(const std::filesystem::path& file);
/// shoulder_marg.csv: t,ax,ay,az,gx,gy,gz,mx,my,mz.
std::vector<MargSample> readShoulderMargCsv(const std::filesystem::path& file);

// The same three readers on text already in memory (the file readers call
// them; the fuzzers and replay tools have no file). `fileName` is used in
// messages only. All values are finite; checks and errors as above.
/// robot.csv text. @throws io::FileFormatError naming `fileName`.
std::vector<RobotSample> parseRobotCsv(std::string_view text, const std::string& fileName);
/// arm_acc.csv text. @throws io::FileFormatError naming `fileName`.
std::vector<AccSample> parseArmAccCsv(std::string_view text, const std::string& fileName);
/// shoulder_marg.csv text. @throws io::FileFormatError naming `fileName`.
std::vector<MargSample> parseShoulderMargCsv(std::string_view text, const std::string& fileName);

// Streaming readers of the three streams, row by row in constant memory (an
// hour-long session need not be held whole): the same columns, checks and
// messages as the read*Csv functions above (≥ 1 row, strictly increasing t,
// robot quaternions normalised). next() returns false at the end of the file.
/// robot.csv, row by row. @throws io::FileFormatError (constructor and next()).
class RobotCsvStream {
public:
    explicit RobotCsvStream(const std::filesystem::path& file);
    bool next(RobotSample& out);

private:
    io::CsvRowReader m_reader;
};
/// arm_acc.csv, row by row. @throws io::FileFormatError.
class ArmAccCsvStream {
public:
    explicit ArmAccCsvStream(const std::filesystem::path& file);
    bool next(AccSample& out);

private:
    io::CsvRowReader m_reader;
};
/// shoulder_marg.csv, row by row. @throws io::FileFormatError.
class ShoulderMargCsvStream {
public:
    explicit ShoulderMargCsvStream(const std::filesystem::path& file);
    bool next(MargSample& out);

private:
    io::CsvRowReader m_reader;
};

/// Reads SESSION_DIR/{meta.json,robot.csv,arm_acc.csv,shoulder_marg.csv}.
/// @throws io::FileFormatError (a missing folder or file included).
SessionData readSession(const std::filesystem::path& dir, const MetaTolerances& tolerances = {});

struct SessionWriteOptions {
    /// Significant digits of CSV numbers; negative: exact round trip. Ten
    /// digits keep time to 0.1 µs up to 1000 s and are far below sensor noise.
    int significantDigits = 10;
};

/// Writes the four files into `dir` (created if needed; existing files are
/// replaced). Meta is validated first (std::invalid_argument on violations),
/// streams must be strictly increasing in t (std::invalid_argument).
/// @throws std::runtime_error naming the file on a write failure.
void writeSession(const std::filesystem::path& dir, const SessionData& session,
                  const SessionWriteOptions& options = {});

}  // namespace armrehab::core
