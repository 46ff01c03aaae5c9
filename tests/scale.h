/// @file
/// The sizes of the tests at scale. The sanitizers slow the field's loops some fifty times:
/// under them these tests run on a fifth of their inputs, or check a fifth of their leaves,
/// through the same code, and the uninstrumented build runs them whole.
#pragma once

namespace cdf::test {

// The compiler defines __SANITIZE_ADDRESS__ under -fsanitize=address.
#ifdef __SANITIZE_ADDRESS__
inline constexpr int scale_divisor = 5;
#else
inline constexpr int scale_divisor = 1;
#endif

/// `n` in the uninstrumented build, a fifth of it under the sanitizers.
constexpr int at_scale(int n) {
  return n / scale_divisor;
}

}  // namespace cdf::test
