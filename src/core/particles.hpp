/** @file
 *  @brief Particle storage as structure-of-arrays: real particles first, mirror ghosts after them. */
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/heap_bytes.hpp"
#include "core/staggered_allocator.hpp"
#include "core/tensor.hpp"

namespace fragsph {

/// One per-particle array of reals, each at its own cache line within a page (StaggeredAllocator): loops
/// that stream ~40 of them at one index would otherwise map them all to one L1 set.
using Field = StaggeredVector<double>;

/// Three components of a vector field, one contiguous array each.
struct VecField {
    Field x, y, z;
    void resize(std::size_t n) { x.resize(n), y.resize(n), z.resize(n); }
    Vec3 get(std::size_t i) const { return {x[i], y[i], z[i]}; }
    void set(std::size_t i, const Vec3& v) { x[i] = v.x(), y[i] = v.y(), z[i] = v.z(); }
    /// The component along axis a (0 = x, 1 = y, 2 = z).
    const Field& axis(int a) const { return a == 0 ? x : (a == 1 ? y : z); }
    Field& axis(int a) { return a == 0 ? x : (a == 1 ? y : z); }
    std::size_t heap_bytes() const { return fragsph::heap_bytes(x, y, z); }
};

/// Six components of a symmetric tensor field (xx, yy, zz, xy, xz, yz), one array each.
struct SymField {
    std::array<Field, 6> c;
    void resize(std::size_t n) {
        for (auto& v : c) v.resize(n);
    }
    Sym6 get(std::size_t i) const { return {c[0][i], c[1][i], c[2][i], c[3][i], c[4][i], c[5][i]}; }
    void set(std::size_t i, const Sym6& s) {
        for (int k = 0; k < 6; ++k) c[k][i] = s[k];
    }
    std::size_t heap_bytes() const { return fragsph::heap_bytes(c); }
};

/// Nine components of a general 3x3 tensor field, row-major, one array each.
struct MatField {
    std::array<Field, 9> c;
    void resize(std::size_t n) {
        for (auto& v : c) v.resize(n);
    }
    Mat3 get(std::size_t i) const {
        Mat3 m;
        for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = c[k][i];
        return m;
    }
    void set(std::size_t i, const Mat3& m) {
        for (int k = 0; k < 9; ++k) c[k][i] = m(k / 3, k % 3);
    }
    std::size_t heap_bytes() const { return fragsph::heap_bytes(c); }
};

/// The particle state. Indices [0, n_real) are the body; [n_real, size()) are mirror ghosts rebuilt
/// every step from their sources (see physics/ghosts.hpp). All quantities SI.
struct Particles {
    std::size_t n_real = 0;

    // --- state (integrated) ---
    VecField r;                     ///< position [m]
    VecField v;                     ///< velocity [m/s]
    Field mass;                     ///< mass [kg], constant
    Field rho;                      ///< density [kg/m^3]
    Field e;                        ///< specific internal energy [J/kg], zero at the reference state
    SymField S;                     ///< deviatoric stress [Pa]
    Field eps_p;                    ///< equivalent plastic strain [-]
    std::vector<uint8_t> failed;    ///< 1 once the particle has fractured (permanent)
    std::vector<uint8_t> released;  ///< 1 while the particle has let go of the contact planes
    VecField hourglass_acc;  ///< accumulated hourglass-penalty acceleration [m/s^2], reals; empty if off
    Field h;  ///< smoothing length [m] (reals and ghosts); empty with a fixed h (SphParams::variable_h)

    // --- derived each evaluation ---
    Field p;         ///< pressure [Pa] (failed particles: >= 0)
    Field cs;        ///< longitudinal sound speed [m/s]
    Field eps_rate;  ///< equivalent plastic strain rate of the last return [1/s]
    MatField corr;   ///< kernel-gradient correction matrix C_i; empty unless keeps_corr
    /// Whether corr is stored: off without the gradient correction (SphParams::corrected), where C = I
    /// (72 B a real fewer).
    bool keeps_corr = true;
    /// Whether the ghosts carry L: only the hourglass penalty reads a neighbour's L (SphParams::hourglass).
    bool ghosts_carry_L = true;
    MatField L;  ///< velocity gradient dv_a/dx_b [1/s]
    // T = sigma C_i, the stress as the force pass contracts it, is not kept here: the constitutive update
    // writes it straight into pass 2's records (PassRecords::begin_force), the one place it is read.

    // --- rates ---
    VecField acc;  ///< dv/dt [m/s^2]
    Field drho;    ///< drho/dt [kg/m^3/s]
    Field de;      ///< de/dt [W/kg]
    SymField dS;   ///< dS/dt (Jaumann, elastic trial) [Pa/s]
    Field dh;      ///< dh/dt = h div v / 3 [m/s]; empty with a fixed h

    // --- ghosts ---
    std::vector<uint32_t> ghost_src;     ///< for ghost g: index of its real source (size() - n_real entries)
    std::vector<uint8_t> ghost_flip;     ///< for ghost g: bit k set = mirrored across axis k
    std::vector<uint8_t> ghost_contact;  ///< for ghost g: 1 if mirrored across a contact plane
    VecField ghost_offset;               ///< for ghost g: r_g = flip(r_src) + offset [m]

    std::size_t size() const { return mass.size(); }
    /// Heap bytes of every array, ghosts' entries included.
    std::size_t heap_bytes() const {
        using fragsph::heap_bytes;
        return r.heap_bytes() + v.heap_bytes() + S.heap_bytes() + hourglass_acc.heap_bytes() +
               corr.heap_bytes() + L.heap_bytes() + acc.heap_bytes() + dS.heap_bytes() +
               ghost_offset.heap_bytes() +
               heap_bytes(mass, rho, e, eps_p, failed, released, p, cs, eps_rate, drho, de, ghost_src,
                          ghost_flip, ghost_contact, h, dh);
    }
    std::size_t n_ghost() const { return size() - n_real; }

    /// Resizes every per-particle array to n (reals + ghosts); capacity is kept, so no allocation once warm.
    void resize(std::size_t n) { resize(n, n); }
    /// Sizes the arrays for the n_real reals and ng ghosts after them. Only what the passes read of a
    /// neighbour (position, velocity, mass, density, h, sound speed, the flags, and L if ghosts_carry_L; its
    /// T is in pass 2's records) has ghost entries; the reals' own state, rates and scratch (e, S, eps_p, p,
    /// eps_rate, C, the rates) have n_real: a ghost's pressure is in its T, its energy is never read (30
    /// doubles a ghost fewer, 39 without the hourglass penalty; one more each with variable h).
    void resize_with_ghosts(std::size_t ng) { resize(n_real + ng, n_real); }

private:
    /// n entries in the arrays a ghost has, n_own in the reals' own.
    void resize(std::size_t n, std::size_t n_own) {
        r.resize(n), v.resize(n), mass.resize(n), rho.resize(n), failed.resize(n), released.resize(n);
        cs.resize(n), L.resize(ghosts_carry_L ? n : n_own);
        e.resize(n_own), S.resize(n_own), eps_p.resize(n_own), p.resize(n_own), eps_rate.resize(n_own);
        corr.resize(keeps_corr ? n_own : 0), acc.resize(n_own), drho.resize(n_own), de.resize(n_own),
            dS.resize(n_own);
        if (!h.empty()) h.resize(n), dh.resize(n_own);
    }
};

}  // namespace fragsph
