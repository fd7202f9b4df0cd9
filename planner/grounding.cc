// Grounding a PLAN call's task: the relevance closure of its goal.
#include "planner/grounding.h"

#include <algorithm>
#include <chrono>
#include <iterator>
#include <map>
#include <set>

namespace hpn::planner {
namespace {

// A bool literal's other value (any other literal as it is).
Lit negation(Lit l) {
  if (l.value == kTrue) return Lit{l.atom, kFalse};
  if (l.value == kFalse) return Lit{l.atom, kTrue};
  return l;
}

void sort_unique(std::vector<uint32_t>* v) {
  std::sort(v->begin(), v->end());
  v->erase(std::unique(v->begin(), v->end()), v->end());
}

}  // namespace

void derive_facts(const GroundTask& t, uint64_t* state) {
  auto has = [&](uint32_t f) { return (state[f / 64] >> (f % 64)) & 1; };
  auto set = [&](int32_t f, bool on) {
    if (f < 0) return;
    auto u = static_cast<uint32_t>(f);
    if (on)
      state[u / 64] |= uint64_t{1} << (u % 64);
    else
      state[u / 64] &= ~(uint64_t{1} << (u % 64));
  };
  for (const auto& d : t.derived) {
    set(d.holds, false);
    set(d.fails, false);
  }
  size_t next = 0;  // of t.derived: the first whose stratum is not done
  for (size_t begin = 0; begin < t.rules.size();) {
    size_t end = begin;
    const uint32_t stratum = t.rules[begin].stratum;
    while (end < t.rules.size() && t.rules[end].stratum == stratum) ++end;
    for (bool changed = true; changed;) {
      changed = false;
      for (size_t r = begin; r < end; ++r) {
        const GroundRule& g = t.rules[r];
        if (has(g.head) || !std::all_of(g.body.begin(), g.body.end(), has)) continue;
        set(static_cast<int32_t>(g.head), true);
        changed = true;
      }
    }
    // What this stratum did not derive is false, for the strata above.
    for (; next < t.derived.size() && t.derived[next].stratum <= stratum; ++next) {
      const DerivedAtom& d = t.derived[next];
      if (d.holds < 0 || !has(static_cast<uint32_t>(d.holds))) set(d.fails, true);
    }
    begin = end;
  }
}

bool groundable(const Task& /*task*/, const World& world) { return !world.geometric(); }

void for_each_relaxed_unit(const GroundTask& t,
                           const std::function<void(uint32_t action, const std::vector<uint32_t>& pre,
                                                    const uint32_t* add, size_t adds)>& unit) {
  std::vector<uint32_t> pre;
  for (uint32_t a = 0; a < t.actions.size(); ++a) {
    const GroundAction& act = t.actions[a];
    unit(a, act.pre, act.add.data(), act.add.size());
    for (const auto& c : act.cond) {
      pre = act.pre;
      pre.insert(pre.end(), c.when.begin(), c.when.end());
      sort_unique(&pre);
      unit(a, pre, &c.add, 1);
    }
  }
  for (const auto& r : t.rules) unit(kRuleUnit, r.body, &r.head, 1);
}

bool grounds_completely(const Task& task, const World& world) {
  return task.module.effects_mirrored && groundable(task, world);
}

namespace {

// One grounding: the facts relevant to the goal, numbered as they are found,
// and the actions and derived rules that set them.
class Grounder {
 public:
  Grounder(Task& task, World& world, const Levels& levels, const Goal& root, InstanceCache& instances,
           GroundTask* out)
      : task_(task), world_(world), levels_(levels), root_(root), instances_(instances), t_(*out) {}

