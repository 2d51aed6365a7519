# shellcheck shell=bash
# Sourced (never run) by scripts/test.sh, scripts/stress.sh and
# scripts/sanitizers.sh: one copy of how the tests' services are started and
# stopped, so the three entry points cannot drift apart.
#
#   armrehab_on_exit "command"     run "command" when the sourcing script exits
#                                  (first registered, first run; a failing
#                                  clean-up never hides the script's own status)
#   armrehab_start_services NAME   source every scripts/test.d/pre-*.sh (they
#                                  start PostgreSQL, install the FHIR validator
#                                  and export where they are); NAME prefixes
#                                  the log lines
#   armrehab_run_post_hooks NAME   run every scripts/test.d/post-*.sh in a
#                                  subshell; returns the last failing hook's
#                                  status (0 when all passed)
#
# Expects the working directory to be the repository's root.

armrehab_cleanups=()
armrehab_on_exit() { armrehab_cleanups+=("$1"); }
armrehab_run_cleanups() {
  local c
  for c in "${armrehab_cleanups[@]}"; do eval "$c" || true; done
}
trap armrehab_run_cleanups EXIT

armrehab_start_services() {
  local who=$1 hook
  shopt -s nullglob
  for hook in scripts/test.d/pre-*.sh; do
    echo "$who: $hook"
    # shellcheck source=/dev/null
    source "$hook"
  done
}

armrehab_run_post_hooks() {
  local who=$1 hook hook_rc status=0
  shopt -s nullglob
  for hook in scripts/test.d/post-*.sh; do
    echo "$who: $hook"
    set +e
    ( source "$hook" )
    hook_rc=$?
    set -e
    if [[ $hook_rc -ne 0 ]]; then
      echo "$who: $hook failed (exit $hook_rc)"
      status=$hook_rc
    fi
  done
  return $status
}
