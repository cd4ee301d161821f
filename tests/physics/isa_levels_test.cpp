/** @file
 *  @brief Pass 1 at every instruction-set level this CPU runs (core/isa.hpp) gives the same bits, and
 *  matches a plain pair-by-pair evaluation of its sums. The set: a jittered lattice sphere with random
 *  velocities and lists with a skin, so that skin pairs, lane padding and remainders all occur; for pass 1
 *  also with a contact plane and its ghosts (the contact-weighted kernel). */
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <random>
#include <utility>

#include "core/body.hpp"
#include "core/cell_grid.hpp"
#include "core/isa.hpp"
#include "core/neighbor_list.hpp"
#include "physics/constitutive.hpp"
#include "physics/sph_passes.hpp"
#include "physics/symmetry_planes.hpp"
#include "solver/initial_state.hpp"
#include "support/deck_run.hpp"

using namespace fragsph;

namespace {
struct Set {
    Particles P;
    NeighborList nl;
    SphParams sp;
    std::vector<Mat3> T;  ///< the reals' T for pass 2 (random_stress), written to its records by put_stress
};
/// With `contact`, a contact plane just below the sphere and its ghosts, with every third real let go of
/// it (Particles::released), so that pass 1's contact weights take all their values.
Set jittered_sphere(KernelKind kind, bool contact = false) {
    Set s;
    const double a = 1e-3;
    s.P = make_particles(make_sphere(8e-3, a, 0.0, Vec3(1, 0, 0)), a, 2700.0, Vec3::Zero());
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < s.P.n_real; ++i) {
        s.P.r.set(i, s.P.r.get(i) + 0.15 * a * Vec3(u(rng), u(rng), u(rng)));
        s.P.v.set(i, Vec3(50.0 * u(rng), 50.0 * u(rng), 600.0 + 50.0 * u(rng)));
        s.P.rho[i] *= 1.0 + 0.05 * u(rng);
    }
    s.sp = test::default_sph(Kernel{kind, 1.2 * a});
    const double reach = 1.1 * s.sp.kernel.support();
    if (contact) {
        double zmin = s.P.r.z[0];
        for (std::size_t i = 0; i < s.P.n_real; ++i) zmin = std::min(zmin, s.P.r.z[i]);
        build_ghosts(s.P, {{2, zmin - 0.3 * a, true}}, reach);
        for (std::size_t i = 0; i < s.P.n_real; i += 3) s.P.released[i] = 1;
        s.sp.contact = true;
    }
    CellGrid g;
    g.build(s.P.r.x, s.P.r.y, s.P.r.z, reach);
    s.nl.build(s.P, g, reach);
    return s;
}
/// Variable h (SphParams::variable_h): each real's h drawn from [1, 1.4] h0 (a ghost's is its source's),
/// and the lists rebuilt to twice the largest h with a skin of 0.1.
void vary_h(Set& s, unsigned seed) {
    const double h0 = s.sp.kernel.h;
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(1.0, 1.4);
    const std::size_t n = s.P.n_real;
    s.P.h.resize(s.P.size());
    for (std::size_t i = 0; i < n; ++i) s.P.h[i] = h0 * u(rng);
    for (std::size_t g = 0; g < s.P.n_ghost(); ++g) s.P.h[n + g] = s.P.h[s.P.ghost_src[g]];
    s.sp.variable_h = true, s.sp.h_min = 0.2, s.sp.h_max = 2.0;
    const double reach = 1.1 * 2.0 * *std::max_element(s.P.h.begin(), s.P.h.end());
    CellGrid g;
    g.build(s.P.r.x, s.P.r.y, s.P.r.z, reach);
    s.nl.build(s.P, g, reach);
}
template <class T, class A, class B>
bool same_bits(const std::vector<T, A>& a, const std::vector<T, B>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}
/// Pass 1 at the baseline level into ref_ws (returned: the particles after it), then at every level this
/// CPU runs, each expected to give the same bits in L, C and the compacted pairs.
Particles gradient_pass_at_every_level(Set& s, PassWorkspace& ref_ws) {
    gradient_pass(s.P, s.nl, s.sp, ref_ws, Isa::Baseline);
    const Particles ref = s.P;
    for (Isa isa : supported_isas()) {
        PassWorkspace ws;
        gradient_pass(s.P, s.nl, s.sp, ws, isa);
        for (int c = 0; c < 9; ++c) {
            EXPECT_TRUE(same_bits(s.P.L.c[c], ref.L.c[c])) << isa_name(isa) << " L component " << c;
            EXPECT_TRUE(same_bits(s.P.corr.c[c], ref.corr.c[c])) << isa_name(isa) << " C component " << c;
        }
        EXPECT_TRUE(same_bits(ws.pair_n, ref_ws.pair_n)) << isa_name(isa);
        for (std::size_t i = 0; i < s.P.n_real; ++i) {
            const PairSpan got = ws.pairs(i), want = ref_ws.pairs(i);
            const std::vector<std::uint32_t> got_j = got.indices(), want_j = want.indices();
            for (std::uint32_t k = 0; k < got.n; ++k) {
                EXPECT_TRUE(got.factor(k) == want.factor(k) && got_j[k] == want_j[k])
                    << isa_name(isa) << " particle " << i;
            }
        }
    }
    return ref;
}
/// Pass 1 (its results in `after` and ws) against a plain loop over the lists with the pair factor
/// factor(i, j, d): the compacted pairs are the listed ones with a factor != 0, in list order, and
/// C^T B = I where the gradients are corrected, B = sum_j V_j (r_j - r_i) (x) grad_i W_ij. Returns how many
/// listed pairs with factor 0 satisfy counted(d).
template <class Factor, class Counted>
std::size_t check_against_plain_pair_loop(const Set& s, const Particles& after, const PassWorkspace& ws,
                                          Factor factor, Counted counted) {
    std::size_t zero_pairs = 0;
    for (std::size_t i = 0; i < s.P.n_real; ++i) {
        Mat3 B = Mat3::Zero();
        std::vector<std::uint32_t> inside;
        for (std::uint32_t t = s.nl.offset[i]; t < s.nl.offset[i + 1]; ++t) {
            const std::uint32_t j = s.nl.index[t];
            const Vec3 d = s.P.r.get(i) - s.P.r.get(j);
            const double f = factor(i, j, d);
            if (f == 0.0) {
                zero_pairs += counted(d) ? 1 : 0;
                continue;
            }
            inside.push_back(j);
            B -= (s.P.mass[j] / s.P.rho[j] * f) * d * d.transpose();
        }
        EXPECT_EQ(ws.pair_n[i], inside.size()) << "particle " << i;
        EXPECT_EQ(ws.pairs(i).indices(), inside) << "particle " << i;
        const Mat3 C = after.corr.get(i);
        if (C != Mat3::Identity()) {
            EXPECT_LT((C.transpose() * B - Mat3::Identity()).norm(), 1e-12) << i;
        }
    }
    return zero_pairs;
}
/// Random stresses T and sound speeds for pass 2.
void random_stress(Set& s, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    s.T.clear();
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < s.P.n_real; ++i) {
        Mat3 T;
        for (int c = 0; c < 9; ++c) T(c / 3, c % 3) = 1e8 * u(rng);
        s.T.push_back(T);
        s.P.cs[i] = 5000.0 + 500.0 * u(rng);
    }
}
/// Begins the pass-2 records of ws (after pass 1) with the set's T, as the constitutive update does.
void put_set_stress(const Set& s, PassWorkspace& ws) {
    EXPECT_EQ(s.P.n_ghost(), 0u);  // the force-pass sets have no ghosts
    for (std::size_t i = 0; i < s.P.n_real; ++i) put_stress(ws.records, i, s.T[i]);
}
/// Pass 2 at the baseline level (returned: the particles after it, with mu_max), then at every level this
/// CPU runs, each expected to give the same bits in acc, de and mu_max.
std::pair<Particles, Field> force_pass_at_every_level(Set& s, PassWorkspace& ws) {
    put_set_stress(s, ws);
    Field mu_ref, mu;
    std::fill(s.P.de.begin(), s.P.de.end(), 0.0);
    force_pass(s.P, s.sp, ws, mu_ref, 0.0, Isa::Baseline);
    const Particles ref = s.P;
    for (Isa isa : supported_isas()) {
        std::fill(s.P.de.begin(), s.P.de.end(), 0.0);
        force_pass(s.P, s.sp, ws, mu, 0.0, isa);
        EXPECT_TRUE(same_bits(s.P.acc.x, ref.acc.x) && same_bits(s.P.acc.y, ref.acc.y) &&
                    same_bits(s.P.acc.z, ref.acc.z))
            << isa_name(isa);
        EXPECT_TRUE(same_bits(s.P.de, ref.de)) << isa_name(isa);
        EXPECT_TRUE(same_bits(mu, mu_ref)) << isa_name(isa);
    }
    return {ref, mu_ref};
}
}  // namespace

