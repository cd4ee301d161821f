/** @file
 *  @brief The propagator's step recipe. */
#include "solver/propagator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "physics/constitutive.hpp"
#include "physics/fracture.hpp"
#include "physics/pair_terms.hpp"
#include "physics/return_batch.hpp"
#include "physics/strength.hpp"
#include "solver/health.hpp"

namespace fragsph {

namespace {
// Parallel copies: the step-start save moves ~200 B per particle, a serial section worth ~10 % of a
// 2-thread step otherwise.
template <class T, class A>
void copy_real(std::vector<T, A>& dst, const std::vector<T, A>& src, std::size_t n) {
    dst.resize(n);
    const T* from = src.data();
    T* to = dst.data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) to[i] = from[i];
}
void copy_real(VecField& dst, const VecField& src, std::size_t n) {
    copy_real(dst.x, src.x, n), copy_real(dst.y, src.y, n), copy_real(dst.z, src.z, n);
}
void copy_real(SymField& dst, const SymField& src, std::size_t n) {
    for (int c = 0; c < 6; ++c) copy_real(dst.c[c], src.c[c], n);
}
}  // namespace

Propagator::Propagator(PropagatorConfig cfg, Particles initial)
    : cfg_(std::move(cfg)), P_(std::move(initial)) {
    P_.n_real = P_.size();
    if (cfg_.sph.variable_h) P_.h.assign(P_.n_real, cfg_.sph.kernel.h), P_.dh.assign(P_.n_real, 0.0);
    fit_fields();
    sides_ = body_sides(P_, cfg_.planes);
    reflect_at_build_ = false;
    evaluate();
    reflect_at_build_ = true;
    if (auto h = check_health(P_)) throw NonFiniteError(0, 0.0, *h);
}

Propagator::Propagator(PropagatorConfig cfg, Particles reals, const PropagatorClock& clock)
    : cfg_(std::move(cfg)), P_(std::move(reals)) {
    P_.n_real = P_.size();
    fit_fields();  // a checkpoint made without the correction holds no C
    t_ = clock.t, dt_ = clock.dt, steps_ = clock.steps, rebuilds_ = clock.rebuilds;
    reflections_ = clock.reflections, sides_ = clock.sides;
}

void Propagator::fit_fields() {
    P_.keeps_corr = cfg_.sph.corrected, P_.ghosts_carry_L = cfg_.sph.hourglass > 0.0;
    P_.resize(P_.n_real);
}

bool Propagator::lists_stale() const {
    if (!built_) return true;
    // A real past a plane reaches that much further into the image: the guard's ghost test widens by it.
    const double beyond = cfg_.planes.empty() ? 0.0 : crossing_depth(P_, cfg_.planes, sides_);
    return guard_.stale(P_, cfg_.planes, support(), beyond);
}

void Propagator::reflect_crossed_reals() {
    if (cfg_.planes.empty()) return;
    std::vector<std::pair<std::uint32_t, unsigned>> crossed;  // the reals reflected, with their axes
    const std::size_t k = reflect_crossed(P_, cfg_.planes, sides_, &crossed);
    if (k == 0) return;
    reflections_ += static_cast<long>(k);
    for (const auto& [i, bits] : crossed) {  // the step-start copies (empty ones are skipped)
        mirror_vector(v0_, i, bits), mirror_vector(a0_, i, bits);
        mirror_tensor(S0_, i, bits), mirror_tensor(dS0_, i, bits), mirror_tensor(L_start_, i, bits);
    }
    built_ = false, last_pairs_ = false;  // new neighbours and ghosts; the records are not theirs
}

void Propagator::folded_reals(VecField& r, VecField& v) const {
    const std::size_t n = P_.n_real;
    copy_real(r, P_.r, n), copy_real(v, P_.v, n);
    fold_crossed(r, v, n, cfg_.planes, sides_);
}

double Propagator::support() const {
    if (!cfg_.sph.variable_h) return cfg_.sph.kernel.support();
    const std::size_t n = P_.n_real;
    double h = 0.0;
#pragma omp parallel for reduction(max : h) schedule(static)
    for (std::size_t i = 0; i < n; ++i) h = std::max(h, P_.h[i]);
    return 2.0 * h;
}

void Propagator::bound_h(std::size_t i) {
    const double h0 = cfg_.sph.kernel.h;
    P_.h[i] = std::clamp(P_.h[i], cfg_.sph.h_min * h0, cfg_.sph.h_max * h0);
}

