/** @file
 *  @brief The propagator: one time step as a straight-line recipe.
 *
 *  evaluate():  ghosts -> cell list -> neighbours -> gradient pass -> constitutive -> ghost sync ->
 *               force pass -> time step
 *  step():      predict (x by velocity Verlet; v, rho, e, S by Euler, S returned to the yield surface) ->
 *               evaluate at the predicted state -> correct (trapezoidal v, rho, e, S; radial return with
 *               plastic strain update) -> fracture -> health check.
 *  A real that crosses a symmetry plane stands for its twin across it until the next list build, which
 *  first reflects it back as that twin (reflect_crossed_reals).
 *  One neighbour search and two passes per step. Positions follow velocity Verlet, so with forces of zero
 *  net torque the angular momentum is conserved to round-off.
 *
 *  step_leapfrog() (sph.integrator = "leapfrog"): central differences for the motion with the trapezoidal
 *  stress update, two evaluations a step (solver/leapfrog.cpp). */
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/balanced_blocks.hpp"
#include "core/cell_grid.hpp"
#include "core/neighbor_list.hpp"
#include "core/particles.hpp"
#include "physics/material.hpp"
#include "physics/sph_passes.hpp"
#include "physics/symmetry_planes.hpp"
#include "solver/checkpoint.hpp"
#include "solver/list_guard.hpp"
#include "solver/timers.hpp"

namespace fragsph {

/// Time integration (sph.integrator); the values in the order of the key's words.
enum class Integrator {
    PredictorCorrector,  ///< one evaluation a step: predict, evaluate, trapezoidal correction
    Leapfrog,            ///< central differences for the motion (LS-DYNA's), two evaluations a step
    Central,             ///< LS-DYNA's order: kick, drift, L, state update, forces; one evaluation a step
};

struct PropagatorConfig {
    SphParams sph;
    Material material;
    std::vector<SymmetryPlane> planes;
    double cfl{};  ///< Courant number [-] (sph.cfl)
    Integrator integrator = Integrator::PredictorCorrector;
    bool operator==(const PropagatorConfig&) const = default;
};

/// Heap bytes the propagator has in use, by part (core/heap_bytes.hpp).
struct MemoryUse {
    std::size_t particles = 0;       ///< state, derived fields and rates of reals and ghosts
    std::size_t step_start = 0;      ///< the step-start state and rates (the central step: and L_a)
    std::size_t neighbor_lists = 0;  ///< list offsets, and indices at the most the lists have held
    std::size_t pair_data = 0;       ///< pass 1 -> pass 2: kernel factors, keep bits over the lists, offsets
    std::size_t pass_records = 0;    ///< the packed neighbour records of the two passes (one buffer)
    std::size_t cell_grid = 0;
    std::size_t list_guard = 0;
    std::size_t total() const {
        return particles + step_start + neighbor_lists + pair_data + pass_records + cell_grid + list_guard;
    }
};

class Propagator {
public:
    /// Takes the initial real particles (P.n_real == P.size()); evaluates the rates at t = 0.
    Propagator(PropagatorConfig cfg, Particles initial);

    /// Resumes from a checkpoint: the reals (with their rates) and the clock as they were after a step;
    /// nothing is evaluated, and the lists are built at the next step.
    Propagator(PropagatorConfig cfg, Particles reals, const PropagatorClock& clock);

    /// The clock and counters a checkpoint keeps.
    PropagatorClock clock() const { return {t_, dt_, steps_, rebuilds_, reflections_, sides_}; }
    /// The next step rebuilds ghosts and lists whatever the guard says: done after every checkpoint, so a
    /// run resumed from it (which must build them) sums its pairs in the same order.
    void rebuild_at_next_step() { built_ = false, last_pairs_ = false; }

    /// Advances one step of dt(); throws NonFiniteError if the state goes non-finite.
    void step();

    /// Moves every real past a symmetry plane back to the body's side as its twin (reflect_crossed), with
    /// its step-start copies, so that the state is the same body pair; the lists are built again at the
    /// next step. Exact at any point of a step. Each list build does it first (so a crossed real stands
    /// for its twin only while the lists hold), and the run loop at the end of a run.
    void reflect_crossed_reals();
    /// The reals' positions and velocities with each real past a plane taken as its twin, as
    /// reflect_crossed_reals would leave them, without changing the state: what the census sees.
    void folded_reals(VecField& r, VecField& v) const;

