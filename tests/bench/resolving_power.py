#!/usr/bin/env python3
"""Effect sizes of neighbouring boards from a study's stored runs, at several
run durations: a run of duration T is the first T seconds of a longer run
(the same bits), so one set of long runs measures the duration lever.

  resolving_power.py OUT_DIR [OUT_DIR ...] [--pairs R10:R15,R5:R10] [--ends 0.6,0.8,1.0,1.2]
                     [--steering-end 0.4] [--window 0.1] [--members-csv FILE]

Each OUT_DIR is a `snowdem run` output folder (summary.json, BOARD/bed-K/
timeseries.csv); member k is the k-th bed over all folders, in the order
given. For each pair a - b and each duration it prints, over the members
both boards ran: the mean paired difference, the sd of the paired
differences, the effect size (mean / sd, the issue's definition) and the
members a 95 % paired t interval needs for 80 % power at that effect.
Metrics: final Y (Y(T) - Y(0)), peak |F_Y| over 0.1 s bins up to T, and the
mean attack angle over [steering_end, T]. --members-csv adds members kept
as a table (columns member, bed_seed, board, Y_<T>s_m: final Y only, e.g.
docs/notes/resolving-power/ensemble-members.csv), ahead of the folders'.
"""
import csv, json, math, os, statistics, sys
from pathlib import Path

def t_quantile(p, dof):
    # bisection on the t CDF via the regularised incomplete beta (scipy-free)
    from math import lgamma, log, exp
    def betacf(a, b, x):
        c, d = 1.0, 1 - (a + b) * x / (a + 1)
        d = 1 / (d if abs(d) > 1e-300 else 1e-300); h = d
        for m in range(1, 500):
            m2 = 2 * m
            for num in (m * (b - m) * x / ((a + m2 - 1) * (a + m2)), -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1))):
                d = 1 + num * d; c = 1 + num / c
                d = 1 / (d if abs(d) > 1e-300 else 1e-300); c = c if abs(c) > 1e-300 else 1e-300
                h *= d * c
            if abs(d * c - 1) < 1e-15: break
        return h
    def ibeta(a, b, x):
        if x <= 0 or x >= 1: return x
        front = exp(lgamma(a + b) - lgamma(a) - lgamma(b) + a * log(x) + b * log(1 - x))
        return front * betacf(a, b, x) / a if x < (a + 1) / (a + b + 2) else 1 - front * betacf(b, a, 1 - x) / b
    cdf = lambda t: 1 - 0.5 * ibeta(dof / 2, 0.5, dof / (dof + t * t)) if t > 0 else 0.5 * ibeta(dof / 2, 0.5, dof / (dof + t * t))
    lo, hi = 0.0, 1.0
    while cdf(hi) < p: lo, hi = hi, hi * 2
    for _ in range(100):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if cdf(mid) < p else (lo, mid)
    return (lo + hi) / 2

def members_needed(effect, cap=1000):
    """Smallest n with (t_{0.975,n-1} + t_{0.8,n-1}) / sqrt(n) <= |effect| (as the service's estimate), by bisection."""
    if not math.isfinite(effect) or effect == 0: return None
    ok = lambda n: (t_quantile(0.975, n - 1) + t_quantile(0.8, n - 1)) / math.sqrt(n) <= abs(effect)
    if ok(2): return 2
    if not ok(cap): return None
    lo, hi = 2, cap
    while hi - lo > 1:
        mid = (lo + hi) // 2
        lo, hi = (lo, mid) if ok(mid) else (mid, hi)
    return hi

def load(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return [{k: float(v) for k, v in r.items()} for r in rows]

def metrics(rows, end_s, steering_end_s, window_s):
    rows = [r for r in rows if r["t_s"] <= end_s + 1e-9]
    y0 = rows[0]["y_m"]
    bins = {}
    for r in rows:
        bins.setdefault(int(math.floor(r["t_s"] / window_s + 1e-9)), []).append(r["F_Y_N"])
    peak = max(abs(sum(v) / len(v)) for v in bins.values())
    att = [r["attack_angle_deg"] for r in rows if r["t_s"] >= steering_end_s]
    return {"final Y (m)": rows[-1]["y_m"] - y0, "max |F_Y| (N)": peak, "attack (deg)": sum(att) / len(att) if att else float("nan")}

def main(argv):
    dirs, pairs, ends, steering_end, window, members_csv = [], None, [0.6, 0.8, 1.0, 1.2], 0.4, 0.1, None
    i = 0
    while i < len(argv):
        a = argv[i]
        if a == "--pairs": pairs = [tuple(p.split(":")) for p in argv[i + 1].split(",")]; i += 2
        elif a == "--ends": ends = [float(x) for x in argv[i + 1].split(",")]; i += 2
        elif a == "--steering-end": steering_end = float(argv[i + 1]); i += 2
        elif a == "--window": window = float(argv[i + 1]); i += 2
        elif a == "--members-csv": members_csv = Path(argv[i + 1]); i += 2
        else: dirs.append(Path(a)); i += 1
    runs = {}  # (board, member) -> rows
    member = 0
    boards = []
    kept = {}  # (board, member) -> {T: final Y}, from --members-csv
    if members_csv:
        with open(members_csv) as f:
            for r in csv.DictReader(f):
                kept[(r["board"], int(r["member"]))] = {float(k[2:-3]): float(v) for k, v in r.items() if k.startswith("Y_")}
                member = max(member, int(r["member"]) + 1)
    for d in dirs:
        summary = json.load(open(d / "summary.json"))
        beds = summary["scenario"]["bed_count"]
        names = [b["name"] for b in summary["scenario"]["boards"]]
        boards = boards or names
        for k in range(beds):
            for b in names:
                p = d / b / f"bed-{k + 1}" / "timeseries.csv" if beds > 1 else d / b / "timeseries.csv"
                if p.exists(): runs[(b, member + k)] = load(p)
        member += beds
    pairs = pairs or [(boards[i], boards[i - 1]) for i in range(1, len(boards))]
    print(f"members: {member} (beds of {len(dirs)} output folders); effect = mean / sd of the paired differences")
    print(f"{'pair':14s} {'T (s)':>5s}  {'metric':14s} {'n':>3s} {'mean diff':>10s} {'sd diff':>9s} {'effect':>7s} {'members':>7s}")
    for a, b in pairs:
        for end in ends:
            for m in ("final Y (m)", "max |F_Y| (N)", "attack (deg)"):
                d = []
                for k in range(member):
                    if (a, k) in runs and (b, k) in runs:
                        d.append(metrics(runs[(a, k)], end, steering_end, window)[m] - metrics(runs[(b, k)], end, steering_end, window)[m])
                    elif m == "final Y (m)" and end in kept.get((a, k), {}) and end in kept.get((b, k), {}):
                        d.append(kept[(a, k)][end] - kept[(b, k)][end])
                if len(d) < 2: continue
                mean, sd = statistics.mean(d), statistics.stdev(d)
                eff = mean / sd if sd > 0 else float("inf")
                need = members_needed(eff)
                print(f"{a + ' - ' + b:14s} {end:5.2f}  {m:14s} {len(d):3d} {mean:+10.4f} {sd:9.4f} {eff:+7.2f} {str(need) if need else '>1000':>7s}")
        print()

if __name__ == "__main__":
    main(sys.argv[1:])
