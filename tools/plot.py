#!/usr/bin/python3
"""Figures of a fragsph study, analogues of the paper's Figs. 1-3, as PNG and SVG.

    python3 tools/plot.py out/quick                  # fig1a fig1b fig1c fig3 into out/quick/figures/
    python3 tools/plot.py out/fig2-a0.198 out/fig2-a0.25 --fig2   # fig2: same N, different (a, D)
    python3 tools/plot.py out/quick --axis K          # M_avr against K = rho0 V^2 / Y0 instead of V
    python3 tools/plot.py --fig3 out/repro-D3mm out/repro-D4mm out/repro-D5mm --compare tests/study/table2.csv \
        --out results/repro                     # fig3 over sizes run as separate studies

fig1a: M_avr/m_tot against V (both regimes, bootstrap 95 % bands), one panel per size.
fig1b: N_avr(m/m_tot) at V_c (log-log); fig1c: N_avr at the hump above V_c.
fig2:  M_avr/m_tot against V for studies with the same N and different (a, D).
fig3:  V_c^2 - V_c^2(inf) against N with the paper-method fit lines (needs >= 3 sizes).
--fig3 SRC...: the same over sizes from several sources (study directories or table CSVs in the
       table2.csv layout): their rows are merged into <out>/table2.csv and fitted with `fragsph fit`
       (<out>/fit.json); vc_vs_N shows V_c against N with each table's eq. 16 fit, beside the rows of
       --compare (e.g. the paper's Table 2) and their fit extrapolated over the same N range.
Only matplotlib and numpy (Debian packages) are used.
"""
import argparse
import csv
import json
import os
import subprocess

import matplotlib

matplotlib.use("Agg")
# The same data give the same SVG bytes: fixed clip-path ids and no creation date, so regenerated figures
# of unchanged stores leave git clean.
matplotlib.rcParams["svg.hashsalt"] = "fragsph"
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

RHO0, Y0 = 2710.0, 337e6  # the paper's aluminum (DESIGN 5), for the K axis
MARK = {"high": ("o", "C0", r"$\dot\varepsilon_{eff} \gg 1$ ($\dot\varepsilon_0$ = 1/s)"),
        "low": ("s", "C3", r"$\dot\varepsilon_{eff} \ll 1$ ($\dot\varepsilon_0$ = 10$^6$/s)")}


def load(d):
    with open(os.path.join(d, "study.json")) as f:
        return json.load(f)


def save(fig, outdir, name):
    fig.tight_layout()
    os.makedirs(outdir, exist_ok=True)
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(outdir, f"{name}.{ext}"), dpi=150, bbox_inches="tight",
                    metadata={"Date": None} if ext == "svg" else None)
    plt.close(fig)
    print(os.path.join(outdir, name + ".png"))


def xvals(v, axis):
    v = np.asarray(v, dtype=float)
    return RHO0 * v**2 / Y0 if axis == "K" else v * 1e-3


def xlabel(axis):
    return r"$K = \rho_0 V^2 / Y_0$" if axis == "K" else "impact velocity V (km/s)"


def style(regime):
    return MARK.get(regime, ("^", "C2", regime))


def by_size(rep):
    sizes = {}
    for s in rep["series"]:
        sizes.setdefault(s["size_index"], []).append(s)
    return [sizes[k] for k in sorted(sizes)]


def fig1a(rep, outdir, axis, link=0):
    groups = by_size(rep)
    fig, axes = plt.subplots(1, len(groups), figsize=(4.2 * len(groups), 3.6), squeeze=False)
    for ax, group in zip(axes[0], groups):
        for s in group:
            L = s["links"][link]
            if not L["velocities"]:
                continue
            m, c, lab = style(s["regime"])
            x = xvals(L["velocities"], axis)
            ax.fill_between(x, L["mavr_lo"], L["mavr_hi"], color=c, alpha=0.2, lw=0)
            resolved = L.get("vc_resolved", True)
            ax.plot(x, L["mavr"], marker=m, color=c, ms=4, label=lab if resolved else lab + " ($V_c$ not resolved)")
            if "vc" in L:
                # An unresolved V_c (bootstrap interval reaching an end of the range) gets a faint line.
                ax.axvline(xvals([L["vc"]], axis)[0], color=c, ls=":", lw=1, alpha=1.0 if resolved else 0.35)
            if L.get("hump"):
                xh = xvals([L["hump"]], axis)[0]
                ax.annotate("", xy=(xh, np.interp(xh, x, L["mavr"])), xytext=(xh, 1.25 * max(L["mavr"])),
                            arrowprops=dict(arrowstyle="->", color=c))
        ax.set_title(f"N = {group[0]['N']}, D = {group[0]['D'] * 1e3:.3g} mm, link {group[0]['links'][link]['link']} a")
        ax.set_xlabel(xlabel(axis))
        ax.set_ylabel(r"$M_{avr} / m_{tot}$")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    save(fig, outdir, "fig1a" + ("_K" if axis == "K" else ""))


