/** @file
 *  @brief Ensemble statistics of the paper (eqs. 2 and 5): M_avr/m_tot = <M2/M1> over the members of one
 *  (size, regime, V), the cumulative distribution N_avr(m/m_tot), and the critical velocity V_c = position
 *  of the maximum of M_avr(V), each with a bootstrap over the ensemble members. */
#pragma once

#include <cstdint>
#include <vector>

namespace fragsph {

/// One impact's result as the statistics need it.
struct MemberResult {
    double m2_over_m1 = 0.0;             ///< (M2/M1)/m_tot, largest fragment excluded
    std::vector<double> mass_fractions;  ///< m/m_tot of every fragment
    double largest_fraction = 0.0;       ///< m_max/m_tot (filled by ResultStore::load)
};

/// A mean with its bootstrap spread.
struct Estimate {
    double value = 0.0;         ///< the estimate from all members
    double err = 0.0;           ///< bootstrap standard deviation
    double lo = 0.0, hi = 0.0;  ///< 2.5 % and 97.5 % bootstrap percentiles
};

/// Bootstrap settings: resamples and seed (the same seed gives the same intervals).
struct Bootstrap {
    int resamples = 1000;
    std::uint64_t seed = 12345;
};

/// M_avr/m_tot = mean of the members' M2/M1 with its bootstrap over members.
Estimate mean_m2_over_m1(const std::vector<MemberResult>& members, const Bootstrap& bs);

/// N_avr at each x in grid: the ensemble mean number of fragments with m/m_tot >= x (all fragments).
std::vector<double> cumulative_distribution(const std::vector<MemberResult>& members,
                                            const std::vector<double>& grid);

/// Index of the largest value (first on ties).
std::size_t argmax(const std::vector<double>& y);

/// Index of the "hump": the largest M_avr above the first local minimum after the peak at i_peak, or
/// y.size() if the curve only falls after the peak.
std::size_t hump_index(const std::vector<double>& y, std::size_t i_peak);

/// V_c from the ensembles at velocities v (ascending) [m/s]: the position of the largest M_avr. The
/// bootstrap resamples the members of every velocity independently and takes the argmax each time.
Estimate critical_velocity(const std::vector<double>& v, const std::vector<std::vector<MemberResult>>& ens,
                           const Bootstrap& bs);

}  // namespace fragsph
