/** @file
 *  @brief Test support: the uniaxial-strain slab of examples/planar-impact.toml, stepped in place, with
 *  layer-averaged profiles against the Lagrangian (initial) position and front location by interpolation. */
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "solver/initial_state.hpp"
#include "solver/propagator.hpp"
#include "support/deck_run.hpp"

namespace fragsph::test {

/// Layer-averaged profile of a per-particle quantity against the Lagrangian (initial) x.
struct Slab {
    RunConfig cfg;
    Propagator prop;
    std::vector<double> X;  // initial x of each particle
    std::size_t layers;

    explicit Slab(RunConfig c) : cfg(std::move(c)), prop(cfg.prop, make_initial_state(cfg)) {
        const auto& P = prop.particles();
        X.assign(P.r.x.begin(), P.r.x.begin() + static_cast<std::ptrdiff_t>(P.n_real));
        layers = static_cast<std::size_t>(std::lround(cfg.body.length / cfg.body.lattice));
    }
    void run_to(double t) {
        while (prop.time() < t) prop.step();
    }
    template <class F>
    std::vector<double> profile(F&& f) const {
        std::vector<double> sum(layers, 0.0), cnt(layers, 0.0);
        const auto& P = prop.particles();
        for (std::size_t i = 0; i < P.n_real; ++i) {
            const auto k = static_cast<std::size_t>(X[i] / cfg.body.lattice);
            sum[k] += f(P, i), cnt[k] += 1.0;
        }
        for (std::size_t k = 0; k < layers; ++k) sum[k] /= cnt[k];
        return sum;
    }
    /// Lagrangian position [m] of the outermost crossing of `level` (the front running into the slab).
    double front(const std::vector<double>& q, double level) const {
        for (std::size_t k = layers - 1; k > 0; --k)
            if (q[k - 1] >= level && q[k] < level) {
                const double a = cfg.body.lattice;
                return (k - 0.5) * a + a * (q[k - 1] - level) / (q[k - 1] - q[k]);
            }
        return 0.0;
    }
};

/// scheme: a sph.scheme, or "ls-dyna-density" for ls-dyna with sph.momentum_form = "density", or
/// "ls-dyna-leapfrog" for ls-dyna with sph.integrator = "leapfrog" at LS-DYNA's Courant number 0.9,
/// "ls-dyna-central" for ls-dyna with sph.integrator = "central" at 0.9, "corrected-central" for the
/// corrected scheme with the central step at 0.9; a "-single" suffix sets sph.pair_precision = "single".
inline RunConfig slab_config(double V, const std::string& strength, const std::string& length = "10 mm",
                             std::string scheme = "corrected") {
    const bool single = scheme.ends_with("-single");
    if (single) scheme.resize(scheme.size() - 7);
    const bool density = scheme == "ls-dyna-density", leapfrog = scheme == "ls-dyna-leapfrog",
               central = scheme == "ls-dyna-central" || scheme == "corrected-central";
    return config_from(
        example_deck("planar-impact.toml"),
        {"impact.velocity=" + std::to_string(V), "material.strength=" + strength, "output.vtu_every=0",
         std::string("sph.pair_precision=") + (single ? "single" : "double"), "body.length=" + length,
         "sph.scheme=" + (scheme.starts_with("ls-dyna") ? std::string("ls-dyna") : std::string("corrected")),
         std::string("sph.momentum_form=") + (density ? "density" : "volume"),
         std::string("sph.integrator=") + (leapfrog  ? "leapfrog"
                                           : central ? "central"
                                                     : "predictor-corrector"),
         std::string("sph.cfl=") + (leapfrog || central ? "0.9" : "0.3")});
}

}  // namespace fragsph::test
