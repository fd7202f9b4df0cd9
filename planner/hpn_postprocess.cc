// The peephole, action elimination and serialization of a frame's plan.
#include "planner/hpn_postprocess.h"

#include <algorithm>
#include <vector>

#include "planner/action_elimination.h"
#include "planner/serialize.h"

namespace hpn::planner {

Levels PostProcessor::run(const Goal& goal, const Levels& planned, const SearchLimits& limits,
                          uint64_t world_calls, bool try_peephole, PlanResult& p, TreeNode& node,
                          bool* adopted) {
  Levels used = planned;
  *adopted = try_peephole && peephole(goal, planned, limits, world_calls, p, node);
  if (*adopted) used.flat = true;
  const ir::Module& m = task_.module;
  std::vector<bool> concrete_ops(m.operators.size());
  for (size_t o = 0; o < concrete_ops.size(); ++o)
    concrete_ops[o] = concrete(m, used, ir::OperatorId(static_cast<uint32_t>(o)));
  if (opt_.eliminate)
    eliminate_redundant_steps(task_, world_, goal, used, concrete_ops, &p.steps, limits.deadline);
  auto any_abstract = [&] {
    return std::any_of(p.steps.begin(), p.steps.end(),
                       [&](const PlanStep& st) { return !concrete_ops[st.inst.op.index()]; });
  };
  if (opt_.eliminate && any_abstract())
    drop_unneeded_steps(task_, world_, goal, used, &p.steps, limits.deadline);
  if (opt_.serialize && !used.flat && any_abstract())
    serialize_steps(task_, world_, goal, used, &first_penalties_, &p.steps);
  return used;
}

bool PostProcessor::peephole(const Goal& goal, const Levels& alpha, const SearchLimits& limits,
                             uint64_t world_calls, PlanResult& p, TreeNode& node) {
  if (!opt_.peephole || alpha.flat || p.steps.size() < 2) return false;
  bool any_abstract = false;
  for (const auto& st : p.steps) any_abstract = any_abstract || !concrete(task_.module, alpha, st.inst.op);
  if (!any_abstract) return false;
  Levels flat = alpha;
  flat.flat = true;
  SearchLimits budget = limits;
  budget.max_expansions = std::min(limits.max_expansions, std::max(kPeepholeExpansions, p.expansions));
  budget.max_world_calls = std::max(kPeepholeWorldCalls, world_calls);
  auto t0 = Clock::now();
  PlanResult q = plan(task_, world_, goal, flat, budget);
  if (q.status == PlanStatus::kExpansionLimit && opt_.fallback.after > 0) {
    // With the default search, a second try on the same budget: weighted
    // A* (w = 1.5) on h_FF, which finds a short flat plan where A* on goal
    // count spends the budget on a plateau (9 blocks: 30,407 expansions
    // against 2,690, for 20 steps where the optimum is 18).
    SearchLimits informed = restaged(budget, SearchKind::kWastar, HeuristicKind::kHff, kPeepholeWeight);
    fold_stage(&q, plan(task_, world_, goal, flat, informed));
  }
  PeepholeStats& ps = stats_.peephole;
  ++ps.plans;
  ps.expansions += q.expansions;
  ps.seconds += std::chrono::duration<double>(Clock::now() - t0).count();
  stats_.expansions += q.expansions;
  node.peephole_expansions += q.expansions;
  if (q.status != PlanStatus::kFound) {
    node.peephole = PeepholeResult::kNone;
    return false;
  }
  node.peephole = PeepholeResult::kAdopted;
  ++ps.adopted;
  p = std::move(q);
  return true;
}

}  // namespace hpn::planner
