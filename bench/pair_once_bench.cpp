/** @file
 *  @brief Diagnostics of the performance issue's pair-once lever: pass 2 with each pair evaluated once and
 *  applied to both of its particles, against BM_ForcePass (each pair from both sides, in lanes). Serial,
 *  on one thread, over half lists (j > i, and every ghost pair) built once outside the timing, without any
 *  of the machinery that bit-identical results for any thread count would need: each is the best case of
 *  its form of the pass. BM_ForcePassPairOnce is a plain scalar loop; BM_ForcePassPairOnceLanes is the
 *  production pass's own structure on half lists (the records transposed at the AVX2 level, the viscosity
 *  in 8 lanes), with the pair terms for j transposed into rows of j's 64-byte record and added as vectors.
 *  Both report how far their accelerations lie from the per-side pass's (max_rel_dev, the largest
 *  difference over the largest acceleration: round-off, ~1e-15) and the pairs a particle they evaluate
 *  (docs/performance.md, "Each pair once, measured"). */
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "physics/gather_avx2.hpp"
#include "physics/pair_lanes.hpp"
#include "physics/pair_terms.hpp"
#include "physics/sph_passes.hpp"

#include "bench_state.hpp"

using namespace fragsph;
using namespace fragsph::bench;

namespace {

/// Each pair once: the pairs of real i with a real j > i or with a ghost, their kernel factors, and the
/// records of pass 2, from a per-side pass over the bench state.
struct HalfLists {
    Particles P;
    PassWorkspace ws;
    Field mu;
    std::vector<std::size_t> off{0};
    std::vector<double> f;
    std::vector<std::uint32_t> j;
    std::size_t n = 0;
    explicit HalfLists(State& s) : P(s.prop.particles()) {
        const SphParams& sp = s.cfg.prop.sph;
        gradient_pass(P, s.prop.neighbors(), sp, ws);
        force_pass(P, sp, ws, mu, 0.0, best_isa());  // fills the records, and the per-side acceleration
        n = P.n_real;
        for (std::size_t i = 0; i < n; ++i) {
            const PairSpan ps = ws.pairs(i);
            const std::vector<std::uint32_t> pj = ps.indices();
            for (std::uint32_t t = 0; t < ps.n; ++t)
                if (pj[t] >= n || pj[t] > i) f.push_back(ps.factor(t)), j.push_back(pj[t]);
            off.push_back(f.size());
        }
    }
};

/// What a pair-once pass accumulates for every real, in one 64-byte record (the scatter to j then touches
/// one cache line): the stress sums (rho_i a) x y z, the heating, the viscous acceleration x y z, the
/// largest mu.
struct Sums {
    enum { FS = 0, HEAT = 3, FV = 4, MUX = 7, kPer = 8 };
    std::vector<double> v;
    explicit Sums(std::size_t n) : v(kPer * n) {}
    double* at(std::size_t i) { return v.data() + kPer * i; }
    const double* at(std::size_t i) const { return v.data() + kPer * i; }
    void clear() { std::fill(v.begin(), v.end(), 0.0); }
};

/// The largest |a - a_per_side| over the reals, relative to the largest |a_per_side|.
double deviation(const HalfLists& hl, const Sums& o) {
    double dmax = 0.0, amax = 0.0;
    for (std::size_t i = 0; i < hl.n; ++i) {
        const double r = 1.0 / hl.ws.records.force()[i].rho;
        const double* s = o.at(i);
        const double a[3] = {s[Sums::FS] * r - s[Sums::FV], s[Sums::FS + 1] * r - s[Sums::FV + 1],
                             s[Sums::FS + 2] * r - s[Sums::FV + 2]};
        const double b[3] = {hl.P.acc.x[i], hl.P.acc.y[i], hl.P.acc.z[i]};
        for (int c = 0; c < 3; ++c)
            dmax = std::max(dmax, std::abs(a[c] - b[c])), amax = std::max(amax, std::abs(b[c]));
    }
    return dmax / amax;
}

void finish(benchmark::State& st, const HalfLists& hl, const Sums& o) {
    st.counters["pairs_per_particle"] = static_cast<double>(hl.f.size()) / static_cast<double>(hl.n);
    st.counters["max_rel_dev"] = deviation(hl, o);
    per_particle(st, hl.n);
}

}  // namespace

