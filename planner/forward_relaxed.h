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
  // conditional effects: owner_ gives the action): by fact, the units
  // needing it (watch_ from watch_begin_[f] to watch_begin_[f + 1]); by
  // unit, its adds and preconditions likewise, its precondition count and
  // its action's cost.
  std::vector<uint32_t> watch_, watch_begin_, adds_, add_begin_, pres_, pre_begin_, pre_count_, owner_;
  std::vector<double> action_cost_;
  std::vector<uint32_t> no_pre_;                    // units without preconditions
  static constexpr uint32_t kNoAction = kRuleUnit;  // the owner of a derived fluent's rule
  std::vector<bool> free_;                          // by fact: priced 0 in every state
  std::vector<double> cost_;                        // by fact
  std::vector<int32_t> best_;                       // by fact: its cheapest achiever (a unit)
  std::vector<bool> done_;                          // by fact: priced for good
  struct Pending {
    double value = 0;    // the sum or max of its priced preconditions' prices
    uint32_t unsat = 0;  // its preconditions not priced yet
  };
  std::vector<Pending> pending_;     // by unit
  std::vector<uint32_t> stack_;      // scratch of relaxed_plan()
  std::vector<bool> marked_;         // by unit: in the relaxed plan
  std::vector<bool> marked_action_;  // by action: priced in the relaxed plan
  std::vector<uint32_t> plan_;       // the marked units
  std::vector<bool> is_goal_;        // by fact
  uint64_t work_ = 0;
  static constexpr double kMaxBucketCost = 100;
  static constexpr double kMaxBuckets = 1 << 16;  // integral prices queued by bucket below it
  bool integral_ = true;                          // every action costs a whole number up to that
  std::vector<std::vector<uint32_t>> buckets_;    // facts queued, by integer price
  size_t head_ = 0;                               // the next of the bucket being priced
  using Entry = std::pair<double, uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;  // otherwise
};

}  // namespace hpn::planner
