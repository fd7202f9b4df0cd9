// The per-call instance cache: which operators are goal-independent, and
// their instances per (operator, literal).
#include "planner/instance_cache.h"

#include <algorithm>

#include "planner/eval.h"
#include "planner/heuristic.h"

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

InstanceCache::InstanceCache(Task& task, Instantiator& inst, bool keep)
    : task_(task), inst_(inst), keep_(keep) {
  const ir::Module& m = task.module;
  by_fluent_.resize(m.fluents.size());
  sides_by_fluent_.resize(m.fluents.size());
  wide_by_fluent_.resize(m.fluents.size());
  for (size_t o = 0; o < m.operators.size(); ++o) {
    by_fluent_[m.operators[o].target.fluent.index()].push_back(ir::OperatorId(static_cast<uint32_t>(o)));
    cacheable_.push_back(goal_independent(m.operators[o]));
    double cost = 1;
    for (const auto& c : m.operators[o].clauses) {
      if (c.kind != ir::ClauseKind::kCost) continue;
      ValueId v = constant_value(task, c.expr);
      cost = v != kNoValue && task.values.is_numeric(v) ? task.values.number(v) : 0;
    }
    for (const auto& c : m.operators[o].clauses) {
      if (c.kind == ir::ClauseKind::kEffect || c.kind == ir::ClauseKind::kEffectForall)
        sides_by_fluent_[c.lit.fluent.index()].push_back(SideEffect{&c, cost});
      auto& wide = wide_by_fluent_[c.lit.fluent.index()];
      if (m.operators[o].wide && c.kind == ir::ClauseKind::kEffect &&
          (wide.empty() || wide.back().index() != o))
        wide.push_back(ir::OperatorId(static_cast<uint32_t>(o)));
    }
  }
}

double InstanceCache::side_effect_cost(Lit lit) {
  auto [it, fresh] = side_cost_.try_emplace(lit.packed(), kInfiniteCost);
  if (!fresh) return it->second;
  const Atom atom = task_.atoms.get(lit.atom);  // a copy: constant_value may intern
  auto agrees = [&](const ir::Expr& e, ValueId v) {
    ValueId c = constant_value(task_, e);
    return c == kNoValue || task_.values.equal(c, v);
  };
  double best = kInfiniteCost;
  for (const SideEffect& se : sides_by_fluent_[atom.fluent.index()]) {
    bool all = agrees(se.clause->lit.value, lit.value);
    for (size_t i = 0; all && i < atom.args.size(); ++i) all = agrees(se.clause->lit.args[i], atom.args[i]);
    if (all) best = std::min(best, se.cost);
  }
  return side_cost_[lit.packed()] = best;
}

bool InstanceCache::instances(ir::OperatorId op, Lit lit, const Goal& g,
                              const std::function<void(StepInstance&)>& yield) {
  if (!keep_ || !cacheable_[op.index()]) return inst_.instances(op, lit, g, yield);
  auto [it, fresh] = cache_.try_emplace(Key{op.value, lit.packed()});
  Entry& entry = it->second;
  if (fresh) {
    entry.unified = inst_.instances(op, lit, g, [&](StepInstance& s) { entry.instances.push_back(s); });
    if (task_.state.cut_short()) {  // cut short: neither kept nor given
      bool unified = entry.unified;
      cache_.erase(it);
      return unified;
    }
  }
  for (auto& s : entry.instances) yield(s);
  return entry.unified;
}

}  // namespace hpn::planner
