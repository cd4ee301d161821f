/** @file
 *  @brief Executing study runs: each run is a child `fragsph run <dir>/deck.toml --out <dir>` process (it
 *  dies with the study: PR_SET_PDEATHSIG), so a crash or a non-finite run is recorded in its directory and
 *  the study goes on. A local pool keeps `jobs` children running; under MPI, rank 0 hands runs out one at a
 *  time to the other ranks (dynamic load balance, any number of ranks). */
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "study/result_store.hpp"

namespace fragsph {

struct PendingRun {
    std::string key;  ///< run directory name in the store (deck.toml already written there)
};

/// Called after each run with (finished so far, total, key, exit code).
using RunDone = std::function<void(std::size_t, std::size_t, const std::string&, int)>;

/// Runs every pending run with up to `jobs` concurrent children; returns the number that failed.
std::size_t run_local(const ResultStore& store, const std::vector<PendingRun>& runs, int jobs,
                      const RunDone& done);

/// Runs one child in the foreground; returns its exit code and fills stderr_tail with its last lines.
int run_child(const std::string& dir, std::string& stderr_tail);

/// True when started by mpirun with more than one rank (and fragsph was built with MPI).
bool mpi_active();
int mpi_rank();
/// Rank 0: hands the runs out to ranks 1..size-1 and waits for all; returns the number that failed.
std::size_t run_mpi(const ResultStore& store, const std::vector<PendingRun>& runs, const RunDone& done);
/// Ranks > 0: serve runs until rank 0 says stop.
void mpi_worker();
/// Rank 0 tells the workers to stop; all ranks finalise.
void mpi_shutdown();
void mpi_init(int* argc, char*** argv);

}  // namespace fragsph
