// The heuristics of both searches, behind one registry (heuristics.def):
// each row names a heuristic and its two factories, one per direction.
//
// Regression (Heuristic): an estimate of the cost of making a goal (a set
// of literals) hold, starting from the state PLAN was called in. The state
// is fixed during one PLAN call, so a heuristic object lives for one call
// and may remember what it learnt about single literals.
//
// Progression (StateHeuristic): an estimate of the cost of reaching the
// ground task's goal from a state of its facts (forward_search.cc).
//
// One heuristic a file: goal_count_heuristic.cc (the literals false now),
// relaxed_heuristic.cc and forward_relaxed.cc (h_max, h_add and the
// relaxed-plan h_FF). make_heuristic() and make_state_heuristic() pick one
// by kind.
#pragma once
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "planner/instance_cache.h"
#include "planner/state.h"
#include "planner/task.h"
#include "planner/world.h"

namespace hpn::planner {

enum class HeuristicKind {
#define HPN_HEURISTIC(id, ...) id,
#include "planner/heuristics.def"
#undef HPN_HEURISTIC
};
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
  // After estimate(g) was infinite: why, as lines of an explanation (none
  // when the heuristic cannot say), e.g. the chain of literals each needed
  // for the one before that comes back to one of them.
  virtual std::vector<std::string> why_unreached(const Goal& /*g*/) { return {}; }
};

// A heuristic of the forward search.
class StateHeuristic {
 public:
  virtual ~StateHeuristic() = default;
  // The estimate for the state (a bitset over the task's facts):
  // kInfiniteCost when the goal is unreachable even ignoring what actions
  // undo. With `preferred`, also the actions it prefers, applicable in the
  // state, in ascending order (none: cleared).
  virtual double estimate(const uint64_t* state, std::vector<uint32_t>* preferred) = 0;
  // The work done so far, a deterministic measure of time (about 10^8 a
  // second here): the search's budgets for landmarks and improvement.
  virtual uint64_t work() const = 0;
  // After estimate() was infinite: the goal's facts it found unreachable.
  virtual std::vector<uint32_t> unreachable_goal(const uint64_t* state) = 0;
};

struct GroundTask;

// Each row's factories. A regression heuristic is made for one PLAN call
// (see make_heuristic), a progression one for one forward search; with
// `unit_costs` it prices every action 1, whatever it costs (a greedy
// search's, as lama-first's are: docs/planner.md).
#define HPN_HEURISTIC(id, name, regression, progression)                                                  \
  std::unique_ptr<Heuristic> regression(Task& task, World& world, const Levels& levels, const Goal& root, \
                                        InstanceCache& instances);                                        \
  std::unique_ptr<StateHeuristic> progression(const GroundTask& task, bool unit_costs);
#include "planner/heuristics.def"
#undef HPN_HEURISTIC

// The heuristic of `kind` for one PLAN call from the current state, with the
// operators at `levels`; `root` is the goal the call regresses from (the goal
// seen by operators whose clauses read `goal`).
std::unique_ptr<Heuristic> make_heuristic(HeuristicKind kind, Task& task, World& world, const Levels& levels,
                                          const Goal& root, InstanceCache& instances);

// The heuristic of `kind` for a forward search on `task`.
std::unique_ptr<StateHeuristic> make_state_heuristic(HeuristicKind kind, const GroundTask& task,
                                                     bool unit_costs);

}  // namespace hpn::planner