void Propagator::rebuild_lists() {
    if (reflect_at_build_) reflect_crossed_reals();
    const double reach = ghost_reach();
    {
        auto s = timers_.scope(Phase::Ghosts);
        build_ghosts(P_, cfg_.planes, reach);
    }
    auto s = timers_.scope(Phase::Neighbors);
    grid_.build(P_.r.x, P_.r.y, P_.r.z, reach);
    if (!cfg_.sph.variable_h) {
        nl_.build(P_, grid_, reach);
        guard_.reset(P_, cfg_.planes, reach);
    } else {
        // A pair needs h_i + h_j: i lists to (h_i + H)(1 + skin), H the largest h within two cells of i
        // (ListGuard::local_radii), not to the reach 2 max h (1 + skin), which one grown h would impose on
        // every list (up to twice the pairs).
        guard_.reset(P_, cfg_.planes, reach);
        const std::vector<double> own = guard_.local_radii(P_, cfg_.sph.skin);
        nl_.build(P_, grid_, own);
        guard_.use_radii(own);
    }
    built_ = true;
    ++rebuilds_;
}

void Propagator::lists_and_gradient() {
    if (lists_stale()) {
        rebuild_lists();
    } else {
        auto s = timers_.scope(Phase::Ghosts);
        update_ghosts(P_);
    }
    auto s = timers_.scope(Phase::GradientPass);
    gradient_pass(P_, nl_, cfg_.sph, ws_);
}

void Propagator::evaluate(double step_dt) {
    lists_and_gradient();
    {
        auto s = timers_.scope(Phase::Constitutive);
        constitutive_pass(P_, cfg_.material, cfg_.sph.density_form, ws_.records, &constitutive_blocks_);
        sync_ghosts(P_, ws_.records, cfg_.sph.hourglass > 0.0);
    }
    {
        auto s = timers_.scope(Phase::ForcePass);
        const double penalty_step = cfg_.sph.hourglass * cfg_.material.shear_modulus() * step_dt;
        force_pass(P_, cfg_.sph, ws_, mu_max_, penalty_step);
    }
    last_pairs_ = true;
    dt_ = stable_dt();
}

double Propagator::stable_dt() const {
    const std::size_t n = P_.n_real;
    const double h = cfg_.sph.kernel.h;
    const double a = cfg_.sph.av_alpha, b = cfg_.sph.av_beta;
    const bool var = cfg_.sph.variable_h;
    // Each particle's h over its signal speed (Courant and viscous, DESIGN 3). With a fixed h this is
    // cfl h / max signal to the bit: a correctly rounded division is monotone in its divisor.
    double dt = std::numeric_limits<double>::infinity();
#pragma omp parallel for reduction(min : dt) schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        const double c = P_.cs[i];
        const double speed = std::sqrt(P_.v.x[i] * P_.v.x[i] + P_.v.y[i] * P_.v.y[i] + P_.v.z[i] * P_.v.z[i]);
        const double sig = signal_speed(c, speed, mu_max_[i], a, b);
        if (sig > 0.0) dt = std::min(dt, cfg_.cfl * (var ? P_.h[i] : h) / sig);
    }
    return std::isfinite(dt) ? dt : cfg_.cfl * h;
}

void Propagator::save_step_start() {
    save_step_start_state();
    save_step_start_rates();
}

void Propagator::save_step_start_rates() {
    const std::size_t n = P_.n_real;
    copy_real(a0_, P_.acc, n), copy_real(drho0_, P_.drho, n), copy_real(de0_, P_.de, n);
    copy_real(dS0_, P_.dS, n);
    if (cfg_.sph.variable_h) copy_real(dh0_, P_.dh, n);
}

void Propagator::save_step_start_state() {
    const std::size_t n = P_.n_real;
    copy_real(v0_, P_.v, n);
    copy_real(rho0_, P_.rho, n), copy_real(e0_, P_.e, n), copy_real(epsp0_, P_.eps_p, n);
    copy_real(S0_, P_.S, n);
    if (cfg_.sph.variable_h) copy_real(h0_, P_.h, n);
    const YieldModel& ym = cfg_.material.yield;
    if (ym.kind != StrengthKind::JohnsonCook) return;
    if (pw_.size() != n) pw_.assign(n, 0.0), pw_eps_.assign(n, std::numeric_limits<double>::quiet_NaN());
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
        if (!(epsp0_[i] == pw_eps_[i])) pw_[i] = ym.power(epsp0_[i]), pw_eps_[i] = epsp0_[i];
}

