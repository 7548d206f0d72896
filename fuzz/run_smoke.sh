#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan + libFuzzer) in build-fuzz
# and runs each for a bounded time on a copy of its seed corpus.
#   fuzz/run_smoke.sh [SECONDS_PER_TARGET] [BUILD_DIR]      (default 60, build-fuzz)
# CI smoke: fuzz/run_smoke.sh 60   (three targets: about 3 min plus the build)
# Longer run: fuzz/run_smoke.sh 3600, or one target with more workers:
#   build-fuzz/tests/fuzz/fuzz_http_dispatch -max_total_time=3600 -jobs=2 -workers=2 \
#       -dict= -max_len=65536 /tmp/corpus-http fuzz/corpus/http_dispatch
# Prints executions per target; exits 1 when any target found a crash
# (its reproducer is left in the printed artefact directory).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
build="${2:-$here/build-fuzz}"
cxx="${CXX:-$(command -v clang++ || command -v clang++-14)}"
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
CXX="$cxx" cmake -S "$here" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSNOWDEM_FUZZ=ON -DSNOWDEM_SANITIZE=ON >/dev/null
cmake --build "$build" -j"${JOBS:-2}" --target fuzz_study_codec fuzz_run_request fuzz_http_dispatch
work="$(mktemp -d /tmp/snowdem-fuzz-XXXXXX)"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
failed=0
for target in study_codec run_request http_dispatch; do
    corpus="$work/corpus-$target"
    artefacts="$work/crashes-$target/"
    mkdir -p "$corpus" "$artefacts"
    cp "$here/fuzz/corpus/$target/"* "$corpus/"
    rc=0
    "$build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -print_final_stats=1 -max_len=65536 \
        -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$artefacts" "$corpus" > "$work/$target.log" 2>&1 || rc=$?
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$target.log" | tail -n1)
    crashes=$(find "$artefacts" -type f | wc -l)
    cov=$(grep -o 'cov: [0-9]*' "$work/$target.log" | tail -n1)
    echo "fuzz $target: ${execs:-?} executions in $seconds s, $cov, corpus $(ls "$corpus" | wc -l) inputs, crashes $crashes (exit $rc)"
    if [ "$rc" -ne 0 ] || [ "$crashes" -ne 0 ]; then
        failed=1
        echo "  log: $work/$target.log; artefacts: $artefacts"
        grep -m5 -E 'ERROR|SUMMARY|property broken' "$work/$target.log" | sed 's/^/  /' || true
    fi
done
[ "$failed" -eq 0 ] && rm -rf "$work"
exit "$failed"
