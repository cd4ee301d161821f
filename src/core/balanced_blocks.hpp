/** @file
 *  @brief Contiguous blocks of [0, n), one a thread, whose cut points follow the threads' measured times,
 *  for a loop whose cost per particle is uneven and moves through the body (the plastic returns of the
 *  predictor and corrector: the impact zone first, later the particles that just yield, whose Newton
 *  iterations each take a pow). Each particle in such a loop is computed on its own, so the cut points
 *  change no result, only which core computes what; they are set from the wall clock and so differ from
 *  run to run, while the bits do not. */
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace fragsph {

class BalancedBlocks {
public:
    /// This thread's block of [0, n), inside a parallel region. Equal blocks for a new n or team.
    std::pair<std::size_t, std::size_t> block(std::size_t n) {
        const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
        const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
#pragma omp single
        if (n_ != n || cut_.size() != nt + 1) {
            n_ = n, cut_.resize(nt + 1), seconds_.assign(nt, 0.0);
            for (std::size_t k = 0; k <= nt; ++k) cut_[k] = n * k / nt;
        }  // the single's barrier: every thread reads the cuts after this
        return {cut_[t], cut_[t + 1]};
    }
    /// This thread's time on its block, inside the same parallel region.
    void record(double seconds) {
        seconds_[static_cast<std::size_t>(omp_get_thread_num())] = seconds;
    }
    /// block(n), then f(i0, i1) on it, timed and recorded, inside a parallel region. The clock starts after
    /// block(), whose barrier would otherwise count a thread's wait for the others as its work.
    template <class F>
    void timed(std::size_t n, F&& f) {
        const auto [i0, i1] = block(n);
        const double t0 = omp_get_wtime();
        f(i0, i1);
        record(omp_get_wtime() - t0);
    }
    /// After the region: the next cuts give each thread the particles it would have done in the mean time,
    /// at its block's measured rate, half-way from the present cuts (a damped step, since the cost is not
    /// even within a block and the clock is noisy).
    void rebalance() {
        const std::size_t nt = seconds_.size();
        if (nt < 2) return;
        double total = 0.0;
        for (double s : seconds_) total += s;
        if (!(total > 0.0)) return;
        const double mean = total / static_cast<double>(nt);
        std::vector<double> want(nt);
        double sum = 0.0;
        for (std::size_t t = 0; t < nt; ++t) {
            const double size = static_cast<double>(cut_[t + 1] - cut_[t]);
            // Particles a second; an empty block takes the mean rate, and no block falls below a
            // twentieth of an equal share, so that every thread's rate stays measured.
            const double rate = size > 0.0 ? size / std::max(seconds_[t], 1e-3 * mean) : n_ / total;
            want[t] = std::max(0.5 * size + 0.5 * rate * mean, 0.05 * static_cast<double>(n_) / nt);
            sum += want[t];
        }
        double at = 0.0;
        for (std::size_t t = 1; t < nt; ++t) {
            at += want[t - 1];
            cut_[t] =
                std::clamp(static_cast<std::size_t>(static_cast<double>(n_) * at / sum), cut_[t - 1], n_);
        }
    }

private:
    std::size_t n_ = 0;
    std::vector<std::size_t> cut_;
    std::vector<double> seconds_;
};

}  // namespace fragsph
