#!/usr/bin/env bash
# Long soak of the live path (issue 11): a session of SOAK_S emulated seconds
# (default 7200 = two hours) from the Shimmer3 emulators and the robot simulator
# at an accelerated, load-independent clock, through DeviceManager →
# LiveDeviceSource → SessionRecording, then read back and reconstructed.
# Prints rows vs. what the emulators delivered and dropped, resident memory after
# warm-up / max / end, and the joint RMSE against the virtual patient's truth.
#
# usage: scripts/soak.sh [BUILD_DIR] [SOAK_S]      (BUILD_DIR default build/dev)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build/dev}"
seconds="${2:-7200}"
bin="$build/bin/devices_tests"
if [[ ! -x "$bin" ]]; then
  echo "soak.sh: $bin not found; build it first: cmake --build $build --target devices_tests" >&2
  exit 2
fi
echo "soak: $seconds emulated seconds ($bin)"
ARMREHAB_SOAK_S="$seconds" QT_QPA_PLATFORM=offscreen \
  "$bin" --gtest_also_run_disabled_tests --gtest_filter='Soak.DISABLED_Long' 2>&1 | grep -v '^\[ *\(RUN\|OK\) *\]'
