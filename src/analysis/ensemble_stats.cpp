/** @file
 *  @brief Ensemble statistics with a seeded, deterministic bootstrap. */
#include "analysis/ensemble_stats.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace fragsph {

namespace {
/// Uniform index in [0, n) from a 64-bit generator, independent of the library's distributions.
std::size_t draw(std::mt19937_64& rng, std::size_t n) {
    return static_cast<std::size_t>(rng() % n);
}

Estimate summarize(double value, std::vector<double> samples) {
    Estimate e;
    e.value = value;
    if (samples.empty()) {
        e.lo = e.hi = value;
        return e;
    }
    double mean = 0.0;
    for (double s : samples) mean += s;
    mean /= static_cast<double>(samples.size());
    double var = 0.0;
    for (double s : samples) var += (s - mean) * (s - mean);
    e.err = samples.size() > 1 ? std::sqrt(var / static_cast<double>(samples.size() - 1)) : 0.0;
    std::sort(samples.begin(), samples.end());
    auto pct = [&](double q) {
        const double pos = q * static_cast<double>(samples.size() - 1);
        const auto k = static_cast<std::size_t>(pos);
        const double f = pos - static_cast<double>(k);
        return k + 1 < samples.size() ? samples[k] * (1 - f) + samples[k + 1] * f : samples[k];
    };
    e.lo = pct(0.025), e.hi = pct(0.975);
    return e;
}

double mean_of(const std::vector<MemberResult>& m) {
    double s = 0.0;
    for (const auto& r : m) s += r.m2_over_m1;
    return m.empty() ? 0.0 : s / static_cast<double>(m.size());
}
}  // namespace

Estimate mean_m2_over_m1(const std::vector<MemberResult>& members, const Bootstrap& bs) {
    std::mt19937_64 rng(bs.seed);
    std::vector<double> samples;
    const std::size_t n = members.size();
    if (n > 1) {
        samples.reserve(static_cast<std::size_t>(bs.resamples));
        for (int b = 0; b < bs.resamples; ++b) {
            double s = 0.0;
            for (std::size_t k = 0; k < n; ++k) s += members[draw(rng, n)].m2_over_m1;
            samples.push_back(s / static_cast<double>(n));
        }
    }
    return summarize(mean_of(members), std::move(samples));
}

std::vector<double> cumulative_distribution(const std::vector<MemberResult>& members,
                                            const std::vector<double>& grid) {
    std::vector<double> out(grid.size(), 0.0);
    for (const auto& m : members)
        for (std::size_t g = 0; g < grid.size(); ++g)
            for (double x : m.mass_fractions) out[g] += x >= grid[g] ? 1.0 : 0.0;
    for (auto& v : out) v /= members.empty() ? 1.0 : static_cast<double>(members.size());
    return out;
}

std::size_t argmax(const std::vector<double>& y) {
    return static_cast<std::size_t>(std::max_element(y.begin(), y.end()) - y.begin());
}

std::size_t hump_index(const std::vector<double>& y, std::size_t i_peak) {
    std::size_t k = i_peak + 1;
    while (k + 1 < y.size() && y[k + 1] <= y[k]) ++k;  // down to the first local minimum
    if (k + 1 >= y.size()) return y.size();
    std::size_t best = k + 1;
    for (std::size_t j = k + 1; j < y.size(); ++j)
        if (y[j] > y[best]) best = j;
    return best;
}

Estimate critical_velocity(const std::vector<double>& v, const std::vector<std::vector<MemberResult>>& ens,
                           const Bootstrap& bs) {
    std::vector<double> mavr(v.size());
    for (std::size_t k = 0; k < v.size(); ++k) mavr[k] = mean_of(ens[k]);
    const double vc = v.empty() ? 0.0 : v[argmax(mavr)];
    std::mt19937_64 rng(bs.seed);
    std::vector<double> samples;
    for (int b = 0; b < bs.resamples && !v.empty(); ++b) {
        std::vector<double> y(v.size());
        for (std::size_t k = 0; k < v.size(); ++k) {
            const std::size_t n = ens[k].size();
            double s = 0.0;
            for (std::size_t j = 0; j < n; ++j) s += ens[k][draw(rng, n)].m2_over_m1;
            y[k] = n ? s / static_cast<double>(n) : 0.0;
        }
        samples.push_back(v[argmax(y)]);
    }
    return summarize(vc, std::move(samples));
}

}  // namespace fragsph
