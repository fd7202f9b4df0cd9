// Plan simulation over a copy of the symbolic store, and the elimination loop.
#include "planner/action_elimination.h"

#include <algorithm>

#include "planner/conflicts.h"

namespace hpn::planner {
namespace {

class Simulator {
 public:
  Simulator(Task& task, World& world) : task_(task), inst_(task, world, nullptr), start_(task.state.store) {}

  // Runs the steps not in `removed` from the current state; a step whose
  // preconditions fail is removed too when `cascade_from` <= its index
  // (else the run fails). True when every step ran and the goal holds.
  bool run(const std::vector<PlanStep>& steps, std::vector<bool>& removed, size_t cascade_from,
           const Goal& goal) {
    state_ = start_;
    for (size_t i = 0; i < steps.size(); ++i) {
      if (removed[i]) continue;
      const StepInstance& s = steps[i].inst;
      bool ok = true;
      for (size_t p = 0; p < s.step_pres(); ++p) ok = ok && holds(s.pres[p].second);
      if (!ok) {
        if (i < cascade_from) return false;
        removed[i] = true;
        continue;
      }
      inst_.apply_effects(s, state_);  // as execution will: quantified effects over every atom they match
    }
    for (size_t i = 0; i < goal.size(); ++i) {
      if (!holds(goal.at(i))) return false;
    }
    return true;
  }

 private:
  bool holds(Lit l) const {
    ValueId v = task_.stored_value(state_, l.atom);
    return v != kNoValue && task_.values.equal(v, l.value);
  }

  Task& task_;
  Instantiator inst_;
  Store start_, state_;
};

}  // namespace

size_t eliminate_redundant_steps(Task& task, World& world, const Goal& goal, const Levels& levels,
                                 const std::vector<bool>& concrete, std::vector<PlanStep>* steps,
                                 std::chrono::steady_clock::time_point deadline) {
  if (world.geometric() || steps->size() < 2) return 0;
  for (const auto& st : *steps) {
    if (!concrete[st.inst.op.index()] ||
        task.module.fluent(task.atoms.fluent(st.inst.target.atom)).computed) {
      return 0;
    }
    for (const auto& e : st.inst.effects) {
      if (task.module.fluent(e.fluent).computed) return 0;
    }
  }
  Simulator sim(task, world);
  std::vector<bool> removed(steps->size(), false);
  if (!sim.run(*steps, removed, steps->size(), goal)) return 0;  // not a plan from here as simulated
  std::vector<PlanStep> original = *steps;
  size_t dropped = 0;
  for (size_t i = 0; i < steps->size();) {
    // Each trial simulates the whole plan: past the deadline the plan keeps
    // what was dropped so far (every accepted trial is a plan).
    if ((i & 15) == 0 && std::chrono::steady_clock::now() > deadline) break;
    std::vector<bool> trial(steps->size(), false);
    trial[i] = true;
    if (!sim.run(*steps, trial, i + 1, goal)) {
      ++i;
      continue;
    }
    std::vector<PlanStep> kept;
    for (size_t j = 0; j < steps->size(); ++j) {
      if (!trial[j]) kept.push_back(std::move((*steps)[j]));
    }
    dropped += steps->size() - kept.size();
    *steps = std::move(kept);  // try the same position again, in the shorter plan
  }
  if (dropped == 0) return 0;
  // g_i anew: the top goal regressed through the steps from the last.
  Instantiator inst(task, world, nullptr);
  if (!regress_step_goals(inst, goal, levels, steps, &task.state.store)) {
    *steps = std::move(original);  // cannot happen for a plan that simulates; keep what PLAN found
    return 0;
  }
  return dropped;
}

namespace {

// Is `steps` a plan for `goal` from the state as it is, by regression? Sets
// each step's g_i on the way. Beyond regress_step_goals: no g_i may give
// its step's target atom another value (the search regresses a step only
// through its target, so preimage() does not ask that), none may be
// inconsistent, and what the first step needs must hold now.
bool regresses(Instantiator& inst, ConflictChecker& conflicts, Task& task, World& world, const Goal& goal,
               const Levels& levels, std::vector<PlanStep>* steps) {
  Goal start;
  if (!regress_step_goals(inst, goal, levels, steps, nullptr, &start)) return false;
  for (const PlanStep& st : *steps) {
    for (size_t i = 0; i < st.goal.size(); ++i) {
      Lit x = st.goal.at(i);
      if (x.atom == st.inst.target.atom && !task.values.equal(x.value, st.inst.target.value)) return false;
    }
    if (conflicts.inconsistent(st.goal, nullptr, nullptr)) return false;
  }
  return !conflicts.inconsistent(start, nullptr, nullptr) && task.holds_all(start, world);
}

}  // namespace

size_t drop_unneeded_steps(Task& task, World& world, const Goal& goal, const Levels& levels,
                           std::vector<PlanStep>* steps, std::chrono::steady_clock::time_point deadline) {
  // Conditional steps are regressed through what they do on the way, which
  // each trial would simulate anew: such plans are kept as they are.
  if (steps->size() < 2 || !task.axioms.empty() ||
      std::any_of(steps->begin(), steps->end(), [](const PlanStep& st) { return st.inst.conditional(); }))
    return 0;
  Instantiator inst(task, world, nullptr, levels.flat);
  ConflictChecker conflicts(task, world, levels.flat);
  std::vector<PlanStep> original = *steps;
  // A plan the search found from a state it judged partly (literals that
  // hold now regressed late) may not pass this test as a whole: then it is
  // kept as it is.
  if (!regresses(inst, conflicts, task, world, goal, levels, steps)) {
    *steps = std::move(original);
    return 0;
  }
  size_t dropped = 0;
  for (bool again = true; again;) {
    again = false;
    for (size_t i = steps->size(); i-- > 0 && steps->size() > 1;) {
      if (std::chrono::steady_clock::now() > deadline) break;
      // Only a repeat (an earlier step has its target) or a step nothing
      // after it needs: the search chose the rest, and the choices of the
      // steps around them (where a body is put) assume them.
      const PlanStep& st = (*steps)[i];
      const auto& after = st.goal.lits();
      bool needed = std::binary_search(after.begin(), after.end(), st.inst.target.packed());
      bool repeat = std::any_of(steps->begin(), steps->begin() + static_cast<std::ptrdiff_t>(i),
                                [&](const PlanStep& e) { return e.inst.target == st.inst.target; });
      if (needed && !repeat) continue;
      std::vector<PlanStep> trial;
      trial.reserve(steps->size() - 1);
      for (size_t j = 0; j < steps->size(); ++j)
        if (j != i) trial.push_back((*steps)[j]);
      if (!regresses(inst, conflicts, task, world, goal, levels, &trial)) continue;
      *steps = std::move(trial);
      ++dropped;
      again = true;
    }
  }
  // The g_i of the plan that remains (a rejected trial left its own).
  if (!regresses(inst, conflicts, task, world, goal, levels, steps)) {
    *steps = std::move(original);  // cannot happen: the last plan accepted passed
    return 0;
  }
  return dropped;
}

}  // namespace hpn::planner