    double time() const { return t_; }
    double dt() const { return dt_; }
    long steps() const { return steps_; }
    /// The yield model of particle i's return: the material's, or with material.rate = "total" the
    /// material's at the rate factor of i's effective total strain rate, from the velocity gradient of the
    /// last rate evaluation (the step start in the predictor, the predicted state in the corrector).
    YieldModel return_model(std::size_t i) const;
    const Particles& particles() const { return P_; }
    Particles& particles() { return P_; }
    const NeighborList& neighbors() const { return nl_; }
    /// The passes' scratch: the pairs of the last pass 1 (tests, the memory account).
    const PassWorkspace& workspace() const { return ws_; }
    const PropagatorConfig& config() const { return cfg_; }
    const Timers& timers() const { return timers_; }
    long list_rebuilds() const { return rebuilds_; }
    /// Reals moved back across a symmetry plane so far (reflect_crossed_reals).
    long plane_reflections() const { return reflections_; }
    MemoryUse memory_use() const;

    double kinetic_energy() const;   ///< [J] of the real particles
    double internal_energy() const;  ///< [J] of the real particles
    Vec3 momentum() const;           ///< [kg m/s]
    Vec3 angular_momentum() const;   ///< about the origin [kg m^2/s]

private:
    /// Sizes the reals' arrays for the scheme: no C without the correction, the ghosts' L only with the
    /// hourglass penalty (Particles::keeps_corr, ghosts_carry_L).
    void fit_fields();
    void evaluate(double step_dt = 0.0);  ///< step_dt: the step being taken (0 at t = 0)
    void lists_and_gradient();            ///< ghosts, lists where stale, then the gradient pass
    bool lists_stale() const;  ///< true once particles may have crossed the skin since the last build
    void rebuild_lists();
    void save_step_start();        ///< the state and the rates below
    void save_step_start_state();  ///< v, rho, e, eps_p, S, h (and the hardening power cache)
    void save_step_start_rates();  ///< a, drho, de, dS, dh: the corrector's first rates
    void predict(double dt, bool half_kick = false);
    /// v, rho, e, h, S trapezoidal over dt from the step-start rates and the evaluated ones; with one_rate,
    /// rho, e, h, S from the step start by dt times the evaluated rates alone, and v untouched.
    void correct(double dt, bool one_rate = false);
    void step_leapfrog();
    void step_central();
    void fracture();
    void finish_step(double dt);  ///< clock, pressure refresh and health check, plane crossings, contact
    double stable_dt() const;

    PropagatorConfig cfg_;
    Particles P_;
    CellGrid grid_;
    NeighborList nl_;
    Field mu_max_;
    PassWorkspace ws_;
    ListGuard guard_;  // decides when the lists must be rebuilt
    bool built_ = false;
    // The initial evaluation takes the state as given (a crossed real as its twin); steps reflect at builds.
    bool reflect_at_build_ = true;
    // The last pass 2's pairs and records stand for the central step's pass on them: no resume,
    // checkpoint or reflection since (a list build reflects before its pass 1, so pass 2 comes after).
    bool last_pairs_ = false;
    long rebuilds_ = 0, reflections_ = 0;
    std::vector<int> sides_;  // the body's side of each plane
    Timers timers_;
    double t_ = 0.0, dt_ = 0.0;
    long steps_ = 0;

    // State and rates at the start of the step (n), for the corrector.
    VecField v0_, a0_;
    Field rho0_, e0_, drho0_, de0_, epsp0_;
    Field h0_, dh0_;  // variable h only
    SymField S0_, dS0_;
    MatField L_start_;  // sph.integrator = "central": L on the step-start geometry (the last pass 2's pairs)
    // Johnson-Cook eps_p^n at the step-start eps_p, kept while eps_p does not change (it changes only
    // where the particle flows): most returns are elastic checks, and this is their pow.
    Field pw_, pw_eps_;
    double power(std::size_t i) const { return pw_.empty() ? 0.0 : pw_[i]; }
    // The predictor's and corrector's blocks of reals, cut by the threads' times: the plastic returns
    // crowd into the impact zone, one thread's block, and later into the particles just yielding.
    BalancedBlocks predict_blocks_, correct_blocks_;
    BalancedBlocks constitutive_blocks_;  // the EOS of the compressed impact zone costs more
    /// The largest pair support now [m]: 2 h, or with variable h twice the largest h of the reals.
    double support() const;
    /// Distance from a plane within which a particle has ghosts, and the list radius: support + skin.
    double ghost_reach() const { return (1.0 + cfg_.sph.skin) * support(); }
    /// Variable h: h of real i returned into [h_min, h_max] times the initial h.
    void bound_h(std::size_t i);
};

}  // namespace fragsph
