/** @file
 *  @brief Turns a resolved deck into a RunConfig: material from the preset and overrides, body, planes,
 *  SPH parameters, stop times ("auto" resolved and written back into the deck), cross-key checks. */
#pragma once

#include "io/deck.hpp"
#include "solver/run_config.hpp"

namespace fragsph {

/// Builds the run configuration; throws DeckError (via deck.fail) on inconsistent values. Derived values
/// ("auto" times, "random" rotation, G from poisson) are put back into the deck so resolved.toml holds them.
RunConfig build_run_config(Deck& deck);

/// Parses a plane "<axis> = <position>" (position with a unit or SI number).
SymmetryPlane parse_plane(const std::string& text);

/// Checks the body against the planes: no plane cuts the body, no particle is within the kernel support of
/// two planes on one axis. Throws DeckError naming boundary.planes.
void check_planes_against_body(const Deck& deck, const RunConfig& cfg, const Particles& P);

}  // namespace fragsph
