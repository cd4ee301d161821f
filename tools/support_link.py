#!/usr/bin/python3
"""Fragments with a link tied to the particles' current support: friends-of-friends over pairs with
|r_i - r_j| < k (h_i + h_j) / 2 (k = 2: the kernel support 2 h_ij at the pair-mean h), from a run's
final_state.bin and final_h.bin (written by runs with output.final_state = true and a variable h), beside
the same clustering at a fixed link in lattice periods. Reports M2/M1 / m_tot (largest fragment excluded)
and the largest fraction of each run, and M_avr per velocity over the runs given.

    tools/support_link.py RUN_DIR [RUN_DIR ...] [--k 2] [--fixed 1.5]

The fixed-link M2/M1 must equal the run's own (summary.json, at its link): the script checks it, so the two
clusterings differ only in the link.
"""
import argparse
import json
import os
import re
import statistics
import sys

import numpy as np


def components(n, pairs):
    """Connected components (union-find) of n points over the (i, j) pairs: a label per point."""
    parent = np.arange(n)

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    for i, j in pairs:
        a, b = find(i), find(j)
        if a != b:
            parent[max(a, b)] = min(a, b)
    return np.array([find(i) for i in range(n)])


def close_pairs(x, reach):
    """Pairs (i < j) with |x_i - x_j| < reach_ij; reach is a function of the index arrays (i, j)."""
    n = len(x)
    out = []
    step = max(1, 4_000_000 // n)
    for i0 in range(0, n, step):
        i = np.arange(i0, min(n, i0 + step))
        d2 = ((x[i, None, :] - x[None, :, :]) ** 2).sum(axis=2)
        ii, jj = np.nonzero(d2 < reach(i[:, None], np.arange(n)[None, :]) ** 2)
        ii = i[ii]
        keep = ii < jj
        out.extend(zip(ii[keep], jj[keep]))
    return out


def census(labels):
    """(M2/M1)/m_tot without the largest fragment, and the largest fraction (equal particle masses)."""
    _, sizes = np.unique(labels, return_counts=True)
    sizes = np.sort(sizes)[::-1].astype(float)
    n = sizes.sum()
    rest = sizes[1:]
    m2m1 = (rest ** 2).sum() / rest.sum() / n if rest.size else 0.0
    return m2m1, sizes[0] / n


def load_run(d):
    """A run's summary.json, its final positions (N x 3) and its regime (high, low) from the directory name."""
    s = json.load(open(os.path.join(d, "summary.json")))
    x = np.fromfile(os.path.join(d, "final_state.bin"), dtype=np.float64).reshape(-1, 3)
    m = re.search(r"_(high|low)_", os.path.basename(os.path.normpath(d)))
    return s, x, m.group(1) if m else ""


def check_own_link(d, s, m2m1, link):
    """Exits unless the clustering at the runs' own link (1.5 a) gave the run's own M2/M1, so that another
    rule differs from the run's census only in its links."""
    if link == 1.5 and abs(m2m1 - s["m2_over_m1"]) > 1e-12 * max(1.0, s["m2_over_m1"]):
        sys.exit(f"{d}: the link {link} a gives M2/M1 {m2m1!r}, the run {s['m2_over_m1']!r}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--k", type=float, default=2.0, help="link = k (h_i + h_j) / 2 (default 2: the support)")
    ap.add_argument("--fixed", type=float, default=1.5, help="the fixed link in lattice periods (default 1.5)")
    a = ap.parse_args()
    by_v = {}
    for d in a.runs:
        s, x, regime = load_run(d)
        h = np.fromfile(os.path.join(d, "final_h.bin"), dtype=np.float64)
        lat = s["lattice"]
        fixed = census(components(len(x), close_pairs(x, lambda i, j: a.fixed * lat)))
        check_own_link(d, s, fixed[0], a.fixed)
        sup = census(components(len(x), close_pairs(x, lambda i, j: 0.5 * a.k * (h[i] + h[j]))))
        by_v.setdefault((regime, s["impact_velocity"]), []).append((fixed, sup))
        print(f"{os.path.basename(os.path.normpath(d))}: link {a.fixed} a: M2/M1 {fixed[0]:.5f} largest "
              f"{fixed[1]:.4f} | link {a.k} h_ij: M2/M1 {sup[0]:.5f} largest {sup[1]:.4f} | h/h0 "
              f"{h.min() / (1.2 * lat):.2f}-{h.max() / (1.2 * lat):.2f}")
    print("\nregime  V [m/s]  members  M_avr (fixed)  M_avr (support)  largest (fixed)  largest (support)")
    for (reg, v), rows in sorted(by_v.items()):
        f = [r[0] for r in rows]
        s = [r[1] for r in rows]
        print(f"{reg:6s}  {v:7.1f}  {len(rows):7d}  {statistics.fmean(x[0] for x in f):13.5f}  "
              f"{statistics.fmean(x[0] for x in s):15.5f}  {statistics.fmean(x[1] for x in f):15.4f}  "
              f"{statistics.fmean(x[1] for x in s):17.4f}")
    for reg in sorted({k[0] for k in by_v}):
        vs = sorted(v for r, v in by_v if r == reg)
        for idx, name in ((0, "fixed"), (1, "support")):
            mv = [statistics.fmean(r[idx][0] for r in by_v[(reg, v)]) for v in vs]
            print(f"{reg}: V_c ({name} link) = {vs[int(np.argmax(mv))]:.0f} m/s (argmax of M_avr)")


if __name__ == "__main__":
    main()
