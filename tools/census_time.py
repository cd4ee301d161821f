#!/usr/bin/python3
"""The census time's effect on a study: runs of two stores that differ only in when the census is taken
(the automatic stop against a fixed run.t_end), paired by series, velocity and member.

    tools/census_time.py AUTO_DIR FIXED_DIR

Each DIR is a study output directory or a collected store (results/parity/*: runs under store/). Runs
pair up by their key's series, velocity and member (the member's lattice rotation is the same in both
stores: it comes from the study seed). For each series and velocity both stores hold, over the members
both hold: M_avr (mean M2/M1 / m_tot, largest excluded) and the mean largest fraction at either census
time, the mean census time, and the largest change of one run's M2/M1; then V_c = argmax of each M_avr
on those velocities (the paired comparison, not the studies' own refined V_c).
"""
import glob
import json
import os
import re
import statistics
import sys

KEY = re.compile(r"^(?P<series>.+)_v(?P<v>[0-9.]+)_m(?P<m>[0-9]+)_[0-9a-f]+$")


def runs(study_dir):
    out = {}
    for f in glob.glob(os.path.join(study_dir, "runs", "*", "summary.json")) + glob.glob(
            os.path.join(study_dir, "store", "runs", "*", "summary.json")):
        k = KEY.match(os.path.basename(os.path.dirname(f)))
        if not k:
            continue
        s = json.load(open(f))
        if s.get("stop_reason") == "interrupted":
            continue
        out[(k["series"], float(k["v"]), int(k["m"]))] = s
    return out


def main(auto_dir, fixed_dir):
    a, b = runs(auto_dir), runs(fixed_dir)
    common = sorted(set(a) & set(b))
    if not common:
        raise SystemExit("no run of one store pairs with a run of the other")
    print("| series | V [km/s] | members | M_avr auto | M_avr fixed | largest auto | largest fixed "
          "| t auto [us] | t fixed [us] | max run change of M2/M1 |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    by_series = {}
    for series in sorted({k[0] for k in common}):
        rows = []
        for v in sorted({k[1] for k in common if k[0] == series}):
            ks = [k for k in common if k[0] == series and k[1] == v]
            ma = statistics.mean(a[k]["m2_over_m1"] for k in ks)
            mb = statistics.mean(b[k]["m2_over_m1"] for k in ks)
            la = statistics.mean(a[k]["largest_fraction"] for k in ks)
            lb = statistics.mean(b[k]["largest_fraction"] for k in ks)
            ta = statistics.mean(a[k]["t_end"] for k in ks) * 1e6
            tb = statistics.mean(b[k]["t_end"] for k in ks) * 1e6
            dm = max(abs(b[k]["m2_over_m1"] - a[k]["m2_over_m1"]) for k in ks)
            rows.append((v, ma, mb))
            print(f"| {series} | {v / 1e3:.3f} | {len(ks)} | {ma:.4f} | {mb:.4f} | {la:.3f} | {lb:.3f} "
                  f"| {ta:.1f} | {tb:.1f} | {dm:.4f} |")
        by_series[series] = rows
    for series, rows in by_series.items():
        va = max(rows, key=lambda r: r[1])[0]
        vb = max(rows, key=lambda r: r[2])[0]
        print(f"{series}: V_c (argmax of the paired M_avr) {va / 1e3:.3f} km/s at the automatic stop, "
              f"{vb / 1e3:.3f} km/s at the fixed t_end")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    main(sys.argv[1], sys.argv[2])
