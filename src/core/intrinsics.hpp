/** @file
 *  @brief <immintrin.h> for the hand-vectorised code paths (core/cell_grid_avx2.cpp,
 * core/cell_grid_avx512.cpp, physics/gather_avx512.hpp). GCC 12 warns (-Wmaybe-uninitialized) inside its own
 * AVX-512 headers once their shuffles are inlined (GCC bug 105593, fixed in GCC 13); the warning is silenced
 * for those headers only. */
#pragma once

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
