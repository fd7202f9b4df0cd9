// The forward relaxed exploration and the relaxed plan.
#include "planner/forward_relaxed.h"

#include <algorithm>
#include <memory>

namespace hpn::planner {

ForwardRelaxed::ForwardRelaxed(const GroundTask& task, HeuristicKind kind, bool unit_costs)
    : t_(task), kind_(kind), is_goal_(task.facts.size(), false) {
  p_.cost.resize(task.facts.size());
  p_.best.resize(task.facts.size());
  p_.done.resize(task.facts.size());
  rp_.action.assign(task.actions.size(), false);
  for (uint32_t g : task.goal) is_goal_[g] = true;
  for (const auto& a : task.actions) {
    double c = unit_costs ? 1 : a.inst.cost;
    // Buckets by price are scanned one by one: only for small prices (an IPC
    // parcprinter instance's costs in the hundreds of thousands spent 98% of
    // its time skipping empty buckets).
    integral_ =
        integral_ && c >= 0 && c <= kMaxBucketCost && c == static_cast<double>(static_cast<int64_t>(c));
  }
  // The relaxed units (grounding.h). The rules of derived fluents are
  // units of no cost and no action. A derived fact for false is free
  // (priced 0): what makes a rule fail is not relaxed, and a free fact never
  // makes a state a dead end it is not.
  std::vector<std::vector<uint32_t>> watchers(task.facts.size());
  u_.add_begin.push_back(0);
  u_.pre_begin.push_back(0);
  for_each_relaxed_unit(
      task, [&](uint32_t a, const std::vector<uint32_t>& pre, const uint32_t* add, size_t adds) {
        auto u = static_cast<uint32_t>(u_.owner.size());
        u_.owner.push_back(a);
        if (pre.empty()) u_.no_pre.push_back(u);
        for (uint32_t f : pre) watchers[f].push_back(u);
        u_.pre_count.push_back(static_cast<uint32_t>(pre.size()));
        u_.pres.insert(u_.pres.end(), pre.begin(), pre.end());
        u_.pre_begin.push_back(static_cast<uint32_t>(u_.pres.size()));
        u_.action_cost.push_back(a == kNoAction ? 0 : unit_costs ? 1 : task.actions[a].inst.cost);
        u_.adds.insert(u_.adds.end(), add, add + adds);
        u_.add_begin.push_back(static_cast<uint32_t>(u_.adds.size()));
      });
  free_.assign(task.facts.size(), false);
  for (const auto& d : task.derived) {
    if (d.fails >= 0) free_[static_cast<uint32_t>(d.fails)] = true;
  }
  p_.pending.resize(u_.owner.size());
  rp_.unit.assign(u_.owner.size(), false);
  u_.watch_begin.push_back(0);
  for (const auto& w : watchers) {
    u_.watch.insert(u_.watch.end(), w.begin(), w.end());
    u_.watch_begin.push_back(static_cast<uint32_t>(u_.watch.size()));
  }
}

// Facts are priced in order of price: from buckets by integer price when
// every action's cost is a small whole number (PDDL's unit costs), else
// from a heap.
bool ForwardRelaxed::explore(const uint64_t* state) {
  std::fill(p_.cost.begin(), p_.cost.end(), kInfiniteCost);
  std::fill(p_.best.begin(), p_.best.end(), -1);
  std::fill(p_.done.begin(), p_.done.end(), false);
  for (size_t a = 0; a < p_.pending.size(); ++a) p_.pending[a] = Pending{0.0, u_.pre_count[a]};
  for (auto& b : p_.buckets) b.clear();
  work_ += t_.facts.size() + u_.owner.size();
  size_t queued = 0;
  auto enqueue = [&](double c, uint32_t f) {
    ++queued;
    // h_add's sums can double with every layer (2^28 on 28 layers): a price
    // past the buckets goes to the heap, after every bucket.
    if (!integral_ || c >= kMaxBuckets) {
      p_.heap.emplace(c, f);
      return;
    }
    size_t i = static_cast<size_t>(c);
    if (i >= p_.buckets.size()) p_.buckets.resize(i + 1);
    p_.buckets[i].push_back(f);
  };
  // An action reached at `value` (its preconditions' sum or max): its adds
  // at that price plus its cost.
  auto reach = [&](uint32_t a, double value) {
    double c = value + u_.action_cost[a];
    for (uint32_t i = u_.add_begin[a]; i < u_.add_begin[a + 1]; ++i) {
      uint32_t e = u_.adds[i];
      if (c < p_.cost[e]) {
        p_.cost[e] = c;
        p_.best[e] = static_cast<int32_t>(a);
        enqueue(c, e);
      }
    }
  };
  for (uint32_t f = 0; f < t_.facts.size(); ++f) {
    if (has(state, f) || free_[f]) {
      p_.cost[f] = 0;
      enqueue(0, f);
    }
  }
  for (uint32_t a : u_.no_pre) reach(a, 0);
  size_t goal_left = 0;
  for (uint32_t g : t_.goal) goal_left += !has(state, g);
  size_t bucket = 0;
  p_.head = 0;
  const bool max = kind_ == HeuristicKind::kHmax;
  while (queued > 0 && goal_left > 0) {
    uint32_t f;
    if (integral_) {
      while (bucket < p_.buckets.size() && p_.head == p_.buckets[bucket].size()) {
        ++bucket;
        p_.head = 0;
      }
    }
    if (integral_ && bucket < p_.buckets.size()) {
      f = p_.buckets[bucket][p_.head++];
    } else {
      f = p_.heap.top().second;
      p_.heap.pop();
    }
    --queued;
    if (p_.done[f]) continue;
    p_.done[f] = true;
    double c = p_.cost[f];
    if (is_goal_[f] && !has(state, f)) --goal_left;
    work_ += u_.watch_begin[f + 1] - u_.watch_begin[f];
    for (uint32_t i = u_.watch_begin[f]; i < u_.watch_begin[f + 1]; ++i) {
      Pending& p = p_.pending[u_.watch[i]];
      p.value = max ? std::max(p.value, c) : p.value + c;
      if (--p.unsat == 0) reach(u_.watch[i], p.value);
    }
  }
  while (!p_.heap.empty()) p_.heap.pop();
  return goal_left == 0;
}

double ForwardRelaxed::estimate(const uint64_t* state, std::vector<uint32_t>* preferred) {
  if (preferred) preferred->clear();
  if (!explore(state)) return kInfiniteCost;
  if (kind_ == HeuristicKind::kHff || preferred) {
    double h = relaxed_plan(state, preferred);
    if (kind_ == HeuristicKind::kHff) return h;
  }
  double h = 0;
  for (uint32_t g : t_.goal) h = kind_ == HeuristicKind::kHmax ? std::max(h, p_.cost[g]) : h + p_.cost[g];
  return h;
}

double ForwardRelaxed::relaxed_plan(const uint64_t* state, std::vector<uint32_t>* preferred) {
  double h = 0;
  rp_.stack.assign(t_.goal.begin(), t_.goal.end());
  rp_.plan.clear();
  while (!rp_.stack.empty()) {
    uint32_t f = rp_.stack.back();
    rp_.stack.pop_back();
    int32_t best = p_.best[f];
    if (has(state, f) || best < 0) continue;
    auto u = static_cast<uint32_t>(best);
    if (rp_.unit[u]) continue;
    rp_.unit[u] = true;
    rp_.plan.push_back(u);
    // An action counts once, however many of its effects the plan uses.
    const uint32_t a = u_.owner[u];
    if (a != kNoAction && !rp_.action[a]) {
      h += u_.action_cost[u];
      rp_.action[a] = true;
    }
    for (uint32_t i = u_.pre_begin[u]; i < u_.pre_begin[u + 1]; ++i) rp_.stack.push_back(u_.pres[i]);
  }
  for (uint32_t u : rp_.plan) {
    rp_.unit[u] = false;
    uint32_t a = u_.owner[u];
    if (a == kNoAction || !rp_.action[a]) continue;
    rp_.action[a] = false;
    if (!preferred) continue;
    const auto& pre = t_.actions[a].pre;
    if (std::all_of(pre.begin(), pre.end(), [&](uint32_t p) { return has(state, p); }))
      preferred->push_back(a);
  }
  if (preferred) std::sort(preferred->begin(), preferred->end());
  return h;
}

std::vector<uint32_t> ForwardRelaxed::unreachable_goal(const uint64_t* state) {
  explore(state);
  std::vector<uint32_t> out;
  for (uint32_t g : t_.goal) {
    if (p_.cost[g] == kInfiniteCost) out.push_back(g);
  }
  return out;
}

std::unique_ptr<StateHeuristic> make_hmax_progression(const GroundTask& task, bool unit_costs) {
  return std::make_unique<ForwardRelaxed>(task, HeuristicKind::kHmax, unit_costs);
}
std::unique_ptr<StateHeuristic> make_hadd_progression(const GroundTask& task, bool unit_costs) {
  return std::make_unique<ForwardRelaxed>(task, HeuristicKind::kHadd, unit_costs);
}
std::unique_ptr<StateHeuristic> make_hff_progression(const GroundTask& task, bool unit_costs) {
  return std::make_unique<ForwardRelaxed>(task, HeuristicKind::kHff, unit_costs);
}

}  // namespace hpn::planner
