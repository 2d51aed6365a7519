// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Mirrors a whole session between a left arm and its right-arm twin
// (docs/conventions.md, "Left arms"). An involution: mirroring twice gives
// the input back exactly. `side` is flipped.

#include "core/session/session_data.h"

namespace armrehab::core {

SessionData mirroredSession(const SessionData& session);

}  // namespace armrehab::core
