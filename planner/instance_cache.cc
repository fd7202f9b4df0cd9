// The per-call instance cache: which operators are goal-independent, and
// their instances per (operator, literal).
#include "planner/instance_cache.h"

namespace hpn::planner {
namespace {

bool reads_goal(const ir::Expr& e) {
  if (e.kind == ir::ExprKind::kGoal || (e.kind == ir::ExprKind::kCompr && e.i == 0)) return true;
  for (const auto& k : e.kids) {
    if (reads_goal(k)) return true;
  }
  return false;
}

bool reads_goal(const ir::Literal& l) {
  for (const auto& a : l.args) {
    if (reads_goal(a)) return true;
  }
  return reads_goal(l.value);
}

// Does any clause of the operator look at the goal being regressed?
bool goal_independent(const ir::Operator& o) {
  for (const auto& c : o.clauses) {
    if (reads_goal(c.expr) || reads_goal(c.lit)) return false;
    for (const auto& a : c.args) {
      if (reads_goal(a)) return false;
    }
  }
  return !reads_goal(o.target);
}

}  // namespace

InstanceCache::InstanceCache(Task& task, Instantiator& inst) : inst_(inst) {
  const ir::Module& m = task.module;
  by_fluent_.resize(m.fluents.size());
  for (size_t o = 0; o < m.operators.size(); ++o) {
    by_fluent_[m.operators[o].target.fluent.index()].push_back(ir::OperatorId(static_cast<uint32_t>(o)));
    cacheable_.push_back(goal_independent(m.operators[o]));
  }
}

bool InstanceCache::instances(ir::OperatorId op, Lit lit, const Goal& g,
                              const std::function<void(StepInstance&)>& yield) {
  if (!cacheable_[op.index()]) return inst_.instances(op, lit, g, yield);
  auto [it, fresh] = cache_.try_emplace(Key{op.value, lit.packed()});
  Entry& entry = it->second;
  if (fresh) {
    entry.unified = inst_.instances(op, lit, g, [&](StepInstance& s) { entry.instances.push_back(s); });
  }
  for (auto& s : entry.instances) yield(s);
  return entry.unified;
}

}  // namespace hpn::planner
