// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: core's session file readers (strict CSV, JSON, meta.json and
// the three streams; built by scripts/test.d/post-fuzz.sh).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return armrehab::devices::fuzz::sessionReadersOne(data, size);
}
