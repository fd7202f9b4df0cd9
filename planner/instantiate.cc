// Unification, clause evaluation, preimages and effect application.
#include "planner/instantiate.h"

#include <algorithm>

#include "ir/memory.h"
#include "planner/eval.h"

namespace hpn::planner {

using ir::ClauseKind;
using ir::ExprKind;

bool concrete(const ir::Module& m, const Levels& a, ir::OperatorId op) {
  return a.flat || a.of[op.index()] >= m.op(op).max_level();
}

bool abstract(const ir::Module& m, const Levels& a) {
  for (size_t o = 0; o < m.operators.size(); ++o) {
    if (!concrete(m, a, ir::OperatorId(static_cast<uint32_t>(o)))) return true;
  }
  return false;
}

uint32_t next_level(const ir::Module& m, const Levels& a, ir::OperatorId op) {
  for (uint32_t l : m.op(op).levels) {
    if (l > a.of[op.index()]) return l;
  }
  return m.op(op).max_level();
}

void Rejections::count(ir::OperatorId op, Code code, uint64_t lit, const std::string* text) {
  ++totals_[code];
  if (op.index() >= counts_.size()) counts_.resize(op.index() + 1);
  auto& reasons = counts_[op.index()];
  for (auto& [k, n] : reasons) {
    if (k.code == code && k.lit == lit && (!text || k.text == *text)) {
      ++n;
      return;
    }
  }
  if (reasons.size() < 8) reasons.push_back({Key{code, lit, text ? *text : std::string()}, 1});
}

void Rejections::add(ir::OperatorId op, const std::string& why) { count(op, kOther, 0, &why); }

void Rejections::add(ir::OperatorId op, Code code, Lit lit) { count(op, code, lit.packed(), nullptr); }

bool Rejections::empty() const {
  for (const auto& r : counts_) {
    if (!r.empty()) return false;
  }
  return true;
}

std::vector<std::string> Rejections::describe(const Task& task) const {
  const ir::Module& m = task.module;
  // A PDDL action is one operator per effect (`drive/1`, `drive/2`): its
  // lines are one, under the action's name.
  const bool pddl = m.effects_mirrored;
  struct Line {
    std::string name;
    std::vector<std::pair<std::string, uint64_t>> reasons;  // in the order first given, with counts
  };
  std::vector<Line> lines;  // in operator order
  for (size_t op = 0; op < counts_.size(); ++op) {
    if (counts_[op].empty()) continue;
    auto reasons = counts_[op];
    std::sort(reasons.begin(), reasons.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::string name = m.name(m.operators[op].name);
    if (pddl && name.find('/') != std::string::npos) name = name.substr(0, name.rfind('/'));
    auto line = std::find_if(lines.begin(), lines.end(), [&](const Line& l) { return l.name == name; });
    if (line == lines.end()) line = lines.insert(lines.end(), Line{name, {}});
    for (const auto& [key, n] : reasons) {
      std::string why = key.code == kClobbers       ? "clobbers " + task.print_lit(Lit::unpack(key.lit))
                        : key.code == kInconsistent ? "its preimage is inconsistent"
                        : key.code == kMutex
                            ? "its preimage needs two literals no reachable state has together"
                        : key.code == kNeverHolds
                            ? "needs " + task.print_lit(Lit::unpack(key.lit)) + ", which no operator changes"
                            : key.text;
      auto same = std::find_if(line->reasons.begin(), line->reasons.end(),
                               [&](const auto& r) { return r.first == why; });
      if (same == line->reasons.end())
        line->reasons.emplace_back(std::move(why), n);
      else
        same->second += n;
    }
  }
  std::vector<std::string> out;
  for (const Line& l : lines) {
    std::string text = std::string(pddl ? "action " : "operator ") + l.name + " rejected:";
    for (size_t i = 0; i < l.reasons.size(); ++i)
      text += (i ? "; " : " ") + l.reasons[i].first + " (" + std::to_string(l.reasons[i].second) + "x)";
    out.push_back(std::move(text));
  }
  return out;
}

void Instantiator::reject(const ir::Operator& o, const std::string& why) {
  if (rejections_)
    rejections_->add(ir::OperatorId(static_cast<uint32_t>(&o - task_.module.operators.data())), why);
}

void Instantiator::reject_never(const ir::Operator& o, Lit l) {
  if (rejections_) {
    rejections_->add(ir::OperatorId(static_cast<uint32_t>(&o - task_.module.operators.data())),
                     Rejections::kNeverHolds, l);
  }
}

bool Instantiator::unify(const ir::Operator& o, const ir::Literal& pattern, Lit lit,
                         std::vector<ValueId>& env) {
  const Atom& atom = task_.atoms.get(lit.atom);
  if (atom.fluent != pattern.fluent) return false;
  auto bind = [&](const ir::Expr& e, ValueId v) {
    if (e.kind != ExprKind::kVar) return true;
    uint32_t s = e.ref;
    if (env[s] == kNoValue) {
      if (!task_.has_type(v, o.slots[s].type)) return false;
      env[s] = v;
      return true;
    }
    return task_.values.equal(env[s], v);
  };
  std::vector<ValueId> args = atom.args;  // copy: evaluation may intern atoms
  for (size_t i = 0; i < args.size(); ++i) {
    if (!bind(pattern.args[i], args[i])) return false;
  }
  if (!bind(pattern.value, lit.value)) return false;
  Evaluator ev(task_, world_, nullptr, flat_start_);
  auto check = [&](const ir::Expr& e, ValueId v) {
    if (e.kind == ExprKind::kVar) return true;
    ValueId x = ev.eval(e, env);
    return x != kNoValue && task_.values.equal(x, v);
  };
  for (size_t i = 0; i < args.size(); ++i) {
    if (!check(pattern.args[i], args[i])) return false;
  }
  return check(pattern.value, lit.value);
}

bool Instantiator::ground(const ir::Literal& l, std::vector<ValueId>& env, const Goal& g, Lit* out) {
  Evaluator ev(task_, world_, &g, flat_start_);
  ValueId args[16];
  std::vector<ValueId> many;  // only for fluents of more than 16 arguments
  ValueId* a = l.args.size() <= 16 ? args : (many.resize(l.args.size()), many.data());
  for (size_t i = 0; i < l.args.size(); ++i) {
    a[i] = ev.eval(l.args[i], env);
    if (a[i] == kNoValue) return false;
  }
  ValueId v = ev.eval(l.value, env);
  if (v == kNoValue) return false;
  *out = Lit{task_.atoms.intern(l.fluent, a, l.args.size()), v};
  return true;
}

// The pattern of side effect `c` under `env`, appended to `out` (nothing
// when its condition can never hold); the reason when it cannot be evaluated.
const char* Instantiator::effect_pattern(const ir::Operator& o, const ir::Clause& c,
                                         std::vector<ValueId>& env, const Goal& g,
                                         std::vector<EffectPattern>* out) {
  EffectPattern e;
  e.fluent = c.lit.fluent;
  Evaluator ev(task_, world_, &g, flat_start_);
  uint32_t q = c.kind == ClauseKind::kEffectForall ? c.slot.index() : UINT32_MAX;
  for (const auto& a : c.lit.args) {
    if (a.kind == ExprKind::kVar && a.ref == q) {
      e.args.push_back(kNoValue);
      e.wild_types.push_back(o.slots[q].type);
      continue;
    }
    ValueId v = ev.eval(a, env);
    if (v == kNoValue) {
      effect_error_ = "a side effect could not be evaluated: " + ev.error();
      return effect_error_.c_str();
    }
    e.args.push_back(v);
    e.wild_types.push_back(task_.module.types.unknown());
  }
  if (c.lit.value.kind == ExprKind::kVar && c.lit.value.ref == q) {
    e.value_is_var = true;  // the lowering made sure the variable names an argument too
  } else {
    e.value = ev.eval(c.lit.value, env);
    if (e.value == kNoValue) return "a side effect's value could not be evaluated";
  }
  for (const auto& w : c.when) {
    Lit l;
    if (!ground(w, env, g, &l)) return "a side effect's condition could not be evaluated";
    if (!task_.is_static(l.atom)) {
      e.when.push_back(l);
    } else if (!task_.holds(l, world_)) {
      return nullptr;  // a condition that never holds: no effect
    }
  }
  out->push_back(std::move(e));
  return nullptr;
}

// The walk over an operator's clauses for one target: each clause binds a
// slot, records a precondition, an effect, the primitive or the cost, or
// rejects the instance, and the walk goes on with the next; a complete
// instance is settled and yielded.
class Instantiator::Walk {
 public:
  Walk(Instantiator& in, const ir::Operator& o, const Goal& g, bool fixed,
       const std::function<void(StepInstance&)>& yield)
      : in_(in), o_(o), g_(g), fixed_(fixed), yield_(yield) {}

  void from(size_t ci, StepInstance& inst) {
    if (out_of_budget()) return;
    if (ci == o_.clauses.size()) return done(inst);
    switch (o_.clauses[ci].kind) {
      case ClauseKind::kDefine: return define(ci, inst);
      case ClauseKind::kExists: return exists(ci, inst);
      case ClauseKind::kPre: return pre(ci, inst);
      case ClauseKind::kPreForall: return pre_forall(ci, inst);
      case ClauseKind::kEffect:
      case ClauseKind::kEffectForall: return effects(ci, inst);
      case ClauseKind::kPrim: return prim(ci, inst);
      case ClauseKind::kCost: return cost(ci, inst);
    }
  }

 private:
  // The run's time and memory limits, read every 256 and 16,384 steps.
  bool out_of_budget() {
    if (in_.task_.state.cut_short()) return true;
    if ((++in_.walked_ & 255) == 0 && std::chrono::steady_clock::now() > in_.task_.state.deadline) {
      in_.task_.state.cut = Task::RunState::Cut::kTime;
      return true;
    }
    if ((in_.walked_ & 16383) == 0 && in_.task_.state.memory_limit_mb &&
        (ir::resident_bytes() >> 20) > in_.task_.state.memory_limit_mb) {
      in_.task_.state.cut = Task::RunState::Cut::kMemory;
      return true;
    }
    return false;
  }
  void done(StepInstance& inst) {
    StepInstance settled;
    switch (in_.settle_effects(inst, &settled)) {
      case Settled::kAsIs: return yield_(inst);
      case Settled::kChanged: return yield_(settled);
      case Settled::kUndone:
        return in_.reject(o_, "an add effect of the same action keeps its target from holding");
    }
  }
  const std::string& slot_name(ir::SlotId s) const { return in_.task_.module.name(o_.slots[s.index()].name); }
  void define(size_t ci, StepInstance& inst);
  void exists(size_t ci, StepInstance& inst);
  void pre(size_t ci, StepInstance& inst);
  void pre_forall(size_t ci, StepInstance& inst);
  void effects(size_t ci, StepInstance& inst);
  void prim(size_t ci, StepInstance& inst);
  void cost(size_t ci, StepInstance& inst);

  Instantiator& in_;
  const ir::Operator& o_;
  const Goal& g_;
  const bool fixed_;
  const std::function<void(StepInstance&)>& yield_;
};

void Instantiator::walk(const ir::Operator& o, size_t ci, StepInstance& inst, const Goal& g, bool fixed,
                        const std::function<void(StepInstance&)>& yield) {
  Walk(*this, o, g, fixed, yield).from(ci, inst);
}

void Instantiator::Walk::define(size_t ci, StepInstance& inst) {
  const ir::Clause& c = o_.clauses[ci];
  std::vector<ValueId>& env = inst.env;
  if (fixed_) return from(ci + 1, inst);
  Evaluator ev(in_.task_, in_.world_, &g_, in_.flat_start_);
  ValueId v = ev.eval(c.expr, env);
  if (v == kNoValue) return in_.reject(o_, "define " + slot_name(c.slot) + ": " + ev.error());
  env[c.slot.index()] = v;
  from(ci + 1, inst);
  env[c.slot.index()] = kNoValue;
}

void Instantiator::Walk::exists(size_t ci, StepInstance& inst) {
  const ir::Clause& c = o_.clauses[ci];
  std::vector<ValueId>& env = inst.env;
  if (fixed_) return from(ci + 1, inst);
  Evaluator ev(in_.task_, in_.world_, &g_, in_.flat_start_);
  ValueId v = ev.eval(c.expr, env);
  if (v == kNoValue) return in_.reject(o_, "exists " + slot_name(c.slot) + ": " + ev.error());
  std::vector<ValueId> cands = in_.task_.values.get(v).elems;  // copy: values may grow
  // Bound already only by unifying a wide operator's side effect
  // (instances_by_effect): then that candidate alone.
  const ValueId bound = env[c.slot.index()];
  bool any = false;
  for (ValueId x : cands) {
    if (x == kNothing || !in_.task_.has_type(x, o_.slots[c.slot.index()].type)) continue;
    if (bound != kNoValue && !in_.task_.values.equal(x, bound)) continue;
    any = true;
    env[c.slot.index()] = x;
    from(ci + 1, inst);
  }
  env[c.slot.index()] = bound;
  if (!any && bound == kNoValue) {
    if (ev.not_applicable()) return;
    const std::string& note = ev.empty_note();
    // A PDDL action's equalities are translated to `exists _eqN`.
    if (in_.task_.module.effects_mirrored && slot_name(c.slot).rfind("_eq", 0) == 0)
      return in_.reject(o_, "its equality preconditions do not hold");
    in_.reject(o_, "no candidates for " + slot_name(c.slot) + (note.empty() ? "" : " (" + note + ")"));
  }
}

void Instantiator::Walk::pre(size_t ci, StepInstance& inst) {
  const ir::Clause& c = o_.clauses[ci];
  std::vector<ValueId>& env = inst.env;
  Lit l;
  if (!in_.ground(c.lit, env, g_, &l)) return in_.reject(o_, "a precondition could not be evaluated");
  if (in_.task_.is_static(l.atom)) {
    // Constant for the whole run: it holds now and always, or never.
    if (in_.task_.holds(l, in_.world_)) return from(ci + 1, inst);
    if (!o_.wide || !c.when_target) return in_.reject_never(o_, l);
    // A wide operator's target that never happens in this instance,
    // which stands for the action's other effects: the target's
    // condition becomes one that never holds (the target and its negation).
    const Lit off{inst.target.atom, inst.target.value == kTrue ? kFalse : kTrue};
    inst.pres.emplace_back(c.level, inst.target);
    inst.pres.emplace_back(c.level, off);
    inst.target_when += 2;
    from(ci + 1, inst);
    inst.target_when -= 2;
    inst.pres.resize(inst.pres.size() - 2);
    return;
  }
  inst.pres.emplace_back(c.level, l);
  inst.target_when += c.when_target;
  from(ci + 1, inst);
  inst.target_when -= c.when_target;
  inst.pres.pop_back();
}

void Instantiator::Walk::pre_forall(size_t ci, StepInstance& inst) {
  const ir::Clause& c = o_.clauses[ci];
  std::vector<ValueId>& env = inst.env;
  Evaluator ev(in_.task_, in_.world_, &g_, in_.flat_start_);
  ValueId v = ev.eval(c.expr, env);
  if (v == kNoValue) return in_.reject(o_, "forall: " + ev.error());
  std::vector<ValueId> elems = in_.task_.values.get(v).elems;
  size_t mark = inst.pres.size();
  for (ValueId x : elems) {
    env[c.slot.index()] = x;
    Lit l;
    if (!in_.ground(c.lit, env, g_, &l)) {
      env[c.slot.index()] = kNoValue;
      inst.pres.resize(mark);
      return in_.reject(o_, "a quantified precondition could not be evaluated");
    }
    if (in_.task_.is_static(l.atom)) {
      if (in_.task_.holds(l, in_.world_)) continue;
      env[c.slot.index()] = kNoValue;
      inst.pres.resize(mark);
      return in_.reject_never(o_, l);
    }
    inst.pres.emplace_back(c.level, l);
  }
  env[c.slot.index()] = kNoValue;
  from(ci + 1, inst);
  inst.pres.resize(mark);
}

void Instantiator::Walk::effects(size_t ci, StepInstance& inst) {
  std::vector<ValueId>& env = inst.env;
  // A run of side effects in one frame, not one each: they never
  // branch, and a wide operator has thousands (ir::Operator::wide).
  const size_t mark = inst.effects.size();
  size_t cj = ci;
  for (; cj < o_.clauses.size() &&
         (o_.clauses[cj].kind == ClauseKind::kEffect || o_.clauses[cj].kind == ClauseKind::kEffectForall);
       ++cj) {
    // An instance of thousands of effects reads the clock every 256 of them too.
    if (((cj - ci) & 255) == 255 && std::chrono::steady_clock::now() > in_.task_.state.deadline) {
      in_.task_.state.cut = Task::RunState::Cut::kTime;
      inst.effects.resize(mark);
      return;
    }
    const char* why = in_.effect_pattern(o_, o_.clauses[cj], env, g_, &inst.effects);
    if (why) {
      inst.effects.resize(mark);
      return in_.reject(o_, why);
    }
  }
  from(cj, inst);
  inst.effects.resize(mark);
}

void Instantiator::Walk::prim(size_t ci, StepInstance& inst) {
  const ir::Clause& c = o_.clauses[ci];
  std::vector<ValueId>& env = inst.env;
  Evaluator ev(in_.task_, in_.world_, &g_, in_.flat_start_);
  std::vector<ValueId> args;
  for (const auto& a : c.args) {
    ValueId v = ev.eval(a, env);
    if (v == kNoValue) return in_.reject(o_, "prim arguments: " + ev.error());
    args.push_back(v);
  }
  inst.has_prim = true;
  inst.prim = c.prim;
  inst.prim_builtin = c.prim_builtin;
  inst.prim_args = std::move(args);
  from(ci + 1, inst);
}

void Instantiator::Walk::cost(size_t ci, StepInstance& inst) {
  const ir::Clause& c = o_.clauses[ci];
  std::vector<ValueId>& env = inst.env;
  Evaluator ev(in_.task_, in_.world_, &g_, in_.flat_start_);
  ValueId v = ev.eval(c.expr, env);
  if (v == kNoValue || !in_.task_.values.is_numeric(v) || in_.task_.values.number(v) < 0) {
    return in_.reject(o_, "cost of " + in_.task_.module.name(o_.name) + " is not a non-negative number");
  }
  double saved = inst.cost;
  inst.cost = in_.task_.values.number(v);
  from(ci + 1, inst);
  inst.cost = saved;
}

namespace {

bool ground_effect(const EffectPattern& e) {
  return std::find(e.args.begin(), e.args.end(), kNoValue) == e.args.end();
}

bool same_atom(const EffectPattern& e, ir::FluentId f, const std::vector<ValueId>& args) {
  return e.fluent == f && e.args == args;
}

// Does effect i of inst lose to another of its effects, or undo its target?
// Only what always happens settles: a conditional target loses nothing
// (where its condition fails the other effect stands), and two conditional
// effects, or one and an unconditional one, are ordered when applied
// (apply_effects), except that the target keeps its value where it is
// unconditional.
bool effect_lost(const StepInstance& inst, const Atom& target, bool adds_win, size_t i) {
  const auto& fx = inst.effects;
  const EffectPattern& e = fx[i];
  if (!ground_effect(e)) return false;
  if (inst.target_when == 0 && same_atom(e, target.fluent, target.args) && e.value != inst.target.value)
    return true;
  if (!e.when.empty()) return false;
  for (size_t j = 0; j < fx.size(); ++j) {
    if (j == i || !ground_effect(fx[j]) || !fx[j].when.empty() || !same_atom(fx[j], e.fluent, e.args) ||
        fx[j].value == e.value)
      continue;
    if (adds_win ? e.value == kFalse : j > i) return true;
  }
  return false;
}

// PDDL: a conditional delete target that an add of its atom (which wins
// where it happens) overrides: never, if the add is unconditional (false);
// where the add's one condition holds, which the target's conditions then
// rule out (its negation goes to *also_when), unless they contradict it
// already. With several conditions it stays as it is: regression may then
// plan a step that execution shows does not achieve its target, and replans.
bool conditional_delete_target(const StepInstance& inst, const Atom& target, std::vector<Lit>* also_when) {
  auto contradicts = [&](Lit c) {
    for (size_t k = inst.step_pres(); k < inst.pres.size(); ++k) {
      if (inst.pres[k].second.atom == c.atom && inst.pres[k].second.value != c.value) return true;
    }
    return false;
  };
  for (const auto& e : inst.effects) {
    if (!ground_effect(e) || !same_atom(e, target.fluent, target.args) || e.value != kTrue) continue;
    if (e.when.empty()) return false;
    if (std::any_of(e.when.begin(), e.when.end(), contradicts)) continue;
    const Lit d = e.when[0];
    if (e.when.size() == 1 && (d.value == kTrue || d.value == kFalse))
      also_when->push_back(Lit{d.atom, d.value == kTrue ? kFalse : kTrue});
  }
  return true;
}

}  // namespace

Instantiator::Settled Instantiator::settle_effects(const StepInstance& inst, StepInstance* settled) const {
  const auto& fx = inst.effects;
  const Atom& target = task_.atoms.get(inst.target.atom);
  const bool adds_win = task_.module.adds_win;
  std::vector<Lit> also_when;
  if (adds_win && inst.target_when > 0 && inst.target.value == kFalse &&
      !conditional_delete_target(inst, target, &also_when))
    return Settled::kUndone;
  std::vector<bool> lost(fx.size(), false);
  bool any = false;
  for (size_t i = 0; i < fx.size(); ++i) {
    // PDDL: a delete target that always happens, with a conditional add of
    // its own atom, happens where the add's condition fails: with one
    // literal, the target is conditional on its negation; with more, the
    // ground task applies PDDL's rule as it is (grounding), and regression
    // cannot use the step for the target.
    if (adds_win && inst.target_when == 0 && inst.target.value == kFalse && fx[i].value == kTrue &&
        !fx[i].when.empty() && ground_effect(fx[i]) && same_atom(fx[i], target.fluent, target.args)) {
      const Lit d = fx[i].when[0];
      if (fx[i].when.size() == 1 && (d.value == kTrue || d.value == kFalse)) {
        also_when.push_back(Lit{d.atom, d.value == kTrue ? kFalse : kTrue});
        continue;
      }
      if (grounding_) continue;
      return Settled::kUndone;
    }
    lost[i] = effect_lost(inst, target, adds_win, i);
    any = any || lost[i];
    // PDDL: a delete target with an unconditional add of its own atom does
    // not achieve it.
    if (lost[i] && adds_win && inst.target.value == kFalse && fx[i].value == kTrue &&
        same_atom(fx[i], target.fluent, target.args)) {
      return Settled::kUndone;
    }
  }
  if (!any && also_when.empty()) return Settled::kAsIs;
  *settled = inst;
  settled->effects.clear();
  for (size_t i = 0; i < fx.size(); ++i) {
    if (!lost[i]) settled->effects.push_back(fx[i]);
  }
  for (Lit l : also_when) settled->pres.emplace_back(0, l);  // the target's conditions come last
  settled->target_when += static_cast<uint32_t>(also_when.size());
  return Settled::kChanged;
}

bool Instantiator::instances(ir::OperatorId op, Lit lit, const Goal& g,
                             const std::function<void(StepInstance&)>& yield) {
  const ir::Operator& o = task_.module.op(op);
  StepInstance inst;
  inst.op = op;
  inst.env.assign(o.slots.size(), kNoValue);
  if (!unify(o, o.target, lit, inst.env)) return false;
  inst.target = lit;
  walk(o, 0, inst, g, false, yield);
  return true;
}

void Instantiator::instances_by_effect(ir::OperatorId op, Lit lit, const Goal& g,
                                       std::set<std::vector<ValueId>>* walked,
                                       const std::function<void(StepInstance&)>& yield) {
  const ir::Operator& o = task_.module.op(op);
  const ir::FluentId fluent = task_.atoms.fluent(lit.atom);
  if (o.slots.empty() && !walked->empty()) return;  // its one instance, given already
  for (const auto& c : o.clauses) {
    if (c.kind != ClauseKind::kEffect || c.lit.fluent != fluent || task_.state.cut_short()) continue;
    StepInstance inst;
    inst.op = op;
    inst.env.assign(o.slots.size(), kNoValue);
    if (!unify(o, c.lit, lit, inst.env)) continue;
    // What this binding enumerates was enumerated before: every binding
    // of the parameters it leaves free is in `walked` already.
    if (!walked->insert(inst.env).second) continue;
    bool any_free = false;
    for (uint32_t s = 0; s < o.num_params; ++s) any_free = any_free || inst.env[s] == kNoValue;
    // The parameters the effect leaves free range over their types.
    std::function<void(uint32_t)> bind = [&](uint32_t s) {
      if (s == o.num_params) {
        Lit target;
        if ((any_free && !walked->insert(inst.env).second) || !ground(o.target, inst.env, g, &target)) return;
        inst.target = target;
        return walk(o, 0, inst, g, false, yield);
      }
      if (inst.env[s] != kNoValue) return bind(s + 1);
      const ir::TypeRef t = o.slots[s].type;
      const ir::TypeNode& node = task_.module.types.node(t);
      if (node.kind != ir::TypeKind::kEntity) return;
      std::vector<ValueId> cands =
          task_.values.get(task_.objects_of(node.entity)).elems;  // copy: values may grow
      for (ValueId v : cands) {
        inst.env[s] = v;
        bind(s + 1);
      }
      inst.env[s] = kNoValue;
    };
    bind(0);
  }
}

bool Instantiator::rebuild(ir::OperatorId op, const std::vector<ValueId>& env, const Goal& g,
                           StepInstance* out) {
  const ir::Operator& o = task_.module.op(op);
  StepInstance inst;
  inst.op = op;
  inst.env = env;
  Lit target;
  if (!ground(o.target, inst.env, g, &target)) return false;
  inst.target = target;
  bool found = false;
  walk(o, 0, inst, g, true, [&](StepInstance& i) {
    if (!found) *out = i;
    found = true;
  });
  return found;
}

bool Instantiator::effect_matches(const EffectPattern& e, AtomId atom) const {
  if (task_.atoms.fluent(atom) != e.fluent) return false;
  const Atom& a = task_.atoms.get(atom);
  ValueId q = kNoValue;  // the quantified variable's value: one in every wildcard position
  for (size_t i = 0; i < e.args.size(); ++i) {
    if (e.args[i] == kNoValue) {
      if (!task_.has_type(a.args[i], e.wild_types[i]) || (q != kNoValue && a.args[i] != q)) return false;
      q = a.args[i];
    } else if (!task_.values.equal(e.args[i], a.args[i])) {
      return false;
    }
  }
  return true;
}

ValueId Instantiator::effect_value_at(const EffectPattern& e, AtomId atom) const {
  if (!e.value_is_var) return e.value;
  const Atom& a = task_.atoms.get(atom);
  for (size_t i = 0; i < e.args.size(); ++i) {
    if (e.args[i] == kNoValue) return a.args[i];
  }
  return kNoValue;
}

std::string Instantiator::describe_effect(const EffectPattern& e) const {
  std::string s = task_.module.name(task_.module.fluent(e.fluent).name) + "(";
  for (size_t i = 0; i < e.args.size(); ++i) {
    s += (i ? ", " : "") + (e.args[i] == kNoValue ? std::string("*") : task_.print(e.args[i]));
  }
  return s + ") = " + (e.value_is_var ? std::string("*") : task_.print(e.value));
}

ValueId Instantiator::effect_value(const StepInstance& inst, AtomId atom) const {
  ir::FluentId f = task_.atoms.fluent(atom);
  ValueId v = kNoValue;
  for (const auto& e : inst.effects) {
    if (e.fluent != f || !e.when.empty() || !effect_matches(e, atom)) continue;
    // Applied in order, the later wins; under PDDL's rule a true one does.
    if (!task_.module.adds_win || v != kTrue) v = effect_value_at(e, atom);
  }
  return v;
}

bool Instantiator::preimage(const StepInstance& inst, Lit lit, const Goal& g, const Levels& levels, Goal* out,
                            Lit* clobbered) {
  // The literals of g that stay (g is sorted, so they are too) ...
  std::vector<uint64_t>& kept = scratch_;
  kept.clear();
  for (size_t i = 0; i < g.size(); ++i) {
    Lit x = g.at(i);
    if (x == lit) continue;
    ValueId v = effect_value(inst, x.atom);
    if (v == kNoValue) {
      kept.push_back(x.packed());
    } else if (!task_.values.equal(v, x.value)) {
      *clobbered = x;
      return false;
    }
  }
  // ... merged with the active preconditions, sorted on their own, and
  // with what keeps a conditional effect that would undo one of them off.
  std::vector<uint64_t>& pres = scratch_pres_;
  pres.clear();
  if (inst.conditional() && !guard_conditionals(inst, lit, g, &pres, clobbered)) return false;
  for (const auto& [level, p] : inst.pres) {
    if (levels.active(inst.op, level)) pres.push_back(p.packed());
  }
  std::sort(pres.begin(), pres.end());
  out->assign_merged(kept, pres);
  return true;
}

bool Instantiator::guard_conditionals(const StepInstance& inst, Lit lit, const Goal& g,
                                      std::vector<uint64_t>* pres, Lit* clobbered) const {
  for (const auto& e : inst.effects) {
    if (e.when.empty()) continue;
    for (size_t i = 0; i < g.size(); ++i) {
      Lit x = g.at(i);
      if (x == lit || !effect_matches(e, x.atom) || task_.values.equal(effect_value_at(e, x.atom), x.value))
        continue;
      // It must not happen: exactly when its one condition fails (a bool's
      // other value). With several conditions that is a disjunction, which a
      // goal cannot hold: the step is not used for this goal.
      const Lit c = e.when[0];
      if (e.when.size() != 1 || (c.value != kTrue && c.value != kFalse)) {
        *clobbered = x;
        return false;
      }
      pres->push_back(Lit{c.atom, c.value == kTrue ? kFalse : kTrue}.packed());
    }
  }
  return true;
}

bool Instantiator::preimage_in(const StepInstance& inst, const Goal& g, const Levels& levels,
                               const Store& before, Goal* out) {
  // What the step does where it is applied in `before`: its effects whose
  // conditions hold there (the target's too), adds winning.
  struct Effect {
    AtomId atom;
    ValueId value;
    const std::vector<Lit>* when;
    bool fires;
  };
  std::vector<Effect> fx;
  for (const auto& e : inst.effects) {
    if (task_.module.fluent(e.fluent).computed) continue;
    fx.push_back({task_.atoms.intern(e.fluent, e.args), e.value, &e.when, when_holds(e.when, before)});
  }
  std::vector<Lit> target_when;
  for (size_t i = inst.step_pres(); i < inst.pres.size(); ++i) target_when.push_back(inst.pres[i].second);
  fx.push_back({inst.target.atom, inst.target.value, &target_when, when_holds(target_when, before)});
  std::vector<uint64_t>& kept = scratch_;
  std::vector<uint64_t>& pres = scratch_pres_;
  kept.clear();
  pres.clear();
  auto need = [&](const std::vector<Lit>& when) {
    for (Lit l : when) pres.push_back(l.packed());
  };
  for (size_t i = 0; i < g.size(); ++i) {
    Lit x = g.at(i);
    const Effect* sets = nullptr;  // the firing effect that decides x's atom
    for (const auto& e : fx) {
      if (e.atom == x.atom && e.fires && (!sets || e.value == kTrue)) sets = &e;
    }
    if (sets && !task_.values.equal(sets->value, x.value)) return false;  // the step undoes x
    if (sets) {
      need(*sets->when);
    } else {
      kept.push_back(x.packed());
    }
    // Each effect that would undo x and did not happen must not happen: one
    // of its conditions, false in `before`, stays false.
    for (const auto& e : fx) {
      if (e.atom != x.atom || e.fires || task_.values.equal(e.value, x.value)) continue;
      if (sets && sets->value == kTrue) continue;  // an add that happens wins anyway
      for (Lit c : *e.when) {
        if (when_holds({c}, before)) continue;
        if (c.value != kTrue && c.value != kFalse) return false;
        pres.push_back(Lit{c.atom, c.value == kTrue ? kFalse : kTrue}.packed());
        break;
      }
    }
  }
  for (size_t i = 0; i < inst.step_pres(); ++i) {
    if (levels.active(inst.op, inst.pres[i].first)) pres.push_back(inst.pres[i].second.packed());
  }
  std::sort(kept.begin(), kept.end());
  std::sort(pres.begin(), pres.end());
  pres.erase(std::unique(pres.begin(), pres.end()), pres.end());
  out->assign_merged(kept, pres);
  return true;
}

bool Instantiator::when_holds(const std::vector<Lit>& when, const Store& store) const {
  for (Lit l : when) {
    ValueId v = task_.stored_value(store, l.atom);
    if (v == kNoValue || !task_.values.equal(v, l.value)) return false;
  }
  return true;
}

void Instantiator::apply_conditional(const StepInstance& inst, Store& store) {
  // PDDL's rule: what happens is read from the state before the step, and
  // deletes are applied before adds.
  std::vector<Lit> when_target;
  for (size_t i = inst.step_pres(); i < inst.pres.size(); ++i) when_target.push_back(inst.pres[i].second);
  std::vector<std::pair<AtomId, ValueId>> happen;
  for (const auto& e : inst.effects) {
    if (task_.module.fluent(e.fluent).computed || !when_holds(e.when, store)) continue;
    happen.emplace_back(task_.atoms.intern(e.fluent, e.args), e.value);
  }
  if (when_holds(when_target, store)) happen.emplace_back(inst.target.atom, inst.target.value);
  std::stable_partition(happen.begin(), happen.end(), [](const auto& h) { return h.second == kFalse; });
  for (const auto& [atom, value] : happen) store.set(atom, value);
}

void Instantiator::apply_effects(const StepInstance& inst) { apply_effects(inst, task_.state.store); }

void Instantiator::apply_effects(const StepInstance& inst, Store& store) {
  if (inst.conditional())
    apply_conditional(inst, store);
  else
    apply_plain(inst, store);
  if (!task_.axioms.empty()) task_.axioms.derive(store);
}

void Instantiator::apply_plain(const StepInstance& inst, Store& store) {
  const ir::Module& m = task_.module;
  for (const auto& e : inst.effects) {
    if (m.fluent(e.fluent).computed) continue;
    bool wild = false;
    for (ValueId a : e.args) wild = wild || a == kNoValue;
    if (!wild) {
      store.set(task_.atoms.intern(e.fluent, e.args), e.value);
      continue;
    }
    // Over the finite domain: every object of an entity type, the one
    // quantified variable's value in each of its positions; a variable of
    // another type ranges over the atoms already in the store.
    ir::TypeRef qt;
    for (size_t i = 0; i < e.args.size(); ++i) {
      if (e.args[i] == kNoValue) qt = e.wild_types[i];
    }
    auto k = m.types.kind(qt);
    if (k == ir::TypeKind::kEntity || k == ir::TypeKind::kAnyEntity) {
      for (ValueId ov : task_.object_values) {
        if (!task_.has_type(ov, qt)) continue;
        std::vector<ValueId> args = e.args;
        for (ValueId& a : args) a = a == kNoValue ? ov : a;
        store.set(task_.atoms.intern(e.fluent, std::move(args)), e.value_is_var ? ov : e.value);
      }
    } else {
      std::vector<AtomId> atoms = task_.atoms.of_fluent(e.fluent);
      for (AtomId a : atoms) {
        if (effect_matches(e, a)) store.set(a, effect_value_at(e, a));
      }
    }
  }
  if (!m.fluent(task_.atoms.get(inst.target.atom).fluent).computed) {
    store.set(inst.target.atom, inst.target.value);
  }
}

}  // namespace hpn::planner
