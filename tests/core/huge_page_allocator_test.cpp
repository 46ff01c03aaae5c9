#include "core/huge_page_allocator.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <new>
#include <numeric>
#include <vector>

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

/// A reserve gives the room asked for and never shrinks one already made.
TEST(HugePageAllocator, ReserveWhatFitsOnlyGrows) {
  BulkVector<double> v;
  reserve_what_fits(v, 1000);
  EXPECT_GE(v.capacity(), 1000u);
  const std::size_t before = v.capacity();
  reserve_what_fits(v, 10);
  EXPECT_EQ(v.capacity(), before);
}

/// An allocator that refuses more than `limit` elements, as a kernel under strict overcommit
/// refuses address space (a sanitizer's allocator would abort on a real refusal instead).
template <class T>
struct RefusingAllocator {
  using value_type = T;
  static constexpr std::size_t limit = 300;
  RefusingAllocator() = default;
  template <class U>
  explicit RefusingAllocator(const RefusingAllocator<U>&) {}
  T* allocate(std::size_t n) {
    if (n > limit) throw std::bad_alloc();
    return std::allocator<T>().allocate(n);
  }
  void deallocate(T* p, std::size_t n) { std::allocator<T>().deallocate(p, n); }
  template <class U>
  bool operator==(const RefusingAllocator<U>&) const {
    return true;
  }
};

TEST(HugePageAllocator, ReserveWhatFitsHalvesARefusedReserve) {
  std::vector<double, RefusingAllocator<double>> v;
  reserve_what_fits(v, 1000);  // 1000 and 500 refused, 250 given
  EXPECT_EQ(v.capacity(), 250u);
  reserve_what_fits(v, 100000);  // every halving above 250 refused: the reserve stays
  EXPECT_EQ(v.capacity(), 250u);
}

}  // namespace
}  // namespace cdf
