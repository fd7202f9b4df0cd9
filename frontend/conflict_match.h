// Matching of `conflict` declarations against literals as written:
// constants in a problem's goal, or variables and constants of one
// operator's preconditions (numbers compared by kind and value, as the
// planner compares values; the rest by name). The backtracking is the
// planner's own (ir/conflict_match.h). Used by the goal-consistency error
// and the contradictory-preconditions warning.
#pragma once
#include <vector>

#include "ir/module.h"

namespace hpn::frontend {

// True when the conflict's literals match distinct literals of `lits` (with
// its `when`, if any, ignored: callers only pass conflicts they can decide).
// `slots` names the variables of `lits` (null for ground literals). On a
// match, `used` holds the indices of the matched literals.
bool conflict_matches(const ir::Module& m, const ir::Conflict& c, const std::vector<const ir::Literal*>& lits,
                      const std::vector<ir::Slot>* slots, std::vector<size_t>* used);

}  // namespace hpn::frontend
