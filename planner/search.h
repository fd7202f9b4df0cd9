// PLAN(s, γ, α): best-first search for a plan from the state to a goal,
// by regression (the default) or, for ground tasks, by progression.
//
// Regression: a node is a goal;
// its successors are the preimages through every operator instance whose
// target unifies with one of its literals. The order is A* (f = g + w·h),
// weighted A* (the same with w > 1) or greedy best-first (f = h), with h from
// heuristic.h; ties go to the smaller h, then to the earlier generated node,
// so the same input always gives the same plan. With `preferred`, successors
// through the heuristic's helpful operators also enter a second open list
// that is served first after each improvement of h (as LAMA does).
// Budgets (expansions, deadline, memory) are passed in, never global.
// The search itself is eager_search.cc.
//
// Progression (forward_search.cc): where the task grounds completely
// (grounding.h: PDDL translations), a node is a state of the ground task's
// facts, its successors the applicable actions, its h the same relaxed
// heuristics computed forward from it; the plan's g_i are then regressed
// from the goal through its steps. Where the task does not ground, plan()
// regresses.
#pragma once
#include <chrono>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "planner/grounding.h"
#include "planner/heuristic.h"
#include "planner/instantiate.h"
#include "planner/state.h"
#include "planner/task.h"
#include "planner/world.h"

namespace hpn::planner {

using Clock = std::chrono::steady_clock;

// Operator instances that ran without being refused yet left their step's
// goal false: the world did something the operator did not say (a body
// placed where it blocks what the plan keeps clear, a slip). Each use of
// one costs `per` more for each time that happened, so a replan tries
// another choice before repeating it.
struct Penalties {
  double per = 1.0;
  // When set (by OperatorId), an instance is known by its operator and its
  // parameters alone (the first params_of[op] slots), not by what its
  // `exists` chose in the state it was planned in.
  std::vector<uint32_t> params_of;
  void add(const StepInstance& s);
  double of(const StepInstance& s) const;
  bool empty() const { return counts_.empty(); }

 private:
  std::vector<ValueId> key(const StepInstance& s) const;
  std::map<std::vector<ValueId>, uint32_t> counts_;  // (op, binding...) -> times
};

// The budgets of a run when nobody says otherwise, defined here once for the
// search, HPN and the command line (docs/cli.md).
inline constexpr uint64_t kDefaultMaxExpansions = 200000;
inline constexpr double kDefaultTimeoutSeconds = 300;
inline constexpr uint64_t kDefaultMaxReplans = 100;

enum class Direction { kRegression, kProgression };

// What a search is asked to do, chosen once for a run: the options a user
// names (docs/cli.md). HpnOptions is one; each PLAN call's SearchLimits is
// one too, with the call's budgets and what the run has learnt beside it.
struct SearchConfig {
  uint64_t max_expansions = kDefaultMaxExpansions;
  double weight = 1.0;  // of h in f = g + w·h (astar, wastar)
  SearchKind search = SearchKind::kAstar;
  HeuristicKind heuristic = HeuristicKind::kGoalCount;
  bool preferred = false;        // a second open list for helpful operators
  uint64_t memory_limit_mb = 0;  // the process's resident memory; 0: none
  // Expand a goal in two halves: the literals false now first, those that
  // hold now when the search comes back to the goal (eager_search.cc).
  bool partial_expansion = false;
  // Drop a goal, when it is expanded, that has a literal false now which no
  // instance achieves in it (through definitional steps, one level deep):
  // eager_search.cc, dead_end. (HPN asks for it in flat PLAN calls only.)
  bool dead_ends = false;
  // Prune regressed goals by h^2 mutexes where the task grounds completely
  // (mutex.h).
  bool mutexes = true;
  Direction direction = Direction::kRegression;
  // Progression only: a node's h is computed when it is popped, and its
  // successors enter the open lists with their parent's (as LAMA does).
  bool lazy_evaluation = false;
  // Progression only: once a plan is found, if the search's work
  // (ForwardRelaxed::work) is still below this, weighted A* (w =
  // kImproveWeight) seeks a cheaper one with the rest. 0: never.
  uint64_t improve_work = 0;
  // Progression's greedy search only: after `landmarks_after` units of
  // work (ForwardRelaxed::work) without a plan, a restart with a second
  // pair of open lists ordered by the landmark count (landmarks.h), served
  // in turn with h's (LAMA's; forward_search.cc says why not at once).
  bool landmarks = false;
  uint64_t landmarks_after = 200000000;
};

// One PLAN call: its configuration, its budgets and the run's penalties.
struct SearchLimits : SearchConfig {
  Clock::time_point deadline = Clock::time_point::max();
  const Penalties* penalties = nullptr;
  // Calls of the world's functions and suggesters that missed the memo
  // (Task::world_calls), counted from the start of this search: a
  // deterministic measure of geometric work, where expansions are cheap
  // beside the motion planning behind them.
  uint64_t max_world_calls = UINT64_MAX;
  // Called with the expansions so far before each expansion (null: never):
  // the command line's progress line on a terminal, which throttles itself.
  const std::function<void(uint64_t)>* progress = nullptr;
  // Abstract steps whose refinement failed: each such instance costs that
  // much more where it would be the plan's first step (the node whose
  // preimage holds now), so a replan tries another order before it.
  const Penalties* first_penalties = nullptr;
  // Where the relaxed heuristic finds the root unreachable, stop after
  // this many expansions with PlanResult::root_unreachable (0: never).
  uint64_t unreachable_expansions = 0;
};

inline constexpr double kImproveWeight = 1.5;

struct PlanStep {
  StepInstance inst;
  Goal goal;  // g_i: what must hold after this step
};

enum class PlanStatus { kFound, kNoPlan, kExpansionLimit, kTimeout, kMemoryLimit };

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPlan;
  std::vector<PlanStep> steps;
  uint64_t expansions = 0;
  uint64_t generated = 0;
  double cost = 0;
  std::vector<std::string> explanation;  // why no plan (one reason per line)
  // kNoPlan: the search ran out of goals (or states), rather than trusting
  // a claim it cannot check; `prunings` names what cut the search on the
  // way, with counts. `judged`: one of them is a judgement, not a proof
  // (the dead-end test through operators that read the goal), so plan()
  // confirms the answer by a search without it.
  bool exhaustive = false;
  bool judged = false;
  // Stopped at SearchLimits::unreachable_expansions, the root unreachable.
  bool root_unreachable = false;
  std::vector<std::string> prunings;
};

