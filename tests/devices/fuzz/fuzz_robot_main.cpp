// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: robot link datagram parser (built by scripts/test.d/post-fuzz.sh).
#include "fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return armrehab::devices::fuzz::robotParserOne(data, size);
}
