// The operator instances of one PLAN call, shared by the search and the
// heuristic. Instances of an operator whose clauses never read `goal` are
// the same in every node of the call (the start state is fixed), so they are
// computed once per (operator, literal) and kept; the others are computed
// for the goal they are asked for, every time.
#pragma once
#include <deque>
#include <functional>
#include <limits>
#include <unordered_map>
#include <vector>

#include "planner/instantiate.h"

namespace hpn::planner {

class InstanceCache {
 public:
  // With `keep` false, nothing is kept: for a caller that asks for each
  // (operator, literal) once (grounding, where keeping them all took 2 GB
  // on an IPC snake instance).
  InstanceCache(Task& task, Instantiator& inst, bool keep = true);

  // Calls `yield` with each instance of `op` regressing `lit` in goal `g`;
  // false when the target does not unify with `lit`.
  bool instances(ir::OperatorId op, Lit lit, const Goal& g, const std::function<void(StepInstance&)>& yield);
  // Whether op's instances are independent of the goal (and so are cached).
  bool cacheable(ir::OperatorId op) const { return cacheable_[op.index()]; }
  // Operators by target fluent, in declaration order.
  const std::vector<ir::OperatorId>& achievers(ir::FluentId f) const { return by_fluent_[f.index()]; }
  // Wide operators (ir::Operator::wide) with a side effect on `f`, in
  // declaration order: grounding's achievers beside achievers(f).
  const std::vector<ir::OperatorId>& wide_achievers(ir::FluentId f) const {
    return wide_by_fluent_[f.index()];
  }
  // Whether some operator's side effect may give `lit`'s atom its value: it
  // names the fluent, and the constants of its pattern agree with `lit`.
  // Regression can then achieve `lit` through a step taken for another
  // literal, so no search may call `lit` unreachable for want of a target.
  bool side_effect_may_set(Lit lit) {
    return side_effect_cost(lit) < std::numeric_limits<double>::infinity();
  }
  // The least cost of a step whose side effect may set `lit` (an operator's
  // cost that is not a constant counts as 0): a lower bound on what setting
  // it that way costs; infinity (kInfiniteCost) where no side effect may.
  double side_effect_cost(Lit lit);
  Instantiator& instantiator() { return inst_; }

 private:
  struct Key {
    uint32_t op;
    uint64_t lit;
    bool operator==(const Key& o) const { return op == o.op && lit == o.lit; }
  };
  struct KeyHash {
    size_t operator()(const Key& k) const {
      return std::hash<uint64_t>()(k.lit * 0x9E3779B97F4A7C15ull ^ k.op);
    }
  };
  struct Entry {
    bool unified = false;
    // A deque: growing never moves the instances already there (a vector's
    // reallocation of millions of them outlasted --timeout).
    std::deque<StepInstance> instances;
  };

  Task& task_;
  Instantiator& inst_;
  bool keep_;
  std::vector<bool> cacheable_;
  struct SideEffect {
    const ir::Clause* clause;
    double cost;  // its operator's, when constant; else 0
  };
  std::vector<std::vector<SideEffect>> sides_by_fluent_;
  std::unordered_map<uint64_t, double> side_cost_;  // by literal
  std::vector<std::vector<ir::OperatorId>> by_fluent_;
  std::vector<std::vector<ir::OperatorId>> wide_by_fluent_;
  std::unordered_map<Key, Entry, KeyHash> cache_;
};

}  // namespace hpn::planner
