#!/usr/bin/python3
"""Taylor-bar measures from a run's last VTU snapshot: final length, foot diameter, peak plastic strain.

Length: x_max - x_min + a (the end sites sit half a period inside the faces). Foot diameter: twice the
largest distance from the bar axis of the sites within one period of the wall, plus a. Both are exact
for the initial lattice in the axial direction; radially the lattice circle is resolved to about a/2.
    tools/taylor.py out/taylor-bar [--lattice 0.4e-3] [--json]
"""
import argparse
import glob
import json
import os

import meshio
import numpy as np


def measures(run_dir, a):
    last = sorted(glob.glob(os.path.join(run_dir, "particles_*.vtu")))[-1]
    m = meshio.read(last)
    x, y, z = m.points[:, 0], m.points[:, 1], m.points[:, 2]
    eps = m.point_data["plastic_strain"]
    r = np.hypot(y, z)
    foot = x < x.min() + a
    return {"snapshot": os.path.basename(last), "length_mm": 1e3 * (x.max() - x.min() + a),
            "foot_diameter_mm": 1e3 * (2 * r[foot].max() + a), "peak_plastic_strain": float(eps.max())}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--lattice", type=float, default=0.4e-3, help="lattice period a [m]")
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args()
    res = measures(a.run_dir, a.lattice)
    if a.json:
        print(json.dumps(res))
    else:
        print(f"final length {res['length_mm']:.2f} mm (DynELA 26.52, Abaqus 26.56)")
        print(f"foot diameter {res['foot_diameter_mm']:.2f} mm (11.15, 11.16)")
        print(f"peak plastic strain {res['peak_plastic_strain']:.3f} (1.78, 1.81)")


if __name__ == "__main__":
    main()
