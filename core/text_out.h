/// @file
/// Text handed to a stream in large blocks. The mesh and VTK writers put millions of fields,
/// and one `ostream <<` per field (its sentry, the locale's num_put) cost more than the fields.
#pragma once

#include <charconv>
#include <concepts>
#include <cstddef>
#include <ostream>
#include <string>
#include <string_view>

#include "core/text_fields.h"

namespace cdf {

class TextOut {
 public:
  explicit TextOut(std::ostream& out) : out_(out) {}
  TextOut(const TextOut&) = delete;
  TextOut& operator=(const TextOut&) = delete;
  ~TextOut() { flush(); }

  TextOut& operator<<(std::string_view s) {
    text_ += s;
    return spill();
  }
  TextOut& operator<<(char c) {
    text_ += c;
    return spill();
  }
  TextOut& operator<<(const RealText& r) { return *this << r.view(); }
  TextOut& operator<<(const FixedText& r) { return *this << r.view(); }
  /// Integers in decimal, as a stream writes them (never as characters).
  template <std::integral T>
  requires(!std::same_as<T, char> && !std::same_as<T, bool>) TextOut& operator<<(T v) {
    char digits[24];
    text_.append(digits, std::to_chars(digits, digits + sizeof digits, v).ptr);
    return spill();
  }
  void flush() {
    out_.write(text_.data(), static_cast<std::streamsize>(text_.size()));
    text_.clear();
  }

 private:
  TextOut& spill() {
    if (text_.size() >= block) flush();
    return *this;
  }
  static constexpr std::size_t block = std::size_t{1} << 16;
  std::ostream& out_;
  std::string text_;
};

}  // namespace cdf
