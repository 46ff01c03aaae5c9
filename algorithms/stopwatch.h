/// @file
/// Seconds per phase of a composite algorithm, for stats.json and the benchmarks.
#pragma once

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace cdf {

/// The seconds each phase took, in order.
using PhaseSeconds = std::vector<std::pair<std::string, double>>;

class Stopwatch {
 public:
  /// Seconds since the last lap (or since construction).
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace cdf
