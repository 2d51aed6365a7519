#!/usr/bin/env bash
# Builds ArmRehab with the dev preset and runs every test headless:
# widget tests on Qt's offscreen platform, OpenGL/VTK tests on Xvfb
# (the whole ctest run is inside xvfb-run; each test selects its platform).
#   scripts/test.sh              build and run all tests
#   scripts/test.sh -R REGEX     pass extra arguments to ctest
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

scripts/install-deps.sh --with-test-tools
if [[ ! -f build/dev/CMakeCache.txt ]]; then
  cmake --preset dev >/dev/null
fi
start=$(date +%s)
cmake --build --preset dev
echo "test.sh: build took $(( $(date +%s) - start )) s"

# Services and extra builds the tests need (scripts/test.d/pre-*.sh: e.g. a
# local PostgreSQL server), and checks that run after ctest (post-*.sh: e.g.
# bounded fuzzing). Each pre- hook is sourced, so it can export variables and
# register clean-up with `armrehab_on_exit` (scripts/lib/test_services.sh).
source scripts/lib/test_services.sh
armrehab_start_services test.sh

export LIBGL_ALWAYS_SOFTWARE=1
start=$(date +%s)
set +e
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --preset dev -j2 "$@" 2>&1 | tee build/dev/ctest-last.log
rc=${PIPESTATUS[0]}
set -e
echo "test.sh: tests took $(( $(date +%s) - start )) s"

if [[ $rc -eq 0 && $# -eq 0 ]]; then
  armrehab_run_post_hooks test.sh || rc=$?
fi
# One closing line for whoever reads the log: ctest's own summary scrolls away
# under the hooks' output.
summary=$(grep -E "tests passed, [0-9]+ tests failed out of [0-9]+" build/dev/ctest-last.log | tail -n 1 || true)
if [[ -n "$summary" ]]; then
  failed=$(sed -E 's/.* ([0-9]+) tests failed out of ([0-9]+).*/\1/' <<<"$summary")
  total=$(sed -E 's/.* ([0-9]+) tests failed out of ([0-9]+).*/\2/' <<<"$summary")
  echo "ctest: $((total - failed)) passed, $failed failed"
fi
exit $rc
