# shellcheck shell=bash
# Sourced by scripts/test.sh before ctest: starts a throw-away PostgreSQL
# server for the database tests (db_tests run every engine-parameterised test
# against SQLite and against this server) and exports where it is:
#   ARMREHAB_TEST_PG_HOST, _PORT, _USER, _PASSWORD, _DB
#   ARMREHAB_TEST_PG_REQUIRED=1   (tests fail instead of skipping when the
#                                   server cannot be reached)
# The server lives in a private temporary folder, listens on 127.0.0.1 on a
# free port (and a private unix socket) and is stopped and deleted on exit
# through armrehab_on_exit. Idempotent: if the variables already point at a
# reachable server (a second source, or a developer's own server), nothing is
# started.
#
# Debian's initdb refuses to run as root, so as root the server runs as the
# `postgres` system user created by the postgresql package.

armrehab_pg_start() {
  local bindir
  bindir=$( (ls -d /usr/lib/postgresql/*/bin 2>/dev/null || true) | sort -V | tail -n 1)
  if [[ -z "$bindir" || ! -x "$bindir/initdb" ]]; then
    echo "pre-postgres: PostgreSQL server binaries not found (expected /usr/lib/postgresql/*/bin);" \
         "run scripts/install-deps.sh --with-test-tools" >&2
    return 1
  fi

  if [[ -n "${ARMREHAB_TEST_PG_HOST:-}" && -n "${ARMREHAB_TEST_PG_PORT:-}" ]] &&
     "$bindir/pg_isready" -q -h "$ARMREHAB_TEST_PG_HOST" -p "$ARMREHAB_TEST_PG_PORT"; then
    echo "pre-postgres: using the running server at $ARMREHAB_TEST_PG_HOST:$ARMREHAB_TEST_PG_PORT"
    export ARMREHAB_TEST_PG_REQUIRED=1
    return 0
  fi

  local as=()
  local owner
  owner=$(id -un)
  if [[ $(id -u) -eq 0 ]]; then
    if ! id postgres >/dev/null 2>&1; then
      echo "pre-postgres: running as root but there is no 'postgres' user to run the server" >&2
      return 1
    fi
    as=(runuser -u postgres --)
    owner=postgres
  fi

  local dir
  dir=$(mktemp -d "${TMPDIR:-/tmp}/armrehab-pg.XXXXXX")
  chmod 700 "$dir"
  mkdir -p "$dir/sock"
  if [[ $owner != "$(id -un)" ]]; then chown -R "$owner" "$dir"; fi

  # A free TCP port: nothing answers a connect on it.
  local port=""
  local p
  for p in $(seq 54329 54429); do
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; then
      port=$p
      break
    fi
  done
  if [[ -z "$port" ]]; then
    echo "pre-postgres: no free port in 54329..54429" >&2
    rm -rf "$dir"
    return 1
  fi

  local password
  password="armrehab-test-$(od -An -N8 -tx8 /dev/urandom | tr -d ' ')"

  if ! "${as[@]}" "$bindir/initdb" -D "$dir/data" -U postgres --encoding=UTF8 --locale=C.UTF-8 \
        --auth-local=trust --auth-host=scram-sha-256 >"$dir/initdb.log" 2>&1; then
    echo "pre-postgres: initdb failed:" >&2
    cat "$dir/initdb.log" >&2
    rm -rf "$dir"
    return 1
  fi
  # Throw-away server: durability settings off for speed (the tests check the
  # client's behaviour, not the server's fsync).
  if ! "${as[@]}" "$bindir/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w -t 60 \
        -o "-c listen_addresses=127.0.0.1 -p $port -k $dir/sock -c fsync=off -c synchronous_commit=off -c full_page_writes=off -c max_connections=60" \
        start >/dev/null; then
    echo "pre-postgres: the server did not start:" >&2
    cat "$dir/server.log" >&2
    rm -rf "$dir"
    return 1
  fi
  armrehab_on_exit "${as[*]} '$bindir/pg_ctl' -D '$dir/data' -m immediate stop >/dev/null 2>&1; rm -rf '$dir'"

  if ! "${as[@]}" "$bindir/psql" -q -v ON_ERROR_STOP=1 -h "$dir/sock" -p "$port" -U postgres -d postgres \
        -c "CREATE ROLE armrehab_test LOGIN PASSWORD '$password'" \
        -c "CREATE DATABASE armrehab_test OWNER armrehab_test ENCODING 'UTF8'" >/dev/null; then
    echo "pre-postgres: could not create the test role and database" >&2
    return 1
  fi

  export ARMREHAB_TEST_PG_HOST=127.0.0.1
  export ARMREHAB_TEST_PG_PORT=$port
  export ARMREHAB_TEST_PG_USER=armrehab_test
  export ARMREHAB_TEST_PG_PASSWORD=$password
  export ARMREHAB_TEST_PG_DB=armrehab_test
  export ARMREHAB_TEST_PG_REQUIRED=1
  echo "pre-postgres: PostgreSQL $("$bindir/postgres" --version | awk '{print $3}') on 127.0.0.1:$port (data in $dir)"
}

armrehab_pg_start