TEST(IsaLevels, GradientPassGivesTheSameBitsAtEveryLevel) {
    for (const auto& [kind, contact] : {std::pair{KernelKind::CubicSpline, false},
                                        {KernelKind::WendlandC2, false},
                                        {KernelKind::CubicSpline, true}}) {
        Set s = jittered_sphere(kind, contact);
        if (contact) {
            ASSERT_GT(s.P.n_ghost(), 0u);
        }
        PassWorkspace ref_ws;
        gradient_pass_at_every_level(s, ref_ws);
        std::cout << "levels run: " << supported_isas().size() << " (best " << isa_name(best_isa()) << ")\n";
    }
}

// Variable h with a contact plane: the records carry the contact weight, not h, so stage 1 keeps the pairs
// within the largest support, gathers their indices and forms each pair's mean h from P.h after it (the
// AVX2 level's first sweep packs those indices for its second): the same bits at every level.
TEST(IsaLevels, VariableHWithAContactPlaneGivesTheSameBitsAtEveryLevel) {
    Set s = jittered_sphere(KernelKind::CubicSpline, true);
    ASSERT_GT(s.P.n_ghost(), 0u);
    vary_h(s, 5);
    PassWorkspace ref_ws;
    gradient_pass_at_every_level(s, ref_ws);
    const std::size_t n = s.P.n_real;
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < n; ++i) pairs += ref_ws.pairs(i).n;
    EXPECT_GT(pairs, 40 * n);  // the pairs were gathered (~50 a particle within the mean support)
}

