#!/usr/bin/env bash
# A throw-away PostgreSQL 15 server for the store tests, in its own data
# directory, listening only on a unix socket in that directory, run as an
# unprivileged user (postgres refuses root: as root the server runs as the
# system user snowdem-test, created when missing).
#   pg_test_server.sh start DIR   initdb + start; DIR/url holds the test database's URL
#   pg_test_server.sh stop DIR    stop and remove DIR
#   pg_test_server.sh crash DIR   stop at once, as a crash (pg_ctl -m immediate: recovery at the next start)
#   pg_test_server.sh resume DIR  start again on the same data
# Without the server's binaries it exits 77 (skipped) unless CI=true, where
# every test must run: then it fails.
set -euo pipefail
action=$1
dir=$2
bin=${SNOWDEM_PG_BIN:-/usr/lib/postgresql/15/bin}
port=${SNOWDEM_PG_PORT:-5432}

as_owner() {
    if [ "$(id -u)" -eq 0 ]; then runuser -u snowdem-test -- "$@"; else "$@"; fi
}

# unix socket only; fsync off: safe against a crash of the server (its commits
# reach the kernel before they are acknowledged), not of the machine
start_server() {
    as_owner "$bin/pg_ctl" -D "$dir/data" -l "$dir/server.log" -w -t 60 \
        -o "-c listen_addresses='' -k $dir -p $port -c fsync=off -c full_page_writes=off -c max_connections=200" \
        start >/dev/null || { cat "$dir/server.log" >&2; exit 1; }
}

case "$action" in
start)
    if [ ! -x "$bin/initdb" ]; then
        echo "pg_test_server: no PostgreSQL server binaries in $bin (Debian: postgresql-15)" >&2
        [ "${CI:-}" = true ] && exit 1
        exit 77
    fi
    if [ "$(id -u)" -eq 0 ] && ! id snowdem-test >/dev/null 2>&1; then
        useradd --system --no-create-home --shell /usr/sbin/nologin snowdem-test
    fi
    # a server left by an interrupted run
    [ -f "$dir/data/postmaster.pid" ] && as_owner "$bin/pg_ctl" -D "$dir/data" -m immediate stop >/dev/null 2>&1 || true
    rm -rf "$dir"
    mkdir -p "$dir"
    [ "$(id -u)" -eq 0 ] && chown snowdem-test "$dir"
    as_owner "$bin/initdb" -D "$dir/data" -U snowdem -A trust -E UTF8 --locale=C.UTF-8 --no-sync >"$dir/initdb.log" 2>&1 ||
        { cat "$dir/initdb.log" >&2; exit 1; }
    start_server
    as_owner "$bin/createdb" -h "$dir" -p "$port" -U snowdem snowdem_test
    echo "postgresql://snowdem@/snowdem_test?host=$dir&port=$port" >"$dir/url"
    chmod a+r "$dir/url"
    echo "pg_test_server: started, $(cat "$dir/url")"
    ;;
crash)
    as_owner "$bin/pg_ctl" -D "$dir/data" -m immediate -w stop >/dev/null
    ;;
resume)
    start_server
    ;;
stop)
    if [ -f "$dir/data/postmaster.pid" ]; then as_owner "$bin/pg_ctl" -D "$dir/data" -m fast -w stop >/dev/null; fi
    rm -rf "$dir"
    echo "pg_test_server: stopped"
    ;;
*)
    echo "usage: $0 start|stop DIR" >&2
    exit 2
    ;;
esac
