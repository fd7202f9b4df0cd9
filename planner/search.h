// PLAN(s, γ, α): A* regression search from a goal. A node is a goal; its
// successors are the preimages through every operator instance whose target
// unifies with one of its literals. f = g + w·h, with h the number of
// literals false in the current state; ties go to the smaller h, then to the
// earlier generated node, so the same input always gives the same plan.
// Budgets (expansions, deadline) are passed in, never global.
#pragma once
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "planner/instantiate.h"
#include "planner/state.h"
#include "planner/task.h"
#include "planner/world.h"

namespace hpn::planner {

using Clock = std::chrono::steady_clock;

// Operator instances that ran without being refused yet left their step's
// goal false: the world did something the operator did not say (a body
// placed where it blocks what the plan keeps clear, a slip). Each use of
// one costs `per` more for each time that happened, so a replan tries
// another choice before repeating it.
struct Penalties {
  double per = 1.0;
  void add(const StepInstance& s);
  double of(const StepInstance& s) const;
  bool empty() const { return counts_.empty(); }

 private:
  static std::vector<ValueId> key(const StepInstance& s);
  std::map<std::vector<ValueId>, uint32_t> counts_;  // (op, binding...) -> times
};

struct SearchLimits {
  uint64_t max_expansions = 200000;
  Clock::time_point deadline = Clock::time_point::max();
  double weight = 1.0;
  const Penalties* penalties = nullptr;
};

struct PlanStep {
  StepInstance inst;
  Goal goal;  // g_i: what must hold after this step
};

enum class PlanStatus { kFound, kNoPlan, kExpansionLimit, kTimeout };

struct PlanResult {
  PlanStatus status = PlanStatus::kNoPlan;
  std::vector<PlanStep> steps;
  uint64_t expansions = 0;
  uint64_t generated = 0;
  double cost = 0;
  std::vector<std::string> explanation;  // why no plan (one reason per line)
};

PlanResult plan(Task& task, World& world, const Goal& root, const Levels& levels,
                const SearchLimits& limits);

}  // namespace hpn::planner