YieldModel Propagator::return_model(std::size_t i) const {
    const YieldModel& ym = cfg_.material.yield;
    if (ym.rate_measure == RateMeasure::Plastic || ym.kind != StrengthKind::JohnsonCook) return ym;
    double L[9];
    for (int c = 0; c < 9; ++c) L[c] = P_.L.c[c][i];
    return ym.with_rate_factor(ym.rate_factor(effective_total_rate(L)));
}

void Propagator::predict(double dt, bool half_kick) {
    const double kv = half_kick ? 0.5 * dt : dt;  // the velocity's step: v^{n+1/2} or the end of the step
    const std::size_t n = P_.n_real;
    const Material& mat = cfg_.material;
    const double G = mat.shear_modulus();
    // One contiguous block per thread, cut by the threads' last times (BalancedBlocks), so each core
    // updates mostly the particles whose lines it holds. Round-robin chunks of 256 (for the plastic
    // returns, which crowd into the impact zone) were slower on two threads: the lines moved between the
    // cores' caches every step (docs/performance.md). Each particle is independent: the split changes no
    // result.
#pragma omp parallel
    {
        predict_blocks_.timed(n, [&](std::size_t i0, std::size_t i1) {
            // The block's plastic returns, a batch at a time (the same bits as one by one).
            ReturnBatch returns;
            auto done = [&](std::size_t i, const ReturnResult& rr) { P_.S.set(i, rr.S); };
            for (std::size_t i = i0; i < i1; ++i) {
                P_.r.x[i] += dt * v0_.x[i] + 0.5 * dt * dt * a0_.x[i];
                P_.r.y[i] += dt * v0_.y[i] + 0.5 * dt * dt * a0_.y[i];
                P_.r.z[i] += dt * v0_.z[i] + 0.5 * dt * dt * a0_.z[i];
                P_.v.x[i] = v0_.x[i] + kv * a0_.x[i];
                P_.v.y[i] = v0_.y[i] + kv * a0_.y[i];
                P_.v.z[i] = v0_.z[i] + kv * a0_.z[i];
                P_.rho[i] = rho0_[i] + dt * drho0_[i];
                P_.e[i] = e0_[i] + dt * de0_[i];
                if (!h0_.empty()) P_.h[i] = h0_[i] + dt * dh0_[i], bound_h(i);
                if (P_.failed[i]) P_.rho[i] = std::max(P_.rho[i], mat.stress_free_density(P_.e[i]));
                if (G > 0.0 && !P_.failed[i]) {
                    Sym6 trial;
                    for (int c = 0; c < 6; ++c) trial[c] = S0_.c[c][i] + dt * dS0_.c[c][i];
                    returns.add(i, return_model(i), trial, epsp0_[i], power(i), G, dt,
                                mat.temperature(P_.e[i]), P_.eps_rate[i] * dt, done);
                    if (returns.full()) returns.run(done);
                }
            }
            returns.run(done);
        });
    }
    predict_blocks_.rebalance();
}

void Propagator::correct(double dt, bool one_rate) {
    const std::size_t n = P_.n_real;
    const Material& mat = cfg_.material;
    const double G = mat.shear_modulus();
    const double hdt = 0.5 * dt;
    // From the start value x0 with the start rate r0 and the evaluated rate r: trapezoidal, or by r alone
    // (then the start rates are not read, and need not have been saved).
    auto step = [&](double x0, double r0, double r) { return one_rate ? x0 + dt * r : x0 + hdt * (r0 + r); };
    const Field& drho0 = one_rate ? P_.drho : drho0_;
    const Field& de0 = one_rate ? P_.de : de0_;
    const Field& dh0 = one_rate ? P_.dh : dh0_;
    const SymField& dS0 = one_rate ? P_.dS : dS0_;
    // One contiguous block per thread, as in predict().
#pragma omp parallel
    {
        correct_blocks_.timed(n, [&](std::size_t i0, std::size_t i1) {
            ReturnBatch returns;  // as in predict()
            auto done = [&](std::size_t i, const ReturnResult& rr) {
                P_.S.set(i, rr.S);
                P_.eps_p[i] = epsp0_[i] + rr.deps;
                P_.eps_rate[i] = rr.deps / dt;
            };
            for (std::size_t i = i0; i < i1; ++i) {
                if (!one_rate) {
                    P_.v.x[i] = v0_.x[i] + hdt * (a0_.x[i] + P_.acc.x[i]);
                    P_.v.y[i] = v0_.y[i] + hdt * (a0_.y[i] + P_.acc.y[i]);
                    P_.v.z[i] = v0_.z[i] + hdt * (a0_.z[i] + P_.acc.z[i]);
                }
                P_.rho[i] = step(rho0_[i], drho0[i], P_.drho[i]);
                P_.e[i] = step(e0_[i], de0[i], P_.de[i]);
                if (!h0_.empty()) P_.h[i] = step(h0_[i], dh0[i], P_.dh[i]), bound_h(i);
                if (P_.failed[i]) P_.rho[i] = std::max(P_.rho[i], mat.stress_free_density(P_.e[i]));
                if (G > 0.0 && !P_.failed[i]) {
                    Sym6 trial;
                    for (int c = 0; c < 6; ++c) trial[c] = step(S0_.c[c][i], dS0.c[c][i], P_.dS.c[c][i]);
                    returns.add(i, return_model(i), trial, epsp0_[i], power(i), G, dt,
                                mat.temperature(P_.e[i]), P_.eps_rate[i] * dt,
                                done);  // the last step's rate: a close Newton start
                    if (returns.full()) returns.run(done);
                }
            }
            returns.run(done);
        });
    }
    correct_blocks_.rebalance();
}

