// CacheAligned: a std::vector allocator that starts storage on a 128-byte boundary, so 16
// floats of a tree node are one cache line, and a sum-tree node's two lines (running sums,
// totals) are a pair the memory system fetches together.
#pragma once

#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

namespace vn::per {

template <class T>
struct CacheAligned {
  using value_type = T;
  static constexpr std::align_val_t kLine{128};

  CacheAligned() = default;
  template <class U>
  CacheAligned(const CacheAligned<U>&) {}

  T* allocate(std::size_t n) {
    T* p = static_cast<T*>(::operator new(n * sizeof(T), kLine));
    // A tree of 2^20 leaves spans megabytes read at random: 2 MiB pages keep its reads from
    // missing the TLB. A hint only; without huge pages it works the same, more slowly.
    constexpr std::uintptr_t kPage = 4096;
    if (n * sizeof(T) >= (std::size_t{2} << 20)) {
      const auto start = (reinterpret_cast<std::uintptr_t>(p) + kPage - 1) & ~(kPage - 1);
      const auto end = (reinterpret_cast<std::uintptr_t>(p) + n * sizeof(T)) & ~(kPage - 1);
      madvise(reinterpret_cast<void*>(start), end - start, MADV_HUGEPAGE);
    }
    return p;
  }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kLine); }
  friend bool operator==(const CacheAligned&, const CacheAligned&) { return true; }
};

template <class T>
using AlignedVector = std::vector<T, CacheAligned<T>>;

}  // namespace vn::per
