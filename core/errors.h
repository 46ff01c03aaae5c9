/// @file
/// The two error tiers' outer tier: exceptions that carry bad input and exhausted limits to the
/// API boundary. Internal invariants are guarded by assert.
#pragma once

#include <stdexcept>
#include <string>

namespace cdf {

/// Bad input: a malformed file, a value out of range, an empty point set. The message is one line
/// naming the file, the line and the problem where there is one.
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// A resource limit (leaf count, candidate pool, depth) that the requested work would exceed.
class LimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace cdf
