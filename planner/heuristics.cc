// The registry of heuristics and searches (heuristics.def, names.h): each
// kind's names, and the factory of each kind in either direction.
#include "planner/heuristic.h"
#include "planner/names.h"

namespace hpn::planner {

bool parse_heuristic(const std::string& name, HeuristicKind* out) {
  return parse_name(kHeuristicNames, name, out);
}
const char* heuristic_name(HeuristicKind k) { return name_of(kHeuristicNames, k); }
bool parse_search(const std::string& name, SearchKind* out) { return parse_name(kSearchNames, name, out); }
const char* search_name(SearchKind k) { return name_of(kSearchNames, k); }

std::unique_ptr<Heuristic> make_heuristic(HeuristicKind kind, Task& task, World& world, const Levels& levels,
                                          const Goal& root, InstanceCache& instances) {
  switch (kind) {
#define HPN_HEURISTIC(id, name, regression, progression) \
  case HeuristicKind::id:                                \
    return regression(task, world, levels, root, instances);
#include "planner/heuristics.def"
#undef HPN_HEURISTIC
  }
  return make_goal_count_regression(task, world, levels, root, instances);
}

std::unique_ptr<StateHeuristic> make_state_heuristic(HeuristicKind kind, const GroundTask& task,
                                                     bool unit_costs) {
  switch (kind) {
#define HPN_HEURISTIC(id, name, regression, progression) \
  case HeuristicKind::id:                                \
    return progression(task, unit_costs);
#include "planner/heuristics.def"
#undef HPN_HEURISTIC
  }
  return make_goal_count_progression(task, unit_costs);
}

}  // namespace hpn::planner
