// Memory for frame-sized buffers (images, a render's layers and outlines):
// from 1 MiB on, aligned to and advised into 2 MiB huge pages. Otherwise a
// first touch costs a page fault per 4 KiB page, which on these virtual
// machines took longer than drawing into the memory (docs/performance.md).
#pragma once

#include <cstddef>
#include <new>

namespace poecal::image {

inline constexpr std::size_t kHugePage = std::size_t{2} << 20;
/// From this size on, LargeAllocator's allocations are large ones (an 800x600
/// image, 1.9 MB, is): their last huge page is at least half used.
inline constexpr std::size_t kLargeAllocation = kHugePage / 2;

/// `bytes` rounded up to whole huge pages, aligned to one and advised into
/// them (a hint: without huge pages, 4 KiB ones); throws std::bad_alloc.
void* allocate_large(std::size_t bytes);
/// What allocate_large(bytes) gave, kept for the next allocation of its size
/// (up to 64 MB of them); null does nothing.
void free_large(void* p, std::size_t bytes) noexcept;

/// A std::allocator whose allocations from kLargeAllocation bytes on are large ones.
template <class T>
struct LargeAllocator {
  using value_type = T;
  LargeAllocator() = default;
  template <class U>
  LargeAllocator(const LargeAllocator<U>&) noexcept {}  // converting, as std::allocator's

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kLargeAllocation) return static_cast<T*>(::operator new(bytes));
    return static_cast<T*>(allocate_large(bytes));
  }
  void deallocate(T* p, std::size_t n) noexcept {
    if (n * sizeof(T) < kLargeAllocation) ::operator delete(p);
    else free_large(p, n * sizeof(T));
  }
  template <class U>
  friend bool operator==(const LargeAllocator&, const LargeAllocator<U>&) noexcept {
    return true;
  }
};

}  // namespace poecal::image