/// The plain scalar loop: the stress term (T_i + T_j) g and Monaghan's viscosity of the pair, added to i
/// and, with the opposite sign and i's volume and mass, to j.
static void BM_ForcePassPairOnce(benchmark::State& st) {
    const HalfLists hl(state());
    const SphParams& sp = state().cfg.prop.sph;
    const ForceNode* R = hl.ws.records.force();
    const double h = sp.kernel.h, eta2 = sp.av_eta * sp.av_eta * h * h;
    const std::size_t n = hl.n;
    Sums o(n);
    for (auto _ : st) {
        o.clear();
        for (std::size_t i = 0; i < n; ++i) {
            const ForceNode& a = R[i];
            double sx = 0, sy = 0, sz = 0, vx = 0, vy = 0, vz = 0, q = 0, m = 0;
            for (std::size_t t = hl.off[i]; t < hl.off[i + 1]; ++t) {
                const std::uint32_t j = hl.j[t];
                const ForceNode& b = R[j];
                const double dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z, f = hl.f[t];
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
                    double* r = o.at(j);
                    r[Sums::FS] -= a.vol * Fx, r[Sums::FS + 1] -= a.vol * Fy, r[Sums::FS + 2] -= a.vol * Fz;
                    r[Sums::FV] -= a.mass * Pi * gx, r[Sums::FV + 1] -= a.mass * Pi * gy;
                    r[Sums::FV + 2] -= a.mass * Pi * gz;
                    r[Sums::HEAT] += a.mass * w;
                    r[Sums::MUX] = std::max(r[Sums::MUX], mu_pair);
                }
            }
            double* r = o.at(i);
            r[Sums::FS] += sx, r[Sums::FS + 1] += sy, r[Sums::FS + 2] += sz;
            r[Sums::FV] += vx, r[Sums::FV + 1] += vy, r[Sums::FV + 2] += vz;
            r[Sums::HEAT] += q, r[Sums::MUX] = std::max(r[Sums::MUX], m);
        }
        benchmark::DoNotOptimize(o.v.data());
    }
    finish(st, hl, o);
}
BENCHMARK(BM_ForcePassPairOnce)->Unit(benchmark::kMillisecond);

