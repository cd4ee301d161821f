#!/usr/bin/env python3
"""Failed (spalled) fraction of the particles against N, from the run summaries of study stores.

For each store (a study's out folder, or results/parity/NAME/store) and regime, the mean of the runs'
`failed_fraction` and `largest_fraction` at each velocity; then, at the velocities every store has, the
power law failed ~ N^k fitted by least squares in log-log. Damage spread through the volume keeps k near 0;
damage confined to cracks of a fixed number of particles across gives k = -1/3 (their volume over the
body's goes as a / D ~ N^(-1/3)).

    tools/failed_fraction.py [--regime high|low] STORE...
"""
import argparse
import collections
import glob
import json
import math
import os
import sys


def load(store, regime):
    by_v = collections.defaultdict(list)
    n_part = None
    for f in glob.glob(os.path.join(store, "runs", "*", "summary.json")):
        if f"_{regime}_" not in os.path.basename(os.path.dirname(f)):
            continue
        with open(f) as fh:
            s = json.load(fh)
        n_part = s["N"]
        by_v[round(s["impact_velocity"])].append((s["failed_fraction"], s["largest_fraction"]))
    return n_part, by_v


def fit_power(ns, ys):
    xs = [math.log(n) for n in ns]
    ls = [math.log(y) for y in ys]
    mx, my = sum(xs) / len(xs), sum(ls) / len(ls)
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ls)) / sxx


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--regime", default="high", choices=["high", "low"])
    ap.add_argument("stores", nargs="+")
    a = ap.parse_args()
    data = []
    for st in a.stores:
        n, by_v = load(st, a.regime)
        if n is None:
            sys.exit(f"failed_fraction.py: {st}: no {a.regime}-rate runs with a summary.json")
        data.append((n, st, by_v))
    data.sort()
    print("| store | N | V [m/s]: failed fraction (largest fraction, runs) |")
    print("|---|---|---|")
    for n, st, by_v in data:
        cells = ", ".join(
            f"{v}: {sum(x[0] for x in r) / len(r):.3f} ({sum(x[1] for x in r) / len(r):.2f}, {len(r)})"
            for v, r in sorted(by_v.items()))
        print(f"| {os.path.basename(os.path.normpath(st.rstrip('/').removesuffix('/store')))} | {n} | {cells} |")
    common = sorted(set.intersection(*(set(b) for _, _, b in data)))
    if len(data) < 2 or not common:
        return
    print()
    print("| V [m/s] | failed fraction by N | exponent k (failed ~ N^k) |")
    print("|---|---|---|")
    for v in common:
        ys = [sum(x[0] for x in b[v]) / len(b[v]) for _, _, b in data]
        k = fit_power([n for n, _, _ in data], ys)
        print(f"| {v} | {' / '.join(f'{y:.3f}' for y in ys)} | {k:+.2f} |")


if __name__ == "__main__":
    main()
