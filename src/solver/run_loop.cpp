/** @file
 *  @brief The run loop. */
#include "solver/run_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "solver/initial_state.hpp"

namespace fragsph {

namespace {
bool same_census(const Census& a, const Census& b) {
    return a.n_fragments == b.n_fragments && a.largest_particles == b.largest_particles;
}

/// The fragments of the reals with each real past a plane taken as its twin (Propagator::folded_reals): the
/// census of the state whether or not the lists have reflected it yet.
FragmentCatalog catalog_of(const Propagator& prop, double d_link) {
    VecField r, v;
    prop.folded_reals(r, v);
    const Particles& P = prop.particles();
    return find_fragments(r, v, P.mass, P.n_real, d_link);
}

}  // namespace

bool census_within_tol(const Census& ref, const Census& c, double tol, double one_particle) {
    return std::abs(c.largest_fraction - ref.largest_fraction) <= tol * ref.largest_fraction &&
           std::abs(c.m2_over_m1 - ref.m2_over_m1) <= tol * std::max(ref.m2_over_m1, one_particle);
}

RunResult run_impact(const RunConfig& cfg, RunObserver& obs) {
    return run_impact(cfg, make_initial_state(cfg), obs);
}

namespace {
/// The loop of run_impact and resume_impact from the state ls (a fresh run's after its first census, or a
/// checkpoint's), to the stop; then the result.
RunResult run_from(const RunConfig& cfg, Propagator& prop, LoopState ls, FragmentCatalog cat,
                   RunObserver& obs) {
    using clock = std::chrono::steady_clock;
    const auto wall0 = clock::now();
    RunResult res;
    res.n_particles = prop.particles().n_real;
    res.energy_initial = ls.energy_initial;
    res.total_mass = ls.total_mass;
    const double d_link = cfg.link * cfg.body.lattice;
    const StopSpec& st = cfg.stop;
    const double t_stop = st.automatic ? st.t_max : st.t_end;
    auto take_census = [&](double t) {
        FragmentCatalog c = catalog_of(prop, d_link);
        CensusRow row{t, census_of(c)};
        ls.history.push_back(row);
        obs.on_census(row);
        return c;
    };
    auto snapshot = [&](const std::vector<std::uint32_t>& labels) {
        obs.on_snapshot(prop, labels);
        ls.snapshot_times.push_back(prop.time());
    };
    auto checkpoint = [&] {
        obs.on_checkpoint(checkpoint_bytes(prop.particles(), prop.clock(), ls));
        prop.rebuild_at_next_step();
    };
    const double one_particle = 1.0 / static_cast<double>(std::max<std::size_t>(res.n_particles, 1));
    auto last_progress = clock::now();

    while (true) {
        if (obs.stop_requested()) {
            res.stop_reason = "interrupted";
            checkpoint();
            break;
        }
        if (st.max_steps > 0 && prop.steps() >= st.max_steps) {
            res.stop_reason = "max_steps";
            break;
        }
        if (prop.time() >= t_stop * (1.0 - 1e-12)) {
            res.stop_reason = st.automatic ? "t_max" : "t_end";
            break;
        }
        prop.step();
        const double t = prop.time();
        const char* settled = nullptr;  // the rule that ends the run, if one does
        if (t >= ls.next_census || t >= t_stop) {
            const Census prev = ls.history.back().census;
            cat = take_census(t);
            const Census& now = ls.history.back().census;
            if (st.settle_tol <= 0.0) {
                if (!same_census(prev, now)) ls.settled_since = t;
            } else if (!census_within_tol(ls.settled_ref, now, st.settle_tol, one_particle)) {
                ls.settled_since = t, ls.settled_ref = now;
            }
            // The second rule: a longer window at a looser tolerance, for runs in which particles keep
            // coming off the largest fragment to the end and so never hold the first rule's tolerance.
            if (st.settle_tol_long > 0.0 &&
                !census_within_tol(ls.settled_ref_long, now, st.settle_tol_long, one_particle))
                ls.settled_since_long = t, ls.settled_ref_long = now;
            ls.next_census += st.census_every * std::ceil((t - ls.next_census) / st.census_every + 1e-12);
            if (st.automatic && t >= st.t_min) {
                if (t - ls.settled_since >= st.t_window)
                    settled = "census settled";
                else if (st.settle_tol_long > 0.0 && t - ls.settled_since_long >= st.t_window_long)
                    settled = "census settled (long window)";
            }
        }
        if (settled) {
            res.stop_reason = settled;
            break;
        }
        if (t >= ls.next_snap) {
            snapshot(catalog_of(prop, d_link).label);
            ls.last_snap = t;
            ls.next_snap += cfg.vtu_every * std::ceil((t - ls.next_snap) / cfg.vtu_every + 1e-12);
        }
        if (cfg.checkpoint_every > 0.0 && t >= ls.next_checkpoint) {
            ls.next_checkpoint +=
                cfg.checkpoint_every * std::ceil((t - ls.next_checkpoint) / cfg.checkpoint_every + 1e-12);
            checkpoint();
        }
        const auto now = clock::now();
        if (now - last_progress > std::chrono::seconds(1)) {
            last_progress = now;
            const double wall = std::chrono::duration<double>(now - wall0).count();
            const double target = st.automatic ? std::max(st.t_min + st.t_window, t) : st.t_end;
            const double eta = t > 0.0 ? wall * (target - t) / t : -1.0;
            obs.on_progress(prop, ls.history.back().census.n_fragments, eta);
        }
    }
    prop.reflect_crossed_reals();  // the final state with every real on the body's side (the census's view)
    if (ls.history.back().t != prop.time()) cat = take_census(prop.time());
    res.history = std::move(ls.history);
    if (cfg.vtu_every > 0.0 && ls.last_snap < prop.time())
        obs.on_snapshot(prop, cat.label);  // the final state
    res.steps = prop.steps();
    res.t_end = prop.time();
    res.catalog = std::move(cat);
    res.census = census_of(res.catalog);
    std::size_t failed = 0;
    for (std::size_t i = 0; i < prop.particles().n_real; ++i) failed += prop.particles().failed[i];
    res.failed_fraction = static_cast<double>(failed) / static_cast<double>(res.n_particles);
    res.energy_final = prop.kinetic_energy() + prop.internal_energy();
    res.mean_neighbors = prop.neighbors().mean_count();
    res.plane_reflections = prop.plane_reflections();
    res.list_rebuilds = prop.list_rebuilds();
    const Particles& P = prop.particles();
    res.particle_mass = P.mass.empty() ? 0.0 : P.mass[0];
    if (!P.h.empty() && P.n_real > 0) {
        const double h0 = prop.config().sph.kernel.h;
        double lo = P.h[0], hi = P.h[0], sum = 0.0;
        for (std::size_t i = 0; i < P.n_real; ++i)
            lo = std::min(lo, P.h[i]), hi = std::max(hi, P.h[i]), sum += P.h[i];
        res.h_ratio = {lo / h0, sum / static_cast<double>(P.n_real) / h0, hi / h0};
    }
    res.final_positions.resize(3 * P.n_real);
    for (std::size_t i = 0; i < P.n_real; ++i)
        res.final_positions[3 * i] = P.r.x[i], res.final_positions[3 * i + 1] = P.r.y[i],
                                res.final_positions[3 * i + 2] = P.r.z[i];
    if (!P.h.empty()) res.final_h.assign(P.h.begin(), P.h.begin() + static_cast<std::ptrdiff_t>(P.n_real));
    res.final_failed.assign(P.failed.begin(), P.failed.begin() + static_cast<std::ptrdiff_t>(P.n_real));
    res.timers = prop.timers();
    res.memory = prop.memory_use();
    res.wall_seconds = std::chrono::duration<double>(clock::now() - wall0).count();
    return res;
}

}  // namespace

RunResult run_impact(const RunConfig& cfg, Particles initial, RunObserver& obs) {
    Propagator prop(cfg.prop, std::move(initial));
    LoopState ls;
    ls.energy_initial = prop.kinetic_energy() + prop.internal_energy();
    FragmentCatalog cat = catalog_of(prop, cfg.link * cfg.body.lattice);
    ls.history.push_back({0.0, census_of(cat)});
    obs.on_census(ls.history.back());
    ls.total_mass = cat.total_mass;
    ls.next_census = cfg.stop.census_every;
    ls.next_snap = INFINITY;
    ls.next_checkpoint = cfg.checkpoint_every > 0.0 ? cfg.checkpoint_every : INFINITY;
    if (cfg.vtu_every > 0.0) {
        obs.on_snapshot(prop, cat.label);
        ls.snapshot_times.push_back(0.0);
        ls.last_snap = 0.0;
        ls.next_snap = cfg.vtu_every;
    }
    ls.settled_since = 0.0;                     // time from which the census has been unchanged
    ls.settled_ref = ls.history.back().census;  // the census at settled_since (run.settle_tol > 0)
    ls.settled_since_long = 0.0, ls.settled_ref_long = ls.settled_ref;
    return run_from(cfg, prop, std::move(ls), std::move(cat), obs);
}

RunResult resume_impact(const RunConfig& cfg, Checkpoint cp, RunObserver& obs) {
    Propagator prop(cfg.prop, std::move(cp.reals), cp.clock);
    // The catalog of the state as it is (the census at this time, if any, is already in the history).
    FragmentCatalog cat = catalog_of(prop, cfg.link * cfg.body.lattice);
    return run_from(cfg, prop, std::move(cp.loop), std::move(cat), obs);
}

}  // namespace fragsph
