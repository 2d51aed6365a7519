#!/usr/bin/env bash
# The whole ctest suite several times in a row with every core kept busy by a
# competing process: the suite must not depend on the machine's load (#12).
# Builds the dev preset, starts the services the tests need (the same
# scripts/test.d/pre-*.sh hooks as scripts/test.sh), then, while one busy loop
# per core runs at the same priority as the tests, runs `ctest -j2` RUNS times.
#
#   scripts/stress.sh                 10 runs, one busy loop per core
#   RUNS=3 scripts/stress.sh          fewer runs
#   HOGS=4 scripts/stress.sh          more competing processes
#   scripts/stress.sh -R REGEX        extra arguments go to ctest
#
# The result: build/dev/stress/run-N.log per run, and build/dev/stress/summary.txt
# with one line per run (passed, failed, the failed tests, wall time, load)
# and a closing line. Exit 0 only when every run passed without a skip.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
runs=${RUNS:-10}
hogs=${HOGS:-$(nproc)}

if [[ ! -f build/dev/CMakeCache.txt ]]; then
  cmake --preset dev >/dev/null
fi
cmake --build --preset dev

source scripts/lib/test_services.sh
armrehab_start_services stress.sh

# The busy loops stop first on exit (registered after the services, but the
# services' clean-up does not need the cores).
hog_pids=()
stop_hogs() { for p in "${hog_pids[@]}"; do kill "$p" 2>/dev/null || true; done; }
armrehab_cleanups=("stop_hogs" "${armrehab_cleanups[@]}")
for ((i = 0; i < hogs; ++i)); do
  ( while :; do :; done ) &
  hog_pids+=("$!")
done
echo "stress.sh: $hogs busy loops running (pids ${hog_pids[*]})"

export LIBGL_ALWAYS_SOFTWARE=1
out=build/dev/stress
mkdir -p "$out"
summary=$out/summary.txt
: >"$summary"
failedRuns=0
for ((run = 1; run <= runs; ++run)); do
  log=$out/run-$run.log
  start=$(date +%s)
  set +e
  xvfb-run -a -s "-screen 0 1280x1024x24" ctest --preset dev -j2 "$@" >"$log" 2>&1
  rc=$?
  set -e
  wall=$(( $(date +%s) - start ))
  line=$(grep -E "tests passed, [0-9]+ tests failed out of [0-9]+" "$log" | tail -n 1 || true)
  # Skipped tests (a missing dependency is never green), by test.sh's own
  # check; disabled ones (DISABLED_ figures printed by hand) are not skips.
  skips=0
  if ! ARMREHAB_CTEST_LOG=$log bash scripts/test.d/post-skips.sh >/dev/null 2>&1; then skips=1; fi
  failed=$(sed -n '/The following tests FAILED/,$p' "$log" | grep -E '^\s+[0-9]+ - ' | sed -E 's/^\s+[0-9]+ - //' | tr '\n' ';' || true)
  load=$(cut -d' ' -f1-3 /proc/loadavg)
  if [[ $rc -ne 0 || $skips -gt 0 ]]; then failedRuns=$((failedRuns + 1)); fi
  echo "run $run: rc=$rc, ${line:-no ctest summary}, skipped: $( ((skips)) && echo yes || echo none), ${wall} s, load $load${failed:+, failed: $failed}" | tee -a "$summary"
done
echo "stress.sh: $((runs - failedRuns)) of $runs runs passed with $hogs busy loops" | tee -a "$summary"
[[ $failedRuns -eq 0 ]]
