/** @file
 *  @brief The central-difference step in LS-DYNA's order (sph.integrator = "central"): one full evaluation
 *  a step and a lighter pass on the last step's pairs.
 *
 *  v^{n+1/2} = v^n + dt/2 a^n -> L_a = L(x^n, v^{n+1/2}) on the pairs, positions and volumes of the last
 *  pass 2 (the geometry of a^n) -> x^{n+1} = x^n + dt v^{n+1/2} -> pass 1 at (x^{n+1}, v^{n+1/2}): L_b ->
 *  rho, h, S^{n+1} = return(S^n + dt dS/dt) by the rates of the mid-step L = (L_a + L_b) / 2 -> the stress
 *  of the new state -> pass 2 at x^{n+1}: a^{n+1}, with the viscosity of v* = v^{n+1/2} + dt/2 a^n ->
 *  e^{n+1} = e^n + dt ((sigma^n : L_a / rho^n + sigma^{n+1} : L_b / rho^{n+1}) / 2 + the heating on v*)
 *  -> v^{n+1} = v^{n+1/2} + dt/2 a^{n+1}.
 *  Energy: the kinetic energy changes by dt/2 v^{n+1/2} . (F^n + F^{n+1}) (and a telescoping term), so each
 *  force's stress power is taken on v^{n+1/2} with its own geometry, stress and volumes; the viscous force
 *  a^{n+1} kicks about v^{n+1}, which v* is to O(dt^2). Where the last step's pairs are not at hand (the
 *  first step after a resume or a checkpoint), L_a = L_b. Reals that crossed a plane are reflected only
 *  by a list build (before pass 1, after the pass on the last pairs, L_a mirrored with them), so the records
 *  of the last pass 2 are always those of the points now at their places. */
#include "physics/constitutive.hpp"
#include "physics/sph_passes.hpp"
#include "solver/propagator.hpp"

namespace fragsph {

namespace {
/// sigma : sym(L) / rho of real i, sigma = S - p I (the constitutive update's p).
double stress_power(const Particles& P, const MatField& L, std::size_t i) {
    const Mat3 l = L.get(i), d = 0.5 * (l + l.transpose());
    const Mat3 sigma = to_mat(P.S.get(i)) - P.p[i] * Mat3::Identity();
    return sigma.cwiseProduct(d).sum() / P.rho[i];
}
}  // namespace

void Propagator::step_central() {
    const double dt = dt_;
    const std::size_t n = P_.n_real;
    const bool last_pairs = last_pairs_;
    if (L_start_.c[0].size() != n) L_start_.resize(n);
    de0_.resize(n);  // half the step-start power, then its difference with the new one
    {
        auto s = timers_.scope(Phase::Integrate);
        save_step_start_state();
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            P_.v.x[i] += 0.5 * dt * P_.acc.x[i];  // v^{n+1/2}
            P_.v.y[i] += 0.5 * dt * P_.acc.y[i];
            P_.v.z[i] += 0.5 * dt * P_.acc.z[i];
        }
    }
    if (last_pairs) {
        auto s = timers_.scope(Phase::GradientPass);
        update_ghosts(P_);  // their v^{n+1/2}
        gradient_on_last_pairs(P_, cfg_.sph, ws_, L_start_);
    }
    {
        auto s = timers_.scope(Phase::Integrate);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            de0_[i] = last_pairs ? 0.5 * stress_power(P_, L_start_, i) : 0.0;  // with sigma^n, rho^n
            P_.r.x[i] += dt * P_.v.x[i];
            P_.r.y[i] += dt * P_.v.y[i];
            P_.r.z[i] += dt * P_.v.z[i];
        }
    }
    lists_and_gradient();  // L_b = L(x^{n+1}, v^{n+1/2})
    {
        auto s = timers_.scope(Phase::Constitutive);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            for (int c = 0; c < 9; ++c) {
                const double b = P_.L.c[c][i], a = last_pairs ? L_start_.c[c][i] : b;
                L_start_.c[c][i] = b;
                P_.L.c[c][i] = 0.5 * (a + b);  // the mid-step L
            }
        constitutive_pass(P_, cfg_.material, cfg_.sph.density_form, ws_.records,
                          &constitutive_blocks_);  // rates at the start
    }
    {
        auto s = timers_.scope(Phase::Integrate);
        if (!last_pairs)
            for (std::size_t i = 0; i < n; ++i) de0_[i] = 0.5 * stress_power(P_, L_start_, i);
        correct(dt, true);  // rho, h, S^{n+1} (and e for the equation of state) by the mid-step rates
    }
    {
        auto s = timers_.scope(Phase::Constitutive);
        P_.L = L_start_;  // L_b, for the new stress's power and the rate of the next return
        constitutive_pass(P_, cfg_.material, cfg_.sph.density_form, ws_.records,
                          &constitutive_blocks_);  // the new state's stress
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            de0_[i] -= 0.5 * P_.de[i];  // with P.de after pass 2: the mean of the two powers
            v0_.x[i] = P_.v.x[i], v0_.y[i] = P_.v.y[i], v0_.z[i] = P_.v.z[i];
            P_.v.x[i] += 0.5 * dt * P_.acc.x[i];  // v* = v^{n+1} predicted by a^n: the viscosity's velocity
            P_.v.y[i] += 0.5 * dt * P_.acc.y[i];
            P_.v.z[i] += 0.5 * dt * P_.acc.z[i];
        }
        update_ghosts(P_);  // their v*, rho and h of the new state
        sync_ghosts(P_, ws_.records, cfg_.sph.hourglass > 0.0);
    }
    {
        auto s = timers_.scope(Phase::ForcePass);
        const double penalty_step = cfg_.sph.hourglass * cfg_.material.shear_modulus() * dt;
        force_pass(P_, cfg_.sph, ws_, mu_max_, penalty_step);
        last_pairs_ = true;
    }
    {
        auto s = timers_.scope(Phase::Integrate);
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i) {
            P_.e[i] = e0_[i] + dt * (P_.de[i] + de0_[i]);
            P_.v.x[i] = v0_.x[i] + 0.5 * dt * P_.acc.x[i];
            P_.v.y[i] = v0_.y[i] + 0.5 * dt * P_.acc.y[i];
            P_.v.z[i] = v0_.z[i] + 0.5 * dt * P_.acc.z[i];
        }
    }
    dt_ = stable_dt();
    {
        auto s = timers_.scope(Phase::Fracture);
        fracture();
    }
    finish_step(dt);
}

}  // namespace fragsph
