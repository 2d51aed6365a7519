// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/kinematics/arm_side.h"

namespace armrehab::core {

std::string_view toString(ArmSide side) noexcept { return side == ArmSide::Left ? "left" : "right"; }

std::optional<ArmSide> armSideFromString(std::string_view text) noexcept {
    if (text == "right") return ArmSide::Right;
    if (text == "left") return ArmSide::Left;
    return std::nullopt;
}

}  // namespace armrehab::core
