// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The patient's previous session's ROM per joint, from the clinic database,
// for the live ROM chart.

#include "ui/plots/live_plot_model.h"

#include <QtGlobal>

#include <optional>

namespace armrehab::db {
class Repository;
}

namespace armrehab::ui {

/// The most recent session of `patientId` with stored trial results, other
/// than `excludeSessionId` (the session running now, already registered).
/// Per joint, the union of that session's trials (smallest min, largest max):
/// the range the patient reached in that session. Empty when the patient has
/// no earlier session with results (a first session).
/// @throws db::DatabaseError / NotFoundError from the repository.
std::optional<PreviousSessionRom> previousSessionRom(db::Repository& repository, qint64 patientId,
                                                     std::optional<qint64> excludeSessionId = std::nullopt);

}  // namespace armrehab::ui
