/** @file
 *  @brief The local neighbour-list validity test. */
#include "solver/list_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

namespace fragsph {

namespace {
struct CellCoord {
    std::int64_t x, y, z;
};
std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
    constexpr std::int64_t bias = 1 << 20;  // 21 bits per axis: +-1e6 cells
    return (static_cast<std::uint64_t>(x + bias) << 42) | (static_cast<std::uint64_t>(y + bias) << 21) |
           static_cast<std::uint64_t>(z + bias);
}
}  // namespace

void ListGuard::use_radii(std::span<const double> own) {
    own_.assign(own.begin(), own.end());
    slack_.resize(mx_.size());
    hcell_.resize(mx_.size());
}

namespace {
/// h of point p (a real, or a ghost: its source's, which the ghost copies when it is next updated).
double h_of(const Particles& P, std::size_t p) {
    return p < P.n_real ? P.h[p] : P.h[P.ghost_src[p - P.n_real]];
}
}  // namespace

std::vector<double> ListGuard::local_radii(const Particles& P, double skin) const {
    const std::size_t nc = mx_.size();
    std::vector<double> H(nc, 0.0);
    for (std::size_t c = 0; c < nc; ++c)
        for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
            H[c] = std::max(H[c], h_of(P, members_[k]));
    std::vector<double> near = H;  // the largest over the cell and the cells up to two apart
    for (std::size_t c = 0; c < nc; ++c)
        for (std::uint32_t k = pair_start_[c]; k < pair_start_[c + 1]; ++k) {
            const std::uint32_t o = near_[k];
            near[c] = std::max(near[c], H[o]), near[o] = std::max(near[o], H[c]);
        }
    const double grow = 1.0 + skin;
    std::vector<double> own(P.n_real);
    for (std::size_t c = 0; c < nc; ++c)
        for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k)
            if (const std::uint32_t p = members_[k]; p < P.n_real)
                own[p] = std::min(reach_, grow * (P.h[p] + near[c]));
    return own;
}

