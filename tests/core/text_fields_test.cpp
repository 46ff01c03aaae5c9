#include "core/text_fields.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include "core/errors.h"

namespace cdf::test {
namespace {

std::string printf_g(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

/// Echoed input stays one short printable line: control and non-ASCII bytes escaped, long text
/// cut.
TEST(QuoteInput, EscapesAndCuts) {
  EXPECT_EQ(quote_input("1.5e3"), "'1.5e3'");
  EXPECT_EQ(quote_input(""), "''");
  EXPECT_EQ(quote_input(std::string_view("a\nb\r\v\0c\x7f\xe9", 9)),
            "'a\\x0ab\\x0d\\x0b\\x00c\\x7f\\xe9'");
  EXPECT_EQ(quote_input(std::string(40, 'x')), "'" + std::string(40, 'x') + "'");
  EXPECT_EQ(quote_input(std::string(1000, 'x')), "'" + std::string(40, 'x') + "'...");
  try {
    parse_real("1\f2", "points.txt:3");
    FAIL() << "parsed";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "points.txt:3: '1\\x0c2' is not a number");
  }
}

/// The writers' reals are printf's %.*g text, character for character, and 17 digits read back
/// exactly: random bit patterns (subnormals included), decimals, integers, powers of two, zeros
/// and the extremes.
TEST(RealText, IsPrintfsTextAndReadsBack) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<double> values = {0.0,
                                -0.0,
                                1.0,
                                -1.0,
                                0.1,
                                0.5,
                                1e-300,
                                std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::lowest(),
                                std::numeric_limits<double>::infinity(),
                                123456789012345678.0,
                                9.5,
                                0.000123456};
  for (int k = -1074; k <= 1023; k += 7) values.push_back(std::ldexp(1.0, k));
  for (int k = 0; k < 20000; ++k) {
    const double bits = std::bit_cast<double>(rng());
    if (std::isfinite(bits)) values.push_back(bits);
    values.push_back(unit(rng) * std::pow(10.0, static_cast<int>(rng() % 40) - 20));
    values.push_back(static_cast<double>(static_cast<std::int64_t>(rng() % 2000001) - 1000000));
  }
  for (const double v : values) {
    for (const int digits : {1, 3, 6, 9, 15, 16, 17}) {
      ASSERT_EQ(real_text(v, digits).view(), printf_g(v, digits)) << digits;
      ASSERT_EQ(format_real(v, digits), printf_g(v, digits));
    }
    if (std::isfinite(v)) {
      const std::string text(real_text(v).view());
      ASSERT_EQ(std::bit_cast<std::uint64_t>(std::strtod(text.c_str(), nullptr)),
                std::bit_cast<std::uint64_t>(v))
          << text;
    }
  }
}

/// The 17 digits the writers print come from exact integer arithmetic for reals from 1e-14 to
/// 1e16, and are still printf's text where that is hardest: exact ties at the 18th digit
/// (N / 2^b with N odd and N 5^b of 18 digits, which round to even), the neighbours of powers
/// of ten (where the exponent estimate and the fixed or exponent form change), the range's
/// ends, and random mantissas at every binary exponent in and around it.
TEST(RealText, SeventeenDigitsAreExactAtTiesAndPowersOfTen) {
  std::mt19937_64 rng(17);
  std::vector<double> values = {1e-14,
                                1e16,
                                9.9999999999999998e15,
                                1e-4,
                                9.9999999999999991e-05,
                                0.5,
                                100000000000000.125,
                                2251799813685247.5};
  for (int b = 2; b <= 25; ++b) {
    double five_to_b = 1;
    for (int i = 0; i < b; ++i) five_to_b *= 5;  // exact: 5^25 < 2^53
    const auto lo = static_cast<std::uint64_t>(std::ceil(1e17 / five_to_b));
    const std::uint64_t hi = std::min<std::uint64_t>(static_cast<std::uint64_t>(1e18 / five_to_b),
                                                     (std::uint64_t{1} << 53) - 1);
    for (int k = 0; k < 2000; ++k)
      values.push_back(std::ldexp(static_cast<double>((lo + rng() % (hi - lo)) | 1), -b));
  }
  for (int x = -20; x <= 20; ++x) {
    double v = std::pow(10.0, x);
    for (int k = 0; k < 4; ++k) v = std::nextafter(v, 0.0);
    for (int k = 0; k < 9; ++k, v = std::nextafter(v, HUGE_VAL)) values.push_back(v);
  }
  for (int e = -60; e <= 60; ++e)
    for (int k = 0; k < 500; ++k)
      values.push_back(std::ldexp(1 + static_cast<double>(rng() >> 12) * 0x1p-52, e));
  for (const double v : values) {
    ASSERT_EQ(real_text(v).view(), printf_g(v, 17));
    ASSERT_EQ(real_text(-v).view(), printf_g(-v, 17));
  }
}

/// The pictures' coordinates are printf's %.*f text, character for character: values near
/// rounding ties and exact ones, tiny negatives (which print as -0), the ends of the exact
/// integer path (1e-7 and 1e12), the extremes, and random bit patterns and mantissas.
TEST(FixedText, IsPrintfsFixedText) {
  const auto printf_f = [](double v, int decimals) {
    std::vector<char> buf(400);
    std::snprintf(buf.data(), buf.size(), "%.*f", decimals, v);
    return std::string(buf.data());
  };
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> picture(-100, 900);
  std::vector<double> values = {
      0.0, -0.0, 0.0005, 0.0015, -0.0004, 2.5, 0.125, 799.9995, 1e-300, -1e-300, 1e22, 1e300,
      std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
      std::numeric_limits<double>::infinity(),
      // the ends of the exact integer path, and values that round to 0
      1e-7, -1e-7, 9.9999999999999995e-08, 4.9999999999999998e-07, -5e-7, 999999999999.99988, 1e12};
  for (int k = 0; k < 20000; ++k) {
    const double bits = std::bit_cast<double>(rng());
    if (!std::isnan(bits)) values.push_back(bits);
    values.push_back(picture(rng));
    values.push_back(std::round(picture(rng) * 2000) / 2000);  // ties at three decimals
    // Exact ties at every number of decimals up to 6: odd multiples of 2^-b.
    values.push_back(
        std::ldexp(static_cast<double>(rng() % 4000001) - 2000000, -static_cast<int>(rng() % 8)));
    values.push_back(
        std::ldexp(static_cast<double>(rng() >> 11), static_cast<int>(rng() % 80) - 90));
  }
  for (const double v : values)
    for (int decimals = 0; decimals <= FixedText::max_decimals; ++decimals)
      ASSERT_EQ(fixed_text(v, decimals).view(), printf_f(v, decimals)) << decimals;
}

}  // namespace
}  // namespace cdf::test
