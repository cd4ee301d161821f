/** @file
 *  @brief Per-particle constitutive update between the two passes: pressure from the EOS, failure
 *  limits, full stress, sound speed, and the rates drho/dt (continuity), dS/dt (Jaumann, Hooke) and the
 *  stress power sigma : L / rho of de/dt. */
#pragma once

#include "core/balanced_blocks.hpp"
#include "core/particles.hpp"
#include "physics/material.hpp"
#include "physics/pass_types.hpp"

namespace fragsph {

/// Fills p, cs, drho, dS and de (stress power only) of the real particles from rho, e, S, failed, corr and
/// L, and begins their pass-2 records in `records` (after pass 1, which sized them) with T: sigma C for
/// the volume form of the momentum equation (sigma where corr is not stored: Particles::keeps_corr),
/// sigma / rho^2 for the density form (SphParams::density_form).
/// With blocks, each thread takes the block of reals they give it (their cut points follow the threads'
/// times: the compressed impact zone's EOS costs more than the rest), else an equal share; the same bits.
void constitutive_pass(Particles& P, const Material& mat, bool density_form, PassRecords& records,
                       BalancedBlocks* blocks = nullptr);

/// Begins particle i's pass-2 record in `records` with its T (row-major, as ForceNode::T).
void put_stress(PassRecords& records, std::size_t i, const Mat3& T);

/// Pressure [Pa] of a particle by the material's EOS, clamped at zero for a failed particle.
double particle_pressure(const Material& mat, double rho, double e, bool failed);

}  // namespace fragsph
