// The textual forms of a run's data (planner/hpn.h), shared by the output
// code, explanations and tests: a primitive call `pick(c, region#1, path#2)`,
// a planned step `Place(a, region#3)`, goals as `In(a, storage) = true`.
#pragma once
#include <string>
#include <vector>

#include "planner/hpn.h"
#include "planner/task.h"

namespace hpn::planner {

std::string step_call(const Task& task, const ExecutedStep& s);
std::string prim_name(const Task& task, const ExecutedStep& s);
std::vector<std::string> step_args(const Task& task, const ExecutedStep& s);
std::string op_name(const Task& task, ir::OperatorId op);
std::string planned_call(const Task& task, const PlannedStep& s);
std::vector<std::string> lits_text(const Task& task, const std::vector<Lit>& lits);

}  // namespace hpn::planner
