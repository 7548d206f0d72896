#!/usr/bin/env python3
"""The penetration test on unbonded snow (powder) in snowdem and in Debian's
LAMMPS, on the same beds: for each seed penetration_validation builds the bed,
writes it with its contact law and probe for LAMMPS (--lammps-data) and runs
its own probe; LAMMPS (tests/bench/penetration_lammps.in) runs the same probe
on the same spheres. Both start from the settled positions at rest with no
tangential springs (--fresh-springs: LAMMPS cannot read snowdem's).

  penetration_lammps.py [--build DIR] [--seeds 1-8] [--side 0.3] [--layers 6]
                        [--tolerance 0.05] [--keep DIR [--reuse]] [--settled-too] [--early MM]

Prints, over the members (one bed a seed): the force per mm of depth of each
code (mean and standard error over the members) every 4 mm, the depth at
which each member's two runs part (the bed is chaotic: until then they agree
bin by bin), then each
member's mean force over the depth pushed, and the paired difference
LAMMPS - snowdem of those means with its 95 % t interval, relative to
snowdem's mean. --settled-too also runs snowdem's own test (the settled
springs kept) on the same beds: what starting without them changes.
Exit 0 when the interval lies within +-tolerance, 1 when it does not (2 on
bad usage), 77 when LAMMPS (lmp) is not installed. --early MM judges instead
each member's first MM mm, bin by bin (the ctest: a different law or probe
shape shows there, where the chaos has not yet parted the two runs).
"""
import argparse, math, os, shutil, statistics, subprocess, sys, tempfile, time
from pathlib import Path

HERE = Path(__file__).resolve().parent
T975 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228,
        11: 2.201, 12: 2.179, 13: 2.160, 14: 2.145, 15: 2.131, 16: 2.120, 17: 2.110, 18: 2.101, 19: 2.093,
        20: 2.086, 25: 2.060, 30: 2.042}


def t975(dof):
    """The two-sided 95 % t quantile (the table's nearest lower dof; normal beyond 30)."""
    return 1.96 if dof > 30 else T975[max(k for k in T975 if k <= dof)]


def seeds_of(text):
    out = []
    for part in text.split(','):
        lo, _, hi = part.partition('-')
        out += list(range(int(lo), int(hi or lo) + 1))
    return out


def probe_variables(path):
    """The `variable NAME equal VALUE` lines of FILE.in.probe that hold numbers."""
    v = {}
    for line in Path(path).read_text().splitlines():
        w = line.split()
        if len(w) == 4 and w[0] == 'variable' and w[2] == 'equal':
            try:
                v[w[1]] = float(w[3])
            except ValueError:
                pass
    return v


def lammps_bins(forces_path, probe):
    """Force per mm of depth, binned as penetration_probe.cpp bins snowdem's."""
    start, touch, speed = probe['probe_start_z'], probe['probe_touch_z'], probe['probe_speed']
    bins, bin_m, current, total, n = [], 1e-3, 0, 0.0, 0
    for line in Path(forces_path).read_text().splitlines():
        if line.startswith('#') or not line.strip():
            continue
        step, t, force = line.split()
        if int(step) < 1:
            continue
        depth = touch - (start - speed * float(t))
        if depth < 0:
            continue
        this = int(depth / bin_m)
        if this != current and n > 0:
            bins.append(((current + 0.5) * bin_m * 1e3, total / n))
            total, n = 0.0, 0
        current = this
        total += float(force)
        n += 1
    return bins


def snowdem_bins(csv_path):
    rows = Path(csv_path).read_text().splitlines()[1:]
    return [(float(r.split(',')[1]), float(r.split(',')[2])) for r in rows if r]


