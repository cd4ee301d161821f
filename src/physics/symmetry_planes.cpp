/** @file
 *  @brief Mirror ghost construction and synchronisation. */
#include "physics/symmetry_planes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace fragsph {

namespace {
void copy_ghost_state(Particles& P, std::size_t g, std::size_t s, unsigned flip) {
    P.mass[g] = P.mass[s];
    P.rho[g] = P.rho[s];
    if (!P.h.empty()) P.h[g] = P.h[s];
    P.v.x[g] = flip_sign(flip, 0) * P.v.x[s];
    P.v.y[g] = flip_sign(flip, 1) * P.v.y[s];
    P.v.z[g] = flip_sign(flip, 2) * P.v.z[s];
}
}  // namespace

void build_ghosts(Particles& P, const std::vector<SymmetryPlane>& planes, double reach) {
    const std::size_t n = P.n_real;
    // Count first so that resize happens once (and not at all once the capacity is warm).
    std::size_t count = 0;
    std::vector<unsigned> near(planes.size());
    auto near_planes = [&](std::size_t i) {
        std::size_t k = 0;
        for (std::size_t q = 0; q < planes.size(); ++q) {
            const double x = P.r.axis(planes[q].axis)[i];
            if (std::abs(x - planes[q].position) < reach) near[k++] = static_cast<unsigned>(q);
        }
        return k;
    };
    for (std::size_t i = 0; i < n; ++i) count += (std::size_t{1} << near_planes(i)) - 1;

    P.resize_with_ghosts(count);
    P.ghost_src.resize(count);
    P.ghost_flip.resize(count);
    P.ghost_contact.resize(count);
    P.ghost_offset.resize(count);
    std::size_t g = n;
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t k = near_planes(i);
        for (unsigned subset = 1; subset < (1u << k); ++subset) {
            Vec3 r = P.r.get(i), offset = Vec3::Zero();
            unsigned flip = 0;
            bool contact = false;
            for (std::size_t b = 0; b < k; ++b) {
                if (!((subset >> b) & 1u)) continue;
                const SymmetryPlane& pl = planes[near[b]];
                contact = contact || pl.contact;
                r[pl.axis] = 2.0 * pl.position - r[pl.axis];
                offset[pl.axis] = 2.0 * pl.position;
                flip ^= 1u << pl.axis;
            }
            P.r.set(g, r);
            P.ghost_offset.set(g - n, offset);
            copy_ghost_state(P, g, i, flip);
            P.ghost_src[g - n] = static_cast<std::uint32_t>(i);
            P.ghost_flip[g - n] = static_cast<std::uint8_t>(flip);
            P.ghost_contact[g - n] = contact ? 1 : 0;
            ++g;
        }
    }
}

namespace {
/// Calls f(k, g, s, flip) for ghost number k at index g with source s, in parallel.
template <class F>
void for_each_ghost(Particles& P, F&& f) {
    const std::size_t n = P.n_real, ng = P.n_ghost();
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < ng; ++k)
        f(k, n + k, static_cast<std::size_t>(P.ghost_src[k]), P.ghost_flip[k]);
}
}  // namespace

void update_ghosts(Particles& P) {
    for_each_ghost(P, [&](std::size_t k, std::size_t g, std::size_t s, unsigned flip) {
        P.r.x[g] = flip_sign(flip, 0) * P.r.x[s] + P.ghost_offset.x[k];
        P.r.y[g] = flip_sign(flip, 1) * P.r.y[s] + P.ghost_offset.y[k];
        P.r.z[g] = flip_sign(flip, 2) * P.r.z[s] + P.ghost_offset.z[k];
        copy_ghost_state(P, g, s, flip);
    });
}

void sync_ghosts(Particles& P, PassRecords& records, bool velocity_gradient) {
    for_each_ghost(P, [&](std::size_t, std::size_t g, std::size_t s, unsigned flip) {
        const double* Ts = records.force_mut(s).T;
        double* Tg = records.begin_force(g).T;
        for (int c = 0; c < 9; ++c) {
            const double sign = mirror_sign(flip, c / 3, c % 3);
            Tg[c] = sign * Ts[c];
            if (velocity_gradient) P.L.c[c][g] = sign * P.L.c[c][s];  // dv_a/dx_b flips as s_a s_b
        }
        P.cs[g] = P.cs[s];
        P.failed[g] = P.failed[s];
    });
}

void update_plane_contact(Particles& P, const std::vector<SymmetryPlane>& planes, double reach, double dp) {
    const std::size_t n = P.n_real;
    constexpr int diagonal[3] = {0, 1, 2};  // S_xx, S_yy, S_zz in the Sym6 order (xx, yy, zz, xy, xz, yz)
    for (const SymmetryPlane& pl : planes) {
        if (!pl.contact) continue;
        const Field& x = P.r.axis(pl.axis);
        const Field& v = P.v.axis(pl.axis);
        const Field& s_nn = P.S.c[diagonal[pl.axis]];
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            const double d = x[i] - pl.position;  // signed distance from the plane
            const double dist = std::abs(d);
            if (dist >= reach) continue;
            if (!P.released[i] && s_nn[i] - P.p[i] > 0.0)
                P.released[i] = 1;
            else if (P.released[i] && dist < 0.5 * dp && v[i] * d < 0.0)
                P.released[i] = 0;
        }
    }
}

