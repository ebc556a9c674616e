// An allocator for the very large arrays of the pipeline (the feature
// tree's per-cell facts and edge pool, the classifier's per-cell arrays,
// the band program's per-node arrays; its state tables until they became a
// ring of rows): on Linux it asks for transparent huge pages, so that
// filling a fresh array of hundreds of megabytes faults in 2 MiB pages
// instead of 4 KiB ones (on the disk5000 benchmark the page faults of the
// band tables cost more than the program's arithmetic on some rings).
// Smaller arrays, and other systems, get plain operator new.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace nicemesh::util {

template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  HugePageAllocator(const HugePageAllocator<U>&) noexcept {}  // NOLINT: rebinding is implicit

  static constexpr std::size_t kHuge = std::size_t{2} << 20;  // 2 MiB
  // Arrays from this size on are aligned to huge pages and advised to use
  // them (rounded up to whole huge pages: at most one huge page unused).
  static constexpr std::size_t kFrom = kHuge;

  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    const std::size_t bytes = n * sizeof(T);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (bytes >= kFrom) {
      const std::size_t rounded = (bytes + kHuge - 1) / kHuge * kHuge;
      void* p = std::aligned_alloc(kHuge, rounded);
      if (p == nullptr) throw std::bad_alloc();
      madvise(p, rounded, MADV_HUGEPAGE);  // advice only: no huge pages is no error
      return static_cast<T*>(p);
    }
#endif
    return static_cast<T*>(::operator new(bytes));
  }
  void deallocate(T* p, std::size_t n) noexcept {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if (n * sizeof(T) >= kFrom) {
      std::free(p);
      return;
    }
#endif
    ::operator delete(p);
  }
  template <class U>
  friend bool operator==(const HugePageAllocator&, const HugePageAllocator<U>&) noexcept {
    return true;
  }
};

// A std::vector whose storage comes from HugePageAllocator.
template <class T>
using HugePageVector = std::vector<T, HugePageAllocator<T>>;

}  // namespace nicemesh::util
