// `hpn validate DOMAIN PROBLEM PLAN`: checks a plan in the IPC format (one
// `(action arg ...)` per line, `;` comments) and reports the first illegal
// step and why, or that the goal is unmet, as a diagnostic at the step. For
// a PDDL domain the actions are simulated as PDDL says
// (frontend/pddl_plan.cc), independently of the operators hpn plans with;
// for a .hpn domain each step is matched to an operator by its primitive and
// replayed in the symbolic world (planner/replay.h).
#include <iostream>

#include "cli/commands.h"
#include "driver/pipeline.h"
#include "frontend/pddl.h"
#include "planner/replay.h"

namespace hpn::cli {
namespace {

bool validate_hpn(driver::Pipeline& p, const std::vector<frontend::pddl::PlanStep>& plan) {
  std::vector<planner::PrimitiveStep> steps;
  steps.reserve(plan.size());
  for (const auto& s : plan) steps.push_back({s.name, s.args});
  planner::ReplayOutcome r = planner::replay_primitives(p.task(), p.world(), steps);
  if (r.failed < plan.size()) {
    const auto& s = plan[r.failed];
    p.diags().report(frontend::DiagKind::PlanInvalid, s.loc,
                     {"step " + std::to_string(r.failed + 1) + " " + s.text + ": " + r.why});
    return false;
  }
  for (planner::Lit l : p.task().goal) {
    if (!p.task().holds(l, p.world())) {
      p.diags().report(frontend::DiagKind::PlanInvalid, ir::SourceLoc::nowhere(),
                       {"the goal " + p.task().print_lit(l) + " does not hold after " +
                        ir::count_of(plan.size(), "step")});
      return false;
    }
  }
  return true;
}

}  // namespace

int run_validate(const Context& ctx, const ValidateOptions& o) {
  driver::Pipeline p(ctx.stdlib_dir);
  if (!p.load(o.domain, o.problem)) {
    std::cerr << p.errors();
    return kExitInputError;
  }
  frontend::Compilation& c = p.compilation();
  uint32_t file = 0;
  std::string read_error;
  std::vector<frontend::pddl::PlanStep> plan;
  if (!c.sources().load(o.plan, &file, &read_error)) {
    p.diags().report(frontend::DiagKind::CannotRead, ir::SourceLoc::nowhere(), {o.plan, read_error});
  } else if (frontend::pddl::parse_plan(c.sources(), file, p.diags(), &plan)) {
    if (c.pddl_domain() && c.pddl_problem()) {
      double cost = 0;
      if (frontend::pddl::simulate_plan(*c.pddl_domain(), *c.pddl_problem(), plan, p.diags(), &cost)) {
        std::cout << "valid plan: " << ir::count_of(plan.size(), "step") << ", cost " << cost << "\n";
        return kExitOk;
      }
    } else if (p.has_world_block()) {
      p.diags().report(frontend::DiagKind::PlanInvalid, p.module().problem.loc,
                       {"validate checks symbolic problems; this one has a world"});
    } else if (validate_hpn(p, plan)) {
      std::cout << "valid plan: " << ir::count_of(plan.size(), "step") << "\n";
      return kExitOk;
    }
  }
  std::cerr << p.errors();
  return kExitInputError;
}

}  // namespace hpn::cli
