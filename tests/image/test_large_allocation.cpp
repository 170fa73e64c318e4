// Frame-sized buffers: whole huge pages, aligned to one, kept when freed for
// the next of their size; small ones stay ordinary allocations.
#include "poecal/image/image.hpp"
#include "poecal/image/large_allocation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace poecal::image {
namespace {

bool huge_page_aligned(const void* p) { return reinterpret_cast<std::uintptr_t>(p) % kHugePage == 0; }

TEST(LargeAllocation, IsAlignedToAHugePageAndWritableToItsLastByte) {
  for (const std::size_t bytes : {std::size_t{1}, kHugePage - 1, kHugePage, kHugePage + 1, 5 * kHugePage / 2}) {
    auto* p = static_cast<unsigned char*>(allocate_large(bytes));
    ASSERT_NE(p, nullptr);
    EXPECT_TRUE(huge_page_aligned(p)) << bytes;
    p[0] = 1;
    p[bytes - 1] = 2;
    free_large(p, bytes);
  }
  free_large(nullptr, 0);
}

TEST(LargeAllocation, AFreedBlockIsTheNextOfItsSize) {
  // a size no other test allocates, so that no block of it is kept already
  const std::size_t bytes = 7 * kHugePage + 3;
  void* first = allocate_large(bytes);
  free_large(first, bytes);
  void* again = allocate_large(bytes - 2);  // the same whole huge pages
  EXPECT_EQ(again, first);
  void* other = allocate_large(bytes);  // the kept one is taken: a new block
  EXPECT_NE(other, again);
  free_large(other, bytes);
  free_large(again, bytes);
}

TEST(LargeAllocation, AFrameSizedImageIsLargeAndASmallOneIsNot) {
  const Image frame(800, 600);  // 1.9 MB: above kLargeAllocation
  EXPECT_GE(frame.pixels.size() * 4, kLargeAllocation);
  EXPECT_TRUE(huge_page_aligned(frame.pixels.data()));
  const Image icon(16, 16);
  EXPECT_LT(icon.pixels.size() * 4, kLargeAllocation);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(icon.pixels.data()) % alignof(std::uint32_t), 0u);
}

TEST(LargeAllocation, VectorsGrowAcrossTheThresholdKeepingTheirValues) {
  std::vector<std::uint32_t, LargeAllocator<std::uint32_t>> v;
  const std::size_t n = 3 * kLargeAllocation / sizeof(std::uint32_t);
  for (std::size_t i = 0; i < n; ++i) v.push_back(static_cast<std::uint32_t>(i));
  std::vector<std::uint32_t> expected(n);
  std::iota(expected.begin(), expected.end(), 0u);
  EXPECT_TRUE(std::equal(v.begin(), v.end(), expected.begin(), expected.end()));
  EXPECT_TRUE(huge_page_aligned(v.data()));
  v.resize(10);
  v.shrink_to_fit();  // back below the threshold: an ordinary allocation freed as one
  EXPECT_EQ(v.back(), 9u);
}

}  // namespace
}  // namespace poecal::image
