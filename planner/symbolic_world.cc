// Execution in the symbolic world.
#include "planner/symbolic_world.h"

#include "planner/task.h"

namespace hpn::planner {

ExecResult check_preconditions(Task& task, const StepInstance& step, World& world) {
  for (size_t i = 0; i < step.step_pres(); ++i) {
    const auto& [level, p] = step.pres[i];
    if (!task.holds(p, world)) {
      return ExecResult{false, "precondition " + task.print_lit(p) + " (level " + std::to_string(level) +
                                   ") does not hold"};
    }
  }
  return ExecResult{true, ""};
}

ExecResult SymbolicWorld::execute(const StepInstance& step) {
  ExecResult r = check_preconditions(task_, step, *this);
  if (r.ok) ++version_;
  return r;
}

}  // namespace hpn::planner
