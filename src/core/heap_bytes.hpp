/** @file
 *  @brief Heap bytes in use by containers, for the memory account of a run (summary.json). */
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace fragsph {

/// Bytes of a vector in use: its size, not its capacity, since pages reserved but never touched are not
/// resident (the process peak RSS in summary.json counts what was touched).
template <class T, class A>
std::size_t heap_bytes(const std::vector<T, A>& v) {
    return v.size() * sizeof(T);
}

/// The same for a vector of vectors (per-thread buffers): the outer array and every inner one.
template <class T, class A, class B>
std::size_t heap_bytes(const std::vector<std::vector<T, A>, B>& vv) {
    std::size_t n = vv.size() * sizeof(std::vector<T, A>);
    for (const auto& v : vv) n += heap_bytes(v);
    return n;
}

/// The same for the fixed set of component arrays of a tensor field.
template <class T, class A, std::size_t K>
std::size_t heap_bytes(const std::array<std::vector<T, A>, K>& c) {
    std::size_t n = 0;
    for (const auto& v : c) n += heap_bytes(v);
    return n;
}

/// The sum over several containers.
template <class First, class... Rest>
requires(sizeof...(Rest) > 0) std::size_t heap_bytes(const First& first, const Rest&... rest) {
    return heap_bytes(first) + heap_bytes(rest...);
}

/// Sizes a scratch vector, whose contents are rewritten before they are read, to n elements. When it must
/// grow it frees the old buffer first and reserves an eighth more: a plain resize doubles the capacity and
/// holds the old and the new buffer at once while it copies contents nobody needs, which set the peak
/// memory of a run whose lists lengthen during the impact.
template <class V>
void size_scratch(V& v, std::size_t n) {
    if (v.capacity() < n) {
        V().swap(v);
        v.reserve(n + n / 8);
    }
    v.resize(n);
}

}  // namespace fragsph
