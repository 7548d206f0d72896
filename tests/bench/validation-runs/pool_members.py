#!/usr/bin/env python3
"""Pools the member values that active_region_validation prints ("(members)"
lines) over several of its outputs, and prints each metric's pooled means, the
relative difference (active - full) / |full| and its standard error (with
--compare precision outputs: mixed - double, the same columns).

usage: pool_members.py FULL_OUTPUT... -- ACTIVE_OUTPUT...
  the full members are taken from the files before "--", the active ones from
  those after (an --active-only output has no full members), e.g.
  pool_members.py session14-study-R10-defaults.txt session17-study-R10-defaults-members10-19.txt \
      -- session14-study-R10-defaults.txt session17-study-R10-defaults-members10-19.txt
"""
import math
import re
import statistics as st
import sys


def members(path):
    out = {}
    for line in open(path):
        if "(members)" not in line:
            continue
        # "full ... | active ..." (the active region), "double ... | mixed ..." (--compare precision)
        m = re.match(r"\s*\(members\)\s+(.*?)\s{2,}(?:full|double)(.*)\| (?:active|mixed) (.*)", line)
        out[m.group(1).strip()] = ([float(x) for x in m.group(2).split()], [float(x) for x in m.group(3).split()])
    return out


def main(args):
    if "--" not in args:
        sys.exit(__doc__)
    k = args.index("--")
    fulls = [members(p) for p in args[:k]]
    actives = [members(p) for p in args[k + 1 :]]
    for name in fulls[0]:
        f = sum((d[name][0] for d in fulls), [])
        a = sum((d[name][1] for d in actives), [])
        mf, ma = st.mean(f), st.mean(a)
        se = math.sqrt(st.variance(f) / len(f) + st.variance(a) / len(a))
        print(f"{name:30s} full {mf:9.5f} (K {len(f)}, sd {st.stdev(f):.5f})  active {ma:9.5f} (K {len(a)})"
              f"  rel {100 * (ma - mf) / abs(mf):+6.2f}%  se {100 * se / abs(mf):5.2f}%")


if __name__ == "__main__":
    main(sys.argv[1:])
