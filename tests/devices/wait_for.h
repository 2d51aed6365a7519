// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The shared helper lives in tests/common/wait_for.h (used by the CLI and UI
// tests too); this header keeps the devices tests' includes working.
#include "../common/wait_for.h"