def fig1bc(rep, outdir, which):
    key, name, title = {"b": ("navr_at_vc", "fig1b", "at $V_c$"), "c": ("navr_at_hump", "fig1c", "at the hump")}[which]
    if not any(key in s["links"][0] for s in rep["series"]):
        print(f"{name} skipped: no series has {'a V_c' if which == 'b' else 'a hump above V_c'}")
        return
    groups = by_size(rep)
    fig, axes = plt.subplots(1, len(groups), figsize=(4.2 * len(groups), 3.6), squeeze=False)
    for ax, group in zip(axes[0], groups):
        for s in group:
            L = s["links"][0]
            if key not in L:
                continue
            m, c, lab = style(s["regime"])
            v = L["vc"] if which == "b" else L["hump"]
            g, n = np.asarray(L["navr_grid"]), np.asarray(L[key])
            keep = (n > 0) & (g >= 0.5 / s["N"])  # below one particle nothing changes
            ax.loglog(g[keep], n[keep], marker=m, color=c, ms=3, label=f"{lab}, V = {v * 1e-3:.3f} km/s")
        ax.set_title(f"N = {group[0]['N']}: " + r"$N_{avr}$ " + title)
        ax.set_xlabel(r"$m / m_{tot}$")
        ax.set_ylabel(r"$N_{avr}$ (fragments with mass $\geq m$)")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    save(fig, outdir, name)


def mark_unresolved(ax, rows, g, y):
    """Labels the V_c of regime g that the study judged unresolved (vc_<g>_resolved false) at (N, y(row))."""
    for r in rows:
        if not r.get("vc_" + g + "_resolved", True):
            ax.annotate("not resolved", (r["N"], y(r)), xytext=(6, 3), textcoords="offset points",
                        fontsize=6, color="0.3")


def fig3(rep, outdir):
    fit = rep.get("fit", {}).get("methods", {}).get("paper")
    if not fit or not fit.get("ok"):
        print("fig3 skipped: the study has no scaling fit (needs >= 3 sizes in each regime)")
        return
    vinf = fit["vc_inf"]
    fig, ax = plt.subplots(figsize=(5, 4))
    for r in rep["study"]["regimes"]:
        col = "vc_" + r
        rows = [row for row in rep["table2"] if col in row]  # a regime may miss some sizes
        N = np.array([row["N"] for row in rows], dtype=float)
        vc = np.array([row[col] for row in rows])
        m, c, lab = style(r)
        ax.loglog(N, vc**2 - vinf**2, m, color=c, mfc=c if r == "high" else "none", label=lab)
        reg = fit["regimes"][col]
        nn = np.geomspace(N.min() * 0.8, N.max() * 1.25, 50)
        lam = 1.0 / (3.0 * reg["nu"])
        # The regime's own line at the shared V_inf: its A' and the slope of its own fit.
        y = vc**2 - vinf**2
        a = np.exp(np.mean(np.log(y) + lam * np.log(N)))
        ax.loglog(nn, a * nn**-lam, "-" if r == "high" else "--", color=c)
        mark_unresolved(ax, rows, r, lambda row: row[col] ** 2 - vinf**2)
    ax.set_xlabel(r"number of particles $N_{tot}$")
    ax.set_ylabel(r"$V_c^2 - V_c^2(\infty)$ (km/s)$^2$")
    ax.set_title(rf"$V_c(\infty)$ = {vinf:.3f} km/s, $\nu$ = {fit['nu']:.3f} $\pm$ {fit['nu_err']:.3f}")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    save(fig, outdir, "fig3")


