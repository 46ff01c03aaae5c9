#include "core/bulk_array.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <new>
#include <numeric>
#include <vector>

#include "core/huge_page_allocator.h"

namespace cdf {
namespace {

/// Large arrays are whole huge pages, aligned to one, and keep what was written through growth.
TEST(HugePageAllocator, LargeArraysAreHugePageAlignedAndGrowIntact) {
  BulkArray<std::uint32_t> v;
  v.resize(HugePageAllocator<std::uint32_t>::huge_page);
  std::iota(v.begin(), v.end(), 0u);
  EXPECT_EQ(
      reinterpret_cast<std::uintptr_t>(v.data()) % HugePageAllocator<std::uint32_t>::huge_page, 0u);
  v.resize(3 * v.size());
  for (std::uint32_t i = 0; i < HugePageAllocator<std::uint32_t>::huge_page; ++i)
    ASSERT_EQ(v[i], i);
}

/// A reserve gives the room asked for and never shrinks one already made.
TEST(HugePageAllocator, ReserveWhatFitsOnlyGrows) {
  BulkArray<double> v;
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
  BulkArray<double, RefusingAllocator<double>> v;
  reserve_what_fits(v, 1000);  // 1000 and 500 refused, 250 given
  EXPECT_EQ(v.capacity(), 250u);
  reserve_what_fits(v, 100000);  // every halving above 250 refused: the reserve stays
  EXPECT_EQ(v.capacity(), 250u);
}

/// Appends keep what was there through every reallocation; resizing value-initialises the new
/// elements; copies are deep and moves leave the source empty.
TEST(BulkArray, AppendsResizesCopiesAndMoves) {
  BulkArray<std::uint32_t, RefusingAllocator<std::uint32_t>> v;
  std::vector<std::uint32_t> expected;
  for (std::uint32_t run = 0; run < 20; ++run) {
    std::uint32_t* const first = v.extend(run % 7);
    for (std::uint32_t k = 0; k < run % 7; ++k) {
      first[k] = 100 * run + k;
      expected.push_back(100 * run + k);
    }
    v.push_back(run);
    expected.push_back(run);
  }
  ASSERT_EQ(v.size(), expected.size());
  EXPECT_TRUE(std::equal(v.begin(), v.end(), expected.begin()));
  EXPECT_LE(v.capacity(), RefusingAllocator<std::uint32_t>::limit);

  const std::size_t before = v.size();
  v.resize(before + 5);
  for (std::size_t i = before; i < v.size(); ++i) EXPECT_EQ(v[i], 0u);
  v.resize(3);
  EXPECT_EQ(v.size(), 3u);
  EXPECT_EQ(v[2], expected[2]);

  BulkArray<std::uint32_t, RefusingAllocator<std::uint32_t>> copy(v);
  copy[0] = 999;
  EXPECT_EQ(v[0], expected[0]);
  BulkArray<std::uint32_t, RefusingAllocator<std::uint32_t>> moved(std::move(v));
  EXPECT_EQ(moved.size(), 3u);
  EXPECT_EQ(moved[1], expected[1]);
  EXPECT_EQ(v.size(), 0u);  // NOLINT(bugprone-use-after-move): moved-from is empty
  v = copy;
  EXPECT_EQ(v[0], 999u);
}

/// A refused reallocation leaves the array as it was.
TEST(BulkArray, ARefusedGrowthLeavesTheArrayIntact) {
  BulkArray<double, RefusingAllocator<double>> v;
  v.resize(200);
  v[199] = 1.5;
  EXPECT_THROW(v.extend(RefusingAllocator<double>::limit), std::bad_alloc);
  EXPECT_EQ(v.size(), 200u);
  EXPECT_EQ(v[199], 1.5);
}

}  // namespace
}  // namespace cdf
