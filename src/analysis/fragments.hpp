/** @file
 *  @brief Fragments as friends-of-friends clusters: connected components of the graph
 *  "|r_i - r_j| < d_link" over the real particles, and the census numbers of the paper (eq. 2). */
#pragma once

#include <cstdint>
#include <vector>

#include "core/particles.hpp"

namespace fragsph {

struct Fragment {
    double mass = 0.0;  ///< [kg]
    std::size_t particles = 0;
    Vec3 com = Vec3::Zero();       ///< centre of mass [m]
    Vec3 velocity = Vec3::Zero();  ///< centre-of-mass velocity [m/s]
    std::uint32_t first = 0;       ///< lowest particle index in the fragment (stable identity)
};

struct FragmentCatalog {
    std::vector<Fragment> fragments;   ///< sorted by mass descending, ties by first particle
    std::vector<std::uint32_t> label;  ///< fragment id (index into fragments) of each real particle
    double total_mass = 0.0;           ///< [kg]
};

/// Clusters the real particles of P with link length d_link [m]. Serial and deterministic.
FragmentCatalog find_fragments(const Particles& P, double d_link);
/// The same for the first n points of positions pos, velocities vel and masses.
FragmentCatalog find_fragments(const VecField& pos, const VecField& vel, const Field& mass, std::size_t n,
                               double d_link);

/// Census numbers of a catalog.
struct Census {
    std::size_t n_fragments = 0;
    double largest_fraction = 0.0;  ///< m_max / m_tot
    double m2_over_m1 = 0.0;        ///< (M2/M1)/m_tot with the largest fragment excluded (0 if one fragment)
    std::size_t largest_particles = 0;
};

/// Census of a list of fragment masses [kg] with total m_tot [kg]: M_k = sum m^k - m_max^k.
Census census_of(const std::vector<double>& masses, double m_tot);
Census census_of(const FragmentCatalog& cat);

}  // namespace fragsph
