/** @file
 *  @brief The contiguous block of [0, n) that the calling OpenMP thread owns, for loops that give each
 *  thread one block (per-thread scratch, or per-thread output copied into place). The split does not
 *  change any result: every particle in these loops is computed on its own. */
#pragma once

#include <omp.h>

#include <cstddef>
#include <utility>

namespace fragsph {

/// [i0, i1) of this thread within a parallel region ([0, n) outside one).
inline std::pair<std::size_t, std::size_t> thread_block(std::size_t n) {
    const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
    return {n * t / nt, n * (t + 1) / nt};
}

}  // namespace fragsph
