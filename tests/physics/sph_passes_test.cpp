/** @file
 *  @brief SPH passes on hand-made particle sets: the corrected velocity gradient is exact for linear
 *  fields (also at the free surface), and uniform stress gives no force in the interior. */
#include <gtest/gtest.h>

#include "core/body.hpp"
#include "core/cell_grid.hpp"
#include "core/neighbor_list.hpp"
#include "physics/constitutive.hpp"
#include "physics/sph_passes.hpp"
#include "solver/initial_state.hpp"
#include "support/deck_run.hpp"

using namespace fragsph;

namespace {
struct PassSetup {
    Particles P;
    NeighborList nl;
    SphParams sp;
    PassWorkspace ws;
};
PassSetup sphere_with_field(const Mat3& grad, double D = 10e-3) {
    PassSetup s;
    const double a = 1e-3;
    s.P = make_particles(make_sphere(D, a, 0.2, Vec3(1, 1, 0)), a, 2700.0, Vec3::Zero());
    for (std::size_t i = 0; i < s.P.n_real; ++i) s.P.v.set(i, grad * s.P.r.get(i) + Vec3(3, -2, 1));
    s.sp = test::default_sph(Kernel{KernelKind::CubicSpline, 1.2 * a});
    CellGrid g;
    g.build(s.P.r.x, s.P.r.y, s.P.r.z, s.sp.kernel.support());
    s.nl.build(s.P, g, s.sp.kernel.support());
    return s;
}
}  // namespace

TEST(GradientPass, CorrectedGradientIsExactForLinearFields) {
    Mat3 grad;
    grad << 1.0, 2.0, -0.5, 0.3, -1.0, 0.7, 0.0, 0.4, 2.0;
    PassSetup s = sphere_with_field(grad);
    gradient_pass(s.P, s.nl, s.sp, s.ws);
    double worst = 0.0;
    for (std::size_t i = 0; i < s.P.n_real; ++i) worst = std::max(worst, (s.P.L.get(i) - grad).norm());
    EXPECT_LT(worst, 1e-10 * grad.norm());  // every particle, surface included
}

TEST(GradientPass, UncorrectedGradientIsExactOnlyInTheInterior) {
    Mat3 grad = Mat3::Identity();
    PassSetup s = sphere_with_field(grad);
    s.sp.corrected = false;
    gradient_pass(s.P, s.nl, s.sp, s.ws);
    // Interior particle at the centre of the lattice: within the lattice-sum error (~2 %).
    std::size_t centre = 0;
    double best = 1e9;
    Vec3 c = Vec3::Zero();
    for (std::size_t i = 0; i < s.P.n_real; ++i) c += s.P.r.get(i);
    c /= static_cast<double>(s.P.n_real);
    for (std::size_t i = 0; i < s.P.n_real; ++i)
        if ((s.P.r.get(i) - c).norm() < best) best = (s.P.r.get(i) - c).norm(), centre = i;
    EXPECT_NEAR(s.P.L.get(centre).trace(), 3.0, 0.075);
}

// Deep inside (more than two supports from the surface, so every neighbour has the same C) a uniform stress
// exerts no force; nearer the surface the corrections of the neighbours differ and it does.
TEST(ForcePass, UniformStressGivesNoInteriorForce) {
    PassSetup s = sphere_with_field(Mat3::Zero(), 16e-3);
    gradient_pass(s.P, s.nl, s.sp, s.ws);
    Mat3 sigma;
    sigma << -1e9, 2e8, 0, 2e8, -1e9, 0, 0, 0, -1e9;
    for (std::size_t i = 0; i < s.P.n_real; ++i) {
        put_stress(s.ws.records, i, sigma * s.P.corr.get(i));
        s.P.cs[i] = 5000.0;
        s.P.de[i] = 0.0;
    }
    Field mu;
    force_pass(s.P, s.sp, s.ws, mu);
    Vec3 c = Vec3::Zero();
    for (std::size_t i = 0; i < s.P.n_real; ++i) c += s.P.r.get(i);
    c /= static_cast<double>(s.P.n_real);
    Vec3 total = Vec3::Zero();
    for (std::size_t i = 0; i < s.P.n_real; ++i) {
        total += s.P.mass[i] * s.P.acc.get(i);
        if ((s.P.r.get(i) - c).norm() < 8e-3 - 2.0 * 2.0 * s.sp.kernel.support()) {
            EXPECT_LT(s.P.acc.get(i).norm(), 1e-6 * 1e9 / (2700.0 * 1e-3));
        }
    }
    // Net force on the body is zero to round-off (pairwise antisymmetry).
    EXPECT_LT(total.norm(), 1e-9 * 1e9 * 1e-6);
}

