// Operator instances for regression: unification of an operator's target with
// a goal literal, evaluation of its clauses in order (branching on `exists`),
// grounding of preconditions and side effects, and the preimage of a goal.
#pragma once
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "ir/module.h"
#include "planner/state.h"
#include "planner/task.h"
#include "planner/world.h"

namespace hpn::planner {

// Per-operator level assignment (α); `flat` makes every precondition level 0.
struct Levels {
  std::vector<uint32_t> of;  // by OperatorId
  bool flat = false;
  bool active(ir::OperatorId op, uint32_t level) const { return flat || level <= of[op.index()]; }
};

// Is `op` concrete at `a`: at least its highest precondition level?
bool concrete(const ir::Module& m, const Levels& a, ir::OperatorId op);
// Does `a` leave some operator's preconditions to a finer level?
bool abstract(const ir::Module& m, const Levels& a);
// next(α, o): the level of o's above α(o), or its highest.
uint32_t next_level(const ir::Module& m, const Levels& a, ir::OperatorId op);

// Why operator instances were rejected, counted, for explanations. Reasons
// are recorded as codes and formatted only when an explanation is printed.
class Rejections {
 public:
  enum Code : uint8_t { kClobbers, kInconsistent, kNeverHolds, kMutex, kOther };
  void add(ir::OperatorId op, const std::string& why);  // kOther, with text
  void add(ir::OperatorId op, Code code, Lit lit = {});
  // "operator Pick rejected: clobbers In(a, storage) = true (12x); ..." lines, in operator order
  // (for PDDL, "action drive rejected: ...", one line for an action's operators).
  std::vector<std::string> describe(const Task& task) const;
  bool empty() const;
  bool rejected(ir::OperatorId op) const {
    return op.index() < counts_.size() && !counts_[op.index()].empty();
  }
  uint64_t total(Code code) const { return totals_[code]; }  // over every operator

 private:
  struct Key {
    Code code;
    uint64_t lit;
    std::string text;
    bool operator<(const Key& o) const {
      if (code != o.code) return code < o.code;
      if (lit != o.lit) return lit < o.lit;
      return text < o.text;
    }
    bool operator==(const Key& o) const { return code == o.code && lit == o.lit && text == o.text; }
  };
  void count(ir::OperatorId op, Code code, uint64_t lit, const std::string* text);
  // By OperatorId: at most 8 distinct reasons each, in first-seen order
  // (sorted when described). A flat scan: the search adds millions.
  std::vector<std::vector<std::pair<Key, uint64_t>>> counts_;
  uint64_t totals_[kOther + 1] = {};
};

class Instantiator {
 public:
  Instantiator(Task& task, World& world, Rejections* rejections, bool flat_start = false)
      : task_(task), world_(world), rejections_(rejections), flat_start_(flat_start) {}

  // Calls `yield` with each instance of `op` whose target unifies with `lit`,
  // evaluated against goal `g`. Returns false when the target does not unify.
  bool instances(ir::OperatorId op, Lit lit, const Goal& g, const std::function<void(StepInstance&)>& yield);
  // For a wide operator (ir::Operator::wide): calls `yield` with each
  // instance of `op` that one of its side effects (conditional or not)
  // gives `lit` (its parameters that effect leaves free over their types).
  // For grounding, which takes every effect of an instance alike; the
  // bindings in `walked` (each op's own set) are not walked again.
  void instances_by_effect(ir::OperatorId op, Lit lit, const Goal& g, std::set<std::vector<ValueId>>* walked,
                           const std::function<void(StepInstance&)>& yield);
  // Rebuilds one instance from its complete slot binding (exists fixed).
  bool rebuild(ir::OperatorId op, const std::vector<ValueId>& env, const Goal& g, StepInstance* out);

  // The preimage of `g` through `inst` regressing `lit` under `levels`, into
  // `out` (its storage reused); false (with the literal) when a side effect
  // clobbers a literal of g.
  bool preimage(const StepInstance& inst, Lit lit, const Goal& g, const Levels& levels, Goal* out,
                Lit* clobbered);

