/** @file
 *  @brief The memory account of summary.json: every per-particle array counted once, by hand; the
 *  propagator's parts against the sizes they must have after a step. */
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/heap_bytes.hpp"
#include "solver/initial_state.hpp"
#include "solver/propagator.hpp"
#include "support/deck_run.hpp"

using namespace fragsph;

TEST(MemoryUse, ParticlesCountEveryFieldOnce) {
    // particles.hpp by hand: r 3, v 3, mass, rho, e, S 6, eps_p, p, cs, eps_rate, corr 9, L 9, acc 3, drho,
    // de, dS 6 = 48 doubles, and the failed and released flags (1 byte each).
    Particles P;
    P.resize(100);
    EXPECT_EQ(P.heap_bytes(), 100u * (48u * 8u + 2u));
    // Ghost bookkeeping of 10 ghosts: source (4 B), flip and contact (1 B each), offset (3 doubles).
    P.ghost_src.resize(10), P.ghost_flip.resize(10), P.ghost_contact.resize(10), P.ghost_offset.resize(10);
    EXPECT_EQ(P.heap_bytes(), 100u * (48u * 8u + 2u) + 10u * (4u + 1u + 1u + 24u));
}

// A ghost has only what the passes read of a neighbour: r 3, v 3, mass, rho, cs, L 9 = 18 doubles and the
// two flags (its T is in pass 2's records); the reals' own state, rates and scratch (30 doubles) stay at
// n_real.
TEST(MemoryUse, GhostsHaveOnlyTheFieldsOfANeighbour) {
    Particles P;
    P.resize(100);
    P.n_real = 100;
    P.resize_with_ghosts(10);
    EXPECT_EQ(P.size(), 110u);
    EXPECT_EQ(P.heap_bytes(), 100u * (48u * 8u + 2u) + 10u * (18u * 8u + 2u));
    EXPECT_EQ(P.e.size(), 100u);
    EXPECT_EQ(P.cs.size(), 110u);
    P.h.resize(100), P.dh.resize(100);  // variable h: h for every neighbour, dh/dt for the reals
    P.resize_with_ghosts(20);
    EXPECT_EQ(P.h.size(), 120u);
    EXPECT_EQ(P.dh.size(), 100u);
    P.ghosts_carry_L = false;  // without the hourglass penalty no pass reads a neighbour's L
    P.resize_with_ghosts(20);
    EXPECT_EQ(P.L.c[0].size(), 100u);
    EXPECT_EQ(P.heap_bytes(), 100u * (50u * 8u + 2u) + 20u * (10u * 8u + 2u));  // with h and dh
}

// Without the gradient correction C = I is not stored (Particles::keeps_corr): T = sigma. Whether that
// changes no result is checked by the restart test (a checkpoint of such a run holds no C) and by the
// byte-identical runs of docs/performance.md; here, that the 9 arrays are gone and only there.
TEST(MemoryUse, WithoutTheCorrectionNoCorrectionMatrixIsStored) {
    for (const char* corr : {"true", "false"}) {
        const RunConfig cfg =
            test::config_from("", {"body.diameter=2 mm", std::string("sph.gradient_correction=") + corr});
        Propagator prop(cfg.prop, make_initial_state(cfg));
        prop.step();
        const Particles& P = prop.particles();
        EXPECT_EQ(P.corr.c[4].size(), std::string(corr) == "true" ? P.n_real : 0u) << corr;
    }
}

TEST(MemoryUse, NestedVectorsCountTheirInnerBuffers) {
    std::vector<std::vector<std::uint32_t>> vv(2);
    vv[0].resize(3), vv[1].resize(5);
    EXPECT_EQ(heap_bytes(vv), 2 * sizeof(std::vector<std::uint32_t>) + 8 * sizeof(std::uint32_t));
    const std::vector<double> a(7);
    const std::vector<std::uint8_t> b(5);
    EXPECT_EQ(heap_bytes(a, b), 7 * 8u + 5u);
}

TEST(MemoryUse, PropagatorPartsHaveTheSizesOfTheirArrays) {
    const RunConfig cfg = test::config_from("", {"body.diameter=2 mm"});
    Propagator prop(cfg.prop, make_initial_state(cfg));
    prop.step();
    const MemoryUse m = prop.memory_use();
    const Particles& P = prop.particles();
    const NeighborList& nl = prop.neighbors();
    const std::size_t pairs = nl.index.size(), n = P.n_real, nt = P.size();
    ASSERT_GT(P.n_ghost(), 0u);  // the default deck's planes give ghosts: they must be counted too
    // Pass 1 -> 2 keeps, per pair within the support, a kernel factor (8 B), and per real its keep bits
    // (a 64-bit word per 64 listed pairs, begun) and two offsets and a count: less than a factor per listed
    // pair (the skin pairs) and a lane group of slack.
    std::size_t inside = 0, words = 0;
    for (std::size_t i = 0; i < n; ++i)
        inside += prop.workspace().pair_n[i], words += keep_words(static_cast<std::uint32_t>(nl.count(i)));
    const std::size_t per_real = 8 * words + 12 * n;
    EXPECT_GE(m.pair_data, 8 * inside + per_real);
    EXPECT_LT(m.pair_data, 8 * (pairs + 8) + per_real + 2 * sizeof(PairBlock));
    EXPECT_LT(inside, pairs);
    EXPECT_LT(words, n * 3);  // the default deck lists 50 to 130 neighbours: two or three words
    // The packed records: 160 B (pass 2's, in whose place pass 1's 64 B were) for every real and ghost, in
    // blocks of 64 B.
    EXPECT_EQ(m.pass_records, (160 * nt + 63) / 64 * 64);
    // The lists: offsets and indices at least (and the threads' regions' room to grow).
    EXPECT_GE(m.neighbor_lists, 4 * (n + 1 + pairs));
    EXPECT_GE(m.particles, P.heap_bytes());
    // The corrector's copies: v and a (6), rho, e, drho, de, eps_p (5), S and dS (12) of the reals at least.
    EXPECT_GE(m.step_start, 23 * 8 * n);
    EXPECT_EQ(m.total(), m.particles + m.step_start + m.neighbor_lists + m.pair_data + m.pass_records +
                             m.cell_grid + m.list_guard);
}
