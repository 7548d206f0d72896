#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time on a copy of its seed corpus
# (the seeds in the repository are not touched) and prints one line:
#   fuzz NAME: E executions in S s, cov: C, corpus N inputs, crashes K (exit R)
#   fuzz/smoke_one.sh FUZZ_BINARY SEED_DIR SECONDS
# Exits non-zero when the target crashed, broke a property or reported a
# sanitizer error; its work dir (log, corpus, reproducer) is then kept and its
# paths printed; removed otherwise. Used by run_smoke.sh and by the `fuzz` ctest label.
set -euo pipefail
binary="$1"
seeds="$2"
seconds="$3"
name="$(basename "$binary")"
name="${name#fuzz_}"
work="$(mktemp -d "${TMPDIR:-/tmp}/snowdem-fuzz-$name-XXXXXX")"
corpus="$work/corpus"
artefacts="$work/crashes/"
mkdir -p "$corpus" "$artefacts"
cp "$seeds"/* "$corpus/"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
rc=0
"$binary" -max_total_time="$seconds" -print_final_stats=1 -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$artefacts" "$corpus" > "$work/$name.log" 2>&1 || rc=$?
execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$name.log" | tail -n1)
crashes=$(find "$artefacts" -type f | wc -l)
cov=$(grep -o 'cov: [0-9]*' "$work/$name.log" | tail -n1 || true)
echo "fuzz $name: ${execs:-?} executions in $seconds s, ${cov:-cov: ?}, corpus $(ls "$corpus" | wc -l) inputs, crashes $crashes (exit $rc)"
if [ "$rc" -ne 0 ] || [ "$crashes" -ne 0 ]; then
    echo "  log: $work/$name.log; artefacts: $artefacts"
    grep -m5 -E 'ERROR|SUMMARY|property broken' "$work/$name.log" | sed 's/^/  /' || true
    exit 1
fi
rm -rf "$work"
