#include "poecal/image/large_allocation.hpp"

#include <sys/mman.h>

#include <cstdlib>

namespace poecal::image {

void* allocate_large(std::size_t bytes) {
  const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* p = std::aligned_alloc(kHugePage, rounded);
  if (!p) throw std::bad_alloc();
  madvise(p, rounded, MADV_HUGEPAGE);
  return p;
}

void free_large(void* p) noexcept { std::free(p); }

}  // namespace poecal::image
