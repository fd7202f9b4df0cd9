// The relaxed heuristics: the lazily built AND/OR graph of literals and the
// instances achieving them, its costs, and the relaxed plan.
#include "planner/relaxed_heuristic.h"

#include <algorithm>
#include <queue>
#include <unordered_map>

namespace hpn::planner {
namespace {

class RelaxedHeuristic : public Heuristic {
 public:
  RelaxedHeuristic(RelaxedKind kind, Task& task, World& world, const Levels& levels, const Goal& root,
                   InstanceCache& instances)
      : kind_(kind), task_(task), world_(world), levels_(levels), root_(root), cache_(instances) {}

  double estimate(const Goal& g) override {
    scratch_.clear();
    for (size_t i = 0; i < g.size(); ++i) scratch_.push_back(fact(g.lits()[i]));
    if (!pending_.empty()) extend();
    if (kind_ == RelaxedKind::kFF) return relaxed_plan(scratch_);
    double h = 0;
    for (uint32_t f : scratch_) {
      double c = facts_[f].cost;
      h = kind_ == RelaxedKind::kMax ? std::max(h, c) : h + c;
    }
    return h;
  }

  bool helpful(Lit lit, const StepInstance& s) const override {
    auto it = index_.find(lit.packed());
    if (it == index_.end()) return false;
    int32_t b = facts_[it->second].best;
    if (b < 0) return false;
    const RInst& r = insts_[static_cast<size_t>(b)];
    return r.op == s.op && r.env == s.env;
  }

 private:
  struct Fact {
    uint64_t lit;
    double cost = kInfiniteCost;
    int32_t best = -1;   // the instance that gives `cost`, if any
    bool holds = false;  // in the start state
    bool cut = false;    // not expanded: the instance budget was spent
    std::vector<uint32_t> watchers;  // new instances with this precondition (while settling)
  };
  struct RInst {
    ir::OperatorId op;
    std::vector<ValueId> env;
    double cost = 1;
    uint32_t target = 0;
    std::vector<uint32_t> pres;  // distinct facts
    uint32_t unsat = 0;
    double acc = 0;
  };

  uint32_t fact(uint64_t lit) {
    auto [it, fresh] = index_.try_emplace(lit, static_cast<uint32_t>(facts_.size()));
    if (fresh) {
      Fact f;
      f.lit = lit;
      f.holds = task_.holds(Lit::unpack(lit), world_);
      if (f.holds) f.cost = 0;
      facts_.push_back(std::move(f));
      if (!facts_.back().holds) pending_.push_back(it->second);
    }
    return it->second;
  }

  // Expands every pending literal (and what its achievers need), then
  // settles the costs of the new facts with a generalized Dijkstra.
  void extend() {
    // Facts before settled_ have their final cost: their achievers were all
    // expanded, and so (transitively) were the achievers of what they need.
    const uint32_t first_fact = settled_;
    const size_t first_inst = insts_.size();
    for (size_t next = 0; next < pending_.size(); ++next) {
      uint32_t f = pending_[next];
      if (insts_.size() >= kRelaxedInstanceBudget) {
        facts_[f].cut = true;
        continue;
      }
      Lit lit = Lit::unpack(facts_[f].lit);
      for (ir::OperatorId op : cache_.achievers(task_.atoms.fluent(lit.atom))) {
        cache_.instances(op, lit, root_, [&](StepInstance& s) {
          RInst r;
          r.op = s.op;
          r.env = s.env;
          r.cost = s.cost;
          r.target = f;
          for (const auto& [level, p] : s.pres) {
            if (!levels_.active(op, level)) continue;
            uint32_t pf = fact(p.packed());
            if (std::find(r.pres.begin(), r.pres.end(), pf) == r.pres.end()) r.pres.push_back(pf);
          }
          insts_.push_back(std::move(r));
        });
      }
    }
    pending_.clear();
    settle(first_fact, first_inst);
    settled_ = static_cast<uint32_t>(facts_.size());
  }

  void settle(uint32_t first_fact, size_t first_inst) {
    using Entry = std::pair<double, uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
    auto relax = [&](uint32_t target, double c, size_t inst) {
      if (c < facts_[target].cost) {
        facts_[target].cost = c;
        facts_[target].best = static_cast<int32_t>(inst);
        queue.push({c, target});
      }
    };
    for (uint32_t f = first_fact; f < facts_.size(); ++f) {
      if (facts_[f].holds) {
        facts_[f].cost = 0;
        queue.push({0.0, f});
      } else if (facts_[f].cut) {
        facts_[f].cost = 1;
        queue.push({1.0, f});
      }
    }
    for (size_t i = first_inst; i < insts_.size(); ++i) {
      RInst& r = insts_[i];
      bool dead = false;
      for (uint32_t p : r.pres) {
        if (p < first_fact) {
          if (facts_[p].cost == kInfiniteCost) dead = true;
          r.acc = combine(r.acc, facts_[p].cost);
        } else {
          ++r.unsat;
          facts_[p].watchers.push_back(static_cast<uint32_t>(i));
        }
      }
      if (dead) r.unsat = UINT32_MAX;  // never fires
      if (r.unsat == 0) relax(r.target, r.cost + r.acc, i);
    }
    while (!queue.empty()) {
      auto [c, f] = queue.top();
      queue.pop();
      if (c > facts_[f].cost) continue;
      std::vector<uint32_t> watchers;
      watchers.swap(facts_[f].watchers);  // each fact is settled once
      for (uint32_t i : watchers) {
        RInst& r = insts_[i];
        if (r.unsat == UINT32_MAX) continue;
        r.acc = combine(r.acc, c);
        if (--r.unsat == 0) relax(r.target, r.cost + r.acc, i);
      }
    }
    for (uint32_t f = first_fact; f < facts_.size(); ++f) std::vector<uint32_t>().swap(facts_[f].watchers);
  }

