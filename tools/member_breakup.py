#!/usr/bin/env python3
"""Each member's break-up velocity, with its lattice rotation: does the orientation set where a sphere breaks?

The members of a study differ only by the lattice's rotation about the body's axis (`body.rotation` in
each run's deck). For each store (a study's out folder, or results/parity/NAME/store), regime and member,
this reports the rotation [deg] and the break-up velocity: where that member's largest fragment first
falls below one half of the mass (`largest_fraction` in summary.json), interpolated linearly between the
member's velocities, as tools/parity_table.py does for the ensemble mean. A member whose largest fragment
never falls below one half on the measured grid shows `>` the top velocity; one that starts below shows
`<` the lowest. The last line of each regime gives the members' mean and standard deviation.

    tools/member_breakup.py STORE...
"""
import collections
import glob
import json
import math
import os
import re
import statistics
import sys


def rotation_deg(deck):
    """body.rotation [rad] from a resolved run deck (the one value the members differ by)."""
    in_body = False
    with open(deck) as fh:
        for line in fh:
            s = line.strip()
            if s.startswith("["):
                in_body = s == "[body]"
            elif in_body and s.startswith("rotation ="):
                return math.degrees(float(s.split("=", 1)[1].split("#")[0]))
    return 0.0


def crossing(points):
    """First velocity where the largest fraction falls below 1/2 (interpolated), or a bound as text."""
    pts = sorted(points)
    if pts[0][1] < 0.5:
        return None, f"< {pts[0][0] / 1e3:.3f}"
    for (v0, l0), (v1, l1) in zip(pts, pts[1:]):
        if l0 >= 0.5 > l1:
            v = v0 + (v1 - v0) * (l0 - 0.5) / (l0 - l1)
            return v, f"{v / 1e3:.3f}"
    return None, f"> {pts[-1][0] / 1e3:.3f}"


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


def main(stores):
    if not stores:
        sys.exit(__doc__)
    for store in stores:
        data = load(store)
        if not data:
            sys.exit(f"member_breakup.py: {store}: no finished study runs under runs/")
        print(f"{store}\n\n| regime | member | rotation [deg] | velocities | break-up [km/s] |\n|---|---|---|---|---|")
        for regime in sorted(data):
            found = []
            for member in sorted(data[regime]):
                rot, pts = data[regime][member]
                v, text = crossing(pts)
                if v is not None:
                    found.append(v)
                print(f"| {regime} | {member} | {rot:.2f} | {len(pts)} | {text} |")
            if found:
                sd = statistics.stdev(found) if len(found) > 1 else 0.0
                print(f"| {regime} | mean of {len(found)} | | | {statistics.mean(found) / 1e3:.3f} ± {sd / 1e3:.3f} |")
        print()


if __name__ == "__main__":
    main(sys.argv[1:])
