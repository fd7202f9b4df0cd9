// Plan simulation over a copy of the symbolic store, and the elimination loop.
#include "planner/action_elimination.h"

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

}  // namespace hpn::planner
