/** @file
 *  @brief Radial return with a rate- and temperature-dependent flow stress. */
#include "physics/strength.hpp"

#include <algorithm>

namespace fragsph {

ReturnResult radial_return(const YieldModel& ym, const Sym6& S_trial, double eps_p, double G, double dt,
                           double T) {
    const double pw0 = ym.kind == StrengthKind::JohnsonCook ? ym.power(eps_p) : 0.0;
    return radial_return(ym, S_trial, eps_p, pw0, G, dt, T);
}

namespace {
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
/// The series of exponent n, kept per thread: its seven coefficients are a chain of divisions, which every
/// plastic return would otherwise repeat for the same material.
const BinomialSeries& series_for(double n) {
    thread_local BinomialSeries series(n);
    thread_local double series_n = n;
    if (!(n == series_n)) series = BinomialSeries(n), series_n = n;
    return series;
}
constexpr double kSeriesMax = 1e-2;      // largest deps / eps_p the series is used for
constexpr double kSeriesMaxN = 2.0;      // largest exponent n it is used for
constexpr double kNewtonStepTol = 1e-5;  // a Newton step this small, relative to d, ends the iteration
}  // namespace

ReturnResult radial_return(const YieldModel& ym, const Sym6& S_trial, double eps_p, double pw0, double G,
                           double dt, double T, double deps_guess) {
    const double hard = ym.A + ym.B * pw0;  // as ym.hardening(eps_p), bit for bit
    ReturnResult out{S_trial, 0.0};
    if (ym.kind == StrengthKind::None) {
        out.S = {0, 0, 0, 0, 0, 0};
        return out;
    }
    const double J2x3 = 1.5 * ddot_self(S_trial);
    // Cheap exits before the flow stress: zero deviator, or below the constant yield of elastic-plastic.
    if (ym.kind == StrengthKind::ElasticPlastic ? J2x3 <= ym.A * ym.A : J2x3 <= 0.0) return out;
    const double J = std::sqrt(J2x3);
    // Lower bound of the flow stress without a pow: hardening and rate terms only raise it above A theta.
    const double ts = (T - ym.T0) / (ym.Tm - ym.T0);
    // For m >= 1, ts^m <= ts on [0, 1], so A (1 - ts) is a lower bound of A theta: most heated particles
    // are elastic and exit here without the pow (the same exit the test against A theta would take).
    if (ym.m >= 1.0 && J <= ym.A * (1.0 - std::clamp(ts, 0.0, 1.0))) return out;
    const double theta = ts <= 0.0 ? 1.0 : (ts >= 1.0 ? 0.0 : 1.0 - (ym.m == 1.0 ? ts : std::pow(ts, ym.m)));
    if (J <= ym.A * theta) return out;
    // The rate-free yield, a lower bound: as ym.yield(eps_p, 0, T), with the hardening given.
    const double y_static = ym.kind == StrengthKind::ElasticPlastic ? ym.A : hard * theta;
    if (J <= y_static) return out;  // elastic

    if (ym.kind == StrengthKind::ElasticPlastic) {
        out.deps = (J - ym.A) / (3.0 * G);  // constant flow stress: closed form
        for (auto& c : out.S) c *= ym.A / J;
        return out;
    }
    if (theta == 0.0) {  // molten (T >= Tm): no flow stress, the whole deviator flows away
        out.deps = J / (3.0 * G);
        out.S = {0, 0, 0, 0, 0, 0};
        return out;
    }
    // g(d) = J - 3 G d - Y(eps_p + d, d/dt, T) is decreasing, g(0) > 0, g(J/3G) <= 0: Newton with the
    // analytic slope, kept inside the bracket [lo, hi] (bisection where a step would leave it).
    const double rate0 = ym.eps0 * dt;  // d above this is a plastic rate above eps0
    // Once the particle has flowed, an increment is a small fraction of eps_p: (eps_p + d)^n is then
    // eps_p^n (1 + d/eps_p)^n by the series, without a pow per iteration.
    const double series_d = eps_p > 0.0 && ym.n > 0.0 && ym.n <= kSeriesMaxN ? kSeriesMax * eps_p : -1.0;
    const BinomialSeries& one_plus_pow = series_for(ym.n);
    auto g_and_slope = [&](double d, double& slope) {
        const double ep = eps_p + d;
        const double pw = d <= series_d ? pw0 * one_plus_pow(d / eps_p) : ym.power(ep);
        const double H = ym.A + ym.B * pw, dH = ep > 0.0 ? ym.B * ym.n * pw / ep : 0.0;
        double R = 1.0, dR = 0.0;
        if (d > rate0) R = 1.0 + ym.C * std::log(d / rate0), dR = ym.C / d;
        slope = -3.0 * G - theta * (dH * R + H * dR);
        return J - 3.0 * G * d - theta * H * R;
    };
    double lo = 0.0, hi = J / (3.0 * G);
    double d = (J - y_static) / (3.0 * G);  // the rate-free, hardening-free estimate: an upper bound
    if (deps_guess > 0.0 && deps_guess < d) {
        d = deps_guess;
    } else if (ym.C > 0.0) {
        // No usable guess (a particle starting to flow): where the rate term alone takes up the excess,
        // y_static (1 + C ln(d / rate0)) = J, is also an upper bound (g < 0 there: the 3 G d and hardening
        // terms only add), and for a particle just past yield it is far tighter than the one above, whose
        // Newton steps overshoot below 0 and leave a dozen bisections.
        const double x = (J - y_static) / (y_static * ym.C);
        if (x < 700.0) d = std::min(d, rate0 * std::exp(x));
    }
    for (int it = 0; it < 60; ++it) {
        double slope = 0.0;
        const double gd = g_and_slope(d, slope);
        if (gd > 0.0)
            lo = d;
        else
            hi = d;
        if (std::abs(gd) <= 1e-12 * J) break;
        double next = d - gd / slope;
        if (!(next > lo && next < hi)) {
            next = 0.5 * (lo + hi);
        } else if (std::abs(next - d) <= kNewtonStepTol * next) {
            // Newton converges quadratically: after a step s its error is of order s^2 |g'' / 2 g'|, at
            // most about s^2 / d from the rate term's log, so ~1e-10 d here (the |g| test above leaves up
            // to 1e-12 J / 3 G, a larger share of a small d), and the confirming evaluation is spared.
            d = next;
            break;
        }
        if (hi - lo <= 1e-15 * hi) break;
        d = next;
    }
    const double scale = std::max(J - 3.0 * G * d, 0.0) / J;
    for (auto& c : out.S) c *= scale;
    out.deps = d;
    return out;
}

}  // namespace fragsph
