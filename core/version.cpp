// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/version.h"

namespace armrehab::core {

const char* versionString() noexcept { return ARMREHAB_VERSION_STRING; }

}  // namespace armrehab::core