void Propagator::fracture() {
    const Material& mat = cfg_.material;
    if (!mat.fracture) return;
    const std::size_t n = P_.n_real;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        if (P_.failed[i]) continue;
        const double p = particle_pressure(mat, P_.rho[i], P_.e[i], false);
        if (spalls(p, P_.S.get(i), mat.sigma_p)) {
            P_.failed[i] = 1;
            P_.S.set(i, Sym6{0, 0, 0, 0, 0, 0});
        }
    }
}

void Propagator::step() {
    if (cfg_.integrator == Integrator::Leapfrog) return step_leapfrog();
    if (cfg_.integrator == Integrator::Central) return step_central();
    const double dt = dt_;
    {
        auto s = timers_.scope(Phase::Integrate);
        save_step_start();
        predict(dt);
    }
    evaluate(dt);  // rates at the predicted state; sets the next dt_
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

void Propagator::finish_step(double dt) {
    t_ += dt;
    ++steps_;
    {
        auto s = timers_.scope(Phase::Health);
        // Refresh the pressure of the corrected state so output and checks see it.
        const std::size_t n = P_.n_real;
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < n; ++i)
            P_.p[i] = particle_pressure(cfg_.material, P_.rho[i], P_.e[i], P_.failed[i] != 0);
        if (auto h = check_health(P_)) throw NonFiniteError(steps_, t_, *h);
    }
    if (cfg_.sph.contact) update_plane_contact(P_, cfg_.planes, ghost_reach(), cfg_.sph.dp);
}

double Propagator::kinetic_energy() const {
    double ek = 0.0;
    for (std::size_t i = 0; i < P_.n_real; ++i)
        ek += 0.5 * P_.mass[i] * (P_.v.x[i] * P_.v.x[i] + P_.v.y[i] * P_.v.y[i] + P_.v.z[i] * P_.v.z[i]);
    return ek;
}

double Propagator::internal_energy() const {
    double ei = 0.0;
    for (std::size_t i = 0; i < P_.n_real; ++i) ei += P_.mass[i] * P_.e[i];
    return ei;
}

Vec3 Propagator::momentum() const {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < P_.n_real; ++i) p += P_.mass[i] * P_.v.get(i);
    return p;
}

Vec3 Propagator::angular_momentum() const {
    Vec3 l = Vec3::Zero();
    for (std::size_t i = 0; i < P_.n_real; ++i) l += P_.mass[i] * P_.r.get(i).cross(P_.v.get(i));
    return l;
}

MemoryUse Propagator::memory_use() const {
    MemoryUse m;
    m.particles = P_.heap_bytes() + heap_bytes(mu_max_);
    m.step_start = v0_.heap_bytes() + a0_.heap_bytes() + S0_.heap_bytes() + dS0_.heap_bytes() +
                   L_start_.heap_bytes() +
                   heap_bytes(rho0_, e0_, drho0_, de0_, epsp0_, pw_, pw_eps_, h0_, dh0_);
    m.neighbor_lists = nl_.heap_bytes();
    m.pair_data = heap_bytes(ws_.pair_off, ws_.keep_off, ws_.pair_n, ws_.pair_blocks);
    for (const PairBlock& b : ws_.pair_blocks) m.pair_data += heap_bytes(b.f, b.f32, b.keep);
    m.pass_records = ws_.records.heap_bytes() + heap_bytes(ws_.art);
    m.cell_grid = grid_.heap_bytes();
    m.list_guard = guard_.heap_bytes();
    return m;
}

}  // namespace fragsph
