# Sourced by scripts/test.sh after a green ctest run: a skipped test fails CI.
# A skip must mean a missing dependency (no PostgreSQL server, no GL), and in
# CI every dependency is installed, so a skip there is a test that silently
# stopped testing (issue 12). ctest lists both kinds under "The following
# tests did not run:"; only "(Skipped)" fails — "(Disabled)" are the DISABLED_
# / by-hand measurements, which are meant not to run.
# Reads build/dev/ctest-last.log (written by scripts/test.sh).
log="${ARMREHAB_CTEST_LOG:-build/dev/ctest-last.log}"
if [[ ! -f "$log" ]]; then
  echo "post-skips: expected ctest's log at $log, got no such file" >&2
  exit 1
fi
skipped=$(awk '/The following tests did not run:/ {list = 1; next}
               list && /^[[:space:]]+[0-9]+ - .*\(Skipped\)[[:space:]]*$/ {print; next}
               list && !/^[[:space:]]+[0-9]+ - / {list = 0}' "$log")
if [[ -n "$skipped" ]]; then
  echo "post-skips: expected no skipped test, got:" >&2
  echo "$skipped" >&2
  echo "post-skips: install the missing dependency or fix the test; a skip is never green in CI." >&2
  exit 1
fi
echo "post-skips: no skipped test"
