/// @file
/// Text handed to a stream in large blocks. The mesh and VTK writers put millions of fields,
/// and one `ostream <<` per field (its sentry, the locale's num_put) cost more than the fields.
#pragma once

#include <charconv>
#include <concepts>
#include <cstddef>
#include <cstring>
#include <memory>
#include <ostream>
#include <string_view>

#include "core/text_fields.h"

namespace cdf {

class TextOut {
 public:
  explicit TextOut(std::ostream& out)
      : out_(out), buffer_(std::make_unique_for_overwrite<char[]>(capacity)), end_(buffer_.get()) {}
  TextOut(const TextOut&) = delete;
  TextOut& operator=(const TextOut&) = delete;
  ~TextOut() { flush(); }

  TextOut& operator<<(std::string_view s) {
    if (s.size() > room()) {
      flush();
      if (s.size() > capacity) {
        out_.write(s.data(), static_cast<std::streamsize>(s.size()));
        return *this;
      }
    }
    std::memcpy(end_, s.data(), s.size());
    end_ += s.size();
    return *this;
  }
  TextOut& operator<<(char c) {
    if (room() == 0) flush();
    *end_++ = c;
    return *this;
  }
  /// A real's whole buffer is copied, a fixed length the compiler inlines, and the end moved by
  /// its text: a copy of the text's own length was a call per field.
  TextOut& operator<<(const RealText& r) {
    if (room() < RealText::capacity) flush();
    end_ = r.copy_to(end_);
    return *this;
  }
  TextOut& operator<<(const FixedText& r) { return *this << r.view(); }
  /// Integers in decimal, as a stream writes them (never as characters).
  template <std::integral T>
  requires(!std::same_as<T, char> && !std::same_as<T, bool>) TextOut& operator<<(T v) {
    constexpr std::size_t longest = 24;  // 20 digits and a sign
    if (room() < longest) flush();
    end_ = std::to_chars(end_, end_ + longest, v).ptr;
    return *this;
  }
  void flush() {
    out_.write(buffer_.get(), end_ - buffer_.get());
    end_ = buffer_.get();
  }

 private:
  static constexpr std::size_t capacity = std::size_t{1} << 16;
  std::size_t room() const { return static_cast<std::size_t>(buffer_.get() + capacity - end_); }

  std::ostream& out_;
  std::unique_ptr<char[]> buffer_;
  char* end_;  ///< one past the text not yet handed to the stream
};

}  // namespace cdf
