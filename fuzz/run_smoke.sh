#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan + libFuzzer) in build-fuzz
# and runs each for a bounded time on a copy of its seed corpus (smoke_one.sh).
#   fuzz/run_smoke.sh [SECONDS_PER_TARGET] [BUILD_DIR]      (default 60, build-fuzz)
# The build dir of scripts/test-sanitize.sh (build-asan) has the targets too:
#   fuzz/run_smoke.sh 60 build-asan
# CI runs them as the ctest label `fuzz` of that tree (SNOWDEM_FUZZ_SMOKE_S each).
# Longer run: fuzz/run_smoke.sh 3600, or one target with more workers:
#   build-fuzz/tests/fuzz/fuzz_http_dispatch -max_total_time=3600 -jobs=2 -workers=2 \
#       -max_len=65536 /tmp/corpus-http fuzz/corpus/http_dispatch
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
nice -n 10 cmake --build "$build" -j"${JOBS:-2}" --target fuzz_study_codec fuzz_run_request fuzz_http_dispatch
failed=0
for target in study_codec run_request http_dispatch; do
    bash "$here/fuzz/smoke_one.sh" "$build/tests/fuzz/fuzz_$target" "$here/fuzz/corpus/$target" "$seconds" || failed=1
done
exit "$failed"