PlanResult plan(Task& task, World& world, const Goal& root, const Levels& levels, const SearchLimits& limits);

// Iterated search: one search after another, each a stage (HPN's fallback
// stages, hpn_plan.cc; the dead-end test's confirmation, search.cc; the
// peephole's second try, hpn_postprocess.cc; progression's improvement,
// forward_search.cc). A stage's limits are `base` with another search,
// heuristic and weight.
SearchLimits restaged(const SearchLimits& base, SearchKind search, HeuristicKind heuristic, double weight);
// Folds a stage's result into the run's so far: the stage's counts include
// every stage before it, and its result replaces the run's when `adopt`
// (else the run keeps its own result, with the counts).
void fold_stage(PlanResult* run, PlanResult stage, bool adopt = true);

// The two searches behind plan(). progression_plan() is false, leaving *out
// alone, when the task does not ground (grounding.h).
PlanResult regression_plan(Task& task, World& world, const Goal& root, const Levels& levels,
                           const SearchLimits& limits);
bool progression_plan(Task& task, World& world, const Goal& root, const Levels& levels,
                      const SearchLimits& limits, PlanResult* out);

// Sets each step's g_i: `goal` regressed through the steps after it, from
// the last (Instantiator::preimage). False, leaving some g_i unset, when a
// step clobbers what a later one needs: then `steps` is no plan for `goal`.
// With `start` (the state the plan starts in), steps with conditional
// effects are regressed through what they do on the way
// (Instantiator::preimage_in). With `before`, also what must hold before the
// first step.
bool regress_step_goals(Instantiator& inst, const Goal& goal, const Levels& levels,
                        std::vector<PlanStep>* steps, const Store* start = nullptr, Goal* before = nullptr);

// Whether a budget of `limits` is spent after `expansions` and `world_calls`
// missed built-in calls; if so, says which in r's status and explanation.
bool budget_spent(const SearchLimits& limits, uint64_t expansions, uint64_t world_calls, PlanResult* r);
// "the expansion limit of N was reached", as budget_spent says it.
std::string expansion_limit_text(uint64_t max_expansions);
// Has limits.deadline passed? If so, r says so (the time part of budget_spent).
bool time_spent(const SearchLimits& limits, PlanResult* r);

}  // namespace hpn::planner
