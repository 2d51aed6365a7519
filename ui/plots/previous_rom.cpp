// SPDX-License-Identifier: GPL-3.0-or-later
#include "ui/plots/previous_rom.h"

#include "db/repository.h"
#include "db/results.h"

#include <algorithm>
#include <cstddef>

namespace armrehab::ui {

std::optional<PreviousSessionRom> previousSessionRom(db::Repository& repository, qint64 patientId,
                                                     std::optional<qint64> excludeSessionId) {
    std::array<std::vector<db::RomPoint>, core::kArmDof> history;
    // The newest session with results: latest start, then highest id.
    std::optional<qint64> newest;
    QDateTime newestStart;
    for (std::size_t j = 0; j < history.size(); ++j) {
        history[j] = repository.romHistory(patientId, db::kAllJoints[j]);
        for (const db::RomPoint& p : history[j]) {
            if (excludeSessionId && p.sessionId == *excludeSessionId) continue;
            if (!newest || p.startedAt > newestStart || (p.startedAt == newestStart && p.sessionId > *newest)) {
                newest = p.sessionId;
                newestStart = p.startedAt;
            }
        }
    }
    if (!newest) return std::nullopt;
    PreviousSessionRom previous;
    previous.startedAt = newestStart;
    for (std::size_t j = 0; j < history.size(); ++j) {
        for (const db::RomPoint& p : history[j]) {
            if (p.sessionId != *newest) continue;
            auto& range = previous.joints[j];
            if (!range) {
                range = JointRangeRad{p.minRad, p.maxRad};
            } else {
                range->minRad = std::min(range->minRad, p.minRad);
                range->maxRad = std::max(range->maxRad, p.maxRad);
            }
        }
    }
    return previous;
}

}  // namespace armrehab::ui
