// The ground task of one PLAN call: the literals relevant to its goal (the
// goal's, and transitively every literal an instance achieving one of them
// needs or changes) as numbered facts, and the distinct actions among those
// instances with their preconditions and effects as facts. The closure is
// complete only when every side effect is some operator's target
// (ir::Module::effects_mirrored, as in PDDL translations) and the world is
// symbolic; mutex.cc prunes regressed goals with it only then,
// forward_search.cc searches it from the start state.
#pragma once
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "planner/instance_cache.h"

namespace hpn::planner {

// At most this many actions or facts; a larger closure is not grounded.
struct GroundLimits {
  size_t max_actions, max_facts;
};
// For h^2 mutexes (mutex.h), whose table is quadratic in the facts.
inline constexpr GroundLimits kGroundLimits{60000, 12000};
// For the forward search (forward_search.cc), where time and memory govern
// (Task::cut_short) and these only bound a state's size (a bit per fact).
inline constexpr GroundLimits kForwardGroundLimits{4000000, 250000};

// An effect that happens when its condition holds in the state the action is
// applied in (PDDL's `when`).
struct ConditionalEffect {
  std::vector<uint32_t> when;     // facts
  uint32_t add = 0;               // the fact it makes hold
  std::vector<uint32_t> changed;  // every fact of its atom (add among them)
  bool deletes = false;           // its value is false: applied before the adds
};

struct GroundAction {
  std::vector<uint32_t> pre;      // facts, active at the call's levels
  std::vector<uint32_t> add;      // facts it makes hold: its target's, then its side effects'
  std::vector<uint32_t> changed;  // every fact of the atoms it sets (add among them)
  std::vector<ConditionalEffect> cond;
  StepInstance inst;  // the first of the sibling instances that give it
};

// A rule of a derived fluent over facts: `head` (a derived atom's fact for
// true) holds where every fact of `body` does (Axioms, axioms.h).
struct GroundRule {
  uint32_t head = 0;
  std::vector<uint32_t> body;
  uint32_t stratum = 0;
};

// A derived atom's facts for true and for false (-1: not in the task).
struct DerivedAtom {
  int32_t holds = -1, fails = -1;
  uint32_t stratum = 0;
};

struct GroundTask {
  std::vector<uint64_t> facts;  // the literal of each fact
  std::vector<bool> initial;    // holds in the start state
  std::vector<GroundAction> actions;
  std::unordered_map<uint64_t, uint32_t> index;  // literal -> fact
  std::vector<uint32_t> goal;                    // the root's facts
  bool conditional = false;                      // some action has a conditional effect
  std::vector<GroundRule> rules;                 // ascending by stratum
  std::vector<DerivedAtom> derived;              // ascending by stratum

  int32_t id(uint64_t lit) const {
    auto it = index.find(lit);
    return it == index.end() ? -1 : static_cast<int32_t>(it->second);
  }
};

// Whether a PLAN call's task can be grounded: a symbolic world. Its
// closure is complete when, moreover, every side effect is some operator's
// target (PDDL); otherwise an instance that achieves a relevant literal
// only by a side effect may be missing, so a plan found is valid but "no
// plan" proves nothing.
bool groundable(const Task& task, const World& world);
bool grounds_completely(const Task& task, const World& world);

// The relaxed task's units, in this order: each action with its
// unconditional adds, right after it each of its conditional effects (the
// action's preconditions and the condition, sorted, with its one add), then
// each rule of a derived fluent (its body and head, `action` kRuleUnit).
// h_FF (forward_relaxed.cc) and the landmarks (landmarks.cc) relax the
// same units.
inline constexpr uint32_t kRuleUnit = UINT32_MAX;
void for_each_relaxed_unit(const GroundTask& t,
                           const std::function<void(uint32_t action, const std::vector<uint32_t>& pre,
                                                    const uint32_t* add, size_t adds)>& unit);

// Recomputes the derived facts of a state (a bitset over t's facts) from
// the others: t's rules to a fixpoint, stratum by stratum.
void derive_facts(const GroundTask& t, uint64_t* state);

// Grounds the closure of `root`; false when it is incomplete (a quantified
// side effect) or larger than the limits above.
bool ground(Task& task, World& world, const Levels& levels, const Goal& root, InstanceCache& instances,
            GroundTask* out, const GroundLimits& limits = kGroundLimits);

}  // namespace hpn::planner
