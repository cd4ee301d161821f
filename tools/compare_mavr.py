#!/usr/bin/env python3
"""M_avr of two studies of the same plan, velocity by velocity, in units of the reference's bootstrap error.

For each series both studies have (D, regime) and each velocity both measured, at one link: the reference's
M_avr/m_tot with its bootstrap standard error, the other's, and the difference in the reference's error
(|d| / err_ref) and in the combined one (|d| / sqrt(err_ref^2 + err^2)). Then the worst of each, how many
velocities lie within one reference error, and both V_c. Used for the physics checks of a numerical option
against its default (docs/performance.md, "Single-precision pair factors").

  tools/compare_mavr.py REF_STUDY OTHER_STUDY [--link 1.5]    # a study folder or its study.json
"""
import argparse
import json
import math
import pathlib
import sys


def load(path):
    p = pathlib.Path(path)
    if p.is_dir():
        p = p / "study.json"
    if not p.is_file():
        sys.exit(f"compare_mavr.py: {p}: no study.json")
    return json.loads(p.read_text())


def series_at(study, link):
    """{label: link entry} for the series at the given link."""
    out = {}
    for s in study["series"]:
        for entry in s["links"]:
            if abs(entry["link"] - link) < 1e-9:
                out[s["label"]] = entry
    return out


def compare(ref, other, link):
    """Rows (label, v, m_ref, e_ref, m, e, in_ref, in_comb) and per-series V_c pairs."""
    a, b = series_at(ref, link), series_at(other, link)
    rows, vcs = [], []
    for label in sorted(set(a) & set(b)):
        ea, eb = a[label], b[label]
        at_b = {v: k for k, v in enumerate(eb["velocities"])}
        for k, v in enumerate(ea["velocities"]):
            if v not in at_b:
                continue
            q = at_b[v]
            m_ref, e_ref, m, e = ea["mavr"][k], ea["mavr_err"][k], eb["mavr"][q], eb["mavr_err"][q]
            d = abs(m - m_ref)
            comb = math.hypot(e_ref, e)
            in_ref = d / e_ref if e_ref > 0 else (0.0 if d == 0 else math.inf)
            in_comb = d / comb if comb > 0 else (0.0 if d == 0 else math.inf)
            rows.append((label, v, m_ref, e_ref, m, e, in_ref, in_comb))
        vcs.append((label, ea["vc"], ea["vc_err"], eb["vc"], eb["vc_err"]))
    return rows, vcs


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("ref")
    ap.add_argument("other")
    ap.add_argument("--link", type=float, default=1.5, help="link length in lattice periods (default 1.5)")
    args = ap.parse_args(argv)
    rows, vcs = compare(load(args.ref), load(args.other), args.link)
    if not rows:
        sys.exit("compare_mavr.py: no common series and velocity")
    print(f"link {args.link} a: {args.ref} (reference) against {args.other}\n")
    print("| series | V [m/s] | M_avr/m_tot, reference | other | abs(d) / err_ref | abs(d) / err_comb |")
    print("|---|---|---|---|---|---|")
    for label, v, m_ref, e_ref, m, e, r, c in rows:
        print(f"| {label} | {v:.0f} | {m_ref:.5f} ± {e_ref:.5f} | {m:.5f} ± {e:.5f} | {r:.2f} | {c:.2f} |")
    within = sum(1 for row in rows if row[6] <= 1.0)
    print(f"\n{len(rows)} velocities: {within} within one reference error; worst {max(r[6] for r in rows):.2f} "
          f"reference errors, {max(r[7] for r in rows):.2f} combined")
    for label, va, ea, vb, eb in vcs:
        print(f"{label}: V_c {va:.0f} ± {ea:.0f} (reference) and {vb:.0f} ± {eb:.0f} m/s")


if __name__ == "__main__":
    main(sys.argv[1:])
