/// @file
/// The field's bulk arrays: a vector of trivially copyable elements, in huge pages by default,
/// that appends a run of elements without initialising them first. A build appends a leaf's
/// few candidates and a split's children millions of times; std::vector's range insert spent
/// more on its general path than on the copy (a tenth of a 2D Voronoi field's build).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

#include "core/huge_page_allocator.h"

namespace cdf {

template <class T, class Allocator = HugePageAllocator<T>>
class BulkArray {
  static_assert(std::is_trivially_copyable_v<T>);

 public:
  BulkArray() = default;
  BulkArray(const BulkArray& other) {
    reserve(other.size_);
    if (other.size_ > 0) std::memcpy(data_, other.data_, other.size_ * sizeof(T));
    size_ = other.size_;
  }
  BulkArray(BulkArray&& other) noexcept
      : data_(std::exchange(other.data_, nullptr)),
        size_(std::exchange(other.size_, 0)),
        capacity_(std::exchange(other.capacity_, 0)) {}
  BulkArray& operator=(BulkArray other) noexcept {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    std::swap(capacity_, other.capacity_);
    return *this;
  }
  ~BulkArray() {
    if (data_ != nullptr) Allocator().deallocate(data_, capacity_);
  }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return capacity_; }
  static constexpr std::size_t max_size() {
    return std::numeric_limits<std::ptrdiff_t>::max() / sizeof(T);
  }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }

  /// Room for n elements without reallocating.
  /// @throw std::bad_alloc as the allocator does; the array is then unchanged
  void reserve(std::size_t n) {
    if (n > capacity_) reallocate(n);
  }
  /// Appends n elements left for the caller to write, and returns the first of them.
  T* extend(std::size_t n) {
    if (capacity_ - size_ < n) grow(n);
    T* const first = data_ + size_;
    size_ += n;
    return first;
  }
  void push_back(const T& value) { *extend(1) = value; }
  /// Grows to n elements, the new ones value-initialised, or shrinks to n.
  void resize(std::size_t n) {
    if (n > size_) {
      T* const first = extend(n - size_);
      std::fill(first, data_ + n, T{});
    }
    size_ = n;
  }

 private:
  /// Doubling, out of line: appends almost never take it after the build's reserve.
  [[gnu::noinline]] void grow(std::size_t n) {
    reallocate(std::max(size_ + n, std::min(max_size(), 2 * capacity_)));
  }
  void reallocate(std::size_t n) {
    T* const fresh = Allocator().allocate(n);
    if (size_ > 0) std::memcpy(fresh, data_, size_ * sizeof(T));
    if (data_ != nullptr) Allocator().deallocate(data_, capacity_);
    data_ = fresh;
    capacity_ = n;
  }

  T* data_ = nullptr;
  std::size_t size_ = 0, capacity_ = 0;
};

}  // namespace cdf
