#!/usr/bin/python3
"""Table of the sensitivity runs of tools/sensitivity.sh: M2/M1, largest fragment, fragments, t_end, wall.
    tools/sensitivity.py out/sensitivity [--md]"""
import glob
import json
import os
import sys


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "out/sensitivity"
    print("| V [km/s] | case | N | M2/M1 / m_tot | largest / m_tot | fragments | t_end [us] | wall [s] |")
    print("|---|---|---|---|---|---|---|---|")
    order = ["baseline", "a_over_1.5", "h1.1", "h1.3", "av_half", "av_1.5x", "wendland", "link1.2", "link2.4",
             "t_end_24us"]
    for vdir in sorted(glob.glob(os.path.join(root, "V*"))):
        V = os.path.basename(vdir)[1:]
        for case in order:
            f = os.path.join(vdir, case, "summary.json")
            if not os.path.exists(f):
                continue
            j = json.load(open(f))
            print(f"| {V} | {case} | {j['N']} | {j['m2_over_m1']:.4f} | {j['largest_fraction']:.4f} | "
                  f"{j['n_fragments']} | {j['t_end'] * 1e6:.1f} | {j['wall_seconds']:.0f} |")


if __name__ == "__main__":
    main()
