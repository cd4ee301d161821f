#!/usr/bin/python3
"""Figures of docs/verification.md.

    tools/plot_verification.py taylor OUT.png RUN_DIR_A:a[m] [RUN_DIR_B:a[m] ...]
        final Taylor-bar profiles (radius of the outermost sites against x) from each run's last VTU
    tools/plot_verification.py two-wave OUT.png PROFILE.txt
        the two-wave stress profile printed by FRAGSPH_PRINT_PROFILE=1 build/tests/solver_tests
        --gtest_filter='TwoWaves*' (lines "X[m] -sigma_xx[Pa]")
"""
import glob
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import meshio  # noqa: E402
import numpy as np  # noqa: E402


def taylor(out, runs):
    fig, ax = plt.subplots(figsize=(6.4, 3.2))
    for spec in runs:
        d, a = spec.rsplit(":", 1)
        a = float(a)
        m = meshio.read(sorted(glob.glob(os.path.join(d, "particles_*.vtu")))[-1])
        x, r = m.points[:, 0], np.hypot(m.points[:, 1], m.points[:, 2])
        bins = np.arange(x.min(), x.max() + a, a)
        k = np.digitize(x, bins)
        xs = [x[k == i].mean() for i in np.unique(k)]
        rs = [r[k == i].max() + 0.5 * a for i in np.unique(k)]
        ax.plot(1e3 * (np.array(xs) - x.min() + 0.5 * a), 1e3 * np.array(rs), label=f"a = {a * 1e3:.1f} mm")
    ax.axhline(3.2, color="0.7", lw=0.8, ls=":")
    ax.axvline(26.54, color="k", lw=0.8, ls="--", label="reference length (26.52 / 26.56 mm)")
    ax.plot([0], [11.155 / 2], "k*", ms=9, label="reference foot radius (11.15 / 11.16 mm / 2)")
    ax.set_xlabel("distance from the wall x [mm]")
    ax.set_ylabel("outer radius [mm]")
    ax.set_title("Taylor bar, 42CrMo4 at 287 m/s, t = 80 µs")
    ax.set_ylim(0, 7)
    ax.legend(fontsize=7)
    fig.savefig(out, dpi=150, bbox_inches="tight")


def two_wave(out, profile):
    X, s = np.loadtxt(profile, unpack=True)
    fig, ax = plt.subplots(figsize=(6.4, 3.2))
    ax.plot(1e3 * X, 1e-9 * s, "b-")
    ax.axhline(0.7089, color="r", ls="--", lw=0.8, label="HEL with the EOS (0.709 GPa)")
    ax.axhline(3.147, color="g", ls="--", lw=0.8, label="plastic state, jump conditions (3.147 GPa)")
    ax.set_xlabel("Lagrangian position X [mm]")
    ax.set_ylabel(r"$-\sigma_{xx}$ [GPa]")
    ax.set_title("Elastic-perfectly-plastic Al slab at 0.2 km/s, t = 5 µs")
    ax.legend(fontsize=7)
    fig.savefig(out, dpi=150, bbox_inches="tight")


if __name__ == "__main__":
    kind, out = sys.argv[1], sys.argv[2]
    os.makedirs(os.path.dirname(out) or ".", exist_ok=True)
    taylor(out, sys.argv[3:]) if kind == "taylor" else two_wave(out, sys.argv[3])