// The sums themselves, pair by pair in list order: B_i = sum_j V_j (r_j - r_i) (x) grad_i W_ij, and the
// compacted pairs are exactly the listed ones within the support, in list order.
TEST(IsaLevels, GradientPassMatchesAPlainPairLoop) {
    Set s = jittered_sphere(KernelKind::CubicSpline);
    PassWorkspace ws;
    gradient_pass(s.P, s.nl, s.sp, ws);
    const Kernel& k = s.sp.kernel;
    const std::size_t skin_pairs = check_against_plain_pair_loop(
        s, s.P, ws, [&](std::size_t, std::size_t, const Vec3& d) { return k.grad_factor(d.squaredNorm()); },
        [](const Vec3&) { return true; });
    EXPECT_GT(skin_pairs, 0u);  // the lists' skin was exercised
}

// With a contact plane, the pairs of a real and a ghost across it count only while both ends hold: stage 1
// gathers them (within the support), their factor is 0 and their keep bits are cleared after stage 2, so
// the pairs are the listed ones with a weighted factor != 0, in list order, at every level.
TEST(IsaLevels, ContactPairsThatLetGoAreDroppedFromThePairs) {
    Set s = jittered_sphere(KernelKind::CubicSpline, true);
    const Kernel& k = s.sp.kernel;
    const std::size_t n = s.P.n_real;
    const auto holds = [&](std::size_t j) { return s.P.released[j] == 0; };
    const auto weight = [&](std::size_t i, std::size_t j) {
        if (j < n || !s.P.ghost_contact[j - n]) return 1.0;
        return holds(i) && holds(s.P.ghost_src[j - n]) ? 1.0 : 0.0;
    };
    for (Isa isa : supported_isas()) {
        PassWorkspace ws;
        const Particles before = s.P;
        gradient_pass(s.P, s.nl, s.sp, ws, isa);
        const Particles after = s.P;
        s.P = before;
        const std::size_t let_go = check_against_plain_pair_loop(
            s, after, ws,
            [&](std::size_t i, std::size_t j, const Vec3& d) {
                return weight(i, j) * k.grad_factor(d.squaredNorm());
            },
            [&](const Vec3& d) { return k.grad_factor(d.squaredNorm()) != 0.0; });
        EXPECT_GT(let_go, 0u) << isa_name(isa);  // pairs within the support whose bits were cleared
    }
}

