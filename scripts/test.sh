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

export LIBGL_ALWAYS_SOFTWARE=1
start=$(date +%s)
set +e
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --preset dev -j2 "$@"
rc=$?
set -e
echo "test.sh: tests took $(( $(date +%s) - start )) s"
exit $rc
