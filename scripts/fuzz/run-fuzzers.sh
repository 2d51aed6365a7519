#!/usr/bin/env bash
# Builds the libFuzzer targets of devices/ and of core's session file readers
# with clang (separate build dir, build/fuzz) and runs each for a bounded time
# on a copy of the committed corpus.
#   scripts/fuzz/run-fuzzers.sh [SECONDS_PER_TARGET]   (default 60)
# A crash, leak or invariant violation fails the script; the reproducer is kept in
# build/fuzz/artifacts/ and should be added to tests/devices/fuzz_corpus/<target>/
# once fixed, so that devices_tests replays it (FuzzCorpus.*).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
seconds="${1:-${ARMREHAB_FUZZ_SECONDS:-60}}"
out=build/fuzz
mkdir -p "$out/artifacts"
CXX="${CXX_FUZZ:-clang++}"
if ! command -v "$CXX" >/dev/null; then
  echo "run-fuzzers: $CXX not found (scripts/install-deps.sh --with-test-tools installs clang)" >&2
  exit 1
fi
flags=(-std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -I. -Itests/devices
       -I/usr/include/eigen3)
# fuzz_targets.cpp holds all entry points, so every target links the parsers of
# all of them: devices' protocols and core's readers (core/session/session_io.cpp
# needs core/io and arm_side for "left"/"right").
common=(devices/shimmer/shimmer_protocol.cpp devices/shimmer/shimmer_capture.cpp
        devices/shimmer/shimmer_capture_decoder.cpp devices/robot/robot_protocol.cpp
        core/io/csv_reader.cpp core/io/csv_writer.cpp core/io/json.cpp
        core/session/session_io.cpp core/kinematics/arm_side.cpp
        tests/devices/fuzz/fuzz_targets.cpp)
rc=0
for target in shimmer robot session; do
  bin="$out/fuzz_$target"
  echo "run-fuzzers: building $bin"
  "$CXX" "${flags[@]}" "tests/devices/fuzz/fuzz_${target}_main.cpp" "${common[@]}" -o "$bin"
  work="$out/corpus_$target"
  rm -rf "$work"
  mkdir -p "$work"
  cp tests/devices/fuzz_corpus/"$target"/* "$work"/
  echo "run-fuzzers: $target for ${seconds} s"
  set +e
  "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
         -artifact_prefix="$out/artifacts/${target}-" -print_final_stats=1 "$work" \
         >"$out/$target.log" 2>&1
  status=$?
  set -e
  tail -n 12 "$out/$target.log"
  if [[ $status -ne 0 ]]; then
    echo "run-fuzzers: $target FAILED (exit $status), see $out/$target.log and $out/artifacts/" >&2
    rc=1
  fi
done
exit $rc
