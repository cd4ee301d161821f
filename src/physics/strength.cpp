/** @file
 *  @brief Radial return with a rate- and temperature-dependent flow stress. */
#include "physics/strength.hpp"

#include <algorithm>

namespace fragsph {

ReturnResult radial_return(const YieldModel& ym, const Sym6& S_trial, double eps_p, double G, double dt,
                           double T) {
    ReturnResult out{S_trial, 0.0};
    if (ym.kind == StrengthKind::None) {
        out.S = {0, 0, 0, 0, 0, 0};
        return out;
    }
    const double J = von_mises(S_trial);
    if (J <= ym.yield(eps_p, 0.0, T)) return out;  // elastic: rate-free yield is the lower bound

    // g(d) = J - 3 G d - Y(eps_p + d, d/dt, T) is decreasing, g(0) > 0, g(J/3G) <= 0.
    auto g = [&](double d) { return J - 3.0 * G * d - ym.yield(eps_p + d, d / dt, T); };
    double lo = 0.0, hi = J / (3.0 * G);
    double d = hi * 0.5;
    for (int it = 0; it < 100; ++it) {
        const double gd = g(d);
        if (gd > 0.0)
            lo = d;
        else
            hi = d;
        if (std::abs(gd) <= 1e-13 * J || hi - lo <= 1e-16 * (J / (3.0 * G))) break;
        const double step = 1e-7 * std::max(d, 1e-12);
        const double slope = (g(d + step) - gd) / step;
        double next = slope < 0.0 ? d - gd / slope : 0.5 * (lo + hi);
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        d = next;
    }
    const double scale = std::max(J - 3.0 * G * d, 0.0) / J;
    for (auto& c : out.S) c *= scale;
    out.deps = d;
    return out;
}

}  // namespace fragsph
