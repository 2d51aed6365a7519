#!/usr/bin/env bash
# ASan + UBSan over every test: configures and builds the `asan` preset
# (build/asan) and runs the whole ctest suite inside xvfb-run, so the widget
# tests (offscreen) and the OpenGL/VTK tests (Mesa llvmpipe on Xvfb) run
# instrumented too. Slow (a full second build, instrumented tests): run it by
# hand, it is not part of CI.
#
#   scripts/sanitizers.sh               configure, build, run everything
#   scripts/sanitizers.sh -R REGEX      extra arguments go to ctest
#   JOBS=1 scripts/sanitizers.sh        fewer parallel jobs (default 2)
#   LEAKS=1 scripts/sanitizers.sh       also LeakSanitizer (Mesa, fontconfig and
#                                       Qt's plugin loader report their own
#                                       one-off allocations; off by default)
#
# The result: build/asan/sanitizers-last.log, and a closing line with the
# counts and the sanitizer reports found (by kind).
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=${JOBS:-2}

cmake --preset asan
cmake --build --preset asan -j"$jobs"

# The services the tests need, as scripts/test.sh starts them (a throw-away
# PostgreSQL server: the database code runs instrumented on both engines).
source scripts/lib/test_services.sh
armrehab_start_services sanitizers.sh

# The same settings as the asan test preset (CMakePresets.json), but ctest is
# run on the folder so that LEAKS=1 can change them.
export LIBGL_ALWAYS_SOFTWARE=1
export ASAN_OPTIONS="detect_leaks=${LEAKS:-0}:detect_odr_violation=0:strict_string_checks=1:check_initialization_order=1:suppressions=$PWD/scripts/asan.supp"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
# Instrumented code runs 10-50x slower: the tests' hang detectors (tests/common/wait_for.h) wait longer.
export ARMREHAB_TEST_TIMEOUT_SCALE=${ARMREHAB_TEST_TIMEOUT_SCALE:-10}
# QtTest's own per-function watchdog (300 s by default): the virtual patient's
# simulation alone took 444 s in ui.main_window_offscreen under ASan.
export QTEST_FUNCTION_TIMEOUT=${QTEST_FUNCTION_TIMEOUT:-3600000}
log=build/asan/sanitizers-last.log
status=0
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --test-dir build/asan --output-on-failure --no-tests=error --timeout 1800 -j"$jobs" "$@" 2>&1 | tee "$log" || status=$?

asan=$(grep -c "ERROR: AddressSanitizer" "$log" || true)
ubsan=$(grep -c "runtime error:" "$log" || true)
lsan=$(grep -c "ERROR: LeakSanitizer" "$log" || true)
summary=$(grep -E "tests passed, [0-9]+ tests failed out of [0-9]+" "$log" | tail -n 1 || true)
echo "sanitizers: ${summary:-no ctest summary}; AddressSanitizer reports: $asan, UBSan runtime errors: $ubsan, leak reports: $lsan"
if (( asan + ubsan + lsan > 0 )); then
  echo "first reports:"
  grep -n -E "ERROR: (Address|Leak)Sanitizer|runtime error:" "$log" | head -n 20
  exit 1
fi
exit "$status"
