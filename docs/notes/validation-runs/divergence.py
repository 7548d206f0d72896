#!/usr/bin/env python3
"""How soon one board run parts from another: the running largest |dF_Y| and
|dY| of the mixed law's run against the double law's, beside those of two
perturbations of the start that are nothing physically (1 nm and 1 um
further down the slope), all against the same double-law run.

usage: divergence.py PRECISION_CSV NUDGE_CSV NEXT_NUDGE_CSV
  PRECISION_CSV   active_region_validation --compare precision --csv DIR
                  --first-member M: DIR/<board>.csv, the double law ("full"
                  columns) and the mixed law ("active") of member M
  NUDGE_CSV       --compare nudge --csv DIR2 --first-member M on the same
                  study with "mixed_precision": false: its plain run (the
                  "full" columns) is the double run above bit for bit
                  (checked), its nudged one starts 1 nm further down
  NEXT_NUDGE_CSV  the same with --first-member M+1: its plain run starts
                  1 um further down than member M
The CSV files hold every digit (%.17g) since session 26.
"""
import csv
import sys

MARKS_S = [0.002, 0.005, 0.01, 0.02, 0.03, 0.05, 0.075, 0.1, 0.15, 0.2, 0.3, 0.6, 1.2]


def rows(path):
    return list(csv.DictReader(open(path)))


def main(args):
    if len(args) != 3:
        sys.exit(__doc__)
    prec, nudge, nxt = (rows(p) for p in args)
    n = min(len(prec), len(nudge), len(nxt))
    same = all(prec[k]["F_Y_full_N"] == nudge[k]["F_Y_full_N"] and prec[k]["y_full_m"] == nudge[k]["y_full_m"]
               for k in range(n))
    if not same:
        sys.exit("the nudge run's plain member is not the precision run's double one: other code, study or member")
    series = [  # (label, rows, column, against the double run's column)
        ("mixed", prec, "active"), ("1 nm", nudge, "active"), ("1 um", nxt, "full")]
    print(f"{n} samples to t = {float(prec[n - 1]['t_s']):.3f} s; the nudge run's plain member equals the double run bit for bit")
    print(f"{'t (s)':>7} | largest |dF_Y| (N) so far: {'mixed':>10} {'1 nm':>10} {'1 um':>10} | largest |dY| (m) so far: "
          f"{'mixed':>10} {'1 nm':>10} {'1 um':>10}")
    worst = [0.0] * 6
    mark = 0
    for k in range(n):
        for q, (_, r, side) in enumerate(series):
            worst[q] = max(worst[q], abs(float(r[k][f"F_Y_{side}_N"]) - float(prec[k]["F_Y_full_N"])))
            worst[3 + q] = max(worst[3 + q], abs(float(r[k][f"y_{side}_m"]) - float(prec[k]["y_full_m"])))
        t = float(prec[k]["t_s"])
        while mark < len(MARKS_S) and t >= MARKS_S[mark] - 1e-9:
            f = " ".join(f"{w:10.2e}" for w in worst[:3])
            y = " ".join(f"{w:10.2e}" for w in worst[3:])
            print(f"{t:7.3f} | {'':26}{f} | {'':24}{y}")
            mark += 1


if __name__ == "__main__":
    main(sys.argv[1:])
