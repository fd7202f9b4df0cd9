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
  // On true, `why` describes the conflict.
  bool inconsistent(const Goal& g, const std::vector<uint64_t>* fresh, std::string* why);

 private:
  bool match_from(size_t conflict, size_t k, const std::vector<Lit>& lits,
                  std::vector<size_t>& used, std::vector<ValueId>& env, size_t anchor_pos,
                  size_t anchor_lit);
  bool match_lit(const ir::Literal& pat, Lit lit, std::vector<ValueId>& env,
                 std::vector<uint32_t>* bound);

  Task& task_;
  World& world_;
  std::vector<std::vector<size_t>> by_fluent_;  // fluent -> conflicts mentioning it
};

}  // namespace hpn::planner
