/** @file
 *  @brief Radial return with a rate- and temperature-dependent flow stress. */
#include "physics/strength.hpp"

#include "physics/return_newton.hpp"

#include <algorithm>

namespace fragsph {

ReturnResult radial_return(const YieldModel& ym, const Sym6& S_trial, double eps_p, double G, double dt,
                           double T) {
    const double pw0 = ym.kind == StrengthKind::JohnsonCook ? ym.power(eps_p) : 0.0;
    return radial_return(ym, S_trial, eps_p, pw0, G, dt, T);
}

namespace detail {
namespace {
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
constexpr int kMaxIterations = 60;
}  // namespace

bool begin_return(const YieldModel& ym, const Sym6& S_trial, double eps_p, double pw0, double G, double dt,
                  double T, double deps_guess, ReturnResult& out, NewtonState& st) {
    const double hard = ym.A + ym.B * pw0;  // as ym.hardening(eps_p), bit for bit
    out = ReturnResult{S_trial, 0.0};
    if (ym.kind == StrengthKind::None) {
        out.S = {0, 0, 0, 0, 0, 0};
        return false;
    }
    const double J2x3 = 1.5 * ddot_self(S_trial);
    // Cheap exits before the flow stress: zero deviator, or below the constant yield of elastic-plastic.
    if (ym.kind == StrengthKind::ElasticPlastic ? J2x3 <= ym.A * ym.A : J2x3 <= 0.0) return false;
    const double J = std::sqrt(J2x3);
    // Lower bound of the flow stress without a pow: hardening and rate terms only raise it above A theta.
    const double ts = (T - ym.T0) / (ym.Tm - ym.T0);
    // For m >= 1, ts^m <= ts on [0, 1], so A (1 - ts) is a lower bound of A theta: most heated particles
    // are elastic and exit here without the pow (the same exit the test against A theta would take).
    if (ym.m >= 1.0 && J <= ym.A * (1.0 - std::clamp(ts, 0.0, 1.0))) return false;
    const double theta = ts <= 0.0 ? 1.0 : (ts >= 1.0 ? 0.0 : 1.0 - (ym.m == 1.0 ? ts : std::pow(ts, ym.m)));
    if (J <= ym.A * theta) return false;
    // The rate-free yield, a lower bound: as ym.yield(eps_p, 0, T), with the hardening given.
    const double y_static = ym.kind == StrengthKind::ElasticPlastic ? ym.A : hard * theta;
    if (J <= y_static) return false;  // elastic

    if (ym.kind == StrengthKind::ElasticPlastic) {
        out.deps = (J - ym.A) / (3.0 * G);  // constant flow stress: closed form
        for (auto& c : out.S) c *= ym.A / J;
        return false;
    }
    if (theta == 0.0) {  // molten (T >= Tm): no flow stress, the whole deviator flows away
        out.deps = J / (3.0 * G);
        out.S = {0, 0, 0, 0, 0, 0};
        return false;
    }
    // g(d) = J - 3 G d - Y(eps_p + d, d/dt, T) is decreasing, g(0) > 0, g(J/3G) <= 0: Newton with the
    // analytic slope, kept inside the bracket [lo, hi] (bisection where a step would leave it).
    st.ym = &ym, st.J = J, st.theta = theta, st.G = G, st.eps_p = eps_p, st.pw0 = pw0, st.it = 0;
    st.rate0 = ym.eps0 * dt;  // d above this is a plastic rate above eps0
    // Once the particle has flowed, an increment is a small fraction of eps_p: (eps_p + d)^n is then
    // eps_p^n (1 + d/eps_p)^n by the series, without a pow per iteration.
    st.series_d = eps_p > 0.0 && ym.n > 0.0 && ym.n <= kSeriesMaxN ? kSeriesMax * eps_p : -1.0;
    st.series = &series_for(ym.n);
    st.lo = 0.0, st.hi = J / (3.0 * G);
    st.d = (J - y_static) / (3.0 * G);  // the rate-free, hardening-free estimate: an upper bound
    if (deps_guess > 0.0 && deps_guess < st.d) {
        st.d = deps_guess;
    } else if (ym.C > 0.0) {
        // No usable guess (a particle starting to flow): where the rate term alone takes up the excess,
        // y_static (1 + C ln(d / rate0)) = J, is also an upper bound (g < 0 there: the 3 G d and hardening
        // terms only add), and for a particle just past yield it is far tighter than the one above, whose
        // Newton steps overshoot below 0 and leave a dozen bisections.
        const double x = (J - y_static) / (y_static * ym.C);
        if (x < 700.0) st.d = std::min(st.d, st.rate0 * std::exp(x));
    }
    return true;
}

bool newton_iteration(NewtonState& st) {
    const YieldModel& ym = *st.ym;
    const double d = st.d;
    const double ep = st.eps_p + d;
    const double pw = d <= st.series_d ? st.pw0 * (*st.series)(d / st.eps_p) : ym.power(ep);
    const double H = ym.A + ym.B * pw, dH = ep > 0.0 ? ym.B * ym.n * pw / ep : 0.0;
    double R = 1.0, dR = 0.0;
    if (d > st.rate0) R = 1.0 + ym.C * std::log(d / st.rate0), dR = ym.C / d;
    const double slope = -3.0 * st.G - st.theta * (dH * R + H * dR);
    const double gd = st.J - 3.0 * st.G * d - st.theta * H * R;
    if (gd > 0.0)
        st.lo = d;
    else
        st.hi = d;
    if (std::abs(gd) <= 1e-12 * st.J) return true;
    double next = d - gd / slope;
    if (!(next > st.lo && next < st.hi)) {
        next = 0.5 * (st.lo + st.hi);
    } else if (std::abs(next - d) <= kNewtonStepTol * next) {
        // Newton converges quadratically: after a step s its error is of order s^2 |g'' / 2 g'|, at most
        // about s^2 / d from the rate term's log, so ~1e-10 d here (the |g| test above leaves up to
        // 1e-12 J / 3 G, a larger share of a small d), and the confirming evaluation is spared.
        st.d = next;
        return true;
    }
    if (st.hi - st.lo <= 1e-15 * st.hi) return true;
    st.d = next;
    return ++st.it >= kMaxIterations;
}

void end_return(const NewtonState& st, ReturnResult& out) {
    const double scale = std::max(st.J - 3.0 * st.G * st.d, 0.0) / st.J;
    for (auto& c : out.S) c *= scale;
    out.deps = st.d;
}
}  // namespace detail

ReturnResult radial_return(const YieldModel& ym, const Sym6& S_trial, double eps_p, double pw0, double G,
                           double dt, double T, double deps_guess) {
    ReturnResult out;
    detail::NewtonState st;
    if (!detail::begin_return(ym, S_trial, eps_p, pw0, G, dt, T, deps_guess, out, st)) return out;
    while (!detail::newton_iteration(st)) {
    }
    detail::end_return(st, out);
    return out;
}

}  // namespace fragsph
