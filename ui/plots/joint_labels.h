// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The clinical names of the model's joints q1..q5 (docs/conventions.md,
// Table 1), as a therapist reads them on the live plots and summaries.

#include <QString>

namespace armrehab::ui {

/// Translated name of joint `jointIndex` (0-based: 0 = q1 shoulder abduction,
/// 1 = q2 shoulder flexion, 2 = q3 shoulder rotation, 3 = q4 elbow flexion,
/// 4 = q5 forearm pronation). Out of range: "q<n>".
QString jointDisplayName(int jointIndex);

}  // namespace armrehab::ui
