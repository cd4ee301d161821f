/** @file
 *  @brief A study as plain values: a base run deck plus the axes (sizes, strain-rate regimes,
 *  velocities with optional refinement), the ensemble size, the seed and the analysis link lengths. */
#pragma once

#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

namespace fragsph {

struct StudyConfig {
    std::string source;             ///< the study deck's path (for messages)
    std::string base_deck_text;     ///< run deck every run starts from
    std::string base_origin;        ///< where it came from
    bool base_is_default = false;   ///< no study.base: the base is the embedded default deck
    std::vector<std::string> sets;  ///< [set] overrides applied to every run ("key=value")
    std::string out_dir = "out/study";
    std::vector<double> diameters;  ///< [m] (sizes at the base lattice)
    std::vector<double> target_N;   ///< alternatively: particle counts; the diameter is chosen to match
    std::vector<double> eps0;       ///< strain-rate regimes [1/s]
    std::vector<std::string> regime_names;  ///< e.g. "high" (eps0 = 1/s), "low" (eps0 = 1e6/s)
    std::vector<double> velocities;         ///< [m/s] explicit list or the coarse grid
    double refine_to = 0.0;                 ///< [m/s] refine around each M_avr peak to this spacing (0: off)
    int members = 12;
    std::uint64_t seed = 1;
    /// [rad] members' lattice rotations about z are drawn from [0, max_rotation): the cubic lattice's
    /// whole quarter turn by default, or small perturbations of one orientation
    double max_rotation = 0.5 * std::numbers::pi;
    /// How the rotations fill [0, max_rotation): independent draws (the default, which keeps the run keys
    /// of existing stores), or the golden-ratio sequence from the seed's first draw, whose first M members
    /// leave no gap wider than 2/M of the range for any M (so a small ensemble samples every angle).
    enum class RotationSampling { random, golden } rotation_sampling = RotationSampling::random;
    std::vector<double> links{1.5};  ///< link lengths in lattice periods; the first is the run's own
    int threads = 1;                 ///< OpenMP threads per run
    int bootstrap = 1000;
};

}  // namespace fragsph
