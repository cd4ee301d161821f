/** @file
 *  @brief Friends-of-friends clustering with a union-find over cell-list pairs. */
#include "analysis/fragments.hpp"

#include <algorithm>
#include <numeric>
#include <span>
#include <vector>

#include "core/cell_grid.hpp"

namespace fragsph {

namespace {
struct UnionFind {
    std::vector<std::uint32_t> parent;
    explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
    std::uint32_t find(std::uint32_t a) {
        while (parent[a] != a) a = parent[a] = parent[parent[a]];
        return a;
    }
    void unite(std::uint32_t a, std::uint32_t b) {
        a = find(a), b = find(b);
        if (a == b) return;
        if (b < a) std::swap(a, b);
        parent[b] = a;  // root = smallest index: labels independent of visiting order
    }
};
}  // namespace

FragmentCatalog find_fragments(const Particles& P, double d_link) {
    return find_fragments(P.r, P.v, P.mass, P.n_real, d_link);
}

FragmentCatalog find_fragments(const VecField& pos, const VecField& vel, const Field& mass, std::size_t n,
                               double d_link) {
    FragmentCatalog cat;
    std::span<const double> x(pos.x.data(), n), y(pos.y.data(), n), z(pos.z.data(), n);
    CellGrid grid;
    grid.build(x, y, z, d_link);
    UnionFind uf(n);
    const double l2 = d_link * d_link;
    // The links of i within d_link, by the neighbour build's (vectorised) scan: the candidates in the same
    // order with the same distance test, so the same unions in the same order as a scalar loop.
    const Isa isa = best_isa();
    std::vector<std::uint32_t> near;
    for (std::uint32_t i = 0; i < n; ++i) {
        if (const std::size_t room = grid.candidate_count(i) + 8; near.size() < room) near.resize(2 * room);
        const std::uint32_t m = grid.append_within(i, l2, near.data(), isa);
        for (std::uint32_t k = 0; k < m; ++k)
            if (near[k] > i) uf.unite(i, near[k]);
    }

    std::vector<std::uint32_t> root_id(n, UINT32_MAX);
    std::vector<Fragment> frags;
    cat.label.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t r = uf.find(i);
        if (root_id[r] == UINT32_MAX) {
            root_id[r] = static_cast<std::uint32_t>(frags.size());
            frags.push_back(Fragment{});
            frags.back().first = r;
        }
        Fragment& f = frags[root_id[r]];
        const double m = mass[i];
        f.mass += m;
        ++f.particles;
        f.com += m * pos.get(i);
        f.velocity += m * vel.get(i);
        cat.label[i] = root_id[r];
        cat.total_mass += m;
    }
    for (auto& f : frags) f.com /= f.mass, f.velocity /= f.mass;

    std::vector<std::uint32_t> order(frags.size());
    std::iota(order.begin(), order.end(), 0u);
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
        if (frags[a].particles != frags[b].particles) return frags[a].particles > frags[b].particles;
        if (frags[a].mass != frags[b].mass) return frags[a].mass > frags[b].mass;
        return frags[a].first < frags[b].first;
    });
    std::vector<std::uint32_t> rank(frags.size());
    cat.fragments.reserve(frags.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        rank[order[k]] = static_cast<std::uint32_t>(k);
        cat.fragments.push_back(frags[order[k]]);
    }
    for (auto& l : cat.label) l = rank[l];
    return cat;
}

Census census_of(const std::vector<double>& masses, double m_tot) {
    Census c;
    c.n_fragments = masses.size();
    if (masses.empty() || m_tot <= 0.0) return c;
    const double mmax = *std::max_element(masses.begin(), masses.end());
    double m1 = 0.0, m2 = 0.0;
    for (double m : masses) m1 += m, m2 += m * m;
    m1 -= mmax, m2 -= mmax * mmax;
    c.largest_fraction = mmax / m_tot;
    // Relative threshold: with one fragment left the subtraction leaves only round-off.
    c.m2_over_m1 = m1 > 1e-12 * m_tot ? (m2 / m1) / m_tot : 0.0;
    return c;
}

Census census_of(const FragmentCatalog& cat) {
    std::vector<double> masses;
    masses.reserve(cat.fragments.size());
    for (const auto& f : cat.fragments) masses.push_back(f.mass);
    Census c = census_of(masses, cat.total_mass);
    c.largest_particles = cat.fragments.empty() ? 0 : cat.fragments.front().particles;
    return c;
}

}  // namespace fragsph
