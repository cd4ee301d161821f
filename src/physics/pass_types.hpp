/** @file
 *  @brief The types the SPH passes share: the numerical parameters (SphParams), the packed neighbour records
 *  of pass 1 and pass 2, and the scratch kept between steps. The drivers (sph_passes.hpp) and the vectorised
 *  pair loops (gradient_pairs.hpp, force_pairs.hpp) include this header, so the physics arrows point one
 *  way. */
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

#include "core/balanced_blocks.hpp"
#include "core/heap_bytes.hpp"
#include "core/kernel.hpp"
#include "core/neighbor_list.hpp"

namespace fragsph {

/// The numerical parameters of the passes. The fields a deck key sets carry no default (value-initialised to
/// zero): the schema (io/deck_schema.cpp) is the one place defaults are written.
struct SphParams {
    Kernel kernel;
    bool corrected{};  ///< kernel-gradient correction on/off (off: C = I)
    /// The momentum equation's form. Off (the volume form, Bonet & Lok 1999): m_i dv_i/dt = sum_j V_i V_j
    /// (T_i + T_j) grad W with T = sigma C, and L_i = sum_j V_j (v_j - v_i) (x) C_i grad W. On (the density
    /// form, Monaghan 1992; Libersky & Petschek 1991): dv_i/dt = sum_j m_j (sigma_i / rho_i^2 + sigma_j /
    /// rho_j^2) grad W, with the velocity gradient that keeps energy exactly, L_i = sum_j (m_j / rho_i)
    /// (v_j - v_i) (x) grad W (so drho_i/dt = sum_j m_j v_ij . grad W). Needs plain gradients (C = I): the
    /// passes then carry the mass where they carry the volume, and T = sigma / rho^2.
    bool density_form{};
    /// Variable smoothing length (LS-DYNA's default): each particle carries its own h (Particles::h, with
    /// dh/dt = h div v / 3 between h_min and h_max times kernel.h), and a pair uses the mean h_ij = (h_i +
    /// h_j) / 2 in the kernel and the viscosity, so that grad_i W_ij = -grad_j W_ji holds exactly. Off: every
    /// pair uses kernel.h.
    bool variable_h{};
    double h_min{};     ///< lower bound of h / kernel.h [-]
    double h_max{};     ///< upper bound of h / kernel.h [-]
    double av_alpha{};  ///< linear viscosity coefficient [-]
    double av_beta{};   ///< quadratic viscosity coefficient [-]
    double skin{};      ///< neighbour-list skin as a fraction of the support 2h [-]
    double av_eta{};    ///< eta/h in mu_ij = h v_ij.r_ij / (r_ij^2 + eta^2) [-]
    /// The correction is dropped (C = I) where B is near-singular: det(B) / (tr(B)/3)^3 below min_isotropy
    /// (neighbours on a line or in a plane), or tr(B)/3 below min_fill (a nearly empty neighbourhood).
    double min_isotropy = 0.01;
    double min_fill = 0.1;
    /// Monaghan's (2000) artificial stress against the tensile instability (Gray, Monaghan & Swift 2001):
    /// a pair term m_j f^n (R_i + R_j) grad W with f = W(r) / W(dp) and R the tensile principal stresses
    /// times -art_stress / rho^2. 0 switches it off.
    double art_stress{};
    int art_stress_n{};  ///< exponent n
    double dp = 0.0;     ///< initial particle spacing dp [m] (the lattice period)
    /// Some planes are contact planes (SymmetryPlane::contact): pass 1 then weighs every pair of a real i
    /// and a ghost g across such a plane by holds(i) holds(source of g), so that a particle that has let go
    /// of the plane (Particles::released) neither sees nor is seen by the mirror body.
    bool contact = false;
    /// Hourglass penalty factor xi of Zhang, Wu, Lourenco & Hu (2024): each step adds to every particle's
    /// accumulated penalty acceleration xi G dt sum_j V_j (dW/dr / r) e_ij / rho_i, where
    /// e_ij = v_ij - (L_i + L_j)/2 r_ij is the part of the pair's relative velocity that the velocity
    /// gradients do not predict (zero for linear fields). Summed over the steps it is a stiffness on the
    /// zigzag (zero-energy) displacement. 0 switches it off.
    double hourglass{};
    /// Pass 1 stores each pair's kernel factor for pass 2 in single precision (PairBlock::f32, 4 bytes a
    /// pair fewer; pass 2 widens it to double and accumulates in double). Off: in double (PairBlock::f).
    bool single_pairs{};
    bool operator==(const SphParams&) const = default;
};

/// What a neighbour contributes to pass 1: position [m], velocity [m/s], volume m/rho [m^3], and aux: with
/// contact planes its contact code (2 + holds for a real, holds(source) for a ghost across a contact plane,
/// 2 for any other ghost); else, with variable h, its smoothing length [m], so that stage 1 keeps only the
/// pairs within their own support; else 0.
struct alignas(64) GradientNode {
    double x, y, z, vx, vy, vz, vol, aux;
};

/// What a neighbour contributes to pass 2: position, velocity, volume, mass [kg], density, sound speed,
/// T = sigma C [Pa] (row-major), smoothing length [m] (variable h only). 160 bytes, five 32-byte quarters
/// (the AVX2 level's aligned loads); the AVX-512 level loads two 64-byte blocks and a quarter, unaligned for
/// every other record, which never splits a 32-byte half across cache lines.
struct alignas(32) ForceNode {
    double x, y, z, vx, vy, vz, vol, mass, rho, cs;
    double T[9];
    double h;
};

/// The neighbour records of both passes in one buffer: pass 1's are not read once pass 2 writes its own (the
/// constitutive update between them changes neither m nor rho), so pass 2's take their place, 64 B a
/// particle fewer than two buffers. A pass begins each record's lifetime as it writes it (`put`). The buffer
/// is of 64-byte blocks, so pass 1's records (64 B) are aligned to them and pass 2's (160 B) to 32 bytes.
class PassRecords {
public:
    /// Room for n records of either kind; the contents are not kept.
    void resize(std::size_t n) {
        size_scratch(buf_, (n * sizeof(ForceNode) + sizeof(Block) - 1) / sizeof(Block));
    }
    /// Writes record j of pass 1, or begins record j of pass 2 for its caller to fill; each kind is an array
    /// of its own from the buffer's start (pass 1's in its first 64 / 160), whose bytes the other kind
    /// reuses. Pass 2's records are begun once pass 1 is done, by the constitutive update (the reals' T)
    /// and the ghosts' sync (theirs), and force_pass fills in the rest (force_mut).
    void put(std::size_t j, const GradientNode& g) { ::new (at(j * sizeof(GradientNode))) GradientNode(g); }
    ForceNode& begin_force(std::size_t j) { return *::new (at(j * sizeof(ForceNode))) ForceNode; }
    ForceNode& force_mut(std::size_t j) {
        return *std::launder(reinterpret_cast<ForceNode*>(at(j * sizeof(ForceNode))));
    }
    /// Records for n particles (reals and ghosts) fit.
    bool holds(std::size_t n) const { return buf_.size() * sizeof(Block) >= n * sizeof(ForceNode); }
    /// The records as pass 1 and pass 2 read them (each after its own records were written).
    const GradientNode* grad() const {
        return std::launder(reinterpret_cast<const GradientNode*>(buf_.data()));
    }
    const ForceNode* force() const { return std::launder(reinterpret_cast<const ForceNode*>(buf_.data())); }
    std::size_t heap_bytes() const { return fragsph::heap_bytes(buf_); }

private:
    void* at(std::size_t byte) { return reinterpret_cast<std::byte*>(buf_.data()) + byte; }
    struct alignas(64) Block {
        std::byte bytes[64];
    };
    static_assert(sizeof(GradientNode) <= sizeof(ForceNode) && alignof(GradientNode) <= alignof(Block) &&
                  sizeof(ForceNode) % alignof(ForceNode) == 0);
    std::vector<Block> buf_;
};

/// The pairs within the support that one thread of pass 1 found for its block [i0, i1) of reals, one
/// particle after the other (each in list order): kernel factor dW/dr / r [1/m^5], and which of the
/// particle's listed neighbours they are, as keep bits over its list (bit t of its words: list entry t is a
/// pair), not as indices: (listed + 63) / 64 words of 8 bytes a particle against 4 bytes a pair. Sized by
/// the pairs found, not by the lists, so the skin pairs cost no memory here but their bit. The factors are
/// in f, or with SphParams::single_pairs rounded to single precision in f32 (the other stays empty).
struct PairBlock {
    std::vector<double> f;
    std::vector<float> f32;
    std::vector<std::uint64_t> keep;
    std::size_t i0 = 0, i1 = 0;
};

/// Keep-bit words of a list of `listed` entries.
constexpr std::uint32_t keep_words(std::uint32_t listed) {
    return (listed + 63) / 64;
}

/// One particle's pairs from pass 1: n kernel factors (in f, or in f32 with single-precision pairs; the
/// other is null), and its list (listed entries) with the keep bits that say which entries they are.
struct PairSpan {
    const double* f;
    const float* f32;
    const std::uint64_t* keep;
    const std::uint32_t* list;
    std::uint32_t listed;
    std::uint32_t n;
    /// Whether list entry e is a pair (its keep bit).
    bool kept(std::uint32_t e) const { return (keep[e / 64] >> (e % 64) & 1u) != 0; }
    /// Pair k's factor, widened to double.
    double factor(std::uint32_t k) const { return f32 ? static_cast<double>(f32[k]) : f[k]; }
    /// Writes the pairs' neighbour indices, in list order, to out[0 .. n); returns n.
    std::uint32_t indices(std::uint32_t* out) const {
        std::uint32_t k = 0;
        for (std::uint32_t w = 0; w < keep_words(listed); ++w)
            for (std::uint64_t b = keep[w]; b != 0; b &= b - 1) out[k++] = list[64 * w + std::countr_zero(b)];
        return k;
    }
    /// The same as a vector, sized by the set bits (n, unless the bits and n disagree).
    std::vector<std::uint32_t> indices() const {
        std::size_t set = 0;
        for (std::uint32_t w = 0; w < keep_words(listed); ++w)
            set += static_cast<std::size_t>(std::popcount(keep[w]));
        std::vector<std::uint32_t> j(set);
        indices(j.data());
        return j;
    }
};

/// Scratch of the passes, kept between steps so that nothing is allocated once warm.
struct PassWorkspace {
    PassRecords records;
    std::vector<std::array<double, 6>>
        art;  ///< artificial stress R (xx, xy, xz, yy, yz, zz) [m^2/s^2 ... / kg]
    /// Pass 1 -> pass 2: the pairs of each real i within the support, in pair_blocks (one per thread of
    /// pass 1, in order of i): pair_n[i] factors from pair_off[i] on, and its keep bits from keep_off[i] on
    /// over its list in *list, the list pass 1 was given (it must not change before pass 2). The values do
    /// not depend on the blocks, so the results do not depend on the thread count.
    std::vector<PairBlock> pair_blocks;
    std::vector<std::uint32_t> pair_off;
    std::vector<std::uint32_t> keep_off;
    std::vector<std::uint32_t> pair_n;
    const NeighborList* list = nullptr;
    /// Each thread's block of reals in the vectorised pair loops of pass 1 and pass 2, cut by the threads'
    /// last times: pass 2 finds a particle's pairs by its index (pairs()), whichever thread pass 1 gave it.
    BalancedBlocks gradient_blocks, force_blocks, last_pairs_blocks;  // the last: gradient_on_last_pairs
    double h_max = 0.0;  ///< variable h: the largest h of reals and ghosts in the last pass 1 [m]

    /// Particle i's pairs, found in the block that holds them.
    PairSpan pairs(std::size_t i) const {
        const auto b = std::upper_bound(pair_blocks.begin(), pair_blocks.end(), i,
                                        [](std::size_t k, const PairBlock& blk) { return k < blk.i1; });
        const std::size_t o = pair_off[i];
        const std::uint32_t s0 = list->offset[i];
        return {b->f.empty() ? nullptr : b->f.data() + o,
                b->f32.empty() ? nullptr : b->f32.data() + o,
                b->keep.data() + keep_off[i],
                list->index.data() + s0,
                list->offset[i + 1] - s0,
                pair_n[i]};
    }
};

}  // namespace fragsph
