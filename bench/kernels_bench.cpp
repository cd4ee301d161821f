/** @file
 *  @brief Per-particle cost of each step phase on the paper's N = 17269 sphere, 200 steps into the impact
 *  (plastic zone, failed particles and ghosts present). Each benchmark reports time per particle
 *  ("per_particle" counter, inverted rate). The .../level:K variants run the pair loops and the neighbour
 *  build at a given instruction-set level (0 baseline, 1 x86-64-v3, 2 x86-64-v4; skipped where the CPU
 *  lacks it); the plain ones run the best level. The pair-once diagnostics are in pair_once_bench.cpp. Run:
 *  build/bench/kernels_bench [--benchmark_filter=...]. */
#include <benchmark/benchmark.h>

#include <cstdint>

#include "analysis/fragments.hpp"
#include "core/cell_grid.hpp"
#include "core/isa.hpp"
#include "core/neighbor_list.hpp"
#include "physics/constitutive.hpp"
#include "physics/fracture.hpp"
#include "physics/sph_passes.hpp"
#include "physics/strength.hpp"

#include "bench_state.hpp"

using namespace fragsph;
using namespace fragsph::bench;

static void neighbor_search(benchmark::State& st, Isa isa) {
    State& s = state();
    const Particles& P = s.prop.particles();
    const double reach = (1.0 + s.cfg.prop.sph.skin) * s.cfg.prop.sph.kernel.support();
    CellGrid grid;
    NeighborList nl;
    for (auto _ : st) {
        grid.build(P.r.x, P.r.y, P.r.z, reach);
        nl.build(P, grid, reach, isa);
        benchmark::DoNotOptimize(nl.index.data());
    }
    per_particle(st, P.n_real);
}

static void gradient_of(benchmark::State& st, State& s, Isa isa) {
    Particles P = s.prop.particles();
    PassWorkspace ws;
    for (auto _ : st) gradient_pass(P, s.prop.neighbors(), s.cfg.prop.sph, ws, isa);
    per_particle(st, P.n_real);
}
static void gradient(benchmark::State& st, Isa isa) {
    gradient_of(st, state(), isa);
}
/// Pass 1 with variable h and the lists to each real's own radius (the ls-dyna scheme).
static void gradient_ls_dyna(benchmark::State& st, Isa isa) {
    gradient_of(st, state_ls_dyna(), isa);
}

static void force(benchmark::State& st, Isa isa) {
    State& s = state();
    Particles P = s.prop.particles();
    PassWorkspace ws;
    gradient_pass(P, s.prop.neighbors(), s.cfg.prop.sph, ws);
    Field mu;
    for (auto _ : st) force_pass(P, s.cfg.prop.sph, ws, mu, 0.0, isa);
    per_particle(st, P.n_real);
}

/// The central step's velocity gradient on the last pairs (gradient_on_last_pairs), on pass 2's records and
/// the stored factors of the ls-dyna scheme (sph.integrator = "central").
static void last_pairs_gradient(benchmark::State& st, Isa isa) {
    State& s = state_ls_dyna();
    Particles P = s.prop.particles();
    PassWorkspace ws;
    gradient_pass(P, s.prop.neighbors(), s.cfg.prop.sph, ws);
    Field mu;
    force_pass(P, s.cfg.prop.sph, ws, mu, 0.0);
    MatField L;
    L.resize(P.n_real);
    for (auto _ : st) gradient_on_last_pairs(P, s.cfg.prop.sph, ws, L, isa);
    per_particle(st, P.n_real);
}

/// Each kernel at the best level, and at each level K as .../level:K.
#define FRAGSPH_BENCH_LEVELS(Name, fn)                     \
    static void BM_##Name(benchmark::State& st) {          \
        fn(st, best_isa());                                \
    }                                                      \
    BENCHMARK(BM_##Name)->Unit(benchmark::kMillisecond);   \
    static void BM_##Name##AtLevel(benchmark::State& st) { \
        Isa isa;                                           \
        if (level_of(st, isa)) fn(st, isa);                \
    }                                                      \
    BENCHMARK(BM_##Name##AtLevel)->ArgName("level")->DenseRange(0, 2)->Unit(benchmark::kMillisecond)

FRAGSPH_BENCH_LEVELS(NeighborSearch, neighbor_search);
FRAGSPH_BENCH_LEVELS(GradientPass, gradient);
FRAGSPH_BENCH_LEVELS(GradientPassLsDyna, gradient_ls_dyna);
FRAGSPH_BENCH_LEVELS(ForcePass, force);
FRAGSPH_BENCH_LEVELS(LastPairsGradient, last_pairs_gradient);

/// Diagnostic: the force pass with each particle's pairs pointed at the 32 records after its own (all in
/// L1), the arithmetic unchanged (the pair loop has no data-dependent branch). Its time against
/// BM_ForcePass is what loading the neighbours' records costs (docs/performance.md).
static void BM_ForcePassCachedRecords(benchmark::State& st) {
    State& s = state();
    Particles P = s.prop.particles();
    PassWorkspace ws;
    NeighborList nl = s.prop.neighbors();  // a copy, rewired below (pass 2 reads the pairs through it)
    gradient_pass(P, nl, s.cfg.prop.sph, ws);
    const std::size_t n = P.n_real;
    for (std::size_t i = 0; i < n; ++i) {
        const PairSpan ps = ws.pairs(i);
        std::uint32_t t = 0;
        for (std::uint32_t e = 0; e < ps.listed; ++e)
            if (ps.kept(e)) nl.index[nl.offset[i] + e] = static_cast<std::uint32_t>((i + 1 + t++ % 32) % n);
    }
    Field mu;
    for (auto _ : st) force_pass(P, s.cfg.prop.sph, ws, mu, 0.0, best_isa());
    per_particle(st, n);
}
BENCHMARK(BM_ForcePassCachedRecords)->Unit(benchmark::kMillisecond);

static void BM_ConstitutiveAndFracture(benchmark::State& st) {
    State& s = state();
    Particles P = s.prop.particles();
    const Material& m = s.cfg.prop.material;
    PassRecords records;  // where the update writes T
    records.resize(P.size());
    for (auto _ : st) {
        constitutive_pass(P, m, false, records);
        for (std::size_t i = 0; i < P.n_real; ++i) {
            const Sym6 trial = P.S.get(i);
            benchmark::DoNotOptimize(
                radial_return(m.yield, trial, P.eps_p[i], m.G, 1e-8, m.temperature(P.e[i])));
            benchmark::DoNotOptimize(spalls(P.p[i], trial, m.sigma_p));
        }
    }
    per_particle(st, P.n_real);
}
BENCHMARK(BM_ConstitutiveAndFracture)->Unit(benchmark::kMillisecond);

static void BM_FragmentClustering(benchmark::State& st) {
    State& s = state();
    const double link = s.cfg.link * s.cfg.body.lattice;
    for (auto _ : st) benchmark::DoNotOptimize(find_fragments(s.prop.particles(), link).fragments.size());
    per_particle(st, s.prop.particles().n_real);
}
BENCHMARK(BM_FragmentClustering)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
