/** @file
 *  @brief The initial particle state of a run: the body's lattice sites at rest density, moving at -V
 *  along x. */
#pragma once

#include "core/particles.hpp"
#include "solver/run_config.hpp"

namespace fragsph {

/// The lattice sites of the body [m], as make_initial_state places them.
std::vector<Vec3> body_sites(const BodySpec& b);

/// Generates the body of cfg and fills mass (rho0 a^3 each), density, velocity (-V, 0, 0), e = 0, S = 0.
Particles make_initial_state(const RunConfig& cfg);

/// Particles at the given positions [m] with density rho0 [kg/m^3], mass rho0 a^3 and velocity v [m/s].
Particles make_particles(const std::vector<Vec3>& sites, double a, double rho0, const Vec3& v);

}  // namespace fragsph
