#include "poecal/image/large_allocation.hpp"

#include <sys/mman.h>

#include <cstdlib>
#include <mutex>
#include <utility>
#include <vector>

namespace poecal::image {

namespace {

std::size_t rounded(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }

/// Freed blocks, kept for the next allocation of their size: a renderer's
/// frames allocate images and point lists of the same sizes over and over,
/// and the kernel zeroes a fresh block's huge pages on their first touch.
class KeptBlocks {
 public:
  void* take(std::size_t size) {
    const std::lock_guard lock(mutex_);
    for (auto b = blocks_.begin(); b != blocks_.end(); ++b)
      if (b->second == size) {
        void* p = b->first;
        bytes_ -= size;
        blocks_.erase(b);
        return p;
      }
    return nullptr;
  }
  /// False when keeping it would pass kKeptBytes.
  bool keep(void* p, std::size_t size) {
    const std::lock_guard lock(mutex_);
    if (bytes_ + size > kKeptBytes) return false;
    blocks_.emplace_back(p, size);
    bytes_ += size;
    return true;
  }

 private:
  static constexpr std::size_t kKeptBytes = std::size_t{64} << 20;
  std::mutex mutex_;
  std::vector<std::pair<void*, std::size_t>> blocks_;
  std::size_t bytes_ = 0;
};

KeptBlocks& kept() {
  static auto* const blocks = new KeptBlocks;  // never destroyed: images may outlive other statics
  return *blocks;
}

}  // namespace

void* allocate_large(std::size_t bytes) {
  const std::size_t size = rounded(bytes);
  if (void* p = kept().take(size)) return p;
  void* p = std::aligned_alloc(kHugePage, size);
  if (!p) throw std::bad_alloc();
  madvise(p, size, MADV_HUGEPAGE);
  return p;
}

void free_large(void* p, std::size_t bytes) noexcept {
  if (!p) return;
  try {
    if (kept().keep(p, rounded(bytes))) return;
  } catch (...) {  // the list could not grow: freed instead
  }
  std::free(p);
}

}  // namespace poecal::image
