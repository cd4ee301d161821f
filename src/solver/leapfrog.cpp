/** @file
 *  @brief The leapfrog step (sph.integrator = "leapfrog"): central differences for the motion, as in
 *  LS-DYNA's explicit solver, with the trapezoidal stress update of the predictor-corrector.
 *
 *  Half kick v* = v^n + dt/2 a^n -> evaluate at (x^n, v*): the step-start rates again, with the viscous
 *  force and heating of the half-step velocity -> v^{n+1/2} = v^n + dt/2 a', x^{n+1} = x^n + dt v^{n+1/2},
 *  rho, e, h, S by Euler from those rates -> evaluate at (x^{n+1}, v^{n+1/2}) -> v^{n+1} = v^{n+1/2} + dt/2
 *  a^{n+1}, rho, e, h, S trapezoidal (radial return, plastic strain) -> fracture.
 *
 *  Why two evaluations: with one (the forces of the last stress), the viscous heating of each half kick
 *  is computed with another velocity than its force, and the strain increment on the step-start geometry
 *  alone; both are first-order errors in a shock (measured: the Hugoniot pressure at 1 km/s 6 % low at
 *  Courant number 0.3). Evaluating both ends makes each half kick's work pair with its half of the energy
 *  update, and the scheme stays stable at LS-DYNA's Courant number 0.9, where the predictor-corrector is
 *  not (docs/parity.md). */
#include "solver/propagator.hpp"

namespace fragsph {

void Propagator::step_leapfrog() {
    const double dt = dt_;
    const std::size_t n = P_.n_real;
    {
        auto s = timers_.scope(Phase::Integrate);
        save_step_start_state();  // the rates are saved after the next evaluation, which replaces them
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            P_.v.x[i] = v0_.x[i] + 0.5 * dt * P_.acc.x[i];
            P_.v.y[i] = v0_.y[i] + 0.5 * dt * P_.acc.y[i];
            P_.v.z[i] = v0_.z[i] + 0.5 * dt * P_.acc.z[i];
        }
    }
    // The step-start rates again, with the half-kicked velocity (the viscous force and heating of that
    // velocity; the stress part is a^n's). They replace the stored rates as the corrector's first ones.
    evaluate(0.0);
    {
        auto s = timers_.scope(Phase::Integrate);
        save_step_start_rates();
        predict(dt, true);  // x^{n+1} = x^n + dt v^{n+1/2}, v = v^{n+1/2}; rho, e, h, S by Euler
    }
    evaluate(dt);
    {
        auto s = timers_.scope(Phase::Integrate);
        correct(dt);
    }
    {
        auto s = timers_.scope(Phase::Fracture);
        fracture();
    }
    finish_step(dt);
}

}  // namespace fragsph
