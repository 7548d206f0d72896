#!/usr/bin/env bash
# Bounded HTTP load on loopback (a benchmark, not a test): wrk for DURATION s at
# CONNECTIONS connections against GET /v1/runs/{id} and /v1/runs/{id}/timeseries
# of a finished run, while another job runs on the server's worker.
#   tests/bench/api_load.sh [BINARY] [DURATION_S] [CONNECTIONS]
# Prints requests/s, p50/p99 latency and errors (non-2xx and socket errors).
set -euo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
bin="${1:-build/service/snowdem}"
duration="${2:-30}"
connections="${3:-50}"
command -v wrk >/dev/null || { echo "api_load: wrk is needed (apt-get install wrk)" >&2; exit 2; }
work="$(mktemp -d)"
port=$(( 20000 + RANDOM % 20000 ))
base="http://127.0.0.1:$port"
"$bin" serve --listen "127.0.0.1:$port" --db "$work/load.db" --bed-cache "$work/beds" --workers 1 2> "$work/serve.log" &
server=$!
cleanup() { kill -TERM "$server" 2>/dev/null || true; wait "$server" 2>/dev/null || true; rm -rf "$work"; }
trap cleanup EXIT
for _ in $(seq 100); do curl -fs "$base/healthz" >/dev/null 2>&1 && break; sleep 0.1; done

tiny='"snow": {"particle_diameter_m": 0.03, "normal_stiffness_N_m": 1e4},
      "bed": {"length_m": 0.6, "width_m": 0.5, "layers": 1, "settle_max_time_s": 0.1},
      "run": {"duration_s": DURATION, "start_from_uphill_m": 0.3}'
# the quick bed of schema/examples/quick_study.json: a job of a minute or more on 2 cores
quick='"snow": {"particle_diameter_m": 0.03, "normal_stiffness_N_m": 1e4},
       "bed": {"length_m": 3.0, "width_m": 1.5, "layers": 3},
       "run": {"duration_s": DURATION}'
post_run() {  # NAME DURATION_S SCENARIO
    local scenario="${3/DURATION/$2}"
    curl -fsS -X POST "$base/v1/runs" -H 'Content-Type: application/json' \
        -d "{\"board\": {\"name\": \"$1\", \"sidecut_radius_m\": 10}, \"scenario\": {$scenario}}" |
        sed -n 's/^  "id": \([0-9]*\),*$/\1/p' | head -n1
}
status_of() { curl -fsS "$base/v1/runs/$1" | sed -n 's/^  "status": "\([a-z]*\)",*$/\1/p'; }

done_id="$(post_run finished 0.2 "$tiny")"
until [ "$(status_of "$done_id")" = succeeded ]; do
    case "$(status_of "$done_id")" in failed|cancelled) echo "api_load: seed run failed" >&2; exit 1 ;; esac
    sleep 0.5
done
busy_id="$(post_run busy 3.0 "$quick")"   # keeps the worker (and the CPUs) busy during the load
until [ "$(status_of "$busy_id")" = running ]; do sleep 0.2; done
rows="$(curl -fsS -H 'Accept: text/csv' "$base/v1/runs/$done_id/timeseries" | wc -l)"
echo "load: $duration s, $connections connections, GET /v1/runs/$done_id and its timeseries ($((rows - 1)) rows), run $busy_id running"

cat > "$work/mix.lua" <<LUA
local paths = {"/v1/runs/$done_id", "/v1/runs/$done_id/timeseries"}
local n = 0
request = function()
  n = n + 1
  return wrk.format("GET", paths[(n % 2) + 1])
end
done = function(summary, latency, requests)
  local e = summary.errors
  io.write(string.format("requests/s: %.1f\n", summary.requests / (summary.duration / 1e6)))
  io.write(string.format("latency p50: %.2f ms  p99: %.2f ms  max: %.2f ms\n",
    latency:percentile(50) / 1000, latency:percentile(99) / 1000, latency.max / 1000))
  io.write(string.format("requests: %d  errors: non-2xx %d, connect %d, read %d, write %d, timeout %d\n",
    summary.requests, e.status, e.connect, e.read, e.write, e.timeout))
end
LUA
wrk -t2 -c"$connections" -d"${duration}s" --timeout 10s -s "$work/mix.lua" "$base" | sed -n '/^requests\/s/,$p'
echo "busy run $busy_id after the load: $(status_of "$busy_id")"
curl -s -o /dev/null -X POST "$base/v1/runs/$busy_id:cancel" || true
