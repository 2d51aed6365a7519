# Sourced by scripts/test.sh after a green ctest run: bounded libFuzzer runs of
# the Shimmer3 packet parser and the robot link parser (~30 s each; override
# with ARMREHAB_FUZZ_SECONDS). Build dir: build/fuzz (separate from build/dev).
bash scripts/fuzz/run-fuzzers.sh "${ARMREHAB_FUZZ_SECONDS:-30}"
