#include "core/text_fields.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <system_error>
#include <utility>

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

namespace {

constexpr int exact_digits = 17;
constexpr std::uint64_t ten_to_16 = 10'000'000'000'000'000;  // the least of 17 digits
constexpr std::uint64_t ten_to_17 = 10 * ten_to_16;
__extension__ using Wide = unsigned __int128;

/// 5^j for j up to 32: a 53-bit mantissa times 5^32 still fits 128 bits.
constexpr std::array<Wide, 33> powers_of_5 = [] {
  std::array<Wide, 33> p{};
  p[0] = 1;
  for (std::size_t j = 1; j < p.size(); ++j) p[j] = p[j - 1] * 5;
  return p;
}();

/// v 10^j for positive normal v = m 2^e, exactly: v 10^j = m 5^j 2^(e + j), an integer part
/// and the rest, a fraction of 2^shift (none for shift <= 0). The callers keep m 5^j, the
/// integer part and the shift within 128 bits.
struct Scaled {
  Wide whole, rest;
  int shift;

  Scaled(double v, int j) {
    const auto bits = std::bit_cast<std::uint64_t>(v);
    const int e = static_cast<int>(bits >> 52) - 1075;
    const std::uint64_t m = (bits & ((std::uint64_t{1} << 52) - 1)) | std::uint64_t{1} << 52;
    const Wide product = Wide{m} * powers_of_5[static_cast<std::size_t>(j)];
    shift = -(e + j);
    assert(shift < 128);
    whole = shift <= 0 ? product << -shift : product >> shift;
    rest = shift <= 0 ? 0 : product & ((Wide{1} << shift) - 1);
  }
  /// The integer part rounded half to even, as printf rounds.
  std::uint64_t rounded() const {
    auto n = static_cast<std::uint64_t>(whole);
    if (shift <= 0) return n;
    const Wide half = Wide{1} << (shift - 1);
    return n + (rest > half || (rest == half && (n & 1) != 0));
  }
};

/// The first 17 significant digits of positive v, rounded as printf rounds its exact value,
/// and the decimal exponent of the first: digits * 10^(exponent - 16) is v rounded. For v from
/// 1e-14 to below 1e16, where j is at most 32; outside that, no answer.
std::optional<std::pair<std::uint64_t, int>> seventeen_digits(double v) {
  if (!(v >= 1e-14 && v < 1e16)) return std::nullopt;
  const int e = static_cast<int>(std::bit_cast<std::uint64_t>(v) >> 52) - 1075;
  // floor(log10 v) is floor((e + 52) log10 2) or one more; 78913 / 2^18 is log10 2 to 1e-6.
  int exponent = ((e + 52) * 78913) >> 18;
  Scaled s(v, exact_digits - 1 - exponent);  // 17 digits before the point
  if (s.whole >= Wide{ten_to_17}) s = Scaled(v, exact_digits - 1 - ++exponent);
  assert(s.whole >= ten_to_16 && s.whole < Wide{ten_to_17});
  const std::uint64_t digits = s.rounded();
  if (digits == ten_to_17) return std::pair(ten_to_16, exponent + 1);
  return std::pair(digits, exponent);
}

/// "00" to "99", two characters a pair.
constexpr std::array<char, 200> digit_pairs = [] {
  std::array<char, 200> p{};
  for (std::size_t k = 0; k < 100; ++k) {
    p[2 * k] = static_cast<char>('0' + k / 10);
    p[2 * k + 1] = static_cast<char>('0' + k % 10);
  }
  return p;
}();

/// The eight decimal digits of x < 10^8, leading zeros included.
void write_eight_digits(char* out, std::uint32_t x) {
  const auto pair = [](std::uint32_t k) { return &digit_pairs[std::size_t{2} * k]; };
  const std::uint32_t high = x / 10'000, low = x % 10'000;
  std::memcpy(out, pair(high / 100), 2);
  std::memcpy(out + 2, pair(high % 100), 2);
  std::memcpy(out + 4, pair(low / 100), 2);
  std::memcpy(out + 6, pair(low % 100), 2);
}

/// printf's %.17g of the digits: fixed for exponents from -4 to 16, else d.ddde-XX, without
/// trailing zeros in the fraction, and without the point when none is left. Copies are of
/// fixed lengths, into room for the longest text, and the length is set after.
char* write_seventeen_digits(char* out, std::uint64_t digits, int exponent) {
  constexpr std::uint64_t ten_to_8 = 100'000'000;
  std::array<char, exact_digits> text;
  text[0] = static_cast<char>('0' + digits / ten_to_16);
  const std::uint64_t rest = digits % ten_to_16;
  write_eight_digits(&text[1], static_cast<std::uint32_t>(rest / ten_to_8));
  write_eight_digits(&text[9], static_cast<std::uint32_t>(rest % ten_to_8));
  int significant = exact_digits;
  while (significant > 1 && text[significant - 1] == '0') --significant;
  if (exponent < -4) {
    out[0] = text[0];
    out[1] = '.';
    std::memcpy(out + 2, &text[1], exact_digits - 1);
    out += significant > 1 ? significant + 1 : 1;
    const int down = -exponent;  // 5 to 14: two digits
    const std::array<char, 4> tail = {'e', '-', static_cast<char>('0' + down / 10),
                                      static_cast<char>('0' + down % 10)};
    std::memcpy(out, tail.data(), tail.size());
    return out + tail.size();
  }
  if (exponent < 0) {
    constexpr std::array<char, 5> lead = {'0', '.', '0', '0', '0'};  // the most zeros, for 1e-4
    std::memcpy(out, lead.data(), lead.size());
    std::memcpy(out + 1 - exponent, text.data(), exact_digits);
    return out + 1 - exponent + significant;
  }
  std::memcpy(out, text.data(), exact_digits);
  const int point = exponent + 1;
  if (significant <= point) return out + point;
  std::memmove(out + point + 1, out + point, exact_digits - 1);
  out[point] = '.';
  return out + significant + 1;
}

}  // namespace

