/** @file
 *  @brief The radial return in three parts, set-up, one Newton iteration, end, so that a batch of returns
 *  can take their iterations in turn (physics/return_batch.hpp) with the bits of radial_return. */
#pragma once

#include "physics/strength.hpp"

namespace fragsph::detail {

/// (1 + x)^n by its binomial series to x^7, for 0 <= x <= 1e-2 and 0 < n <= 2: the first term left out,
/// C(n, 8) x^8, is below 1e-17 there (|C(n, 8)| < 0.02), so the series matches pow to round-off.
struct BinomialSeries {
    double c[8];
    explicit BinomialSeries(double n) {
        c[0] = 1.0;
        for (int k = 1; k < 8; ++k) c[k] = c[k - 1] * (n - (k - 1)) / k;
    }
    double operator()(double x) const {
        double s = c[7];
        for (int k = 6; k >= 0; --k) s = c[k] + x * s;
        return s;
    }
};

/// A return between its set-up and its end: g(d) = J - 3 G d - Y(eps_p + d, d/dt, T) and the bracket
/// [lo, hi] of its root, with the iterate d.
struct NewtonState {
    const YieldModel* ym = nullptr;
    const BinomialSeries* series = nullptr;
    double J = 0, theta = 0, G = 0, rate0 = 0, eps_p = 0, pw0 = 0, series_d = -1;
    double lo = 0, hi = 0, d = 0;
    int it = 0;
};

/// The exits before the iteration (elastic, perfectly plastic, molten), with out final; or false with st
/// set for the iteration (out.S then still the trial).
bool begin_return(const YieldModel& ym, const Sym6& S_trial, double eps_p, double pw0, double G, double dt,
                  double T, double deps_guess, ReturnResult& out, NewtonState& st);
/// One bracketed Newton iteration; true once the iteration has ended.
bool newton_iteration(NewtonState& st);
/// The deviator scaled back onto the yield surface at the iteration's d.
void end_return(const NewtonState& st, ReturnResult& out);

}  // namespace fragsph::detail
