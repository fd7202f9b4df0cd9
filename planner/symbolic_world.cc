// Execution in the symbolic world.
#include "planner/symbolic_world.h"

#include "planner/task.h"

namespace hpn::planner {

ExecResult SymbolicWorld::execute(const StepInstance& step) {
  for (const auto& [level, p] : step.pres) {
    if (!task_.holds(p, *this)) {
      return ExecResult{false, "precondition " + task_.print_lit(p) + " (level " + std::to_string(level) +
                                   ") does not hold"};
    }
  }
  ++version_;
  return ExecResult{true, ""};
}

}  // namespace hpn::planner
