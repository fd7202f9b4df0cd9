// Replaying a plan given by its primitives (replay.h).
#include "planner/replay.h"

#include <map>

#include "ir/symbols.h"
#include "planner/instantiate.h"

namespace hpn::planner {
ReplayOutcome replay_primitives(Task& task, World& world, const std::vector<PrimitiveStep>& plan) {
  const ir::Module& m = task.module;
  Instantiator inst(task, world, nullptr);
  std::map<std::string, ValueId> objects;
  for (size_t i = 0; i < m.problem.objects.size(); ++i)
    objects[ir::ascii_lower(m.name(m.problem.objects[i].name))] = task.object_values[i];
  const Goal empty;
  for (size_t i = 0; i < plan.size(); ++i) {
    const PrimitiveStep& s = plan[i];
    std::vector<ValueId> args;
    for (const auto& a : s.args) {
      auto it = objects.find(ir::ascii_lower(a));
      if (it == objects.end()) return {i, "unknown object '" + a + "'"};
      args.push_back(it->second);
    }
    std::string why = "no operator has the primitive '" + s.name + "'";
    bool done = false;
    for (size_t o = 0; o < m.operators.size() && !done; ++o) {
      const ir::Operator& op = m.operators[o];
      for (const auto& c : op.clauses) {
        if (c.kind != ir::ClauseKind::kPrim || ir::ascii_lower(m.name(c.prim)) != ir::ascii_lower(s.name) ||
            c.args.size() != args.size())
          continue;
        std::vector<ValueId> env(op.slots.size(), kNoValue);
        bool direct = true;
        for (size_t k = 0; k < c.args.size() && direct; ++k) {
          direct =
              c.args[k].kind == ir::ExprKind::kVar && task.has_type(args[k], op.slots[c.args[k].ref].type);
          if (direct) env[c.args[k].ref] = args[k];
        }
        StepInstance si;
        if (!direct || !inst.rebuild(ir::OperatorId(static_cast<uint32_t>(o)), env, empty, &si)) continue;
        ExecResult r = world.execute(si);
        if (!r.ok) {
          why = r.reason;
          continue;
        }
        inst.apply_effects(si);
        done = true;
        break;
      }
    }
    if (!done) return {i, why};
  }
  return {plan.size(), ""};
}

}  // namespace hpn::planner