#if FRAGSPH_ISA_LEVELS
namespace {

/// The scratch columns of the lanes version: stage 1 writes the differences, the neighbour's fields and
/// the pair's stress force (T_i + T_j) g; stage 2 the pair's viscous terms for the scatter.
enum Col { DX, DY, DZ, DVX, DVY, DVZ, F, CS, RHO, MASS, VOL, FX, FY, FZ, PGX, PGY, PGZ, WH, MU, kCols };

/// One row of (T_i + T_j) g, grouped as add_stress_pair groups it.
[[gnu::target("arch=x86-64-v3")]] inline __m256d pair_row(__m256d ti0, __m256d ti1, __m256d ti2, __m256d t0,
                                                          __m256d t1, __m256d t2, __m256d gx, __m256d gy,
                                                          __m256d gz) {
    return _mm256_add_pd(
        _mm256_add_pd(_mm256_mul_pd(_mm256_add_pd(ti0, t0), gx), _mm256_mul_pd(_mm256_add_pd(ti1, t1), gy)),
        _mm256_mul_pd(_mm256_add_pd(ti2, t2), gz));
}

[[gnu::target("arch=x86-64-v3")]] void pair_once_lanes(const HalfLists& hl, const SphParams& sp, Sums& o,
                                                       std::vector<double>& scratch) {
    const ForceNode* R = hl.ws.records.force();
    const double h = sp.kernel.h, eta2 = sp.av_eta * sp.av_eta * h * h;
    const double alpha = sp.av_alpha, beta = sp.av_beta;
    const std::size_t n = hl.n;
    alignas(64) double sink[Sums::kPer] = {};  // where the terms for a ghost go
    for (std::size_t i = 0; i < n; ++i) {
        const ForceNode& me = R[i];
        const std::uint32_t* pj = hl.j.data() + hl.off[i];
        const double* pf = hl.f.data() + hl.off[i];
        const auto m = static_cast<std::uint32_t>(hl.off[i + 1] - hl.off[i]);
        const std::uint32_t m_pad = lanes::padded(m);
        const std::size_t cap = m_pad + lanes::kLanes;
        if (scratch.size() < kCols * cap) scratch.resize(kCols * cap);
        double* c[kCols];
        for (int k = 0; k < kCols; ++k) c[k] = scratch.data() + k * cap;

        // Stage 1: four records at a time in five quarters, as the per-side pass reads them.
        __m256d ti[9];
        for (int k = 0; k < 9; ++k) ti[k] = _mm256_broadcast_sd(&me.T[k]);
        std::uint32_t s = 0;
        for (; s + 4 <= m; s += 4) {
            const double* rec[4];
            for (int q = 0; q < 4; ++q) rec[q] = &R[pj[s + q]].x;
            __m256d a[4], b[4], r[4], t[4], u[4];
            avx2::quarter(rec, 0, a);  // x y z vx
            avx2::quarter(rec, 1, b);  // vy vz vol mass
            avx2::quarter(rec, 2, r);  // rho cs T0 T1
            avx2::quarter(rec, 3, t);  // T2 T3 T4 T5
            avx2::quarter(rec, 4, u);  // T6 T7 T8 h
            const __m256d f = _mm256_loadu_pd(pf + s);
            const __m256d dx = _mm256_sub_pd(_mm256_broadcast_sd(&me.x), a[0]),
                          dy = _mm256_sub_pd(_mm256_broadcast_sd(&me.y), a[1]),
                          dz = _mm256_sub_pd(_mm256_broadcast_sd(&me.z), a[2]);
            const __m256d gx = _mm256_mul_pd(dx, f), gy = _mm256_mul_pd(dy, f), gz = _mm256_mul_pd(dz, f);
            _mm256_storeu_pd(c[DX] + s, dx), _mm256_storeu_pd(c[DY] + s, dy), _mm256_storeu_pd(c[DZ] + s, dz);
            _mm256_storeu_pd(c[DVX] + s, _mm256_sub_pd(_mm256_broadcast_sd(&me.vx), a[3]));
            _mm256_storeu_pd(c[DVY] + s, _mm256_sub_pd(_mm256_broadcast_sd(&me.vy), b[0]));
            _mm256_storeu_pd(c[DVZ] + s, _mm256_sub_pd(_mm256_broadcast_sd(&me.vz), b[1]));
            _mm256_storeu_pd(c[VOL] + s, b[2]), _mm256_storeu_pd(c[MASS] + s, b[3]);
            _mm256_storeu_pd(c[RHO] + s, r[0]), _mm256_storeu_pd(c[CS] + s, r[1]),
                _mm256_storeu_pd(c[F] + s, f);
            _mm256_storeu_pd(c[FX] + s, pair_row(ti[0], ti[1], ti[2], r[2], r[3], t[0], gx, gy, gz));
            _mm256_storeu_pd(c[FY] + s, pair_row(ti[3], ti[4], ti[5], t[1], t[2], t[3], gx, gy, gz));
            _mm256_storeu_pd(c[FZ] + s, pair_row(ti[6], ti[7], ti[8], u[0], u[1], u[2], gx, gy, gz));
        }
        for (; s < m; ++s) {
            const ForceNode& nb = R[pj[s]];
            const double f = pf[s], dx = me.x - nb.x, dy = me.y - nb.y, dz = me.z - nb.z;
            c[DX][s] = dx, c[DY][s] = dy, c[DZ][s] = dz, c[F][s] = f;
            c[DVX][s] = me.vx - nb.vx, c[DVY][s] = me.vy - nb.vy, c[DVZ][s] = me.vz - nb.vz;
            c[VOL][s] = nb.vol, c[MASS][s] = nb.mass, c[RHO][s] = nb.rho, c[CS][s] = nb.cs;
            double Fx = 0, Fy = 0, Fz = 0;
            add_stress_pair(me.T, nb.T, 1.0, dx * f, dy * f, dz * f, Fx, Fy, Fz);
            c[FX][s] = Fx, c[FY][s] = Fy, c[FZ][s] = Fz;
        }
        for (std::uint32_t t = m; t < m_pad; ++t) {  // padding that adds zeros
            for (int k = 0; k < kCols; ++k) c[k][t] = 0.0;
            c[DX][t] = h, c[RHO][t] = me.rho;
        }

        // Stage 2: the viscosity in 8 lanes, i's sums in the lanes, the pair's terms for j to the scratch.
        alignas(64) double acc[7][lanes::kLanes] = {};
        alignas(64) double mu_lane[lanes::kLanes] = {};
        // Each group through its own base pointers, as in the per-side pass (the compiler then proves the
        // lanes contiguous).
        for (std::size_t k0 = 0; k0 < m_pad; k0 += lanes::kLanes) {
            const double *x = c[DX] + k0, *y = c[DY] + k0, *z = c[DZ] + k0, *fv = c[F] + k0;
            const double *u = c[DVX] + k0, *v = c[DVY] + k0, *w = c[DVZ] + k0, *cs = c[CS] + k0;
            const double *rho = c[RHO] + k0, *vol = c[VOL] + k0, *mass = c[MASS] + k0;
            const double *fx = c[FX] + k0, *fy = c[FY] + k0, *fz = c[FZ] + k0;
            double *px = c[PGX] + k0, *py = c[PGY] + k0, *pz = c[PGZ] + k0, *wh = c[WH] + k0,
                   *mu_out = c[MU] + k0;
#pragma omp simd
            for (std::size_t l = 0; l < lanes::kLanes; ++l) {
                const double dx = x[l], dy = y[l], dz = z[l], fk = fv[l];
                const double dvx = u[l], dvy = v[l], dvz = w[l];
                const double gx = dx * fk, gy = dy * fk, gz = dz * fk;
                const double vr = dvx * dx + dvy * dy + dvz * dz, r2 = dx * dx + dy * dy + dz * dz;
                // Approaching pairs only, by the viscosity of min(vr, 0): zero for a separating pair, and no
                // select (with one GCC moved the second division into a branch, and the loop stayed scalar).
                const auto [mu, Pi] = monaghan_viscosity(h, eta2, alpha, beta, std::min(vr, 0.0), r2, me.cs,
                                                         cs[l], me.rho, rho[l], 1.0);
                const double mup = -mu;
                const double pgx = Pi * gx, pgy = Pi * gy, pgz = Pi * gz;
                const double wk = 0.5 * Pi * (dvx * gx + dvy * gy + dvz * gz);
                acc[0][l] += vol[l] * fx[l], acc[1][l] += vol[l] * fy[l], acc[2][l] += vol[l] * fz[l];
                acc[3][l] += mass[l] * pgx, acc[4][l] += mass[l] * pgy, acc[5][l] += mass[l] * pgz;
                acc[6][l] += mass[l] * wk;
                mu_lane[l] = std::max(mu_lane[l], mup);
                px[l] = pgx, py[l] = pgy, pz[l] = pgz, wh[l] = wk, mu_out[l] = mup;
            }
        }
        // Stage 3: the other side of each pair with a real, scattered.
        const double vi = me.vol, mi = me.mass;
        const double *fx = c[FX], *fy = c[FY], *fz = c[FZ], *px = c[PGX], *py = c[PGY], *pz = c[PGZ];
        const double *wh = c[WH], *mu_out = c[MU];
        // Four pairs at a time: their terms transposed into one row of each half of j's record (a ghost's
        // go to a sink), added as vectors, the largest mu by a max in the last lane.
        const __m256d nvi = _mm256_set1_pd(-vi), nmi = _mm256_set1_pd(-mi), pmi = _mm256_set1_pd(mi);
        std::uint32_t t = 0;
        for (; t + 4 <= m; t += 4) {
            const __m256d a[4] = {
                _mm256_mul_pd(nvi, _mm256_loadu_pd(fx + t)), _mm256_mul_pd(nvi, _mm256_loadu_pd(fy + t)),
                _mm256_mul_pd(nvi, _mm256_loadu_pd(fz + t)), _mm256_mul_pd(pmi, _mm256_loadu_pd(wh + t))};
            const __m256d b[4] = {_mm256_mul_pd(nmi, _mm256_loadu_pd(px + t)),
                                  _mm256_mul_pd(nmi, _mm256_loadu_pd(py + t)),
                                  _mm256_mul_pd(nmi, _mm256_loadu_pd(pz + t)), _mm256_loadu_pd(mu_out + t)};
            __m256d ra[4], rb[4];
            avx2::transpose4(a, ra), avx2::transpose4(b, rb);
            for (int q = 0; q < 4; ++q) {
                const std::uint32_t j = pj[t + q];
                double* r = j < n ? o.at(j) : sink;
                _mm256_storeu_pd(r, _mm256_add_pd(_mm256_loadu_pd(r), ra[q]));
                const __m256d old = _mm256_loadu_pd(r + 4);
                _mm256_storeu_pd(r + 4,
                                 _mm256_blend_pd(_mm256_add_pd(old, rb[q]), _mm256_max_pd(old, rb[q]), 8));
            }
        }
        for (; t < m; ++t) {
            const std::uint32_t j = pj[t];
            if (j >= n) continue;
            double* b = o.at(j);
            b[Sums::FS] -= vi * fx[t], b[Sums::FS + 1] -= vi * fy[t], b[Sums::FS + 2] -= vi * fz[t];
            b[Sums::FV] -= mi * px[t], b[Sums::FV + 1] -= mi * py[t], b[Sums::FV + 2] -= mi * pz[t];
            b[Sums::HEAT] += mi * wh[t];
            b[Sums::MUX] = std::max(b[Sums::MUX], mu_out[t]);
        }
        double* b = o.at(i);
        for (int a = 0; a < 3; ++a)
            b[Sums::FS + a] += lanes::sum(acc[a]), b[Sums::FV + a] += lanes::sum(acc[3 + a]);
        b[Sums::HEAT] += lanes::sum(acc[6]), b[Sums::MUX] = std::max(b[Sums::MUX], lanes::max(mu_lane));
    }
}

}  // namespace

/// The production pass's structure on half lists, at the AVX2 level.
static void BM_ForcePassPairOnceLanes(benchmark::State& st) {
    if (!cpu_has(Isa::V3)) {
        st.SkipWithError("this CPU lacks AVX2");
        return;
    }
    const HalfLists hl(state());
    Sums o(hl.n);
    std::vector<double> scratch;
    for (auto _ : st) {
        o.clear();
        pair_once_lanes(hl, state().cfg.prop.sph, o, scratch);
        benchmark::DoNotOptimize(o.v.data());
    }
    finish(st, hl, o);
}
BENCHMARK(BM_ForcePassPairOnceLanes)->Unit(benchmark::kMillisecond);
#endif
