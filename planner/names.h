// The one name table of each planner enum a user names (docs/cli.md): the
// command line's parser, checks and help, the printers and the tests all
// read these, so a new search or direction is one row here (a heuristic's
// row is in heuristics.def).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "planner/search.h"

namespace hpn::planner {

template <class E>
struct Named {
  E value;
  const char* name;
};

inline constexpr Named<SearchKind> kSearchNames[] = {
    {SearchKind::kAstar, "astar"}, {SearchKind::kWastar, "wastar"}, {SearchKind::kGbfs, "gbfs"}};
inline constexpr Named<HeuristicKind> kHeuristicNames[] = {
#define HPN_HEURISTIC(id, name, ...) {HeuristicKind::id, name},
#include "planner/heuristics.def"
#undef HPN_HEURISTIC
};
inline constexpr Named<Direction> kDirectionNames[] = {{Direction::kRegression, "regression"},
                                                       {Direction::kProgression, "progression"}};

// The value named `name` in `table`; false when none is.
template <class E, size_t N>
bool parse_name(const Named<E> (&table)[N], const std::string& name, E* out) {
  for (const auto& row : table) {
    if (name == row.name) {
      *out = row.value;
      return true;
    }
  }
  return false;
}

template <class E, size_t N>
const char* name_of(const Named<E> (&table)[N], E value) {
  for (const auto& row : table) {
    if (row.value == value) return row.name;
  }
  return "?";
}

// Every value of `table`, in its order (tests that cover every search or
// heuristic read these, so a new row is tested too).
template <class E, size_t N>
std::vector<E> values_of(const Named<E> (&table)[N]) {
  std::vector<E> out;
  for (const auto& row : table) out.push_back(row.value);
  return out;
}

// Every name of `table`, in its order.
template <class E, size_t N>
std::vector<std::string> names_of(const Named<E> (&table)[N]) {
  std::vector<std::string> out;
  for (const auto& row : table) out.emplace_back(row.name);
  return out;
}

}  // namespace hpn::planner
