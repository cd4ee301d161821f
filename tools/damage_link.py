#!/usr/bin/python3
"""Fragments whose links the spalled particles cut: friends-of-friends at the fixed link (1.5 a), over the
pairs a rule keeps, from a run's final_state.bin and final_failed.bin (runs with output.final_state =
true), beside the plain fixed-link clustering the run itself took. Myagkov's fragment rule is not known;
these are the two readings of "a fragment is intact material" that a spall criterion suggests.

    tools/damage_link.py RUN_DIR [RUN_DIR ...] [--fixed 1.5]

Rules: "pairs" keeps a link unless both ends have failed (a spall plane two particles thick separates the
pieces on either side; a failed particle stays with an intact neighbour); "intact" keeps only links
between two intact particles (every failed particle is a fragment of its own). The plain clustering must
give the run's own M2/M1: the script checks it, so the rules differ from it only in the cut links.
Reports M2/M1 / m_tot (largest excluded) and the largest fraction per run, then M_avr per velocity and
its argmax per regime.
"""
import argparse
import os
import statistics
import sys

import numpy as np

from support_link import census, check_own_link, close_pairs, components, load_run

RULES = {
    "plain": lambda fi, fj: True,
    "pairs": lambda fi, fj: not (fi and fj),
    "intact": lambda fi, fj: not (fi or fj),
}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--fixed", type=float, default=1.5, help="the link in lattice periods (default 1.5)")
    a = ap.parse_args()
    by_v = {}
    for d in a.runs:
        s, x, regime = load_run(d)
        failed = np.fromfile(os.path.join(d, "final_failed.bin"), dtype=np.uint8).astype(bool)
        if len(failed) != len(x):
            sys.exit(f"{d}: final_failed.bin holds {len(failed)} flags for {len(x)} particles")
        pairs = close_pairs(x, lambda i, j: a.fixed * s["lattice"])
        res = {}
        for name, keep in RULES.items():
            res[name] = census(components(len(x), [(i, j) for i, j in pairs if keep(failed[i], failed[j])]))
        check_own_link(d, s, res["plain"][0], a.fixed)
        by_v.setdefault((regime, s["impact_velocity"]), []).append(res)
        print(f"{os.path.basename(os.path.normpath(d))}: failed {failed.mean():.3f} | "
              + " | ".join(f"{n}: M2/M1 {r[0]:.5f} largest {r[1]:.4f}" for n, r in res.items()))
    print("\nregime  V [m/s]  members  " + "  ".join(f"M_avr {n:6s}  largest {n:6s}" for n in RULES))
    for (reg, v), rows in sorted(by_v.items()):
        cells = "  ".join(f"{statistics.fmean(r[n][0] for r in rows):12.5f}  "
                          f"{statistics.fmean(r[n][1] for r in rows):14.4f}" for n in RULES)
        print(f"{reg:6s}  {v:7.1f}  {len(rows):7d}  {cells}")
    for reg in sorted({k[0] for k in by_v}):
        vs = sorted(v for r, v in by_v if r == reg)
        for n in RULES:
            mv = [statistics.fmean(r[n][0] for r in by_v[(reg, v)]) for v in vs]
            print(f"{reg}: V_c ({n}) = {vs[int(np.argmax(mv))]:.0f} m/s (argmax of M_avr)")


if __name__ == "__main__":
    main()
