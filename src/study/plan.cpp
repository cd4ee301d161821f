/** @file
 *  @brief Study planning. */
#include "study/plan.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "core/body.hpp"

namespace fragsph {

std::string hash_hex(const std::string& text) {
    std::uint64_t h = 1469598103934665603ULL;
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
    return fmt::format("{:016x}", h);
}

namespace {
/// The uniform draw in [0, 1) of (seed, member).
double unit_draw(std::uint64_t seed, int member) {
    std::mt19937_64 rng(seed * 1000003ULL + static_cast<std::uint64_t>(member));
    return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}
}  // namespace

double member_rotation(std::uint64_t seed, int member, double max_rotation,
                       StudyConfig::RotationSampling sampling) {
    if (sampling == StudyConfig::RotationSampling::golden) {
        // Weyl sequence with the golden ratio: the best-spread additive sequence (three-distance theorem),
        // so every prefix of members covers the range evenly and members can be added to a store later.
        const double inv_phi = 0.5 * (std::sqrt(5.0) - 1.0);
        const double u = unit_draw(seed, 0) + static_cast<double>(member) * inv_phi;
        return (u - std::floor(u)) * max_rotation;
    }
    const double quarter = 0.5 * std::numbers::pi;
    const double r = unit_draw(seed, member) * quarter;
    // A quarter turn (written as 90 deg too, within rounding) keeps the draws, and so the run keys, of the
    // stores made before the range could be chosen.
    return std::abs(max_rotation - quarter) <= 1e-12 * quarter ? r : r * (max_rotation / quarter);
}

std::vector<Series> plan_series(const StudyConfig& sc, double lattice) {
    std::vector<double> diam = sc.diameters;
    for (double n : sc.target_N) {
        // Smallest diameter (in steps of a/100) whose sphere holds at least n sites.
        double d = 2.0 * lattice * std::cbrt(3.0 * n / (4.0 * std::numbers::pi)) * 0.97;
        while (sphere_site_count(d, lattice) < static_cast<std::size_t>(n)) d += 0.01 * lattice;
        diam.push_back(d);
    }
    std::vector<Series> out;
    for (std::size_t s = 0; s < diam.size(); ++s)
        for (std::size_t r = 0; r < sc.eps0.size(); ++r) {
            Series se;
            se.size_index = s, se.regime_index = r, se.diameter = diam[s], se.eps0 = sc.eps0[r];
            se.N = sphere_site_count(diam[s], lattice);
            se.label = fmt::format("D{:.4g}mm_{}", diam[s] * 1e3, sc.regime_names[r]);
            out.push_back(se);
        }
    return out;
}

std::vector<RunSpec> plan_runs(const StudyConfig& sc, const Series& s, std::size_t series_index, double v) {
    std::vector<RunSpec> out;
    for (int j = 0; j < sc.members; ++j) {
        RunSpec r;
        r.series = series_index, r.velocity = v, r.member = j,
        r.rotation = member_rotation(sc.seed, j, sc.max_rotation, sc.rotation_sampling);
        r.overrides = sc.sets;
        for (std::string o :
             {fmt::format("body.shape=sphere"), fmt::format("body.diameter={}", s.diameter),
              fmt::format("material.eps0={}", s.eps0), fmt::format("impact.velocity={}", v),
              fmt::format("body.rotation={}", r.rotation), fmt::format("body.rotation_axis=z"),
              fmt::format("fragments.link={}", sc.links.front()), fmt::format("run.threads={}", sc.threads),
              std::string("output.final_state=true"), std::string("output.progress=false"),
              std::string("output.vtu_every=0")})
            r.overrides.push_back(std::move(o));
        std::string text;  // the key hashes the base deck and the overrides, one per line
        for (const auto& o : r.overrides) text += o + "\n";
        r.key = fmt::format("{}_v{:.1f}_m{:02d}_{}", s.label, v, j,
                            hash_hex(sc.base_deck_text + "\n" + text).substr(0, 12));
        out.push_back(std::move(r));
    }
    return out;
}

std::vector<double> refinement(const std::vector<SeriesPoint>& pts, const RefineLimits& lim) {
    std::vector<double> add;
    const std::size_t n = pts.size();
    if (lim.refine_to <= 0.0 || n < 2) return add;
    auto push = [&](double v) {
        v = std::round(v * 1e6) * 1e-6;
        if (std::find(add.begin(), add.end(), v) == add.end()) add.push_back(v);
    };
    auto halve = [&](std::size_t a) {  // the interval [a, a + 1]
        if (pts[a + 1].v - pts[a].v > lim.refine_to * (1.0 + 1e-9)) push(0.5 * (pts[a].v + pts[a + 1].v));
    };
    const auto peak = std::max_element(pts.begin(), pts.end(),
                                       [](const auto& a, const auto& b) { return a.mavr < b.mavr; });
    const auto k = static_cast<std::size_t>(peak - pts.begin());
    if (k > 0) halve(k - 1);
    if (k + 1 < n) halve(k);
    if (pts[k].mavr > 0.0) {  // an all-zero series (no fragments yet) has no peak to chase
        const double below = pts[0].v - (pts[1].v - pts[0].v),
                     above = pts[n - 1].v + (pts[n - 1].v - pts[n - 2].v);
        if (k == 0 && below > 0.0 && below >= lim.v_min * (1.0 - 1e-9)) push(below);
        if (k == n - 1 && above <= lim.v_max * (1.0 + 1e-9)) push(above);
    }
    for (std::size_t i = 0; i + 1 < n; ++i)
        if (pts[i].largest >= 0.5 && pts[i + 1].largest < 0.5) {
            halve(i);
            if (i + 2 < n) halve(i + 1);  // the peak can sit one step above the break-up (N = 4385, low rate)
            break;
        }
    return add;
}

}  // namespace fragsph
