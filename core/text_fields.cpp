#include "core/text_fields.h"

#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <system_error>

#include "core/errors.h"

namespace cdf {

std::string quote_input(std::string_view text) {
  constexpr std::size_t shown = 40;
  std::string out = "'";
  for (const char c : text.substr(0, shown)) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      constexpr const char* hex = "0123456789abcdef";
      out += {'\\', 'x', hex[byte >> 4], hex[byte & 15]};
    }
  }
  out += text.size() > shown ? "'..." : "'";
  return out;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  const auto separator = [](char c) {
    return c == ',' || c == ' ' || c == '\t' || c == '\r' || c == '\n';
  };
  while (i < line.size()) {
    while (i < line.size() && separator(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !separator(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

bool starts_number(std::string_view field) {
  double v = 0;
  const char* first = field.data();
  if (!field.empty() && field.front() == '+') ++first;
  return std::from_chars(first, field.data() + field.size(), v).ec != std::errc::invalid_argument;
}

double parse_real(std::string_view field, const std::string& where) {
  double v = 0;
  const char* first = field.data();
  if (!field.empty() && field.front() == '+') ++first;
  const auto [end, ec] = std::from_chars(first, field.data() + field.size(), v);
  if (ec != std::errc() || end != field.data() + field.size())
    throw InputError(where + ": " + quote_input(field) + " is not a number");
  if (!std::isfinite(v))
    throw InputError(where + ": " + quote_input(field) + " is not a finite number");
  return v;
}

std::uint32_t parse_index(std::string_view field, const std::string& where) {
  std::uint32_t v = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (ec != std::errc() || end != field.data() + field.size())
    throw InputError(where + ": " + quote_input(field) +
                     " is not a whole number from 0 to 4294967295");
  return v;
}

std::vector<double> parse_real_list(std::string_view text, const std::string& what) {
  std::vector<double> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    out.push_back(parse_real(text.substr(start, comma - start), what));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

RealText::RealText(double v, int digits) {
  // to_chars with a precision is specified as printf's %.*g, without printf's multiprecision
  // digit generation (most of the time of writing a mesh).
  const auto [end, error] = std::to_chars(chars_.data(), chars_.data() + chars_.size(), v,
                                          std::chars_format::general, digits);
  assert(error == std::errc());
  size_ = static_cast<std::size_t>(end - chars_.data());
}

FixedText::FixedText(double v, int decimals) {
  assert(decimals >= 0 && decimals <= max_decimals);
  const auto [end, error] = std::to_chars(chars_.data(), chars_.data() + chars_.size(), v,
                                          std::chars_format::fixed, decimals);
  assert(error == std::errc());
  size_ = static_cast<std::size_t>(end - chars_.data());
}

std::string format_real(double v, int digits) {
  return std::string(real_text(v, digits).view());
}

}  // namespace cdf