  double combine(double acc, double c) const { return kind_ == RelaxedKind::kMax ? std::max(acc, c) : acc + c; }

  // The distinct instances of the relaxed plan, by their cost.
  double relaxed_plan(const std::vector<uint32_t>& goal) {
    ++mark_;
    if (fact_mark_.size() < facts_.size()) fact_mark_.resize(facts_.size(), 0);
    if (inst_mark_.size() < insts_.size()) inst_mark_.resize(insts_.size(), 0);
    double h = 0;
    stack_.clear();
    for (uint32_t f : goal) {
      if (facts_[f].cost == kInfiniteCost) return kInfiniteCost;
      if (facts_[f].cost > 0) stack_.push_back(f);
    }
    while (!stack_.empty()) {
      uint32_t f = stack_.back();
      stack_.pop_back();
      if (fact_mark_[f] == mark_) continue;
      fact_mark_[f] = mark_;
      int32_t b = facts_[f].best;
      if (b < 0) {  // cut by the budget: its fallback price
        h += facts_[f].cost;
        continue;
      }
      if (inst_mark_[static_cast<size_t>(b)] == mark_) continue;
      inst_mark_[static_cast<size_t>(b)] = mark_;
      const RInst& r = insts_[static_cast<size_t>(b)];
      h += r.cost;
      for (uint32_t p : r.pres) {
        if (facts_[p].cost > 0) stack_.push_back(p);
      }
    }
    return h;
  }

  RelaxedKind kind_;
  Task& task_;
  World& world_;
  const Levels& levels_;
  const Goal& root_;
  InstanceCache& cache_;
  std::unordered_map<uint64_t, uint32_t> index_;  // literal -> fact
  std::vector<Fact> facts_;
  std::vector<RInst> insts_;
  std::vector<uint32_t> pending_;  // new facts not holding now, to expand
  std::vector<uint32_t> scratch_, stack_;
  std::vector<uint32_t> fact_mark_, inst_mark_;
  uint32_t mark_ = 0;
  uint32_t settled_ = 0;  // facts before this have their final cost
};

}  // namespace

std::unique_ptr<Heuristic> make_relaxed_heuristic(RelaxedKind kind, Task& task, World& world,
                                                  const Levels& levels, const Goal& root,
                                                  InstanceCache& instances) {
  return std::make_unique<RelaxedHeuristic>(kind, task, world, levels, root, instances);
}

bool parse_heuristic(const std::string& name, HeuristicKind* out) {
  if (name == "goal-count") *out = HeuristicKind::kGoalCount;
  else if (name == "hmax") *out = HeuristicKind::kHmax;
  else if (name == "hadd") *out = HeuristicKind::kHadd;
  else if (name == "hff") *out = HeuristicKind::kHff;
  else return false;
  return true;
}

const char* heuristic_name(HeuristicKind k) {
  switch (k) {
    case HeuristicKind::kGoalCount: return "goal-count";
    case HeuristicKind::kHmax: return "hmax";
    case HeuristicKind::kHadd: return "hadd";
    case HeuristicKind::kHff: return "hff";
  }
  return "?";
}

bool parse_search(const std::string& name, SearchKind* out) {
  if (name == "astar") *out = SearchKind::kAstar;
  else if (name == "wastar") *out = SearchKind::kWastar;
  else if (name == "gbfs") *out = SearchKind::kGbfs;
  else return false;
  return true;
}

const char* search_name(SearchKind k) {
  switch (k) {
    case SearchKind::kAstar: return "astar";
    case SearchKind::kWastar: return "wastar";
    case SearchKind::kGbfs: return "gbfs";
  }
  return "?";
}

std::unique_ptr<Heuristic> make_heuristic(HeuristicKind kind, Task& task, World& world, const Levels& levels,
                                          const Goal& root, InstanceCache& instances) {
  switch (kind) {
    case HeuristicKind::kGoalCount: return make_goal_count_heuristic(task, world);
    case HeuristicKind::kHmax: return make_relaxed_heuristic(RelaxedKind::kMax, task, world, levels, root, instances);
    case HeuristicKind::kHadd: return make_relaxed_heuristic(RelaxedKind::kAdd, task, world, levels, root, instances);
    case HeuristicKind::kHff: return make_relaxed_heuristic(RelaxedKind::kFF, task, world, levels, root, instances);
  }
  return make_goal_count_heuristic(task, world);
}

}  // namespace hpn::planner
