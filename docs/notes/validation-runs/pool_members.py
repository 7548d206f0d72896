#!/usr/bin/env python3
"""Pools the member values that active_region_validation prints ("(members)"
lines) over several of its outputs, and prints each metric's pooled means, the
relative difference (active - full) / |full| and its standard error (with
--compare precision outputs: mixed - double, with --compare nudge: nudged -
plain, the same columns).

usage: pool_members.py [--board NAME] FULL_OUTPUT... -- ACTIVE_OUTPUT...
       pool_members.py [--board NAME] --null FIRST|SECOND OUTPUT...
  the full members are taken from the files before "--", the active ones from
  those after (an --active-only output has no full members), e.g.
  pool_members.py session14-study-R10-defaults.txt session17-study-R10-defaults-members10-19.txt \
      -- session14-study-R10-defaults.txt session17-study-R10-defaults-members10-19.txt
  --board NAME  that board's members (an output of several boards; without
                it a metric's last board is taken)
  --null MODE   no comparison of modes: one mode's members (FIRST: full or
                double, SECOND: active or mixed), pooled over the files, split
                into their first and second halves, which run the same code:
                what the same columns show where there is no difference to
                find (the members are in file order, then member order)
  FILE:first, FILE:second  that mode's members of FILE, whichever side of
                "--" it is on (e.g. an active-region output's active members
                as the double law's, against --compare precision's mixed)
"""
import math
import re
import statistics as st
import sys


def members(path, board=None):
    """{metric: (first mode's values, second mode's)}; a ":first" or
    ":second" suffix puts that mode's values on both sides."""
    pick = None
    for suffix, side in ((":first", 0), (":second", 1)):
        if path.endswith(suffix):
            path, pick = path[: -len(suffix)], side
    out = {}
    current = None
    for line in open(path):
        head = re.match(r"(\S+): wall ", line)
        if head:
            current = head.group(1)
        if "(members)" not in line or (board is not None and current != board):
            continue
        # "full ... | active ..." (the active region), "double ... | mixed ..." (--compare precision),
        # "plain ... | nudged ..." (--compare nudge)
        m = re.match(r"\s*\(members\)\s+(.*?)\s{2,}(?:full|double|plain)(.*)\| (?:active|mixed|nudged) (.*)", line)
        values = ([float(x) for x in m.group(2).split()], [float(x) for x in m.group(3).split()])
        out[m.group(1).strip()] = values if pick is None else (values[pick], values[pick])
    return out


def row(name, f, a, labels=("full", "active")):
    mf, ma = st.mean(f), st.mean(a)
    se = math.sqrt(st.variance(f) / len(f) + st.variance(a) / len(a))
    print(f"{name:30s} {labels[0]} {mf:9.5f} (K {len(f)}, sd {st.stdev(f):.5f})  {labels[1]} {ma:9.5f} (K {len(a)})"
          f"  rel {100 * (ma - mf) / abs(mf):+6.2f}%  se {100 * se / abs(mf):5.2f}%")


def main(args):
    board = None
    if args[:1] == ["--board"]:
        board, args = args[1], args[2:]
    if args[:1] == ["--null"]:
        side = {"FIRST": 0, "SECOND": 1}[args[1]]
        files = [members(p, board) for p in args[2:]]
        if not files or not files[0]:
            sys.exit("pool_members: no members found")
        for name in files[0]:
            values = sum((d[name][side] for d in files), [])
            half = len(values) // 2
            row(name, values[:half], values[half : 2 * half], ("first half", "second half"))
        return
    if "--" not in args:
        sys.exit(__doc__)
    k = args.index("--")
    fulls = [members(p, board) for p in args[:k]]
    actives = [members(p, board) for p in args[k + 1 :]]
    if not fulls or not fulls[0]:
        sys.exit("pool_members: no members found")
    for name in fulls[0]:
        f = sum((d[name][0] for d in fulls), [])
        a = sum((d[name][1] for d in actives), [])
        row(name, f, a)


if __name__ == "__main__":
    main(sys.argv[1:])
