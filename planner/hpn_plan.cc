// PLAN calls of an HPN frame: fallback stages, the flat try after a cycle,
// the flat confirmation of an abstract top-level no-plan.
#include "planner/hpn_plan.h"

#include <algorithm>
#include <vector>

namespace hpn::planner {

PlanResult FramePlanner::search(const Goal& goal, const Levels& levels, const SearchLimits& run_limits) {
  SearchLimits limits = run_limits;
  limits.dead_ends = opt_.dead_ends && levels.flat;
  // The stages: the run's search, then each fallback from the expansion
  // count it names (the flat one for flat PLAN calls only).
  std::vector<const HpnOptions::Fallback*> stages;
  if (opt_.fallback.after > 0) stages.push_back(&opt_.fallback);
  if (levels.flat && opt_.flat_fallback.after > 0) stages.push_back(&opt_.flat_fallback);
  PlanResult total;
  uint64_t spent = 0, share = 0;
  bool ran = false;
  for (size_t i = 0; i <= stages.size(); ++i) {
    SearchLimits stage =
        i == 0 ? limits
               : restaged(limits, stages[i - 1]->search, stages[i - 1]->heuristic, stages[i - 1]->weight);
    uint64_t until = i < stages.size() ? stages[i]->after : limits.max_expansions;
    // The last stage runs at least once: with no budget at all
    // (--max-expansions 0) the search itself says so, or that the goal holds.
    if (until <= spent && (ran || i < stages.size())) continue;
    bool last = until >= limits.max_expansions;
    stage.max_expansions = share = std::min(until, limits.max_expansions) - spent;
    // With a relaxed heuristic in a geometric world, a root it finds
    // unreachable (bodies each in another's way, over the candidates given)
    // stops the search early, and the world is asked for other candidates;
    // without any, the search runs on its whole share as before.
    if (world_.geometric() && stage.heuristic != HeuristicKind::kGoalCount)
      stage.unreachable_expansions = kUnreachableExpansions;
    fold_stage(&total, planner::plan(task_, world_, goal, levels, stage));
    for (int round = 0; total.root_unreachable; ++round) {
      SearchLimits again = stage;
      again.max_expansions = share - (total.expansions - spent);
      if (round >= kAlternativeRounds || !world_.offer_alternatives()) again.unreachable_expansions = 0;
      fold_stage(&total, planner::plan(task_, world_, goal, levels, again));
      for (auto& line : total.explanation) {  // the stage's share, not what was left of it
        if (line == expansion_limit_text(again.max_expansions)) line = expansion_limit_text(share);
      }
    }
    ran = true;
    spent = total.expansions;
    if (total.status != PlanStatus::kExpansionLimit || last) break;
  }
  if (total.status == PlanStatus::kExpansionLimit && share != limits.max_expansions) {
    // The call's budget, as the user gave it, not the last stage's share of it.
    for (auto& line : total.explanation) {
      if (line == expansion_limit_text(share)) line = expansion_limit_text(limits.max_expansions);
    }
  }
  return total;
}

PlanResult FramePlanner::plan(const Goal& goal, const Levels& alpha, int depth, const SearchLimits& limits,
                              bool* go_flat, Levels* planned) {
  *planned = alpha;
  planned->flat = alpha.flat || *go_flat;
  PlanResult p;
  if (*go_flat && !alpha.flat) {
    SearchLimits bounded = limits;
    bounded.max_expansions = std::min(limits.max_expansions, kCycleFlatExpansions);
    bounded.max_world_calls = kCycleFlatWorldCalls;
    p = search(goal, *planned, bounded);
    // A flat "no plan" proves little in a world whose suggesters answer
    // for the start state only: the frame's own level refines later. In a
    // symbolic world it is final (its judgements confirmed, search.cc).
    bool final_no_plan = p.status == PlanStatus::kNoPlan && !world_.geometric();
    if (!final_no_plan && (p.status == PlanStatus::kExpansionLimit || p.status == PlanStatus::kNoPlan)) {
      stats_.expansions += p.expansions;
      planned->flat = false;
      *go_flat = false;
      p = search(goal, *planned, limits);
    }
  } else {
    p = search(goal, *planned, limits);
  }
  if (p.status == PlanStatus::kNoPlan && depth == 0 && !planned->flat && abstract(task_.module, *planned)) {
    // No plan for the top goal at abstract levels proves none at all only
    // where abstraction is a relaxation; it is not where a literal only a
    // side effect sets is reached through a precondition left to a finer
    // level. A flat search decides.
    Levels flat = *planned;
    flat.flat = true;
    PlanResult q = search(goal, flat, limits);
    q.expansions += p.expansions;
    if (q.status == PlanStatus::kFound) *planned = flat;
    if (q.status != PlanStatus::kFound && q.status != PlanStatus::kNoPlan) {
      q.explanation.insert(q.explanation.begin(),
                           "no plan at the abstract levels, and a flat search, which may find one they "
                           "cannot, stopped:");
    }
    p = std::move(q);
  }
  return p;
}

}  // namespace hpn::planner