def mean_se(values):
    m = statistics.fmean(values)
    se = statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else float('nan')
    return m, se


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--build', default=str(HERE.parent.parent / 'build'), help='the build directory')
    ap.add_argument('--seeds', default='1-8', help='the beds\' seeds, e.g. 1-8 or 1,3,5 (default 1-8)')
    ap.add_argument('--side', type=float, default=0.3, help='side of the square bed (m) (default 0.3)')
    ap.add_argument('--layers', type=int, default=6, help='layers of the bed (default 6)')
    ap.add_argument('--tolerance', type=float, default=0.05, help='relative difference allowed (default 0.05)')
    ap.add_argument('--keep', help='keep the beds, forces and outputs in this directory')
    ap.add_argument('--settled-too', action='store_true', help='also run snowdem with the settled springs kept')
    ap.add_argument('--reuse', action='store_true', help='with --keep: a seed whose outputs are there is not run again')
    ap.add_argument('--early', type=int, default=0, metavar='MM',
                    help='judge instead that every member\'s two runs agree within --tolerance in each of the '
                         'first MM mm (before the chaos parts them) (default 0: judge the means)')
    a = ap.parse_args()
    lmp = shutil.which('lmp')
    if not lmp:
        print('penetration_lammps: LAMMPS is not installed (apt-get install lammps)')
        return 77
    program = Path(a.build) / 'tests/bench/penetration_validation'
    if not program.exists():
        print(f'penetration_lammps: build {program} first')
        return 2
    work = Path(a.keep) if a.keep else Path(tempfile.mkdtemp(prefix='penetration-lammps-'))
    work.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, OMP_NUM_THREADS='1')
    if len(seeds_of(a.seeds)) < 2:
        print('penetration_lammps: the interval needs two seeds at least')
        return 2
    members, wall = [], {'snowdem': 0.0, 'lammps': 0.0, 'settled': 0.0}
    common = ['--preset', 'powder', '--side', str(a.side), '--layers', str(a.layers)]
    for seed in seeds_of(a.seeds):
        data = work / f'bed-{seed}.data'
        log = work / f'lammps-{seed}.log'
        done = a.reuse and log.exists() and 'Total wall time' in log.read_text()
        t0 = time.monotonic()
        if not done:
            subprocess.run([str(program), *common, '--seed', str(seed), '--fresh-springs', '--lammps-data', str(data),
                            '--bins-csv', str(work / f'snowdem-{seed}.csv')], env=env, check=True,
                           stdout=open(work / f'snowdem-{seed}.txt', 'w'))
        t1 = time.monotonic()
        if not done:
            subprocess.run([lmp, '-in', str(HERE / 'penetration_lammps.in'), '-var', 'data', str(data), '-var', 'out',
                            str(work / f'lammps-{seed}.txt'), '-log', str(log), '-screen', 'none'],
                           env=env, check=True, cwd=work)
        t2 = time.monotonic()
        wall['snowdem'] += t1 - t0
        wall['lammps'] += t2 - t1
        m = {'seed': seed, 'snowdem': snowdem_bins(work / f'snowdem-{seed}.csv'),
             'lammps': lammps_bins(work / f'lammps-{seed}.txt', probe_variables(f'{data}.in.probe'))}
        if a.settled_too:
            if not (done and (work / f'settled-{seed}.csv').exists()):
                subprocess.run([str(program), *common, '--seed', str(seed), '--bins-csv',
                                str(work / f'settled-{seed}.csv')], env=env, check=True,
                               stdout=open(work / f'settled-{seed}.txt', 'w'))
            wall['settled'] += time.monotonic() - t2
            m['settled'] = snowdem_bins(work / f'settled-{seed}.csv')
        members.append(m)
        if not done:
            print(f'seed {seed}: snowdem {t1 - t0:.1f} s (bed included), LAMMPS {t2 - t1:.1f} s', flush=True)
    codes = ['snowdem', 'lammps'] + (['settled'] if a.settled_too else [])
    n_bins = min(len(m[c]) for m in members for c in codes)
    print(f'\npowder, {a.side} m bed of {a.layers} layers, {len(members)} members (seeds {a.seeds}), '
          f'force per mm of depth: mean +- se over the members')
    print('depth_mm  ' + '  '.join(f'{c + "_N":>18}' for c in codes) + '   lammps/snowdem')
    for b in range(0, n_bins, 4):
        cells = [mean_se([m[c][b][1] for m in members]) for c in codes]
        print(f'{members[0]["snowdem"][b][0]:8.1f}  ' + '  '.join(f'{mu:9.3f} +- {se:6.3f}' for mu, se in cells) +
              f'   {cells[1][0] / cells[0][0]:.3f}')
    within = sum(abs(statistics.fmean(m['lammps'][b][1] for m in members) /
                     statistics.fmean(m['snowdem'][b][1] for m in members) - 1) <= a.tolerance for b in range(n_bins))
    rel_se = statistics.median(mean_se([m['snowdem'][b][1] for m in members])[1] /
                               statistics.fmean(m['snowdem'][b][1] for m in members) for b in range(n_bins))
    print(f'bins whose member means agree within {a.tolerance:.0%}: {within} of {n_bins}; '
          f'median se of a bin\'s snowdem mean: {rel_se:.1%} of it')
    # the same physics on the same start: each member's two runs agree until
    # the chaos of the bed parts them (a rounding's difference grows)
    parted = []
    for m in members:
        b = next((b for b in range(n_bins) if abs(m['lammps'][b][1] / m['snowdem'][b][1] - 1) > a.tolerance), n_bins)
        parted.append(b)
    early = min(parted)
    worst = max((abs(m['lammps'][b][1] / m['snowdem'][b][1] - 1) for m in members for b in range(early)), default=0)
    print(f'each member\'s two runs part (a bin more than {a.tolerance:.0%} apart) after {statistics.median(parted):.0f} mm '
          f'(median; {early} to {max(parted)} mm); over the first {early} mm every bin of every member agrees within '
          f'{worst:.2%}')
    if a.early:
        ok = early >= a.early
        print(f'penetration_lammps: every member agrees within {a.tolerance:.0%} over the first {a.early} mm: '
              f'{"yes" if ok else "NO"} (the first to part, after {early} mm)')
    per_member = {c: [statistics.fmean(f for _, f in m[c][:n_bins]) for m in members] for c in codes}
    print('\nmean force over 0-%d mm, each member (N):' % n_bins)
    for k, m in enumerate(members):
        print(f'  seed {m["seed"]:3d}  ' + '  '.join(f'{c} {per_member[c][k]:8.3f}' for c in codes))
    s_mean, s_se = mean_se(per_member['snowdem'])
    for c in codes[1:]:
        c_mean, c_se = mean_se(per_member[c])
        diffs = [x - y for x, y in zip(per_member[c], per_member['snowdem'])]
        d_mean, d_se = mean_se(diffs)
        half = t975(len(diffs) - 1) * d_se
        low, high = (d_mean - half) / s_mean, (d_mean + half) / s_mean
        print(f'{c}: {c_mean:.3f} +- {c_se:.3f} N against snowdem {s_mean:.3f} +- {s_se:.3f} N; '
              f'paired difference {d_mean / s_mean:+.1%} (95 % interval {low:+.1%} to {high:+.1%})')
        if c == 'lammps' and not a.early:
            ok = -a.tolerance <= low and high <= a.tolerance
            verdict = ('agree within' if ok else 'differ by more than' if low > a.tolerance or high < -a.tolerance
                       else 'not resolved at')
            print(f'penetration_lammps: LAMMPS and snowdem {verdict} {a.tolerance:.0%} '
                  f'(the interval {"inside" if ok else "not inside"} +-{a.tolerance:.0%})')
    settled = f', snowdem with settled springs {wall["settled"]:.0f} s' if a.settled_too else ''
    print(f'wall: snowdem {wall["snowdem"]:.0f} s (beds built included), LAMMPS {wall["lammps"]:.0f} s{settled}')
    if not a.keep:
        shutil.rmtree(work)
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
