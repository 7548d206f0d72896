#!/usr/bin/env python3
"""Two settings of a study on the same beds, board by board: how far the
second moves each board's final Y from the first, and how well each setting
tells a pair of boards apart.

  paired_settings.py --first A.csv[,A2.csv] --second B.csv[,B2.csv] [--pair R10:R15] [--column Y_0.6s_m]

Each CSV is a member table (columns member, bed_seed, board, and the
column, e.g. docs/notes/resolving-power/ensemble-members.csv); rows pair on
(bed_seed, board), and only the seeds both settings ran count. For each
board it prints the mean of second - first, its sd and the effect (mean /
sd); for the pair a - b the paired difference's mean, sd and effect under
each setting.
"""
import csv, statistics, sys


def load(paths, column):
    values = {}
    for path in paths.split(","):
        with open(path) as f:
            for r in csv.DictReader(f):
                if r.get(column): values.setdefault((int(r["bed_seed"]), r["board"]), float(r[column]))
    return values


def describe(d):
    mean, sd = statistics.mean(d), statistics.stdev(d)
    return f"mean {mean * 1000:+8.2f} mm, sd {sd * 1000:6.2f} mm, effect {mean / sd if sd > 0 else float('inf'):+6.2f}"


def main(argv):
    opts = {"--pair": "R10:R15", "--column": "Y_0.6s_m"}
    for i in range(0, len(argv), 2): opts[argv[i]] = argv[i + 1]
    first, second = load(opts["--first"], opts["--column"]), load(opts["--second"], opts["--column"])
    a, b = opts["--pair"].split(":")
    seeds = sorted({s for s, _ in second} & {s for s, _ in first})
    seeds = [s for s in seeds if all((s, x) in first and (s, x) in second for x in (a, b))]
    if len(seeds) < 2: sys.exit("fewer than two beds that both settings ran for both boards")
    print(f"beds: {len(seeds)} (seeds {', '.join(map(str, seeds))}); {opts['--column']}")
    for board in (b, a):
        print(f"{board:>6s}: second - first  {describe([second[(s, board)] - first[(s, board)] for s in seeds])}")
    for name, v in (("first", first), ("second", second)):
        print(f"{name:>6s}: {a} - {b}  {describe([v[(s, a)] - v[(s, b)] for s in seeds])}")


if __name__ == "__main__":
    main(sys.argv[1:])
