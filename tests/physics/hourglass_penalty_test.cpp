/** @file
 *  @brief The hourglass penalty of Zhang, Wu, Lourenco & Hu (2024) on hand-made velocity fields: zero for
 *  any linear field (the corrected gradient predicts every pair exactly), opposed to a zigzag mode, free of
 *  net force, and accumulated from step to step. */
#include <gtest/gtest.h>

#include <cmath>

#include "core/body.hpp"
#include "core/cell_grid.hpp"
#include "core/neighbor_list.hpp"
#include "physics/constitutive.hpp"
#include "physics/sph_passes.hpp"
#include "solver/initial_state.hpp"
#include "support/deck_run.hpp"

using namespace fragsph;

namespace {
constexpr double a = 1e-3;

struct PenaltySetup {
    Particles P;
    NeighborList nl;
    SphParams sp;
    PassWorkspace ws;
    Field mu;

    explicit PenaltySetup(double D) {
        P = make_particles(make_sphere(D, a, 0.0, Vec3(0, 0, 1)), a, 2700.0, Vec3::Zero());
        sp = test::default_sph(Kernel{KernelKind::CubicSpline, 1.2 * a});
        sp.hourglass = 1.0;
        sp.av_alpha = sp.av_beta = 0.0;  // the viscosity would act on the zigzag too
        CellGrid g;
        g.build(P.r.x, P.r.y, P.r.z, sp.kernel.support());
        nl.build(P, g, sp.kernel.support());
        for (std::size_t i = 0; i < P.n_real; ++i) P.cs[i] = 5000.0;
    }
    /// One pass 1 + pass 2 with penalty_step = step (xi G dt).
    void evaluate(double step) {
        gradient_pass(P, nl, sp, ws);
        for (std::size_t i = 0; i < P.n_real; ++i)
            put_stress(ws.records, i, Mat3::Zero());  // only the penalty
        force_pass(P, sp, ws, mu, step);
    }
};
}  // namespace

TEST(HourglassPenalty, VanishesForLinearVelocityFields) {
    PenaltySetup s(8e-3);
    Mat3 grad;
    grad << 1.0, 2.0, -0.5, 0.3, -1.0, 0.7, 0.0, 0.4, 2.0;
    grad *= 1e5;  // 1/s: a pair 1 mm apart differs by ~100 m/s
    for (std::size_t i = 0; i < s.P.n_real; ++i) s.P.v.set(i, grad * s.P.r.get(i) + Vec3(3, -2, 1));
    s.evaluate(1e3);
    double worst = 0.0, scale = 0.0;
    for (std::size_t i = 0; i < s.P.n_real; ++i) worst = std::max(worst, s.P.hourglass_acc.get(i).norm());
    // Scale of one pair's term: penalty_step |f| V v_ij / rho with |f| ~ W'(a)/a ~ 1/(h^5) and v_ij ~ 100
    // m/s.
    scale = 1e3 * (1.0 / std::pow(1.2 * a, 5)) * a * a * a * 100.0 / 2700.0;
    EXPECT_LT(worst, 1e-9 * scale);  // every particle, surface included: round-off only
}

TEST(HourglassPenalty, OpposesAZigzagModeWithoutNetForce) {
    PenaltySetup s(8e-3);
    const Vec3 o = s.P.r.get(0);
    std::vector<int> parity(s.P.n_real);
    for (std::size_t i = 0; i < s.P.n_real; ++i) {
        const Vec3 d = (s.P.r.get(i) - o) / a;
        const long k = std::lround(d.x()) + std::lround(d.y()) + std::lround(d.z());
        parity[i] = (k % 2 == 0) ? 1 : -1;
        s.P.v.set(i, Vec3(0, 0, 10.0 * parity[i]));  // the checkerboard mode: L of it is nearly zero
    }
    s.evaluate(1.0);
    Vec3 net = Vec3::Zero();
    double net_scale = 0.0;
    std::size_t opposed = 0;
    for (std::size_t i = 0; i < s.P.n_real; ++i) {
        const Vec3 hg = s.P.hourglass_acc.get(i);
        net += s.P.mass[i] * hg, net_scale += s.P.mass[i] * hg.norm();
        if (hg.z() * parity[i] < 0.0) ++opposed;
    }
    EXPECT_EQ(opposed, s.P.n_real);            // a restoring force on every particle
    EXPECT_LT(net.norm(), 1e-12 * net_scale);  // pairwise antisymmetric: momentum is kept
    // The penalty adds to the acceleration (T = 0 and no compression: it is all there is).
    for (std::size_t i = 0; i < s.P.n_real; i += 97) EXPECT_DOUBLE_EQ(s.P.acc.z[i], s.P.hourglass_acc.z[i]);
}

TEST(HourglassPenalty, AccumulatesOverSteps) {
    PenaltySetup s(6e-3);
    for (std::size_t i = 0; i < s.P.n_real; ++i) s.P.v.set(i, Vec3(0, 0, i % 2 ? 1.0 : -1.0));
    s.evaluate(1.0);
    const Vec3 first = s.P.hourglass_acc.get(7);
    s.evaluate(1.0);  // same state: the same increment again
    EXPECT_NEAR((s.P.hourglass_acc.get(7) - 2.0 * first).norm(), 0.0, 1e-12 * first.norm());
    ASSERT_GT(first.norm(), 0.0);
    s.evaluate(0.0);  // t = 0 evaluation (no step): adds nothing
    EXPECT_NEAR((s.P.hourglass_acc.get(7) - 2.0 * first).norm(), 0.0, 1e-12 * first.norm());
}
