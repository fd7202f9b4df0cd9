// Inconsistent goals: the built-in rule (one atom, two values) and the
// domain's `conflict` declarations, matched against a goal's literals.
// Conflicts are indexed by fluent, and only tuples that contain at least one
// newly added literal are examined, since the rest of a preimage came from a
// goal that was already consistent.
#pragma once
#include <string>
#include <vector>

#include "planner/state.h"
#include "planner/task.h"
#include "planner/world.h"

namespace hpn::planner {

class ConflictChecker {
 public:
  ConflictChecker(Task& task, World& world);
  // Is `g` inconsistent? `fresh` lists the literals new in g (all of them when null).
  // On true, `why` (when not null) describes the conflict.
  bool inconsistent(const Goal& g, const std::vector<uint64_t>* fresh, std::string* why);

 private:
  bool match_from(size_t conflict, size_t k, size_t anchor_pos, size_t anchor_lit);
  const std::vector<size_t>& bucket(ir::FluentId f) const { return buckets_[f.index()]; }
  bool match_lit(const ir::Literal& pat, Lit lit);
  void undo(size_t mark);

  Task& task_;
  World& world_;
  std::vector<std::vector<size_t>> by_fluent_;  // fluent -> conflicts mentioning it
  // Per call: the goal's literal indices by fluent (only touched fluents are cleared).
  std::vector<std::vector<size_t>> buckets_;
  std::vector<uint32_t> touched_;
  std::vector<bool> relevant_;  // fluent appears in some conflict
  // Scratch, reused by every call: the goal's literals, the conflict's
  // bindings with a trail to undo them, the literals matched so far.
  std::vector<Lit> lits_;
  std::vector<ValueId> env_;
  std::vector<uint32_t> trail_;
  std::vector<size_t> used_;
};

}  // namespace hpn::planner
