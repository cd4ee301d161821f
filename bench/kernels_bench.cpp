/** @file
 *  @brief Per-particle cost of each step phase on the paper's N = 17269 sphere, 200 steps into the impact
 *  (plastic zone, failed particles and ghosts present). Each benchmark reports time per particle
 *  ("per_particle" counter, inverted rate). The .../level:K variants run the pair loops and the neighbour
 *  build at a given instruction-set level (0 baseline, 1 x86-64-v3, 2 x86-64-v4; skipped where the CPU
 *  lacks it); the plain ones run the best level. Run: build/bench/kernels_bench [--benchmark_filter=...]. */
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <vector>

#include "analysis/fragments.hpp"
#include "core/cell_grid.hpp"
#include "core/isa.hpp"
#include "core/neighbor_list.hpp"
#include "io/config_builder.hpp"
#include "io/deck.hpp"
#include "io/deck_schema.hpp"
#include "physics/constitutive.hpp"
#include "physics/fracture.hpp"
#include "physics/pair_terms.hpp"
#include "physics/sph_passes.hpp"
#include "physics/strength.hpp"
#include "solver/initial_state.hpp"
#include "solver/propagator.hpp"

using namespace fragsph;

namespace {
/// The shared state: a propagator 200 steps into the N = 17269 impact at 0.6 km/s, in the default scheme
/// or in the ls-dyna one (variable h).
struct State {
    RunConfig cfg;
    Propagator prop;
    explicit State(const char* scheme) : cfg(make_cfg(scheme)), prop(cfg.prop, make_initial_state(cfg)) {
        for (int s = 0; s < 200; ++s) prop.step();
    }
    static RunConfig make_cfg(const char* scheme) {
        Deck d = Deck::from_text(default_deck_text(), "bench");
        d.set("body.diameter=6.35 mm");
        d.set(std::string("sph.scheme=") + scheme);
        d.resolve();
        return prepare_run(d).cfg;
    }
};
State& state() {
    static State s("corrected");
    return s;
}
State& state_ls_dyna() {
    static State s("ls-dyna");
    return s;
}
/// The level a ".../level:K" benchmark asks for; false (and the benchmark skipped) if the CPU lacks it.
bool level_of(benchmark::State& st, Isa& isa) {
    isa = static_cast<Isa>(st.range(0));
    for (Isa s : supported_isas())
        if (s == isa) return true;
    st.SkipWithError("this CPU lacks the instruction-set level");
    return false;
}
void per_particle(benchmark::State& st, std::size_t n) {
    st.counters["per_particle"] = benchmark::Counter(
        static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
}  // namespace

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

/// Diagnostic: pass 2 with each pair evaluated once (the performance issue's pair-once lever), as a plain
/// serial scalar loop over half lists (j > i, and every ghost pair) built once outside the timing: the
/// stress term (T_i + T_j) g and Monaghan's viscosity of the pair, added to i and, with the opposite sign
/// and i's volume and mass, to j. It has no fixed reduction order and no lanes, so it is the best case
/// of that scheme's arithmetic on one thread, to set against BM_ForcePass (per side, in lanes); results
/// are not compared (docs/performance.md, "Each pair once, measured").
static void BM_ForcePassPairOnce(benchmark::State& st) {
    State& s = state();
    Particles P = s.prop.particles();
    const SphParams& sp = s.cfg.prop.sph;
    PassWorkspace ws;
    gradient_pass(P, s.prop.neighbors(), sp, ws);
    Field mu;
    force_pass(P, sp, ws, mu, 0.0, best_isa());  // fills the records
    const std::size_t n = P.n_real;
    std::vector<std::size_t> off{0};
    std::vector<double> hf;
    std::vector<std::uint32_t> hj;
    for (std::size_t i = 0; i < n; ++i) {
        const PairSpan ps = ws.pairs(i);
        const std::vector<std::uint32_t> pj = ps.indices();
        for (std::uint32_t t = 0; t < ps.n; ++t)
            if (pj[t] >= n || pj[t] > i) hf.push_back(ps.factor(t)), hj.push_back(pj[t]);
        off.push_back(hf.size());
    }
    const ForceNode* R = ws.records.force();
    const double h = sp.kernel.h, eta2 = sp.av_eta * sp.av_eta * h * h;
    std::vector<double> fs(3 * n), fv(3 * n), heat(n), mux(n);
    for (auto _ : st) {
        std::fill(fs.begin(), fs.end(), 0.0), std::fill(fv.begin(), fv.end(), 0.0);
        std::fill(heat.begin(), heat.end(), 0.0), std::fill(mux.begin(), mux.end(), 0.0);
        for (std::size_t i = 0; i < n; ++i) {
            const ForceNode& a = R[i];
            double sx = 0, sy = 0, sz = 0, vx = 0, vy = 0, vz = 0, q = 0, m = 0;
            for (std::size_t t = off[i]; t < off[i + 1]; ++t) {
                const std::uint32_t j = hj[t];
                const ForceNode& b = R[j];
                const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z, f = hf[t];
                const double gx = dx * f, gy = dy * f, gz = dz * f;
                double Fx = 0, Fy = 0, Fz = 0;
                add_stress_pair(a.T, b.T, 1.0, gx, gy, gz, Fx, Fy, Fz);
                sx += b.vol * Fx, sy += b.vol * Fy, sz += b.vol * Fz;
                const double dvx = a.vx - b.vx, dvy = a.vy - b.vy, dvz = a.vz - b.vz;
                const double vr = dvx * dx + dvy * dy + dvz * dz;
                double Pi = 0.0, w = 0.0, mu_pair = 0.0;
                if (vr < 0.0) {
                    const auto [mu_ij, Pij] =
                        monaghan_viscosity(h, eta2, sp.av_alpha, sp.av_beta, vr, dx * dx + dy * dy + dz * dz,
                                           a.cs, b.cs, a.rho, b.rho, 1.0);
                    Pi = Pij, w = 0.5 * Pij * (dvx * gx + dvy * gy + dvz * gz);
                    mu_pair = -mu_ij, m = std::max(m, mu_pair);
                    vx += b.mass * Pi * gx, vy += b.mass * Pi * gy, vz += b.mass * Pi * gz, q += b.mass * w;
                }
                if (j < n) {  // the pair's other side
                    fs[3 * j] -= a.vol * Fx, fs[3 * j + 1] -= a.vol * Fy, fs[3 * j + 2] -= a.vol * Fz;
                    fv[3 * j] -= a.mass * Pi * gx, fv[3 * j + 1] -= a.mass * Pi * gy;
                    fv[3 * j + 2] -= a.mass * Pi * gz;
                    heat[j] += a.mass * w;
                    mux[j] = std::max(mux[j], mu_pair);
                }
            }
            fs[3 * i] += sx, fs[3 * i + 1] += sy, fs[3 * i + 2] += sz;
            fv[3 * i] += vx, fv[3 * i + 1] += vy, fv[3 * i + 2] += vz;
            heat[i] += q, mux[i] = std::max(mux[i], m);
        }
        for (std::size_t i = 0; i < n; ++i) {
            const double r = 1.0 / R[i].rho;
            P.acc.x[i] = fs[3 * i] * r - fv[3 * i], P.acc.y[i] = fs[3 * i + 1] * r - fv[3 * i + 1];
            P.acc.z[i] = fs[3 * i + 2] * r - fv[3 * i + 2], P.de[i] = heat[i];
        }
        benchmark::DoNotOptimize(P.acc.x.data());
    }
    st.counters["pairs_per_particle"] = static_cast<double>(hf.size()) / static_cast<double>(n);
    per_particle(st, n);
}
BENCHMARK(BM_ForcePassPairOnce)->Unit(benchmark::kMillisecond);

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
