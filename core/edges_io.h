/// @file
/// The edges CSV of DESIGN.md, shared by every writer of node-to-node connectivity.
#pragma once

#include <array>
#include <cstdint>
#include <ostream>
#include <span>

#include "core/text_out.h"

namespace cdf {

/// `i,j`, one edge per line, as given (callers pass them sorted, i < j).
inline void write_edges_csv(std::span<const std::array<std::uint32_t, 2>> edges,
                            std::ostream& stream) {
  TextOut out(stream);
  out << "i,j\n";
  for (const auto& e : edges) out << e[0] << ',' << e[1] << '\n';
}

}  // namespace cdf
