/// @file
/// Splitting and parsing the fields of text input lines, with errors that name the place.
#pragma once

#include <array>
#include <cstddef>
#include <cstring>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace cdf {

/// Input text as an error message shows it: in single quotes, control and non-ASCII bytes as
/// \xHH, so the message stays one printable line; cut after 40 bytes, so a runaway field (a
/// binary file read as text) does not fill the terminal.
std::string quote_input(std::string_view text);

/// Splits at commas and white space; empty fields between separators are dropped.
std::vector<std::string_view> split_fields(std::string_view line);

/// Whether the field begins like a number (NaN and infinity included): a line whose first field
/// does not is a header.
bool starts_number(std::string_view field);

/// Parses a whole field as a finite double.
/// @param where prefix for the error message, e.g. "points.txt:12"
/// @throw InputError if the field is not a number or is NaN or infinite
double parse_real(std::string_view field, const std::string& where);

/// Parses a whole field as a non-negative integer that fits 32 bits.
/// @throw InputError otherwise
std::uint32_t parse_index(std::string_view field, const std::string& where);

/// A real as printf's %.*g writes it, in a buffer of its own: written to a stream or appended to
/// a string without allocating, where the output files write millions of them.
class RealText {
 public:
  static constexpr std::size_t capacity = 40;

  RealText(double v, int digits);
  std::string_view view() const { return {chars_.data(), size_}; }
  /// Copies the whole buffer (a fixed length, so no call) to `out`, which has room for
  /// `capacity` characters, and returns the end of the text there.
  char* copy_to(char* out) const {
    std::memcpy(out, chars_.data(), capacity);
    return out + size_;
  }

 private:
  std::array<char, capacity> chars_;
  std::size_t size_;
};

inline std::ostream& operator<<(std::ostream& out, const RealText& r) {
  return out << r.view();
}

/// A real with `digits` significant digits (17, the default, reads back exactly).
inline RealText real_text(double v, int digits = 17) {
  return {v, digits};
}

/// A real as printf's %.*f writes it, `decimals` after the point: the coordinates of pictures.
class FixedText {
 public:
  static constexpr int max_decimals = 6;
  /// @pre 0 <= decimals <= max_decimals
  FixedText(double v, int decimals);
  std::string_view view() const { return {chars_.data(), size_}; }

 private:
  std::array<char, 320> chars_;  ///< room for the largest double's 309 digits and the decimals
  std::size_t size_;
};

inline FixedText fixed_text(double v, int decimals) {
  return {v, decimals};
}

/// Formats a real with `digits` significant digits (17, the default, reads back exactly).
std::string format_real(double v, int digits = 17);

/// Parses a comma-separated list of finite reals ("1,2.5,3").
/// @throw InputError naming `what` if a field is not a finite number
std::vector<double> parse_real_list(std::string_view text, const std::string& what);

}  // namespace cdf
