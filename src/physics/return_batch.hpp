/** @file
 *  @brief Radial returns taken a batch at a time, their Newton iterations in turn: the same bits as
 *  radial_return, one particle after another. */
#pragma once

#include <array>
#include <cstddef>

#include "physics/return_newton.hpp"

namespace fragsph {

/// Why: a plastic return is a chain of dependent operations (a division, the binomial series, the rate
/// term's log, the Newton step's division) two to four iterations long, so one return at a time leaves the
/// core waiting on latencies. Here up to kSize returns are set up, then iterated round by round, each
/// round one iteration of every return still open: the iterations of different particles are independent,
/// so the core overlaps them. Each return runs the same operations as radial_return (return_newton.hpp),
/// so its result is the same to the bit, whatever the batch.
class ReturnBatch {
public:
    static constexpr std::size_t kSize = 16;

    /// Queues the return of particle i (the arguments of radial_return, the model copied).
    void add(std::size_t i, const YieldModel& ym, const Sym6& S_trial, double eps_p, double pw0, double G,
             double dt, double T, double deps_guess) {
        Slot& s = slots_[n_++];
        s.i = i, s.ym = ym, s.S_trial = S_trial, s.eps_p = eps_p, s.pw0 = pw0, s.G = G, s.dt = dt, s.T = T;
        s.deps_guess = deps_guess;
    }
    bool full() const { return n_ == kSize; }

    /// Takes every queued return and hands each result to done(i, result), in the order they were added;
    /// the batch is empty after.
    template <class Done>
    void run(Done&& done) {
        std::array<std::size_t, kSize> open;
        std::size_t n_open = 0;
        for (std::size_t k = 0; k < n_; ++k) {
            Slot& s = slots_[k];
            if (detail::begin_return(s.ym, s.S_trial, s.eps_p, s.pw0, s.G, s.dt, s.T, s.deps_guess, s.out,
                                     s.st))
                open[n_open++] = k;
        }
        while (n_open > 0) {
            std::size_t still = 0;
            for (std::size_t a = 0; a < n_open; ++a)
                if (!detail::newton_iteration(slots_[open[a]].st)) open[still++] = open[a];
            n_open = still;
        }
        for (std::size_t k = 0; k < n_; ++k) {
            Slot& s = slots_[k];
            if (s.st.ym) detail::end_return(s.st, s.out), s.st.ym = nullptr;
            done(s.i, s.out);
        }
        n_ = 0;
    }

private:
    struct Slot {
        std::size_t i = 0;
        YieldModel ym;
        Sym6 S_trial{};
        double eps_p = 0, pw0 = 0, G = 0, dt = 0, T = 0, deps_guess = 0;
        ReturnResult out;
        detail::NewtonState st;
    };
    std::array<Slot, kSize> slots_;
    std::size_t n_ = 0;
};

}  // namespace fragsph
