#include "core/huge_page_allocator.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>

namespace cdf {
namespace {

/// Large arrays are whole huge pages, aligned to one, and keep what was written through growth.
TEST(HugePageAllocator, LargeArraysAreHugePageAlignedAndGrowIntact) {
  BulkVector<std::uint32_t> v(HugePageAllocator<std::uint32_t>::huge_page);
  std::iota(v.begin(), v.end(), 0u);
  EXPECT_EQ(
      reinterpret_cast<std::uintptr_t>(v.data()) % HugePageAllocator<std::uint32_t>::huge_page, 0u);
  v.resize(3 * v.size());
  for (std::uint32_t i = 0; i < HugePageAllocator<std::uint32_t>::huge_page; ++i)
    ASSERT_EQ(v[i], i);
}

/// A reserve gives the room asked for and never shrinks one already made. (Refusals by the
/// kernel are not provoked here: a sanitizer's allocator aborts on them rather than throwing.)
TEST(HugePageAllocator, ReserveWhatFitsOnlyGrows) {
  BulkVector<double> v;
  reserve_what_fits(v, 1000);
  EXPECT_GE(v.capacity(), 1000u);
  const std::size_t before = v.capacity();
  reserve_what_fits(v, 10);
  EXPECT_EQ(v.capacity(), before);
}

}  // namespace
}  // namespace cdf
