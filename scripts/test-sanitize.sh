#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (-DSNOWDEM_SANITIZE=ON) in its own build dir, then the fast tests (all but
# the `paper` label). Any sanitizer report fails the test that triggered it.
#   scripts/test-sanitize.sh [BUILD_DIR] [JOBS]        (default build-asan, 2)
# Extra ctest arguments: CTEST_ARGS="-R Hostile" scripts/test-sanitize.sh
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build-asan}"
jobs="${2:-2}"
start=$(date +%s)
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
cmake -S "$here" -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSNOWDEM_SANITIZE=ON >/dev/null
cmake --build "$build" -j"$jobs"
built=$(date +%s)
# halt_on_error: the first report fails the process (and so the test); leaks count.
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
# the solver's OpenMP threads spin-wait by default; passive waits keep 2 cores usable
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
status=0
ctest --test-dir "$build" -LE paper -j"$jobs" --output-on-failure ${CTEST_ARGS:-} || status=$?
end=$(date +%s)
echo "test-sanitize: build $((built - start)) s, tests $((end - built)) s, total $((end - start)) s, ctest exit $status"
exit $status