RealText::RealText(double v, int digits) {
  char* const first = chars_.data();
  if (digits == exact_digits) {
    // The writers' reals: to_chars with a precision took most of the time of writing a field
    // or a mesh, with four times the instructions of this exact integer path.
    char* out = first;
    if (std::signbit(v)) *out++ = '-';
    if (v == 0) {  // the plane's z in every 2D VTK file
      *out++ = '0';
      size_ = static_cast<std::size_t>(out - first);
      return;
    }
    if (const auto decimal = seventeen_digits(std::abs(v))) {
      size_ = static_cast<std::size_t>(
          write_seventeen_digits(out, decimal->first, decimal->second) - first);
      return;
    }
  }
  // to_chars with a precision is specified as printf's %.*g, without printf's multiprecision
  // digit generation.
  const auto [end, error] =
      std::to_chars(first, first + chars_.size(), v, std::chars_format::general, digits);
  assert(error == std::errc());
  size_ = static_cast<std::size_t>(end - first);
}

FixedText::FixedText(double v, int decimals) {
  assert(decimals >= 0 && decimals <= max_decimals);
  char* const first = chars_.data();
  const double size = std::abs(v);
  if (size < 1e12) {
    // v 10^decimals rounded, exactly (below 1e-7 it rounds to 0 at six decimals or fewer):
    // to_chars with a precision took most of the time of writing a picture.
    const std::uint64_t scaled = size < 1e-7 ? 0 : Scaled(size, decimals).rounded();
    std::uint64_t unit = 1;
    for (int k = 0; k < decimals; ++k) unit *= 10;
    char* out = first;
    if (std::signbit(v)) *out++ = '-';  // printf's "-0.000" for a negative that rounds to 0
    out = std::to_chars(out, first + chars_.size(), scaled / unit).ptr;
    if (decimals > 0) {
      *out++ = '.';
      std::uint64_t fraction = scaled % unit;
      for (int k = decimals - 1; k >= 0; --k, fraction /= 10)
        out[k] = static_cast<char>('0' + fraction % 10);
      out += decimals;
    }
    size_ = static_cast<std::size_t>(out - first);
    return;
  }
  const auto [end, error] =
      std::to_chars(first, first + chars_.size(), v, std::chars_format::fixed, decimals);
  assert(error == std::errc());
  size_ = static_cast<std::size_t>(end - first);
}

std::string format_real(double v, int digits) {
  return std::string(real_text(v, digits).view());
}

}  // namespace cdf
