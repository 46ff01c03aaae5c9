/// @file
/// Seconds per phase of a composite algorithm, for stats.json and the benchmarks.
#pragma once

#include <chrono>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "core/text_fields.h"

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

/// The phases as the JSON object stats.json holds: `{"phase": seconds, ..., "total": sum}`.
inline void write_seconds_json(const PhaseSeconds& seconds, std::ostream& out) {
  double total = 0;
  out << '{';
  for (const auto& [phase, s] : seconds) {
    out << '"' << phase << "\": " << real_text(s, 6) << ", ";
    total += s;
  }
  out << "\"total\": " << real_text(total, 6) << '}';
}

}  // namespace cdf
