#!/usr/bin/env bash
# Builds ArmRehab (release preset, binaries in build/bin/) and launches it.
#   scripts/run.sh               build if needed, then launch the application
#   scripts/run.sh --no-launch   build only
#   scripts/run.sh -- ARGS...    pass ARGS to armrehab (e.g. -- --platform offscreen)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

launch=1
args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --no-launch) launch=0; shift ;;
    --) shift; args+=("$@"); break ;;
    *) args+=("$1"); shift ;;
  esac
done

scripts/install-deps.sh
if [[ ! -f build/release/CMakeCache.txt ]]; then
  cmake --preset release >/dev/null
fi
cmake --build --preset release
if [[ $launch -eq 1 ]]; then
  exec build/bin/armrehab "${args[@]}"
fi
