/** @file
 *  @brief An allocator that places each large array at its own offset within a 4 KiB page. */
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

namespace fragsph {

/// The offset within a page, in cache lines, of the next large allocation: successive arrays take
/// successive lines, so a loop over ~50 arrays at one index touches ~50 different L1 sets.
inline std::size_t next_stagger_line() {
    static std::atomic<std::size_t> counter{0};
    return counter.fetch_add(1, std::memory_order_relaxed) % 64;
}

/// Why: glibc serves every array of 128 KiB or more from its own mmap, at the same offset (16 bytes) in
/// its first page, so element i of every per-particle array has the same address bits 0-11. A loop that
/// streams ~40 of them (the constitutive update, the predictor and corrector) then maps them all to one
/// L1 set (eight ways) and has its loads wait on stores to other arrays through 4 KiB aliasing: at N =
/// 17269 the constitutive update took 1.9x as long as with the arrays from the heap (docs/performance.md,
/// "Where the memory goes"). Arrays of a page or more start here at cache line k of a page, k counting up
/// from allocation to allocation; smaller ones are left to operator new. The data and its arithmetic are
/// untouched: only addresses move.
template <class T>
struct StaggeredAllocator {
    static_assert(alignof(T) <= 64, "the data starts on a cache line");
    using value_type = T;
    static constexpr std::size_t kPage = 4096, kLine = 64, kHeader = sizeof(void*);

    StaggeredAllocator() noexcept = default;
    template <class U>
    StaggeredAllocator(const StaggeredAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        if (n > max_size()) throw std::bad_array_new_length();
        const std::size_t bytes = n * sizeof(T);
        if (bytes < kPage) return static_cast<T*>(::operator new(bytes));
        // Room for the header and for any offset within a page; the raw pointer sits just before the data.
        void* raw = std::malloc(bytes + kPage + kHeader + alignof(std::max_align_t));
        if (!raw) throw std::bad_alloc();
        const std::uintptr_t lo = reinterpret_cast<std::uintptr_t>(raw) + kHeader;
        const std::uintptr_t want = next_stagger_line() * kLine;
        const std::uintptr_t p = lo + ((want - lo) % kPage);
        reinterpret_cast<void**>(p)[-1] = raw;
        return reinterpret_cast<T*>(p);
    }
    void deallocate(T* p, std::size_t n) noexcept {
        if (n * sizeof(T) < kPage) {
            ::operator delete(p);
            return;
        }
        std::free(reinterpret_cast<void**>(p)[-1]);
    }
    static constexpr std::size_t max_size() noexcept { return (PTRDIFF_MAX - 2 * kPage) / sizeof(T); }

    template <class U>
    bool operator==(const StaggeredAllocator<U>&) const noexcept {
        return true;
    }
};

/// A std::vector whose storage is staggered as above.
template <class T>
using StaggeredVector = std::vector<T, StaggeredAllocator<T>>;

}  // namespace fragsph
