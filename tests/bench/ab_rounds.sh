#!/bin/bash
# A/B of snowdem binaries on the bench, robust to a shared host's swings:
# each round runs every binary once in turn, and each binary is judged by the
# median of its per-round ratios to the first binary (the base) in the same
# round, which cancels most of the host's minute-to-minute changes.
#
# usage: [N=100000] [S=300] [BED_CACHE=bed-cache] tests/bench/ab_rounds.sh ROUNDS THREADS BASE_BINARY OTHER_BINARY...
#   e.g. tests/bench/ab_rounds.sh 6 1 /tmp/snowdem-old build/service/snowdem
set -euo pipefail
[ $# -ge 4 ] || { sed -n '2,8p' "$0"; exit 2; }
rounds=$1 threads=$2
shift 2
table=$(mktemp)
trap 'rm -f "$table"' EXIT
for _ in $(seq "$rounds"); do
  line=""
  for bin in "$@"; do
    out=$("$bin" bench --particles "${N:-100000}" --steps "${S:-300}" --threads "$threads" \
      --bed-cache "${BED_CACHE:-bed-cache}") || { echo "ab_rounds: $bin bench failed" >&2; exit 1; }
    rate=$(sed -n 's/^particle_steps_per_s=//p' <<< "$out")
    [ -n "$rate" ] || { echo "ab_rounds: $bin printed no particle_steps_per_s" >&2; exit 1; }
    line="$line $rate"
  done
  echo "$line" >> "$table"
done
python3 - "$table" "$@" <<'PY'
import statistics as st, sys
rows = [[float(x) for x in line.split()] for line in open(sys.argv[1]) if line.strip()]
for k, name in enumerate(sys.argv[2:]):
    rates = [r[k] / 1e6 for r in rows]
    ratios = [r[k] / r[0] for r in rows]
    print(f"{name}: median {st.median(rates):.2f} M p-steps/s (max {max(rates):.2f}); "
          f"ratio to the base: median {st.median(ratios):.3f}, rounds {' '.join(f'{x:.3f}' for x in ratios)}")
PY
