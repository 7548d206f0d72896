#!/usr/bin/env bash
# Bounded mixed load on loopback (a benchmark, not a test; stops by itself):
# wrk for DURATION s at CONNECTIONS connections sending submissions (POST
# /v1/runs; the queue bound answers 429 once full: intended), status polls,
# listings, result downloads (timeseries JSON and CSV, averages) and frame
# routes, while two `snowdem worker` processes run the submitted jobs.
#   tests/bench/load_mixed.sh [BINARY] [DURATION_S] [CONNECTIONS]   (default build/service/snowdem 60 50)
# Prints requests/s, p50/p99 latency, errors by kind (must be 0 apart from 429),
# jobs completed during the load, and the server's RSS before and after.
set -euo pipefail
here="$(cd "$(dirname "$0")/../.." && pwd)"
bin="$(realpath "${1:-$here/build/service/snowdem}")"
duration="${2:-60}"
connections="${3:-50}"
max_queued="${MAX_QUEUED:-20}"
command -v wrk >/dev/null || { echo "load_mixed: wrk is needed (apt-get install wrk)" >&2; exit 2; }
work="$(mktemp -d /tmp/snowdem-load-XXXXXX)"
port=$(( 20000 + RANDOM % 20000 ))
base="http://127.0.0.1:$port"
pids=()
cleanup() {
    for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
    for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
    rm -rf "$work"
}
trap cleanup EXIT
"$bin" serve --listen "127.0.0.1:$port" --db "$work/load.db" --bed-cache "$work/beds" --workers 0 \
    --max-queued "$max_queued" --http-threads 64 2> "$work/serve.log" &
server=$!
pids+=("$server")
for _ in $(seq 100); do curl -fs "$base/healthz" >/dev/null 2>&1 && break; sleep 0.1; done
for w in 1 2; do
    OMP_WAIT_POLICY=passive "$bin" worker --db "$work/load.db" --bed-cache "$work/beds" --id "load-$w" --threads 1 \
        --poll-s 0.1 2> "$work/worker-$w.log" &
    pids+=("$!")
done

run_body() {  # NAME DURATION_S: a tiny bed, a job of about a second
    printf '{"board": {"name": "%s", "sidecut_radius_m": 10}, "scenario": {"snow": {"particle_diameter_m": 0.03, "normal_stiffness_N_m": 1e4}, "bed": {"length_m": 0.6, "width_m": 0.5, "layers": 1, "settle_max_time_s": 0.1}, "run": {"duration_s": %s, "start_from_uphill_m": 0.3}}}' "$1" "$2"
}
post_run() { curl -fsS -X POST "$base/v1/runs" -H 'Content-Type: application/json' -d "$(run_body "$1" "$2")" | sed -n 's/^  "id": \([0-9]*\),*$/\1/p' | head -n1; }
status_of() { curl -fsS "$base/v1/runs/$1" | sed -n 's/^  "status": "\([a-z]*\)",*$/\1/p'; }
succeeded() { curl -fsS "$base/metrics" | sed -n 's/^snowdem_jobs{status="succeeded"} //p'; }
rss_kib() { sed -n "s/^VmRSS:[[:space:]]*\([0-9]*\) kB/\1/p" "/proc/$server/status"; }

done_id="$(post_run finished 0.2)"
for _ in $(seq 600); do
    s="$(status_of "$done_id")"
    [ "$s" = succeeded ] && break
    case "$s" in failed|cancelled) echo "load_mixed: seed run $s" >&2; exit 1 ;; esac
    sleep 0.2
done
[ "$(status_of "$done_id")" = succeeded ] || { echo "load_mixed: seed run did not finish" >&2; exit 1; }
frame_n="$(curl -fsS "$base/v1/runs/$done_id/frames" | sed -n 's/.*"n": \([0-9]*\).*/\1/p' | head -n1)"
rows="$(curl -fsS -H 'Accept: text/csv' "$base/v1/runs/$done_id/timeseries" | wc -l)"
jobs_before="$(succeeded)"
rss_before="$(rss_kib)"
echo "load_mixed: $duration s, $connections connections, 2 worker processes, queue bound $max_queued"
echo "  seed run $done_id: $((rows - 1)) timeseries rows; frames: ${frame_n:+yes (frame $frame_n downloaded)}${frame_n:-none rendered (list route only)}"

