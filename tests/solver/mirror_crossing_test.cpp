/** @file
 *  @brief A real that crosses a mirror plane stands for its twin, so replacing it by the twin
 *  (physics/symmetry_planes.hpp, reflect_crossed) must leave the physics unchanged: by the mirror symmetry
 *  the two states are the same body pair, so every other real's rates are equal and the moved real's are
 *  the mirror of its old ones, to round-off. Over a fragmenting impact at LS-DYNA's default viscosity
 *  (alpha 0.06, beta 1.5), where without it 6.6 % of the reals ended beyond the plane (docs/studies.md),
 *  no real may end there, and energy is kept as in the conservation test (the reflection keeps kinetic and
 *  internal energy exactly). */
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "solver/initial_state.hpp"
#include "solver/propagator.hpp"
#include "solver/run_loop.hpp"
#include "support/deck_run.hpp"

using namespace fragsph;

namespace {
/// A deterministic value in [-1, 1) from an index (no global generator: the test is its own reference).
double wiggle(std::size_t i, int k) {
    const std::uint64_t x =
        (i + 1) * 0x9E3779B97F4A7C15ull ^ static_cast<std::uint64_t>(k) * 0xBF58476D1CE4E5B9ull;
    return static_cast<double>((x ^ (x >> 29)) % 20000) / 10000.0 - 1.0;
}
}  // namespace

TEST(MirrorCrossing, ACrossedRealHasTheRatesOfItsTwin) {
    const RunConfig cfg = test::config_from("", {"body.diameter=1.6 mm", "sph.hourglass=0"});
    Particles A = make_initial_state(cfg);
    const double a = cfg.body.lattice;
    // A disturbed state: velocities, densities and deviatoric stresses that vary from particle to particle.
    std::size_t k = 0;
    for (std::size_t i = 0; i < A.n_real; ++i) {
        A.v.set(i, A.v.get(i) + 50.0 * Vec3(wiggle(i, 0), wiggle(i, 1), wiggle(i, 2)));
        A.rho[i] *= 1.0 + 0.01 * wiggle(i, 3);
        A.S.set(i, Sym6{1e7 * wiggle(i, 4), 1e7 * wiggle(i, 5), 1e7 * wiggle(i, 6), 1e7 * wiggle(i, 7),
                        1e7 * wiggle(i, 8), 1e7 * wiggle(i, 9)});
        if (A.r.x[i] < A.r.x[k]) k = i;
    }
    A.r.x[k] = -0.3 * a;  // the real nearest the plane has crossed it
    Particles B = A;
    ASSERT_EQ(reflect_crossed(B, cfg.prop.planes, body_sides(B, cfg.prop.planes)), 1u);
    EXPECT_DOUBLE_EQ(B.r.x[k], 0.3 * a);
    const Propagator pa(cfg.prop, std::move(A)), pb(cfg.prop, std::move(B));  // each evaluates its rates
    const Particles &Pa = pa.particles(), &Pb = pb.particles();
    double acc_scale = 0.0, drho_scale = 0.0, ds_scale = 0.0;
    for (std::size_t i = 0; i < Pa.n_real; ++i) {
        acc_scale = std::max(acc_scale, Pa.acc.get(i).norm());
        drho_scale = std::max(drho_scale, std::abs(Pa.drho[i]));
        for (int c = 0; c < 6; ++c) ds_scale = std::max(ds_scale, std::abs(Pa.dS.c[c][i]));
    }
    double d_acc = 0.0, d_drho = 0.0, d_de = 0.0, d_ds = 0.0;
    constexpr int row[6] = {0, 1, 2, 0, 0, 1}, col[6] = {0, 1, 2, 1, 2, 2};
    for (std::size_t i = 0; i < Pa.n_real; ++i) {
        const double s = i == k ? -1.0 : 1.0;  // the twin's x components are negated
        const Vec3 acc_b(s * Pb.acc.x[i], Pb.acc.y[i], Pb.acc.z[i]);
        d_acc = std::max(d_acc, (Pa.acc.get(i) - acc_b).norm() / acc_scale);
        d_drho = std::max(d_drho, std::abs(Pa.drho[i] - Pb.drho[i]) / drho_scale);
        d_de = std::max(d_de, std::abs(Pa.de[i] - Pb.de[i]) / std::max(std::abs(Pa.de[i]), 1.0));
        for (int c = 0; c < 6; ++c) {
            const double sign = i == k ? mirror_sign(1u, row[c], col[c]) : 1.0;
            d_ds = std::max(d_ds, std::abs(Pa.dS.c[c][i] - sign * Pb.dS.c[c][i]) / ds_scale);
        }
    }
    std::printf(
        "[mirror] crossed real %zu of %zu: max relative differences acc %.1e, drho %.1e, de %.1e, dS "
        "%.1e\n",
        k, Pa.n_real, d_acc, d_drho, d_de, d_ds);
    // Round-off: the pair sums run in another order (the twin's neighbours are other points).
    EXPECT_LT(d_acc, 1e-10);
    EXPECT_LT(d_drho, 1e-10);
    EXPECT_LT(d_de, 1e-8);
    EXPECT_LT(d_ds, 1e-10);
}

TEST(MirrorCrossing, NoRealEndsBeyondThePlaneAtLowViscosity) {
    const RunConfig cfg =
        test::config_from("", {"impact.velocity=1.2 km/s", "sph.av_alpha=0.06", "sph.av_beta=1.5",
                               "run.t_end=10 us", "output.progress=false"});
    RunObserver quiet;
    const RunResult r = run_impact(cfg, quiet);
    std::size_t beyond = 0;
    for (std::size_t i = 0; i < r.n_particles; ++i) beyond += r.final_positions[3 * i] < 0.0;
    std::printf(
        "[mirror] 1.2 km/s, alpha 0.06: %ld reflections, %zu reals beyond x = 0, E_final/E_initial - 1 "
        "= %+.2e, %zu fragments\n",
        r.plane_reflections, beyond, r.energy_final / r.energy_initial - 1, r.census.n_fragments);
    EXPECT_GT(r.plane_reflections, 0);  // the case the reflection exists for
    EXPECT_EQ(beyond, 0u);
    EXPECT_NEAR(r.energy_final / r.energy_initial, 1.0, 0.01);
}