def fig2(dirs, outdir, axis):
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for k, d in enumerate(dirs):
        rep = load(d)
        for s in rep["series"]:
            L = s["links"][0]
            if not L["velocities"]:
                continue
            x = xvals(L["velocities"], axis)
            a = s["D"] / (s["N"] * 6 / np.pi) ** (1 / 3)
            ax.fill_between(x, L["mavr_lo"], L["mavr_hi"], color=f"C{k}", alpha=0.15, lw=0)
            ax.plot(x, L["mavr"], marker="os^dv"[k % 5], color=f"C{k}", ms=4,
                    label=f"D = {s['D'] * 1e3:.3g} mm (a ~ {a * 1e3:.3g} mm), N = {s['N']}")
    ax.set_xlabel(xlabel(axis))
    ax.set_ylabel(r"$M_{avr} / m_{tot}$")
    ax.set_title("same N, different (a, D)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    save(fig, outdir, "fig2")


def read_rows(src):
    """Table rows (dicts of floats) of a study directory's study.json or of a table CSV."""
    if os.path.isdir(src):
        return [{k: float(v) for k, v in row.items()} for row in load(src)["table2"]]
    with open(src) as f:
        return [{k: float(v) for k, v in row.items() if v != ""} for row in csv.DictReader(f)]


def run_fit(fragsph, table):
    out = subprocess.run([fragsph, "fit", table], capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit(f"fragsph fit {table} failed: {out.stderr.strip()}")
    return json.loads(out.stdout)


def fig3_merged(srcs, outdir, fragsph, compare, compare_label):
    rows = sorted((r for s in srcs for r in read_rows(s)), key=lambda r: r["N"])
    dup = sorted({int(a["N"]) for a, b in zip(rows, rows[1:]) if a["N"] == b["N"]})
    if dup:
        raise SystemExit(f"--fig3: N = {dup} appears in more than one source")
    # A regime is a column if any size has it; a size it was not measured at has empty cells there.
    regimes = [c[3:] for c in ("vc_high", "vc_low") if any(c in r for r in rows)]
    cols = ["N", "D_mm"] + [c for g in regimes for c in ("vc_" + g, "vc_" + g + "_err", "vc_" + g + "_resolved")]
    os.makedirs(outdir, exist_ok=True)
    table = os.path.join(outdir, "table2.csv")
    with open(table, "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(cols)
        for r in rows:
            def cell(c):
                if c == "N":
                    return int(r["N"])
                if c.endswith("_resolved"):
                    return int(r.get(c, 1)) if c[: -len("_resolved")] in r else ""
                return r.get(c, "")
            w.writerow([cell(c) for c in cols])
    fit = run_fit(fragsph, table)
    with open(os.path.join(outdir, "fit.json"), "w") as f:
        json.dump(fit, f, indent=2)
    print(table, os.path.join(outdir, "fit.json"))
    fig3({"fit": fit, "table2": rows, "study": {"regimes": regimes}}, outdir)
    # V_c against N beside a reference table: the comparison the fit extrapolates.
    # Each table's own eq. 16 fit (paper procedure) is drawn over the whole N range, so the reference's fit
    # extrapolated to our sizes can be read off.
    fig, ax = plt.subplots(figsize=(5, 4))
    ref = read_rows(compare) if compare else []
    ref_fit = run_fit(fragsph, compare) if compare else {}
    allN = [r["N"] for r in rows + ref]
    nn = np.geomspace(min(allN) * 0.8, max(allN) * 1.25, 80)

    def curve(f, g, **kw):
        reg = f.get("methods", {}).get("paper", {}).get("regimes", {}).get("vc_" + g)
        if reg and reg.get("nu"):
            ax.plot(nn, np.sqrt(reg["vc_inf"] ** 2 + reg["A"] * nn ** (-1.0 / (3.0 * reg["nu"]))), **kw)

    for g in regimes:
        m, c, lab = style(g)
        own = [r for r in rows if "vc_" + g in r]
        N = np.array([r["N"] for r in own])
        ax.errorbar(N, [r["vc_" + g] for r in own], yerr=[r.get("vc_" + g + "_err", 0.0) for r in own],
                    fmt=m, color=c, mfc=c if g == "high" else "none", capsize=3, label="fragsph, " + lab)
        curve(fit, g, color=c, lw=1, ls="-" if g == "high" else "--")
        mark_unresolved(ax, own, g, lambda row: row["vc_" + g])
        if ref:
            ax.plot([r["N"] for r in ref], [r["vc_" + g] for r in ref], m, color="0.5",
                    mfc="0.5" if g == "high" else "none", label=f"{compare_label}, {g}")
            curve(ref_fit, g, color="0.5", lw=1, ls="-" if g == "high" else "--")
    ax.set_xscale("log")
    ax.set_xlabel(r"number of particles $N_{tot}$")
    ax.set_ylabel(r"$V_c$ (km/s)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=6)
    save(fig, outdir, "vc_vs_N")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("dirs", nargs="+", help="study output directories (with study.json); with --fig3 also CSVs")
    p.add_argument("--fig2", action="store_true", help="overlay the studies as the paper's Fig. 2")
    p.add_argument("--fig3", action="store_true", help="fig3 over the sizes of several studies or tables")
    p.add_argument("--compare", help="with --fig3: a table CSV (e.g. the paper's Table 2) to show beside")
    p.add_argument("--compare-label", default="reference", help="with --compare: its legend label")
    p.add_argument("--fragsph", default="build/fragsph", help="with --fig3: the fragsph binary that fits")
    p.add_argument("--axis", choices=["V", "K"], default="V", help="abscissa of fig1a/fig2")
    p.add_argument("--out", help="figure directory (default: <first dir>/figures)")
    a = p.parse_args()
    outdir = a.out or os.path.join(a.dirs[0] if os.path.isdir(a.dirs[0]) else ".", "figures")
    if a.fig2:
        fig2(a.dirs, outdir, a.axis)
        return
    if a.fig3:
        fig3_merged(a.dirs, outdir, a.fragsph, a.compare, a.compare_label)
        return
    rep = load(a.dirs[0])
    fig1a(rep, outdir, a.axis)
    fig1bc(rep, outdir, "b")
    fig1bc(rep, outdir, "c")
    fig3(rep, outdir)


if __name__ == "__main__":
    main()