  // The closure from the goal; false when a limit or a quantified effect
  // stopped it.
  bool close(const GroundLimits& limits) {
    for (uint64_t l : root_.lits()) t_.goal.push_back(fact(l));
    for (size_t next = 0; next < t_.facts.size() && ok_; ++next) {
      if (over(limits)) return false;
      Lit lit = Lit::unpack(t_.facts[next]);
      if (task_.axioms.derived(lit.atom)) {
        add_rules(lit.atom);
        continue;
      }
      const ir::FluentId fluent = task_.atoms.fluent(lit.atom);
      for (ir::OperatorId op : instances_.achievers(fluent)) {
        instances_.instances(op, lit, root_, [&](StepInstance& s) { add_action(op, s); });
      }
      for (ir::OperatorId op : instances_.wide_achievers(fluent)) {
        instances_.instantiator().instances_by_effect(op, lit, root_, &wide_walked_[op],
                                                      [&](StepInstance& s) { add_action(op, s); });
      }
    }
    return ok_ && !over(limits);
  }

  // The actions into t.actions, what each changes, the rules and derived
  // atoms by stratum.
  void finish() {
    t_.actions.reserve(actions_);
    for (auto& chunk : chunks_) {
      std::move(chunk.begin(), chunk.end(), std::back_inserter(t_.actions));
      std::vector<GroundAction>().swap(chunk);
    }
    // Which facts each action changes: every value of the atoms it sets.
    std::unordered_map<AtomId, std::vector<uint32_t>> by_atom;
    for (uint32_t f = 0; f < t_.facts.size(); ++f) by_atom[Lit::unpack(t_.facts[f]).atom].push_back(f);
    for (auto& a : t_.actions) {
      for (uint32_t e : a.add) {
        const auto& same = by_atom[Lit::unpack(t_.facts[e]).atom];
        a.changed.insert(a.changed.end(), same.begin(), same.end());
      }
      sort_unique(&a.changed);
      for (auto& c : a.cond) c.changed = by_atom[Lit::unpack(t_.facts[c.add]).atom];
    }
    std::stable_sort(t_.rules.begin(), t_.rules.end(),
                     [](const GroundRule& a, const GroundRule& b) { return a.stratum < b.stratum; });
    for (AtomId atom : derived_atoms_) {
      DerivedAtom d;
      d.holds = t_.id(Lit{atom, kTrue}.packed());
      d.fails = t_.id(Lit{atom, kFalse}.packed());
      d.stratum = task_.axioms.rules()[task_.axioms.of(atom)[0]].stratum;
      t_.derived.push_back(d);
    }
    std::stable_sort(t_.derived.begin(), t_.derived.end(),
                     [](const DerivedAtom& a, const DerivedAtom& b) { return a.stratum < b.stratum; });
  }

 private:
  bool over(const GroundLimits& limits) const {
    return task_.state.cut_short() || t_.facts.size() > limits.max_facts || actions_ > limits.max_actions;
  }

  uint32_t fact(uint64_t lit) {
    auto [it, fresh] = t_.index.try_emplace(lit, static_cast<uint32_t>(t_.facts.size()));
    if (fresh) {
      t_.facts.push_back(lit);
      t_.initial.push_back(task_.holds(Lit::unpack(lit), world_));
    }
    return it->second;
  }

  // A derived atom's rules: what they need is relevant too.
  void add_rules(AtomId atom) {
    if (!derived_seen_.insert(atom).second) return;
    derived_atoms_.push_back(atom);
    for (uint32_t r : task_.axioms.of(atom)) {
      const GroundAxiom& a = task_.axioms.rules()[r];
      GroundRule g;
      g.head = fact(Lit{a.head, kTrue}.packed());
      for (Lit b : a.body) {
        g.body.push_back(fact(b.packed()));
        fact(negation(b).packed());  // what makes the rule fail is relevant too
      }
      g.stratum = a.stratum;
      t_.rules.push_back(std::move(g));
    }
  }

