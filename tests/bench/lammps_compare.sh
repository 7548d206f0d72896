#!/usr/bin/env bash
# snowdem vs Debian's LAMMPS (pair gran/hooke/history) on the same settled bed,
# same physics, dt, skin and step count, at 1 and 2 threads / MPI ranks.
# usage: [REPEAT=R] [SKIN=M] tests/bench/lammps_compare.sh [PARTICLES=100000] [STEPS=2000] [BUILD_DIR=build]
# REPEAT=R (default 1) runs R rounds, each code in turn, and ends with the
# median of each column: on a machine shared with other work one round's ratio
# carries the noise of both codes' runs (±25 % each on the development VM).
# SKIN=M (metres) sets the Verlet skin of both codes (default 0.1 x the
# particle diameter, 2 mm): a performance setting, not physics.
# PRECISION=double|mixed: snowdem's pair law (snowdem bench --pair-precision;
# default mixed, the law a study runs: in float on differences taken in
# double; double is LAMMPS's precision throughout).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
particles="${1:-100000}"
steps="${2:-2000}"
rounds="${REPEAT:-1}"
build="${3:-$root/build}"
snowdem="$build/service/snowdem"
command -v lmp >/dev/null || { echo "lammps_compare: Debian's lammps is not installed (apt-get install lammps)"; exit 2; }
[ -x "$snowdem" ] || { echo "lammps_compare: build snowdem first ($snowdem)"; exit 2; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cache="${SNOWDEM_BED_CACHE:-$root/bed-cache}"

rate_snowdem() {  # threads
  # libgomp's default wait policy whatever the caller exported (the study's
  # OMP_WAIT_POLICY=passive costs a 2-thread bench about 3 %: a sleeping
  # thread takes tens of microseconds to wake, twice a step): its threads
  # spin a while at a barrier, as LAMMPS's MPI ranks poll
  env -u OMP_WAIT_POLICY "$snowdem" bench --particles "$particles" --steps "$steps" --threads "$1" ${SKIN:+--skin "$SKIN"} --bed-cache "$cache" \
    --pair-precision "${PRECISION:-mixed}" \
    --lammps-data "$work/bed.data" > "$work/snowdem-$1.txt"
  grep '^particle_steps_per_s=' "$work/snowdem-$1.txt" | cut -d= -f2
}
cpu_rate_snowdem() {  # threads: particle-steps per CPU-second of the timed loop
  grep '^particle_steps_per_cpu_s=' "$work/snowdem-$1.txt" | cut -d= -f2
}
rate_lammps() {  # ranks
  (cd "$work" && OMP_NUM_THREADS=1 mpirun --allow-run-as-root --oversubscribe -np "$1" \
     lmp -in "$here/lammps_bench.in" -var data "$work/bed.data" -var steps "$steps" -log none -screen "$work/lammps-$1.txt" >/dev/null)
  # "Loop time of T on P procs for S steps with N atoms" (the second run is the timed one)
  local loop mobile
  loop=$(grep '^Loop time' "$work/lammps-$1.txt" | tail -1 | awk '{print $4}')
  mobile=$(awk '$2 == 1' "$work/bed.data" | wc -l)
  awk -v m="$mobile" -v s="$steps" -v t="$loop" 'BEGIN { printf "%.0f", m * s / t }'
}
cpu_rate_lammps() {  # ranks: "NN.N% CPU use with P MPI tasks" of the timed run scales the wall rate
  local cpu
  cpu=$(grep 'CPU use with' "$work/lammps-$1.txt" | tail -1 | awk '{print $1}' | tr -d '%')
  awk -v r="$2" -v c="$cpu" -v p="$1" 'BEGIN { printf "%.0f", r / (c / 100 * p) }'
}

echo "bed: $particles loose particles, $steps steps (bed cache $cache)"
# wall-clock rates, and on a shared machine the rates per CPU-second (what
# the code itself costs; a CPU-second of each thread or rank counts once)
printf '%-8s %18s %18s %7s %18s %18s %7s\n' threads "snowdem p-steps/s" "LAMMPS p-steps/s" ratio \
  "snowdem per cpu-s" "LAMMPS per cpu-s" ratio
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }
median() { tr ' ' '\n' | grep -v '^$' | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
declare -A all
for round in $(seq "$rounds"); do
  for t in 1 2; do
    s=$(rate_snowdem "$t")
    l=$(rate_lammps "$t")
    sc=$(cpu_rate_snowdem "$t")
    lc=$(cpu_rate_lammps "$t" "$l")
    printf '%-8s %18s %18s %7s %18s %18s %7s\n' "$t" "$s" "$l" "$(ratio "$s" "$l")" "$sc" "$lc" "$(ratio "$sc" "$lc")"
    all[$t,s]+=" $s"; all[$t,l]+=" $l"; all[$t,sc]+=" $sc"; all[$t,lc]+=" $lc"
  done
done
if [ "$rounds" -gt 1 ]; then
  echo "median of $rounds rounds:"
  for t in 1 2; do
    s=$(echo "${all[$t,s]}" | median); l=$(echo "${all[$t,l]}" | median)
    sc=$(echo "${all[$t,sc]}" | median); lc=$(echo "${all[$t,lc]}" | median)
    printf '%-8s %18.0f %18.0f %7s %18.0f %18.0f %7s\n' "$t" "$s" "$l" "$(ratio "$s" "$l")" "$sc" "$lc" "$(ratio "$sc" "$lc")"
  done
fi
grep -E '^(bed|pairs|peak)' "$work/snowdem-1.txt"
