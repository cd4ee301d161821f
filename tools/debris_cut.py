#!/usr/bin/env python3
"""V_c when the smallest fragments are left out of the moments: a debris cut in the fragment rule.

The paper's fragment rule is unknown (docs/parity.md); a rule may ignore debris below some size. For each
store (a study's out folder, or results/parity/NAME/store) and regime, this recomputes every run's
(M2/M1)/m_tot at the link 1.5 a from its stored fragment sizes (`fragments.json`), leaving out the largest
fragment (as the study does) and every fragment below the cut, averages over the members at each velocity
(M_avr) and reports the argmax (V_c) with the peak height, one column per cut. The particles of a lattice
body have equal masses, so sizes in particles give the mass moments. The uncut column is the study's
own M_avr. Cuts: `pK` leaves out fragments of fewer than K particles (a cut tied to the resolution),
`fX` those below X of the body's mass (a cut that is not).

    tools/debris_cut.py [--cut p2 --cut f1e-3 ...] [--link 1.5] STORE...
"""
import argparse
import collections
import glob
import json
import os
import re
import sys

DEFAULT_CUTS = ["p2", "p5", "p10", "f1e-3", "f3e-3"]


def parse_cut(c):
    if re.fullmatch(r"p\d+", c):
        return c, int(c[1:]), 0.0
    if re.fullmatch(r"f[0-9.eE+-]+", c):
        return c, 0, float(c[1:])
    sys.exit(f"debris_cut.py: --cut {c}: expected pK (K particles) or fX (X of the mass)")


def m21(sizes, n, kmin, fmin):
    """(M2/M1)/m_tot without the largest fragment and without fragments below the cut."""
    frags = sorted((s for s, c in sizes for _ in range(c)), reverse=True)
    rest = [s for s in frags[1:] if s >= kmin and s >= fmin * n]
    m1 = sum(rest)
    return sum(s * s for s in rest) / m1 / n if m1 > 0 else 0.0


def load(store, link):
    """{regime: {velocity: [sizes of each member]}} and N."""
    data = collections.defaultdict(lambda: collections.defaultdict(list))
    n_part = None
    for f in sorted(glob.glob(os.path.join(store, "runs", "*", "fragments.json"))):
        run = os.path.dirname(f)
        m = re.search(r"_(high|low)_v([\d.]+)_m\d+_", os.path.basename(run))
        if not m or not os.path.exists(os.path.join(run, "summary.json")):
            continue  # not a study run, or not finished
        with open(os.path.join(run, "summary.json")) as fh:
            n_part = json.load(fh)["N"]
        with open(f) as fh:
            links = json.load(fh)["links"]
        hit = [L for L in links if abs(L["link"] - link) < 1e-9]
        if not hit:
            sys.exit(f"debris_cut.py: {f}: no link {link}")
        data[m.group(1)][float(m.group(2))].append(hit[0]["sizes"])
    return n_part, data


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cut", action="append", help="pK or fX (repeatable); default: " + " ".join(DEFAULT_CUTS))
    ap.add_argument("--link", type=float, default=1.5, help="the link [lattice periods] whose sizes are used")
    ap.add_argument("stores", nargs="+")
    a = ap.parse_args()
    cuts = [("none", 0, 0.0)] + [parse_cut(c) for c in (a.cut or DEFAULT_CUTS)]
    print("| store | N | regime | " + " | ".join(f"V_c, {c[0]} [km/s] (peak)" for c in cuts) + " |")
    print("|---|---|---|" + "---|" * len(cuts))
    for st in a.stores:
        n, data = load(st, a.link)
        if n is None:
            sys.exit(f"debris_cut.py: {st}: no finished study runs with fragments.json")
        name = os.path.basename(os.path.normpath(st.rstrip("/").removesuffix("/store")))
        for reg in ("high", "low"):
            if reg not in data:
                continue
            vs = sorted(data[reg])
            cells = []
            for _, k, f in cuts:
                mavr = [sum(m21(s, n, k, f) for s in data[reg][v]) / len(data[reg][v]) for v in vs]
                i = max(range(len(vs)), key=lambda t: mavr[t])
                cells.append(f"{vs[i] / 1e3:.3f} ({mavr[i]:.3f})")
            print(f"| {name} | {n} | {reg} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