void ListGuard::reset(const Particles& P, const std::vector<SymmetryPlane>& planes, double reach) {
    reach_ = reach;
    own_.clear();
    const std::size_t n = P.n_real, nt = P.size();
    x0_.assign(P.r.x.begin(), P.r.x.begin() + static_cast<std::ptrdiff_t>(n));
    y0_.assign(P.r.y.begin(), P.r.y.begin() + static_cast<std::ptrdiff_t>(n));
    z0_.assign(P.r.z.begin(), P.r.z.begin() + static_cast<std::ptrdiff_t>(n));
    plane_mask_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t q = 0; q < planes.size(); ++q)
            if (std::abs(P.r.axis(planes[q].axis)[i] - planes[q].position) < reach)
                plane_mask_[i] |= static_cast<std::uint8_t>(1u << q);

    // Cells of the build positions, numbered in order of first appearance (deterministic).
    std::vector<CellCoord> pc(nt);
    CellCoord lo{std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::max(),
                 std::numeric_limits<std::int64_t>::max()};
    CellCoord hi{std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::min(),
                 std::numeric_limits<std::int64_t>::min()};
    for (std::size_t p = 0; p < nt; ++p) {
        pc[p] = {static_cast<std::int64_t>(std::floor(P.r.x[p] / reach)),
                 static_cast<std::int64_t>(std::floor(P.r.y[p] / reach)),
                 static_cast<std::int64_t>(std::floor(P.r.z[p] / reach))};
        lo = {std::min(lo.x, pc[p].x), std::min(lo.y, pc[p].y), std::min(lo.z, pc[p].z)};
        hi = {std::max(hi.x, pc[p].x), std::max(hi.y, pc[p].y), std::max(hi.z, pc[p].z)};
    }
    // While the body is compact (the impact, when lists are rebuilt most), a dense array over the box of
    // the cells, with a margin of two for the neighbour lookups, is the cell index; once fragments spread,
    // a hash map. Both number the cells alike, so the guard's state does not depend on which is used.
    constexpr std::int64_t margin = 2;
    const std::int64_t nx = nt ? hi.x - lo.x + 1 + 2 * margin : 0, ny = nt ? hi.y - lo.y + 1 + 2 * margin : 0,
                       nz = nt ? hi.z - lo.z + 1 + 2 * margin : 0;
    // The box volume in double: far-flung fragments can make the integer product overflow.
    const double box = static_cast<double>(nx) * static_cast<double>(ny) * static_cast<double>(nz);
    const bool dense = nt > 0 && box <= std::max(8.0 * static_cast<double>(nt), 65536.0);
    constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> grid;
    std::unordered_map<std::uint64_t, std::uint32_t> index;
    auto slot = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
        return static_cast<std::size_t>(((z - lo.z + margin) * ny + (y - lo.y + margin)) * nx +
                                        (x - lo.x + margin));
    };
    auto find = [&](std::int64_t x, std::int64_t y, std::int64_t z) -> std::uint32_t {
        if (dense) return grid[slot(x, y, z)];
        const auto it = index.find(pack(x, y, z));
        return it == index.end() ? none : it->second;
    };
    if (dense) grid.assign(static_cast<std::size_t>(nx * ny * nz), none);
    std::vector<CellCoord> coords;
    std::vector<std::uint32_t> cell_of(nt);
    for (std::size_t p = 0; p < nt; ++p) {
        const CellCoord c = pc[p];
        const auto next = static_cast<std::uint32_t>(coords.size());
        std::uint32_t& id =
            dense ? grid[slot(c.x, c.y, c.z)] : index.try_emplace(pack(c.x, c.y, c.z), none).first->second;
        if (id == none) id = next, coords.push_back(c);
        cell_of[p] = id;
    }
    const std::size_t nc = coords.size();
    cell_start_.assign(nc + 1, 0);
    for (std::size_t p = 0; p < nt; ++p) ++cell_start_[cell_of[p] + 1];
    std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
    members_.resize(nt);
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t p = 0; p < nt; ++p) members_[fill[cell_of[p]]++] = static_cast<std::uint32_t>(p);

    pair_start_.assign(nc + 1, 0);
    near_.clear();
    // Each pair of cells once: the 62 offsets after (0, 0, 0) in (dx, dy, dz) order, half the lookups of
    // all 124. stale() treats a pair of cells symmetrically, so which of the two lists the other is moot.
    for (std::size_t c = 0; c < nc; ++c) {
        for (int dx = 0; dx <= 2; ++dx)
            for (int dy = dx == 0 ? 0 : -2; dy <= 2; ++dy)
                for (int dz = dx == 0 && dy == 0 ? 1 : -2; dz <= 2; ++dz) {
                    const std::uint32_t o = find(coords[c].x + dx, coords[c].y + dy, coords[c].z + dz);
                    if (o != none) near_.push_back(o);
                }
        pair_start_[c + 1] = static_cast<std::uint32_t>(near_.size());
    }
    mx_.resize(nc), my_.resize(nc), mz_.resize(nc), spread_.resize(nc);
}

