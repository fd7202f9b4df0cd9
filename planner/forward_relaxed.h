// The relaxed heuristics of the forward search, on a ground task
// (grounding.h): h_max, h_add and h_FF from one relaxed exploration forward from
// the state (Bonet and Geffner's HSP; Hoffmann and Nebel's FF), which prices
// every fact at once, Dijkstra-style, and stops once the goal's facts are
// priced. h_FF's relaxed plan also names the preferred (helpful) actions: its
// actions applicable in the state.
#pragma once
#include <cstdint>
#include <functional>
#include <queue>
#include <vector>

#include "planner/grounding.h"
#include "planner/heuristic.h"

namespace hpn::planner {

class ForwardRelaxed : public StateHeuristic {
 public:
  // With `unit_costs`, every action is priced 1, whatever it costs (for a
  // greedy search, as lama-first's heuristics are: docs/planner.md).
  ForwardRelaxed(const GroundTask& task, HeuristicKind kind, bool unit_costs = false);

  // The estimate for the state (a bitset over the task's facts):
  // kInfiniteCost when the goal is unreachable even ignoring what actions
  // undo. With `preferred`, also the relaxed plan's actions applicable in
  // the state, in ascending order.
  double estimate(const uint64_t* state, std::vector<uint32_t>* preferred) override;
  // The work done so far: facts and actions touched, a deterministic
  // measure of time (about 10^8 a second here).
  uint64_t work() const override { return work_; }
  // The goal's facts the relaxed exploration from the state does not reach.
  std::vector<uint32_t> unreachable_goal(const uint64_t* state) override;

 private:
  static bool has(const uint64_t* state, uint32_t f) { return (state[f / 64] >> (f % 64)) & 1; }
  // Prices facts from the state until every goal fact is priced or nothing
  // more is reachable; false in the latter case.
  bool explore(const uint64_t* state);
  double relaxed_plan(const uint64_t* state, std::vector<uint32_t>* preferred);

  const GroundTask& t_;
  HeuristicKind kind_;
  // The task in flat arrays of relaxed units (an action, or one of its
  // conditional effects: owner gives the action): by fact, the units
  // needing it (watch from watch_begin[f] to watch_begin[f + 1]); by unit,
  // its adds and preconditions likewise, its precondition count and its
  // action's cost.
  struct Units {
    std::vector<uint32_t> watch, watch_begin, adds, add_begin, pres, pre_begin, pre_count, owner;
    std::vector<double> action_cost;
    std::vector<uint32_t> no_pre;  // units without preconditions
  } u_;
  static constexpr uint32_t kNoAction = kRuleUnit;  // the owner of a derived fluent's rule
  std::vector<bool> free_;                          // by fact: priced 0 in every state
  std::vector<bool> is_goal_;                       // by fact
  // One exploration's prices, and its queue: facts by integer price in
  // buckets while every action costs a whole number up to kMaxBucketCost
  // (`integral_`), else in a heap.
  struct Pending {
    double value = 0;    // the sum or max of its priced preconditions' prices
    uint32_t unsat = 0;  // its preconditions not priced yet
  };
  struct Prices {
    std::vector<double> cost;                    // by fact
    std::vector<int32_t> best;                   // by fact: its cheapest achiever (a unit)
    std::vector<bool> done;                      // by fact: priced for good
    std::vector<Pending> pending;                // by unit
    std::vector<std::vector<uint32_t>> buckets;  // facts queued, by integer price
    size_t head = 0;                             // the next of the bucket being priced
    using Entry = std::pair<double, uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  } p_;
  static constexpr double kMaxBucketCost = 100;
  static constexpr double kMaxBuckets = 1 << 16;  // integral prices queued by bucket below it
  bool integral_ = true;
  // relaxed_plan()'s marks.
  struct Marks {
    std::vector<uint32_t> stack;  // scratch
    std::vector<bool> unit;       // by unit: in the relaxed plan
    std::vector<bool> action;     // by action: priced in the relaxed plan
    std::vector<uint32_t> plan;   // the marked units
  } rp_;
  uint64_t work_ = 0;
};

}  // namespace hpn::planner
