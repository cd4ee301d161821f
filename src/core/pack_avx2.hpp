/** @file
 *  @brief Packing the kept lanes of a 4-lane group to the front at the AVX2 level, which has no compress:
 *  a permutation from a 16-entry table indexed by the keep mask. Shared by the neighbour build's candidate
 *  scan (core/cell_grid_avx2.cpp) and pass 1's first stage (physics/gather_avx2.hpp); the 8-lane table
 *  packs pass 2's neighbour indices from pass 1's keep bits. */
#pragma once

#include <array>
#include <bit>
#include <cstdint>

#include "core/isa.hpp"

#if FRAGSPH_ISA_LEVELS
#include "core/intrinsics.hpp"

namespace fragsph::avx2 {

/// For each 4-bit keep mask, the 32-bit lane order that packs the kept doubles (pairs of 32-bit lanes) to
/// the front, and the order for the kept 32-bit indices.
struct PackTables {
    std::array<std::array<int, 8>, 16> doubles{};
    std::array<std::array<int, 4>, 16> words{};
};
constexpr PackTables pack_tables() {
    PackTables t;
    for (int mask = 0; mask < 16; ++mask) {
        int k = 0;
        for (int l = 0; l < 4; ++l)
            if (mask >> l & 1)
                t.doubles[mask][2 * k] = 2 * l, t.doubles[mask][2 * k + 1] = 2 * l + 1,
                                    t.words[mask][k++] = l;
    }
    return t;
}
inline constexpr PackTables kPack = pack_tables();

/// For each 8-bit keep mask, the lane order that packs the kept 32-bit indices of an 8-lane group to the
/// front (bytes, widened on load: 2 KiB).
constexpr std::array<std::array<std::uint8_t, 8>, 256> pack8_table() {
    std::array<std::array<std::uint8_t, 8>, 256> t{};
    for (int mask = 0; mask < 256; ++mask) {
        int k = 0;
        for (int l = 0; l < 8; ++l)
            if (mask >> l & 1) t[mask][k++] = static_cast<std::uint8_t>(l);
    }
    return t;
}
inline constexpr std::array<std::array<std::uint8_t, 8>, 256> kPack8 = pack8_table();

/// The permutation that packs the kept doubles of a group (keep mask) to the front, for put_kept.
[[gnu::target("arch=x86-64-v3")]] inline __m256i double_order(int keep) {
    return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(kPack.doubles[keep].data()));
}

/// The lanes of v permuted by order (double_order: the kept ones to the front), stored at dst (four doubles
/// are written).
[[gnu::target("arch=x86-64-v3")]] inline void put_kept(double* dst, __m256i order, __m256d v) {
    _mm256_storeu_pd(dst, _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(v), order)));
}

/// The kept indices of j packed to the front, stored at dst (four are written); returns how many were kept.
[[gnu::target("arch=x86-64-v3")]] inline std::uint32_t put_kept(std::uint32_t* dst, int keep, __m128i j) {
    const __m128i order = _mm_loadu_si128(reinterpret_cast<const __m128i*>(kPack.words[keep].data()));
    _mm_storeu_si128(reinterpret_cast<__m128i*>(dst),
                     _mm_castps_si128(_mm_permutevar_ps(_mm_castsi128_ps(j), order)));
    return static_cast<std::uint32_t>(std::popcount(static_cast<unsigned>(keep)));
}

/// The kept indices of the 8-lane group j (keep mask) packed to the front, stored at dst (eight are
/// written); returns how many were kept.
[[gnu::target("arch=x86-64-v3")]] inline std::uint32_t put_kept8(std::uint32_t* dst, unsigned keep,
                                                                 __m256i j) {
    const __m256i order =
        _mm256_cvtepu8_epi32(_mm_loadl_epi64(reinterpret_cast<const __m128i*>(kPack8[keep].data())));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst), _mm256_permutevar8x32_epi32(j, order));
    return static_cast<std::uint32_t>(std::popcount(keep));
}

}  // namespace fragsph::avx2
#endif
