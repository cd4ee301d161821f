#!/usr/bin/python3
"""Side by side with PySPH (python3-pysph): the same sphere, the same scheme, the same machine, one run.

PySPH: two of the paper's spheres (simple cubic lattice a = 0.198 mm, D = 6.35 mm, N = 17269 each) meet
head-on at +-V/2, which is the paper's sphere on a rigid wall by symmetry. fragsph: one sphere on its
symmetry plane (`fragsph run --set body.diameter=6.35 mm`), which is the same problem.

Both use a cubic spline with h = 1.2 a, one rate evaluation per step (PySPH's PEC integrator,
fragsph's predictor-corrector), the Mie-Grueneisen EOS, the velocity gradient, a radial return to the yield
surface, continuity, the Jaumann/Hooke stress rate, momentum with stress, Monaghan viscosity and the
energy equation. Each code is timed at two step counts and the throughput is taken from the difference, so
that set-up (PySPH's code generation and compilation, fragsph's lattice and first list build) cancels.
Throughput is particle-steps per second of each code's own particles, thread for thread.

    bench/peer_pysph.py [--fragsph build/fragsph] [--threads 1 2] [--steps 40 140]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np

try:
    from pysph.sph.equation import Equation
except ImportError:  # PySPH is only needed by this benchmark, so setup.sh does not install it
    sys.exit("bench/peer_pysph.py: PySPH is not installed; apt-get install python3-pysph")

A = 0.198e-3  # lattice period [m]
D = 6.35e-3  # sphere diameter [m]
V = 600.0  # impact speed on the wall = closing speed / 2 [m/s]
RHO0, C0, S, GAMMA0 = 2710.0, 5328.0, 1.34, 2.0  # the al-myagkov preset of fragsph
G, Y0 = 27.3e9, 337e6
DT = 6.0e-9  # fragsph's stable step for this sphere at 0.6 km/s is 6.7 ns


class MieGruneisen(Equation):
    """p(rho, e) in the LS-DYNA form that fragsph uses (compression branch and tension branch)."""

    def loop(self, d_idx, d_p, d_rho, d_e, d_cs):
        mu = d_rho[d_idx] / 2710.0 - 1.0
        rc2 = 2710.0 * 5328.0 * 5328.0
        ph = rc2 * mu
        if mu > 0:
            den = 1.0 - (1.34 - 1.0) * mu
            ph = rc2 * mu * (1.0 + (1.0 - 0.5 * 2.0) * mu) / (den * den)
        d_p[d_idx] = ph + 2.0 * 2710.0 * d_e[d_idx]
        d_cs[d_idx] = 5328.0

class VonMises3D(Equation):
    """Radial return of the deviatoric stress to the von Mises surface (perfect plasticity, Y0)."""

    def loop(self, d_idx, d_s00, d_s01, d_s02, d_s11, d_s12, d_s22):
        s22 = -d_s00[d_idx] - d_s11[d_idx]
        j2 = 0.5 * (d_s00[d_idx] * d_s00[d_idx] + d_s11[d_idx] * d_s11[d_idx] + s22 * s22) + \
            d_s01[d_idx] * d_s01[d_idx] + d_s02[d_idx] * d_s02[d_idx] + d_s12[d_idx] * d_s12[d_idx]
        y2 = 337e6 * 337e6
        if 3.0 * j2 > y2:
            f = sqrt(y2 / (3.0 * j2))
            d_s00[d_idx] *= f
            d_s01[d_idx] *= f
            d_s02[d_idx] *= f
            d_s11[d_idx] *= f
            d_s12[d_idx] *= f
            d_s22[d_idx] *= f


def sphere_lattice():
    """The sites of fragsph's make_sphere: a simple cubic lattice, a site at the centre, |r| <= D/2."""
    n = int(np.ceil(D / 2 / A)) + 1
    k = np.arange(-n, n + 1) * A
    x, y, z = (c.ravel() for c in np.meshgrid(k, k, k, indexing="ij"))
    keep = x * x + y * y + z * z <= (D / 2) ** 2 * (1 + 1e-12)
    return x[keep], y[keep], z[keep]