  void add_action(ir::OperatorId op, StepInstance& s) {
    if (task_.state.cut_short()) return;
    GroundAction a;
    for (size_t i = 0; i < s.step_pres(); ++i) {
      if (levels_.active(op, s.pres[i].first)) a.pre.push_back(fact(s.pres[i].second.packed()));
    }
    sort_unique(&a.pre);
    // The sibling operators of one PDDL action give the same action: one
    // primitive, arguments and preconditions (the conjuncts of an ADL
    // precondition, or its existential variables' values, give others).
    key_.assign(1, s.has_prim ? s.prim.value : UINT32_MAX - op.value);
    key_.insert(key_.end(), s.prim_args.begin(), s.prim_args.end());
    if (!s.has_prim) key_.insert(key_.end(), s.env.begin(), s.env.end());
    key_.push_back(UINT32_MAX);
    key_.insert(key_.end(), a.pre.begin(), a.pre.end());
    if (!seen_.emplace(key_, true).second) return;
    // The sibling that targets a conditional effect has its condition
    // among its preconditions: here it is the effect's again.
    std::vector<Lit> target_when;
    for (size_t i = s.step_pres(); i < s.pres.size(); ++i) target_when.push_back(s.pres[i].second);
    effect(&a, s.target, target_when);
    for (const auto& e : s.effects) {
      for (ValueId v : e.args) ok_ = ok_ && v != kNoValue;  // a quantified effect: not handled
      if (!ok_) return;
      effect(&a, Lit{task_.atoms.intern(e.fluent, e.args), e.value}, e.when);
    }
    sort_unique(&a.add);
    t_.conditional = t_.conditional || !a.cond.empty();
    a.inst = s;
    if (chunks_.empty() || chunks_.back().size() == kChunk) chunks_.emplace_back().reserve(kChunk);
    chunks_.back().push_back(std::move(a));
    ++actions_;
  }

  void effect(GroundAction* a, Lit l, const std::vector<Lit>& when) {
    if (when.empty()) return a->add.push_back(fact(l.packed()));
    ConditionalEffect c;
    for (Lit w : when) {
      c.when.push_back(fact(w.packed()));
      fact(negation(w).packed());  // what keeps the effect off is relevant too
    }
    sort_unique(&c.when);
    c.add = fact(l.packed());
    c.deletes = l.value == kFalse;
    a->cond.push_back(std::move(c));
  }

  Task& task_;
  World& world_;
  const Levels& levels_;
  const Goal& root_;
  InstanceCache& instances_;
  GroundTask& t_;
  std::map<std::vector<ValueId>, bool> seen_;  // (primitive, arguments) of the actions kept
  std::set<AtomId> derived_seen_;
  std::vector<AtomId> derived_atoms_;
  std::vector<ValueId> key_;
  std::map<ir::OperatorId, std::set<std::vector<ValueId>>> wide_walked_;  // bindings instantiated
  // The actions as they are found, in chunks: one growing array would move
  // all of them each time it grows (up to a second for millions, a pause
  // --timeout could not interrupt). Moved into t.actions by finish().
  static constexpr size_t kChunk = 1 << 15;
  std::vector<std::vector<GroundAction>> chunks_;
  size_t actions_ = 0;
  bool ok_ = true;
};

}  // namespace

bool ground(Task& task, World& world, const Levels& levels, const Goal& root, InstanceCache& instances,
            GroundTask* out, const GroundLimits& limits) {
  // Instances are kept as PDDL applies them, also where regression could
  // not use them (Instantiator::set_grounding), for the whole call.
  struct Grounding {
    Instantiator& inst;
    explicit Grounding(Instantiator& i) : inst(i) { inst.set_grounding(true); }
    ~Grounding() { inst.set_grounding(false); }
    Grounding(const Grounding&) = delete;
    Grounding& operator=(const Grounding&) = delete;
  } grounding(instances.instantiator());
  // What grounding builds, it frees again when cut short, and freeing takes
  // up to a tenth of the time building took: it stops that much earlier, so
  // the call still ends by its deadline (docs/planner.md, Limits).
  struct Margin {
    Task& task;
    std::chrono::steady_clock::time_point deadline;
    explicit Margin(Task& tk) : task(tk), deadline(tk.state.deadline) {
      auto now = std::chrono::steady_clock::now();
      if (deadline > now && deadline != std::chrono::steady_clock::time_point::max())
        task.state.deadline = now + (deadline - now) * 10 / 11;
    }
    ~Margin() { task.state.deadline = deadline; }
    Margin(const Margin&) = delete;
    Margin& operator=(const Margin&) = delete;
  } margin(task);
  Grounder g(task, world, levels, root, instances, out);
  if (!g.close(limits)) return false;
  g.finish();
  return true;
}

}  // namespace hpn::planner
