// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A recorded session folder (../shared/spec/session-format.md) turned into
// export data: reconstructed offline (the same code as `armrehab-cli rom`)
// and analysed per trial — trials and movements from events.csv when the
// folder has it (trial_start … trial_end/trial_abort, target_shown →
// target_delivered), else one trial over the whole exercise with movements
// from the hand's path.
#include "core/analysis/movement_analysis.h"
#include "core/export/export_data.h"
#include "core/reconstruction/session_reconstructor.h"
#include "core/session/session_data.h"
#include "core/session/session_events.h"

#include <filesystem>
#include <optional>
#include <vector>

namespace armrehab::core {

/// The time series of a reconstruction: joint angles (NaN-free; invalid rows
/// flagged), joint centres and the two body sensors' orientations in r —
/// shoulder MARG R_r_m = R_r_s0 · R_m_s0ᵀ, upper-arm sensor
/// R_r_acc = R_r_s0 · R_s0_e(q) · R_e_acc (FK of Table 1; a left arm's
/// body-fixed part mirror-conjugated, conventions.md).
ExportSeries seriesFromReconstruction(const SessionMeta& meta, const ReconstructionResult& result);

/// Per-trial analysis of a reconstruction. With events, one ExportTrial per
/// trial index that has a trial_start (status "aborted" when it ended with
/// trial_abort); without, one trial (index 1) over the exercise.
std::vector<ExportTrial> trialsFromReconstruction(const SessionMeta& meta, const ReconstructionResult& result,
                                                  const std::optional<std::vector<SessionEvent>>& events,
                                                  const CompensationParams& compensation = {});

/// Reads, reconstructs and analyses `sessionDir`. `id` and `startedAtUtc` go
/// into the export as given.
/// @throws io::FileFormatError for a malformed file, std::invalid_argument
///         (naming the folder) when the session cannot be calibrated.
ExportSession exportSessionFromFolder(const std::filesystem::path& sessionDir, const std::string& id,
                                      const std::string& startedAtUtc, const ReconstructionParams& params = {},
                                      const CompensationParams& compensation = {});

}  // namespace armrehab::core
