/** @file
 *  @brief ReturnBatch: every return of a batch gives the bits radial_return gives it alone. The reference
 *  is radial_return itself, called one particle at a time (physics/strength.cpp). */
#include "physics/return_batch.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

using namespace fragsph;

namespace {
YieldModel al_jc() {  // DESIGN 5's aluminium
    YieldModel y;
    y.kind = StrengthKind::JohnsonCook;
    y.A = 337e6, y.B = 343e6, y.n = 0.41, y.C = 0.01, y.m = 1.0, y.Tm = 875.0, y.T0 = 293.0, y.eps0 = 1.0;
    return y;
}

struct Problem {
    YieldModel ym;
    Sym6 S;
    double eps_p, pw0, T, guess;
};

bool same_bits(const ReturnResult& a, const ReturnResult& b) {
    return std::memcmp(a.S.data(), b.S.data(), sizeof(double) * 6) == 0 &&
           std::memcmp(&a.deps, &b.deps, sizeof(double)) == 0;
}
}  // namespace

// A mix of every path: elastic, flowing from rest (the exp start) and flowed (the series and the pow),
// near the melt, molten, with and without a Newton guess, the total-rate models (C = 0, A and B scaled per
// particle), elastic-perfectly plastic and no strength; queued in batches of every fill.
TEST(ReturnBatch, EachReturnIsRadialReturnToTheBit) {
    const double G = 27.3e9, dt = 2e-9;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Problem> problems;
    for (int k = 0; k < 997; ++k) {
        YieldModel ym = al_jc();
        const int kind = k % 7;
        if (kind == 4) ym = ym.with_rate_factor(1.0 + 0.2 * u(rng));  // RateMeasure::Total's model
        if (kind == 5) ym.kind = StrengthKind::ElasticPlastic;
        if (kind == 6) ym.kind = k % 2 ? StrengthKind::None : StrengthKind::JohnsonCook;
        const double scale = 200e6 + 700e6 * u(rng);  // below and above yield
        Sym6 S{scale * (u(rng) - 0.5), scale * (u(rng) - 0.5), 0,
               scale * 0.3 * u(rng),   scale * 0.2 * u(rng),   scale * 0.1 * u(rng)};
        S[2] = -S[0] - S[1];
        const double eps_p = kind == 1 ? 0.0 : 0.3 * u(rng) * u(rng);
        const double T = kind == 2 ? 800.0 + 100.0 * u(rng) : 293.0 + 200.0 * u(rng);  // molten above 875 K
        const double guess = kind == 3 ? 0.0 : 1e-4 * u(rng) * u(rng);
        problems.push_back({ym, S, eps_p, ym.power(eps_p), T, guess});
    }
    std::vector<ReturnResult> alone;
    for (const Problem& p : problems)
        alone.push_back(radial_return(p.ym, p.S, p.eps_p, p.pw0, G, dt, p.T, p.guess));
    int flowed = 0;
    for (const ReturnResult& r : alone) flowed += r.deps > 0.0;
    EXPECT_GT(flowed, 300);  // the batch is tested on plastic returns, not only on elastic exits

    for (std::size_t fill : {std::size_t{1}, std::size_t{5}, ReturnBatch::kSize}) {
        ReturnBatch batch;
        std::vector<ReturnResult> got(problems.size());
        std::vector<int> seen(problems.size(), 0);
        auto record = [&](std::size_t i, const ReturnResult& r) { got[i] = r, ++seen[i]; };
        for (std::size_t i = 0; i < problems.size(); ++i) {
            const Problem& p = problems[i];
            YieldModel model =
                p.ym;  // a temporary, as the propagator's return_model(i) is: the batch copies it
            batch.add(i, model, p.S, p.eps_p, p.pw0, G, dt, p.T, p.guess, record);
            model.A = model.B = -1.0;
            if (batch.full() || (i + 1) % fill == 0) batch.run(record);
        }
        batch.run(record);
        for (std::size_t i = 0; i < problems.size(); ++i) {
            ASSERT_EQ(seen[i], 1) << "problem " << i;
            ASSERT_TRUE(same_bits(got[i], alone[i])) << "problem " << i << " in batches of " << fill;
        }
    }
}
