#!/usr/bin/env bash
# The fast tests under AddressSanitizer + UndefinedBehaviorSanitizer
# (-DSNOWDEM_SANITIZE=ON) in their own build dir: every test but the `paper`
# label and the kill -9 trials (below). Any sanitizer report fails the test that triggered it. Built with
# clang where there is one, with -DSNOWDEM_FUZZ=ON: the same tree then holds
# the libFuzzer targets, and their bounded smoke runs as tests too (label
# `fuzz`, SNOWDEM_FUZZ_SMOKE_S seconds a target), so one extra build serves both.
#   scripts/test-sanitize.sh [BUILD_DIR] [JOBS]        (default build-asan, 2)
# Extra ctest arguments: CTEST_ARGS="-R Hostile" scripts/test-sanitize.sh
# Fuzz seconds a target: SNOWDEM_FUZZ_SMOKE_S=60 scripts/test-sanitize.sh
# The last lines are ctest's own (scripts/test.sh ends with them in CI).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build-asan}"
jobs="${2:-2}"
start=$(date +%s)
generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
compiler=()
if [ -z "${CXX:-}" ] && command -v clang++ >/dev/null; then
    compiler=(-DCMAKE_CXX_COMPILER=clang++ -DSNOWDEM_FUZZ=ON)
fi
fuzz_s=()
[ -n "${SNOWDEM_FUZZ_SMOKE_S:-}" ] && fuzz_s=(-DSNOWDEM_FUZZ_SMOKE_S="$SNOWDEM_FUZZ_SMOKE_S")
cmake -S "$here" -B "$build" "${generator[@]}" "${compiler[@]}" "${fuzz_s[@]}" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSNOWDEM_SANITIZE=ON >/dev/null
nice -n 10 cmake --build "$build" -j"$jobs"
built=$(date +%s)
echo "test-sanitize: built $build in $((built - start)) s; ctest -LE paper follows"
# halt_on_error: the first report fails the process (and so the test); leaks count.
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:abort_on_error=0:detect_stack_use_after_return=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
# only proven third-party leaks (Mesa's OSMesa), each with its proof in the file
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$here/scripts/sanitizer/lsan.supp:print_suppressions=0}"
# the solver's OpenMP threads spin-wait by default; passive waits keep 2 cores usable
export OMP_WAIT_POLICY="${OMP_WAIT_POLICY:-passive}"
# KillFaultTest: the kill -9 trials (10 kills, then every run to finish in
# 120 s) outlast their bounds at the sanitizers' speed; they run in the normal
# stage, and the store and worker code they drive runs here in the other tests.
# penetration_lammps_early: a comparison of two codes' numbers, mostly LAMMPS's
# time; the penetration probe's code runs here in penetration_validation_small.
exec ctest --test-dir "$build" -LE paper -E '^(KillFaultTest\..*|penetration_lammps_early)$' -j"$jobs" --output-on-failure ${CTEST_ARGS:-}
