// The relaxed heuristics: the lazily built AND/OR graph of literals and the
// instances achieving them, its costs, and the relaxed plan.
#include "planner/relaxed_heuristic.h"

#include <algorithm>
#include <queue>
#include <string>
#include <unordered_map>

namespace hpn::planner {
namespace {

class RelaxedHeuristic : public Heuristic {
 public:
  RelaxedHeuristic(RelaxedKind kind, Task& task, World& world, const Levels& levels, const Goal& root,
                   InstanceCache& instances)
      : kind_(kind),
        task_(task),
        world_(world),
        levels_(levels),
        root_(root),
        cache_(instances),
        use_sides_(!task.module.effects_mirrored || task.module.wide),
        side_index_(task.module.fluents.size()),
        facts_of_fluent_(task.module.fluents.size()) {}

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

  // From the first literal of g priced infinite: an achiever of it (the
  // first made), its first precondition priced infinite, and so on, until
  // a literal comes back or one has no achiever.
  std::vector<std::string> why_unreached(const Goal& g) override {
    int32_t f = -1;
    for (size_t i = 0; i < g.size() && f < 0; ++i) {
      auto it = index_.find(g.lits()[i]);
      if (it != index_.end() && facts_[it->second].cost == kInfiniteCost)
        f = static_cast<int32_t>(it->second);
    }
    if (f < 0) return {};
    std::vector<uint32_t> chain;
    std::string ending = ", which no step the candidates allow achieves";
    constexpr size_t kLongest = 32;
    while (f >= 0 && chain.size() < kLongest) {
      auto seen = std::find(chain.begin(), chain.end(), static_cast<uint32_t>(f));
      if (seen != chain.end()) {
        ending = " again";
        chain.push_back(static_cast<uint32_t>(f));
        break;
      }
      chain.push_back(static_cast<uint32_t>(f));
      int32_t next = -1;
      for (const RInst& r : insts_) {
        if (std::find(r.adds.begin(), r.adds.end(), static_cast<uint32_t>(f)) == r.adds.end()) continue;
        for (uint32_t p : r.pres) {
          if (facts_[p].cost == kInfiniteCost) {
            next = static_cast<int32_t>(p);
            break;
          }
        }
        if (next >= 0) break;
      }
      f = next;
    }
    if (chain.size() == kLongest && ending != " again") ending = ", ...";
    auto text = [&](uint32_t x) { return task_.print_lit(Lit::unpack(facts_[x].lit)); };
    std::string s = "with the candidates the suggesters offered, no order of steps reaches " +
                    text(chain[0]) + " even ignoring what steps undo: it needs ";
    for (size_t i = 1; i < chain.size(); ++i) s += (i > 1 ? ", which needs " : "") + text(chain[i]);
    if (chain.size() == 1)
      s = "with the candidates the suggesters offered, no step achieves " + text(chain[0]);
    return {s + (chain.size() == 1 ? "" : ending)};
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
    int32_t best = -1;               // the instance that gives `cost`, if any
    bool holds = false;              // in the start state
    std::vector<uint32_t> watchers;  // instances with this precondition
  };
  struct RInst {
    ir::OperatorId op;
    std::vector<ValueId> env;
    double cost = 1;
    double value = kInfiniteCost;  // cost plus its preconditions' (sum or max)
    std::vector<uint32_t> pres;    // distinct facts
    std::vector<uint32_t> adds;    // the target's fact, then those its side effects set
    std::vector<EffectPattern> effects;
  };

  // The fact of a literal, made on first sight: priced 0 if it holds now,
  // else queued for expansion; the side effects of instances made so far
  // that set it become its achievers.
  uint32_t fact(uint64_t lit) {
    auto [it, fresh] = index_.try_emplace(lit, static_cast<uint32_t>(facts_.size()));
    if (!fresh) return it->second;
    uint32_t f = it->second;
    Fact x;
    x.lit = lit;
    x.holds = task_.holds(Lit::unpack(lit), world_);
    facts_.push_back(std::move(x));
    Lit l = Lit::unpack(lit);
    uint32_t fl = task_.atoms.fluent(l.atom).index();
    facts_of_fluent_[fl].push_back(f);
    if (facts_[f].holds) {
      relax(f, 0, -1);
    } else {
      pending_.push_back(f);
    }
    for (const auto& [i, e] : side_index_[fl]) {
      if (sets(insts_[i].effects[e], l)) link_side(i, f);
    }
    return f;
  }

  bool sets(const EffectPattern& e, Lit l) const {
    const Instantiator& in = cache_.instantiator();
    return in.effect_matches(e, l.atom) && task_.values.equal(in.effect_value_at(e, l.atom), l.value);
  }

  void link_side(uint32_t inst, uint32_t f) {
    insts_[inst].adds.push_back(f);
    if (insts_[inst].value < kInfiniteCost) relax(f, insts_[inst].value, static_cast<int32_t>(inst));
  }

  void relax(uint32_t f, double c, int32_t inst) {
    if (c < facts_[f].cost) {
      facts_[f].cost = c;
      facts_[f].best = inst;
      queue_.push({c, f});
    }
  }

