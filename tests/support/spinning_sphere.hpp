/** @file
 *  @brief A free sphere spinning and drifting (surface speed ~270 m/s: strong centripetal stress), stepped a
 *  given number of times: the drift of its linear and angular momentum, over their round-off scales. */
#pragma once

#include <cmath>

#include "solver/initial_state.hpp"
#include "solver/propagator.hpp"
#include "support/deck_run.hpp"
#include "support/free_sphere.hpp"

namespace fragsph::test {

struct MomentumDrift {
    double dp = 0.0;  ///< |p1 - p0| / (M 300 m/s), the momentum magnitudes of individual particles
    double dL = 0.0;  ///< |L1 - L0| / |L0|
    long steps = 0;
    double t = 0.0;  ///< [s]
};

inline MomentumDrift spinning_sphere_drift(const RunConfig& cfg, int steps) {
    Particles P = make_initial_state(cfg);
    const Vec3 c = centroid(P);
    const Vec3 omega(2e5, -1e5, 3e4);
    for (std::size_t i = 0; i < P.n_real; ++i) P.v.set(i, Vec3(40, -25, 10) + omega.cross(P.r.get(i) - c));
    Propagator prop(cfg.prop, std::move(P));
    const Vec3 p0 = prop.momentum(), L0 = prop.angular_momentum();
    const double M = 2710.0 * std::pow(0.198e-3, 3) * static_cast<double>(prop.particles().n_real);
    for (int s = 0; s < steps; ++s) prop.step();
    return {(prop.momentum() - p0).norm() / (M * 300.0), (prop.angular_momentum() - L0).norm() / L0.norm(),
            prop.steps(), prop.time()};
}

}  // namespace fragsph::test
