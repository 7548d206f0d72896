#!/usr/bin/env bash
# Starts `snowdem serve` on its defaults (127.0.0.1:8080, ./snowdem.db), submits
# the paper's four-board study, shows progress until every run has finished,
# prints the side-by-side table and stops the server. Headless, no input.
#   scripts/demo-service.sh [BINARY] [STUDY.json]
# BINARY defaults to build/service/snowdem, STUDY to schema/examples/paper_study.json.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-build/service/snowdem}"
study="${2:-$here/schema/examples/paper_study.json}"
base="http://127.0.0.1:8080"
[ -x "$bin" ] || { echo "demo: no snowdem binary at $bin (build first, or pass its path)" >&2; exit 2; }
[ -r "$study" ] || { echo "demo: cannot read $study" >&2; exit 2; }
command -v curl >/dev/null || { echo "demo: curl is needed" >&2; exit 2; }

"$bin" serve --listen 127.0.0.1:8080 --db snowdem.db 2> snowdem-serve.log &
server=$!
stop_server() {
    kill -TERM "$server" 2>/dev/null || true
    wait "$server" 2>/dev/null || true
}
trap stop_server EXIT

for _ in $(seq 100); do
    curl -fs "$base/healthz" >/dev/null 2>&1 && break
    kill -0 "$server" 2>/dev/null || { echo "demo: the server did not start; see snowdem-serve.log" >&2; cat snowdem-serve.log >&2; exit 1; }
    sleep 0.1
done

echo "submitting $study to $base/v1/studies"
reply="$(curl -fsS -X POST "$base/v1/studies" -H 'Content-Type: application/json' --data-binary @"$study")"
study_id="$(printf '%s\n' "$reply" | sed -n 's/^  "id": \([0-9]*\),*$/\1/p' | head -n1)"
[ -n "$study_id" ] || { echo "demo: unexpected reply: $reply" >&2; exit 1; }
echo "study $study_id queued; polling $base/v1/studies/$study_id (the server log is snowdem-serve.log)"

while :; do
    view="$(curl -fsS -H 'Accept: text/plain' "$base/v1/studies/$study_id")"
    status="$(printf '%s\n' "$view" | head -n1 | sed -n "s/^study [0-9]* '.*': \([a-z]*\) .*/\1/p")"
    # "  run 1  straight  bed 1  running  42%" lines -> "12:00:00  straight running 42% | R15 queued 0% | ..."
    printf '%s\n' "$view" | awk -v now="$(date +%T)" '
        /^  run / { bed = ($5 > 0 ? "/bed" $5 : ""); line = line sep $3 bed " " $6 " " $7; sep = " | " }
        END { print now "  " line }'
    case "$status" in queued|running) sleep 5 ;; *) break ;; esac
done

echo
curl -fsS -H 'Accept: text/plain' "$base/v1/studies/$study_id"
echo
echo "JSON: curl $base/v1/studies/$study_id   runs: curl '$base/v1/runs?study_id=$study_id'"
[ "$status" = succeeded ]
