// HPN(s, γ, α, world): plan at the current abstraction, execute concrete
// steps, refine abstract ones recursively with next(α, o), check each
// subgoal g_i after its step, and replan within the run's budget when the
// world did something else. Records the executed primitives, the statistics
// of docs/cli.md and the planning-and-execution tree.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "planner/search.h"
#include "planner/task.h"
#include "planner/world.h"

namespace hpn::planner {

struct ExecutedStep;

// A run's options: the search's (SearchConfig, read by every PLAN call of
// the run) and HPN's own.
struct HpnOptions : SearchConfig {
  HpnOptions() { dead_ends = true; }  // for flat PLAN calls (hpn_plan.cc)
  double timeout_seconds = kDefaultTimeoutSeconds;
  // Where the timeout counts from: `hpn solve` sets when the command began,
  // so reading, translating and grounding the input spend it too; the
  // default (the epoch) is when the run begins.
  Clock::time_point started{};
  uint64_t max_replans = kDefaultMaxReplans;
  bool flat = false;
  bool eliminate = true;  // action elimination of concrete plans
  // A second search for a PLAN call that the first spends `after`
  // expansions on without a plan (after = 0: none): the rest of the call's
  // budget goes to this search, heuristic and weight instead. The default
  // for .hpn problems: A* on goal count, which is fastest on the paper's
  // domains, then weighted A* on h_add, which sees the bodies behind each
  // literal (clutter).
  struct Fallback {
    uint64_t after = 0;
    SearchKind search = SearchKind::kWastar;
    HeuristicKind heuristic = HeuristicKind::kHadd;
    double weight = 3.0;
  } fallback;
  // A third search for flat PLAN calls, from `after` expansions on (0:
  // none). The default for `--flat` in a world: weighted A* on h_FF, which
  // solves the washing domains that goal count and h_add do not
  // (docs/planner.md, "Flat plans in a world").
  Fallback flat_fallback{0, SearchKind::kWastar, HeuristicKind::kHff, 3.0};
  // The peephole: before a plan with abstract steps is refined, a flat plan
  // for the same goal from the same state is sought with a small budget
  // (docs/planner.md); found, it is executed instead.
  bool peephole = true;
  // Serialization: an abstract plan's steps reordered to finish what they
  // start (serialize.h) before it is refined.
  bool serialize = false;
  double fail_rate = 0;
  uint64_t seed = 0;
  // Told the expansions of the PLAN call under way, before each expansion
  // (empty: nothing is told); cheap, or it throttles itself. It must not
  // print to stdout: output stays the same.
  std::function<void(uint64_t)> progress;
  // Told each executed step once its effects are applied (empty: nothing is
  // told): the viewer's recorder snapshots the world there.
  std::function<void(const ExecutedStep&)> on_step;
};

// The run is kept as data, in the task's ids and values; the output code
// prints it (planner/run_text.h gives the shared textual forms).

// One primitive the run asked the world to execute.
struct ExecutedStep {
  ir::OperatorId op;
  ir::SymbolId prim;
  std::vector<ValueId> args;
  int depth = 0;  // 0: a step of the top plan
  bool ok = true;
  ValueId path = kNoValue;     // the first path argument, for drawing
  std::vector<Sighting> seen;  // World::sightings() after it
};

// One step of a plan PLAN returned: the operator, the values of its
// parameters, and whether it was abstract at the levels it was planned at.
struct PlannedStep {
  ir::OperatorId op;
  std::vector<ValueId> params;
  bool abstract = false;
};

// How a node of the tree ended.
enum class NodeOutcome : uint8_t {
  kPending,        // not finished (the run stopped inside it)
  kHolds,          // its goal held when it was reached
  kAchieved,       // its plan ran and the goal holds
  kAchievedAbove,  // a step above achieved it first
  kFailed,
  kNoPlan,
  kNoProgress,  // the run kept coming back to a state it had left
  kLimit,
};
const char* node_outcome_name(NodeOutcome o);

// The peephole's flat PLAN call at a node, if one was made.
enum class PeepholeResult : uint8_t { kNotTried, kAdopted, kNone };

struct TreeNode {
  std::vector<Lit> goal;
  std::vector<std::pair<ir::OperatorId, uint32_t>> levels;  // operators of the plan, with their level
  std::vector<PlannedStep> plan;                            // the last plan of this call
  std::vector<TreeNode> children;
  uint32_t plans = 0;  // PLAN calls made here
  NodeOutcome outcome = NodeOutcome::kPending;
  PeepholeResult peephole = PeepholeResult::kNotTried;  // adopted: its plan replaced the abstract one
  uint64_t peephole_expansions = 0;
  // The executed steps (indices into RunResult::steps) made while this node
  // was being worked on: [first_step, end_step).
  size_t first_step = 0, end_step = 0;
};

enum class Outcome { kSolved, kNoPlan, kFailed, kLimit };

struct PeepholeStats {
  uint64_t plans = 0, adopted = 0, expansions = 0;  // flat PLAN calls, their plans executed, their expansions
  double seconds = 0;
};

struct RunStats {
  uint64_t problems = 0, longest = 0, steps = 0, replans = 0, expansions = 0;
  double seconds = 0;
  PeepholeStats peephole;     // included in expansions and seconds
  double peak_memory_mb = 0;  // the process's peak resident memory; < 0: not reported
};

struct RunResult {
  Outcome status = Outcome::kNoPlan;
  std::vector<ExecutedStep> steps;
  RunStats stats;
  std::string explanation;
  TreeNode tree;
  bool final_holds = false;
  std::vector<Lit> final_literals;  // the top goal, in the order written
  bool peephole_enabled = false;    // HpnOptions::peephole, for the output
  // A partially observed world: the probability the final belief gives the
  // goal (BELIEF.md section 3); -1 in a world that knows its state.
  double believed = -1;
};

RunResult run_hpn(Task& task, World& world, const HpnOptions& options);

const char* outcome_name(Outcome o);

}  // namespace hpn::planner
