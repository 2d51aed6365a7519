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
/// Session file readers of core (../shared/spec/session-format.md). The first
/// byte selects the reader that gets the rest: `selector % 8` is 0 meta.json
/// (parseJson + parseSessionMeta), 1 robot.csv, 2 arm_acc.csv,
/// 3 shoulder_marg.csv, 4 generic CSV (all header columns), 5 generic JSON,
/// 6 generic CSV (columns t, a (NaN allowed), b), 7 generic JSON with
/// maxDepth = selector / 8. For the generic CSV readers bit 3 of the selector
/// turns the strictly-increasing "t" check off and bit 4 asks for >= 1 row, so
/// the ASCII digits '0'..'7' select the readers with the check on.
int sessionReadersOne(const std::uint8_t* data, std::size_t size);

}  // namespace armrehab::devices::fuzz