body="$(run_body load 0.05 | sed 's/"/\\"/g')"
cat > "$work/mixed.lua" <<LUA
-- weights out of 100: submissions 5, status polls 40, listings 15, timeseries 15
-- (JSON and CSV), averages 10, frames 10, metrics 5
local done_id = "$done_id"
local frame_n = "${frame_n}"
local body = "$body"
local threads = {}
function setup(thread) table.insert(threads, thread) end
function init(args)
  math.randomseed(os.time() + math.floor(os.clock() * 1e6))
  codes = {}
end
function request()
  local r = math.random(100)
  if r <= 5 then
    return wrk.format("POST", "/v1/runs", {["Content-Type"] = "application/json"}, body)
  elseif r <= 45 then
    return wrk.format("GET", "/v1/runs/" .. math.random(1, tonumber(done_id)))
  elseif r <= 60 then
    local s = ({"queued", "running", "succeeded", ""})[math.random(4)]
    return wrk.format("GET", "/v1/runs?page_size=20&status=" .. s)
  elseif r <= 68 then
    return wrk.format("GET", "/v1/runs/" .. done_id .. "/timeseries")
  elseif r <= 75 then
    return wrk.format("GET", "/v1/runs/" .. done_id .. "/timeseries", {["Accept"] = "text/csv"})
  elseif r <= 85 then
    return wrk.format("GET", "/v1/runs/" .. done_id .. "/averages")
  elseif r <= 95 then
    if frame_n ~= "" and r % 2 == 0 then
      return wrk.format("GET", "/v1/runs/" .. done_id .. "/frames/" .. frame_n .. ".png")
    end
    return wrk.format("GET", "/v1/runs/" .. done_id .. "/frames")
  end
  return wrk.format("GET", "/metrics")
end
function response(status, headers, body)
  codes[status] = (codes[status] or 0) + 1
end
function done(summary, latency, requests)
  local all = {}
  for _, t in ipairs(threads) do
    local c = t:get("codes")
    for k, v in pairs(c) do all[k] = (all[k] or 0) + v end
  end
  local by, other, c429 = {}, 0, all[429] or 0
  for k, v in pairs(all) do
    table.insert(by, k .. ":" .. v)
    if k >= 400 and k ~= 429 then other = other + v end
  end
  table.sort(by)
  local e = summary.errors
  io.write(string.format("requests/s: %.1f (%d requests in %.1f s)\n", summary.requests / (summary.duration / 1e6),
    summary.requests, summary.duration / 1e6))
  io.write(string.format("latency p50: %.2f ms  p90: %.2f ms  p99: %.2f ms  max: %.2f ms\n",
    latency:percentile(50) / 1000, latency:percentile(90) / 1000, latency:percentile(99) / 1000, latency.max / 1000))
  io.write("statuses: " .. table.concat(by, " ") .. "\n")
  io.write(string.format("errors: %d unintended (4xx/5xx other than 429), socket connect %d read %d write %d timeout %d; intended 429: %d\n",
    other, e.connect, e.read, e.write, e.timeout, c429))
end
LUA
wrk -t2 -c"$connections" -d"${duration}s" --timeout 10s -s "$work/mixed.lua" "$base" | sed -n '/^requests\/s/,$p'
rss_after="$(rss_kib)"
jobs_after="$(succeeded)"
echo "jobs completed during the load: $((jobs_after - jobs_before)) (failed: $(curl -fsS "$base/metrics" | sed -n 's/^snowdem_jobs{status="failed"} //p'))"
sleep 5
echo "server RSS: before ${rss_before} KiB, after ${rss_after} KiB, 5 s later $(rss_kib) KiB (growth $(( (rss_after - rss_before) / 1024 )) MiB)"
kill -0 "$server" 2>/dev/null && echo "server alive after the load" || { echo "load_mixed: server died" >&2; exit 1; }
