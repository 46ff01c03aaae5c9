/// @file
/// A family of named cases as a list of makers, and the lookups every family shares.
#pragma once

#include <span>
#include <string>
#include <utility>
#include <vector>

#include "core/errors.h"
#include "core/text_fields.h"

namespace cdf {

template <class Case>
struct CaseEntry {
  const char* name;
  Case (*make)();
};

template <class Case>
bool has_case(std::span<const CaseEntry<Case>> entries, const std::string& name) {
  for (const auto& e : entries)
    if (name == e.name) return true;
  return false;
}

/// Names and descriptions, in listing order.
template <class Case>
std::vector<std::pair<std::string, std::string>> describe_cases(
    std::span<const CaseEntry<Case>> entries) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& e : entries) out.emplace_back(e.name, e.make().description);
  return out;
}

/// @throw InputError naming the unknown case
template <class Case>
Case make_case(std::span<const CaseEntry<Case>> entries, const std::string& name) {
  for (const auto& e : entries)
    if (name == e.name) return e.make();
  throw InputError("case: no case named " + quote_input(name) +
                   " (cdfmesh case --list shows them)");
}

}  // namespace cdf
