#!/usr/bin/python3
"""The ablation table of docs/parity.md from the parity studies' outputs.

    tools/parity_table.py LABEL=STUDY_DIR [LABEL=STUDY_DIR ...]

For each study (a `fragsph study` output directory: study.json, and runs/ for the cost; or a collected
store of results/parity/, with its runs under store/) and each series,
one row: V_c with its bootstrap sd (link 1.5 a) and whether the study judged it resolved, the peak height
of M_avr/m_tot, the break-up velocity (where the mean largest fragment first falls below one half of the
mass, interpolated), V_c at the links 1.2 a and 2.4 a, and the median core-seconds per run (each run is one
thread: its wall seconds).
"""
import glob
import json
import os
import statistics
import sys


def breakup(velocities, largest, below=0.5):
    """First velocity where the largest fraction falls below `below`, interpolated; None if it never does."""
    pts = sorted(zip(velocities, largest))
    for (v0, l0), (v1, l1) in zip(pts, pts[1:]):
        if l0 >= below > l1:
            return v0 + (v1 - v0) * (l0 - below) / (l0 - l1)
    return None


def cost(study_dir):
    walls = []
    # A study's output directory, or a collected one (results/parity/*: the runs under store/).
    for f in glob.glob(os.path.join(study_dir, "runs", "*", "summary.json")) + glob.glob(
            os.path.join(study_dir, "store", "runs", "*", "summary.json")):
        s = json.load(open(f))
        if s.get("stop_reason") != "interrupted":
            walls.append(s["wall_seconds"])
    return statistics.median(walls) if walls else float("nan"), len(walls)


def main(args):
    print("| case | N | regime | V_c [km/s] | peak M_avr/m_tot | break-up [km/s] | V_c at 1.2 a / 2.4 a | core-s per run (runs) |")
    print("|---|---|---|---|---|---|---|---|")
    for arg in args:
        label, d = arg.split("=", 1)
        rep = json.load(open(os.path.join(d, "study.json")))
        c, n = cost(d)
        for s in rep["series"]:
            by_link = {L["link"]: L for L in s["links"]}
            L = s["links"][0]
            resolved = L.get("vc_resolved", True)
            vc = f"{L['vc'] / 1e3:.3f} ± {L['vc_err'] / 1e3:.3f}" + ("" if resolved else " (not resolved)")
            peak = max(L["mavr"])
            b = breakup(L["velocities"], L["largest"])
            others = " / ".join(f"{by_link[k]['vc'] / 1e3:.3f}" if k in by_link else "–" for k in (1.2, 2.4))
            print(f"| {label} | {s['N']} | {s['regime']} | {vc} | {peak:.3f} | "
                  f"{'%.3f' % (b / 1e3) if b else '–'} | {others} | {'%.0f (%d)' % (c, n) if n else '–'} |")


if __name__ == "__main__":
    main(sys.argv[1:])