  // Expands every pending literal (and what its achievers need), then
  // settles the prices.
  void extend() {
    for (size_t next = 0; next < pending_.size(); ++next) {
      // Past the limit instantiation yields nothing: the search ends with it.
      if (task_.state.cut_short()) break;
      uint32_t f = pending_[next];
      if (insts_.size() >= kRelaxedInstanceBudget) {
        relax(f, 1, -1);  // not expanded: priced as goal count does
        continue;
      }
      Lit lit = Lit::unpack(facts_[f].lit);
      for (ir::OperatorId op : cache_.achievers(task_.atoms.fluent(lit.atom))) {
        cache_.instances(op, lit, root_, [&](StepInstance& s) { add_instance(s, op, f); });
      }
      // A side effect may set it through a step this graph never brings in
      // (its target is needed nowhere yet, or only by a literal that holds
      // now and that regression may still regress): for h_max, priced at
      // least at that step's cost, so it stays admissible (A* on it
      // optimal); h_add and h_FF guide, and leave such a literal unpriced.
      if (use_sides_ && kind_ == RelaxedKind::kMax) {
        double bound = cache_.side_effect_cost(lit);
        if (bound < kInfiniteCost) relax(f, bound, -1);
      }
    }
    pending_.clear();
    settle();
  }

  void add_instance(const StepInstance& s, ir::OperatorId op, uint32_t target) {
    uint32_t i = static_cast<uint32_t>(insts_.size());
    insts_.emplace_back();
    insts_[i].op = s.op;
    insts_[i].env = s.env;
    insts_[i].cost = s.cost;
    insts_[i].adds.push_back(target);
    for (const auto& [level, p] : s.pres) {
      if (!levels_.active(op, level)) continue;
      uint32_t pf = fact(p.packed());  // may grow facts_ and insts_'s links, not insts_
      auto& pres = insts_[i].pres;
      if (std::find(pres.begin(), pres.end(), pf) == pres.end()) {
        pres.push_back(pf);
        facts_[pf].watchers.push_back(i);
      }
    }
    if (use_sides_) {
      insts_[i].effects = s.effects;
      for (uint32_t e = 0; e < insts_[i].effects.size(); ++e) {
        const EffectPattern& ep = insts_[i].effects[e];
        side_index_[ep.fluent.index()].emplace_back(i, e);
        for (uint32_t f : facts_of_fluent_[ep.fluent.index()]) {
          if (f != target && sets(ep, Lit::unpack(facts_[f].lit))) insts_[i].adds.push_back(f);
        }
      }
    }
    update(i);
  }

  // Recomputes an instance's value from its preconditions' prices and
  // offers it to every fact it sets.
  void update(uint32_t i) {
    RInst& r = insts_[i];
    double acc = 0;
    for (uint32_t p : r.pres) acc = combine(acc, facts_[p].cost);
    double v = r.cost + acc;
    if (!(v < r.value)) return;
    r.value = v;
    for (uint32_t f : r.adds) relax(f, v, static_cast<int32_t>(i));
  }

  // Label correcting in order of price (a generalized Dijkstra that also
  // takes the decreases a later expansion brings to earlier facts).
  void settle() {
    while (!queue_.empty()) {
      auto [c, f] = queue_.top();
      queue_.pop();
      if (c > facts_[f].cost) continue;
      for (size_t k = 0; k < facts_[f].watchers.size(); ++k) update(facts_[f].watchers[k]);
    }
  }

  double combine(double acc, double c) const {
    return kind_ == RelaxedKind::kMax ? std::max(acc, c) : acc + c;
  }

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
      if (b < 0) {  // not expanded (the budget): its fallback price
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
  // With mirrored side effects (PDDL) every side effect is some sibling's
  // target with the same preconditions: targets alone give the same prices.
  const bool use_sides_;
  std::unordered_map<uint64_t, uint32_t> index_;  // literal -> fact
  std::vector<Fact> facts_;
  std::vector<RInst> insts_;
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> side_index_;  // by fluent: (instance, effect)
  std::vector<std::vector<uint32_t>> facts_of_fluent_;
  std::vector<uint32_t> pending_;  // new facts not holding now, to expand
  using Entry = std::pair<double, uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue_;
  std::vector<uint32_t> scratch_, stack_;
  std::vector<uint32_t> fact_mark_, inst_mark_;
  uint32_t mark_ = 0;
};

}  // namespace

std::unique_ptr<Heuristic> make_relaxed_heuristic(RelaxedKind kind, Task& task, World& world,
                                                  const Levels& levels, const Goal& root,
                                                  InstanceCache& instances) {
  return std::make_unique<RelaxedHeuristic>(kind, task, world, levels, root, instances);
}

std::unique_ptr<Heuristic> make_hmax_regression(Task& task, World& world, const Levels& levels,
                                                const Goal& root, InstanceCache& instances) {
  return make_relaxed_heuristic(RelaxedKind::kMax, task, world, levels, root, instances);
}
std::unique_ptr<Heuristic> make_hadd_regression(Task& task, World& world, const Levels& levels,
                                                const Goal& root, InstanceCache& instances) {
  return make_relaxed_heuristic(RelaxedKind::kAdd, task, world, levels, root, instances);
}
std::unique_ptr<Heuristic> make_hff_regression(Task& task, World& world, const Levels& levels,
                                               const Goal& root, InstanceCache& instances) {
  return make_relaxed_heuristic(RelaxedKind::kFF, task, world, levels, root, instances);
}

}  // namespace hpn::planner