// The central step's velocity gradient on the last pairs (gradient_on_last_pairs) reads the stored factors
// and pass 2's records: with the velocities pass 1 had, it is pass 1's L to the bit (the same products in
// the same lanes); with a new linear field, the corrected one is that field's gradient (exact for linear
// fields), so the records' velocities were replaced by the new ones, ghosts' included were there any.
// Every instruction-set level this CPU has gives the same bits.
TEST(GradientOnLastPairs, IsPassOnesGradientToTheBitAndFollowsTheVelocities) {
    for (const bool corrected : {true, false})
        for (const bool single : {false, true}) {
            Mat3 grad;
            grad << 1.0, 2.0, -0.5, 0.3, -1.0, 0.7, 0.0, 0.4, 2.0;
            PassSetup s = sphere_with_field(grad);
            for (std::size_t i = 0; i < s.P.n_real; ++i)  // a nonlinear part, so that L varies
                s.P.v.x[i] += 1e3 * s.P.r.y[i] * s.P.r.z[i];
            s.sp.corrected = corrected;
            s.sp.single_pairs = single;
            gradient_pass(s.P, s.nl, s.sp, s.ws);
            for (std::size_t i = 0; i < s.P.n_real; ++i) {
                put_stress(s.ws.records, i, Mat3::Identity() * -1e8);
                s.P.cs[i] = 5000.0;
            }
            Field mu;
            force_pass(s.P, s.sp, s.ws, mu);
            MatField L;
            L.resize(s.P.n_real);
            for (Isa isa : supported_isas()) {  // pass 1 ran at the best level; every level gives its bits
                gradient_on_last_pairs(s.P, s.sp, s.ws, L, isa);
                std::size_t differ = 0;
                for (std::size_t i = 0; i < s.P.n_real; ++i)
                    for (int c = 0; c < 9; ++c) differ += L.c[c][i] != s.P.L.c[c][i] ? 1 : 0;
                EXPECT_EQ(differ, 0u) << (corrected ? "corrected" : "plain") << (single ? ", single" : "")
                                      << ", " << isa_name(isa);
            }
            if (!corrected) continue;
            Mat3 other;
            other << -0.4, 0.1, 0.9, 1.5, 0.2, -0.3, 0.8, -1.1, 0.6;
            for (std::size_t i = 0; i < s.P.n_real; ++i) s.P.v.set(i, other * s.P.r.get(i));
            gradient_on_last_pairs(s.P, s.sp, s.ws, L);
            double worst = 0.0;
            for (std::size_t i = 0; i < s.P.n_real; ++i) worst = std::max(worst, (L.get(i) - other).norm());
            EXPECT_LT(worst, (single ? 1e-6 : 1e-10) * other.norm());
        }
}

// Monaghan (2000): R acts on the tensile principal stresses only, R' = -epsilon sigma' / rho^2, rotated back.
TEST(ArtificialStress, TensionOnlyInThePrincipalFrame) {
    const double rho = 2.0, eps = 0.3;
    // Uniaxial tension along x plus compression along y: only the x part survives.
    Mat3 s = Mat3::Zero();
    s(0, 0) = 4.0, s(1, 1) = -3.0;
    Mat3 R = artificial_stress(s, rho, eps);
    EXPECT_NEAR(R(0, 0), -eps * 4.0 / (rho * rho), 1e-14);
    EXPECT_NEAR(R(1, 1), 0.0, 1e-14);
    EXPECT_NEAR(R(2, 2), 0.0, 1e-14);
    // The same stress rotated by 30 degrees about z gives the rotated R (frame independence).
    const Mat3 Q = Eigen::AngleAxisd(M_PI / 6, Vec3::UnitZ()).toRotationMatrix();
    const Mat3 Rr = artificial_stress(Q * s * Q.transpose(), rho, eps);
    EXPECT_LT((Rr - Q * R * Q.transpose()).norm(), 1e-13);
    // Pure compression (pressure): no artificial stress.
    EXPECT_LT(artificial_stress(-5.0 * Mat3::Identity(), rho, eps).norm(), 1e-15);
}
