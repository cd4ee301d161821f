#!/usr/bin/env python3
"""Each member's break-up velocity, with its lattice rotation: does the orientation set where a sphere breaks?

The members of a study differ only by the lattice's rotation about the body's axis (`body.rotation` in
each run's deck). For each store (a study's out folder, or results/parity/NAME/store), regime and member,
this reports the rotation [deg] and the break-up velocity: where that member's largest fragment first
falls below one half of the mass (`largest_fraction` in summary.json), interpolated linearly between the
member's velocities, as tools/parity_table.py does for the ensemble mean. A member whose largest fragment
never falls below one half on the measured grid shows `>` the top velocity; one that starts below shows
`<` the lowest. The last line of each regime gives the members' mean and standard deviation.
The column "from aligned" folds the rotation onto [0, 45] deg: a cubic lattice repeats every 90 deg, and
the mirror y -> -y maps the problem (sphere, impact along x, plane x = 0) onto itself with the rotation
turned to -theta, so theta and 90 - theta deg are mirror images (the default sphere at 0.9 km/s gives the same
largest fraction, 0.678086, at 20 and 70 deg; docs/studies.md, "Ensembles").
`--below F` moves the threshold from one half to F: an aligned lattice can split the sphere into a
piece just over one half and one of ~0.4 (docs/parity.md, "Ensembles of small rotations"), which one
half does not see and 0.75 does.
`--bands E0,E1,...` adds one table over all the stores: for each particle count N and regime, the mean
break-up of the members whose angle from alignment lies in [E_k, E_k+1), with their number (docs/parity.md,
"Break-up against the angle from alignment").

    tools/member_breakup.py [--below 0.5] [--bands 0,1.5,2.6,4,5,8,19,22,33] STORE...
"""
import argparse
import collections
import glob
import json
import math
import os
import re
import statistics
import sys
import tomllib

from parity_table import breakup


def rotation_deg(deck):
    """body.rotation [rad] from a resolved run deck (the one value the members differ by)."""
    with open(deck, "rb") as fh:
        return math.degrees(tomllib.load(fh).get("body", {}).get("rotation", 0.0))


def from_aligned(deg):
    """The rotation's distance from the nearest aligned orientation [deg], in [0, 45]."""
    t = deg % 90.0
    return min(t, 90.0 - t)


def crossing(points, below=0.5):
    """The member's break-up (parity_table.breakup) and its text, or a bound where the grid misses it."""
    pts = sorted(points)
    if pts[0][1] < below:
        return None, f"< {pts[0][0] / 1e3:.3f}"
    v = breakup([p[0] for p in pts], [p[1] for p in pts], below)
    return (v, f"{v / 1e3:.3f}") if v is not None else (None, f"> {pts[-1][0] / 1e3:.3f}")


def load(store):
    """{regime: {member: (rotation_deg, [(velocity, largest_fraction)])}}."""
    data = collections.defaultdict(dict)
    for f in sorted(glob.glob(os.path.join(store, "runs", "*", "summary.json"))):
        run = os.path.dirname(f)
        m = re.search(r"_(high|low)_v([\d.]+)_m(\d+)_", os.path.basename(run))
        if not m:
            continue
        with open(f) as fh:
            s = json.load(fh)
        if s.get("stop_reason") == "interrupted":
            continue
        regime, v, member = m.group(1), float(m.group(2)), int(m.group(3))
        rot, pts = data[regime].get(member, (rotation_deg(os.path.join(run, "deck.toml")), []))
        pts.append((v, s["largest_fraction"]))
        data[regime][member] = (rot, pts)
    return data


def store_n(store):
    """The particle count of a store's runs (summary.json "N"), or None."""
    for f in glob.glob(os.path.join(store, "runs", "*", "summary.json")):
        with open(f) as fh:
            return json.load(fh).get("N")
    return None


def band_table(found, edges):
    """Markdown: mean break-up [km/s] (members) per angle band, a row per (N, regime)."""
    head = " | ".join(f"{a:g}–{b:g}°" for a, b in zip(edges, edges[1:]))
    lines = [f"| N, regime | {head} |", "|---" * len(edges) + "|"]
    for (n, regime), members in sorted(found.items()):
        cells = []
        for a, b in zip(edges, edges[1:]):
            vs = [v for ang, v in members if a <= ang < b]
            cells.append(f"{statistics.mean(vs) / 1e3:.3f} ({len(vs)})" if vs else "–")
        lines.append(f"| {n}, {regime} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def main(argv):
    ap = argparse.ArgumentParser(description="each member's break-up velocity with its lattice rotation")
    ap.add_argument("--below", type=float, default=0.5, help="largest fraction that counts as broken up")
    ap.add_argument("--bands", help="comma-separated increasing edges [deg] of the angle from alignment")
    ap.add_argument("stores", nargs="+")
    args = ap.parse_args(argv)
    if not 0.0 < args.below < 1.0:
        sys.exit(f"member_breakup.py: --below {args.below}: expected a fraction in (0, 1)")
    edges = None
    if args.bands is not None:
        try:
            edges = [float(e) for e in args.bands.split(",")]
        except ValueError:
            edges = []
        if len(edges) < 2 or any(b <= a for a, b in zip(edges, edges[1:])):
            sys.exit(f"member_breakup.py: --bands {args.bands}: expected two or more increasing angles")
    by_band = collections.defaultdict(list)
    for store in args.stores:
        data = load(store)
        if not data:
            sys.exit(f"member_breakup.py: {store}: no finished study runs under runs/")
        print(f"{store} (largest below {args.below:g})\n\n| regime | member | rotation [deg] | from aligned [deg] | velocities | break-up [km/s] |\n|---|---|---|---|---|---|")
        for regime in sorted(data):
            found = []
            for member in sorted(data[regime]):
                rot, pts = data[regime][member]
                v, text = crossing(pts, args.below)
                if v is not None:
                    found.append(v)
                    by_band[(store_n(store), regime)].append((from_aligned(rot), v))
                print(f"| {regime} | {member} | {rot:.2f} | {from_aligned(rot):.2f} | {len(pts)} | {text} |")
            if found:
                sd = statistics.stdev(found) if len(found) > 1 else 0.0
                print(f"| {regime} | mean of {len(found)} | | | | {statistics.mean(found) / 1e3:.3f} ± {sd / 1e3:.3f} |")
        print()
    if edges:
        print(band_table(by_band, edges))


if __name__ == "__main__":
    main(sys.argv[1:])
