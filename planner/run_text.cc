// The textual forms of a run's data (run_text.h).
#include "planner/run_text.h"

namespace hpn::planner {
namespace {

std::string call(const std::string& name, const std::vector<std::string>& args) {
  std::string s = name + "(";
  for (size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + args[i];
  return s + ")";
}

}  // namespace

const char* node_outcome_name(NodeOutcome o) {
  switch (o) {
    case NodeOutcome::kPending: return "";
    case NodeOutcome::kHolds: return "holds";
    case NodeOutcome::kAchieved: return "achieved";
    case NodeOutcome::kAchievedAbove: return "achieved above";
    case NodeOutcome::kFailed: return "failed";
    case NodeOutcome::kNoPlan: return "no-plan";
    case NodeOutcome::kNoProgress: return "no progress";
    case NodeOutcome::kLimit: return "limit";
  }
  return "";
}

std::string prim_name(const Task& task, const ExecutedStep& s) { return task.module.name(s.prim); }

std::vector<std::string> step_args(const Task& task, const ExecutedStep& s) {
  std::vector<std::string> out;
  out.reserve(s.args.size());
  for (ValueId a : s.args) out.push_back(task.print(a));
  return out;
}

std::string step_call(const Task& task, const ExecutedStep& s) {
  return call(prim_name(task, s), step_args(task, s));
}

std::string op_name(const Task& task, ir::OperatorId op) { return task.module.name(task.module.op(op).name); }

std::string planned_call(const Task& task, const PlannedStep& s) {
  std::vector<std::string> args;
  args.reserve(s.params.size());
  for (ValueId v : s.params) args.push_back(task.print(v));
  return call(op_name(task, s.op), args);
}

std::vector<std::string> lits_text(const Task& task, const std::vector<Lit>& lits) {
  std::vector<std::string> out;
  out.reserve(lits.size());
  for (Lit l : lits) out.push_back(task.print_lit(l));
  return out;
}

}  // namespace hpn::planner
