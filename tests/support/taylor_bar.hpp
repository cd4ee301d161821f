/** @file
 *  @brief Test support: runs examples/taylor-bar.toml at a lattice period and measures the bar. */
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "solver/initial_state.hpp"
#include "solver/propagator.hpp"
#include "support/deck_run.hpp"

namespace fragsph {

struct TaylorMeasures {
    double length = 0.0, foot_diameter = 0.0, peak_plastic_strain = 0.0;  // [m], [m], [-]
};

inline TaylorMeasures run_taylor_bar(double a) {
    const RunConfig cfg =
        test::config_from(test::example_deck("taylor-bar.toml"),
                          {"body.lattice=" + std::to_string(a * 1e3) + " mm", "output.vtu_every=0"});
    Propagator prop(cfg.prop, make_initial_state(cfg));
    while (prop.time() < cfg.stop.t_end) prop.step();
    const Particles& P = prop.particles();
    const std::size_t n = P.n_real;
    const double xmin = *std::min_element(P.r.x.begin(), P.r.x.begin() + static_cast<std::ptrdiff_t>(n));
    const double xmax = *std::max_element(P.r.x.begin(), P.r.x.begin() + static_cast<std::ptrdiff_t>(n));
    TaylorMeasures t;
    t.length = xmax - xmin + a;
    double rfoot = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (P.r.x[i] < xmin + a) rfoot = std::max(rfoot, std::hypot(P.r.y[i], P.r.z[i]));
        t.peak_plastic_strain = std::max(t.peak_plastic_strain, P.eps_p[i]);
    }
    t.foot_diameter = 2.0 * rfoot + a;
    return t;
}

}  // namespace fragsph
