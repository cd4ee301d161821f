/** @file
 *  @brief Pass 1 in two stages per particle: the pairs within the support are gathered into a contiguous
 *  scratch (scalar loads: gather instructions are slower on the CPUs measured, docs/performance.md), then
 *  one loop evaluates the kernel factors and the next ones (B, then A) sum in 8 fixed lanes
 *  (pair_lanes.hpp), which the compiler maps onto whatever vector width the level has, so every level, and
 *  every thread count, gives the same bits. */
#include "physics/gradient_pairs.hpp"

#include "physics/gather_avx2.hpp"
#include "physics/gather_avx512.hpp"
#include "physics/pair_lanes.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

namespace fragsph {

namespace {

constexpr int kSums = 15;    // B (symmetric, 6) and A (9)
constexpr int kFields = 11;  // scratch arrays per pair

/// f rounded to the nearest value with a float's 24-bit significand, ties to even: the value
/// static_cast<float>(f) holds wherever f is within float's normal range (the kernel factors are, for h from
/// ~1e-8 to ~10 m), by integer operations on f's bits. A float conversion in the lane loop makes GCC
/// vectorise the whole loop at half width (docs/performance.md); these keep it 64-bit throughout.
inline double round_to_float(double f) {
    constexpr std::uint64_t kDropped = (std::uint64_t{1} << 29) - 1;  // the 52 - 23 significand bits cut
    std::uint64_t b = std::bit_cast<std::uint64_t>(f);
    b += (kDropped >> 1) + ((b >> 29) & 1);  // half an ulp of the kept bits, plus one on an odd tie
    return std::bit_cast<double>(b & ~kDropped);
}

/// Per-thread scratch of one particle: the columns, and the gathered neighbour indices.
struct Scratch {
    std::vector<double> cols;
    std::vector<std::uint32_t> j;
    std::vector<double> kept;  ///< with single-precision pairs: the kept factors before they are rounded
};

/// Grows v to at least n elements, within the capacity block_of reserved (no reallocation).
template <class T>
void grow(std::vector<T>& v, std::size_t n) {
    if (v.size() < n) v.resize(n);
}

/// Reserves room in v for n elements, dropping its contents (pass 1 rewrites them) if it must move. It
/// reserves twice n: a reserve is address space, only the pages the pairs fill become resident, and the
/// lists of a run in the ls-dyna scheme lengthen up to ~1.8x, so the blocks move once or not at all.
template <class T>
void reserve_fresh(std::vector<T>& v, std::size_t n) {
    if (v.capacity() >= n) return;
    std::vector<T>().swap(v);
    v.reserve(2 * n);
}

/// Level 4 (AVX-512): stage 1 by whole records and a compress (gather_avx512.hpp); level 3 (AVX2): by
/// records in halves and a permutation table (gather_avx2.hpp); 0: the scalar loop. VarH: each pair at its
/// mean smoothing length (SphParams::variable_h), formed in stage 1 from the records' h, or with contact
/// planes (whose records carry no h) gathered after it from P.h. Corr: the gradient
/// correction (SphParams::corrected); without it B is not summed (C = I), 6 of the 15 sums a pair.
template <bool Contact, KernelKind K, int Level, bool VarH, bool Single, bool Corr>
[[gnu::always_inline]] inline void gradient_particle(Particles& P, const NeighborList& nl,
                                                     const SphParams& sp, PassWorkspace& ws, std::size_t i,
                                                     Scratch& scr, PairBlock& out, std::size_t& pos,
                                                     std::size_t& kpos) {
    const GradientNode* nodes = ws.records.grad();
    const std::uint32_t* idx = nl.index.data();
    const Kernel kern = sp.kernel;
    const double support2 = kern.support() * kern.support();
    // Beyond this margin sqrt(r2)/h >= 2 whatever the rounding: the pair's factor is 0, so it is not
    // gathered.
    // With variable h the list holds pairs up to the largest support; beyond a pair's own the factor is 0.
    // Without contact planes the records carry h (GradientNode::aux), and a pair is kept within its own
    // support (PairSupport), so stage 2 evaluates no pair twice as far out as it needs (docs/performance.md).
    constexpr bool PairSupport = VarH && !Contact;
    const double skip_r2 = VarH ? 4.0 * ws.h_max * ws.h_max * (1.0 + 1e-9) : support2 * (1.0 + 1e-9);
    const GradientNode me = nodes[i];
    const std::uint32_t s0 = nl.offset[i], s1 = nl.offset[i + 1];
    const std::size_t cap = s1 - s0 + lanes::kLanes;
    if (scr.cols.size() < kFields * cap) scr.cols.resize(kFields * cap);
    // The gathered pairs' indices, for h_j: with variable h and contact planes only (without them the records
    // carry h, and stage 1 forms each pair's mean h from them).
    constexpr bool Indices = VarH && !PairSupport;
    // The AVX2 level's stage 1 packs the kept indices in its first sweep whatever the scheme
    // (gather_avx2.hpp).
    if ((Indices || Level == 3) && scr.j.size() < cap) scr.j.resize(cap);
    std::uint32_t* J = scr.j.data();
    // The keep bits of i's list, in the pair block: stage 1 sets those of the pairs it gathers, and those
    // whose factor turns out 0 are cleared after stage 2.
    const std::uint32_t words = keep_words(s1 - s0);
    grow(out.keep, kpos + words);
    std::uint64_t* bits = out.keep.data() + kpos;
    std::fill_n(bits, words, std::uint64_t{0});
    double *X = scr.cols.data(), *Y = X + cap, *Z = Y + cap, *U = Z + cap, *V = U + cap, *W = V + cap;
    double *VOL = W + cap, *R2 = VOL + cap, *CW = R2 + cap, *F = CW + cap, *HH = F + cap;

    // Stage 1: differences of the pairs within the support, in list order (branch-free append).
    std::uint32_t m = 0, s = s0;
#if FRAGSPH_ISA_LEVELS
    if constexpr (Level == 4) {
        const avx512::PairColumns col{X, Y, Z, U, V, W, VOL, R2, CW, HH};
        m = avx512::gather_pairs<Contact, PairSupport, Indices>(nodes, me, idx + s0, s1 - s0, skip_r2, col, J,
                                                                0, bits);
        s = s1;
    } else if constexpr (Level == 3) {
        const avx512::PairColumns col{X, Y, Z, U, V, W, VOL, R2, CW, HH};
        m = avx2::gather_pairs<Contact, PairSupport>(nodes, static_cast<std::uint32_t>(i), idx + s0, s1 - s0,
                                                     skip_r2, col, J, bits);
        s = s0 + (s1 - s0) / 4 * 4;
    }
#endif
    for (; s < s1; ++s) {  // the list, or what the wide loop left of it
        const std::uint32_t j = idx[s];
        const GradientNode& nb = nodes[j];
        const double dx = me.x - nb.x, dy = me.y - nb.y, dz = me.z - nb.z;
        const double r2 = dx * dx + dy * dy + dz * dz;
        X[m] = dx, Y[m] = dy, Z[m] = dz, R2[m] = r2;
        U[m] = nb.vx - me.vx, V[m] = nb.vy - me.vy, W[m] = nb.vz - me.vz, VOL[m] = nb.vol;
        // With contact planes, a pair with a ghost across one counts only while both ends hold.
        if constexpr (Contact) CW[m] = nb.aux >= 2.0 ? 1.0 : nb.aux * (me.aux - 2.0);
        if constexpr (Indices) J[m] = j;
        double lim = skip_r2;
        if constexpr (PairSupport) {
            const double hs = me.aux + nb.aux;
            lim = hs * hs * (1.0 + 1e-9);
            HH[m] = 0.5 * hs;
        }
        const std::uint32_t kept = r2 > lim ? 0u : 1u;
        bits[(s - s0) / 64] |= std::uint64_t{kept} << ((s - s0) % 64);
        m += kept;
    }
    // Padding to whole lane groups: beyond the support (f = 0) with zero differences, so it adds zeros.
    const std::uint32_t m_pad = lanes::padded(m);
    for (std::uint32_t k = m; k < m_pad; ++k)
        X[k] = Y[k] = Z[k] = U[k] = V[k] = W[k] = VOL[k] = CW[k] = 0.0, R2[k] = 4.0 * support2;
    if constexpr (VarH) {
        const double* h = P.h.data();
        const double hi = h[i];
        if constexpr (Indices)
            for (std::uint32_t k = 0; k < m; ++k) HH[k] = 0.5 * (hi + h[J[k]]);
        for (std::uint32_t k = m; k < m_pad; ++k) HH[k] = hi, R2[k] = 16.0 * ws.h_max * ws.h_max;
    }

    // Stage 2a: the kernel factors in a loop of their own, so that the square roots and divisions of one
    // group overlap those of the next. In one loop with the sums, the chain from r2 through the divider to
    // the sums filled the out-of-order window (docs/performance.md, "How the pair passes are made fast").
#pragma omp simd
    for (std::size_t k = 0; k < m_pad; ++k) {
        double f;
        if constexpr (VarH)
            f = kern.grad_factor_at<K>(R2[k], HH[k]);
        else
            f = kern.grad_factor_of<K>(R2[k]);
        if constexpr (Contact) f *= CW[k];
        // Single-precision pairs: B and A are summed over the rounded factors that pass 2 will read, so
        // C_i corrects the gradients pass 2 uses (exact linear fields and angular momentum hold). A
        // compile-time switch: a run-time test here kept the lanes from vectorising (pass 1 3x slower).
        if constexpr (Single) f = round_to_float(f);
        F[k] = f;
    }
    // Stage 2b: the sums B += (r_j - r_i) (x) g, A += (v_j - v_i) (x) g, g = V_j grad_i W, in a loop each:
    // the 30 lane sums of both at AVX2 (two halves of 15) do not fit its 16 registers, so one loop spilled
    // them (44 stack references); apart, each loop forms g itself, to the same bits.
    alignas(64) double acc[kSums][lanes::kLanes] = {};
    // Each group through its own base pointers: with a 32-bit k0 + l the compiler cannot prove the lanes
    // contiguous (it may wrap) and emulates gathers and scatters.
    if constexpr (Corr) {
        for (std::size_t k0 = 0; k0 < m_pad; k0 += lanes::kLanes) {
            const double *x = X + k0, *y = Y + k0, *z = Z + k0, *vol = VOL + k0, *fk = F + k0;
#pragma omp simd
            for (std::size_t l = 0; l < lanes::kLanes; ++l) {
                const double dx = x[l], dy = y[l], dz = z[l];
                const double fv = vol[l] * fk[l];
                const double gx = dx * fv, gy = dy * fv, gz = dz * fv;
                acc[0][l] -= dx * gx, acc[1][l] -= dx * gy, acc[2][l] -= dx * gz;
                acc[3][l] -= dy * gy, acc[4][l] -= dy * gz, acc[5][l] -= dz * gz;
            }
        }
    }
    for (std::size_t k0 = 0; k0 < m_pad; k0 += lanes::kLanes) {
        const double *x = X + k0, *y = Y + k0, *z = Z + k0, *u = U + k0, *v = V + k0, *w = W + k0;
        const double *vol = VOL + k0, *fk = F + k0;
#pragma omp simd
        for (std::size_t l = 0; l < lanes::kLanes; ++l) {
            const double dx = x[l], dy = y[l], dz = z[l];
            const double fv = vol[l] * fk[l];
            const double gx = dx * fv, gy = dy * fv, gz = dz * fv;
            const double dvx = u[l], dvy = v[l], dvz = w[l];
            acc[6][l] += dvx * gx, acc[7][l] += dvx * gy, acc[8][l] += dvx * gz;
            acc[9][l] += dvy * gx, acc[10][l] += dvy * gy, acc[11][l] += dvy * gz;
            acc[12][l] += dvz * gx, acc[13][l] += dvz * gy, acc[14][l] += dvz * gz;
        }
    }
    // Pairs with f = 0 (the 1e-9 margin, or a contact pair that let go) are dropped; list order is kept.
    // The factors go to the thread's block at once (a whole lane group may be written past the kept ones;
    // the block reserved its listed pairs and a group, so this never reallocates). With single-precision
    // pairs they are compacted in the scratch and stored as floats after (exactly: stage 2 rounded them).
    if constexpr (Single) {
        grow(scr.kept, m + lanes::kLanes);
    } else {
        grow(out.f, pos + m + lanes::kLanes);
    }
    double* pair_f = Single ? scr.kept.data() : out.f.data() + pos;
    std::uint32_t k = 0, t = 0;
#if FRAGSPH_ISA_LEVELS
    if constexpr (Level == 4) k = avx512::compact_pairs(F, m, pair_f, t);
    if constexpr (Level == 3) k = avx2::compact_pairs(F, m, pair_f, t);
#endif
    for (; t < m; ++t) {  // the pairs, or what the wide loop left of them
        pair_f[k] = F[t];
        k += F[t] != 0.0 ? 1u : 0u;
    }
    if (k != m) {  // rare: clear the bits of the gathered pairs whose factor is 0 (the q-th set bit is F[q])
        std::uint32_t q = 0;
        for (std::uint32_t w = 0; w < words; ++w)
            for (std::uint64_t b = bits[w]; b != 0; b &= b - 1, ++q)
                if (F[q] == 0.0) bits[w] &= ~(b & -b);
    }
    if constexpr (Single) {
        grow(out.f32, pos + k);
        for (std::uint32_t q = 0; q < k; ++q) out.f32[pos + q] = static_cast<float>(pair_f[q]);
    }
    ws.pair_off[i] = static_cast<std::uint32_t>(pos);
    ws.keep_off[i] = static_cast<std::uint32_t>(kpos);
    ws.pair_n[i] = k;
    pos += k;
    kpos += words;

    double a[9];
    for (int c = 0; c < 9; ++c) a[c] = lanes::sum(acc[6 + c]);
    Mat3 A;
    A << a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[7], a[8];
    Mat3 C = Mat3::Identity();
    if constexpr (Corr) {
        double b[6];
        for (int c = 0; c < 6; ++c) b[c] = lanes::sum(acc[c]);
        Mat3 B;
        B << b[0], b[1], b[2], b[1], b[3], b[4], b[2], b[4], b[5];
        const double fill = B.trace() / 3.0;
        if (fill > sp.min_fill && B.determinant() > sp.min_isotropy * fill * fill * fill)
            C = B.inverse().transpose();
    }
    if (Corr || !P.corr.c[0].empty()) P.corr.set(i, C);  // without the correction C = I is not stored
    if (sp.density_form)
        P.L.set(i, A * (1.0 / P.rho[i]));  // sum_j (m_j / rho_i) ...: C = I in this form
    else if constexpr (Corr)
        P.L.set(i, A * C.transpose());
    else
        P.L.set(i, A);  // A I^T is A to the bit: A has no -0 (its sums start at +0), so a + 0 + 0 = a
}

/// The block loop at one level and smoothing; its scratch is per thread and kept, so nothing is allocated
/// once warm.
template <int Level, bool VarH, bool Single, bool Corr>
[[gnu::always_inline]] inline void block_of(Particles& P, const NeighborList& nl, const SphParams& sp,
                                            PassWorkspace& ws, PairBlock& out) {
    thread_local Scratch scr;
    constexpr KernelKind cubic = KernelKind::CubicSpline, wendland = KernelKind::WendlandC2;
    const bool c = sp.contact, w = sp.kernel.kind == wendland;
    // The block's pairs are at most its listed pairs (and a lane group the compaction may write past).
    const std::size_t listed = nl.offset[out.i1] - nl.offset[out.i0] + lanes::kLanes;
    if constexpr (Single) {
        std::vector<double>().swap(out.f);
        reserve_fresh(out.f32, listed);
    } else {
        std::vector<float>().swap(out.f32);
        reserve_fresh(out.f, listed);
    }
    // Each particle's keep bits are at most its listed entries / 64 and one word.
    reserve_fresh(out.keep, (nl.offset[out.i1] - nl.offset[out.i0]) / 64 + (out.i1 - out.i0) + 1);
    std::size_t pos = 0, kpos = 0;
    for (std::size_t i = out.i0; i < out.i1; ++i) {
        if (c)
            w ? gradient_particle<true, wendland, Level, VarH, Single, Corr>(P, nl, sp, ws, i, scr, out, pos,
                                                                             kpos)
              : gradient_particle<true, cubic, Level, VarH, Single, Corr>(P, nl, sp, ws, i, scr, out, pos,
                                                                          kpos);
        else
            w ? gradient_particle<false, wendland, Level, VarH, Single, Corr>(P, nl, sp, ws, i, scr, out, pos,
                                                                              kpos)
              : gradient_particle<false, cubic, Level, VarH, Single, Corr>(P, nl, sp, ws, i, scr, out, pos,
                                                                           kpos);
    }
}

/// The correction as a compile-time switch too: a run-time test inside the lanes keeps them from vectorising.
template <int Level, bool VarH, bool Single>
[[gnu::always_inline]] inline void block_corr(Particles& P, const NeighborList& nl, const SphParams& sp,
                                              PassWorkspace& ws, PairBlock& out) {
    sp.corrected ? block_of<Level, VarH, Single, true>(P, nl, sp, ws, out)
                 : block_of<Level, VarH, Single, false>(P, nl, sp, ws, out);
}

template <int Level>
[[gnu::always_inline]] inline void block(Particles& P, const NeighborList& nl, const SphParams& sp,
                                         PassWorkspace& ws, PairBlock& out) {
    if (sp.single_pairs)
        sp.variable_h ? block_corr<Level, true, true>(P, nl, sp, ws, out)
                      : block_corr<Level, false, true>(P, nl, sp, ws, out);
    else
        sp.variable_h ? block_corr<Level, true, false>(P, nl, sp, ws, out)
                      : block_corr<Level, false, false>(P, nl, sp, ws, out);
}

void block_baseline(Particles& P, const NeighborList& nl, const SphParams& sp, PassWorkspace& ws,
                    PairBlock& out) {
    block<0>(P, nl, sp, ws, out);
}

#if FRAGSPH_ISA_LEVELS
[[gnu::target("arch=x86-64-v3")]] void block_v3(Particles& P, const NeighborList& nl, const SphParams& sp,
                                                PassWorkspace& ws, PairBlock& out) {
    block<3>(P, nl, sp, ws, out);
}
[[gnu::target("arch=x86-64-v4")]] void block_v4(Particles& P, const NeighborList& nl, const SphParams& sp,
                                                PassWorkspace& ws, PairBlock& out) {
    block<4>(P, nl, sp, ws, out);
}
#endif

}  // namespace

void gradient_block(Isa isa, Particles& P, const NeighborList& nl, const SphParams& sp, PassWorkspace& ws,
                    PairBlock& out) {
#if FRAGSPH_ISA_LEVELS
    if (isa == Isa::V4) return block_v4(P, nl, sp, ws, out);
    if (isa == Isa::V3) return block_v3(P, nl, sp, ws, out);
#endif
    (void)isa;
    block_baseline(P, nl, sp, ws, out);
}

}  // namespace fragsph
