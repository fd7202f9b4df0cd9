// Test helper for PDDL unit tests: a plan simulated on a compiled PDDL
// problem by `hpn validate`'s simulator (pddl_plan.cc).
#pragma once
#include <string>
#include <vector>

#include "frontend/compile.h"
#include "frontend/pddl.h"

namespace hpn::frontend::pddl {

// "" when the plan (IPC text) is valid, "syntax" when it does not read, else
// the last diagnostic's message; `cost` gets a valid plan's cost.
inline std::string simulate(Compilation& c, const std::string& plan_text, double* cost = nullptr) {
  uint32_t f = c.sources().add("plan.txt", plan_text);
  std::vector<PlanStep> plan;
  if (!parse_plan(c.sources(), f, c.diags(), &plan)) return "syntax";
  double k = 0;
  if (simulate_plan(*c.pddl_domain(), *c.pddl_problem(), plan, c.diags(), &k)) {
    if (cost) *cost = k;
    return "";
  }
  return c.diags().diagnostics().back().message;
}

}  // namespace hpn::frontend::pddl
