/** @file
 *  @brief An allocator that starts every array on a cache line, for the per-particle fields. */
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace fragsph {

/// Cache-line size of the x86-64 and AArch64 machines the code targets [bytes].
inline constexpr std::size_t kCacheLine = 64;

/// std::allocator with 64-byte alignment. The threads of a `schedule(static, 256)` loop own whole
/// cache lines only if each array starts on one; with malloc's 16-byte alignment every chunk boundary
/// falls inside a line that two threads write (false sharing in the integrate phase).
template <class T>
struct CacheAlignedAllocator {
    using value_type = T;
    CacheAlignedAllocator() noexcept = default;
    template <class U>
    CacheAlignedAllocator(const CacheAlignedAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) {
        return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{kCacheLine}));
    }
    void deallocate(T* p, std::size_t) noexcept { ::operator delete (p, std::align_val_t{kCacheLine}); }
    template <class U>
    bool operator==(const CacheAlignedAllocator<U>&) const noexcept {
        return true;
    }
};

/// One per-particle array of reals.
using Field = std::vector<double, CacheAlignedAllocator<double>>;

}  // namespace fragsph
