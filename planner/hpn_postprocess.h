// What HPN does to a plan PLAN found before it runs it: the peephole (a
// flat plan for the same goal, on a small budget, in place of one with
// abstract steps), action elimination of a concrete plan's redundant steps,
// and serialization of an abstract plan (docs/planner.md).
#pragma once
#include "planner/hpn.h"
#include "planner/search.h"

namespace hpn::planner {

class PostProcessor {
 public:
  PostProcessor(Task& task, World& world, const HpnOptions& opt, RunStats& stats, Penalties& first_penalties)
      : task_(task), world_(world), opt_(opt), stats_(stats), first_penalties_(first_penalties) {}

  // Post-processes `p`, planned at `planned` for `goal` (with `world_calls`
  // new built-in calls), recording the peephole's try in `node`. Returns
  // the levels the plan is now for; `*adopted` when the peephole's flat
  // plan replaced it (tried only with `try_peephole`).
  Levels run(const Goal& goal, const Levels& planned, const SearchLimits& limits, uint64_t world_calls,
             bool try_peephole, PlanResult& p, TreeNode& node, bool* adopted);

  // The peephole's budget: as many expansions and world calls (new
  // built-in calls: suggesters and motion planning, the cost of a geometric
  // search) as the abstract plan took, and at least these many.
  static constexpr uint64_t kPeepholeExpansions = 10000;
  static constexpr uint64_t kPeepholeWorldCalls = 20;
  static constexpr double kPeepholeWeight = 1.5;  // its second, informed try

 private:
  // A flat plan for `goal` from the state as it is, sought when `p` found
  // at `alpha` has abstract steps: HPN's commitments to an abstract order
  // can cost steps (the Sussman anomaly), which a flat plan does not pay.
  // Found within the budget, it replaces `p` and true is returned.
  bool peephole(const Goal& goal, const Levels& alpha, const SearchLimits& limits, uint64_t world_calls,
                PlanResult& p, TreeNode& node);

  Task& task_;
  World& world_;
  const HpnOptions& opt_;
  RunStats& stats_;
  Penalties& first_penalties_;
};

}  // namespace hpn::planner