bool ListGuard::stale(const Particles& P, const std::vector<SymmetryPlane>& planes, double support,
                      double beyond) const {
    const std::size_t n = P.n_real, nc = mx_.size();
    if (x0_.size() != n) return true;
    bool missing_ghost = false;
    if (!planes.empty()) {
        const double near = support + beyond;
#pragma omp parallel for reduction(|| : missing_ghost) schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t q = 0; q < planes.size(); ++q)
                if (!((plane_mask_[i] >> q) & 1u) &&
                    std::abs(P.r.axis(planes[q].axis)[i] - planes[q].position) < near)
                    missing_ghost = true;
    }
    if (missing_ghost) return true;

    auto displacement = [&](std::uint32_t p, double& dx, double& dy, double& dz) {
        std::size_t s = p;
        unsigned flip = 0;
        if (p >= n) s = P.ghost_src[p - n], flip = P.ghost_flip[p - n];
        dx = flip_sign(flip, 0) * (P.r.x[s] - x0_[s]);
        dy = flip_sign(flip, 1) * (P.r.y[s] - y0_[s]);
        dz = flip_sign(flip, 2) * (P.r.z[s] - z0_[s]);
    };
    double spread_max = 0.0;
#pragma omp parallel for reduction(max : spread_max) schedule(static)
    for (std::size_t c = 0; c < nc; ++c) {
        double sx = 0, sy = 0, sz = 0, dx, dy, dz;
        const std::uint32_t lo = cell_start_[c], hi = cell_start_[c + 1];
        for (std::uint32_t k = lo; k < hi; ++k)
            displacement(members_[k], dx, dy, dz), sx += dx, sy += dy, sz += dz;
        const double inv = 1.0 / (hi - lo);
        mx_[c] = sx * inv, my_[c] = sy * inv, mz_[c] = sz * inv;
        double r2 = 0.0;
        for (std::uint32_t k = lo; k < hi; ++k) {
            displacement(members_[k], dx, dy, dz);
            dx -= mx_[c], dy -= my_[c], dz -= mz_[c];
            r2 = std::max(r2, dx * dx + dy * dy + dz * dz);
        }
        spread_[c] = std::sqrt(r2);
        spread_max = std::max(spread_max, spread_[c]);
        if (!own_.empty()) {  // ghosts list nothing: only the reals' radii bound what is missing
            double s = std::numeric_limits<double>::infinity(), hc = 0.0;
            for (std::uint32_t k = lo; k < hi; ++k) {
                const std::uint32_t p = members_[k];
                if (p < n) s = std::min(s, own_[p] - P.h[p]);
                hc = std::max(hc, h_of(P, p));
            }
            slack_[c] = s, hcell_[c] = hc;
        }
    }
    // Pairs within a cell and between cells up to two apart.
    double excess = -reach_;  // largest shortfall of a bound below the support; >= 0 means stale
    constexpr double big = std::numeric_limits<double>::max();
    double lo_x = big, lo_y = big, lo_z = big, hi_x = -big, hi_y = -big, hi_z = -big;  // box of the means
#pragma omp parallel for reduction(max                                                       \
                                   : excess, hi_x, hi_y, hi_z) reduction(min                 \
                                                                         : lo_x, lo_y, lo_z) \
    schedule(static)
    for (std::size_t c = 0; c < nc; ++c) {
        if (own_.empty())
            excess = std::max(excess, support - (reach_ - 2.0 * spread_[c]));
        else
            excess = std::max(excess, hcell_[c] - (slack_[c] - 2.0 * spread_[c]));
        lo_x = std::min(lo_x, mx_[c]), lo_y = std::min(lo_y, my_[c]), lo_z = std::min(lo_z, mz_[c]);
        hi_x = std::max(hi_x, mx_[c]), hi_y = std::max(hi_y, my_[c]), hi_z = std::max(hi_z, mz_[c]);
        for (std::uint32_t k = pair_start_[c]; k < pair_start_[c + 1]; ++k) {
            const std::uint32_t o = near_[k];
            const double ex = mx_[c] - mx_[o], ey = my_[c] - my_[o], ez = mz_[c] - mz_[o];
            const double closing = spread_[c] + spread_[o] + std::sqrt(ex * ex + ey * ey + ez * ez);
            if (own_.empty())
                excess = std::max(excess, support - (reach_ - closing));  // two apart: the gap is reach too
            else  // i in c misses j in c' (or the reverse) only if |r_ij| was >= R_i (>= R_j)
                excess = std::max(
                    excess, std::max(hcell_[c], hcell_[o]) - (std::min(slack_[c], slack_[o]) - closing));
        }
    }
    if (excess >= 0.0) return true;
    // All farther pairs were at least 2 reach apart; |m_c - m_c'| is at most the diagonal of the box.
    const double box = std::sqrt((hi_x - lo_x) * (hi_x - lo_x) + (hi_y - lo_y) * (hi_y - lo_y) +
                                 (hi_z - lo_z) * (hi_z - lo_z));
    return 2.0 * reach_ - 2.0 * spread_max - box < support;
}

std::size_t ListGuard::heap_bytes() const {
    return fragsph::heap_bytes(x0_, y0_, z0_, plane_mask_, cell_start_, members_, pair_start_, near_, own_,
                               mx_, my_, mz_, spread_, slack_, hcell_);
}

}  // namespace fragsph