std::vector<int> body_sides(const Particles& P, const std::vector<SymmetryPlane>& planes) {
    std::vector<int> sides;
    for (const SymmetryPlane& pl : planes) {
        const Field& x = P.r.axis(pl.axis);
        double sum = 0.0;
        for (std::size_t i = 0; i < P.n_real; ++i) sum += x[i] - pl.position;
        sides.push_back(sum > 0.0 ? 1 : (sum < 0.0 ? -1 : 0));
    }
    return sides;
}

namespace {
/// Calls f(i, q) for each of the first n points past plane q (on the far side from the body), plane by plane,
/// reading the coordinate from r as f leaves it: a point past two planes is met at both.
template <class F>
void each_crossed(const VecField& r, std::size_t n, const std::vector<SymmetryPlane>& planes,
                  const std::vector<int>& sides, F&& f) {
    for (std::size_t q = 0; q < planes.size(); ++q) {
        if (sides[q] == 0) continue;
        const Field& x = r.axis(planes[q].axis);
        // Serial: the scan is one compare per real, and a few reals cross in a step.
        for (std::size_t i = 0; i < n; ++i)
            if (sides[q] * (x[i] - planes[q].position) < 0.0) f(i, q);
    }
}

/// The coordinate of the mirror of x across the plane at position.
double mirrored(double x, double position) {
    return 2.0 * position - x;
}
}  // namespace

std::size_t reflect_crossed(Particles& P, const std::vector<SymmetryPlane>& planes,
                            const std::vector<int>& sides,
                            std::vector<std::pair<std::uint32_t, unsigned>>* crossed) {
    std::size_t count = 0;
    if (crossed) crossed->clear();
    each_crossed(P.r, P.n_real, planes, sides, [&](std::size_t i, std::size_t q) {
        const int a = planes[q].axis;
        const unsigned flip = 1u << a;
        P.r.axis(a)[i] = mirrored(P.r.axis(a)[i], planes[q].position);
        mirror_vector(P.v, i, flip), mirror_vector(P.acc, i, flip);
        mirror_vector(P.hourglass_acc, i, flip);  // empty when the penalty is off
        mirror_tensor(P.S, i, flip), mirror_tensor(P.dS, i, flip);
        mirror_tensor(P.corr, i, flip), mirror_tensor(P.L, i, flip);
        ++count;
        if (crossed) crossed->emplace_back(static_cast<std::uint32_t>(i), flip);
    });
    if (crossed && planes.size() > 1) {  // one entry a real, its axes' bits together
        std::sort(crossed->begin(), crossed->end());
        std::size_t m = 0;
        for (const auto& [i, bits] : *crossed)
            if (m > 0 && (*crossed)[m - 1].first == i)
                (*crossed)[m - 1].second |= bits;
            else
                (*crossed)[m++] = {i, bits};
        crossed->resize(m);
    }
    return count;
}

void fold_crossed(VecField& r, VecField& v, std::size_t n, const std::vector<SymmetryPlane>& planes,
                  const std::vector<int>& sides) {
    each_crossed(r, n, planes, sides, [&](std::size_t i, std::size_t q) {
        const int a = planes[q].axis;
        r.axis(a)[i] = mirrored(r.axis(a)[i], planes[q].position);
        mirror_vector(v, i, 1u << a);
    });
}

void mirror_tensor(MatField& X, std::size_t i, unsigned bits) {
    if (X.c[0].size() <= i) return;
    for (int c = 0; c < 9; ++c) X.c[c][i] *= mirror_sign(bits, c / 3, c % 3);
}

void mirror_tensor(SymField& X, std::size_t i, unsigned bits) {
    if (X.c[0].size() <= i) return;
    for (int c = 0; c < 6; ++c) X.c[c][i] *= mirror_sign(bits, kSym6Row[c], kSym6Col[c]);
}

void mirror_vector(VecField& X, std::size_t i, unsigned bits) {
    if (X.x.size() <= i) return;
    for (int a = 0; a < 3; ++a) X.axis(a)[i] *= flip_sign(bits, a);
}

double crossing_depth(const Particles& P, const std::vector<SymmetryPlane>& planes,
                      const std::vector<int>& sides) {
    double depth = 0.0;
    const std::size_t n = P.n_real;
    for (std::size_t q = 0; q < planes.size(); ++q) {
        if (sides[q] == 0) continue;
        const double* x = P.r.axis(planes[q].axis).data();
        const double position = planes[q].position, side = sides[q];
#pragma omp parallel for reduction(max : depth) schedule(static)
        for (std::size_t i = 0; i < n; ++i) depth = std::max(depth, side * (position - x[i]));
    }
    return depth;
}

}  // namespace fragsph
