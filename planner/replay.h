// Replaying a plan given by its primitives, as `hpn validate` checks an IPC
// plan against a symbolic .hpn problem: each step `(prim arg ...)` is matched
// to an operator whose `prim` clause has that name and arity and whose slots
// the arguments bind directly, rebuilt on the current state, executed by the
// world and its effects applied. Names compare case-insensitively, as IPC
// plans are written in lower case.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "planner/task.h"
#include "planner/world.h"

namespace hpn::planner {

struct PrimitiveStep {
  std::string name;
  std::vector<std::string> args;  // object names
};

struct ReplayOutcome {
  size_t failed = 0;  // the first step that could not run; the plan's length when all ran
  std::string why;
};

ReplayOutcome replay_primitives(Task& task, World& world, const std::vector<PrimitiveStep>& plan);

}  // namespace hpn::planner