  // The preimage of `g` through a step with conditional effects applied in
  // the state `before` (a forward plan's): what happens there is known, so
  // each literal the step gives its value is replaced by the condition that
  // made it happen, and an effect that would undo one is kept off by one of
  // its conditions that fails in `before`. False when the step undoes `g`.
  bool preimage_in(const StepInstance& inst, const Goal& g, const Levels& levels, const Store& before,
                   Goal* out);

  // Stored side effects and the target, applied after a successful execution
  // (to the task's store, or to `store`: a simulation's copy).
  void apply_effects(const StepInstance& inst);
  void apply_effects(const StepInstance& inst, Store& store);

  Task& task() const { return task_; }
  // While grounding (grounding.h), an instance whose effects the ground task
  // applies by PDDL's rule is kept as it is where regression could not use it.
  void set_grounding(bool on) { grounding_ = on; }

  bool effect_matches(const EffectPattern& e, AtomId atom) const;
  // The value a matching pattern gives `atom` (its own argument, for a
  // pattern whose value is the quantified variable).
  ValueId effect_value_at(const EffectPattern& e, AtomId atom) const;
  std::string describe_effect(const EffectPattern& e) const;

 private:
  uint64_t walked_ = 0;  // walk() calls: the clock is read every 256, the memory every 16384
  // Binds the slots of `pattern` (o's target or one of its effects) to `lit`.
  bool unify(const ir::Operator& o, const ir::Literal& pattern, Lit lit, std::vector<ValueId>& env);
  void walk(const ir::Operator& o, size_t ci, StepInstance& inst, const Goal& g, bool fixed,
            const std::function<void(StepInstance&)>& yield);
  class Walk;  // walk()'s clause by clause (instantiate.cc)
  bool ground(const ir::Literal& l, std::vector<ValueId>& env, const Goal& g, Lit* out);
  const char* effect_pattern(const ir::Operator& o, const ir::Clause& c, std::vector<ValueId>& env,
                             const Goal& g, std::vector<EffectPattern>* out);
  std::string effect_error_;  // effect_pattern's reason, when it has an evaluator's error
  // An instance whose effects give one atom two values keeps only the effect
  // whose value holds after execution (into `settled`, kChanged); kUndone
  // when that undoes its target, kAsIs when nothing clashes (no copy made).
  enum class Settled { kAsIs, kChanged, kUndone };
  Settled settle_effects(const StepInstance& inst, StepInstance* settled) const;
  // The value a side effect pattern leaves an atom when several match it
  // (kNoValue: none matches).
  ValueId effect_value(const StepInstance& inst, AtomId atom) const;
  // Regression through a step with conditional effects: each one that would
  // give a literal of `g` another value is kept off by the negation of its
  // condition, added to `pres`; false (with the literal) where it cannot be.
  bool guard_conditionals(const StepInstance& inst, Lit lit, const Goal& g, std::vector<uint64_t>* pres,
                          Lit* clobbered) const;
  bool when_holds(const std::vector<Lit>& when, const Store& store) const;
  // apply_effects for a step with conditional effects (PDDL's; ground), and for any other.
  void apply_conditional(const StepInstance& inst, Store& store);
  void apply_plain(const StepInstance& inst, Store& store);
  void reject(const ir::Operator& o, const std::string& why);
  void reject_never(const ir::Operator& o, Lit static_pre);  // a static precondition that does not hold

  Task& task_;
  World& world_;
  Rejections* rejections_;
  // A flat PLAN call's: `start` evaluates to the flat start state
  // (planner/eval.h), which tells suggesters that the plan chooses every
  // step now, for states it has not seen.
  bool flat_start_;
  bool grounding_ = false;
  std::vector<uint64_t> scratch_, scratch_pres_;  // preimage literals, reused
};

}  // namespace hpn::planner
