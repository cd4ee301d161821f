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
/// core waiting on latencies. Here up to kSize returns that need the iteration are queued, then iterated
/// round by round, each round one iteration of every return still open: the iterations of different
/// particles are independent, so the core overlaps them. Each return runs the same operations as
/// radial_return (return_newton.hpp), so its result is the same to the bit, whatever the batch.
class ReturnBatch {
public:
    static constexpr std::size_t kSize = 16;

    /// The return of particle i (the arguments of radial_return): set up at once, and where it ends
    /// there (elastic, perfectly plastic, molten: most particles) handed to done(i, result) at once;
    /// else queued with a copy of the model, to be iterated by run().
    template <class Done>
    void add(std::size_t i, const YieldModel& ym, const Sym6& S_trial, double eps_p, double pw0, double G,
             double dt, double T, double deps_guess, Done&& done) {
        Slot& s = slots_[n_];
        if (!detail::begin_return(ym, S_trial, eps_p, pw0, G, dt, T, deps_guess, s.out, s.st)) {
            done(i, s.out);
            return;
        }
        s.i = i, s.ym = ym, s.st.ym = &s.ym;  // the state points at the slot's own model from here
        ++n_;
    }
    bool full() const { return n_ == kSize; }

    /// Iterates every queued return to its end and hands each result to done(i, result); the batch is
    /// empty after.
    template <class Done>
    void run(Done&& done) {
        std::array<std::size_t, kSize> open;
        for (std::size_t k = 0; k < n_; ++k) open[k] = k;
        std::size_t n_open = n_;
        while (n_open > 0) {
            std::size_t still = 0;
            for (std::size_t a = 0; a < n_open; ++a)
                if (!detail::newton_iteration(slots_[open[a]].st)) open[still++] = open[a];
            n_open = still;
        }
        for (std::size_t k = 0; k < n_; ++k) {
            Slot& s = slots_[k];
            detail::end_return(s.st, s.out);
            done(s.i, s.out);
        }
        n_ = 0;
    }

private:
    struct Slot {
        std::size_t i = 0;
        YieldModel ym;
        ReturnResult out;
        detail::NewtonState st;
    };
    std::array<Slot, kSize> slots_;
    std::size_t n_ = 0;
};

}  // namespace fragsph
