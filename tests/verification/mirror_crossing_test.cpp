/** @file
 *  @brief A real that crosses a mirror plane stands for its twin, so replacing it by the twin
 *  (physics/symmetry_planes.hpp, reflect_crossed) must leave the physics unchanged: by the mirror symmetry
 *  the two states are the same body pair, so every other real's rates are equal and the moved real's are
 *  the mirror of its old ones, to round-off. Over a fragmenting impact at LS-DYNA's default viscosity
 *  (alpha 0.06, beta 1.5), where without it 6.6 % of the reals ended beyond the plane (docs/studies.md),
 *  no real may end there, and energy is kept as in the conservation test (the reflection keeps kinetic and
 *  internal energy exactly). A crossed real stands for its twin until the next list build reflects it, so
 *  the first test is also the proof that the reflection may wait for a build. */
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "solver/initial_state.hpp"
#include "solver/propagator.hpp"
#include "solver/run_loop.hpp"
#include "support/deck_run.hpp"

#include "support/wiggle.hpp"

using namespace fragsph;

using test::wiggle;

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
    // The initial evaluation takes the state as given; the census sees the crossed real as its twin.
    ASSERT_EQ(Pa.r.x[k], -0.3 * a);
    VecField r, v;
    pa.folded_reals(r, v);
    EXPECT_EQ(r.get(k), Pb.r.get(k));
    EXPECT_EQ(v.get(k), Pb.v.get(k));
    double acc_scale = 0.0, drho_scale = 0.0, ds_scale = 0.0;
    for (std::size_t i = 0; i < Pa.n_real; ++i) {
        acc_scale = std::max(acc_scale, Pa.acc.get(i).norm());
        drho_scale = std::max(drho_scale, std::abs(Pa.drho[i]));
        for (int c = 0; c < 6; ++c) ds_scale = std::max(ds_scale, std::abs(Pa.dS.c[c][i]));
    }
    double d_acc = 0.0, d_drho = 0.0, d_de = 0.0, d_ds = 0.0;
    for (std::size_t i = 0; i < Pa.n_real; ++i) {
        const double s = i == k ? -1.0 : 1.0;  // the twin's x components are negated
        const Vec3 acc_b(s * Pb.acc.x[i], Pb.acc.y[i], Pb.acc.z[i]);
        d_acc = std::max(d_acc, (Pa.acc.get(i) - acc_b).norm() / acc_scale);
        d_drho = std::max(d_drho, std::abs(Pa.drho[i] - Pb.drho[i]) / drho_scale);
        d_de = std::max(d_de, std::abs(Pa.de[i] - Pb.de[i]) / std::max(std::abs(Pa.de[i]), 1.0));
        for (int c = 0; c < 6; ++c) {
            const double sign = i == k ? mirror_sign(1u, kSym6Row[c], kSym6Col[c]) : 1.0;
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

// The spray at alpha 0.06 stepped to 10 us. A crossed real waits for the next list build to be reflected, so
// no real may stand past the plane by more than the lists' skin (the guard rebuilds them well before a real
// moves that far), and none is left past it at the end of a run. Energy is checked at 7 us: from there on
// the spray is chaotic and round-off decides its energy at 10 us (E_final / E_initial - 1 over skins 0.08 to
// 0.12: +4.0e-3 to +1.23e-2 reflecting after every step, +4.7e-3 to +1.85e-2 reflecting at the builds; the
// two agree to 1e-13 up to 7 us).
TEST(MirrorCrossing, NoRealEndsBeyondThePlaneAtLowViscosity) {
    const RunConfig cfg =
        test::config_from("", {"impact.velocity=1.2 km/s", "sph.av_alpha=0.06", "sph.av_beta=1.5"});
    Propagator prop(cfg.prop, make_initial_state(cfg));
    const std::vector<int> sides = body_sides(prop.particles(), cfg.prop.planes);
    const double e0 = prop.kinetic_energy() + prop.internal_energy();
    const double skin = cfg.prop.sph.skin * cfg.prop.sph.kernel.support();
    double deepest = 0.0, e7 = 0.0;
    long steps_crossed = 0;
    while (prop.time() < 10e-6) {
        prop.step();
        const double d = crossing_depth(prop.particles(), cfg.prop.planes, sides);
        deepest = std::max(deepest, d), steps_crossed += d > 0.0;
        if (e7 == 0.0 && prop.time() >= 7e-6) e7 = prop.kinetic_energy() + prop.internal_energy();
    }
    prop.reflect_crossed_reals();  // as the run loop does at the end
    std::printf(
        "[mirror] 1.2 km/s, alpha 0.06, 10 us: %ld reflections, a real past x = 0 after %ld of %ld steps, "
        "the "
        "deepest %.3f of the skin; E(7 us)/E_initial - 1 = %+.2e; %.1e past x = 0 at the end\n",
        prop.plane_reflections(), steps_crossed, prop.steps(), deepest / skin, e7 / e0 - 1,
        crossing_depth(prop.particles(), cfg.prop.planes, sides));
    EXPECT_GT(prop.plane_reflections(), 0);  // the case the reflection exists for
    EXPECT_GT(steps_crossed, 0);
    EXPECT_LT(deepest, skin);
    EXPECT_EQ(crossing_depth(prop.particles(), cfg.prop.planes, sides), 0.0);
    EXPECT_NEAR(e7 / e0, 1.0, 0.01);
}

// The mirror plane as a whole: the half model (one sphere, plane x = 0) against the full collision of the
// sphere with its mirror image, no planes, in a spray at alpha 0.06 where reals cross the plane. Equal up to
// round-off growing through the impact (the pair sums run in other orders; measured 6e-9 a at 4 us, and
// 2e-2 a at 6 us once the spray is chaotic). A reflected real of the half model stands for the image
// sphere's twin, so each is compared with the twin on the x > 0 side of the full model.
namespace {
void half_model_follows_the_full_collision(const std::vector<std::string>& set) {
    RunConfig half_cfg = test::config_from("", set), full_cfg = half_cfg;
    full_cfg.prop.planes.clear();
    Particles A = make_initial_state(half_cfg);
    const std::size_t n = A.n_real;
    std::vector<Vec3> sites;
    for (std::size_t i = 0; i < n; ++i) sites.push_back(A.r.get(i));
    for (std::size_t i = 0; i < n; ++i) sites.push_back(Vec3(-A.r.x[i], A.r.y[i], A.r.z[i]));
    Particles AB = make_particles(sites, half_cfg.body.lattice, half_cfg.prop.material.rho0, Vec3::Zero());
    for (std::size_t i = 0; i < n; ++i) AB.v.x[i] = A.v.x[i], AB.v.x[n + i] = -A.v.x[i];
    Propagator half(half_cfg.prop, std::move(A)), full(full_cfg.prop, std::move(AB));
    const double t_end = 4e-6, a = half_cfg.body.lattice, V = half_cfg.velocity;
    while (half.time() < t_end) half.step();
    while (full.time() < t_end) full.step();
    half.reflect_crossed_reals();  // those crossed since the last list build, as the run's end does
    // Compared at t_end: the last steps may differ at round-off, so each state is moved back linearly.
    const Particles &H = half.particles(), &F = full.particles();
    double dr = 0.0, dv = 0.0;
    std::size_t failed_h = 0, failed_f = 0, crossed = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t j = F.r.x[i] > 0.0 ? i : n + i;  // the twin on the body's side
        crossed += j != i;
        const Vec3 rf = F.r.get(j) - (full.time() - t_end) * F.v.get(j);
        const Vec3 rh = H.r.get(i) - (half.time() - t_end) * H.v.get(i);
        dr = std::max(dr, (rf - rh).norm() / a);
        dv = std::max(dv, (F.v.get(j) - H.v.get(i)).norm() / V);
        failed_h += H.failed[i], failed_f += F.failed[j];
    }
    std::printf(
        "[mirror] half vs full, 1.2 km/s, %s, %zu reals, t = 4 us (%ld / %ld steps): max |dr| "
        "%.1e a, max |dv| %.1e V, failed %zu / %zu; %ld reflections, %zu reals across x = 0 in the full "
        "model\n",
        set.back().c_str(), n, half.steps(), full.steps(), dr, dv, failed_h, failed_f,
        half.plane_reflections(), crossed);
    EXPECT_GT(half.plane_reflections(), 0);
    EXPECT_GT(crossed, 0u);
    EXPECT_LT(dr, 1e-6);
    EXPECT_LT(dv, 1e-6);
    EXPECT_EQ(failed_h, failed_f);
}
}  // namespace

TEST(MirrorCrossing, HalfModelFollowsTheFullCollision) {
    half_model_follows_the_full_collision(
        {"body.diameter=1.6 mm", "impact.velocity=1.2 km/s", "sph.av_beta=1.5", "sph.av_alpha=0.06"});
}

// The same in LS-DYNA's scheme (plain gradients, variable h: the ghosts carry their source's h).
TEST(MirrorCrossing, HalfModelFollowsTheFullCollisionInTheLsDynaScheme) {
    half_model_follows_the_full_collision(
        {"body.diameter=1.6 mm", "impact.velocity=1.2 km/s", "sph.scheme=ls-dyna"});
}

// The same with the central step at LS-DYNA's Courant number: a list build reflects the crossed reals between
// the pass on the last pairs and pass 1 (L_a mirrored with them), so the half model takes the full model's
// step, in which nothing is reflected and every step has the step-start gradient.
TEST(MirrorCrossing, HalfModelFollowsTheFullCollisionWithTheCentralStep) {
    half_model_follows_the_full_collision({"body.diameter=1.6 mm", "impact.velocity=1.2 km/s",
                                           "sph.scheme=ls-dyna", "sph.integrator=central", "sph.cfl=0.9"});
}