// Variable h (SphParams::variable_h, each pair at its mean h) at every level: the same bits, and stage 1
// keeps exactly the listed pairs within their own support |r_ij| < h_i + h_j, not those within twice the
// largest h the lists are built for (GradientNode::aux), with B summed from grad W at h_ij; pass 2 gives
// the same bits at every level.
TEST(IsaLevels, VariableHPassesKeepEachPairWithinItsOwnSupport) {
    Set s = jittered_sphere(KernelKind::CubicSpline);
    vary_h(s, 7);
    PassWorkspace ref_ws;
    const Particles ref = gradient_pass_at_every_level(s, ref_ws);
    const Kernel& k = s.sp.kernel;
    const double h_top = *std::max_element(s.P.h.begin(), s.P.h.end());
    // Listed pairs within 2 h_max but beyond their own support.
    const std::size_t beyond_own = check_against_plain_pair_loop(
        s, ref, ref_ws,
        [&](std::size_t i, std::size_t j, const Vec3& d) {
            return k.grad_factor_at(d.squaredNorm(), 0.5 * (s.P.h[i] + s.P.h[j]));
        },
        [&](const Vec3& d) { return d.norm() < 2.0 * h_top; });
    EXPECT_GT(beyond_own, 0u);  // pairs that only the per-pair test leaves out occurred

    // Pass 2 with variable h (each pair's viscosity at h_ij): the same bits at every level.
    random_stress(s, 11);
    gradient_pass(s.P, s.nl, s.sp, ref_ws, Isa::Baseline);
    force_pass_at_every_level(s, ref_ws);
}

// Pass 2 (no artificial stress, no penalty) at every level: the same bits in acc, de and mu_max; and the
// values of a plain pair loop over the compacted pairs (momentum with T = sigma C, Monaghan viscosity).
TEST(IsaLevels, ForcePassGivesTheSameBitsAtEveryLevelAndThePairLoopValues) {
    Set s = jittered_sphere(KernelKind::CubicSpline);
    random_stress(s, 5);
    PassWorkspace ws;
    gradient_pass(s.P, s.nl, s.sp, ws);
    const auto [ref, mu_ref] = force_pass_at_every_level(s, ws);
    const double h = s.sp.kernel.h, eta2 = 0.01 * h * h;
    std::size_t approaching = 0;
    for (std::size_t i = 0; i < s.P.n_real; ++i) {
        Vec3 fs = Vec3::Zero(), fv = Vec3::Zero(), scale = Vec3::Zero();
        double heat = 0.0, mu_max = 0.0;
        const Mat3 Ti = s.T[i];
        const PairSpan pr = ws.pairs(i);
        const std::vector<std::uint32_t> pr_j = pr.indices();
        for (std::uint32_t t = 0; t < pr.n; ++t) {
            const std::uint32_t j = pr_j[t];
            const Vec3 d = s.P.r.get(i) - s.P.r.get(j), dv = s.P.v.get(i) - s.P.v.get(j);
            const Vec3 g = pr.factor(t) * d;
            const Vec3 term = s.P.mass[j] / s.P.rho[j] * (Ti + s.T[j]) * g;
            fs += term, scale += term.cwiseAbs();
            if (dv.dot(d) < 0.0) {
                ++approaching;
                const double mu = h * dv.dot(d) / (d.squaredNorm() + eta2);
                const double Pi =
                    (-0.5 * (s.P.cs[i] + s.P.cs[j]) * mu + 2.0 * mu * mu) / (0.5 * (s.P.rho[i] + s.P.rho[j]));
                fv += s.P.mass[j] * Pi * g, heat += 0.5 * s.P.mass[j] * Pi * dv.dot(g);
                mu_max = std::max(mu_max, -mu);
            }
        }
        const Vec3 acc = fs / s.P.rho[i] - fv;
        const double tol = 1e-12 * (scale.norm() / s.P.rho[i] + fv.norm());
        ASSERT_LT((acc - ref.acc.get(i)).norm(), tol) << "particle " << i;
        ASSERT_NEAR(ref.de[i], heat, 1e-12 * std::abs(heat) + 1e-300) << "particle " << i;
        ASSERT_NEAR(mu_ref[i], mu_max, 1e-12 * mu_max) << "particle " << i;
    }
    EXPECT_GT(approaching, 0u);
}

