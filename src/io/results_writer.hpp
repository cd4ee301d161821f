/** @file
 *  @brief Run results as files: census.csv (history), fragments.csv (final catalog), summary.json. */
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "solver/run_loop.hpp"

namespace fragsph {

/// census.csv: t [s], n_fragments, largest_fraction, m2_over_m1 (largest excluded, / m_tot).
std::string census_csv(const std::vector<CensusRow>& history);

/// fragments.csv: id, mass [kg], particles, x, y, z [m], vx, vy, vz [m/s]; ids by descending size.
std::string fragments_csv(const FragmentCatalog& cat);

/// summary.json of a run (see README for the keys).
nlohmann::json summary_json(const RunResult& r, const RunConfig& cfg);

/// Writes census.csv, fragments.csv, final_state.bin (if asked) and, last, summary.json into dir, each
/// atomically.
void write_results(const std::string& dir, const RunResult& r, const RunConfig& cfg);

}  // namespace fragsph
