// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Fuzz entry points shared by the libFuzzer executables (scripts/test.d/post-fuzz.sh)
// and the corpus regression tests of devices_tests. Each checks invariants and
// calls std::abort() when one breaks, so a violation is a crash for both.

#include <cstddef>
#include <cstdint>

namespace armrehab::devices::fuzz {

/// Shimmer3 stream decoder, inquiry/calibration/capture parsers.
int shimmerParserOne(const std::uint8_t* data, std::size_t size);
/// Robot link datagram parser and serialiser round trip.
int robotParserOne(const std::uint8_t* data, std::size_t size);

}  // namespace armrehab::devices::fuzz