// sph.pair_precision = "single": pass 1 stores each pair's factor rounded to float (the same pairs; L and C
// summed over the rounded factors, in double), and pass 2 gives the same bits at every level from them.
// Against the double factors each pair term moves by at most 2^-24 (6e-8) of itself: the sums B and A, and
// so L and C, by ~1e-7 of their scale, and the acceleration, through the factors and C, by 1e-6 of the sum
// of its terms' magnitudes at most (its tolerance).
TEST(IsaLevels, SinglePrecisionPairsAreTheRoundedFactorsAtEveryLevel) {
    Set s = jittered_sphere(KernelKind::CubicSpline);
    random_stress(s, 5);
    PassWorkspace ws_d, ws_s;
    gradient_pass(s.P, s.nl, s.sp, ws_d, Isa::Baseline);
    const Particles after_d = s.P;
    Field mu_d;
    std::fill(s.P.de.begin(), s.P.de.end(), 0.0);
    put_set_stress(s, ws_d);
    force_pass(s.P, s.sp, ws_d, mu_d, 0.0, Isa::Baseline);
    const Particles force_d = s.P;

    s.sp.single_pairs = true;
    const Particles after_s = gradient_pass_at_every_level(s, ws_s);
    double worst_c = 0.0;
    for (std::size_t i = 0; i < s.P.n_real; ++i) {
        const Mat3 Cs = after_s.corr.get(i), Cd = after_d.corr.get(i);
        worst_c = std::max(worst_c, (Cs - Cd).norm() / Cd.norm());
    }
    EXPECT_LT(worst_c, 1e-6);
    ASSERT_TRUE(same_bits(ws_s.pair_n, ws_d.pair_n));
    std::size_t rounded = 0;
    for (std::size_t i = 0; i < s.P.n_real; ++i) {
        const PairSpan ps = ws_s.pairs(i), pd = ws_d.pairs(i);
        ASSERT_EQ(ps.f, nullptr);
        ASSERT_NE(ps.f32, nullptr);
        ASSERT_EQ(ps.indices(), pd.indices()) << "particle " << i;
        for (std::uint32_t k = 0; k < ps.n; ++k) {
            ASSERT_EQ(ps.f32[k], static_cast<float>(pd.f[k])) << "particle " << i;
            rounded += ps.factor(k) != pd.f[k] ? 1 : 0;
        }
    }
    EXPECT_GT(rounded, 0u);  // the rounding did change factors, so the comparison below is not trivial

    const auto [ref, mu_ref] = force_pass_at_every_level(s, ws_s);
    EXPECT_TRUE(same_bits(mu_ref, mu_d));  // the viscosity's mu does not use the factor
    double worst = 0.0;
    for (std::size_t i = 0; i < s.P.n_real; ++i) {
        const PairSpan pd = ws_d.pairs(i);
        const std::vector<std::uint32_t> pd_j = pd.indices();
        // Sum of the pair terms' magnitudes: |V_j (T_i + T_j) g_ij| / rho_i and |m_j Pi_ij g_ij|.
        const double h = s.sp.kernel.h, eta2 = s.sp.av_eta * s.sp.av_eta * h * h;
        double scale = 0.0;
        const Mat3 Ti = s.T[i];
        for (std::uint32_t t = 0; t < pd.n; ++t) {
            const std::uint32_t j = pd_j[t];
            const Vec3 d = s.P.r.get(i) - s.P.r.get(j), dv = s.P.v.get(i) - s.P.v.get(j);
            const Vec3 g = pd.f[t] * d;
            scale += (s.P.mass[j] / s.P.rho[j] * (Ti + s.T[j]) * g).norm() / s.P.rho[i];
            const double mu = h * dv.dot(d) / (d.squaredNorm() + eta2);
            const double Pi = (-s.sp.av_alpha * 0.5 * (s.P.cs[i] + s.P.cs[j]) * mu + s.sp.av_beta * mu * mu) /
                              (0.5 * (s.P.rho[i] + s.P.rho[j]));
            if (dv.dot(d) < 0.0) scale += std::abs(s.P.mass[j] * Pi) * g.norm();
        }
        const double off = (ref.acc.get(i) - force_d.acc.get(i)).norm() / scale;
        ASSERT_LT(off, 1e-6) << "particle " << i;
        worst = std::max(worst, off);
    }
    std::printf(
        "[single-precision pairs] %zu factors rounded; C off by <= %.2e, the acceleration by <= %.2e "
        "of its terms\n",
        rounded, worst_c, worst);
}