def pysph_throughput(threads, n1, n2):
    """Runs PySPH to n2 steps in this process and returns (N, particle-steps/s between steps n1 and n2)."""
    from pysph.base.kernels import CubicSpline
    from pysph.base.utils import get_particle_array
    from pysph.solver.application import Application
    from pysph.solver.solver import Solver
    from pysph.sph.basic_equations import ContinuityEquation, MonaghanArtificialViscosity, VelocityGradient3D
    from pysph.sph.equation import Group
    from pysph.sph.integrator import PECIntegrator
    from pysph.sph.integrator_step import SolidMechStep
    from pysph.sph.solid_mech.basic import (EnergyEquationWithStress, HookesDeviatoricStressRate,
                                            MomentumEquationWithStress)

    def sphere(name, shift, u):
        x, y, z = sphere_lattice()
        x = x + shift
        n = x.size
        pa = get_particle_array(name=name, x=x, y=y, z=z, h=np.full(n, 1.2 * A), m=np.full(n, RHO0 * A ** 3),
                                rho=np.full(n, RHO0), cs=np.full(n, C0), u=np.full(n, u))
        for p in ("e v00 v01 v02 v10 v11 v12 v20 v21 v22 r00 r01 r02 r11 r12 r22 s00 s01 s02 s11 s12 s22 "
                  "as00 as01 as02 as11 as12 as22 s000 s010 s020 s110 s120 s220 arho au av aw ax ay az ae "
                  "rho0 u0 v0 w0 x0 y0 z0 e0").split():
            pa.add_property(p)
        pa.add_constant("G", G)
        # MomentumEquationWithStress carries Monaghan's artificial stress; its tensors r_ab stay zero here
        # (fragsph has none), but the term is evaluated, as in PySPH's own impact3d example.
        pa.add_constant("n", 4)
        pa.add_constant("wdeltap", CubicSpline(dim=3).kernel(rij=A, h=1.2 * A))
        return pa

    times = {}

    class HeadOn(Application):
        def create_particles(self):
            gap = D / 2 + A / 2  # the lowest sites half a period from the contact plane, as in fragsph
            return [sphere("left", -gap, V), sphere("right", gap, -V)]

        def create_solver(self):
            kernel = CubicSpline(dim=3)
            integrator = PECIntegrator(left=SolidMechStep(), right=SolidMechStep())
            solver = Solver(kernel=kernel, dim=3, integrator=integrator, dt=DT, tf=n2 * DT * (1 - 1e-9),
                            adaptive_timestep=False)
            solver.set_print_freq(10 ** 9)
            solver.set_disable_output(True)
            return solver

        def create_equations(self):
            both = ["left", "right"]
            rates = []
            for d in both:
                rates += [ContinuityEquation(dest=d, sources=both),
                          MomentumEquationWithStress(dest=d, sources=both),
                          EnergyEquationWithStress(dest=d, sources=both, alpha=1.0, beta=2.0, eta=0.1),
                          MonaghanArtificialViscosity(dest=d, sources=both, alpha=1.0, beta=2.0),
                          HookesDeviatoricStressRate(dest=d, sources=None)]
            state = []
            for d in both:
                state += [MieGruneisen(dest=d, sources=None), VelocityGradient3D(dest=d, sources=[d]),
                          VonMises3D(dest=d, sources=None)]
            return [Group(equations=state), Group(equations=rates)]

        def post_step(self, solver):
            times[solver.count + 1] = time.perf_counter()  # the solver counts the step after its callbacks

    os.environ["OMP_NUM_THREADS"] = str(threads)
    out = tempfile.mkdtemp(prefix="peer_pysph_")
    app = HeadOn(fname="headon", output_dir=out)
    args = ["--disable-output", "-q", "-d", out]
    if threads > 1:
        args.append("--openmp")
    app.run(args)
    n = sum(pa.get_number_of_particles() for pa in app.particles)
    return n, n * (n2 - n1) / (times[n2] - times[n1])


def fragsph_throughput(binary, threads, n1, n2):
    """Runs fragsph to n1 and to n2 steps; particle-steps/s from the difference of the run wall times."""
    walls = {}
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    for steps in (n1, n2):
        with tempfile.TemporaryDirectory() as out:
            subprocess.run([binary, "run", "--set", "body.diameter=6.35 mm", "--set", f"run.max_steps={steps}",
                            "-q", "--out", out], check=True, env=env, stdout=subprocess.DEVNULL)
            j = json.load(open(os.path.join(out, "summary.json")))
        walls[steps] = j["wall_seconds"]
        n = j["N"]
    return n, n * (n2 - n1) / (walls[n2] - walls[n1])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--fragsph", default="build/fragsph")
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--steps", type=int, nargs=2, default=[40, 140], metavar=("N1", "N2"))
    ap.add_argument("--worker", type=int, help=argparse.SUPPRESS)  # one PySPH run in a fresh process
    a = ap.parse_args()
    n1, n2 = a.steps
    if a.worker:
        print(json.dumps(pysph_throughput(a.worker, n1, n2)))
        return
    print(f"{'code':<8} {'threads':<8} {'N':<8} {'p-steps/s':<12}")
    rows = []
    for t in a.threads:
        # PySPH reads OMP_NUM_THREADS when its compiled module loads: one fresh process per thread count.
        env = dict(os.environ, OMP_NUM_THREADS=str(t))
        res = subprocess.run([sys.executable, __file__, "--worker", str(t), "--steps", str(n1), str(n2)],
                             check=True, env=env, capture_output=True, text=True)
        n_p, ps_p = json.loads(res.stdout.strip().splitlines()[-1])
        n_f, ps_f = fragsph_throughput(a.fragsph, t, n1, n2)
        print(f"{'pysph':<8} {t:<8} {n_p:<8} {ps_p:<12.3e}")
        print(f"{'fragsph':<8} {t:<8} {n_f:<8} {ps_f:<12.3e}")
        rows.append((t, ps_p, ps_f))
    for t, ps_p, ps_f in rows:
        print(f"ratio fragsph / pysph, {t} thread(s): {ps_f / ps_p:.2f}")


if __name__ == "__main__":
    main()
