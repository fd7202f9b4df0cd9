// Heuristics on regressed goals: an estimate of the cost of making a goal
// (a set of literals) hold, starting from the state PLAN was called in.
// The state is fixed during one PLAN call, so a heuristic object lives for
// one call and may remember what it learnt about single literals.
//
// One heuristic a file: goal_count_heuristic.cc (the literals false now),
// relaxed_heuristic.cc (h_max, h_add and the relaxed-plan h_FF, over the
// instances that achieve each literal). make_heuristic() picks one by kind.
#pragma once
#include <limits>
#include <memory>
#include <string>

#include "planner/instance_cache.h"
#include "planner/state.h"
#include "planner/task.h"
#include "planner/world.h"

namespace hpn::planner {

enum class HeuristicKind { kGoalCount, kHmax, kHadd, kHff };
enum class SearchKind { kAstar, kWastar, kGbfs };

constexpr double kInfiniteCost = std::numeric_limits<double>::infinity();

// "goal-count", "hmax", "hadd", "hff"; false for any other name.
bool parse_heuristic(const std::string& name, HeuristicKind* out);
const char* heuristic_name(HeuristicKind k);
// "astar", "wastar", "gbfs".
bool parse_search(const std::string& name, SearchKind* out);
const char* search_name(SearchKind k);

class Heuristic {
 public:
  virtual ~Heuristic() = default;
  // The estimate for `g`; kInfiniteCost when no relaxed plan reaches it
  // (such goals stay in the open list, last: with side effects that are
  // not some operator's target, relaxed unreachability proves nothing).
  virtual double estimate(const Goal& g) = 0;
  // After estimate(g): is `s`, regressing g's literal `lit`, the instance the
  // relaxed plan chose to achieve it (a helpful operator)?
  virtual bool helpful(Lit /*lit*/, const StepInstance& /*s*/) const { return false; }
};

// The heuristic of `kind` for one PLAN call from the current state, with the
// operators at `levels`; `root` is the goal the call regresses from (the goal
// seen by operators whose clauses read `goal`).
std::unique_ptr<Heuristic> make_heuristic(HeuristicKind kind, Task& task, World& world, const Levels& levels,
                                          const Goal& root, InstanceCache& instances);

// The goal-count heuristic alone (also used where only "how many are false" is wanted).
std::unique_ptr<Heuristic> make_goal_count_heuristic(Task& task, World& world);

}  // namespace hpn::planner
