// The forward relaxed exploration and the relaxed plan.
#include "planner/forward_relaxed.h"

#include <algorithm>
#include <memory>

namespace hpn::planner {

ForwardRelaxed::ForwardRelaxed(const GroundTask& task, HeuristicKind kind, bool unit_costs)
    : t_(task),
      kind_(kind),
      cost_(task.facts.size()),
      best_(task.facts.size()),
      done_(task.facts.size()),
      marked_action_(task.actions.size(), false),
      is_goal_(task.facts.size(), false) {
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
  add_begin_.push_back(0);
  pre_begin_.push_back(0);
  for_each_relaxed_unit(
      task, [&](uint32_t a, const std::vector<uint32_t>& pre, const uint32_t* add, size_t adds) {
        auto u = static_cast<uint32_t>(owner_.size());
        owner_.push_back(a);
        if (pre.empty()) no_pre_.push_back(u);
        for (uint32_t f : pre) watchers[f].push_back(u);
        pre_count_.push_back(static_cast<uint32_t>(pre.size()));
        pres_.insert(pres_.end(), pre.begin(), pre.end());
        pre_begin_.push_back(static_cast<uint32_t>(pres_.size()));
        action_cost_.push_back(a == kNoAction ? 0 : unit_costs ? 1 : task.actions[a].inst.cost);
        adds_.insert(adds_.end(), add, add + adds);
        add_begin_.push_back(static_cast<uint32_t>(adds_.size()));
      });
  free_.assign(task.facts.size(), false);
  for (const auto& d : task.derived) {
    if (d.fails >= 0) free_[static_cast<uint32_t>(d.fails)] = true;
  }
  pending_.resize(owner_.size());
  marked_.assign(owner_.size(), false);
  watch_begin_.push_back(0);
  for (const auto& w : watchers) {
    watch_.insert(watch_.end(), w.begin(), w.end());
    watch_begin_.push_back(static_cast<uint32_t>(watch_.size()));
  }
}

// Facts are priced in order of price: from buckets by integer price when
// every action's cost is a small whole number (PDDL's unit costs), else
// from a heap.
bool ForwardRelaxed::explore(const uint64_t* state) {
  std::fill(cost_.begin(), cost_.end(), kInfiniteCost);
  std::fill(best_.begin(), best_.end(), -1);
  std::fill(done_.begin(), done_.end(), false);
  for (size_t a = 0; a < pending_.size(); ++a) pending_[a] = Pending{0.0, pre_count_[a]};
  for (auto& b : buckets_) b.clear();
  work_ += t_.facts.size() + owner_.size();
  size_t queued = 0;
  auto enqueue = [&](double c, uint32_t f) {
    ++queued;
    // h_add's sums can double with every layer (2^28 on 28 layers): a price
    // past the buckets goes to the heap, after every bucket.
    if (!integral_ || c >= kMaxBuckets) {
      heap_.emplace(c, f);
      return;
    }
    size_t i = static_cast<size_t>(c);
    if (i >= buckets_.size()) buckets_.resize(i + 1);
    buckets_[i].push_back(f);
  };
  // An action reached at `value` (its preconditions' sum or max): its adds
  // at that price plus its cost.
  auto reach = [&](uint32_t a, double value) {
    double c = value + action_cost_[a];
    for (uint32_t i = add_begin_[a]; i < add_begin_[a + 1]; ++i) {
      uint32_t e = adds_[i];
      if (c < cost_[e]) {
        cost_[e] = c;
        best_[e] = static_cast<int32_t>(a);
        enqueue(c, e);
      }
    }
  };
  for (uint32_t f = 0; f < t_.facts.size(); ++f) {
    if (has(state, f) || free_[f]) {
      cost_[f] = 0;
      enqueue(0, f);
    }
  }
  for (uint32_t a : no_pre_) reach(a, 0);
  size_t goal_left = 0;
  for (uint32_t g : t_.goal) goal_left += !has(state, g);
  size_t bucket = 0;
  head_ = 0;
  const bool max = kind_ == HeuristicKind::kHmax;
  while (queued > 0 && goal_left > 0) {
    uint32_t f;
    if (integral_) {
      while (bucket < buckets_.size() && head_ == buckets_[bucket].size()) {
        ++bucket;
        head_ = 0;
      }
    }
    if (integral_ && bucket < buckets_.size()) {
      f = buckets_[bucket][head_++];
    } else {
      f = heap_.top().second;
      heap_.pop();
    }
    --queued;
    if (done_[f]) continue;
    done_[f] = true;
    double c = cost_[f];
    if (is_goal_[f] && !has(state, f)) --goal_left;
    work_ += watch_begin_[f + 1] - watch_begin_[f];
    for (uint32_t i = watch_begin_[f]; i < watch_begin_[f + 1]; ++i) {
      Pending& p = pending_[watch_[i]];
      p.value = max ? std::max(p.value, c) : p.value + c;
      if (--p.unsat == 0) reach(watch_[i], p.value);
    }
  }
  while (!heap_.empty()) heap_.pop();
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
  for (uint32_t g : t_.goal) h = kind_ == HeuristicKind::kHmax ? std::max(h, cost_[g]) : h + cost_[g];
  return h;
}

double ForwardRelaxed::relaxed_plan(const uint64_t* state, std::vector<uint32_t>* preferred) {
  double h = 0;
  stack_.assign(t_.goal.begin(), t_.goal.end());
  plan_.clear();
  while (!stack_.empty()) {
    uint32_t f = stack_.back();
    stack_.pop_back();
    int32_t best = best_[f];
    if (has(state, f) || best < 0) continue;
    auto u = static_cast<uint32_t>(best);
    if (marked_[u]) continue;
    marked_[u] = true;
    plan_.push_back(u);
    // An action counts once, however many of its effects the plan uses.
    const uint32_t a = owner_[u];
    if (a != kNoAction && !marked_action_[a]) {
      h += action_cost_[u];
      marked_action_[a] = true;
    }
    for (uint32_t i = pre_begin_[u]; i < pre_begin_[u + 1]; ++i) stack_.push_back(pres_[i]);
  }
  for (uint32_t u : plan_) {
    marked_[u] = false;
    uint32_t a = owner_[u];
    if (a == kNoAction || !marked_action_[a]) continue;
    marked_action_[a] = false;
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
    if (cost_[g] == kInfiniteCost) out.push_back(g);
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
