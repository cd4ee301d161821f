/** @file
 *  @brief Planning a study: its series (size x regime), the velocities of each series (coarse grid, then
 *  refinement around the M_avr peak), and one run per (series, velocity, member) with its own deck.
 *
 *  Member j of every series and velocity has the same lattice orientation: a rotation about z (an axis
 *  perpendicular to the impact axis) by an angle in [0, 90) deg drawn from (seed, j). A rotation about the
 *  impact axis would map the whole problem onto itself and give identical members. Sharing the
 *  orientation across velocities makes M_avr(V) a smooth curve of common random numbers. */
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "study/study_config.hpp"

namespace fragsph {

struct Series {
    std::size_t size_index = 0, regime_index = 0;
    double diameter = 0.0;  ///< [m]
    std::size_t N = 0;      ///< particles
    double eps0 = 0.0;      ///< [1/s]
    std::string label;      ///< "D6.35mm_high"
};

struct RunSpec {
    std::size_t series = 0;
    double velocity = 0.0;  ///< [m/s]
    int member = 0;
    double rotation = 0.0;  ///< [rad] about z
    std::vector<std::string>
        overrides;    ///< "key=value" on top of the base deck: the study's [set], then the run's
    std::string key;  ///< directory name: readable prefix + hash of deck_text
};

/// The series of a study (sizes x regimes); the lattice period comes from the base deck.
std::vector<Series> plan_series(const StudyConfig& sc, double lattice);

/// The lattice rotation of member j [rad].
double member_rotation(std::uint64_t seed, int member);

/// All runs of one series at velocity v.
std::vector<RunSpec> plan_runs(const StudyConfig& sc, const Series& s, std::size_t series_index, double v);

/// Velocities to add to a series given its current sorted velocities and M_avr values: midpoints on both
/// sides of the peak while the spacing there exceeds refine_to. Empty when refined enough.
std::vector<double> refinement(const std::vector<double>& v, const std::vector<double>& mavr,
                               double refine_to);

/// 64-bit FNV-1a hash as 16 hex digits.
std::string hash_hex(const std::string& text);

}  // namespace fragsph
