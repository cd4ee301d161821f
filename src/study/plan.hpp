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
#include <numbers>
#include <string>
#include <vector>

#include "io/study_config.hpp"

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

/// The lattice rotation of member j [rad] in [0, max_rotation) (a quarter turn by default): an independent
/// draw, or with golden sampling frac(u0 + j/phi) of the range, u0 the draw of member 0.
double member_rotation(std::uint64_t seed, int member, double max_rotation = 0.5 * std::numbers::pi,
                       StudyConfig::RotationSampling sampling = StudyConfig::RotationSampling::random);

/// All runs of one series at velocity v.
std::vector<RunSpec> plan_runs(const StudyConfig& sc, const Series& s, std::size_t series_index, double v);

/// One velocity of a series as the refinement sees it: ensemble means over its finished members.
struct SeriesPoint {
    double v = 0.0;        ///< impact velocity [m/s]
    double mavr = 0.0;     ///< <M2/M1>/m_tot, largest fragment excluded
    double largest = 1.0;  ///< mean mass fraction of the largest fragment
};

/// Where and how far the refinement may go.
struct RefineLimits {
    double refine_to = 0.0;  ///< stop halving an interval at this spacing [m/s]; 0: no refinement
    double v_min = 0.0;      ///< no velocity below this [m/s] (the coarse range widened by two steps)
    double v_max = 0.0;      ///< no velocity above this [m/s]
};

/// Velocities to add to a series given its points sorted by v; empty when refined enough.
/// - The midpoints on both sides of the M_avr maximum while the spacing there exceeds refine_to.
/// - A maximum at an end of the range is not bracketed: one step beyond it (the spacing of the end
///   interval), within [v_min, v_max].
/// - The midpoints of the first interval over which the mean largest fragment falls below half the mass
///   and of the interval above it, while wider than refine_to. The sharp maximum that marks V_c sits where
///   the dominant fragment breaks up (paper §3.2), and it can be narrower than the coarse grid (30 m/s at N =
///   8385, against an 80 m/s grid), so a grid that steps over it sees only the broad hump above V_c.
std::vector<double> refinement(const std::vector<SeriesPoint>& pts, const RefineLimits& lim);

/// 64-bit FNV-1a hash as 16 hex digits.
std::string hash_hex(const std::string& text);

}  // namespace fragsph
